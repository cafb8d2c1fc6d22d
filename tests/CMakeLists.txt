include(GoogleTest)

# Helpers shared by the suites: paths of the source tree and the built CLI, analytic scenes.
add_library(sfnn_test_support STATIC support/test_support.cc)
target_include_directories(sfnn_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sfnn_test_support PUBLIC sfnn::core sfnn::world GTest::gtest)
target_compile_definitions(sfnn_test_support PUBLIC
  SFNN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SFNN_CLI_PATH="$<TARGET_FILE:sfnn-bench>")

foreach(module core world sensor robot perception detection mapping exploration simulation study report render app)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()

if(SFNN_PYTHON)
  add_subdirectory(python)
endif()

# The house style stays applied (scripts/format.sh formats; .clang-format is the style).
add_test(NAME format.check COMMAND ${PROJECT_SOURCE_DIR}/scripts/format.sh --check
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# The fuzz targets' replay programs over their saved corpora (libFuzzer builds: scripts/fuzz.sh).
if(NOT SFNN_FUZZ)
  add_subdirectory(fuzz)
endif()

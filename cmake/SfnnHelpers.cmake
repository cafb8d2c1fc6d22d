# sfnn_library(NAME SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# One static library per module; headers are included as "module/header.h" from src/.
function(sfnn_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(sfnn_${name} STATIC ${ARG_SOURCES})
  add_library(sfnn::${name} ALIAS sfnn_${name})
  target_compile_features(sfnn_${name} PUBLIC cxx_std_17)
  target_include_directories(sfnn_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_compile_options(sfnn_${name} PRIVATE -Wall -Wextra -Wpedantic)
  target_link_libraries(sfnn_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  sfnn_unity(sfnn_${name})
endfunction()

# A target's sources compiled in batches of 8, each batch one translation unit (CMake's unity
# build), so that Eigen, PCL, CLI11, GoogleTest and the rest are parsed once a batch rather than
# once a file. Sources with their own compile options stay apart (CMake's rule). The files of a
# batch share their anonymous namespaces, so two files of a target may not define one name there.
function(sfnn_unity target)
  set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
endfunction()

# sfnn_test(NAME SOURCES ... DEPS ...): one GoogleTest executable, its cases registered with ctest.
# Tests run from the source tree so they can read scenes/, robots/ and tests/data/.
function(sfnn_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} sfnn_test_support GTest::gtest GTest::gtest_main)
  sfnn_unity(${name})
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                       DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

# sfnn_benchmark(NAME SOURCES ... DEPS ...): one Google Benchmark program in build/bin/bench/,
# smoke-run by ctest (one short pass of every benchmark) so that CI keeps it working.
function(sfnn_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(bench_${name} ${ARG_SOURCES})
  target_compile_options(bench_${name} PRIVATE -Wall -Wextra)
  target_link_libraries(bench_${name} PRIVATE ${ARG_DEPS} benchmark::benchmark)
  # bench/common: the raw libraries' loops that more than one program measures against.
  target_include_directories(bench_${name} PRIVATE ${PROJECT_SOURCE_DIR}/bench)
  set_target_properties(bench_${name} PROPERTIES OUTPUT_NAME ${name})
  set_target_properties(bench_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin/bench)
  if(BUILD_TESTING)
    add_test(NAME benchmark_smoke.${name} COMMAND bench_${name} --benchmark_min_time=0.001
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(benchmark_smoke.${name} PROPERTIES TIMEOUT 600 LABELS benchmark)
  endif()
endfunction()

# Fuzz targets (README "Reliability", docs/RELIABILITY.md). Each <name>_fuzzer.cc defines
# LLVMFuzzerTestOneInput. With SFNN_FUZZ (scripts/fuzz.sh: clang 14, libFuzzer, ASan, UBSan) each
# becomes a libFuzzer program bin/fuzz/<name>; in the ordinary build each becomes a replay
# program that ctest runs over its saved corpus in tests/fuzz/corpus/<name>/, so that every
# input the fuzzer kept, findings included, is run on every CI pass.

function(sfnn_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  if(SFNN_FUZZ)
    set(target fuzz_${name})
    add_executable(${target} ${name}_fuzzer.cc fuzz_support.cc)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    set_target_properties(${target} PROPERTIES OUTPUT_NAME ${name}
                          RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin/fuzz)
  else()
    set(target fuzz_replay_${name})
    add_executable(${target} ${name}_fuzzer.cc fuzz_support.cc replay_main.cc)
    add_test(NAME fuzz_replay.${name}
             COMMAND ${target} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(fuzz_replay.${name} PROPERTIES TIMEOUT 600 LABELS fuzz)
  endif()
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_compile_definitions(${target} PRIVATE SFNN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(${target} PRIVATE ${ARG_DEPS})
endfunction()

sfnn_fuzz_target(config DEPS sfnn::study)
sfnn_fuzz_target(robot DEPS sfnn::robot)
sfnn_fuzz_target(mesh DEPS sfnn::world)

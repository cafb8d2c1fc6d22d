# The Python package's pytest suites (Debian's python3-pytest), one ctest each.
foreach(suite episode gym runner examples)
  add_test(NAME python.${suite}
           COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/test_${suite}.py
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python.${suite} PROPERTIES TIMEOUT 900 ENVIRONMENT
    "PYTHONPATH=${CMAKE_BINARY_DIR}/python;SFNN_BENCH_CLI=$<TARGET_FILE:sfnn-bench>;PYTHONDONTWRITEBYTECODE=1")
endforeach()

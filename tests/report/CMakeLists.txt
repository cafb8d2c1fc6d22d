sfnn_test(report_test
  SOURCES report_test.cc
  DEPS sfnn::report)

# The report of results/table2 opened in headless Chromium (Debian's chromium, chromium-driver
# and python3-selenium): no console error, every image decodes, Table II equals summary.csv,
# sorting orders the trials.
add_test(NAME report.opens_in_a_real_browser
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/report_browser_test.py $<TARGET_FILE:sfnn-bench>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(report.opens_in_a_real_browser PROPERTIES TIMEOUT 600)

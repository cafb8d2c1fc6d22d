sfnn_test(cli_test SOURCES explore_cli_test.cc hostile_input_cli_test.cc run_cli_test.cc scan_cli_test.cc validate_cli_test.cc
  DEPS sfnn::sensor sfnn::render)
add_dependencies(cli_test sfnn-bench)

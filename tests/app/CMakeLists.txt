# The CLI as its users run it: each test spawns build/bin/sfnn-bench.
sfnn_test(cli_test
  SOURCES detect_cli_test.cc explore_cli_test.cc hostile_input_cli_test.cc robot_cli_test.cc
          run_cli_test.cc scan_cli_test.cc scene_cli_test.cc validate_cli_test.cc
  DEPS sfnn::sensor sfnn::render)
add_dependencies(cli_test sfnn-bench)

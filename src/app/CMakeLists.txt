find_package(CLI11 CONFIG REQUIRED)

# One file per subcommand; each adds itself in main.cc through commands.h.
set(SFNN_APP_SOURCES
  check_command.cc
  detect_command.cc
  detect_sweep_command.cc
  explore_command.cc
  main.cc
  options.cc
  report_command.cc
  robot_command.cc
  robot_options.cc
  run_command.cc
  scan_command.cc
  scene_command.cc
  snapshot_command.cc
  validate_command.cc
)
add_executable(sfnn-bench ${SFNN_APP_SOURCES})
sfnn_unity(sfnn-bench)  # each file parses CLI11, a header-only library, again: 80 s of the build
target_compile_options(sfnn-bench PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(sfnn-bench PRIVATE CLI11::CLI11 sfnn::core sfnn::world sfnn::sensor
                      sfnn::perception sfnn::detection sfnn::detection_scoring
                      sfnn::render sfnn::report sfnn::robot sfnn::robot_collision sfnn::study)
if(SFNN_PYTHON)
  # python:FILE.py:FUNCTION strategies, in an embedded interpreter.
  target_link_libraries(sfnn-bench PRIVATE sfnn::python_strategy)
  target_compile_definitions(sfnn-bench PRIVATE SFNN_WITH_PYTHON=1)
endif()

# OctoMap is the benchmark's peer only: the project's map does not use it.
find_package(octomap REQUIRED)

sfnn_benchmark(exploration SOURCES exploration_benchmark.cc
               DEPS sfnn::simulation sfnn::exploration sfnn::mapping ${OCTOMAP_LIBRARIES})
target_include_directories(bench_exploration SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_compile_definitions(bench_exploration PRIVATE SFNN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

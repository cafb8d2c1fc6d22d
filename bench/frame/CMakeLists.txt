find_package(embree 3 REQUIRED)
# OctoMap and raw Embree are the frame's peers only (bench/common): the project's map and camera
# do not use them here.
find_package(octomap REQUIRED)

sfnn_benchmark(frame SOURCES frame_benchmark.cc
               DEPS sfnn::simulation sfnn::exploration sfnn::mapping sfnn::perception
                    sfnn::detection sfnn::sensor embree ${OCTOMAP_LIBRARIES} OpenMP::OpenMP_CXX)
target_include_directories(bench_frame SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_compile_definitions(bench_frame PRIVATE SFNN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

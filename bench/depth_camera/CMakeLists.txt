find_package(embree 3 REQUIRED)
find_package(Bullet REQUIRED)

# The raw Embree and Bullet loops are the reference the project's camera is measured against,
# so this program links both libraries directly.
sfnn_benchmark(depth_camera SOURCES depth_camera_benchmark.cc
               DEPS sfnn::sensor sfnn::world embree ${BULLET_LIBRARIES} OpenMP::OpenMP_CXX)
target_include_directories(bench_depth_camera SYSTEM PRIVATE ${BULLET_INCLUDE_DIRS})
target_compile_definitions(bench_depth_camera PRIVATE SFNN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

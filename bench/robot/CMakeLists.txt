find_package(Bullet REQUIRED)

# Raw Bullet loops run beside the project's collision world, so this program links Bullet.
sfnn_benchmark(robot SOURCES robot_benchmark.cc
               DEPS sfnn::robot sfnn::robot_collision sfnn::world ${BULLET_LIBRARIES})
target_include_directories(bench_robot SYSTEM PRIVATE ${BULLET_INCLUDE_DIRS})
target_compile_definitions(bench_robot PRIVATE SFNN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

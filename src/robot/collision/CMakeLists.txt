# Bullet via CMake's FindBullet (its CONFIG package is broken on Debian, see DEPENDENCIES.md).
find_package(Bullet REQUIRED)

sfnn_library(robot_collision
  SOURCES collision_world.cc internal_ellipsoid_shape.cc
  PUBLIC_DEPS sfnn::robot
  PRIVATE_DEPS ${BULLET_LIBRARIES})
target_include_directories(sfnn_robot_collision SYSTEM PRIVATE ${BULLET_INCLUDE_DIRS})

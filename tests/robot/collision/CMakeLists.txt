# The Bullet-level test reaches into robot/collision's internal shape, so it links Bullet too.
find_package(Bullet REQUIRED)
sfnn_test(robot_collision_test
  SOURCES collision_audit_test.cc collision_world_test.cc ellipsoid_shape_test.cc
  DEPS sfnn::robot_collision ${BULLET_LIBRARIES})
target_include_directories(robot_collision_test SYSTEM PRIVATE ${BULLET_INCLUDE_DIRS})

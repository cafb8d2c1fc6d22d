sfnn_test(robot_test
  SOURCES ellipsoids_test.cc kinematics_test.cc robot_model_test.cc
  DEPS sfnn::robot)

# The Bullet-level test reaches into robot/collision's internal shape, so it links Bullet too.
find_package(Bullet REQUIRED)
sfnn_test(robot_collision_test
  SOURCES collision_audit_test.cc collision_world_test.cc ellipsoid_shape_test.cc
  DEPS sfnn::robot_collision ${BULLET_LIBRARIES})
target_include_directories(robot_collision_test SYSTEM PRIVATE ${BULLET_INCLUDE_DIRS})

sfnn_test(robot_cli_test SOURCES robot_cli_test.cc DEPS sfnn::core)
add_dependencies(robot_cli_test sfnn-bench)

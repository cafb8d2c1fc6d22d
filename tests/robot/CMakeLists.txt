sfnn_test(robot_test
  SOURCES ellipsoids_test.cc kinematics_test.cc robot_model_test.cc
  DEPS sfnn::robot)

add_subdirectory(collision)

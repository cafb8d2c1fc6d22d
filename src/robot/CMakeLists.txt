# urdfdom (with its TinyXML and console_bridge) stays inside this library; Bullet only inside
# robot/collision, so that most of the project does not link it.
find_package(urdfdom REQUIRED)

sfnn_library(robot
  SOURCES
    attachment.cc
    ellipsoids.cc
    internal_urdf.cc
    kinematics.cc
    robot_model.cc
  PUBLIC_DEPS sfnn::core sfnn::world
  PRIVATE_DEPS urdfdom::urdfdom_model)

add_subdirectory(collision)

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

# urdfdom's CMake package carries no version; its pkg-config file does (for run.yaml).
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(URDFDOM_PC QUIET urdfdom)
endif()
if(NOT URDFDOM_PC_VERSION)
  set(URDFDOM_PC_VERSION "unknown")
endif()
target_compile_definitions(sfnn_robot PRIVATE SFNN_URDFDOM_VERSION="${URDFDOM_PC_VERSION}")

add_subdirectory(collision)

find_package(PCL 1.13 REQUIRED COMPONENTS common io)

sfnn_library(perception
  SOURCES organized_cloud.cc
  PUBLIC_DEPS sfnn::core sfnn::sensor
  PRIVATE_DEPS ${PCL_LIBRARIES})
target_include_directories(sfnn_perception SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(sfnn_perception PRIVATE ${PCL_DEFINITIONS})

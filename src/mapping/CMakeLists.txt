# The robot's occupancy map: it sees only depth images and camera poses (never world/).
sfnn_library(mapping
  SOURCES occupancy_map.cc
  PUBLIC_DEPS sfnn::core sfnn::sensor
  PRIVATE_DEPS OpenMP::OpenMP_CXX)

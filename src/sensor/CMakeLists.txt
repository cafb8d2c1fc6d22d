find_package(embree 3 REQUIRED)

sfnn_library(sensor
  SOURCES camera.cc noise.cc ray_caster.cc scan.cc
  PUBLIC_DEPS sfnn::core sfnn::world
  PRIVATE_DEPS embree OpenMP::OpenMP_CXX)

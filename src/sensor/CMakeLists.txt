find_package(embree 3 REQUIRED)

sfnn_library(sensor
  SOURCES camera.cc noise.cc ray_caster.cc scan.cc
  PUBLIC_DEPS sfnn::core sfnn::world
  PRIVATE_DEPS embree OpenMP::OpenMP_CXX)
# The per-pixel loop over a packet vectorises only when sqrt need not set errno and comparisons
# need not trap; the project reads neither errno nor floating-point exceptions.
set_source_files_properties(ray_caster.cc PROPERTIES COMPILE_OPTIONS
                            "-fno-math-errno;-fno-trapping-math")

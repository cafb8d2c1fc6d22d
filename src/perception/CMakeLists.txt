# PCL stays in three translation units (organized_cloud.cc: io, normals.cc: features,
# mesh_area.cc: surface); each takes 5-7 s and ~550 MB to compile.
find_package(PCL 1.13 REQUIRED COMPONENTS common io features surface)

sfnn_library(perception
  SOURCES
    dropouts.cc
    mesh_area.cc
    normals.cc
    organized_cloud.cc
    perception.cc
    perception_params.cc
    plane.cc
    plane_area.cc
    plane_set.cc
    region_growing.cc
  PUBLIC_DEPS sfnn::core sfnn::sensor
  PRIVATE_DEPS ${PCL_LIBRARIES} OpenMP::OpenMP_CXX)
target_include_directories(sfnn_perception SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(sfnn_perception PRIVATE ${PCL_DEFINITIONS})

find_package(assimp REQUIRED)

sfnn_library(world
  SOURCES box_girder.cc free_space.cc ground_truth.cc mesh.cc mesh_check.cc mesh_io.cc scene.cc
  PUBLIC_DEPS sfnn::core
  PRIVATE_DEPS assimp::assimp)

find_package(assimp REQUIRED)

sfnn_library(world
  SOURCES
    box_girder.cc
    box_girder_reader.cc
    free_space.cc
    girder_parts.cc
    ground_truth.cc
    manhole_plate.cc
    mesh.cc
    mesh_check.cc
    mesh_check_obj.cc
    mesh_check_ply.cc
    mesh_check_stl.cc
    mesh_io.cc
    mesh_text.cc
    ply_header.cc
    scene.cc
    scene_family.cc
  PUBLIC_DEPS sfnn::core
  PRIVATE_DEPS assimp::assimp)

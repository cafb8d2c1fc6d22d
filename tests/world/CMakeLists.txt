sfnn_test(world_test
  SOURCES box_girder_test.cc free_space_test.cc mesh_check_test.cc mesh_io_test.cc
          scene_family_test.cc scene_test.cc
  DEPS sfnn::world)

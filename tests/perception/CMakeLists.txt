sfnn_test(perception_test
  SOURCES dropouts_test.cc no_ground_truth_test.cc normals_test.cc perception_params_test.cc
          plane_set_test.cc planes_test.cc
  DEPS sfnn::perception sfnn::sensor sfnn::world)

sfnn_test(simulation_test
  SOURCES pictures_test.cc seeds_test.cc simulated_world_test.cc start_protocol_test.cc
          view_scoring_test.cc
  DEPS sfnn::simulation)

sfnn_test(simulation_test
  SOURCES pictures_test.cc scenario_test.cc seeds_test.cc simulated_world_test.cc
          start_protocol_test.cc trial_run_test.cc view_scoring_test.cc
  DEPS sfnn::simulation)

sfnn_test(experiment_test
  SOURCES pictures_test.cc runner_test.cc seeds_test.cc statistics_test.cc view_scoring_test.cc
          view_sweep_test.cc
  DEPS sfnn::experiment)

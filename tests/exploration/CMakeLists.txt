sfnn_test(exploration_test
  SOURCES exploration_params_test.cc objectives_test.cc step_test.cc strategies_test.cc
  DEPS sfnn::exploration)

# Trials in the simulator, through the simulation module (scenarios, the simulated world).
sfnn_test(exploration_trial_test
  SOURCES episode_test.cc
  DEPS sfnn::simulation)

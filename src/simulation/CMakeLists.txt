# The simulation: the world a trial runs in and what one trial is. Scenarios (reading, loading,
# the prior's truth), start protocols, the random streams, the simulated world (rendering,
# noise, the ground-truth audit, scoring), a trial the caller steps, a trial's files and
# pictures, one view through the robot's pipeline. It may read ground truth: it is the
# simulator's and the scorer's side. It includes nothing of the study's.
sfnn_library(simulation
  SOURCES
    pictures.cc
    pipeline_files.cc
    scenario.cc
    seeds.cc
    simulated_episode.cc
    simulated_world.cc
    start_draws.cc
    start_protocol.cc
    trial_files.cc
    trial_run.cc
    view_pipeline.cc
    view_files.cc
  PUBLIC_DEPS sfnn::core sfnn::world sfnn::sensor sfnn::perception sfnn::detection
              sfnn::detection_scoring sfnn::render sfnn::robot sfnn::robot_collision
              sfnn::mapping sfnn::exploration)

# The harness above the robot's pipeline: seeds, view sweeps, scenarios, the simulated world a
# trial runs in, and (to come) the Table II runner and its reports. It may read ground truth: it
# is the simulator's and the scorer's side.
sfnn_library(experiment
  SOURCES
    fidelity_report.cc
    ompl_export.cc
    pictures.cc
    pipeline_files.cc
    provenance.cc
    records.cc
    run_config.cc
    runner.cc
    scenario.cc
    seeds.cc
    simulated_episode.cc
    simulated_world.cc
    start_draws.cc
    start_protocol.cc
    statistics.cc
    table2_report.cc
    thresholds.cc
    trial_run.cc
    view_pipeline.cc
    view_report.cc
    view_sweep.cc
  PUBLIC_DEPS sfnn::core sfnn::world sfnn::sensor sfnn::perception sfnn::detection
              sfnn::detection_scoring sfnn::render sfnn::robot sfnn::robot_collision
              sfnn::mapping sfnn::exploration)

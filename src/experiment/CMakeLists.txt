# The harness above the robot's pipeline: seeds, view sweeps, and (to come) scenarios, the trial
# runner and its reports. It may read ground truth: it is the simulator's and the scorer's side.
sfnn_library(experiment
  SOURCES
    pipeline_files.cc
    seeds.cc
    statistics.cc
    view_pipeline.cc
    view_report.cc
    view_sweep.cc
  PUBLIC_DEPS sfnn::core sfnn::world sfnn::sensor sfnn::perception sfnn::detection
              sfnn::detection_scoring sfnn::render)

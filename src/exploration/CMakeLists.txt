# Exploration: Algorithm 1, eq. 13 against the robot's map, the objectives (eq. 3-12) and the
# strategies, and one trial. It sees only what the robot would: its model, its depth images, the
# planes and detections made from them, and its map (never world/ or robot/collision/).
sfnn_library(exploration
  SOURCES
    episode.cc
    exploration_params.cc
    information_gain.cc
    nn.cc
    nnb.cc
    objective.cc
    objective_registry.cc
    rand.cc
    safety.cc
    sampled_nbv.cc
    sfnn.cc
    shared_start.cc
    step.cc
    strategy_registry.cc
    trial.cc
    visited.cc
  PUBLIC_DEPS sfnn::core sfnn::sensor sfnn::robot sfnn::perception sfnn::detection sfnn::mapping)

# Map (a) of the paper's Experiment 1: the plain tunnel (scenes/tunnel_a.yaml) with the robot
# attached to the floor half way along it, an ideal sensor, c_max = 20. Parameters the paper does
# not give are chosen on physical grounds, stated here and in src/exploration/exploration_params.h.
scenario:
  name: tunnel_a
  scene: ../../scenes/tunnel_a.yaml
  robot: ../../robots/climber.urdf
  base: floor_mid
  c_max: 20
  stop_on: [tunnel]         # map (a) has no manhole
  seed: 1
  sensor:
    noise: none
  map:
    resolution: 0.02
  # The robot walked along the floor's centre line from the open start to its base, stood in its
  # default pose and moved from there to the start pose (see girder_b.yaml).
  prior_free:
    # m around the body at the start: about what one 10 degree step moves the middle links
    # (0.02 m at the base turret, 0.2 m at the hand); it got there by such moves
    start_margin: 0.1
    swept_from_default_pose: true
    boxes:
      - {min: [0.0, -0.25, 0.06], max: [5.3, 0.25, 1.0]}
  exploration:
    delta_q_deg: 10
    objective: tunnel       # g_t: the tunnel alignment case
  # How the start poses are made (src/simulation/start_protocol.h): the paper's protocol as far
  # as its text tells it, each start a few of Algorithm 1's own moves from a view that detects
  # the feature. The simulator draws a pose whose ideal scan shows the feature (the detector
  # finds it and the ground truth calls it correct), takes `steps` random moves of one joint by
  # delta_q, each audited free along the motion with the camera inside the tunnel, never back
  # to a pose of the walk, and keeps the end when its own scan does not show the feature.
  # steps = 2 by the rule of configs/calibration.yaml (results/calibration/calibration.md): the
  # smallest k whose RAND mean on map a reaches the paper's 9.8, the same k on every map.
  # `protocol: uniform` makes the starts of the uniform-start Table II (harder than the paper's).
  starts:
    protocol: near_feature
    count: 20
    near_feature: {steps: 2}
    # Each start's difficulty: the fewest Algorithm 1 moves (audited free, camera inside) to a
    # pose whose ideal scan shows the feature, searched breadth first up to 2 moves (">2" past).
    difficulty_depth: 2

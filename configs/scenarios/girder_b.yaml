# Map (b) of the paper's Experiment 1: the field-like box girder (scenes/girder_b.yaml) with the
# robot attached to the floor 1.5 m before the manhole diaphragm, an ideal sensor, c_max = 20.
# Every strategy runs from the same start poses. Parameters the paper does not give are chosen
# on physical grounds, stated here and in src/exploration/exploration_params.h.
scenario:
  name: girder_b
  scene: ../../scenes/girder_b.yaml
  robot: ../../robots/climber.urdf
  base: floor_before_manhole
  c_max: 20                 # the paper's
  stop_on: [tunnel, manhole]
  seed: 1
  sensor:
    noise: none             # Experiment 1: ray casting "without noise"
  map:
    resolution: 0.02        # m; see mapping/occupancy_map.h for the reason
  # What the robot knows is free before its first scan, the same for every strategy. It walked
  # along the floor's centre line from the open start to its base (an inchworm step arches the
  # body in the walking plane up to about 1 m; its ellipsoids are 0.14-0.32 m wide), stood in
  # its default pose and moved from there to the start pose. The simulator leaves unknown any
  # cell of this region that holds steel or lies beyond a wall, so what the robot is told is true.
  prior_free:
    # m around the body at the start: about what one 10 degree step moves the middle links
    # (0.02 m at the base turret, 0.2 m at the hand); it got there by such moves
    start_margin: 0.1
    swept_from_default_pose: true   # the body's sweep from the default pose to the start
    boxes:
      - {min: [0.0, -0.25, 0.06], max: [3.3, 0.25, 1.0]}   # the walk in
  exploration:
    delta_q_deg: 10
    # g_t, and g_m once the manhole detector reports a candidate: the paper's two cases as its
    # Section II-C describes them (girder_b has both features)
    objective: tunnel_then_manhole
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

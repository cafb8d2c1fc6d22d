# Map (c) of the paper's Experiment 2, emulated: the laboratory tunnel (scenes/lab_c.yaml) with the
# robot on the side wall, its centre toe facing into the tunnel (the paper's Fig. 5c), the
# structured-light sensor and joint-encoder error, 10 start poses, c_max = 20.
scenario:
  name: lab_c
  scene: ../../scenes/lab_c.yaml
  robot: ../../robots/climber.urdf
  base: right_wall
  c_max: 20
  stop_on: [tunnel]
  seed: 1
  sensor:
    noise: ../noise/structured_light.yaml
    # The image is rendered from the pose the joints reached; the map and the objectives use the
    # commanded one. 0.5 degrees per joint: geared servos with a few tenths of a degree of
    # backlash, and links that bend under gravity (the paper's refs. [1], [7]).
    encoder_error_deg: 0.5
  map:
    resolution: 0.02
  # The robot walked along the wall from the open start to its base at mid-height, stood in its
  # default pose and moved from there to the start pose.
  prior_free:
    # m around the body at the start: about what one 10 degree step moves the middle links
    # (0.02 m at the base turret, 0.2 m at the hand); it got there by such moves
    start_margin: 0.1
    swept_from_default_pose: true
    boxes:
      - {min: [0.0, -0.54, 0.25], max: [1.8, -0.2, 0.75]}
  exploration:
    delta_q_deg: 10
    objective: tunnel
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
    count: 10
    near_feature: {steps: 2}
    # Each start's difficulty: the fewest Algorithm 1 moves (audited free, camera inside) to a
    # pose whose ideal scan shows the feature, searched breadth first up to 2 moves (">2" past).
    difficulty_depth: 2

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
  start_sampler:
    count: 10

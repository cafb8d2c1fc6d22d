# How this run was made; written last: a folder with run.yaml holds a finished run
run:
  name: SFNN joint step ablation
  config: configs/ablation_dq.yaml
  seed: 1
  shard: 0/1
  trials_in_shard: 180
  trials_run_now: 180
  threads: 2
  commit: 55b5849a9e964d044b44440f5f798c0ccd3dc8ef
  host: vm
  cpu: AMD EPYC
  cores: 2
  libraries:
    embree: 3.13.5
    bullet: 3.24
    pcl: 1.13.0
    opencv: 4.6.0
    urdfdom: 3.0.0
    yaml-cpp: 0.7.0
    eigen: 3.4.0
    assimp: 5.2.4
    osmesa: 11.2
  config_as_run: |
    # Ablation of SFNN's joint step δq (the paper uses 10 degrees, Section II-D): 5, 10 and 15
    # degrees, on every map of Table II from the same start poses. A smaller step makes more, finer
    # candidates (each scan nearer the last: less new surface, more scans); a larger one reaches a
    # reorientation in fewer scans but through coarser poses the safety check must clear.
    #
    #   sfnn-bench run configs/ablation_dq.yaml --out results/ablation_dq
    experiment:
      name: SFNN joint step ablation
      seed: 1
      maps:
        - {scenario: scenarios/tunnel_a.yaml, paper: a}
        - {scenario: scenarios/girder_b.yaml, paper: b}
        - {scenario: scenarios/lab_c.yaml, paper: c}
        - {scenario: scenarios/replica_d.yaml, paper: d}
      variants:
        - {name: sfnn_dq5, strategy: sfnn, set: {exploration.delta_q_deg: 5}}
        - {name: sfnn_dq10, strategy: sfnn, set: {exploration.delta_q_deg: 10}}
        - {name: sfnn_dq15, strategy: sfnn, set: {exploration.delta_q_deg: 15}}
      baseline: sfnn_dq10

  scenarios_as_run:
    configs/scenarios/tunnel_a.yaml: |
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
        # How the start poses are made (src/experiment/start_protocol.h): the paper's protocol as far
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

    configs/scenarios/girder_b.yaml: |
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
        # How the start poses are made (src/experiment/start_protocol.h): the paper's protocol as far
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

    configs/scenarios/lab_c.yaml: |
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
        # How the start poses are made (src/experiment/start_protocol.h): the paper's protocol as far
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

    configs/scenarios/replica_d.yaml: |
      # Map (d) of the paper's Experiment 2, emulated: the replica tunnel with rivets and a manhole
      # (scenes/replica_d.yaml), the robot on the floor 1 m before the manhole plate ("close enough to
      # the manhole to detect the key features"), the structured-light sensor and joint-encoder error,
      # 10 start poses, c_max = 20.
      scenario:
        name: replica_d
        scene: ../../scenes/replica_d.yaml
        robot: ../../robots/climber.urdf
        base: floor_before_manhole
        c_max: 20
        stop_on: [tunnel, manhole]
        seed: 1
        sensor:
          noise: ../noise/structured_light.yaml
          encoder_error_deg: 0.5   # see lab_c.yaml
        map:
          resolution: 0.02
        prior_free:
          # m around the body at the start: about what one 10 degree step moves the middle links
          # (0.02 m at the base turret, 0.2 m at the hand); it got there by such moves
          start_margin: 0.1
          swept_from_default_pose: true
          boxes:
            - {min: [0.0, -0.25, 0.06], max: [1.9, 0.25, 1.0]}
        exploration:
          delta_q_deg: 10
          objective: manhole      # g_m: the manhole alignment case
        # How the start poses are made (src/experiment/start_protocol.h): the paper's protocol as far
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

  started_utc: 2026-12-20T01:28:03Z
  wall_time_s: 110.801222976
  peak_memory_mib: 520.94140625

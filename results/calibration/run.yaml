# How this run was made; written last: a folder with run.yaml holds a finished run
run:
  name: Start protocol calibration
  config: configs/calibration.yaml
  seed: 1
  shard: 0/1
  trials_in_shard: 480
  trials_run_now: 480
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
    # Calibration of the near_feature start protocol's k. The paper does not say how its start poses
    # were made. Of its numbers only RAND's depend on the starts alone (RAND has no objective), so its
    # mean on map a, 9.8 scans, measures how far the paper's starts were from a view that detects the
    # tunnel. The rule, fixed before any run of SFNN, NN or NNB at this protocol: the smallest k at
    # which RAND's mean scans on map a reach 9.8, that mean read through its monotone fit over k
    # (isotonic regression); that k is then used on every map (configs/scenarios/*.yaml state it).
    #
    # Why 60 starts per k and the monotone fit: RAND's scans over a start have an SD of about 7.5, so
    # a mean over the paper's 20 starts has a standard error of 1.7 scans, more than the mean moves
    # from one k to the next. Over 20 starts the means for k = 1 to 4 were 9.9, 7.8, 8.8 and 10.8:
    # the first to reach 9.8 would be k = 1 by 0.1 scans, the monotone fit's k = 4. Over 60 starts
    # they are 9.0, 9.8, 10.6 and 12.2, and both readings give k = 2.
    #
    #   sfnn-bench run configs/calibration.yaml --out results/calibration   # about 4 minutes
    experiment:
      name: Start protocol calibration
      seed: 1
      maps:
        - {scenario: scenarios/tunnel_a.yaml, paper: a, label: tunnel_a_k1, set: {starts.count: 60, starts.near_feature.steps: 1, starts.difficulty_depth: 0}}
        - {scenario: scenarios/tunnel_a.yaml, paper: a, label: tunnel_a_k2, set: {starts.count: 60, starts.near_feature.steps: 2, starts.difficulty_depth: 0}}
        - {scenario: scenarios/tunnel_a.yaml, paper: a, label: tunnel_a_k3, set: {starts.count: 60, starts.near_feature.steps: 3, starts.difficulty_depth: 0}}
        - {scenario: scenarios/tunnel_a.yaml, paper: a, label: tunnel_a_k4, set: {starts.count: 60, starts.near_feature.steps: 4, starts.difficulty_depth: 0}}
        - {scenario: scenarios/tunnel_a.yaml, paper: a, label: tunnel_a_k5, set: {starts.count: 60, starts.near_feature.steps: 5, starts.difficulty_depth: 0}}
        - {scenario: scenarios/tunnel_a.yaml, paper: a, label: tunnel_a_k6, set: {starts.count: 60, starts.near_feature.steps: 6, starts.difficulty_depth: 0}}
        - {scenario: scenarios/tunnel_a.yaml, paper: a, label: tunnel_a_k7, set: {starts.count: 60, starts.near_feature.steps: 7, starts.difficulty_depth: 0}}
        - {scenario: scenarios/tunnel_a.yaml, paper: a, label: tunnel_a_k8, set: {starts.count: 60, starts.near_feature.steps: 8, starts.difficulty_depth: 0}}
      strategies: [rand]
      baseline: rand
      paper_table: ../results/paper_table2.csv
      reports: [calibration]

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

  started_utc: 2026-12-20T01:16:07Z
  wall_time_s: 244.375396193
  peak_memory_mib: 466.234375

# How this run was made; written last: a folder with run.yaml holds a finished run
run:
  name: Fidelity study
  config: configs/fidelity.yaml
  seed: 1
  shard: 0/1
  trials_in_shard: 1880
  trials_run_now: 1880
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
    # The fidelity study: Table II as a function of how far the starts are from a detecting view (the
    # paper's "starting poses that are sufficiently close"), and each reading the paper leaves open as
    # a factor, one at a time against its default, paired on the same starts.
    #
    # The difficulty curve: every strategy on maps a and b from near_feature starts with k = 1, 2, 4,
    # 8 and 16 (k Algorithm 1 moves from a detecting view; k = 2 is the headline protocol, the
    # scenarios' own) and from uniform starts, each start's difficulty measured (the fewest moves to
    # a detecting view, up to 2). difficulty.csv: success rate and mean scans with 95 % bootstrap
    # intervals per map, k and strategy; scripts/plot_fidelity.py draws difficulty.png.
    #
    # The factors run at the headline protocol (k = 2) on maps a and b; factors.md ranks them.
    #
    #   sfnn-bench run configs/fidelity.yaml --out results/fidelity    # about 15 minutes on 2 cores
    experiment:
      name: Fidelity study
      seed: 1
      maps:
        - {scenario: scenarios/tunnel_a.yaml, paper: a, label: tunnel_a_k1, set: {starts.near_feature.steps: 1}}
        - {scenario: scenarios/tunnel_a.yaml, paper: a}
        - {scenario: scenarios/tunnel_a.yaml, paper: a, label: tunnel_a_k4, set: {starts.near_feature.steps: 4}}
        - {scenario: scenarios/tunnel_a.yaml, paper: a, label: tunnel_a_k8, set: {starts.near_feature.steps: 8}}
        - {scenario: scenarios/tunnel_a.yaml, paper: a, label: tunnel_a_k16, set: {starts.near_feature.steps: 16}}
        - {scenario: scenarios/tunnel_a.yaml, paper: a, label: tunnel_a_uniform, set: {starts.protocol: uniform}}
        - {scenario: scenarios/girder_b.yaml, paper: b, label: girder_b_k1, set: {starts.near_feature.steps: 1}}
        - {scenario: scenarios/girder_b.yaml, paper: b}
        - {scenario: scenarios/girder_b.yaml, paper: b, label: girder_b_k4, set: {starts.near_feature.steps: 4}}
        - {scenario: scenarios/girder_b.yaml, paper: b, label: girder_b_k8, set: {starts.near_feature.steps: 8}}
        - {scenario: scenarios/girder_b.yaml, paper: b, label: girder_b_k16, set: {starts.near_feature.steps: 16}}
        - {scenario: scenarios/girder_b.yaml, paper: b, label: girder_b_uniform, set: {starts.protocol: uniform}}
      strategies: [sfnn, rand, nn, nnb, sampled_nbv]
      baseline: sfnn
      paper_table: ../results/paper_table2.csv
      reports: [difficulty, factors]
      factors:
        maps: [tunnel_a, girder_b]      # the headline protocol, k = 2
        strategies: [sfnn, nn]
        list:
          - name: unknown_space
            default: "eq. 13 counts every cell no scan has seen as an obstacle (the paper's 'all known obstacle, and unknown voxels')"
            levels:
              - name: observed_region
                reading: "only unknown cells inside some scan's field of view (to the far range) block; the rest count as free"
                set: {exploration.safety.unknown_cells: observed_region}
              - name: walked_corridor
                reading: "a larger stated prior: the tunnel's whole cross-section from its open start to the base is known free (the robot walked in along it)"
                set: {prior_free.walked_corridor: true}
          - name: plane_set
            default: "the objective reads the latest scan's planes (Sec. II-B: 'provided with the latest plane set')"
            strategies: [sfnn]
            levels:
              - name: merged
                reading: "the planes of every scan so far, merged in the map frame by the coplanar rule (Fig. 3: the scan 'is used to update the map and provide a plane set')"
                set: {exploration.plane_set: merged}
          - name: ties
            default: "strict >, the first candidate in Algorithm 1's order wins a tie"
            levels:
              - name: view_change
                reading: "scores within 2 % of the best tie (the plane areas' measurement error), and the tie goes to the move that changes the view most"
                set: {exploration.ties.rule: view_change}
          - name: nnb_backtrack
            default: "NNB backtracks when no neighbour would gain 1 % of a blind scan's unknown cells"
            strategies: [nnb]
            levels:
              - name: no_option
                reading: "it backtracks only when no neighbour would see any unknown cell ('if no good option is found' read as no option at all)"
                set: {exploration.gain.min_gain_fraction: 0}
              - name: ten_percent
                reading: "it backtracks when no neighbour would gain 10 % of a blind scan"
                set: {exploration.gain.min_gain_fraction: 0.1}
          - name: eq7
            default: "eq. 7 as its sentence reads it: 1 head-on, falling to 0 at 45 degrees and staying 0"
            strategies: [sfnn]
            levels:
              - name: printed
                reading: "eq. 7 as printed, |acos(|n_c . n|) - pi/4| / (pi/4): 1 again at 90 degrees"
                set: {exploration.objectives.manhole.eq7: printed}
          - name: eq8_10
            default: "eq. 8-10 as their sentences read them: d2 the camera's distance from the plane, eq. 10 the distance of p_mc from the centre ray"
            strategies: [sfnn]
            levels:
              - name: printed
                reading: "eq. 8-10 as printed: d2 = 1 - (n . (p_c - p) - d*), peaking at 1 m whatever d*; eq. 10 = 1 - ||p_c - p_mc||"
                set: {exploration.objectives.manhole.eq8_10: printed}
          - name: early_end
            default: "a trial that ends early with no candidate left counts c_max (it found nothing within c_max)"
            levels:
              - name: scans_taken
                reading: "it counts the scans it took"
                count_no_candidate_as: scans
          - name: camera_mount
            default: "fTc on the hand's roll axis, looking along it: a move of joint 7 leaves n_c unchanged"
            levels:
              - name: tilted
                reading: "the camera tilted 22.5 degrees off that axis (robots/climber_tilted_camera.yaml), so that a roll turns the view"
                set: {robot_config: ../robots/climber_tilted_camera.yaml}
          - name: delta_q
            default: "the paper's 10 degree step"
            levels:
              - {name: dq5, reading: "5 degrees", set: {exploration.delta_q_deg: 5}}
              - {name: dq15, reading: "15 degrees", set: {exploration.delta_q_deg: 15}}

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

  started_utc: 2026-12-20T01:02:34Z
  wall_time_s: 809.37139976
  peak_memory_mib: 597.70703125

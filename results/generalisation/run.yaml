# How this run was made; written last: a folder with run.yaml holds a finished run
run:
  name: Generalisation over drawn girders
  config: configs/generalisation.yaml
  seed: 1
  shard: 0/1
  trials_in_shard: 900
  trials_run_now: 900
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
    # Generalisation: the headline Table II's strategies on girders none of them was written for, 30
    # drawn like the paper's map (b) and 30 like its map (a), from the paper's start protocol
    # (near_feature, the same k = 2 as configs/table2.yaml's headline, by the same rule). Each map is
    # a family (families/*.yaml): scene I is drawn from the family's own stream (its seed, I) and run
    # under the family's scenario (configs/scenarios/*_like.yaml: map (b)'s or map (a)'s keys with the
    # walk in placed by the scene), 3 starts on each scene. table2.md and summary.csv pool each family
    # over its scenes, with 95 % intervals by a two-level bootstrap (scenes, then starts) and the share
    # of the variance between scenes.
    #
    #   sfnn-bench run configs/generalisation.yaml --out results/generalisation
    experiment:
      name: Generalisation over drawn girders
      seed: 1
      maps:
        - {family: ../families/tunnel_a_like.yaml, scenes: 30, starts: 3, scenario: scenarios/tunnel_a_like.yaml, paper: a}
        - {family: ../families/girder_b_like.yaml, scenes: 30, starts: 3, scenario: scenarios/girder_b_like.yaml, paper: b}
      strategies: [sfnn, rand, nn, nnb, sampled_nbv]
      baseline: sfnn
      paper_table: ../results/paper_table2.csv

  scenarios_as_run:
    configs/scenarios/tunnel_a_like.yaml: |
      # The scenario every tunnel drawn from families/tunnel_a_like.yaml runs under: map (a)'s
      # (tunnel_a.yaml) in every key but the scene, the base and the walk in. A run's family map
      # (`{family: ../families/tunnel_a_like.yaml, scenes: N, scenario: scenarios/tunnel_a_like.yaml}`)
      # replaces `scene:` with scene I of the family for I = 0 .. N - 1; alone, this file runs on
      # scene 0.
      scenario:
        name: tunnel_a_like
        scene: ../../families/tunnel_a_like.yaml#0
        robot: ../../robots/climber.urdf
        # no `base:`: each drawn scene's own, on the floor's centre line
        c_max: 20
        stop_on: [tunnel]
        seed: 1
        sensor:
          noise: none
        map:
          resolution: 0.02
        # As tunnel_a.yaml's, the walk in placed by each scene's tunnel and base (see
        # girder_b_like.yaml; on tunnel_a, the same box as tunnel_a.yaml's).
        prior_free:
          start_margin: 0.1
          swept_from_default_pose: true
          walked_path: {width: 0.5, bottom: 0.06, top: 1.0, past_base: 0.3}
        exploration:
          delta_q_deg: 10
          objective: tunnel
        starts:
          protocol: near_feature
          count: 20
          near_feature: {steps: 2}
          difficulty_depth: 2

    configs/scenarios/girder_b_like.yaml: |
      # The scenario every girder drawn from families/girder_b_like.yaml runs under: map (b)'s
      # (girder_b.yaml) in every key but the scene, the base and the walk in. A run's family map
      # (`{family: ../families/girder_b_like.yaml, scenes: N, scenario: scenarios/girder_b_like.yaml}`)
      # replaces `scene:` with scene I of the family for I = 0 .. N - 1; alone, this file runs on
      # scene 0 (`sfnn-bench explore --scenario configs/scenarios/girder_b_like.yaml`).
      scenario:
        name: girder_b_like
        scene: ../../families/girder_b_like.yaml#0
        robot: ../../robots/climber.urdf
        # no `base:`: each drawn scene's own, on the floor's centre line before its first plate
        c_max: 20
        stop_on: [tunnel, manhole]
        seed: 1
        sensor:
          noise: none
        map:
          resolution: 0.02
        # What the robot knows is free before its first scan, as girder_b.yaml says, with the walk in
        # placed by each scene's tunnel and base instead of a fixed box: along the floor's centre line
        # from the open start to 0.3 m past the base, 0.5 m wide, 0.06-1.0 m above the floor (on
        # girder_b, the same box as girder_b.yaml's).
        prior_free:
          start_margin: 0.1
          swept_from_default_pose: true
          walked_path: {width: 0.5, bottom: 0.06, top: 1.0, past_base: 0.3}
        exploration:
          delta_q_deg: 10
          objective: tunnel_then_manhole
        # The paper's start protocol at girder_b.yaml's k (configs/calibration.yaml's rule, from RAND
        # on map a): the scenes differ, the protocol does not.
        starts:
          protocol: near_feature
          count: 20
          near_feature: {steps: 2}
          difficulty_depth: 2

  started_utc: 2026-12-20T01:20:13Z
  wall_time_s: 465.688144081
  peak_memory_mib: 815.88671875

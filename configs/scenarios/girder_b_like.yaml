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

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
  # The paper's start protocol at tunnel_a.yaml's k (configs/calibration.yaml's rule, from RAND
  # on map a): the scenes differ, the protocol does not.
  starts:
    protocol: near_feature
    count: 20
    near_feature: {steps: 2}
    difficulty_depth: 2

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

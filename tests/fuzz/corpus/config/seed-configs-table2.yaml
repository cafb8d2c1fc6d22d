# The paper's Table II: scans until the tunnel or manhole is detected, per strategy and map.
# Experiment 1 on maps a and b (ideal sensor, 20 starts each) and an emulation of Experiment 2 on
# maps c and d (structured-light noise and joint-encoder error, 10 starts each), c_max = 20, as
# the scenario files say. Every strategy runs on every map from the same start poses; the paper
# ran only SFNN on c and d (N/A in its table). sampled_nbv is a baseline beyond the paper's.
#
#   sfnn-bench run configs/table2.yaml --out results/table2
experiment:
  name: Table II
  seed: 1
  maps:
    - {scenario: scenarios/tunnel_a.yaml, paper: a}
    - {scenario: scenarios/girder_b.yaml, paper: b}
    - {scenario: scenarios/lab_c.yaml, paper: c}
    - {scenario: scenarios/replica_d.yaml, paper: d}
  strategies: [sfnn, rand, nn, nnb, sampled_nbv]
  baseline: sfnn          # table2.md tests every other strategy against it
  paper_table: ../results/paper_table2.csv

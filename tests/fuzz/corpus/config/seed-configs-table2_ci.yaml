# A reduced Table II for CI: every strategy from the first 8 start poses of maps a and b and the
# first 3 of c and d (110 trials, under two minutes on 2 cores). Its trials are the full run's
# (configs/table2.yaml) trial for trial: a trial's seed depends on the map, start and strategy,
# not on how many starts run. scripts/ci_table2.sh runs it and checks configs/thresholds.yaml.
experiment:
  name: Table II (CI, 8 starts on a and b, 3 on c and d)
  seed: 1
  maps:
    - {scenario: scenarios/tunnel_a.yaml, paper: a, starts: 8}
    - {scenario: scenarios/girder_b.yaml, paper: b, starts: 8}
    - {scenario: scenarios/lab_c.yaml, paper: c, starts: 3}
    - {scenario: scenarios/replica_d.yaml, paper: d, starts: 3}
  strategies: [sfnn, rand, nn, nnb, sampled_nbv]
  baseline: sfnn
  paper_table: ../results/paper_table2.csv

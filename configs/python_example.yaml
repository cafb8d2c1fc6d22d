# A strategy written in Python beside the paper's four: examples/frontier_sfnn.py (SFNN's
# objective weighted by NN's information gain) on the headline Table II's maps and starts (the
# paper's start protocol, configs/table2.yaml's `paper` table), the same seed, so each of its
# trials pairs with the built-in strategies' trials from the same start.
#
#   sfnn-bench run configs/python_example.yaml --out results/python_example
experiment:
  name: A Python strategy beside the paper's four
  seed: 1
  maps:
    - {scenario: scenarios/tunnel_a.yaml, paper: a}
    - {scenario: scenarios/girder_b.yaml, paper: b}
    - {scenario: scenarios/lab_c.yaml, paper: c}
    - {scenario: scenarios/replica_d.yaml, paper: d}
  strategies: [sfnn, rand, nn, nnb, "python:../examples/frontier_sfnn.py:choose"]
  baseline: sfnn
  paper_table: ../results/paper_table2.csv

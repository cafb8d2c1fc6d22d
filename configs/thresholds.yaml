# Regression thresholds, checked by `sfnn-bench check RUN_DIR --thresholds configs/thresholds.yaml`
# on the reduced Table II of CI (configs/table2_ci.yaml: the headline protocol's first 8 starts on
# maps a and b, 3 on c and d). configs/thresholds_full.yaml holds the bounds of the full run.
#
# Its trials are the full run's (results/table2/) for those starts, so each bound is set from the
# full run's values on them, with a margin of about one trial: a trial that flips between found and
# not (another machine's floating point can move a depth image in its last bits, and a plane fit
# with it) moves a success rate on 8 starts by 1/8 and a mean by up to (20 - its scans) / 8, at
# most 2.4 scans. A real regression moves several trials and fails; one flipped trial does not.
#
# No bound here is on time: a test's wall time depends on the machine and on what else runs on it
# (a step_ms bound of 3x the development machine's mean failed once under a concurrent build).
# Speed is measured by bench/ (docs/PERFORMANCE.md); `step_ms` stays a metric for a user's own
# thresholds (configs/thresholds_full.yaml bounds the reference run's).
thresholds:
  - name: the robot never touches the steel or itself (ground-truth audit)
    metric: collisions
    max: 0              # none in the 600 trials of the full run: any collision is a regression
  - name: no detection the ground truth calls wrong
    metric: false_detections
    max: 0              # none in the full run
  - name: SFNN finds the feature on maps a and b
    metric: success_rate
    maps: [tunnel_a, girder_b]
    strategy: sfnn
    min: 0.93           # 16 of these 16 trials in the full run; less one trial (15/16)
  - name: SFNN needs at least 1 scan fewer than RAND on map a
    metric: mean_scans
    map: tunnel_a
    strategy: sfnn
    at_most_strategy: rand
    margin: -1          # 2.0 against 5.5 here (2.7 against 7.8 on all 20, p = 0.0005); the
                        # 3.5 lead less one trial
  - name: SFNN needs at least 6 scans fewer than RAND on map b
    metric: mean_scans
    map: girder_b
    strategy: sfnn
    at_most_strategy: rand
    margin: -6          # 3.1 against 12.1 here (4.2 against 14.2 on all 20, p = 0.0002); the
                        # 9.0 lead less one trial
  - name: SFNN needs no more scans than NN on maps a and b, but for one trial
    metric: mean_scans
    maps: [tunnel_a, girder_b]
    strategy: sfnn
    at_most_strategy: nn
    margin: 1.2         # 2.6 against 2.6 here (3.4 against 3.3 on all 40, not significant): the
                        # two are at parity at this protocol; one trial on 16 moves a mean by 1.2
  - name: the sampled NBV baseline finds the feature on map a
    metric: success_rate
    map: tunnel_a
    strategy: sampled_nbv
    min: 0.62           # 6 of 8 here (14 of 20 on all); less one trial

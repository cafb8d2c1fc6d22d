# Regression thresholds, checked by `sfnn-bench check RUN_DIR --thresholds configs/thresholds.yaml`
# on the reduced Table II of CI (configs/table2_ci.yaml: 8 starts on maps a and b, 3 on c and d).
#
# Its trials are the full run's (results/table2/) for those starts, so each bound is set from the
# full run's values on them, with a margin of about one trial: a trial that flips between found and
# not (another machine's floating point can move a depth image in its last bits, and a plane fit
# with it) moves a success rate on 8 starts by 1/8 and a mean by up to (20 - its scans) / 8, at
# most 2.4 scans. A real regression moves several trials and fails; one flipped trial does not.
thresholds:
  - name: the robot never touches the steel or itself (ground-truth audit)
    metric: collisions
    max: 0              # none in the 300 trials of the full run: any collision is a regression
  - name: no detection the ground truth calls wrong
    metric: false_detections
    max: 0              # none in the full run
  - name: SFNN finds the feature on maps a and b
    metric: success_rate
    maps: [tunnel_a, girder_b]
    strategy: sfnn
    min: 0.56           # 10 of these 16 trials (0.625) in the full run; less one trial (9/16)
  - name: SFNN needs at least 5 scans fewer than RAND on map a
    metric: mean_scans
    map: tunnel_a
    strategy: sfnn
    at_most_strategy: rand
    margin: -5          # 9.8 against 17.5 here (14.5 against 19.0 on all 20 starts, p = 0.008);
                        # the 7.7 lead less one trial
  - name: SFNN needs at least 3 scans fewer than RAND on map b
    metric: mean_scans
    map: girder_b
    strategy: sfnn
    at_most_strategy: rand
    margin: -3          # 14.9 against 20.0 here (17.0 against 20.0 on all 20, p = 0.03); the
                        # 5.1 lead less one trial
  - name: SFNN needs no more scans than NN on map a
    metric: mean_scans
    map: tunnel_a
    strategy: sfnn
    at_most_strategy: nn
    margin: 0           # 9.8 against 13.4 here (14.5 against 16.4 on all 20, not significant,
                        # p = 0.2); on b, c and d NN is as good or better, so no bound there
  - name: the sampled NBV baseline finds the feature on map a
    metric: success_rate
    map: tunnel_a
    strategy: sampled_nbv
    min: 0.87           # 8 of 8 here (19 of 20 on all); less one trial
  - name: a step's budget (every stage, one thread per trial)
    metric: step_ms
    max: 300            # 82 ms mean in the full run on the 2-core development machine (two
                        # trials at once); 3x for slower CI machines, still under the paper's
                        # 400-600 ms for SFNN's choice alone

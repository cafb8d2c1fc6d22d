# How this run was made; written last: a folder with run.yaml holds a finished run
run:
  name: SFNN objective ablation
  config: configs/ablation_objective.yaml
  seed: 1
  shard: 0/1
  trials_in_shard: 90
  trials_run_now: 90
  threads: 2
  commit: 1ee8becc7d55994a2862c59e4fbf0264bfb25eb3
  host: vm
  cpu: AMD EPYC
  cores: 2
  started_utc: 2026-12-16T05:17:01Z
  wall_time_s: 43.044425056
  peak_memory_mib: 719.98046875

# How this run was made; written last: a folder with run.yaml holds a finished run
run:
  name: SFNN joint step ablation
  config: configs/ablation_dq.yaml
  seed: 1
  shard: 0/1
  trials_in_shard: 180
  trials_run_now: 180
  threads: 2
  commit: 1ee8becc7d55994a2862c59e4fbf0264bfb25eb3
  host: vm
  cpu: AMD EPYC
  cores: 2
  started_utc: 2026-12-16T05:15:36Z
  wall_time_s: 82.642631353
  peak_memory_mib: 1079.046875

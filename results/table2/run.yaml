# How this run was made; written last: a folder with run.yaml holds a finished run
run:
  name: Table II
  config: configs/table2.yaml
  seed: 1
  shard: 0/1
  trials_in_shard: 300
  trials_run_now: 300
  threads: 2
  commit: 1ee8becc7d55994a2862c59e4fbf0264bfb25eb3
  host: vm
  cpu: AMD EPYC
  cores: 2
  started_utc: 2026-12-16T05:12:19Z
  wall_time_s: 194.401614284
  peak_memory_mib: 520.125

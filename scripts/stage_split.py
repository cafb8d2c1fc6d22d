#!/usr/bin/env python3
"""Where a run's time went: wall time and peak memory (run.yaml) and the trials' time by stage
(timing.csv), as a Markdown table for docs/PERFORMANCE.md.

  scripts/stage_split.py RUN_DIR

Stage times are each step's wall-clock milliseconds summed over every trial, and the starts' draws
and difficulty searches summed over every start (timing.csv's rows with no strategy): with T
threads the work runs T at a time, so they add up to at most T x the wall time; the rest is
set-up outside them (loading scenarios, each trial's prior map) and writing files.
"""
import os
import sys

from run_files import STAGES, read_csv

START_STAGES = ["start_draw_ms", "difficulty_ms"]


def run_yaml_value(text, key):
    for line in text.splitlines():
        if line.strip().startswith(key + ":"):
            return line.split(":", 1)[1].strip()
    raise SystemExit(f"stage_split.py: no '{key}' in run.yaml")


def main():
    if len(sys.argv) != 2:
        raise SystemExit(__doc__)
    run = sys.argv[1]
    for name in ("run.yaml", "timing.csv"):
        if not os.path.exists(os.path.join(run, name)):
            raise SystemExit(f"stage_split.py: {os.path.join(run, name)}: no such file (expected a "
                             "finished run folder of sfnn-bench run)")
    text = open(os.path.join(run, "run.yaml")).read()
    wall = float(run_yaml_value(text, "wall_time_s"))
    threads = int(run_yaml_value(text, "threads"))
    memory = float(run_yaml_value(text, "peak_memory_mib"))
    rows = read_csv(os.path.join(run, "timing.csv"))
    trial_rows = [r for r in rows if r["strategy"]]
    start_rows = [r for r in rows if not r["strategy"]]
    seconds = {s: sum(float(r[s] or 0) for r in trial_rows) / 1000 for s in STAGES}
    for s in START_STAGES:
        seconds[s] = sum(float(r.get(s) or 0) for r in start_rows) / 1000
    budget = wall * threads
    outside = budget - sum(seconds.values())
    print(f"wall time {wall:.0f} s on {threads} threads, peak memory {memory:.0f} MiB, "
          f"{len(trial_rows)} scans, {len(start_rows)} starts\n")
    print("| stage | thread-seconds | share of threads x wall |")
    print("|---|---|---|")
    names = {"start_draw_ms": "the starts' draws", "difficulty_ms": "the starts' difficulty searches"}
    for s in START_STAGES + STAGES:
        name = names.get(s, s[:-3])
        print(f"| {name} | {seconds[s]:.1f} | {100 * seconds[s] / budget:.0f} % |")
    print(f"| set-up and files (the rest) | {outside:.1f} | {100 * outside / budget:.0f} % |")


if __name__ == "__main__":
    main()

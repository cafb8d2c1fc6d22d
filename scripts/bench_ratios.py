#!/usr/bin/env python3
"""Ratios between benchmarks of one Google Benchmark JSON report, from the medians of repeated,
interleaved runs. Used for docs/PERFORMANCE.md:

  build/bin/bench/depth_camera --benchmark_repetitions=9 --benchmark_min_time=0.3 \
      --benchmark_enable_random_interleaving=true --benchmark_format=json > /tmp/camera.json
  scripts/bench_ratios.py /tmp/camera.json
"""
import json
import statistics
import sys


def medians(report):
    runs = {}
    for b in report["benchmarks"]:
        if b.get("run_type") != "iteration":
            continue
        runs.setdefault(b["run_name"], []).append(b["real_time"])
    return {name: statistics.median(times) for name, times in runs.items()}


def main():
    report = json.load(open(sys.argv[1]))
    m = medians(report)
    for name, t in sorted(m.items()):
        print(f"{name:55s} {t:9.3f} ms")
    print()
    for scene in (0, 1):
        bullet = m.get(f"BM_BulletRayTest/scene:{scene}/real_time")
        for threads in (1, 2):
            ours = m.get(f"BM_ProjectCamera/scene:{scene}/threads:{threads}/real_time")
            raw = m.get(f"BM_RawEmbreeIntersect16/scene:{scene}/threads:{threads}/real_time")
            if ours and raw:
                line = f"scene {scene}, {threads} thread(s): camera / raw Embree throughput = {raw / ours:.2f}"
                if bullet:
                    line += f", camera / Bullet = {bullet / ours:.1f}x"
                print(line)


if __name__ == "__main__":
    main()

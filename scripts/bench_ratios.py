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


# Figures with a target on the 2-core machine (docs/PERFORMANCE.md): (benchmark, at most ms).
TARGETS = {
    "BM_IntegrateScan/1/2": 5.0,
    "BM_SfnnStep": 2.0,
    "BM_NnStep": 20.0,
    "BM_SampledNbvStep/0": 15.0,  # a map of a few scans: every motion blocked
    "BM_SampledNbvStep/1": 15.0,  # an explored map
}
# Stage counters of bench/frame's BM_Frame, ms per frame on one thread: (counter, at most ms).
FRAME_TARGETS = {
    "frame_ms": 25.0,
    "render_ms": None,
    "perception_ms": 5.0,
    "normals_ms": None,
    "planes_ms": None,
    "detection_ms": 1.0,
    "mapping_ms": 5.0,
}
# Ratios against the anchor in the same run: (what, anchor, ours, at least).
RATIOS = [
    ("the frame's render / raw Embree rtcIntersect16 packets, throughput, one thread",
     "BM_RawEmbreeFrame", "BM_FrameRender", 0.95),
    ("OctoMap insertPointCloud / the project's map, a trial's scans, one thread",
     "BM_OctoMapFrame/iterations:1", "BM_FrameMapping", 25.0),
    ("OctoMap insertPointCloud / the project's map, ray stride 2, 1 thread",
     "BM_OctoMapInsertPointCloud/2/0/iterations:3", "BM_IntegrateScan/1/2", 25.0),
    ("OctoMap insertPointCloud discretized (as the project's map) / the project's map, stride 2",
     "BM_OctoMapInsertPointCloud/2/1/iterations:3", "BM_IntegrateScan/1/2", None),
    ("sampled draws, the whole verdict / the first blocking cell",
     "BM_SampledDraws/0", "BM_SampledDraws/1", None),
    ("a step on the 10 m tunnel / on the 200 m tunnel (the map block-sparse)",
     "BM_LongTunnelStep/10", "BM_LongTunnelStep/200", 0.9),
    ("a trial in C++ / the same trial stepped from Python (binding at most 5 %)",
     "BM_TrialInCpp", "BM_TrialFromPython", 1 / 1.05),
]


def main():
    report = json.load(open(sys.argv[1]))
    m = medians(report)
    for name, t in sorted(m.items()):
        target = TARGETS.get(name)
        note = ""
        if target is not None:
            note = f"   target at most {target:g} ms: {'met' if t <= target else 'missed'}"
        print(f"{name:55s} {t:9.3f} ms{note}")
    frames = [b for b in report["benchmarks"]
              if b.get("run_type") == "iteration" and b["run_name"] == "BM_Frame"]
    if frames:
        print(f"\nBM_Frame, ms per frame (median of {len(frames)}), {frames[0].get('label', '')}:")
        for counter, target in FRAME_TARGETS.items():
            t = statistics.median(b[counter] for b in frames)
            note = ""
            if target is not None:
                note = f"   target at most {target:g} ms: {'met' if t <= target else 'missed'}"
            print(f"  {counter:20s} {t:8.2f}{note}")
    print()
    for what, anchor, ours, least in RATIOS:
        if anchor in m and ours in m:
            ratio = m[anchor] / m[ours]
            note = f"   target at least {least:.3g}x: {'met' if ratio >= least else 'missed'}" if least else ""
            print(f"{what}: {ratio:.3g}x{note}")
    scans = next((b["scans"] for b in report["benchmarks"] if b["run_name"] == "BM_TrialInCpp"), 0)
    if scans and "BM_ObservationToPython" in m:
        step = m["BM_TrialInCpp"] / scans
        print(f"one step's observation to Python: {m['BM_ObservationToPython']:.2f} ms, "
              f"{100 * m['BM_ObservationToPython'] / step:.1f} % of a C++ step ({step:.1f} ms)")
    for b in report["benchmarks"]:
        if b.get("run_type") == "iteration" and b.get("repetition_index", 0) == 0 and "map_MB" in b:
            print(f"{b['run_name']}: map {b['map_MB']:.1f} MB (dense {b['dense_MB']:.0f} MB), "
                  f"{b['blocks']:.0f} blocks, trial set-up {b['setup_ms']:.0f} ms, "
                  f"the scene's truth {b['truth_ms']:.0f} ms")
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

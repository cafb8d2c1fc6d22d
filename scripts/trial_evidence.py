#!/usr/bin/env python3
"""Per-trial evidence of a run folder of `sfnn-bench run`: why trials ended the way they did.

Reads trials.csv and steps.csv (and the ground-truth columns the runner scores each scan with,
which no strategy sees) and writes RUN_DIR/evidence.md:

  - per map and strategy: trials, found, how the rest ended (c_max, no_candidate), and of those
    that did not find the feature, how many had it in view at some scan (a detection miss) and
    how many never did (an exploration miss);
  - what the moves were: the camera's travel and turn per step, the share of steps that only
    rolled the camera about its own axis (joint 7 alone: the image turns, the view does not),
    scans with no plane at all, and why candidates were rejected;
  - one line per trial that did not find the feature, for the baseline strategy.

  scripts/trial_evidence.py RUN_DIR [--strategy sfnn]
"""
import argparse
import collections
import math
import os

from run_files import ordered, read_csv


def vec(row, prefix):
    return [float(row[prefix + axis]) for axis in ("x", "y", "z")]


def angle_deg(a, b):
    dot = sum(x * y for x, y in zip(a, b))
    na = math.sqrt(sum(x * x for x in a))
    nb = math.sqrt(sum(x * x for x in b))
    return math.degrees(math.acos(max(-1.0, min(1.0, dot / (na * nb)))))


class Trial:
    """One trial's steps, reduced to the facts the report needs."""

    def __init__(self, record, steps):
        self.record = record
        self.steps = steps
        joints = sorted(k for k in steps[0] if k.startswith("q") and k.endswith("_deg"))
        self.travel = []  # camera centre travel per move, m
        self.turn = []  # optical axis turn per move, degrees
        self.roll_only = 0  # moves that changed the last joint alone
        for before, after in zip(steps, steps[1:]):
            p0, p1 = vec(before, "camera_"), vec(after, "camera_")
            self.travel.append(math.dist(p0, p1))
            self.turn.append(angle_deg(vec(before, "forward_"), vec(after, "forward_")))
            moved = [j for j in joints if abs(float(before[j]) - float(after[j])) > 1e-6]
            self.roll_only += moved == [joints[-1]]
        self.planeless = sum(int(s["planes"]) == 0 for s in steps)
        self.max_planes = max(int(s["planes"]) for s in steps)
        self.tunnel_seen = [int(s["scan"]) for s in steps if s["tunnel_visible"] == "1"]
        self.manhole_seen = [int(s["scan"]) for s in steps if s["manhole_visible"] == "1"]
        self.rejections = collections.Counter()
        for s in steps:
            for key, value in s.items():
                # "chosen" and "safe" (safe, not the best) are not rejections.
                if key.startswith("candidates_") and value and int(value) > 0 and key not in (
                        "candidates_chosen", "candidates_safe"):
                    self.rejections[key[len("candidates_"):]] += int(value)

    @property
    def found(self):
        return self.record["end"] == "found"

    @property
    def in_view(self):
        return bool(self.tunnel_seen or self.manhole_seen)


def load(run_dir):
    records = read_csv(os.path.join(run_dir, "trials.csv"))
    by_trial = collections.defaultdict(list)
    for s in read_csv(os.path.join(run_dir, "steps.csv")):
        by_trial[(s["map"], s["strategy"], s["start"])].append(s)
    trials = []
    for r in records:
        steps = sorted(by_trial[(r["map"], r["strategy"], r["start"])], key=lambda s: int(s["scan"]))
        trials.append(Trial(r, steps))
    return trials


def mean(values):
    return sum(values) / len(values) if values else float("nan")


def report(trials, focus):
    lines = ["# Per-trial evidence", ""]
    lines.append(
        "Ground truth here is the scoring's, which no strategy sees. *In view*: a scan whose ideal "
        "image held the tunnel (every wall over the detector's minimum area and pixels) or a whole "
        "manhole ring. *Roll-only*: a move of joint 7 alone, which turns the image about the "
        "optical axis without moving or aiming the camera.")
    lines.append("")
    lines.append("| map | strategy | trials | found | not found: in view at some scan / never in "
                 "view | ended c_max / no_candidate | travel per move, m | turn per move, deg | "
                 "roll-only moves | scans with no plane | candidates rejected, by reason |")
    lines.append("|---|---|---|---|---|---|---|---|---|---|---|")
    for m in ordered(t.record["map"] for t in trials):
        for s in ordered(t.record["strategy"] for t in trials):
            group = [t for t in trials if t.record["map"] == m and t.record["strategy"] == s]
            if not group:
                continue
            missed = [t for t in group if not t.found]
            ends = collections.Counter(t.record["end"] for t in missed)
            travel = [x for t in group for x in t.travel]
            turn = [x for t in group for x in t.turn]
            moves = len(travel)
            roll = sum(t.roll_only for t in group)
            scans = sum(len(t.steps) for t in group)
            rejections = collections.Counter()
            for t in group:
                rejections.update(t.rejections)
            top = ", ".join(f"{k} {v}" for k, v in rejections.most_common(4))
            lines.append(
                f"| {m} | {s} | {len(group)} | {len(group) - len(missed)} | "
                f"{sum(t.in_view for t in missed)} / {sum(not t.in_view for t in missed)} | "
                f"{ends['c_max']} / {ends['no_candidate']} | {mean(travel):.3f} | {mean(turn):.1f} | "
                f"{roll}/{moves} | {sum(t.planeless for t in group)}/{scans} | {top} |")
    lines.append("")
    lines.append(f"## {focus}: every trial that did not find the feature")
    lines.append("")
    lines.append("| map | start | q_start (deg) | scans | ended | in view at scans | planes (max) | "
                 "scans with no plane | roll-only moves | camera travel, m |")
    lines.append("|---|---|---|---|---|---|---|---|---|---|")
    # A family map's trials say which of its scenes they ran on (trials.csv's `scene`).
    scenes = collections.defaultdict(set)
    for t in trials:
        scenes[t.record["map"]].add(t.record.get("scene", "0"))
    for t in trials:
        r = t.record
        if r["strategy"] != focus or t.found:
            continue
        seen = sorted(set(t.tunnel_seen + t.manhole_seen))
        where = r["map"] + (f" (scene {r['scene']})" if len(scenes[r["map"]]) > 1 else "")
        lines.append(
            f"| {where} | {r['start']} | {r['q_start_deg'].replace(';', ', ')} | {r['scans']} | "
            f"{r['end']} | {', '.join(str(k + 1) for k in seen) or 'never'} | {t.max_planes} | "
            f"{t.planeless} | {t.roll_only}/{len(t.travel)} | {sum(t.travel):.2f} |")
    lines.append("")
    return "\n".join(lines)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run_dir")
    parser.add_argument("--strategy", default="sfnn", help="the strategy listed trial by trial")
    args = parser.parse_args()
    for name in ("trials.csv", "steps.csv"):
        path = os.path.join(args.run_dir, name)
        if not os.path.exists(path):
            raise SystemExit(f"trial_evidence.py: {path}: no such file (expected a run folder of "
                             "sfnn-bench run)")
    text = report(load(args.run_dir), args.strategy)
    out = os.path.join(args.run_dir, "evidence.md")
    with open(out + ".tmp", "w") as f:
        f.write(text)
    os.replace(out + ".tmp", out)
    print(f"trial_evidence.py: wrote {out}")


if __name__ == "__main__":
    main()

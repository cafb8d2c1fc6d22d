#!/usr/bin/env python3
"""The diff of two runs' results, trial by trial: the trials whose outcome changed (scans, what
was found, how the trial ended, its collisions and false detections), and each map and
strategy's mean scans and successes before and after. For a change of code that changes results
(the speed issue asks for each as a diff of Table II):

  git show HEAD~1:results/table2/trials.csv > /tmp/before.csv
  scripts/trials_diff.py /tmp/before.csv results/table2/trials.csv

Either argument may be a run folder (its trials.csv is read). Exits 0; prints "identical" when
no trial changed.
"""
import os
import signal
import sys
from collections import defaultdict

from run_files import read_csv

KEY = ("map", "scene", "strategy", "start")
OUTCOME = ("scans", "scans_table2", "found", "end", "false_detections", "collisions")


def read(path):
    if os.path.isdir(path):
        path = os.path.join(path, "trials.csv")
    if not os.path.isfile(path):
        sys.exit(f"trials_diff.py: {path}: no such file (expected a trials.csv or a run folder)")
    rows = read_csv(path)
    missing = [c for c in ("map", "strategy", "start") + OUTCOME if rows and c not in rows[0]]
    if missing:
        sys.exit(f"trials_diff.py: {path}: no column {', '.join(missing)} (not a trials.csv?)")
    return {tuple(r.get(k, "0") for k in KEY): r for r in rows}


def means(rows):
    cells = defaultdict(list)
    for r in rows.values():
        cells[(r["map"], r["strategy"])].append(r)
    out = {}
    for cell, rs in cells.items():
        scans = [float(r["scans_table2"]) for r in rs]
        found = sum(r["end"] == "found" for r in rs)
        out[cell] = (sum(scans) / len(scans), found, len(rs))
    return out


def main():
    signal.signal(signal.SIGPIPE, signal.SIG_DFL)  # piped into head: stop quietly
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    before, after = read(sys.argv[1]), read(sys.argv[2])
    if before.keys() != after.keys():
        sys.exit(f"the runs hold different trials: {len(before.keys() - after.keys())} only in "
                 f"the first, {len(after.keys() - before.keys())} only in the second")
    changed = [k for k in sorted(before) if any(before[k][c] != after[k][c] for c in OUTCOME)]
    if not changed:
        print(f"identical: all {len(before)} trials have the same outcome")
        return
    print(f"{len(changed)} of {len(before)} trials changed:\n")
    print("| map | scene | strategy | start | scans before | after | ended before | after |")
    print("|---|---|---|---|---|---|---|---|")
    for k in changed:
        b, a = before[k], after[k]
        print(f"| {k[0]} | {k[1]} | {k[2]} | {k[3]} | {b['scans_table2']} | {a['scans_table2']} | "
              f"{b['end']} {b['found']} | {a['end']} {a['found']} |")
    mb, ma = means(before), means(after)
    moved = [c for c in sorted(mb) if mb[c] != ma[c]]
    print("\n| map | strategy | mean scans before | after | found before | after |")
    print("|---|---|---|---|---|---|")
    for c in moved:
        print(f"| {c[0]} | {c[1]} | {mb[c][0]:.2f} | {ma[c][0]:.2f} | {mb[c][1]}/{mb[c][2]} | "
              f"{ma[c][1]}/{ma[c][2]} |")


if __name__ == "__main__":
    main()

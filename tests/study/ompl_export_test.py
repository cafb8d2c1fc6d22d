#!/usr/bin/env python3
"""`sfnn-bench export --format ompl` feeds OMPL's own ompl_benchmark_statistics (Debian's
ompl-demos), and the SQLite database it makes holds every trial with its scans and outcome.

    tests/study/ompl_export_test.py BUILD/bin/sfnn-bench
"""
import csv
import glob
import os
import sqlite3
import subprocess
import sys
import tempfile

cli = sys.argv[1]
root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
with tempfile.TemporaryDirectory() as tmp:
    config = os.path.join(tmp, "small.yaml")
    with open(config, "w") as f:
        f.write("experiment:\n  name: small\n  seed: 2\n  maps:\n"
                f"    - {{scenario: {root}/configs/scenarios/lab_c.yaml, paper: c, starts: 2}}\n"
                f"    - {{scenario: {root}/configs/scenarios/tunnel_a.yaml, paper: a, starts: 1}}\n"
                "  strategies: [sfnn, nn]\n")
    run = os.path.join(tmp, "run")
    subprocess.run([cli, "-q", "run", config, "--out", run], check=True)
    subprocess.run([cli, "-q", "export", "--format", "ompl", run, "--out", os.path.join(tmp, "ompl", "small.log")],
                   check=True)
    # The folder of --out is made when missing.
    logs = sorted(glob.glob(os.path.join(tmp, "ompl", "small_*.log")))
    assert [os.path.basename(p) for p in logs] == ["small_lab_c.log", "small_tunnel_a.log"], logs
    db = os.path.join(tmp, "small.db")
    subprocess.run(["ompl_benchmark_statistics", *logs, "-d", db], check=True, stdout=subprocess.DEVNULL)
    c = sqlite3.connect(db)
    experiments = dict(c.execute("SELECT name, runcount FROM experiments").fetchall())
    assert experiments == {"lab_c": 2, "tunnel_a": 1}, experiments
    got = sorted(c.execute(
        "SELECT e.name, p.name, r.scans, r.scans_table2, r.solved, r.collisions FROM runs r "
        "JOIN plannerConfigs p ON r.plannerid = p.id JOIN experiments e ON r.experimentid = e.id").fetchall())
    with open(os.path.join(run, "trials.csv"), newline="") as f:
        want = sorted((t["map"], t["strategy"], int(t["scans"]), int(t["scans_table2"]),
                       1 if t["end"] == "found" else 0, int(t["collisions"])) for t in csv.DictReader(f))
    assert got == want, (got, want)
    times = [t for (t,) in c.execute("SELECT time FROM runs")]
    assert all(t > 0 for t in times), times
    print(f"ompl_benchmark_statistics read {len(got)} runs of {len(experiments)} experiments")

"""The examples of examples/ run as the README gives them (with a smaller budget here)."""

import os
import re
import subprocess
import sys

import pandas

from conftest import SOURCE


def test_the_tuning_example_tunes_on_one_map_and_reports_the_held_out_one():
    done = subprocess.run([sys.executable, str(SOURCE / "examples" / "tune_linear_policy.py"),
                           "--draws", "2", "--starts", "2"], capture_output=True, text=True,
                          check=True, env=dict(os.environ))
    out = done.stdout
    draws = [line for line in out.splitlines() if line.startswith("draw ")]
    assert len(draws) == 2 and all(line.endswith("on tunnel_a") for line in draws)
    weights = re.search(r"tuned on tunnel_a \(starts 0-1\): tunnel ([\d.]+), manhole ([\d.]+), "
                        r"gain fraction ([\d.]+)", out)
    assert weights and abs(sum(float(w) ** 2 for w in weights.groups()) - 1) < 1e-2
    for name in ("tuned", "sfnn"):
        line = re.search(rf"held out, girder_b \(starts 0-1\): {name} mean scans ([\d.]+), "
                         r"found (\d)/2", out)
        assert line and 1 <= float(line.group(1)) <= 20


def test_the_frontier_example_runs_as_a_strategy(cli, tmp_path):
    subprocess.run([cli, "-q", "explore", "--scenario",
                    str(SOURCE / "configs" / "scenarios" / "girder_b.yaml"), "--strategy",
                    f"python:{SOURCE}/examples/frontier_sfnn.py:choose", "--start", "0",
                    "--threads", "1", "--out", str(tmp_path)], check=True)
    steps = pandas.read_csv(tmp_path / "steps.csv")
    assert len(steps) >= 2 and steps["score"].iloc[1:].notna().all()  # it records its scores
    assert (steps["move_collision"].iloc[1:] == 0).all()

#!/usr/bin/env python3
"""The map PLY that `explore --save-map` writes opens in Open3D, with the occupied cells the trial
reports and the unknown frontier, in their colours.

    tests/mapping/ply_open3d_test.py BUILD/bin/sfnn-bench
"""
import os
import re
import subprocess
import sys
import tempfile

import numpy as np
import open3d as o3d

cli = sys.argv[1]
root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
with tempfile.TemporaryDirectory() as out:
    subprocess.run([cli, "-q", "explore", "--scenario",
                    os.path.join(root, "configs/scenarios/lab_c.yaml"), "--strategy", "sfnn",
                    "--start", "0", "--save-map", "--threads", "2", "--out", out], check=True)
    cloud = o3d.io.read_point_cloud(os.path.join(out, "map.ply"))
    occupied = int(re.search(r"occupied: (\d+)", open(os.path.join(out, "trial.yaml")).read()).group(1))
    colours = np.asarray(cloud.colors)
    grey = np.all(np.isclose(colours, 160 / 255, atol=1e-3), axis=1)
    orange = np.all(np.isclose(colours, [1.0, 140 / 255, 0.0], atol=1e-3), axis=1)
    points = np.asarray(cloud.points)
    assert cloud.has_colors(), "no colours"
    assert grey.sum() == occupied, f"{grey.sum()} grey points, trial.yaml says {occupied} occupied"
    assert orange.sum() > 0, "no frontier"
    assert grey.sum() + orange.sum() == len(points), "points of neither colour"
    # lab_c is 4 x 1.2 x 1 m: every point lies in it, give or take the 0.2 m margin.
    assert points[:, 0].min() > -0.25 and points[:, 0].max() < 4.25, points[:, 0].min()
    assert np.abs(points[:, 1]).max() < 0.85 and points[:, 2].min() > -0.25, "outside the map"
    print(f"map.ply: {len(points)} points, {occupied} occupied, {orange.sum()} frontier")

#!/usr/bin/env python3
"""scripts/trials_diff.py on hand-made trials.csv files whose diff is known."""
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
HEADER = "map,scene,strategy,start,scans,scans_table2,found,end,false_detections,collisions\n"
BEFORE = [
    "girder_b,0,sfnn,0,3,3,tunnel,found,0,0",
    "girder_b,0,sfnn,1,20,20,none,c_max,0,0",
    "girder_b,0,nn,0,5,5,tunnel,found,0,0",
    "girder_b,0,nn,1,2,20,none,no_candidate,0,0",
]
# nn start 1 now finds the tunnel in 7 scans; everything else is the same.
AFTER = BEFORE[:3] + ["girder_b,0,nn,1,7,7,tunnel,found,0,0"]


def diff(before, after, folder):
    paths = []
    for name, rows in (("before", before), ("after", after)):
        os.makedirs(os.path.join(folder, name), exist_ok=True)
        path = os.path.join(folder, name, "trials.csv")
        with open(path, "w") as f:
            f.write(HEADER + "\n".join(rows) + "\n")
        paths.append(path)
    # The second argument as a run folder, as the script's help says it may be.
    return subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "trials_diff.py"),
                           paths[0], os.path.dirname(paths[1])],
                          check=True, capture_output=True, text=True).stdout


def main():
    with tempfile.TemporaryDirectory() as folder:
        out = diff(BEFORE, BEFORE, folder)
        assert out.strip() == "identical: all 4 trials have the same outcome", out
        out = diff(BEFORE, AFTER, folder)
        assert out.startswith("1 of 4 trials changed:"), out
        assert "| girder_b | 0 | nn | 1 | 20 | 7 | no_candidate none | found tunnel |" in out, out
        # NN's mean counted as Table II counts it: (5 + 20) / 2 before, (5 + 7) / 2 after.
        assert "| girder_b | nn | 12.50 | 6.00 | 1/2 | 2/2 |" in out, out
        assert "| girder_b | sfnn |" not in out, out
        # A folder without a trials.csv is named in the error.
        result = subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "trials_diff.py"),
                                 os.path.join(folder, "before"), os.path.join(folder, "missing")],
                                capture_output=True, text=True)
        assert result.returncode != 0
        assert "missing: no such file (expected a trials.csv or a run folder)" in \
            result.stderr, result.stderr
    print("trials_diff.py: identical runs, one changed trial and its means as worked by hand")


if __name__ == "__main__":
    sys.exit(main())

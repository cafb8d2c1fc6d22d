#!/usr/bin/env python3
"""scripts/plot_fidelity.py: the curves by hand from a hand-made difficulty.csv (near_feature
points ordered by k, uniform last, intervals kept), and the picture it writes."""
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import plot_fidelity  # noqa: E402

HEADER = ("map,scenario,paper_map,protocol,steps,strategy,n,found,success_rate,success_lo,"
          "success_hi,mean_scans,mean_lo,mean_hi,median_scans,difficulty_depth,difficulty_0,"
          "difficulty_1,difficulty_2,difficulty_3,difficulty_beyond,difficulty_unmeasured")


def row(label, protocol, k, strategy, success, scans):
    return (f"{label},tunnel_a,a,{protocol},{k},{strategy},20,{int(20 * success)},{success},"
            f"{success - 0.1},{min(1, success + 0.1)},{scans},{scans - 1},{scans + 1},{scans},0,0,0,0,0,0,20")


def main():
    lines = [HEADER, row("tunnel_a_uniform", "uniform", 0, "sfnn", 0.4, 14.5),
             row("tunnel_a_k4", "near_feature", 4, "sfnn", 0.8, 5.0),
             row("tunnel_a", "near_feature", 2, "sfnn", 1.0, 2.7),
             row("tunnel_a", "near_feature", 2, "rand", 0.75, 7.8)]
    with tempfile.TemporaryDirectory() as run:
        with open(os.path.join(run, "difficulty.csv"), "w") as f:
            f.write("\n".join(lines) + "\n")
        rows = plot_fidelity.read_csv(os.path.join(run, "difficulty.csv"))
        c = plot_fidelity.curves(rows)
        assert list(c) == ["tunnel_a"], c
        sfnn = c["tunnel_a"]["sfnn"]
        assert [p[0] for p in sfnn["scans"]] == [2, 4, "uniform"], sfnn
        k, mean, lo, hi = sfnn["scans"][0]
        assert (k, mean) == (2, 2.7) and abs(lo - 1.7) < 1e-9 and abs(hi - 3.7) < 1e-9, sfnn["scans"]
        assert sfnn["success"][2][:2] == (plot_fidelity.UNIFORM, 0.4), sfnn["success"]
        assert plot_fidelity.positions(sfnn["scans"], [2, 4]) == [0, 1, 2]
        subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "plot_fidelity.py"), run],
                       check=True, stdout=subprocess.DEVNULL)
        png = os.path.join(run, "difficulty.png")
        with open(png, "rb") as f:
            assert f.read(8) == b"\x89PNG\r\n\x1a\n", "not a PNG"
        assert os.path.getsize(png) > 10000, os.path.getsize(png)
        # A folder without the curve is refused with its reason.
        os.remove(os.path.join(run, "difficulty.csv"))
        r = subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "plot_fidelity.py"), run],
                           capture_output=True, text=True)
        assert r.returncode != 0 and "difficulty.csv does not exist" in r.stderr, r.stderr
    print("plot_fidelity_test: ok")


if __name__ == "__main__":
    main()

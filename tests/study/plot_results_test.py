#!/usr/bin/env python3
"""scripts/plot_results.py: the survival curve and the paper's table by hand, and the three
plots written for a hand-made run folder."""
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import plot_results  # noqa: E402


def trial(strategy, start, scans, end):
    return {"map": "tunnel_a", "paper_map": "a", "strategy": strategy, "start": str(start),
            "c_max": "5", "scans": str(scans), "scans_table2": str(scans if end == "found" else 5),
            "end": end}


def main():
    # Found at 2 and 4 scans, one censored at c_max = 5, one ended early: 0, 0, 1/4, 1/4, 2/4, 2/4.
    trials = [trial("sfnn", 0, 2, "found"), trial("sfnn", 1, 4, "found"),
              trial("sfnn", 2, 5, "c_max"), trial("sfnn", 3, 1, "no_candidate")]
    assert plot_results.survival(trials, 5) == [0, 0, 0.25, 0.25, 0.5, 0.5], \
        plot_results.survival(trials, 5)
    paper = plot_results.read_paper(os.path.join(ROOT, "results", "paper_table2.csv"))
    assert paper[("sfnn", "b")] == 4.3 and paper[("nnb", "b")] == 6.2, paper
    assert ("rand", "c") not in paper, "N/A read as a value"
    with tempfile.TemporaryDirectory() as run:
        keys = list(trials[0].keys())
        with open(os.path.join(run, "trials.csv"), "w") as f:
            f.write(",".join(keys) + "\n")
            for t in trials + [trial("rand", 0, 5, "c_max")]:
                f.write(",".join(t[k] for k in keys) + "\n")
        with open(os.path.join(run, "timing.csv"), "w") as f:
            f.write("map,strategy,start,scan," + ",".join(plot_results.STAGES) + "\n")
            f.write("tunnel_a,sfnn,0,0,0,0,5,10,1,3\ntunnel_a,sfnn,0,1,2,1,5,10,1,3\n")
        subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "plot_results.py"), run],
                       check=True, stdout=subprocess.DEVNULL)
        for name in ("scans.png", "survival.png", "timing.png"):
            with open(os.path.join(run, "plots", name), "rb") as f:
                assert f.read(8) == b"\x89PNG\r\n\x1a\n", name
        bad = subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "plot_results.py"),
                              os.path.join(run, "plots")], capture_output=True, text=True)
        assert bad.returncode != 0 and "trials.csv does not exist" in bad.stderr, bad.stderr
    print("plot_results.py: survival and paper values by hand, three PNGs written")


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""scripts/trial_evidence.py on a hand-made run folder whose every figure is known."""
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
TRIALS = ("map,paper_map,strategy,registered_strategy,start,seed,c_max,scans,scans_table2,found,end,"
          "false_detections,collisions,min_distance_m,q_start_deg\n"
          "girder_b,b,sfnn,sfnn,0,1,20,3,3,tunnel,found,0,0,0.03,0;0;0;0;0;0;0\n"
          "girder_b,b,sfnn,sfnn,1,1,20,2,20,none,no_candidate,0,0,0.03,10;0;0;0;0;0;0\n")
HEADER = ("map,strategy,start,scan,q1_deg,q2_deg,q3_deg,q4_deg,q5_deg,q6_deg,q7_deg,camera_x,camera_y,"
          "camera_z,forward_x,forward_y,forward_z,candidates_chosen,candidates_safe,"
          "candidates_unknown,candidates_visited,planes,tunnel_visible,manhole_visible\n")
# Start 0: a roll (q7 alone, the camera stays put), then a 0.3 m move turning the axis by 90
# degrees, the tunnel in view at the third scan. Start 1: no plane, never in view, one move of
# q1 by 0.1 m without a turn.
STEPS = [
    "girder_b,sfnn,0,0,0,0,0,0,0,0,0,1,0,1,1,0,0,0,0,0,0,4,0,0",
    "girder_b,sfnn,0,1,0,0,0,0,0,0,10,1,0,1,1,0,0,1,5,3,1,4,0,0",
    "girder_b,sfnn,0,2,0,10,0,0,0,0,10,1,0.3,1,0,1,0,1,2,4,0,5,1,0",
    "girder_b,sfnn,1,0,10,0,0,0,0,0,0,2,0,1,1,0,0,0,0,0,0,0,0,0",
    "girder_b,sfnn,1,1,20,0,0,0,0,0,0,2.1,0,1,1,0,0,1,0,7,0,3,0,0",
]


def main():
    with tempfile.TemporaryDirectory() as run:
        with open(os.path.join(run, "trials.csv"), "w") as f:
            f.write(TRIALS)
        with open(os.path.join(run, "steps.csv"), "w") as f:
            f.write(HEADER + "\n".join(STEPS) + "\n")
        subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "trial_evidence.py"), run],
                       check=True, stdout=subprocess.DEVNULL)
        text = open(os.path.join(run, "evidence.md")).read()
        # 2 trials, 1 found; the other never in view and ended with no candidate; moves of 0, 0.3
        # and 0.1 m (mean 0.133), turns of 0, 90 and 0 degrees (mean 30); one roll-only of 3
        # moves; one planeless scan of 5; rejections unknown 14, visited 1 (safe is not one).
        row = ("| girder_b | sfnn | 2 | 1 | 0 / 1 | 0 / 1 | 0.133 | 30.0 | 1/3 | 1/5 | "
               "unknown 14, visited 1 |")
        assert row in text, text
        failed = "| girder_b | 1 | 10, 0, 0, 0, 0, 0, 0 | 2 | no_candidate | never | 3 | 1 | 0/1 | 0.10 |"
        assert failed in text, text
        assert "| girder_b | 0 |" not in text, "a found trial is listed as failed"
        # A folder that is not a run is named in the error.
        bad = subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "trial_evidence.py"),
                              os.path.join(run, "nothing")], capture_output=True, text=True)
        assert bad.returncode != 0 and "nothing/trials.csv: no such file" in bad.stderr, bad.stderr
    print("trial_evidence.py: every figure as computed by hand")


if __name__ == "__main__":
    main()

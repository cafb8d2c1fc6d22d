#!/usr/bin/env python3
"""The README's Table II is results/table2/table2.md: every row of the README's table, and of its
ablation figures, appears in the reference run's files."""
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def rows_after(text, heading):
    start = text.index(heading)
    rows = []
    for line in text[start:].splitlines()[1:]:
        if line.startswith("#"):
            break
        if line.startswith("| ") and not line.startswith("| strategy") and "---" not in line:
            rows.append(line)
    return rows


def main():
    readme = open(os.path.join(ROOT, "README.md")).read()
    table = open(os.path.join(ROOT, "results", "table2", "table2.md")).read()
    rows = rows_after(readme, "### Ours beside the paper's")
    assert len(rows) == 9, rows  # five strategies, four of them with the paper's row
    missing = [r for r in rows if r not in table]
    assert not missing, "README rows not in results/table2/table2.md:\n" + "\n".join(missing)
    # The ablation table's cells are the reference runs' cells.
    cells = {}
    for run in ("ablation_dq", "ablation_objective"):
        for line in open(os.path.join(ROOT, "results", run, "table2.md")).read().splitlines():
            if line.startswith("| sfnn_"):
                parts = [p.strip() for p in line.strip("|").split("|")]
                cells.setdefault(parts[0], parts[1:])  # the scans table, not the tests below it
    names = {"δq = 5°": "sfnn_dq5", "δq = 10° (the paper's)": "sfnn_dq10", "δq = 15°": "sfnn_dq15",
             "g_t (tunnel)": "sfnn_gt", "g_m (manhole)": "sfnn_gm", "1.4 g_t + g_m / 3": "sfnn_weighted"}
    for row in rows_after(readme, "### Ablations"):
        parts = [p.strip() for p in row.strip("|").split("|")]
        if parts[0] not in names:
            continue
        ours = [p for p in parts[1:] if p]
        assert ours == cells[names[parts[0]]], (parts[0], ours, cells[names[parts[0]]])
        del names[parts[0]]
    assert not names, f"README's ablation table lacks {sorted(names)}"
    print("README's Table II and ablations match results/")


if __name__ == "__main__":
    sys.exit(main())

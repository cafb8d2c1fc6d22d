#!/usr/bin/env python3
"""The README's Table II is results/table2/table2.md: every row of the README's two tables, of its
difficulty curve, of its factor ranking, of its generalisation table and of its ablation figures,
appears in (or follows from) the reference runs' files, table2.md holds the study's curve and
ranking with their commands, and the k it states is the calibration's."""
import csv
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
    # The headline: five strategies, four with the paper's row; from uniform starts: five.
    assert len(rows) == 14, rows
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
    # The difficulty curve's cells, from results/fidelity/difficulty.csv.
    curve = list(csv.DictReader(open(os.path.join(ROOT, "results", "fidelity", "difficulty.csv"))))
    letters = {"a": "tunnel_a", "b": "girder_b"}
    columns = ["1", "2", "4", "8", "16", "uniform"]
    checked = 0
    for row in rows_after(readme, "### The difficulty curve"):
        parts = [p.strip() for p in row.strip("|").split("|")]
        letter, _, strategy = parts[0].partition(": ")
        if letter not in letters or " " in strategy:
            continue
        for column, cell in zip(columns, parts[1:]):
            r = [c for c in curve if c["scenario"] == letters[letter] and c["strategy"] == strategy
                 and (c["protocol"] == "uniform" if column == "uniform" else
                      c["protocol"] == "near_feature" and c["steps"] == column)]
            assert len(r) == 1, (row, column)
            r = r[0]
            want = (f"{float(r['mean_scans']):.1f} [{float(r['mean_lo']):.1f}, "
                    f"{float(r['mean_hi']):.1f}], {r['found']}/{r['n']}")
            assert cell == want, (strategy, letter, column, cell, want)
        checked += 1
    assert checked == 10, f"README's difficulty table has {checked} of 10 strategy rows"
    # ... and every row of it, the starts' rows too, is a row of the study's difficulty.md, which
    # results/table2/table2.md holds after its two tables, as it holds the factor ranking, each
    # section with the command that made it.
    curve_md = open(os.path.join(ROOT, "results", "fidelity", "difficulty.md")).read()
    readme_curve = [r for r in rows_after(readme, "### The difficulty curve")
                    if not r.startswith("| map, strategy")]  # the README's head marks the headline
    assert readme_curve == [r for r in rows_after(curve_md, "| map, strategy")
                            if not r.startswith("| map, strategy")], readme_curve
    for made_by in ("Made by `sfnn-bench run configs/table2.yaml`",
                    "## The difficulty curve\n\nMade by `sfnn-bench run configs/fidelity.yaml`",
                    "## The factors, ranked\n\nMade by `sfnn-bench run configs/fidelity.yaml`"):
        assert made_by in table, made_by
    assert curve_md in table
    factors = open(os.path.join(ROOT, "results", "fidelity", "factors.md")).read()
    ranking = factors[factors.index("## The factors, ranked"):]
    assert table.endswith(ranking)
    # The README's ranking is the study's: the same factor's largest change at each rank.
    largest = {}
    for line in ranking.splitlines():
        parts = [p.strip() for p in line.strip("|").split("|")]
        if len(parts) == 4 and parts[0].isdigit():
            largest[parts[0]] = float(parts[2])
    checked = 0
    for row in rows_after(readme, "### The paper's open readings, as factors"):
        parts = [p.strip() for p in row.strip("|").split("|")]
        if not parts[0].isdigit():
            continue
        assert float(parts[2].split()[0]) == largest[parts[0]], (parts[0], parts[2])
        checked += 1
    assert checked == len(largest) == 9, (checked, sorted(largest))
    # The generalisation table's cells, from results/generalisation/summary.csv (pooled over each
    # family's scenes), and the headline's means beside them from results/table2/summary.csv.
    pooled = {(r["map"], r["strategy"]): r for r in
              csv.DictReader(open(os.path.join(ROOT, "results", "generalisation", "summary.csv")))}
    headline = {(r["map"], r["strategy"]): r for r in
                csv.DictReader(open(os.path.join(ROOT, "results", "table2", "summary.csv")))}
    checked = 0
    for row in rows_after(readme, "#### A run over a family"):
        parts = [p.strip() for p in row.strip("|").split("|")]
        if len(parts) != 4 or (("tunnel_a_like", parts[0]) not in pooled):
            continue
        for family, cell in (("tunnel_a_like", parts[1]), ("girder_b_like", parts[2])):
            r = pooled[(family, parts[0])]
            want = (f"{float(r['mean']):.1f} [{float(r['mean_lo']):.1f}, "
                    f"{float(r['mean_hi']):.1f}], {float(r['success_rate']):.2f}")
            assert cell == want, (parts[0], family, cell, want)
        want = " / ".join(f"{float(headline[(m, parts[0])]['mean']):.1f}"
                          for m in ("tunnel_a", "girder_b"))
        assert parts[3] == want, (parts[0], parts[3], want)
        checked += 1
    assert checked == 5, f"README's generalisation table has {checked} of 5 strategy rows"
    # The k the README states is the calibration's.
    calibration = open(os.path.join(ROOT, "results", "calibration", "calibration.md")).read()
    assert "**k = 2** on map a." in calibration, calibration
    assert "**k = 2**, used on" in readme
    print("README's Table II and ablations match results/")


if __name__ == "__main__":
    sys.exit(main())

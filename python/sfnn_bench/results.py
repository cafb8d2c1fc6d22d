"""A run folder of `sfnn-bench run` as pandas DataFrames, typed, with the run's provenance.

    run = sfnn_bench.results.load("results/table2")
    run.trials.groupby(["map", "strategy"], observed=True)["scans_table2"].mean()
    run.provenance["commit"], run.provenance["libraries"]["embree"]
"""

import dataclasses
import os

# Columns that name one of a few things (categories), and the flags that are 0/1 in the CSVs.
_CATEGORIES = {"map", "paper_map", "strategy", "registered_strategy", "found", "end", "protocol",
               "tunnel", "manhole", "difficulty"}
_FLAGS = {"manhole_centre_known", "move_collision", "tunnel_correct", "manhole_visible",
          "manhole_correct"}


@dataclasses.dataclass
class Run:
    """One run: its tables (None for one the run does not write) and run.yaml's `run:` map."""

    folder: str
    trials: object
    steps: object
    summary: object
    timing: object
    starts: dict  # map label -> its starts/<map>.csv
    provenance: dict  # commit, machine, libraries, the config as run; {} while it runs

    @property
    def finished(self):
        return bool(self.provenance)


def _typed(frame):
    for column in frame.columns:
        if column in _CATEGORIES:
            frame[column] = frame[column].astype("string").astype("category")
        elif column in _FLAGS:
            frame[column] = frame[column].astype("boolean")
        elif frame[column].dtype == object:
            frame[column] = frame[column].astype("string")
    return frame


def _table(folder, name):
    import pandas
    path = os.path.join(folder, name)
    if not os.path.exists(path):
        return None
    return _typed(pandas.read_csv(path, keep_default_na=False, na_values=[""]))


def load(run_dir):
    """Reads RUN_DIR's trials.csv, steps.csv, summary.csv, timing.csv, starts/*.csv and run.yaml.
    Raises FileNotFoundError when RUN_DIR holds no trials.csv (not a run folder)."""
    import yaml
    folder = os.fspath(run_dir)
    trials = _table(folder, "trials.csv")
    if trials is None:
        raise FileNotFoundError(f"{folder}: no trials.csv (is it a run folder of sfnn-bench run?)")
    starts = {}
    starts_dir = os.path.join(folder, "starts")
    if os.path.isdir(starts_dir):
        for name in sorted(os.listdir(starts_dir)):
            if name.endswith(".csv") and not name.endswith(".timing.csv"):
                starts[name[:-4]] = _table(starts_dir, name)
    provenance = {}
    run_yaml = os.path.join(folder, "run.yaml")
    if os.path.exists(run_yaml):
        with open(run_yaml) as f:
            provenance = (yaml.safe_load(f) or {}).get("run", {})
    return Run(folder, trials, _table(folder, "steps.csv"), _table(folder, "summary.csv"),
               _table(folder, "timing.csv"), starts, provenance)

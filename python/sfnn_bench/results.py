"""A run folder of `sfnn-bench run` as pandas DataFrames, typed, with the run's provenance.

    run = sfnn_bench.results.load("results/table2")
    run.trials.groupby(["map", "strategy"], observed=True)["scans_table2"].mean()
    run.provenance["commit"], run.provenance["libraries"]["embree"]
"""

import dataclasses
import io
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


def _typed(frame, path):
    for column in frame.columns:
        if column in _CATEGORIES:
            frame[column] = frame[column].astype("string").astype("category")
        elif column in _FLAGS:
            try:
                frame[column] = frame[column].astype("boolean")
            except (TypeError, ValueError):
                bad = [v for v in frame[column].unique() if str(v) not in ("0", "1", "<NA>", "nan")]
                raise ValueError(f"{path}: column '{column}': expected 0 or 1, got "
                                 f"{bad[0]!r}") from None
        elif frame[column].dtype == object:
            frame[column] = frame[column].astype("string")
    return frame


def _table(folder, name):
    """The CSV as a typed DataFrame, None when absent; ValueError naming the file (and line)
    for one that is not a whole table: empty, a row of another width, cut off mid-line."""
    import csv
    import pandas
    path = os.path.join(folder, name)
    if not os.path.exists(path):
        return None
    with open(path, newline="") as f:
        text = f.read()
    if not text:
        raise ValueError(f"{path}: empty (expected a header line)")
    if not text.endswith("\n"):
        raise ValueError(f"{path}: ends in the middle of a line (cut off while written?)")
    rows = csv.reader(io.StringIO(text))
    header = next(rows)
    for line, row in enumerate(rows, start=2):
        if len(row) != len(header):
            raise ValueError(f"{path}:{line}: {len(row)} fields where the header has "
                             f"{len(header)}")
    frame = pandas.read_csv(io.StringIO(text), keep_default_na=False, na_values=[""])
    return _typed(frame, path)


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
            try:
                document = yaml.safe_load(f)
            except yaml.YAMLError as e:
                raise ValueError(f"{run_yaml}: not YAML: {e}") from None
        if document is not None and not isinstance(document, dict):
            raise ValueError(f"{run_yaml}: expected a map with the key 'run', "
                             f"got a {type(document).__name__}")
        provenance = (document or {}).get("run") or {}
        if not isinstance(provenance, dict):
            raise ValueError(f"{run_yaml}: key 'run': expected a map (commit, machine, "
                             f"libraries, ...), got {provenance!r}")
    return Run(folder, trials, _table(folder, "steps.csv"), _table(folder, "summary.csv"),
               _table(folder, "timing.csv"), starts, provenance)

"""Shared fixtures: the source tree, the CLI and the package under test (ctest sets
SFNN_BENCH_CLI and PYTHONPATH; run by hand from the source tree with
PYTHONPATH=build/python SFNN_BENCH_CLI=build/bin/sfnn-bench /usr/bin/python3 -m pytest tests/python)."""

import os
import pathlib
import subprocess

import pytest

SOURCE = pathlib.Path(__file__).resolve().parents[2]
SCENARIOS = SOURCE / "configs" / "scenarios"


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("SFNN_BENCH_CLI", str(SOURCE / "build" / "bin" / "sfnn-bench"))
    assert os.access(path, os.X_OK), f"no sfnn-bench at {path} (set SFNN_BENCH_CLI)"
    return path


@pytest.fixture(scope="session")
def explore(cli, tmp_path_factory):
    """`sfnn-bench explore` of (scenario, strategy, start, seed), run once; its folder."""
    done = {}

    def run(scenario, strategy, start=0, seed=1):
        key = (scenario, strategy, start, seed)
        if key not in done:
            out = tmp_path_factory.mktemp(f"{scenario}_{strategy}_{start}")
            subprocess.run([cli, "explore", "--scenario", str(SCENARIOS / f"{scenario}.yaml"),
                            "--strategy", strategy, "--start", str(start), "--seed", str(seed),
                            "--threads", "1", "--out", str(out)],
                           check=True, capture_output=True, text=True)
            done[key] = out
        return done[key]

    return run

"""Python strategies in `sfnn-bench run`: a Python copy of SFNN gives SFNN's trials, and shards,
resume and thresholds treat a Python strategy as a built-in one; a broken policy fails before
any trial, naming its file."""

import os
import signal
import subprocess
import textwrap
import time

import pandas
import pytest

from conftest import SOURCE

SFNN_COPY = '''
def choose(obs, candidates):
    """Algorithm 1: the safe neighbour with the highest objective above 0, the first of equals."""
    best = None
    for c in candidates:
        if c["safe"] and c["objective"] > 0 and (best is None or c["objective"] > best["objective"]):
            best = c
    return None if best is None else (best["index"], best["objective"])
'''


def write_run(tmp_path, strategies, starts=3, extra=""):
    (tmp_path / "sfnn_copy.py").write_text(SFNN_COPY)
    config = tmp_path / "run.yaml"
    config.write_text(textwrap.dedent(f"""\
        experiment:
          name: python strategies
          seed: 1
          maps:
            - {{scenario: {SOURCE}/configs/scenarios/tunnel_a.yaml, paper: a, starts: {starts}, set: {{{extra}c_max: 6}}}}
          strategies: {strategies}
        """) + ("  baseline: sfnn\n" if "sfnn," in strategies else ""))
    return config


def run(cli, *args, check=True):
    return subprocess.run([cli, "-q", *map(str, args)], capture_output=True, text=True, check=check)


KEYS = ["map", "start", "scans", "found", "end", "collisions", "min_distance_m", "q_start_deg"]


def test_a_python_copy_of_sfnn_makes_sfnns_trials(cli, tmp_path):
    # The second copy answers in numpy's integers and floats, as np.argmax and friends give them.
    (tmp_path / "sfnn_numpy.py").write_text("import numpy\n" + SFNN_COPY.replace(
        '(best["index"], best["objective"])',
        '(numpy.int64(best["index"]), numpy.float64(best["objective"]))'))
    config = write_run(tmp_path,
                       '[sfnn, "python:sfnn_copy.py:choose", "python:sfnn_numpy.py:choose"]')
    run(cli, "run", config, "--out", tmp_path / "out", "--threads", 2)
    trials = pandas.read_csv(tmp_path / "out" / "trials.csv")
    assert set(trials["strategy"]) == {"sfnn", "sfnn_copy", "sfnn_numpy"}
    assert set(trials["registered_strategy"]) == {
        "sfnn", "python:sfnn_copy.py:choose", "python:sfnn_numpy.py:choose"}
    steps = pandas.read_csv(tmp_path / "out" / "steps.csv")
    q = [f"q{j}_deg" for j in range(1, 8)] + ["score", "tunnel", "manhole"]
    theirs = trials[trials["strategy"] == "sfnn"][KEYS].reset_index(drop=True)
    for copy in ("sfnn_copy", "sfnn_numpy"):
        ours = trials[trials["strategy"] == copy][KEYS].reset_index(drop=True)
        pandas.testing.assert_frame_equal(ours, theirs)
        pandas.testing.assert_frame_equal(
            steps[steps["strategy"] == copy][q].reset_index(drop=True),
            steps[steps["strategy"] == "sfnn"][q].reset_index(drop=True))
    assert "sfnn_copy" in (tmp_path / "out" / "table2.md").read_text()


def test_shards_resume_and_thresholds_take_a_python_strategy(cli, tmp_path):
    config = write_run(tmp_path, '[sfnn, "python:sfnn_copy.py:choose"]', starts=2)
    run(cli, "run", config, "--out", tmp_path / "whole", "--threads", 1)
    for shard in (0, 1):
        run(cli, "run", config, "--out", tmp_path / f"shard_{shard}", "--shard", f"{shard}/2",
            "--threads", 1)
    run(cli, "merge", tmp_path / "shard_0", tmp_path / "shard_1", "--out", tmp_path / "merged")
    whole = (tmp_path / "whole" / "trials.csv").read_text()
    assert (tmp_path / "merged" / "trials.csv").read_text() == whole
    run(cli, "run", config, "--out", tmp_path / "whole", "--resume", "--threads", 2)
    assert (tmp_path / "whole" / "trials.csv").read_text() == whole
    thresholds = tmp_path / "thresholds.yaml"
    thresholds.write_text(textwrap.dedent("""\
        thresholds:
          - {name: no collisions, metric: collisions, map: tunnel_a, strategy: sfnn_copy, max: 0}
          - {name: too few scans, metric: mean_scans, map: tunnel_a, strategy: sfnn_copy, max: 0.5}
        """))
    failed = run(cli, "check", tmp_path / "whole", "--thresholds", thresholds, check=False)
    assert failed.returncode == 1
    assert "PASS no collisions" in failed.stdout and "FAIL too few scans" in failed.stdout


@pytest.mark.parametrize("policy, message", [
    ("def choose(obs, candidates):\n    return 99\n", "returned index 99 of 14 candidates"),
    ("def choose(obs, candidates):\n    raise RuntimeError('policy broke')\n", "policy broke"),
    ("def choose(obs, candidates):\n    return 'left'\n", "expected a candidate's index"),
    # The first unsafe candidate there is (an unknown cell at scan 1, the way back at scan 2).
    ("def choose(obs, candidates):\n    unsafe = [c for c in candidates if not c['safe']]\n"
     "    return (unsafe or candidates)[0]['index']\n", ", which is "),
    ("def choose(obs, candidates):\n    while True:\n        pass\n",
     "took longer than step_timeout_s 0.5 s"),
    # A retry loop that swallows the TimeoutError is stopped all the same.
    ("def choose(obs, candidates):\n    while True:\n        try:\n            sum(range(99))\n"
     "        except Exception:\n            continue\n",
     "took longer than step_timeout_s 0.5 s"),
    ("def choose(obs, candidates):\n    return 2**70\n",
     "returned index 1180591620717411303424 of 14 candidates"),
    ("def choose(obs, candidates):\n    return 3.0\n",
     "returned 3.0 (float); expected a candidate's index"),
])
def test_a_failing_policy_fails_its_trials_with_the_reason_and_the_run_goes_on(
        cli, tmp_path, policy, message):
    config = write_run(tmp_path, '[sfnn, "python:policy.py:choose"]', starts=2,
                       extra="exploration.external_strategy.step_timeout_s: 0.5, ")
    (tmp_path / "policy.py").write_text(policy)
    done = run(cli, "run", config, "--out", tmp_path / "out", "--threads", 2)
    assert message in done.stderr and "policy.py" in done.stderr  # the run's warnings
    trials = pandas.read_csv(tmp_path / "out" / "trials.csv")
    assert list(trials[trials["strategy"] == "policy"]["end"]) == ["strategy_failed"] * 2
    assert set(trials[trials["strategy"] == "sfnn"]["end"]) <= {"found", "c_max", "no_candidate"}
    trial = (tmp_path / "out" / "trials" / "tunnel_a" / "policy" / "start_0" / "trial.yaml")
    text = trial.read_text()
    assert "end: strategy_failed" in text and message in text and "policy.py:choose at scan " in text
    assert "2 trial(s) ended because their strategy failed" in (
        tmp_path / "out" / "table2.md").read_text()


@pytest.mark.parametrize("policy, message", [
    ("def decide(obs, candidates):\n    return None\n", "no function 'choose'"),
    ("def choose(obs, candidates)\n", "SyntaxError"),
    ("raise ImportError('no such helper')\n", "no such helper"),
])
def test_a_policy_that_does_not_load_stops_the_run_before_any_trial(cli, tmp_path, policy,
                                                                     message):
    config = write_run(tmp_path, '["python:policy.py:choose"]', starts=1)
    (tmp_path / "policy.py").write_text(policy)
    failed = run(cli, "run", config, "--out", tmp_path / "out", check=False)
    assert failed.returncode == 65, failed.stderr
    assert message in failed.stderr and "policy.py" in failed.stderr
    assert not (tmp_path / "out" / "trials").exists()


def test_a_policy_file_that_is_not_python_fails_before_any_trial(cli, tmp_path):
    config = write_run(tmp_path, '["python:run.yaml:choose"]', starts=1)
    failed = run(cli, "run", config, "--out", tmp_path / "out", check=False)
    assert failed.returncode == 65, failed.stderr
    assert "run.yaml: not a Python file (expected python:FILE.py:FUNCTION)" in failed.stderr


def test_a_missing_policy_file_fails_before_any_trial(cli, tmp_path):
    config = write_run(tmp_path, '["python:nowhere.py:choose"]', starts=1)
    failed = run(cli, "run", config, "--out", tmp_path / "out", check=False)
    assert failed.returncode == 66 and "nowhere.py" in failed.stderr
    assert not (tmp_path / "out" / "trials").exists()


def test_explore_takes_a_python_strategy(cli, tmp_path):
    (tmp_path / "sfnn_copy.py").write_text(SFNN_COPY)
    scenario = SOURCE / "configs" / "scenarios" / "tunnel_a.yaml"
    for strategy, out in (("sfnn", "a"), (f"python:{tmp_path}/sfnn_copy.py:choose", "b")):
        run(cli, "explore", "--scenario", scenario, "--strategy", strategy, "--start", 1,
            "--out", tmp_path / out, "--threads", 1)
    a = pandas.read_csv(tmp_path / "a" / "steps.csv")
    b = pandas.read_csv(tmp_path / "b" / "steps.csv")
    q = [f"q{j}_deg" for j in range(1, 8)] + ["score"]
    pandas.testing.assert_frame_equal(a[q], b[q])


def test_ctrl_c_stops_a_run_with_a_python_strategy_as_it_stops_any_other(cli, tmp_path):
    # The embedded interpreter leaves SIGINT alone: a KeyboardInterrupt in the policy would fail
    # one trial (strategy_failed, counted as c_max) and let the run go on.
    (tmp_path / "slow.py").write_text(textwrap.dedent("""\
        import pathlib, time
        def choose(obs, candidates):
            pathlib.Path(__file__).with_name("started").touch()
            time.sleep(0.2)
            return next((c["index"] for c in candidates if c["safe"]), None)
        """))
    config = write_run(tmp_path, '["python:slow.py:choose"]', starts=4)
    running = subprocess.Popen([cli, "-q", "run", str(config), "--out", str(tmp_path / "out"),
                                "--threads", "1"], stderr=subprocess.PIPE, text=True,
                               preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    try:
        deadline = time.monotonic() + 120
        while not (tmp_path / "started").exists() and running.poll() is None:
            assert time.monotonic() < deadline, "the policy was never called"
            time.sleep(0.05)
        running.send_signal(signal.SIGINT)
        assert running.wait(timeout=20) == -signal.SIGINT
    finally:
        running.kill()
    assert "KeyboardInterrupt" not in running.stderr.read()
    assert not list((tmp_path / "out").glob("trials/*/*/*/trial.yaml"))  # none failed, none done


def test_the_embedded_python_is_debians_whatever_python3_is_first_on_path(cli, tmp_path):
    # An activated virtual environment (without numpy) first on PATH: the policy still runs on
    # the interpreter the build found, with its numpy.
    subprocess.run(["/usr/bin/python3", "-m", "venv", "--without-pip", str(tmp_path / "venv")],
                   check=True)
    (tmp_path / "policy.py").write_text(
        "import numpy\ndef choose(obs, candidates):\n"
        "    return int(numpy.flatnonzero([c['safe'] for c in candidates])[0])\n")
    scenario = SOURCE / "configs" / "scenarios" / "tunnel_a.yaml"
    args = [cli, "-q", "explore", "--scenario", str(scenario), "--strategy",
            f"python:{tmp_path}/policy.py:choose", "--start", "0", "--threads", "1"]
    env = dict(os.environ, PATH=f"{tmp_path / 'venv' / 'bin'}:{os.environ['PATH']}")
    done = subprocess.run(args + ["--out", str(tmp_path / "venv_out")], env=env,
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert "strategy_failed" not in (tmp_path / "venv_out" / "trial.yaml").read_text()
    # One that cannot start is the environment's fault, said as such (EX_CONFIG), not a bug.
    env = dict(os.environ, PYTHONHOME=str(tmp_path / "nowhere"))
    failed = subprocess.run(args + ["--out", str(tmp_path / "home_out")], env=env,
                            capture_output=True, text=True)
    assert failed.returncode == 78, failed.stderr
    assert "the embedded Python" in failed.stderr and "did not start" in failed.stderr
    assert f"PYTHONHOME is '{tmp_path / 'nowhere'}'" in failed.stderr

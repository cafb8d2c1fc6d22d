"""sfnn_bench.Episode against the CLI's trial, and its observation, candidates and errors."""

import io

import numpy as np
import pandas
import pytest

import sfnn_bench
from conftest import SCENARIOS, SOURCE

SCENES = ["tunnel_a", "girder_b"]


def episode(scenario, **kwargs):
    return sfnn_bench.Episode(SCENARIOS / f"{scenario}.yaml", **kwargs)


@pytest.mark.parametrize("scenario", SCENES)
@pytest.mark.parametrize("strategy", sfnn_bench.strategies())
def test_a_strategy_stepped_through_the_episode_writes_the_clis_files(scenario, strategy, explore):
    cli = explore(scenario, strategy)
    env = episode(scenario, seed=1, strategy=strategy)
    env.reset(start=0)
    while not env.done:
        env.step_strategy()
    assert env.steps_csv() == (cli / "steps.csv").read_text()
    assert env.candidates_csv() == (cli / "candidates.csv").read_text()


POSE_COLUMNS = ["scan"] + [f"q{j}_deg" for j in range(1, 8)] + [
    "camera_x", "camera_y", "camera_z", "forward_x", "forward_y", "forward_z", "planes", "tunnel",
    "manhole", "manhole_centre_known", "move_collision", "move_min_distance", "tunnel_correct",
    "manhole_correct"]


@pytest.mark.parametrize("scenario", SCENES)
def test_sfnns_choices_taken_by_neighbour_index_retrace_its_trial(scenario, explore):
    cli = pandas.read_csv(explore(scenario, "sfnn") / "steps.csv")
    env = episode(scenario, seed=1)
    env.reset(start=0)
    for _, row in cli.iloc[1:].iterrows():
        target = np.array([row[f"q{j}_deg"] for j in range(1, 8)])
        matches = [c["index"] for c in env.candidates()
                   if c["safe"] and np.allclose(c["q_deg"], target, atol=1e-6)]
        assert len(matches) == 1, f"scan {row['scan']}: SFNN's pose is not one safe neighbour"
        env.step(matches[0])
    assert env.done
    ours = env.steps()
    assert len(ours) == len(cli)
    pandas.testing.assert_frame_equal(ours[POSE_COLUMNS], cli[POSE_COLUMNS])


def test_the_observation_is_the_robots_scan_pose_planes_and_map():
    env = episode("girder_b", seed=1)
    obs = env.reset(start=0)
    height, width = env.image_shape
    assert obs["depth"].shape == (height, width) and obs["depth"].dtype == np.uint16
    assert obs["depth_m"].shape == (height, width) and obs["depth_m"].dtype == np.float32
    valid = obs["depth"] > 0
    assert valid.mean() > 0.3
    np.testing.assert_array_equal(obs["depth"][valid],
                                  np.round(obs["depth_m"][valid].astype(np.float64) * 1000))
    assert np.all(obs["depth_m"][~valid] == 0)
    X = obs["camera_pose"]
    np.testing.assert_allclose(X[:3, :3] @ X[:3, :3].T, np.eye(3), atol=1e-9)
    np.testing.assert_array_equal(X[3], [0, 0, 0, 1])
    np.testing.assert_allclose(obs["q_deg"], env.start_q_deg(0), atol=1e-9)
    planes = obs["planes"]
    assert planes.ndim == 2 and planes.shape[1] == 7 and len(planes) > 0
    np.testing.assert_allclose(np.linalg.norm(planes[:, 3:6], axis=1), 1.0, atol=1e-9)
    assert np.all(planes[:, 6] > 0)
    cells = sum(obs["map"].values())
    assert obs["map"]["free"] > 0 and obs["map"]["occupied"] > 0 and obs["scans"] == 1
    safe = next(c for c in env.candidates() if c["safe"])
    obs2, info = env.step(safe["index"])
    assert obs2["scans"] == 2 and sum(obs2["map"].values()) == cells
    np.testing.assert_allclose(obs2["q_deg"], safe["q_deg"])
    assert info["verdict"] == "chosen" and info["move"]["collision"] in (False, True)
    assert set(info["times"]) == {"choose_ms", "move_ms", "scan_ms", "perception_ms",
                                  "detection_ms", "mapping_ms"}
    assert obs2["map"]["unknown"] <= obs["map"]["unknown"]  # a scan only learns


def test_the_candidates_are_algorithm_1s_neighbours_scored_and_checked():
    env = episode("tunnel_a", seed=1)
    obs = env.reset(start=0)
    candidates = env.candidates()
    here = np.array(obs["q_deg"])
    assert [(c["joint"], c["sign"]) for c in candidates] == [
        (j, s) for j in range(1, 8) for s in (1, -1)]
    names = set(sfnn_bench.objectives())
    for c in candidates:
        moved = np.array(c["q_deg"]) - here
        expected = np.zeros(7)
        expected[c["joint"] - 1] = 10 * c["sign"]  # tunnel_a's delta_q
        np.testing.assert_allclose(moved, expected, atol=1e-9)
        assert c["reason"]
        if c["safe"]:
            assert set(c["scores"]) == names and c["gain"] >= 0
            assert c["objective"] == pytest.approx(c["scores"]["tunnel"])  # tunnel_a's objective
        else:
            assert c["scores"] == {} and c["verdict"] != "safe"
    unsafe = [c for c in candidates if not c["safe"]]
    if unsafe:
        with pytest.raises(ValueError, match=unsafe[0]["verdict"]):
            env.step(unsafe[0]["index"])
        assert env.scans == 1


def test_a_joint_target_is_checked_before_the_robot_moves():
    env = episode("tunnel_a", seed=1)
    obs = env.reset(start=0)
    _, info = env.step(q_deg=obs["q_deg"])  # where it is: visited
    assert info["verdict"] == "visited" and env.scans == 1
    assert info["move"] is None and info["times"] is None  # no move, no scan
    with pytest.raises(ValueError, match="limit"):
        env.step(q_deg=[400.0] + obs["q_deg"][1:])
    with pytest.raises(ValueError, match="7 joints"):
        env.step(q_deg=[0.0, 0.0])
    target = next(c["q_deg"] for c in env.candidates() if c["safe"])
    _, info = env.step(q_deg=target)
    assert info["verdict"] == "chosen" and env.scans == 2
    assert info["move"]["collision"] in (False, True) and info["times"]["scan_ms"] >= 0
    _, info = env.step(q_deg=target)  # there again: refused, and the last move is not this one's
    assert info["verdict"] == "visited" and info["move"] is None and info["times"] is None


def test_an_index_is_an_integer_of_any_kind_and_nothing_else(tmp_path):
    env = episode("tunnel_a", seed=1)
    env.reset(start=np.int32(0))
    safe = [c["index"] for c in env.candidates() if c["safe"]]
    _, info = env.step(np.int64(safe[0]))  # what np.argmax and friends return
    assert info["verdict"] == "chosen" and env.scans == 2
    for bad in (np.float32(safe[0]), float(safe[0]), True, str(safe[0]), np.array([safe[0]])):
        with pytest.raises(TypeError, match="step: index: expected an integer"):
            env.step(bad)
    for bad in (-1, 14, 2**40):
        with pytest.raises(ValueError, match="the neighbours are 0 to 13"):
            env.step(bad)
    with pytest.raises(ValueError, match="starts are 0 to"):
        env.reset(start=2**40)
    with pytest.raises(TypeError, match="reset: start: expected an integer"):
        env.reset(start=2.9)
    with pytest.raises(TypeError, match="q_deg: expected a sequence of joint angles"):
        env.reset(q_deg="abc")
    for bad in (-1, 2**64):
        with pytest.raises(ValueError, match="not a seed"):
            episode("tunnel_a", seed=bad)
    assert env.scans == 2  # nothing refused moved it
    env.write(tmp_path / "written")  # a path, as the constructor takes
    assert (tmp_path / "written" / "steps.csv").read_text() == env.steps_csv()


def test_an_episode_ends_for_want_of_a_candidate_only_when_none_is_safe():
    env = episode("tunnel_a", seed=1)
    env.reset(start=0)
    assert any(c["safe"] for c in env.candidates())
    with pytest.raises(ValueError, match="is safe"):
        env.end_without_candidate()
    assert not env.done


def test_the_same_seed_gives_the_same_bytes_and_another_seed_other_noise():
    runs = []
    for seed in (3, 3, 4):
        env = episode("lab_c", seed=seed, strategy="rand")
        first = env.reset(start=0)
        for _ in range(3):
            if not env.done:
                env.step_strategy()
        runs.append((env.steps_csv(), first["depth"]))
    assert runs[0][0] == runs[1][0]
    np.testing.assert_array_equal(runs[0][1], runs[1][1])
    assert not np.array_equal(runs[0][1], runs[2][1])  # structured-light noise keyed by the seed


def test_bad_input_names_the_file_the_key_and_the_choices(tmp_path):
    with pytest.raises(FileNotFoundError, match="nowhere.yaml"):
        sfnn_bench.Episode(tmp_path / "nowhere.yaml")
    with pytest.raises(ValueError, match="c_max"):
        episode("tunnel_a", set={"c_max": 0})
    with pytest.raises(ValueError, match="sfnn"):
        episode("tunnel_a", strategy="no_such_strategy")
    bad = tmp_path / "bad.yaml"
    bad.write_text((SCENARIOS / "tunnel_a.yaml").read_text().replace(
        "../../scenes/", str(SOURCE / "scenes") + "/").replace(
        "../../robots/", str(SOURCE / "robots") + "/").replace("c_max: 20", "c_max: lots"))
    with pytest.raises(ValueError, match=r"bad\.yaml.*c_max"):
        sfnn_bench.Episode(bad)
    env = episode("tunnel_a")
    with pytest.raises(RuntimeError, match="reset"):
        env.candidates()
    with pytest.raises(ValueError, match="start"):
        env.reset(start=env.start_count)


def test_a_run_folder_loads_as_typed_dataframes_with_its_provenance():
    run = sfnn_bench.results.load(SOURCE / "results" / "table2")
    with open(SOURCE / "results" / "table2" / "trials.csv") as f:
        assert len(run.trials) == sum(1 for _ in f) - 1
    assert {"map", "strategy", "start", "scans", "end"} <= set(run.trials.columns)
    assert run.trials["end"].dtype == "category"
    assert set(run.trials["end"].cat.categories) <= {"found", "c_max", "no_candidate"}
    assert run.trials["scans"].dtype.kind == "i" and run.trials["start"].dtype.kind == "i"
    assert run.steps["move_collision"].dtype == "boolean"
    per_map = run.trials.groupby(["map", "strategy"], observed=True)["scans_table2"].mean()
    summary = run.summary.set_index(["map", "strategy"])["mean"]
    for key, mean in per_map.items():
        assert mean == pytest.approx(summary[key], abs=0.005)  # summary.csv rounds
    assert len(run.starts["girder_b"]) == 20
    assert run.finished and run.provenance["seed"] == 1
    assert run.provenance["libraries"]["embree"].startswith("3.")
    with pytest.raises(FileNotFoundError, match="run folder"):
        sfnn_bench.results.load(SOURCE / "configs")


def test_a_damaged_run_folder_is_refused_naming_the_file_and_line(tmp_path):
    source = SOURCE / "results" / "table2"
    trials = (source / "trials.csv").read_text()
    lines = trials.split("\n")
    flag_row = (source / "steps.csv").read_text().split("\n")
    flag = flag_row[0].split(",").index("move_collision")
    row = flag_row[1].split(",")
    row[flag] = "yes"
    damages = {
        "cut off": ("trials.csv", trials[:-2], "ends in the middle of a line"),
        "empty": ("trials.csv", "", "empty"),
        "a row too wide": ("trials.csv", "\n".join(lines[:3] + [lines[3] + ",x"] + lines[4:]),
                           r"trials\.csv:4: 21 fields where the header has 20"),
        "a flag not 0 or 1": ("steps.csv", "\n".join([flag_row[0], ",".join(row)] + flag_row[2:]),
                              "column 'move_collision': expected 0 or 1, got 'yes'"),
        "run.yaml not a map": ("run.yaml", "hello\n", "run.yaml: expected a map"),
        "run: not a map": ("run.yaml", "run: hello\n", "key 'run': expected a map"),
    }
    for name, (file, text, message) in damages.items():
        folder = tmp_path / name.replace(" ", "_").replace(":", "")
        folder.mkdir()
        for table in ("trials.csv", "steps.csv", "run.yaml"):
            (folder / table).write_text((source / table).read_text())
        (folder / file).write_text(text)
        with pytest.raises(ValueError, match=message):
            sfnn_bench.results.load(folder)
    bare = tmp_path / "running"
    bare.mkdir()
    (bare / "trials.csv").write_text(trials)
    (bare / "run.yaml").write_text("run:\n")
    assert sfnn_bench.results.load(bare).provenance == {}

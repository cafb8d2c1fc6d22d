"""sfnn_bench.GirderEnv keeps the Gymnasium contract: types and shapes, the action mask,
seeding, the reward, termination on detection and truncation at c_max."""

import numpy as np
import pytest

import sfnn_bench
from conftest import SCENARIOS


def make(scenario="girder_b", **kwargs):
    return sfnn_bench.GirderEnv(SCENARIOS / f"{scenario}.yaml", **kwargs)


def first_safe(info):
    return int(np.flatnonzero(info["action_mask"])[0])


def test_reset_and_step_return_gymnasiums_tuples_in_their_spaces():
    env = make()
    obs, info = env.reset(seed=7, options={"start": 0})
    assert env.observation_space.contains(obs)
    assert env.action_space.n == 14
    mask = info["action_mask"]
    assert mask.dtype == bool and mask.shape == (14,)
    assert list(mask) == [c["safe"] for c in info["candidates"]]
    assert info["scans"] == 1 and info["end"] is None
    obs, reward, terminated, truncated, info = env.step(first_safe(info))
    assert env.observation_space.contains(obs)
    assert isinstance(reward, float) and reward == -1.0
    assert isinstance(terminated, bool) and isinstance(truncated, bool)
    assert info["scans"] == 2
    assert not (terminated and truncated)


def test_the_same_seed_gives_the_same_episode():
    def trajectory(seed):
        env = make("lab_c")  # noisy: the seed keys the noise
        obs, info = env.reset(seed=seed)
        poses, depths, done = [obs["q_deg"]], [obs["depth"]], False
        while not done and len(poses) < 4:
            obs, _, terminated, truncated, info = env.step(first_safe(info))
            poses.append(obs["q_deg"])
            depths.append(obs["depth"])
            done = terminated or truncated
        return poses, depths

    a, b, c = trajectory(11), trajectory(11), trajectory(12)
    for x, y in zip(a[0] + a[1], b[0] + b[1]):
        np.testing.assert_array_equal(x, y)
    assert not all(np.array_equal(x, y) for x, y in zip(a[1], c[1]))


def test_detection_terminates_and_c_max_truncates():
    # Uniform starts have nothing in view; with c_max 2 one action ends every episode: found
    # (terminated) or the second scan without it (truncated).
    env = make("girder_b", set={"starts.protocol": "uniform", "c_max": 2})
    outcomes = []
    for start in range(4):
        _, info = env.reset(options={"start": start})
        assert info["end"] is None
        _, reward, terminated, truncated, info = env.step(first_safe(info))
        assert terminated != truncated
        assert info["end"] == ("found" if terminated else "c_max")
        assert info["scans"] == 2 and reward == -1.0
        outcomes.append(truncated)
        with pytest.raises(RuntimeError, match="reset"):
            env.step(first_safe({"action_mask": np.ones(14, dtype=bool)}))
    assert any(outcomes)


def test_an_unsafe_or_foreign_action_is_refused_with_its_reason():
    env = make("tunnel_a")
    _, info = env.reset(options={"start": 0})
    with pytest.raises(ValueError, match="0..13"):
        env.step(14)
    unsafe = np.flatnonzero(~info["action_mask"])
    if unsafe.size:
        verdict = info["candidates"][unsafe[0]]["verdict"]
        with pytest.raises(ValueError, match=verdict):
            env.step(int(unsafe[0]))
    assert env.episode.scans == 1
    with pytest.raises(ValueError, match="at most one of 'start'"):
        env.reset(options={"strat": 1})  # a misspelt key does not draw a random start
    with pytest.raises(ValueError, match="at most one of 'start'"):
        env.reset(options={"start": 1, "q_deg": [0.0] * 7})
    with pytest.raises(TypeError, match="start: expected an integer"):
        env.reset(options={"start": 2.9})
    with pytest.raises(ValueError, match="not a seed"):
        env.reset(seed=-1)


def test_an_action_may_be_a_numpy_integer_or_a_0d_array_as_a_policy_returns_it():
    env = make("tunnel_a")
    _, info = env.reset(seed=3, options={"start": 0})
    action = np.flatnonzero(info["action_mask"])[0]  # numpy's int64
    assert env.action_space.contains(np.array(action)) and env.action_space.contains(action)
    assert not env.action_space.contains(np.array([action])) and not env.action_space.contains(
        float(action))
    _, reward, _, _, info = env.step(np.array(action))
    assert reward == -1.0 and info["scans"] == 2


def test_gymnasiums_own_spaces_when_it_is_installed():
    gymnasium = pytest.importorskip("gymnasium")
    env = make()
    assert isinstance(env, gymnasium.Env)
    assert isinstance(env.action_space, gymnasium.spaces.Discrete)

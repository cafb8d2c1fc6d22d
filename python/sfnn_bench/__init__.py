"""sfnn-bench from Python: the exploration trial as an episode you step, a Gymnasium-style
environment over it, and run folders as pandas DataFrames.

    PYTHONPATH=build/python /usr/bin/python3 -c "import sfnn_bench"

    env = sfnn_bench.Episode("configs/scenarios/girder_b.yaml", seed=1)
    obs = env.reset(start=0)              # depth (uint16 mm), planes, pose, detection, map
    for c in env.candidates():            # Algorithm 1's 14 neighbours, scored and checked
        ...
    obs, info = env.step(3)               # to neighbour 3 (its motion is checked first)
    obs, info = env.step_strategy()       # or the registered strategy's own choice

The robot's side sees only what its sensor gave it; `info` adds the simulator's ground-truth
audit of each executed move. sfnn_bench.results.load(run_dir) reads a run folder as
DataFrames. See README.md, "Python".
"""

import io
import json
import operator
import os

import numpy as np

from . import _core
from ._core import DataError, MissingInputError, UsageError, objectives, strategies

__all__ = ["Episode", "GirderEnv", "results", "objectives", "strategies", "DataError",
           "MissingInputError", "UsageError"]


class Episode(_core.Episode):
    """One trial of a scenario that you step.

    scenario: a scenario YAML (configs/scenarios/); seed: the run seed (the scenario's when
    None), which keys the sensor noise, encoder error and RAND's draws as in `sfnn-bench
    explore --seed`; strategy: the registered strategy step_strategy() asks; threads: for
    rendering, perception and mapping (results are the same for any count); set: scenario keys
    to override, as a run config's `set:` ({"c_max": 5, "starts.protocol": "uniform"}).
    """

    def __init__(self, scenario, seed=None, strategy="sfnn", threads=1, set=None):
        super().__init__(os.fspath(scenario), _seed(seed, "Episode: seed"), strategy,
                         _integer(threads, "Episode: threads"), json.dumps(set) if set else "")

    def reset(self, start=None, q_deg=None, seed=None):
        """To the scenario's start `start` (0 when neither is given) or to the joint pose q_deg
        (degrees), with the run seed `seed` (the episode's when None); returns the observation."""
        if start is not None:
            start = _integer(start, "reset: start")
            if not 0 <= start < self.start_count:
                raise ValueError(f"reset: start {start}: the scenario's starts are 0 to "
                                 f"{self.start_count - 1}")
        return super().reset(start, _angles(q_deg, "reset: q_deg"), _seed(seed, "reset: seed"))

    def step(self, index=None, q_deg=None):
        """To neighbour `index` of Algorithm 1 (joint j's +delta_q is 2j, -delta_q 2j + 1) or to
        the joint target q_deg (degrees); returns (observation, info). A step refused (visited,
        unsafe) leaves the robot where it is, with info's move and times None."""
        if index is not None:
            index = _integer(index, "step: index")
            if not 0 <= index < 2 * self.dof:
                raise ValueError(f"step: index {index}: the neighbours are 0 to {2 * self.dof - 1}")
        return super().step(index, _angles(q_deg, "step: q_deg"))

    def write(self, out_dir):
        """The trial's files, as `sfnn-bench explore` writes them, into out_dir."""
        super().write(os.fspath(out_dir))

    def steps(self):
        """The trial's steps.csv so far, as a DataFrame."""
        import pandas
        return pandas.read_csv(io.StringIO(self.steps_csv()))


def _integer(value, what):
    """value as operator.index takes it (an int, numpy's integers, a 0-d integer array); a bool,
    a float or anything else raises TypeError naming `what`."""
    if not isinstance(value, (bool, np.bool_)):
        try:
            return operator.index(value)
        except TypeError:
            pass
    raise TypeError(f"{what}: expected an integer, got {value!r} ({type(value).__name__})")


def _seed(value, what):
    if value is None:
        return None
    seed = _integer(value, what)
    if not 0 <= seed < 2**64:
        raise ValueError(f"{what}: {seed} is not a seed (0 to 2**64 - 1)")
    return seed


def _angles(value, what):
    """Joint angles in degrees as a list of floats, or None."""
    if value is None:
        return None
    try:
        angles = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        angles = None
    if angles is None or angles.ndim != 1:
        raise TypeError(f"{what}: expected a sequence of joint angles in degrees, got {value!r}")
    return angles.tolist()


from . import results  # noqa: E402
from .gym_env import GirderEnv  # noqa: E402  (it needs Episode)

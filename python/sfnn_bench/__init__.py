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
import os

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
        super().__init__(os.fspath(scenario), seed, strategy, threads,
                         json.dumps(set) if set else "")

    def steps(self):
        """The trial's steps.csv so far, as a DataFrame."""
        import pandas
        return pandas.read_csv(io.StringIO(self.steps_csv()))


from . import results  # noqa: E402
from .gym_env import GirderEnv  # noqa: E402  (it needs Episode)

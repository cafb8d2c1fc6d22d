"""GirderEnv: a Gymnasium-style environment over sfnn_bench.Episode.

The contract (gymnasium.Env's):
- reset(seed=None, options=None) -> (obs, info). options: {"start": k} (a scenario start index)
  or {"q_deg": [...]}; without either, the start index is drawn from the environment's own
  generator (seeded by `seed`). A seed also becomes the run seed of the trial (sensor noise,
  encoder error), so reset(seed=s, options=o) gives the same episode every time.
- step(action) -> (obs, reward, terminated, truncated, info). The action is a neighbour index of
  Algorithm 1 (joint j + delta_q is 2j, - delta_q is 2j + 1, as Episode.candidates() orders them);
  info["action_mask"] marks the ones safe to take (end pose and motion checked); an unsafe one
  raises ValueError.
- reward: -1 for every scan the action costs; no other term. An episode's return is minus the
  scans after the start scan, so maximising it is the paper's measure (scans to detection).
- terminated: the key feature is detected (end "found"), or no action is safe (end
  "no_candidate"); truncated: c_max scans taken without detection (end "c_max"). The start scan
  alone can end an episode (c_max 1, or nothing safe to take from the start): reset()'s
  info["end"] then says so, and step() raises until the next reset().
- obs: {"depth": uint16 H x W (mm, 0 = no return), "q_deg": float32 (dof,), "camera_pose":
  float32 4 x 4 (camera to world), "map": int64 (3,) unknown, free, occupied cells}; info holds
  the whole Episode observation (planes, detection), the candidates, and the move's audit.

It uses gymnasium's spaces when gymnasium is importable, and small stand-ins with the same
attributes (n, shape, dtype, contains, sample) without it.
"""

import numpy as np

try:  # pragma: no cover - depends on the machine
    import gymnasium
    from gymnasium import spaces as _spaces
except ImportError:  # Debian 12 has no gymnasium package
    gymnasium = None
    _spaces = None


class _Discrete:
    def __init__(self, n):
        self.n = int(n)
        self.shape = ()
        self.dtype = np.dtype(np.int64)
        self._rng = np.random.default_rng()

    def seed(self, seed=None):
        self._rng = np.random.default_rng(seed)

    def sample(self, mask=None):
        choices = np.arange(self.n) if mask is None else np.flatnonzero(mask)
        return int(self._rng.choice(choices))

    def contains(self, x):  # as gymnasium's: an int, or a numpy integer scalar or 0-d array
        integer = isinstance(x, int) or (isinstance(x, (np.generic, np.ndarray)) and x.shape == ()
                                         and np.issubdtype(x.dtype, np.integer))
        return integer and 0 <= int(x) < self.n


class _Box:
    def __init__(self, low, high, shape, dtype):
        self.low, self.high, self.shape, self.dtype = low, high, tuple(shape), np.dtype(dtype)

    def contains(self, x):
        x = np.asarray(x)
        return x.shape == self.shape and x.dtype == self.dtype and bool(
            np.all(x >= self.low) and np.all(x <= self.high))


class _Dict:
    def __init__(self, spaces):
        self.spaces = dict(spaces)

    def __getitem__(self, key):
        return self.spaces[key]

    def contains(self, x):
        return isinstance(x, dict) and x.keys() == self.spaces.keys() and all(
            s.contains(x[k]) for k, s in self.spaces.items())


def _discrete(n):
    return _spaces.Discrete(n) if _spaces else _Discrete(n)


def _box(low, high, shape, dtype):
    return _spaces.Box(low, high, shape, dtype) if _spaces else _Box(low, high, shape, dtype)


def _dict(d):
    return _spaces.Dict(d) if _spaces else _Dict(d)


class GirderEnv(gymnasium.Env if gymnasium else object):
    """A box girder to explore: scans until the tunnel or manhole is detected, as Table II counts
    them. See the module's docstring for the contract."""

    metadata = {"render_modes": []}
    reward_per_scan = -1.0

    def __init__(self, scenario, threads=1, set=None):
        from . import Episode
        self._scenario, self._threads, self._set = scenario, threads, set
        self._episode = Episode(scenario, threads=threads, set=set)
        height, width = self._episode.image_shape
        dof = self._episode.dof
        self.action_space = _discrete(2 * dof)
        self.observation_space = _dict({
            "depth": _box(0, 65535, (height, width), np.uint16),
            "q_deg": _box(-360.0, 360.0, (dof,), np.float32),
            "camera_pose": _box(-np.inf, np.inf, (4, 4), np.float32),
            "map": _box(0, np.iinfo(np.int64).max, (3,), np.int64),
        })
        self.np_random = np.random.default_rng()
        self._candidates = []

    @property
    def episode(self):
        """The Episode underneath (its steps(), write(), observation())."""
        return self._episode

    def reset(self, seed=None, options=None):
        options = dict(options or {})
        unknown = set(options) - {"start", "q_deg"}
        if unknown or len(options) > 1:
            raise ValueError(f"GirderEnv.reset: options {options!r}: give at most one of "
                             "'start' (a scenario start index) and 'q_deg' (joint angles, degrees)")
        if seed is not None:
            from . import _seed
            seed = _seed(seed, "GirderEnv.reset: seed")
            self.np_random = np.random.default_rng(seed)
            if hasattr(self.action_space, "seed"):
                self.action_space.seed(seed)
        if "q_deg" in options:
            obs = self._episode.reset(q_deg=options["q_deg"], seed=seed)
        else:
            start = options.get("start")
            if start is None:
                start = int(self.np_random.integers(self._episode.start_count))
            obs = self._episode.reset(start=start, seed=seed)
        return self._observe(obs, {"verdict": "", "move": None, "end": None})

    def step(self, action):
        if self._episode.done:
            raise RuntimeError("GirderEnv.step: the episode has ended; call reset()")
        if not self.action_space.contains(action):
            raise ValueError(f"GirderEnv.step: action {action!r} is not in 0..{self.action_space.n - 1}")
        chosen = self._candidates[int(action)]
        if not chosen["safe"]:
            raise ValueError(f"GirderEnv.step: action {int(action)} is {chosen['verdict']}: "
                             f"{chosen['reason']} (info['action_mask'] marks the safe ones)")
        obs, info = self._episode.step(int(action))
        observed, step_info = self._observe(obs, info)
        end = self._episode.end
        terminated = end in ("found", "no_candidate")
        truncated = end == "c_max"
        return observed, self.reward_per_scan, terminated, truncated, step_info

    def _observe(self, obs, info):
        self._candidates = [] if self._episode.done else self._episode.candidates()
        mask = np.array([c["safe"] for c in self._candidates], dtype=bool)
        if not self._episode.done and not mask.any():
            self._episode.end_without_candidate()  # nothing safe to take: the episode ends
            self._candidates = []
        if mask.size == 0:
            mask = np.zeros(self.action_space.n, dtype=bool)
        observed = {
            "depth": obs["depth"],
            "q_deg": np.asarray(obs["q_deg"], dtype=np.float32),
            "camera_pose": np.asarray(obs["camera_pose"], dtype=np.float32),
            "map": np.array([obs["map"]["unknown"], obs["map"]["free"], obs["map"]["occupied"]],
                            dtype=np.int64),
        }
        info = dict(info)
        info.update(action_mask=mask, candidates=self._candidates, observation=obs,
                    end=self._episode.end, scans=obs["scans"])
        return observed, info

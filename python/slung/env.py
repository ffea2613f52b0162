"""slung.env: learning environments on Slung's closed loop (docs/env.md).

    env = slung.env.SlungEnv("sec5", set={"plant": "kane"})
    obs, info = env.reset(seed=1)
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())

    venv = slung.env.VectorSlungEnv(4, threads=2, set={"plant": "kane"})
    obs, infos = venv.reset(seed=[1, 2, 3, 4])

The action is the outer loop's command once per outer period (N x 3 forces,
N, F_I; with yaw=True also N yaw angles, rad): a correction to the paper's
controller (mode="residual", default; its command is info["paper_command"])
or the command itself (mode="direct"). The observation, the reward terms and
the status are described in docs/env.md.
"""
import os

import numpy as np

try:
    import tomllib  # Python >= 3.11
except ImportError:  # pragma: no cover
    tomllib = None

from . import _core
from ._native import _assignments, _call, _raise_for, _toml_value

try:  # Gymnasium is optional: without it the envs have the same duck-typed API.
    import gymnasium as _gym
except ImportError:  # pragma: no cover - depends on the machine
    _gym = None

REWARD_TERMS = ("position", "velocity", "attitude", "effort", "slack", "tension")
DEFAULT_REWARD = {"position": 1.0, "velocity": 0.1, "attitude": 0.1, "effort": 0.0, "slack": 1.0,
                  "tension": 0.0, "tension_limit_N": float("inf")}


class Box:
    """A box space: `shape`, `low`, `high`, `dtype`, sample() and contains()
    (gymnasium.spaces.Box when gymnasium is installed)."""

    def __init__(self, low, high, shape, dtype=np.float64, seed=None):
        self.shape = tuple(shape)
        self.dtype = np.dtype(dtype)
        self.low = np.broadcast_to(np.asarray(low, dtype=self.dtype), self.shape).copy()
        self.high = np.broadcast_to(np.asarray(high, dtype=self.dtype), self.shape).copy()
        self.np_random = np.random.default_rng(seed)

    def seed(self, seed=None):
        self.np_random = np.random.default_rng(seed)

    def sample(self):
        low = np.where(np.isfinite(self.low), self.low, -1.0)
        high = np.where(np.isfinite(self.high), self.high, 1.0)
        return self.np_random.uniform(low, high).astype(self.dtype)

    def contains(self, x):
        x = np.asarray(x)
        return x.shape == self.shape and bool(np.all(x >= self.low) and np.all(x <= self.high))

    def __repr__(self):
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"


def _box(low, high, shape):
    if _gym is not None:
        return _gym.spaces.Box(low=low, high=high, shape=tuple(shape), dtype=np.float64)
    return Box(low, high, shape)


def _spec_text(experiment, set, vary, seed, run):
    """The campaign spec that draws episode `run`: [base] = set, [[vary]] = vary."""
    lines = [f"experiment = {_toml_value(experiment, 'experiment')}", f"runs = {run + 1}",
             f"seed = {int(seed)}", "[base]"]
    lines += [f"{key} = {_toml_value(value, key)}" for key, value in (set or {}).items()]
    for entry in vary:
        if not isinstance(entry, dict) or "key" not in entry:
            raise TypeError(f"vary entries are dicts in the campaign spec's [[vary]] format, e.g. "
                            f"{{'key': 'payload.mass_kg', 'uniform': [1.2, 1.6]}}; got {entry!r}")
        lines.append("[[vary]]")
        lines += [f"{k} = {_toml_value(v, k)}" for k, v in entry.items()]
    return "\n".join(lines) + "\n"


class _Episodes:
    """Draws each episode's config: the configured run, or with a reset seed or
    `vary` entries the campaign sampler's run `index` of seed `seed`."""

    def __init__(self, experiment, set, vary, default_seed=1):
        self.experiment, self.set, self.vary = experiment, dict(set or {}), list(vary or [])
        self.assignments = _assignments(self.set)
        self.seed, self.index, self.default_seed = None, 0, default_seed

    def next(self, seed):
        if seed is not None:
            if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
                raise ValueError(f"seed = {seed!r}: give a non-negative integer")
            self.seed, self.index = int(seed), 0
        spec = ""
        if self.seed is not None or self.vary:
            base_seed = self.seed if self.seed is not None else self.default_seed
            spec = _spec_text(self.experiment, self.set, self.vary, base_seed, self.index)
        result = _core.env_sample(self.experiment, self.assignments, spec, self.index)
        if result["code"] != 0:
            _raise_for(result, "slung.env")
        self.index += 1
        return result["text"]


def _weights(reward):
    weights = dict(DEFAULT_REWARD)
    for key, value in (reward or {}).items():
        if key not in DEFAULT_REWARD:
            raise ValueError(f"reward[{key!r}]: not a reward term; use {', '.join(DEFAULT_REWARD)}")
        weights[key] = float(value)
    return weights


def _session(experiment, mode, yaw, reward):
    if mode not in ("residual", "direct"):
        raise ValueError(f"mode = {mode!r}: use 'residual' (the paper's command + the action) or 'direct'")
    # The file check is SlungEnv.reset's: an env replaces its own episode file.
    return _core.EnvSession(experiment, mode, bool(yaw), _weights(reward), True,
                            _call("env.SlungEnv", experiment))


def _spaces(session, mode, action_bound_N):
    n, size = session.num_quads, session.action_size
    bound = action_bound_N if action_bound_N is not None else (
        0.5 if mode == "residual" else 3.0) * session.hover_force_N
    high = np.full(size, float(bound))
    if size == 4 * n:
        high[3 * n:] = np.pi
    return _box(-high, high, (size,)), _box(-np.inf, np.inf, (session.observation_size,))


class SlungEnv(_gym.Env if _gym is not None else object):
    """One closed-loop experiment ("sec5", "sec6-*") stepped once per outer
    period; `set` takes config keys as slung.run does. Options: mode
    ("residual" or "direct"), yaw (act on the quad yaw too), reward (weights
    of REWARD_TERMS, and tension_limit_N), vary ([[vary]] entries drawn per
    episode), action_bound_N (the action space's bound), out (write each
    episode to this run file, replaced at each reset) and force."""

    metadata = {"render_modes": []}

    def __init__(self, experiment="sec5", set=None, mode="residual", yaw=False, reward=None, vary=None,
                 action_bound_N=None, out=None, force=False):
        self._episodes = _Episodes(experiment, set, vary)
        self._session = _session(experiment, mode, yaw, reward)
        self._out, self._force = (os.fspath(out) if out else ""), bool(force)
        self._started = False
        self.episode_config = None
        self._session.reset(self._episodes.next(None), "")  # the spaces, from the first episode's loop
        self._episodes.index = 0
        self.action_space, self.observation_space = _spaces(self._session, mode, action_bound_N)
        self.period_s = self._session.period_s

    def reset(self, seed=None, options=None):
        """Starts an episode; returns (observation, info). `seed` restarts the
        draws of the episode configs (the run's `seed` key and the vary entries)."""
        if seed is not None and _gym is not None:
            super().reset(seed=seed)
        if self._out and not self._force and os.path.lexists(self._out):
            raise FileExistsError(f"'{self._out}' already exists; pass force=True to overwrite it or "
                                  "choose another out")
        text = self._episodes.next(seed)
        obs, _, _, _, info = self._session.reset(text, self._out)
        self._force = True  # later episodes replace this env's own file
        self.episode_config = tomllib.loads(text)  # the episode's effective configuration
        self._started = True
        return obs, info

    def step(self, action):
        """(observation, reward, terminated, truncated, info) after one outer period."""
        if not self._started:
            raise RuntimeError("call reset() before step()")
        action = np.asarray(action, dtype=np.float64).reshape(-1)
        return self._session.step(action)

    def close(self):
        self._session.close()


class VectorSlungEnv:
    """num_envs SlungEnvs stepped together in C++ threads (the GIL released),
    with stacked arrays and Gymnasium 1.x's next-step autoreset: the step
    after an episode ended resets that env (its action is ignored, reward 0).
    Options as SlungEnv (no `out`); threads defaults to the number of CPUs."""

    metadata = {"autoreset_mode": "NextStep"}

    def __init__(self, num_envs, threads=None, experiment="sec5", set=None, mode="residual", yaw=False,
                 reward=None, vary=None, action_bound_N=None):
        if isinstance(num_envs, bool) or not isinstance(num_envs, int) or num_envs < 1:
            raise ValueError(f"num_envs = {num_envs!r}: give a positive number of environments")
        threads = (os.cpu_count() or 1) if threads is None else threads
        if isinstance(threads, bool) or not isinstance(threads, int) or threads < 1:
            raise ValueError(f"threads = {threads!r}: give a positive number of threads")
        self.num_envs, self.threads = num_envs, threads
        # Unseeded, env i draws as if seeded with 1 + i (a SlungEnv as if with 1).
        self._episodes = [_Episodes(experiment, set, vary, 1 + i) for i in range(num_envs)]
        self._sessions = [_session(experiment, mode, yaw, reward) for _ in range(num_envs)]
        self._sessions[0].reset(self._episodes[0].next(None), "")
        self._episodes[0].index = 0
        self.single_action_space, self.single_observation_space = _spaces(self._sessions[0], mode, action_bound_N)
        self.single_period_s = self._sessions[0].period_s
        a, o = self.single_action_space, self.single_observation_space
        self.action_space = _box(np.tile(a.low, (num_envs, 1)), np.tile(a.high, (num_envs, 1)),
                                 (num_envs,) + a.shape)
        self.observation_space = _box(-np.inf, np.inf, (num_envs,) + o.shape)
        self._done = np.zeros(num_envs, dtype=bool)
        self._started = False

    def reset(self, seed=None, options=None):
        """Resets every env; `seed` is one int (env i gets seed + i) or a list."""
        seeds = ([None] * self.num_envs if seed is None else
                 [seed + i for i in range(self.num_envs)] if isinstance(seed, (int, np.integer)) else list(seed))
        if len(seeds) != self.num_envs:
            raise ValueError(f"{len(seeds)} seeds for {self.num_envs} environments")
        configs = [e.next(s) for e, s in zip(self._episodes, seeds)]
        obs, _, _, _, infos = self._batch(np.zeros((self.num_envs,) + self.single_action_space.shape), configs)
        self._done[:] = False
        self._started = True
        return obs, self._stack(infos)

    def step(self, actions):
        if not self._started:
            raise RuntimeError("call reset() before step()")
        actions = np.asarray(actions, dtype=np.float64).reshape((self.num_envs,) + self.single_action_space.shape)
        configs = [e.next(None) if d else "" for e, d in zip(self._episodes, self._done)]
        obs, reward, terminated, truncated, infos = self._batch(actions, configs)
        self._done = np.logical_or(terminated, truncated)
        return obs, reward, terminated, truncated, self._stack(infos)

    def _batch(self, actions, configs):
        obs, reward, terminated, truncated, infos = _core.env_step_many(
            self._sessions, np.ascontiguousarray(actions), configs, min(self.threads, self.num_envs))
        return obs, reward, np.asarray(terminated, dtype=bool), np.asarray(truncated, dtype=bool), infos

    @staticmethod
    def _stack(infos):
        out = {}
        for key in infos[0]:
            values = [info[key] for info in infos]
            out[key] = values if key in ("status", "reward_terms") else np.stack([np.asarray(v) for v in values])
        return out

    def close(self):
        for s in self._sessions:
            s.close()

"""SnakebotEnv: the trial of seed Fig. 2 one 50 ms control step at a time, driven by your own controller,
with Gymnasium's API (docs/PYTHON.md "SnakebotEnv"). The trial, its validity rules and its score are the
library's (python/src/step_environment.h): this file adds Gymnasium's types around them.

With gymnasium importable the class is a gymnasium.Env with Box spaces and "Snakebot-v0" is registered;
without it, it has the same methods and observation_space / action_space with the same bounds, as plain
attributes (low, high, shape, dtype, sample(), contains()).
"""
import math

import numpy as np

from . import _snakebot

try:
    import gymnasium
    from gymnasium import spaces as _spaces
except ImportError:  # gymnasium is optional: not in Debian 12
    gymnasium = None
    _spaces = None


class PlainBox:
    """The bounds of a gymnasium.spaces.Box, for when gymnasium is not installed."""

    def __init__(self, low, high, dtype=np.float64):
        self.low = np.asarray(low, dtype=dtype)
        self.high = np.asarray(high, dtype=dtype)
        self.shape = self.low.shape
        self.dtype = np.dtype(dtype)
        self._rng = np.random.default_rng()

    def seed(self, seed=None):
        self._rng = np.random.default_rng(seed)

    def sample(self):
        """Uniform within finite bounds (every action bound is finite)."""
        return self._rng.uniform(self.low, self.high).astype(self.dtype)

    def contains(self, x):
        x = np.asarray(x)
        return x.shape == self.shape and bool(np.all(x >= self.low) and np.all(x <= self.high))

    def __repr__(self):
        return f"PlainBox(shape={self.shape}, dtype={self.dtype})"


def _box(low, high):
    if _spaces is not None:
        return _spaces.Box(low=np.asarray(low), high=np.asarray(high), dtype=np.float64)
    return PlainBox(low, high)


_Base = gymnasium.Env if gymnasium is not None else object


class SnakebotEnv(_Base):
    """One trial of the config's world, damage and task (world=, damage=, task= as the CLI's --world,
    --damage, --task, over config or the defaults).

    Action: the 28 desired joint angles of one control step, angle_h of joints 0-13 then angle_v (rad),
    clamped to the stops (+-50 deg) as a genome's are; a non-finite value or another shape raises ValueError.
    Observation (77 float64, slices in observation_slices): joint angles and their rates over the last
    step, the centre of mass's position and velocity, the segments' contacts during the last step.
    Reward: the increase of the task's fitness of the trial so far, so that an episode's rewards add up to
    its fitness (evaluate()'s for the same commands; floating-point rounding aside).
    terminated: the trial became invalid (info["flags"]: "launch", "nonfinite", "explosion"; judged at the
    end, "flat:launch" in the obstacle worlds, "frozen:launch" / "healthy:launch" with
    validity.launch_damage = "controller");
    truncated: every control step ran. info["score"] at the end
    is evaluate()'s dict for the episode.
    """

    metadata = {"render_modes": []}

    def __init__(self, world=None, damage=None, task=None, config=None):
        from . import Config, _config_source  # the package imports this module first

        self._config = config.copy() if config is not None else Config()
        if not isinstance(self._config, Config):
            raise ValueError(f"config: expected a snakebot.Config, not {type(config).__name__}")
        self._scenario = (world, damage, task)
        self._config_source = _config_source
        self._core = _snakebot._StepEnvironment(_config_source(self._config), world, damage, task)
        joints, segments = self._core.joints, self._core.segments
        stop = self._core.stop_radians
        self.action_space = _box([-stop] * (2 * joints), [stop] * (2 * joints))
        self.observation_slices = {
            "angle_h": slice(0, joints),
            "angle_v": slice(joints, 2 * joints),
            "rate_h": slice(2 * joints, 3 * joints),
            "rate_v": slice(3 * joints, 4 * joints),
            "com": slice(4 * joints, 4 * joints + 3),
            "com_velocity": slice(4 * joints + 3, 4 * joints + 6),
            "contacts": slice(4 * joints + 6, 4 * joints + 6 + segments),
        }
        low = np.full(self._core.observation_size, -np.inf)
        high = np.full(self._core.observation_size, np.inf)
        for name in ("angle_h", "angle_v"):  # universal joints' angles, as ODE measures them
            low[self.observation_slices[name]], high[self.observation_slices[name]] = -math.pi, math.pi
        low[self.observation_slices["contacts"]], high[self.observation_slices["contacts"]] = 0.0, 1.0
        self.observation_space = _box(low, high)
        self.max_steps = self._core.steps
        self.control_dt = self._core.control_dt
        if gymnasium is None:
            self.np_random = np.random.default_rng()

    def reset(self, seed=None, options=None):
        """A new trial at its start: (observation, info). The physics is deterministic, so `seed` seeds only
        np_random (for your policy's randomness); options={"world_seed": N} rebuilds the world with
        world.seed = N (the layout of boxes, burial, rugged)."""
        if gymnasium is not None:
            super().reset(seed=seed)
        elif seed is not None:
            self.np_random = np.random.default_rng(seed)
        if options and "world_seed" in options:
            self._config = self._config.copy().set("world.seed", int(options["world_seed"]))
            self._core = _snakebot._StepEnvironment(self._config_source(self._config), *self._scenario)
        unknown = set(options or {}) - {"world_seed"}
        if unknown:
            raise ValueError(f"reset: unknown option {sorted(unknown)[0]!r} (known: 'world_seed')")
        self._steps = 0
        return self._core.reset(), {"valid": True, "flags": [], "step": 0}

    def step(self, action):
        """One control step: (observation, reward, terminated, truncated, info)."""
        try:
            action = np.asarray(action, dtype=np.float64)
        except (TypeError, ValueError) as e:
            raise ValueError(f"action: not an array of numbers ({e})") from None
        obs, reward, terminated, truncated, info = self._core.step(action)
        self._steps += 1
        info["step"] = self._steps
        return obs, reward, terminated, truncated, info

    def render(self):
        """Nothing to draw step by step: snakebot.record() and `snakebot replay` draw a trial."""
        return None

    def close(self):
        pass


if gymnasium is not None and "Snakebot-v0" not in gymnasium.registry:
    gymnasium.register(id="Snakebot-v0", entry_point="snakebot.env:SnakebotEnv")

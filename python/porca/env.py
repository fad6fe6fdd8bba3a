"""A step-by-step environment in Gymnasium's API (docs/PYTHON.md, "The environment").

``CrowdDrivingEnv(scenario)`` wraps porca.World: ``reset(seed=...) -> (obs, info)`` and
``step(action) -> (obs, reward, terminated, truncated, info)``. Gymnasium is not a dependency;
when it is importable the environment subclasses ``gymnasium.Env`` and uses its spaces.

Action: Discrete(3), the paper's speed actions in DESPOT's order: 0 ACCELERATE, 1 MAINTAIN,
2 DECELERATE (the path follower steers).

Observation: a float64 vector of 8 + 6 K values (K = ``max_pedestrians``), all in the world frame:
  ego:        x (m), y (m), cos heading, sin heading, speed (m/s), path left (m),
              goal dx (m), goal dy (m)
  per person: dx (m), dy (m) from the vehicle, vx (m/s), vy (m/s), radius (m), 1 (a row in use);
              the K nearest people present, nearest first; unused rows are zeros.

Reward per step, the paper's terms (its POMDP's reward, §V-B4): -1000 (v^2 + 0.5) for each new
collision in the step (v: the speed, m/s), (v - v_max) / v_max for going slower than the vehicle
can, -0.1 for an ACCELERATE or DECELERATE; 0 once the goal is reached.
terminated: the goal reached; truncated: the scenario's time limit passed first.
"""
from __future__ import annotations

import math

import numpy as np

from . import InputError, Rng, World, load_scenario
from ._porca import Command, SpeedAction

try:  # optional: not packaged for Debian 12
    import gymnasium as _gym
    from gymnasium import spaces as _spaces
except ImportError:  # pragma: no cover - exercised where gymnasium is absent
    _gym = None
    _spaces = None

_ACTIONS = (SpeedAction.ACCELERATE, SpeedAction.MAINTAIN, SpeedAction.DECELERATE)
COLLISION_REWARD = -1000.0
ACTION_PENALTY = -0.1


class Discrete:
    """{0, ..., n - 1} (gymnasium.spaces.Discrete's interface, for when gymnasium is absent)."""

    def __init__(self, n: int, seed: int | None = None):
        self.n = n
        self.shape = ()
        self.dtype = np.int64
        self._rng = Rng(0 if seed is None else seed)

    def sample(self) -> int:
        return int(self._rng.integer(self.n))

    def contains(self, x) -> bool:
        return isinstance(x, (int, np.integer)) and 0 <= int(x) < self.n

    def seed(self, seed: int) -> None:
        self._rng = Rng(seed)


class Box:
    """An n-dimensional box (gymnasium.spaces.Box's interface, for when gymnasium is absent)."""

    def __init__(self, low: np.ndarray, high: np.ndarray, dtype=np.float64):
        self.low = np.asarray(low, dtype=dtype)
        self.high = np.asarray(high, dtype=dtype)
        self.shape = self.low.shape
        self.dtype = dtype

    def contains(self, x) -> bool:
        x = np.asarray(x)
        return x.shape == self.shape and bool(np.all(x >= self.low) and np.all(x <= self.high))


_Base = _gym.Env if _gym is not None else object


class CrowdDrivingEnv(_Base):
    """One porca scenario as an episodic environment (module docstring: spaces, reward)."""

    metadata = {"render_modes": []}

    def __init__(self, scenario, max_pedestrians: int = 20, planner_name: str = "gym", trace: bool = False):
        if isinstance(scenario, str):
            scenario = load_scenario(scenario)
        if not isinstance(max_pedestrians, int) or not 0 <= max_pedestrians <= 1000:
            raise InputError(f"max_pedestrians {max_pedestrians!r}: expected an integer in [0, 1000]")
        self.scenario = scenario
        self.max_pedestrians = max_pedestrians
        self.planner_name = planner_name
        self.trace = trace
        n = 8 + 6 * max_pedestrians
        high = np.full(n, np.finfo(np.float64).max)
        self.observation_space = (_spaces.Box(-high, high, dtype=np.float64) if _spaces
                                  else Box(-high, high))
        self.action_space = _spaces.Discrete(3) if _spaces else Discrete(3)
        self._world: World | None = None
        self._seeds: Rng | None = None
        self._collisions = 0
        self.trial_seed: int | None = None

    # -- Gymnasium API -------------------------------------------------------------------------
    def reset(self, *, seed: int | None = None, options=None):
        if _gym is not None:
            super().reset(seed=seed)
        if seed is not None:
            self._seeds = Rng(int(seed))
        elif self._seeds is None:
            self._seeds = Rng(0)
        self.trial_seed = int(self._seeds.next() >> 1)  # a trial seed, as porca run --seed takes
        self._world = World(self.scenario, self.trial_seed, planner=self.planner_name, trace=self.trace)
        self._collisions = 0
        obs = self._world.observe()
        return self._vector(obs), {"trial_seed": self.trial_seed, "time": obs.time}

    def step(self, action):
        if self._world is None:
            raise RuntimeError("CrowdDrivingEnv.step before reset")
        if self._world.done:
            raise RuntimeError("CrowdDrivingEnv.step after the episode ended: call reset")
        if isinstance(action, np.ndarray) and action.shape == ():
            action = action.item()
        if isinstance(action, bool) or not isinstance(action, (int, np.integer)) or not 0 <= int(action) < 3:
            raise InputError(f"CrowdDrivingEnv.step: action {action!r}: expected 0 (ACCELERATE), 1 (MAINTAIN) or "
                             "2 (DECELERATE)")
        a = int(action)
        self._world.step(Command(_ACTIONS[a]))
        obs = self._world.observe()
        collisions = self._world.collisions
        new_collisions = collisions - self._collisions
        self._collisions = collisions
        v = obs.vehicle_speed
        terminated = self._world.reached_goal
        truncated = self._world.done and not terminated
        vmax = self.scenario.max_speed
        reward = new_collisions * COLLISION_REWARD * (v * v + 0.5)
        if not terminated:
            reward += (v - vmax) / vmax + (ACTION_PENALTY if a != 1 else 0.0)
        info = {"time": obs.time, "collisions": collisions}
        if self._world.done:
            info["record"] = self._world.result()
        return self._vector(obs), float(reward), bool(terminated), bool(truncated), info

    def render(self):
        return None

    def close(self):
        self._world = None

    # -- helpers ------------------------------------------------------------------------------
    @property
    def world(self) -> World | None:
        """The episode's porca.World (its result() is the CLI's trial record)."""
        return self._world

    def _vector(self, obs) -> np.ndarray:
        k = self.max_pedestrians
        out = np.zeros(8 + 6 * k)
        x, y, heading = obs.vehicle_pose
        goal = self.scenario.vehicle_goal
        out[:8] = (x, y, math.cos(heading), math.sin(heading), obs.vehicle_speed,
                   max(obs.path_length - obs.path_arc, 0.0), goal[0] - x, goal[1] - y)
        if k == 0:
            return out
        rel = obs.pedestrian_positions - np.array([x, y])
        if len(rel):
            order = np.argsort(np.hypot(rel[:, 0], rel[:, 1]), kind="stable")[:k]
            rows = np.column_stack([rel[order], obs.pedestrian_velocities[order], obs.pedestrian_radii[order],
                                    np.ones(len(order))])
            out[8:8 + rows.size] = rows.ravel()
        return out

"""Gymnasium environments over the FMU: end-to-end path following and the two PID-assisted agents.

Each environment owns one FMU instance for its whole life. `reset` draws the episode (random path seed, start
within 5 m of the first waypoint, current seed) from the environment's `np_random` and hands it to the FMU as
fixed parameters through `fmi2Reset` and a new initialization; `step` writes the action, advances the FMU by
`dt` and reads the paper's observation vector, already normalized by the FMU.

The path and current seeds are drawn uniformly from the `train` split of configs/scenarios.toml only
(`seed_suite`, default `standard`), which is disjoint from the seeds of the validation and test scenarios.
"""

from __future__ import annotations

import math
from typing import Any, ClassVar

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from . import rewards
from .fmu import FmuInstance, load_model
from .suite import train_range

FIN_MAX = math.pi / 6  # rad per unit of normalized fin command
PATHS = ("random", "test")
CURRENTS = ("none", "training", "test")
STARTS = ("random", "waypoint")
SEED_PARAMETERS = ("path_seed", "current.seed")


def parse_waypoints(text: str) -> list[tuple[float, float, float]]:
    """`"x,y,z; x,y,z; ..."` as a list of points (the FMU's grammar; it reports malformed strings itself)."""
    points = []
    for item in text.split(";"):
        if item.strip():
            coords = [float(c) for c in item.split(",")]
            if len(coords) != 3:
                raise ValueError(f"waypoint {item.strip()!r} does not have 3 coordinates")
            points.append((coords[0], coords[1], coords[2]))
    return points


class AuvFmuEnv(gym.Env):
    """Common machinery; subclasses fix the observation, the actuators the agent drives and the reward."""

    metadata: ClassVar[dict[str, Any]] = {"render_modes": []}
    obs_prefix: ClassVar[str] = ""
    action_inputs: ClassVar[tuple[str, ...]] = ()
    autopilots: ClassVar[dict[str, bool]] = {}

    def __init__(
        self,
        fmu: str | None = None,
        path: str = "random",
        current: str = "none",
        start: str = "random",
        start_radius: float = 5.0,
        n_waypoints: int = 12,
        max_steps: int = 10_000,
        min_reward: float = -500.0,
        dt: float = 0.1,
        integrator: str | None = None,
        internal_step: float | None = None,
        parameters: dict[str, Any] | None = None,
        extra_outputs: tuple[str, ...] = (),
        seed_suite: str = "standard",
        suites_file: str | None = None,
    ):
        if current not in CURRENTS:
            raise ValueError(f"current must be one of {', '.join(CURRENTS)}, not {current!r}")
        if start not in STARTS:
            raise ValueError(f"start must be one of {', '.join(STARTS)}, not {start!r}")
        if path not in PATHS:
            parse_waypoints(path)
        self.model = load_model(fmu)
        self.path_mode, self.current, self.start = path, current, start
        self.start_radius, self.n_waypoints = float(start_radius), int(n_waypoints)
        self.max_steps, self.min_reward, self.dt = int(max_steps), float(min_reward), float(dt)
        # Training seeds: the suite's train split only, so that no evaluation scenario is ever trained on.
        self.seed_range = train_range(seed_suite, suites_file)

        self.obs_names = self.model.names(self.obs_prefix)
        self.n_obs = len(self.obs_names)
        self.fmu = FmuInstance(
            self.model, list(self.action_inputs), self.obs_names + list(extra_outputs), ["path_complete"]
        )
        self.observation_space = spaces.Box(-1.0, 1.0, (self.n_obs,), np.float32)

        fixed: dict[str, Any] = dict(self.autopilots)
        fixed["current.model"] = {"none": "input_only", "training": "gauss_markov", "test": "constant"}[current]
        if current == "training":
            fixed["current.randomize"] = True
        if integrator is not None:
            fixed["integrator"] = integrator
        if internal_step is not None:
            fixed["internal_step"] = internal_step
        if path == "random":
            fixed["waypoints"] = ""
            fixed["n_waypoints"] = self.n_waypoints
        elif path != "test":
            fixed["waypoints"] = path
        fixed.update(parameters or {})
        self._fixed = fixed
        self._first_waypoint = self._find_first_waypoint()

        self.steps = 0
        self.episode_reward = 0.0
        self.episode_seeds: dict[str, int] = {}

    def _find_first_waypoint(self) -> np.ndarray:
        """The first waypoint of the path in use: the origin for random paths, else read from the FMU's `path`."""
        if self.path_mode == "random":
            return np.zeros(3)
        self.fmu.reset(self._fixed)
        return np.array(parse_waypoints(self.fmu.get(["path"])[0])[0])

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        super().reset(seed=seed)
        rng = self.np_random
        params = dict(self._fixed)
        first, last = self.seed_range
        seeds = {}
        if self.path_mode == "random":
            seeds["path_seed"] = int(rng.integers(first, last, endpoint=True))
        if self.current == "training":
            seeds["current.seed"] = int(rng.integers(first, last, endpoint=True))
        params.update(seeds)
        p0 = self._first_waypoint
        if self.start == "random":
            direction = rng.normal(size=3)
            direction /= max(float(np.linalg.norm(direction)), 1e-12)
            p0 = p0 + direction * self.start_radius * float(rng.uniform()) ** (1.0 / 3.0)
        params["start.x"], params["start.y"], params["start.z"] = (float(p0[0]), float(p0[1]), float(p0[2]))
        if options:
            params.update(options.get("parameters", {}))
        self.fmu.reset(params)
        self.episode_seeds = {k: params[k] for k in SEED_PARAMETERS if k in params}
        self.steps = 0
        self.episode_reward = 0.0
        return self.fmu.outputs[: self.n_obs].astype(np.float32), {}

    def _apply(self, action) -> float:
        """Write the clamped action to the FMU's inputs; returns what the reward needs of it."""
        raise NotImplementedError

    def _reward(self, obs: list[float], applied: float) -> float:
        raise NotImplementedError

    def step(self, action):
        applied = self._apply(action)
        fmu = self.fmu
        fmu.step(self.dt)
        out = fmu.outputs
        obs = out[: self.n_obs]
        reward = self._reward(obs.tolist(), applied)
        self.steps += 1
        self.episode_reward += reward
        complete = bool(fmu.bool_outputs[0])
        terminated = complete or self.episode_reward < self.min_reward
        truncated = not terminated and self.steps >= self.max_steps
        info = {"is_success": complete} if terminated or truncated else {}
        return obs.astype(np.float32), reward, terminated, truncated, info

    @property
    def path(self) -> str:
        """The waypoints in use, as the FMU reports them (its `path` parameter)."""
        return self.fmu.get(["path"])[0]

    def close(self):
        self.fmu.close()


def _clamp(value: float, low: float, high: float) -> float:
    return low if value < low else high if value > high else value


class PathFollowingEnv(AuvFmuEnv):
    """End-to-end: the agent drives thrust, rudder and elevator; 11 observations; the paper's Eq. (PF_reward)."""

    obs_prefix = "obs_e2e"
    action_inputs = ("n", "delta_r", "delta_s")
    autopilots: ClassVar[dict[str, bool]] = {
        "autopilot.surge": False,
        "autopilot.rudder": False,
        "autopilot.elevator": False,
    }

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.action_space = spaces.Box(np.array([0.0, -1.0, -1.0], np.float32), np.ones(3, np.float32))

    def _apply(self, action) -> float:
        n, rudder, elevator = np.asarray(action, dtype=np.float64).tolist()
        u = self.fmu.inputs
        u[0] = _clamp(n, 0.0, 1.0)
        u[1] = _clamp(rudder, -1.0, 1.0) * FIN_MAX
        u[2] = _clamp(elevator, -1.0, 1.0) * FIN_MAX
        return 0.0

    def _reward(self, obs, applied):
        return rewards.end_to_end(obs)


class CrossTrackEnv(AuvFmuEnv):
    """PID-assisted cross-track agent: rudder; elevator by the FMU's PID, thrust by its PI; Gaussian reward."""

    obs_prefix = "obs_ct"
    action_inputs = ("delta_r",)
    autopilots: ClassVar[dict[str, bool]] = {
        "autopilot.surge": True,
        "autopilot.rudder": False,
        "autopilot.elevator": True,
    }

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.action_space = spaces.Box(-1.0, 1.0, (1,), np.float32)

    def _apply(self, action) -> float:
        c = _clamp(np.asarray(action, dtype=np.float64).item(0), -1.0, 1.0)
        self.fmu.inputs[0] = c * FIN_MAX
        return c

    def _reward(self, obs, applied):
        return rewards.cross_track(obs, applied)


class VerticalTrackEnv(AuvFmuEnv):
    """PID-assisted vertical-track agent: elevator; rudder by the FMU's PID, thrust by its PI; quadratic reward."""

    obs_prefix = "obs_vt"
    action_inputs = ("delta_s",)
    autopilots: ClassVar[dict[str, bool]] = {
        "autopilot.surge": True,
        "autopilot.rudder": True,
        "autopilot.elevator": False,
    }

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.action_space = spaces.Box(-1.0, 1.0, (1,), np.float32)

    def _apply(self, action) -> float:
        c = _clamp(np.asarray(action, dtype=np.float64).item(0), -1.0, 1.0)
        self.fmu.inputs[0] = c * FIN_MAX
        return c

    def _reward(self, obs, applied):
        return rewards.vertical_track(obs, applied)


ENVS = {
    "PathFollowing": PathFollowingEnv,
    "CrossTrack": CrossTrackEnv,
    "VerticalTrack": VerticalTrackEnv,
}

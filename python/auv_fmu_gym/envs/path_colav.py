"""Path following with collision avoidance (the authors' PathColav3d): both fins from the navigation state and the
pooled sonar, episodes drawn from the colav suite's levels (`colav_levels`), the authors' reward and episode end."""

from __future__ import annotations

import math
from typing import Any, ClassVar

import numpy as np
from gymnasium import spaces

from auv_fmu_gym.basics.files import in_tree
from auv_fmu_gym.basics.registry import COLAV_MAX_STEPS
from auv_fmu_gym.envs import rewards
from auv_fmu_gym.envs.base import AuvFmuEnv
from auv_fmu_gym.envs.colav_levels import colav_levels, level_table
from auv_fmu_gym.envs.episode import parse_waypoints
from auv_fmu_gym.export.avoidance import read_avoidance
from auv_fmu_gym.suite import goal_radius

COLAV_MIN_REWARD = -1000.0
SONAR_READINGS = 225
# The authors' start, as the runtime's `start = "colav"` draws it (policy-runtime/src/suite.rs; an episode draws it
# from np_random, the runtime from its seed's stream, and python/tests/test_colav_env.py holds the two samples
# alike): x ~ -U(0, BEHIND), y, z ~ N(0, SPREAD^2) m from the first waypoint, aligned with the first segment.
COLAV_START_BEHIND = 10.0
COLAV_START_SPREAD = 5.0


class PathColavEnv(AuvFmuEnv, agent="PathColav"):
    """Path following with collision avoidance (MODEL.md section 11, the authors' PathColav3d): the agent drives the
    rudder and the elevator from `obs_colav` (78: the navigation state, the current, the course and elevation errors
    and the 8 x 8 pooled sonar), the surge PI holds 1.5 m/s; the authors' reward (`rewards.path_colav`) and episode
    end (the path's end, a cumulative reward below -1000, or 4000 steps).

    Each episode is a scenario of the `colav` suite's kind drawn from its train split: a 7-waypoint colav path
    (`path_seed`), the authors' start (x ~ -U(0, 10), y, z ~ N(0, 5^2) m from the first waypoint, aligned with the
    first segment), the spheres of `level` drawn by the FMU (`obstacle.level`, `obstacle.seed`), and at expert the
    Gauss-Markov current (`current.seed`). `level`: one of the suite's levels, or several ("a,b" or a list), of which
    each episode draws one uniformly; `set_level` changes it between episodes (a curriculum's stages).
    `collision_ends` (off by default, as the authors'): a collision terminates the episode. `info["is_success"]`
    at the end: the path complete without a collision (the suite's success); `info["collisions"]` the entries
    into the obstacles' safety zones so far; at reset `info["level"]`."""

    status_bools: ClassVar[tuple[str, ...]] = ("path_complete", "collision.occurred")
    status_ints: ClassVar[tuple[str, ...]] = ("segment", "collision.count")

    def __init__(
        self,
        level="beginner",
        collision_ends: bool = False,
        n_waypoints: int = 7,
        max_steps: int = COLAV_MAX_STEPS,
        min_reward: float = COLAV_MIN_REWARD,
        seed_suite: str = "colav",
        extra_outputs: tuple[str, ...] = (),
        **kwargs,
    ):
        taken = {"path", "current", "start", "start_radius"} & set(kwargs)
        if taken:
            raise ValueError(f"PathColavEnv draws its path, current and start from its level, not {sorted(taken)}")
        # where the levels are defined: the suite that the episodes draw from
        self._level_source = (seed_suite, kwargs.get("suites_file"), kwargs.get("fmu"))
        self.levels = colav_levels(level, *self._level_source)
        self._level_table = level_table(*self._level_source)
        self.collision_ends = bool(collision_ends)
        readings = tuple(f"sonar.closeness[{k}]" for k in range(1, SONAR_READINGS + 1))
        own = ("phi", "p", "x", "y", "z", *readings)
        super().__init__(
            path="random",
            current="none",
            n_waypoints=n_waypoints,
            max_steps=max_steps,
            min_reward=min_reward,
            seed_suite=seed_suite,
            extra_outputs=own + tuple(x for x in extra_outputs if x not in own),
            **kwargs,
        )
        self.action_space = spaces.Box(-1.0, 1.0, (2,), np.float32)
        self._fixed["path_generator"] = "colav"
        names = self.output_names
        self._iphi, self._ip, first = names.index("phi"), names.index("p"), names.index(readings[0])
        # bound: the base step calls it as reward(values, applied)
        self._reward = self._colav_track_reward if self.reward_variant in rewards.COLAV_TRACK else self._colav_reward
        self._isonar = first
        self._sonar = self.fmu.outputs[first : first + SONAR_READINGS]
        self._ixyz_goal = tuple(names.index(n) for n in "xyz")
        self.goal_radius = goal_radius(seed_suite, kwargs.get("suites_file"))
        self.level = self.levels[0]

    def set_level(self, level) -> None:
        """The level(s) of the episodes from the next reset on."""
        self.levels = colav_levels(level, *self._level_source)

    def _draw_episode(self, rng: np.random.Generator) -> dict[str, Any]:
        params = dict(self._fixed)
        first, last = self.seed_range
        levels = self.levels
        self.level = level = levels[0] if len(levels) == 1 else levels[int(rng.integers(len(levels)))]
        params["path_seed"] = int(rng.integers(first, last, endpoint=True))
        offset = (
            -COLAV_START_BEHIND * float(rng.uniform()),
            COLAV_START_SPREAD * float(rng.normal()),
            COLAV_START_SPREAD * float(rng.normal()),
        )
        params["start.x"], params["start.y"], params["start.z"] = offset  # the colav path starts at the origin
        params["start.align_to_path"] = True
        obstacles, current = self._level_table[level]
        params["obstacle.level"] = "none" if obstacles is None else obstacles
        if obstacles is not None:
            params["obstacle.seed"] = int(rng.integers(-(2**31), 2**31))
        if current == "training":
            params["current.model"] = "gauss_markov"
            params["current.randomize"] = True
            params["current.seed"] = int(rng.integers(first, last, endpoint=True))
        return params

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        self._goal = None  # the path's last waypoint, read when an episode ends
        obs, info = super().reset(seed=seed, options=options)
        info["level"] = self.level
        return obs, info

    def _apply(self, action) -> tuple[float, float]:
        try:  # the fast path: a float array of shape (2,)
            rudder, elevator = action.tolist()
        except (AttributeError, TypeError, ValueError):
            rudder = None
        if type(rudder) is not float or type(elevator) is not float:
            rudder, elevator = self._action(action, (2,))
        if not (-1.0 <= rudder <= 1.0 and -1.0 <= elevator <= 1.0):
            if not (math.isfinite(rudder) and math.isfinite(elevator)):
                self._refuse_action(action)
            rudder = -1.0 if rudder < -1.0 else 1.0 if rudder > 1.0 else rudder
            elevator = -1.0 if elevator < -1.0 else 1.0 if elevator > 1.0 else elevator
        u = self._u
        (s0, o0), (s1, o1) = self._affine
        u[0] = rudder * s0 + o0
        u[1] = elevator * s1 + o1
        return rudder, elevator

    def _colav_reward(self, values, applied: tuple[float, float]) -> float:
        return rewards.path_colav(
            values[rewards.COLAV_CHI_ERR],
            values[rewards.COLAV_UPSILON_ERR],
            values[self._iphi],
            values[self._ip],
            self._sonar,
            *applied,
        )

    def _colav_track_reward(self, values, applied: tuple[float, float]) -> float:
        return rewards.path_colav_track(
            values[rewards.COLAV_CHI_ERR],
            values[rewards.COLAV_UPSILON_ERR],
            values[self._iphi],
            values[self._ip],
            self._sonar,
            *applied,
            values[self._ie],
            values[self._ih],
            *rewards.COLAV_TRACK[self.reward_variant],
        )

    reward_functions: ClassVar[dict[str, Any]] = {
        "paper": _colav_reward,
        "track": _colav_track_reward,
        "track-heavy": _colav_track_reward,
    }

    def _ends(self, info: dict[str, Any], values, done, ints, total: float, steps: int) -> tuple[bool, bool]:
        """The path's end, a collision (with `collision_ends`) or the reward floor, then the step cap; at an end
        `info["is_success"]` is the suite's success (complete, no collision, at the goal)."""
        collisions = info["collisions"] = ints[1]
        terminated = bool(done[0]) or (self.collision_ends and bool(done[1])) or total < self.min_reward
        truncated = not terminated and steps >= self.max_steps
        if terminated or truncated:
            info["is_success"] = bool(done[0]) and collisions == 0 and self._at_goal(values)
        return terminated, truncated

    def _at_goal(self, values) -> bool:
        """Whether the vehicle is within the suite's goal_radius of the path's last waypoint (the suite's success
        among obstacles, configs/scenarios.toml); always, for a suite that sets none."""
        if self.goal_radius is None:
            return True
        if self._goal is None:
            self._goal = parse_waypoints(self.fmu.get(["path"])[0])[-1]
        x, y, z = (values[i] for i in self._ixyz_goal)
        g = self._goal
        return math.sqrt((x - g[0]) ** 2 + (y - g[1]) ** 2 + (z - g[2]) ** 2) <= self.goal_radius


class ResidualColavEnv(PathColavEnv, agent="ResidualColav"):
    """Corrections on the classical avoidance rule (issue 44): the FMU's rule is on (`avoidance`: an
    `auv-fmu-avoidance` file, policies/colav_classical.json for the tuned rule; without one, the FMU's own
    `avoidance.*` values, which are the same), it bends the targets the autopilots follow, every autopilot stays on,
    and the agent adds a residual to each fin's command (in [-1, 1] x `residual_scale` rad, 10 degrees by default)
    from `obs_colav` and the two autopilot commands (rad). With zero residuals it flies the rule. The episodes, the
    reward and the ends are `PathColavEnv`'s, with the residuals as the reward's fin terms: the cost of departing
    from the rule's fins, not of using them."""

    def __init__(self, avoidance: str | None = None, parameters: dict[str, Any] | None = None, **kwargs):
        rule: dict[str, Any] = {}
        if avoidance is not None:
            found = read_avoidance(in_tree(avoidance))
            if found is None:
                raise ValueError(f"avoidance {avoidance}: not an auv-fmu-avoidance file")
            rule = dict(found)
        self.avoidance = avoidance
        super().__init__(parameters={**rule, **(parameters or {}), "avoidance.enabled": True}, **kwargs)


class PathColavTrackEnv(PathColavEnv, agent="PathColavTrack"):
    """`PathColavEnv` whose agent also sees its distance from the path (issue 44): `obs_colav` and then e/25 m and
    h/25 m (obs_ct[13], obs_ct[14], clipped to [-1, 1]), 80 entries. The authors' observation holds the angles to
    the line of sight but not the track errors, so that a reward on the distance from the path (`track`) prices a
    state the policy cannot see."""

"""What every Gymnasium environment over the FMU shares (`AuvFmuEnv`); each environment is a module of its own on
top of it (path_following, cross_track and vertical_track on one_fin, residual, path_colav; `environments.ENVS`).

Each environment owns one FMU instance for its whole life. `reset` draws the episode (random path seed, start
within 5 m of the first waypoint, current seed) from the environment's `np_random` and hands it to the FMU as
fixed parameters through `fmi2Reset` and a new initialization; `step` writes the action, advances the FMU by
`dt` and reads the paper's observation vector, already normalized by the FMU.

The path and current seeds are drawn uniformly from the `train` split of configs/scenarios.toml only
(`seed_suite`, default `standard`), which is disjoint from the seeds of the validation and test scenarios.

One step is four FMI calls through the lean ctypes path of `FmuInstance` plus one for the Integer `segment`:
fmi2SetReal (the action), fmi2DoStep, one fmi2GetReal of the observation with `e` and `h` (and the position
when rendering), fmi2GetBoolean (`path_complete`), fmi2GetInteger (`segment`). The reward is computed from the
output buffer's floats, the returned observation is a new float32 array.

Conventions:
- `reward`: the paper's (default) or a variant of `rewards.VARIANTS` (the track errors in metres).
- `fin_rate_weight`: the weight of the `-smooth` variants' fin-rate cost (default `rewards.FIN_RATE_WEIGHT`).
- `partner` (the PID-assisted environments): an exported policy of the other agent flies the other fin instead
  of the FMU's PID (co-training; `_OneFinEnv`).
- `gains`: an `auv-fmu-pid-gains` file (`auv-fmu-gym tune-pid`) whose gains the FMU's autopilots fly with (the PID a
  residual agent corrects, or the other fin's PID beside a one-fin agent).
- `residual_scale` (the residual environments): rad per unit of the residual action (default
  `basics.agents.RESIDUAL_SCALE`, 10 degrees); the observation is the one-fin agent's plus the autopilot's own
  command (`delta_r_autopilot` or `delta_s_autopilot`, in rad).
- `randomize`: training under uncertainty, {"suite", "conditions"} (envs/randomize.py); `info["uncertainty"]` at
  reset holds the condition drawn, its parameter values and the vehicle's factors.
- `partner`, `gains` and `randomize` are keywords of this class, not Gymnasium wrappers: a partner's observation
  must be among the instance's outputs and its fin is written in the agent's step; the gains are fixed parameters
  that the first waypoint's read already flies with; a randomized episode draws after the episode's own draws, from
  the same `np_random`, before the FMU's reset (a wrapper would change the order of the draws); and the native
  vector environment (`envs.native`) makes the environments of a class from these keywords.
- `info` holds `e`, `h` (m) and `segment` at every step and at reset; `is_success` (the path completed) when
  the episode ends; at reset also `parameters` (the dict handed to the FMU) and `seeds` (path and current seeds).
- Episode ends: `terminated` at the end of the path or when the episode's reward falls below `min_reward`;
  `truncated` by the environment itself after `max_steps` steps (default `MAX_EPISODE_STEPS`). The registry
  declares the same `max_episode_steps`, so the `TimeLimit` that `gym.make` adds truncates at the same step;
  an environment built directly (as `train` builds them) truncates by `max_steps` alone. A `max_steps` given to
  `gym.make` changes the environment's cap, not the TimeLimit's: the lower of the two ends the episode.
- An action of the wrong shape, or with a NaN or infinite entry, is refused with ValueError (nothing reaches the
  FMU); finite actions outside the action space are clipped to it, as the FMU clips its inputs.
- `step` before the first `reset` raises `gymnasium.error.ResetNeeded`; every call after `close` raises
  RuntimeError (`close` twice is fine); a reset after an FMU refusal recovers the instance with fmi2Reset.
- `render_mode="rgb_array"`: `render()` returns an HxWx3 uint8 frame (matplotlib's Agg canvas, no display) of
  the path and the vehicle's trajectory so far in 3D (north, east, depth).
"""

from __future__ import annotations

from typing import Any, ClassVar

import gymnasium as gym
import numpy as np
from gymnasium import spaces
from gymnasium.error import ResetNeeded

from auv_fmu_gym.basics.agents import AGENTS
from auv_fmu_gym.basics.registry import MAX_EPISODE_STEPS, STEP
from auv_fmu_gym.envs import rewards
from auv_fmu_gym.envs.actions import Actions
from auv_fmu_gym.envs.episode import SEED_PARAMETERS, check_choices, check_path, fixed_parameters, parse_waypoints
from auv_fmu_gym.envs.randomize import randomizer
from auv_fmu_gym.fmu import FmuInstance, load_model
from auv_fmu_gym.suite import train_range

_FLOAT32 = np.dtype(np.float32)  # astype with a dtype object costs less than with the type
RENDER_SIZE = (640, 480)  # pixels (width, height) of an rgb_array frame


class AuvFmuEnv(Actions, gym.Env):
    """Common machinery; subclasses fix the observation, the actuators the agent drives and the reward."""

    metadata: ClassVar[dict[str, Any]] = {"render_modes": ["rgb_array"], "render_fps": 10}
    # What the agent reads, drives and leaves to the FMU's autopilots: from `basics.agents`, by the `agent` keyword
    # of the class statement (`__init_subclass__`).
    agent: ClassVar[str] = ""
    obs_prefix: ClassVar[str] = ""
    obs_extra: ClassVar[tuple[str, ...]] = ()
    action_inputs: ClassVar[tuple[str, ...]] = ()
    autopilots: ClassVar[dict[str, bool]] = {}

    def __init_subclass__(cls, agent: str | None = None, **kwargs):
        super().__init_subclass__(**kwargs)
        if agent is not None:
            spec = AGENTS[agent]
            cls.agent, cls.obs_prefix, cls.action_inputs = agent, spec["observation"], spec["inputs"]
            cls.obs_extra = spec["extra"]
            cls.autopilots = spec["autopilots"]

    def __init__(
        self,
        fmu: str | None = None,
        path: str = "random",
        current: str = "none",
        start: str = "random",
        start_radius: float = 5.0,
        n_waypoints: int = 12,
        max_steps: int = MAX_EPISODE_STEPS,
        min_reward: float = -500.0,
        dt: float = STEP,
        integrator: str | None = None,
        internal_step: float | None = None,
        parameters: dict[str, Any] | None = None,
        extra_outputs: tuple[str, ...] = (),
        seed_suite: str = "standard",
        suites_file: str | None = None,
        render_mode: str | None = None,
        reward: str = "paper",
        partner: str | None = None,
        fin_rate_weight: float | None = None,
        randomize: dict[str, Any] | None = None,
        gains: str | None = None,
        residual_scale: float | None = None,
    ):
        self.fmu = None  # so that close() works on an environment whose construction failed
        if partner is not None:
            extra_outputs = self._take_partner(partner, extra_outputs)
        self._closed = False
        self._needs_reset = True  # until a reset succeeds
        check_choices(current, start)
        self._choose_reward(reward, fin_rate_weight)
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            modes = ", ".join(self.metadata["render_modes"])
            raise ValueError(f"render_mode must be None or one of {modes}, not {render_mode!r}")
        check_path(path)
        self.render_mode = render_mode
        self.model = load_model(fmu)
        self.path_mode, self.current, self.start = path, current, start
        self.start_radius, self.n_waypoints = float(start_radius), int(n_waypoints)
        self.max_steps, self.min_reward, self.dt = int(max_steps), float(min_reward), float(dt)
        if self.dt != STEP:
            self.metadata = {**self.metadata, "render_fps": 1.0 / self.dt}
        # Training seeds: the suite's train split only, so that no evaluation scenario is ever trained on.
        self.seed_range = train_range(seed_suite, suites_file)
        self.randomizer = randomizer(self.model, randomize, seed_suite, suites_file)
        self.episode_uncertainty: dict[str, Any] | None = None

        self.obs_names = self.model.names(self.obs_prefix) + list(self.obs_extra)
        self._map_actions(residual_scale)
        self.n_obs = len(self.obs_names)
        outputs = self.obs_names + list(extra_outputs)
        wanted = ["e", "h"] + (["x", "y", "z"] if render_mode is not None else [])
        outputs += [name for name in wanted if name not in outputs]
        self.output_names = outputs
        self.fmu = self._open_instance(
            list(self.action_inputs), outputs, list(self.status_bools), list(self.status_ints)
        )
        self.observation_space = spaces.Box(-1.0, 1.0, (self.n_obs,), np.float32)
        # What step reads: the ctypes buffers behind the FMU instance's numpy views.
        self._u, self._values, self._fmu_step = self.fmu._in_val, self.fmu._out_val, self.fmu.step
        self._done, self._segment = self.fmu._bool_val, self.fmu._int_val
        self._obs = self.fmu.outputs[: self.n_obs]
        self._ie, self._ih = outputs.index("e"), outputs.index("h")
        self._ixyz = tuple(outputs.index(n) for n in "xyz") if render_mode is not None else ()
        # What step reads, in one tuple (one look-up instead of six).
        self._step_refs = (self._values, self._ie, self._ih, self._segment, self._done, self._obs)

        self._fixed = fixed_parameters(
            self.autopilots, path, current, self.n_waypoints, integrator, internal_step, gains, parameters
        )
        self._first_waypoint = self._find_first_waypoint()

        self.steps = 0
        self.episode_reward = 0.0
        self.episode_seeds: dict[str, int] = {}
        self._track: list[tuple[float, float, float]] = []  # positions so far, when rendering
        self._waypoints: list[tuple[float, float, float]] = []
        self._figure = None

    # A co-training partner (a policy file flying the other fin): only the one-fin agents take one (`_OneFinEnv`).
    partner: Any = None

    def _take_partner(self, partner: str, extra_outputs: tuple[str, ...]) -> tuple[str, ...]:
        raise ValueError(f"partner is for the PID-assisted agents (one fin), not {type(self).__name__}")

    def _choose_reward(self, reward: str, fin_rate_weight: float | None) -> None:
        """The instance's reward function (a plain function, bound once: step calls it without a method lookup)."""
        if reward not in rewards.VARIANTS:
            raise ValueError(f"reward must be one of {', '.join(rewards.VARIANTS)}, not {reward!r}")
        self.reward_variant = reward
        self._smooth = reward.endswith("-smooth")
        if self._smooth and not self.one_fin:
            raise ValueError(f"reward {reward!r} is for the PID-assisted agents (one fin), not end to end")
        base = reward.removesuffix("-smooth")
        if base not in self.reward_functions:
            raise ValueError(
                f"reward {reward!r} is not defined for {type(self).__name__} "
                f"(it has {', '.join(sorted(self.reward_functions))})"
            )
        self._reward = self.reward_functions[base]
        if fin_rate_weight is not None and not self._smooth:
            raise ValueError(f"fin_rate_weight is the weight of the -smooth variants' cost, not of {reward!r}")
        self.fin_rate_weight = rewards.FIN_RATE_WEIGHT if fin_rate_weight is None else float(fin_rate_weight)
        self._last_fin = 0.0

    # The Boolean and Integer outputs step reads (path_complete and segment first: the native batch's too).
    status_bools: ClassVar[tuple[str, ...]] = ("path_complete",)
    status_ints: ClassVar[tuple[str, ...]] = ("segment",)

    def _open_instance(self, inputs: list[str], outputs: list[str], bools: list[str], ints: list[str]):
        """The environment's FMU instance: an FMPy one (`FmuInstance`); the native vector environment's subclasses
        return a row of its batch instead (`fmu.native.NativeInstance`, the same interface)."""
        return FmuInstance(self.model, inputs, outputs, bools, int_outputs=ints)

    def _find_first_waypoint(self) -> np.ndarray:
        """The first waypoint of the path in use: the origin for random paths, else read from the FMU's `path`."""
        if self.path_mode == "random":
            return np.zeros(3)
        self.fmu.reset(self._fixed)
        return np.array(parse_waypoints(self.fmu.get(["path"])[0])[0])

    def _check_open(self, what: str) -> None:
        if self._closed:
            raise RuntimeError(f"{type(self).__name__} is closed: cannot call {what}")

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        self._check_open("reset()")
        super().reset(seed=seed)
        rng = self.np_random
        params = self._draw_episode(rng)
        if self.randomizer is not None:
            self.episode_uncertainty = self.randomizer.draw(rng)
            params.update(self.episode_uncertainty["parameters"])
        if options:
            params.update(options.get("parameters", {}))
        self._needs_reset = True
        self.fmu.reset(params)
        self._needs_reset = False
        self.episode_seeds = {k: params[k] for k in SEED_PARAMETERS if k in params}
        self.steps = 0
        self.episode_reward = 0.0
        self._last_fin = 0.0
        v = self._values
        info = {
            "e": v[self._ie],
            "h": v[self._ih],
            "segment": self._segment[0],
            "parameters": params,
            "seeds": dict(self.episode_seeds),
        }
        if self.episode_uncertainty is not None:
            # the drawn condition, values and factors; `e` and `h` above are the truth, the observation is what
            # the (perhaps noisy) sensors report
            info["uncertainty"] = self.episode_uncertainty
        if self.render_mode is not None:
            self._waypoints = parse_waypoints(self.fmu.get(["path"])[0])
            self._track = [tuple(v[i] for i in self._ixyz)]
        return self._obs.astype(_FLOAT32), info

    def _draw_episode(self, rng: np.random.Generator) -> dict[str, Any]:
        """The episode's FMU parameters: the fixed ones, the path and current seeds (from the train split), the
        start."""
        params = dict(self._fixed)
        first, last = self.seed_range
        if self.path_mode == "random":
            params["path_seed"] = int(rng.integers(first, last, endpoint=True))
        if self.current == "training":
            params["current.seed"] = int(rng.integers(first, last, endpoint=True))
        p0 = self._first_waypoint
        if self.start == "random":
            direction = rng.normal(size=3)
            direction /= max(float(np.linalg.norm(direction)), 1e-12)
            p0 = p0 + direction * self.start_radius * float(rng.uniform()) ** (1.0 / 3.0)
        params["start.x"], params["start.y"], params["start.z"] = (float(p0[0]), float(p0[1]), float(p0[2]))
        return params

    def _apply(self, action) -> float:
        """Check the action, write it clipped to the FMU's inputs; returns what the reward needs of it."""
        raise NotImplementedError

    # Per reward variant, the reward from the output buffer (the observation first, indexable as floats) and what
    # `_apply` returned: plain functions of `rewards`.
    reward_functions: ClassVar[dict[str, Any]] = {}
    # Whether the agent drives one fin (what the `-smooth` variants' fin-rate cost is defined on).
    one_fin: ClassVar[bool] = False

    def _refuse_step(self):
        self._check_open("step()")
        raise ResetNeeded("Cannot call env.step() before calling env.reset()")

    def step(self, action):
        if self._needs_reset:
            self._refuse_step()
        applied = self._apply(action)
        self._fmu_step(self.dt)
        v, ie, ih, segment, done, obs = self._step_refs
        reward = self._reward(v, applied)
        if self._smooth:
            change = applied - self._last_fin
            reward += self.fin_rate_weight * change * change
            self._last_fin = applied
        self.steps = steps = self.steps + 1
        self.episode_reward = total = self.episode_reward + reward
        info = {"e": v[ie], "h": v[ih], "segment": segment[0]}
        terminated, truncated = self._ends(info, v, done, segment, total, steps)
        if self._ixyz:
            self._track.append(tuple(v[i] for i in self._ixyz))
        return obs.astype(_FLOAT32), reward, terminated, truncated, info

    def _ends(self, info: dict[str, Any], values, done, ints, total: float, steps: int) -> tuple[bool, bool]:
        """(terminated, truncated) after a step, in this order of checks: the path's end, the reward floor, the
        step cap; at an end `info["is_success"]` (the path complete). `values`, `done` and `ints` are the step's
        Real, Boolean and Integer outputs."""
        if done[0]:  # path_complete
            info["is_success"] = True
            return True, False
        if total < self.min_reward:
            info["is_success"] = False
            return True, False
        if steps >= self.max_steps:
            info["is_success"] = False
            return False, True
        return False, False

    @property
    def path(self) -> str:
        """The waypoints in use, as the FMU reports them (its `path` parameter)."""
        self._check_open("path")
        return self.fmu.get(["path"])[0]

    def render(self):
        """An rgb_array frame (HxWx3 uint8) of the path and the trajectory so far; None without a render mode."""
        self._check_open("render()")
        if self.render_mode is None:
            gym.logger.warn(f"{type(self).__name__}.render() called without a render_mode; returning None")
            return None
        if not self._track:
            raise ResetNeeded("Cannot call env.render() before calling env.reset()")
        return self._frame()

    def _frame(self) -> np.ndarray:
        if self._figure is None:
            from auv_fmu_gym.envs.render import TrackFigure

            self._figure = TrackFigure(RENDER_SIZE)
        title = f"{type(self).__name__}: step {self.steps}, t = {self.fmu.time:.1f} s"
        return self._figure.draw(self._waypoints, self._track, title)

    def close(self):
        """Free the FMU instance; later calls raise RuntimeError (a second close does nothing)."""
        self._closed = True
        self._needs_reset = True
        if self.fmu is not None:
            self.fmu.close()
        self._figure = None

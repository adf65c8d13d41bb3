"""Gymnasium environments over the FMU: end-to-end path following, the two PID-assisted agents, and the two residual
agents (a correction on top of a fin's autopilot, whose gains a gains file may set).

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

import math
from typing import Any, ClassVar

import gymnasium as gym
import numpy as np
from gymnasium import spaces
from gymnasium.error import ResetNeeded

from auv_fmu_gym.basics.agents import AGENTS, FIN_MAX, SWITCHES, action_scales
from auv_fmu_gym.basics.files import in_tree
from auv_fmu_gym.basics.registry import COLAV_MAX_STEPS, MAX_EPISODE_STEPS
from auv_fmu_gym.envs import rewards
from auv_fmu_gym.envs.randomize import Randomizer
from auv_fmu_gym.export.gains import read_gains
from auv_fmu_gym.fmu import FmuInstance, load_model
from auv_fmu_gym.suite import goal_radius, train_range

PATHS = ("random", "test")
CURRENTS = ("none", "training", "test")
STARTS = ("random", "waypoint")
SEED_PARAMETERS = ("path_seed", "current.seed", "obstacle.seed")
_FLOAT32 = np.dtype(np.float32)  # astype with a dtype object costs less than with the type
RENDER_SIZE = (640, 480)  # pixels (width, height) of an rgb_array frame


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
        dt: float = 0.1,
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
        self.partner = None
        if partner is not None:
            if not self.one_fin:
                raise ValueError(f"partner is for the PID-assisted agents (one fin), not {type(self).__name__}")
            extra_outputs = self._take_partner(partner, extra_outputs)
        self._closed = False
        self._needs_reset = True  # until a reset succeeds
        if current not in CURRENTS:
            raise ValueError(f"current must be one of {', '.join(CURRENTS)}, not {current!r}")
        if start not in STARTS:
            raise ValueError(f"start must be one of {', '.join(STARTS)}, not {start!r}")
        if reward not in rewards.VARIANTS:
            raise ValueError(f"reward must be one of {', '.join(rewards.VARIANTS)}, not {reward!r}")
        # The instance's reward function (a plain function, bound once: step calls it without a method lookup).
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
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            modes = ", ".join(self.metadata["render_modes"])
            raise ValueError(f"render_mode must be None or one of {modes}, not {render_mode!r}")
        if path not in PATHS:
            parse_waypoints(path)
        self.render_mode = render_mode
        self.model = load_model(fmu)
        self.path_mode, self.current, self.start = path, current, start
        self.start_radius, self.n_waypoints = float(start_radius), int(n_waypoints)
        self.max_steps, self.min_reward, self.dt = int(max_steps), float(min_reward), float(dt)
        if self.dt != 0.1:
            self.metadata = {**self.metadata, "render_fps": 1.0 / self.dt}
        # Training seeds: the suite's train split only, so that no evaluation scenario is ever trained on.
        self.seed_range = train_range(seed_suite, suites_file)
        # Training under uncertainty: {"suite": S, "conditions": [..]} draws, per episode, one of the conditions and
        # its vehicle, sensor and actuator values (envs/randomize.py; the preset's [PRESET.env.randomize]).
        self.randomizer = None
        if randomize is not None:
            unknown = set(randomize) - {"suite", "conditions"}
            if unknown or "conditions" not in randomize:
                raise ValueError(f"randomize takes suite (default: seed_suite) and conditions, not {sorted(unknown)}")
            self.randomizer = Randomizer(
                self.model, randomize.get("suite", seed_suite), list(randomize["conditions"]), suites_file
            )
        self.episode_uncertainty: dict[str, Any] | None = None

        self.obs_names = self.model.names(self.obs_prefix) + list(self.obs_extra)
        # rad per unit of action of a residual agent (basics.agents.action_scales refuses it for the others)
        (self.action_scale, *_) = action_scales(self.agent, residual_scale) if self.agent else (None,)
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
        if self.partner is not None:  # where the partner's observation sits in the output buffer
            self._partner_obs = np.array([outputs.index(v) for v in self.partner.observation_variables])
            self._partner_out = self.fmu.outputs
        # What step reads, in one tuple (one look-up instead of six).
        self._step_refs = (self._values, self._ie, self._ih, self._segment, self._done, self._obs)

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
        if gains is not None:
            gains = str(in_tree(gains))
            tuned = read_gains(gains)
            if tuned is None:
                raise ValueError(f"gains {gains}: not an auv-fmu-pid-gains file")
            fixed.update(tuned)
        fixed.update(parameters or {})
        self._fixed = fixed
        self._first_waypoint = self._find_first_waypoint()

        self.steps = 0
        self.episode_reward = 0.0
        self.episode_seeds: dict[str, int] = {}
        self._track: list[tuple[float, float, float]] = []  # positions so far, when rendering
        self._waypoints: list[tuple[float, float, float]] = []
        self._figure = None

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

    def _action(self, action, shape: tuple[int, ...]) -> list[float]:
        """The slow path of `_apply`: any array-like of the action space's shape, as floats."""
        try:
            array = np.asarray(action, dtype=np.float64)
        except (TypeError, ValueError) as err:
            raise ValueError(f"{type(self).__name__}: action {action!r} is not an array of numbers: {err}") from None
        if array.shape != shape:
            raise ValueError(
                f"{type(self).__name__}: action of shape {array.shape} refused: the action space is {shape}"
            )
        return array.tolist()

    def _one_command(self, action) -> float:
        """A one-entry action as a float clipped to [-1, 1] (the one-fin and residual agents' `_apply`)."""
        try:  # the fast path: a float array of shape (1,) (anything else goes through _action's checks)
            (c,) = action.tolist()
        except (AttributeError, TypeError, ValueError):
            c = None
        if type(c) is not float:
            c = self._action(action, (1,))[0]
        if not -1.0 <= c <= 1.0:
            if not math.isfinite(c):
                self._refuse_action(action)
            c = -1.0 if c < -1.0 else 1.0
        return c

    def _refuse_action(self, action):
        raise ValueError(
            f"{type(self).__name__}: action {np.asarray(action).tolist()} refused: every entry must be a finite "
            "number (NaN and infinities are not clipped and never reach the FMU)"
        )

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


class PathFollowingEnv(AuvFmuEnv, agent="PathFollowing"):
    """End-to-end: the agent drives thrust, rudder and elevator; 11 observations; the paper's Eq. (PF_reward)."""

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        # Every action in [-1, 1], the thrust mapped to n = (a + 1) / 2: a [0, 1] box would clip about half of the
        # early Gaussian samples (mean near 0) to zero thrust, and SB3's checker warns about asymmetric boxes.
        self.action_space = spaces.Box(-1.0, 1.0, (3,), np.float32)

    def _apply(self, action) -> float:
        try:  # the fast path: a float array of shape (3,) (anything else goes through _action's checks)
            n, rudder, elevator = action.tolist()
        except (AttributeError, TypeError, ValueError):
            n = None
        if type(n) is not float or type(rudder) is not float or type(elevator) is not float:
            n, rudder, elevator = self._action(action, (3,))
        if not (-1.0 <= n <= 1.0 and -1.0 <= rudder <= 1.0 and -1.0 <= elevator <= 1.0):
            if not (math.isfinite(n) and math.isfinite(rudder) and math.isfinite(elevator)):
                self._refuse_action(action)
            n = -1.0 if n < -1.0 else 1.0 if n > 1.0 else n
            rudder = -1.0 if rudder < -1.0 else 1.0 if rudder > 1.0 else rudder
            elevator = -1.0 if elevator < -1.0 else 1.0 if elevator > 1.0 else elevator
        u = self._u
        u[0] = 0.5 * n + 0.5
        u[1] = rudder * FIN_MAX
        u[2] = elevator * FIN_MAX
        return 0.0

    reward_functions: ClassVar[dict[str, Any]] = {
        "paper": lambda values, applied: rewards.end_to_end(values),
        "metres": lambda values, applied: rewards.end_to_end_metres(values),
    }


class _OneFinEnv(AuvFmuEnv):
    """An agent that drives one fin (normalized command in [-1, 1], x 30 deg); the FMU's autopilots the rest.

    `partner` (an `AuvFmuEnv` argument): an exported policy file (`auv-fmu-export`, the other PID-assisted
    agent) that flies the other fin instead of the FMU's PID, as the pair flies in `auv-policy-run` (co-training):
    at every step its input is computed in numpy (`export.policy.NumpyPolicy`) from its observation before the step, the
    same instant as the agent's own, and written with the agent's action. The reward is the agent's own.
    """

    one_fin = True
    # The other fin: (its input, its autopilot switch), what a partner policy must drive.
    other_fin: ClassVar[tuple[str, str]] = ("", "")

    def __init_subclass__(cls, **kwargs):
        super().__init_subclass__(**kwargs)
        (other,) = (fin for fin in ("delta_r", "delta_s") if fin not in cls.action_inputs)
        cls.other_fin = (other, SWITCHES[other])

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.action_space = spaces.Box(-1.0, 1.0, (1,), np.float32)

    def _take_partner(self, partner: str, extra_outputs: tuple[str, ...]) -> tuple[str, ...]:
        from auv_fmu_gym.export.policy import NumpyPolicy

        policy = NumpyPolicy.load(partner)
        fin, switch = self.other_fin
        if policy.action_variables != [fin]:
            raise ValueError(
                f"partner {partner}: drives {policy.action_variables}, but {type(self).__name__}'s other fin is {fin!r}"
            )
        self.partner = policy
        self.action_inputs = (*self.action_inputs, fin)
        self.autopilots = {**self.autopilots, switch: False}
        return tuple(extra_outputs) + tuple(v for v in policy.observation_variables if v not in extra_outputs)

    def _fly_partner(self) -> None:
        """Write the partner's fin input, from its observation now (before the step): `NumpyPolicy.inputs` with
        fewer numpy calls (the test checks that they agree)."""
        p = self.partner
        x = self._partner_out[self._partner_obs]
        if p.norm is not None:
            mean, std, clip = p.norm
            x = np.minimum(np.maximum((x - mean) / std, -clip), clip)
        for weights, bias, act in p.layers:
            x = act(weights @ x + bias)
        a = min(max(float(x[0]), float(p.low[0])), float(p.high[0]))
        self._u[1] = a * float(p.scale[0]) + float(p.offset[0])

    def _apply(self, action) -> float:
        c = self._one_command(action)
        self._u[0] = c * FIN_MAX
        if self.partner is not None:
            self._fly_partner()
        return c


class CrossTrackEnv(_OneFinEnv, agent="CrossTrack"):
    """PID-assisted cross-track agent: rudder; elevator by the FMU's PID, thrust by its PI; Gaussian reward."""

    reward_functions: ClassVar[dict[str, Any]] = {
        "paper": rewards.cross_track,
        "metres": rewards.cross_track_metres,
    }


class VerticalTrackEnv(_OneFinEnv, agent="VerticalTrack"):
    """PID-assisted vertical-track agent: elevator; rudder by the FMU's PID, thrust by its PI; quadratic reward."""

    reward_functions: ClassVar[dict[str, Any]] = {
        "paper": rewards.vertical_track,
        "metres": rewards.vertical_track_metres,
        "metres-gauss": rewards.vertical_track_metres_gauss,
        "metres-gaussian": rewards.vertical_track_gaussian_metres,
        "metres-gaussian-wide": rewards.vertical_track_gaussian_wide_metres,
    }


class _ResidualEnv(AuvFmuEnv):
    """A correction on top of a fin's autopilot: the action (in [-1, 1], x `residual_scale` rad) is written to the
    residual input, every autopilot stays on (with the gains of `gains`, if given), and the observation carries the
    autopilot's own command. The reward is the one-fin agent's of that fin, with the residual as its command term
    (so that the cost of acting is the cost of departing from the PID)."""

    one_fin = True

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.action_space = spaces.Box(-1.0, 1.0, (1,), np.float32)

    def _apply(self, action) -> float:
        c = self._one_command(action)
        self._u[0] = c * self.action_scale
        return c


class ResidualRudderEnv(_ResidualEnv, agent="ResidualRudder"):
    """A residual on the rudder's PID (delta_r_residual); the cross-track agent's observation and reward."""

    reward_functions: ClassVar[dict[str, Any]] = CrossTrackEnv.reward_functions


class ResidualElevatorEnv(_ResidualEnv, agent="ResidualElevator"):
    """A residual on the elevator's PID (delta_s_residual); the vertical-track agent's observation and reward."""

    reward_functions: ClassVar[dict[str, Any]] = VerticalTrackEnv.reward_functions


# The colav suite's training levels (configs/scenarios.toml), each the FMU's obstacle.level item and its current.
COLAV_LEVELS = {
    "beginner": (None, "none"),
    "intermediate": ("intermediate", "none"),
    "proficient": ("proficient", "none"),
    "advanced": ("advanced", "none"),
    "expert": ("advanced", "training"),
}
COLAV_MIN_REWARD = -1000.0
SONAR_READINGS = 225


def colav_levels(level) -> tuple[str, ...]:
    """A level name, "a,b" or a sequence of names, as a tuple of known levels (an episode draws one uniformly)."""
    names = [x.strip() for x in level.split(",")] if isinstance(level, str) else [str(x) for x in level]
    if not names or any(x not in COLAV_LEVELS for x in names):
        raise ValueError(f"level {level!r}: one or more of {', '.join(COLAV_LEVELS)}")
    return tuple(names)


class PathColavEnv(AuvFmuEnv, agent="PathColav"):
    """Path following with collision avoidance (MODEL.md section 11, the authors' PathColav3d): the agent drives the
    rudder and the elevator from `obs_colav` (78: the navigation state, the current, the course and elevation errors
    and the 8 x 8 pooled sonar), the surge PI holds 1.5 m/s; the authors' reward (`rewards.path_colav`) and episode
    end (the path's end, a cumulative reward below -1000, or 4000 steps).

    Each episode is a scenario of the `colav` suite's kind drawn from its train split: a 7-waypoint colav path
    (`path_seed`), the authors' start (x ~ -U(0, 10), y, z ~ N(0, 5^2) m from the first waypoint, aligned with the
    first segment), the spheres of `level` drawn by the FMU (`obstacle.level`, `obstacle.seed`), and at expert the
    Gauss-Markov current (`current.seed`). `level`: one of `COLAV_LEVELS`, or several ("a,b" or a list), of which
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
        self.levels = colav_levels(level)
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
        self._reward = self._colav_reward  # bound: the base step calls it as reward(values, applied)
        self._isonar = first
        self._sonar = self.fmu.outputs[first : first + SONAR_READINGS]
        self._ixyz_goal = tuple(names.index(n) for n in "xyz")
        self.goal_radius = goal_radius(seed_suite, kwargs.get("suites_file"))
        self.level = self.levels[0]

    def set_level(self, level) -> None:
        """The level(s) of the episodes from the next reset on."""
        self.levels = colav_levels(level)

    def _draw_episode(self, rng: np.random.Generator) -> dict[str, Any]:
        params = dict(self._fixed)
        first, last = self.seed_range
        levels = self.levels
        self.level = level = levels[0] if len(levels) == 1 else levels[int(rng.integers(len(levels)))]
        params["path_seed"] = int(rng.integers(first, last, endpoint=True))
        offset = (-10.0 * float(rng.uniform()), 5.0 * float(rng.normal()), 5.0 * float(rng.normal()))
        params["start.x"], params["start.y"], params["start.z"] = offset  # the colav path starts at the origin
        params["start.align_to_path"] = True
        obstacles, current = COLAV_LEVELS[level]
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
        u[0] = rudder * FIN_MAX
        u[1] = elevator * FIN_MAX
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

    reward_functions: ClassVar[dict[str, Any]] = {"paper": _colav_reward}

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


ENVS = {
    cls.agent: cls
    for cls in (PathFollowingEnv, CrossTrackEnv, VerticalTrackEnv, ResidualRudderEnv, ResidualElevatorEnv, PathColavEnv)
}

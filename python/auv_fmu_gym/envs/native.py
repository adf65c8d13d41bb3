"""The environments on the native batch: N environments of one class whose FMU instances are rows of one
`auv_fmu_native.Batch` (fmu/native.py), stepped together in Rust.

Each of the N environments is a real environment of its class (a subclass that only opens its FMU instance from
the batch): `reset` is the class's own, so the episode draws (paths, starts, currents, randomized vehicles and
sensors), `info["parameters"]`, `info["seeds"]`, `info["uncertainty"]`, the generator states a resume restores,
`env_method` and `set_attr` are those of the FMPy environments, stream for stream. `NativeEnvs.step` replaces the N
Python `step`s by one call: the action checks here, a partner's fin (numpy, per environment, as the FMPy
environment computes it), then the batch maps the actions to the inputs, steps every instance (over threads if
asked), and computes the rewards and the episode ends with the environments' definitions (crates/native-env
src/reward.rs: `rewards.py` term by term, its constants handed over by `_reward`). python/tests/test_native.py
checks that observations, rewards, ends and infos are bitwise those of the FMPy environments.

Not covered: `render_mode` (a frame needs the per-step track the batched step does not keep). During vector
steps the episode counters live in the batch (`NativeEnvs.episode_state`), not in the environments' `steps` and
`episode_reward`.

`NativeVectorEnv` is the Gymnasium `VectorEnv` over it (autoreset in the same step, `final_obs` and `final_info`
in the infos, or in the next step as RLlib's env runners expect), also the registry's vector entry point of every
id (`gym.make_vec(id, n, vectorization_mode="vector_entry_point", fmu=...)`); the SB3 `VecEnv` is
`training.native_vec.NativeVecEnv`.
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np

from auv_fmu_gym.basics.agents import AGENTS
from auv_fmu_gym.basics.registry import MAX_EPISODE_STEPS
from auv_fmu_gym.envs import rewards
from auv_fmu_gym.envs.environments import ENVS, AuvFmuEnv, PathColavEnv, PathFollowingEnv
from auv_fmu_gym.fmu import load_model
from auv_fmu_gym.fmu.native import NativeInstances

_CLASSES: dict[type, type] = {}


def native_class(cls: type[AuvFmuEnv]) -> type[AuvFmuEnv]:
    """`cls` with its FMU instance opened from the batch passed as `instances` (one subclass per class)."""
    if cls not in _CLASSES:

        def __init__(self, *, instances: NativeInstances, **kwargs):
            self._instances = instances
            if kwargs.get("render_mode") is not None:
                raise ValueError("the native vector environment does not render (render_mode must be None)")
            cls.__init__(self, **kwargs)

        def _open_instance(self, inputs, outputs, bools, ints):
            return self._instances.open(inputs, outputs, bools, ints)

        _CLASSES[cls] = type(
            cls.__name__,
            (cls,),
            {"__init__": __init__, "_open_instance": _open_instance, "__module__": __name__, "native": True},
        )
    return _CLASSES[cls]


def _reward(batch, env: AuvFmuEnv) -> None:
    """Hand the batch the reward of `env` (its function and constants from `rewards`); refuses one it lacks."""
    fn = env._reward
    paper_e2e, metres_e2e = PathFollowingEnv.reward_functions["paper"], PathFollowingEnv.reward_functions["metres"]
    a = rewards.E2E_ALPHA
    # end_to_end's terms, in its order (phi, then p, q, r, u~, chi~, upsilon~, e, h; theta and psi weigh nothing)
    terms = [(i, a[i]) for i in (0, 3, 4, 5, 6, 7, 8, 9, 10)]
    scale = rewards.TRACK_SCALE
    ct, vt = (rewards.CT_CHI_ERR, rewards.CT_E), (rewards.CT_UPSILON_ERR, rewards.CT_H)
    gauss = (list(rewards.CT_WEIGHTS), rewards.GAUSSIAN_WIDTH)
    if isinstance(env, PathColavEnv):
        batch.reward_colav(
            rewards.COLAV_CHI_ERR,
            rewards.COLAV_UPSILON_ERR,
            env._iphi,
            env._ip,
            env._isonar,
            rewards.RAY_WEIGHTS.tolist(),
            rewards.RAY_WEIGHT_SUM,
            [rewards.COLAV_PATH_WEIGHT, rewards.COLAV_AVOID_WEIGHT, rewards.COLAV_FIN_WEIGHT],
            rewards.COLAV_SCALE,
            rewards.COLAV_EPSILON,
            (env._ie, env._ih, *rewards.COLAV_TRACK[env.reward_variant])
            if env.reward_variant in rewards.COLAV_TRACK
            else None,
        )
    elif fn is paper_e2e:
        batch.reward_end_to_end(terms)
    elif fn is metres_e2e:
        batch.reward_end_to_end(terms, (scale - 1.0, (9, a[9]), (10, a[10])))
    elif fn is rewards.cross_track:
        batch.reward_gaussian(*ct, 1.0, *gauss)
    elif fn is rewards.cross_track_metres:
        batch.reward_gaussian(*ct, scale, *gauss)
    elif fn is rewards.vertical_track:
        batch.reward_quadratic(*vt, 1.0, list(rewards.VT_WEIGHTS))
    elif fn is rewards.vertical_track_metres:
        batch.reward_quadratic(*vt, scale, list(rewards.VT_WEIGHTS))
    elif fn is rewards.vertical_track_metres_gauss:
        batch.reward_quadratic(*vt, scale, list(rewards.VT_WEIGHTS), (rewards.VT_GAUSS_WEIGHT, rewards.GAUSSIAN_WIDTH))
    elif fn is rewards.vertical_track_gaussian_metres:
        batch.reward_gaussian(*vt, scale, *gauss)
    elif fn is rewards.vertical_track_gaussian_wide_metres:
        batch.reward_gaussian(*vt, scale, *gauss, (rewards.VT_WIDE_WEIGHT, rewards.VT_WIDE_WIDTH))
    else:
        raise ValueError(
            f"the native vector environment has no twin of {type(env).__name__}'s reward {env.reward_variant!r} "
            "(crates/native-env/src/reward.rs)"
        )


def _action_map(env: AuvFmuEnv) -> tuple[list[float], list[float]]:
    """The scale and offset of each of the agent's actions: the environment's own scales (a residual agent's may be
    its preset's `residual_scale`), the agents' table's offsets."""
    return [float(s) for s in env.action_scales], [float(a[2]) for a in AGENTS[env.agent]["actions"]]


class NativeEnvs:
    """`n_envs` environments of `agent` (`envs.ENVS`) with `env_kwargs`, on one batch of `threads` threads.

    `step(actions)` steps all of them (no reset): afterwards `obs` (n, n_obs) float32, `rewards` float64,
    `terminated` and `truncated` hold the results, `e`, `h` and `segment` the infos' values. The caller resets
    the environments whose episodes ended (`envs[i].reset()`, which writes the new observation into the batch's
    rows)."""

    def __init__(self, agent: str, n_envs: int, env_kwargs: dict[str, Any], threads: int = 1):
        if agent not in ENVS:
            raise ValueError(f"unknown agent {agent!r}; one of {', '.join(ENVS)}")
        self.agent = agent
        self.instances = NativeInstances(load_model(env_kwargs.get("fmu")), n_envs, threads)
        cls = native_class(ENVS[agent])
        self.env_fns = [lambda: cls(instances=self.instances, **env_kwargs) for _ in range(n_envs)]
        self.envs: list[AuvFmuEnv] = []

    def attach(self, envs: list[AuvFmuEnv]) -> None:
        """The environments made by `env_fns` (in order): the batch is configured from the first."""
        if len(envs) != self.instances.n or any(e._instances is not self.instances for e in envs):
            raise ValueError("attach the environments made by this NativeEnvs' env_fns, all of them, in order")
        self.envs = envs
        self.configure()

    # What the batch takes from the environments: one value for all of them.
    SHARED = ("dt", "max_steps", "min_reward", "reward_variant", "fin_rate_weight", "action_scale", "collision_ends")

    def configure(self) -> None:
        """Hand the batch the environments' episode definition (again after `set_attr` or `env_method` may have
        changed it); ValueError when they differ, since one batch steps them all alike."""
        envs = self.envs
        env = envs[0]
        for name in self.SHARED:
            values = {repr(getattr(e, name, None)) for e in envs}
            if len(values) > 1:
                raise ValueError(
                    f"the native vector environment steps every environment alike, but their {name} differ: "
                    f"{', '.join(sorted(values))}"
                )
        batch = self.instances.batch
        _reward(batch, env)
        self.colav = isinstance(env, PathColavEnv)
        batch.configure(
            *_action_map(env),
            env.dt,
            env.max_steps,
            env.min_reward,
            env.n_obs,
            0,
            env.fin_rate_weight if env._smooth else None,
            1 if self.colav and env.collision_ends else None,  # collision.occurred, the second Boolean output
        )
        self.instances.observe(env.n_obs)
        self.width = int(np.prod(env.action_space.shape))
        self.partners = [(i, e) for i, e in enumerate(envs) if e.partner is not None]
        i = self.instances.io[1]
        self._ie, self._ih = i.index("e"), i.index("h")
        self.obs, self.rewards = self.instances.obs, self.instances.rewards
        self.terminated, self.truncated = self.instances.terminated, self.instances.truncated

    def step(self, actions, skip: np.ndarray | None = None) -> None:
        """Every environment one step with `actions` (n, action dims), but those where `skip` (n booleans) is true:
        their rows stay as they are and their actions are not looked at. ValueError (`checked`) before anything
        reaches an FMU."""
        self.advance(self.checked(actions, skip), skip)

    def advance(self, actions: np.ndarray, skip: np.ndarray | None = None) -> None:
        """`step` with actions already `checked`."""
        for i, env in self.partners:
            if skip is None or not skip[i]:
                env._fly_partner()
        self.instances.batch.step(actions, skip)

    def checked(self, actions, skip: np.ndarray | None = None) -> np.ndarray:
        """`actions` as the batch takes them (n, action dims, float64, C order; zeros where `skip`), or
        ValueError for a wrong shape or a NaN or infinite entry."""
        n = len(self.envs)
        try:
            a = np.asarray(actions, dtype=np.float64)
        except (TypeError, ValueError) as err:
            raise ValueError(f"actions {actions!r} are not an array of numbers: {err}") from None
        if a.shape != (n, self.width):
            a = a.reshape(n, self.width) if a.size == n * self.width and a.ndim > 1 else a
            if a.shape != (n, self.width):
                raise ValueError(f"actions of shape {a.shape} refused: {n} environments x {self.width} expected")
        if skip is not None:
            a = np.where(skip[:, None], 0.0, a)
        if not np.isfinite(a).all():
            i = int(np.flatnonzero(~np.isfinite(a).all(axis=1))[0])
            self.envs[i]._refuse_action(a[i])
        return np.ascontiguousarray(a)

    @property
    def e(self) -> list[float]:
        return self.instances.outputs[:, self._ie].tolist()

    @property
    def h(self) -> list[float]:
        return self.instances.outputs[:, self._ih].tolist()

    @property
    def segment(self) -> list[int]:
        return self.instances.ints[:, 0].tolist()

    @property
    def collisions(self) -> list[int] | None:
        """The collision-avoidance environments' `info["collisions"]` (collision.count), else None."""
        return self.instances.ints[:, 1].tolist() if self.colav else None

    def success(self, i: int) -> bool:
        """Whether environment i's episode ended this step by completing its path (`info["is_success"]`; among
        obstacles also without a collision and at the goal, `PathColavEnv`'s)."""
        if not (self.terminated[i] and self.instances.bools[i, 0]):
            return False
        if self.colav:
            return int(self.instances.ints[i, 1]) == 0 and self.envs[i]._at_goal(self.instances.outputs[i])
        return True

    def info(self, i: int, e: list[float], h: list[float], segment: list[int], collisions) -> dict[str, Any]:
        """Environment i's step info from the lists of this step (`e`, `h`, `segment`, `collisions`)."""
        info = {"e": e[i], "h": h[i], "segment": segment[i]}
        if collisions is not None:
            info["collisions"] = collisions[i]
        return info

    def episode_state(self, i: int) -> tuple[int, float]:
        """(steps, return) of environment i's episode."""
        steps, total, _ = self.instances.batch.episode_state(i)
        return steps, total

    def close(self) -> None:
        for env in self.envs:
            env.close()
        self.instances.batch = None


class NativeVectorEnv(gym.vector.VectorEnv):
    """A Gymnasium `VectorEnv` of `num_envs` environments of `agent` on the native batch (`NativeEnvs`).
    `reset(seed=s)` seeds env i with s + i, as Gymnasium's vector environments do.

    `autoreset_mode` as Gymnasium's `SyncVectorEnv` has it: SAME_STEP (the default here) returns a finished
    episode's last observation and info as `infos["final_obs"]` and `infos["final_info"]` and the new episode's first
    observation in its place; NEXT_STEP (Gymnasium's default, what RLlib's env runners expect) returns the last
    observation and resets in the next step, whose action for that environment is ignored (reward 0, not done,
    the reset's info)."""

    metadata: dict[str, Any] = {"autoreset_mode": gym.vector.AutoresetMode.SAME_STEP}  # noqa: RUF012
    agent: str | None = None  # the per-agent subclasses' (the registry's vector entry points)
    MODES = (gym.vector.AutoresetMode.SAME_STEP, gym.vector.AutoresetMode.NEXT_STEP)

    def __init__(
        self,
        num_envs: int,
        agent: str | None = None,
        threads: int = 1,
        max_episode_steps: int | None = None,
        autoreset_mode: gym.vector.AutoresetMode | str = gym.vector.AutoresetMode.SAME_STEP,
        **env_kwargs,
    ):
        agent = agent or self.agent
        if agent is None:
            raise ValueError(f"name the agent: one of {', '.join(ENVS)}")
        try:
            mode = gym.vector.AutoresetMode(autoreset_mode)
        except ValueError:
            mode = None
        if mode not in self.MODES:
            raise ValueError(f"autoreset_mode {autoreset_mode!r} refused: {' or '.join(m.value for m in self.MODES)}")
        self.metadata = {**type(self).metadata, "autoreset_mode": mode}
        self._next_step = mode == gym.vector.AutoresetMode.NEXT_STEP
        self._autoreset = np.zeros(num_envs, dtype=bool)
        if max_episode_steps is not None:
            # gym.make_vec passes the registry's cap: the environments' own step cap takes it (the lower of the two
            # ends an episode, as gym.make's TimeLimit over an environment's max_steps does)
            cap = env_kwargs.get("max_steps", MAX_EPISODE_STEPS)
            env_kwargs["max_steps"] = min(int(cap), int(max_episode_steps))
        self._native = NativeEnvs(agent, num_envs, env_kwargs, threads)
        self.envs = [fn() for fn in self._native.env_fns]
        self._native.attach(self.envs)
        self.num_envs = num_envs
        self.single_observation_space = self.envs[0].observation_space
        self.single_action_space = self.envs[0].action_space
        self.observation_space = gym.vector.utils.batch_space(self.single_observation_space, num_envs)
        self.action_space = gym.vector.utils.batch_space(self.single_action_space, num_envs)

    def reset(self, *, seed=None, options=None):
        seeds = [None] * self.num_envs if seed is None else [seed + i for i in range(self.num_envs)]
        obs = np.empty((self.num_envs, *self.single_observation_space.shape), np.float32)
        infos: dict[str, Any] = {}
        for i, env in enumerate(self.envs):
            obs[i], info = env.reset(seed=seeds[i], options=options)
            infos = self._add_info(infos, info, i)
        self._autoreset[:] = False
        return obs, infos

    def step(self, actions):
        native = self._native
        skip = self._autoreset.copy() if self._autoreset.any() else None
        actions = native.checked(actions, skip)  # a refused action changes nothing
        # NEXT_STEP: the environments that ended in the last step start their next episode now, unstepped.
        resets = {int(i): self.envs[i].reset() for i in np.flatnonzero(self._autoreset)}
        native.advance(actions, skip)
        obs = native.obs.copy()
        rewards = native.rewards.copy()
        terminated, truncated = native.terminated.copy(), native.truncated.copy()
        e, h, segment, collisions = native.e, native.h, native.segment, native.collisions
        # Infos as Gymnasium's SyncVectorEnv builds them, from the environments' own infos.
        infos: dict[str, Any] = {}
        for i in range(self.num_envs):
            if i in resets:
                obs[i], info = resets[i]
                rewards[i], terminated[i], truncated[i] = 0.0, False, False
                infos = self._add_info(infos, info, i)
                continue
            info = native.info(i, e, h, segment, collisions)
            if terminated[i] or truncated[i]:
                info["is_success"] = native.success(i)
                if not self._next_step:
                    infos = self._add_info(infos, {"final_obs": obs[i].copy(), "final_info": info}, i)
                    obs[i], info = self.envs[i].reset()
            infos = self._add_info(infos, info, i)
        if self._next_step:
            self._autoreset = terminated | truncated
        return obs, rewards, terminated, truncated, infos

    def close_extras(self, **kwargs):
        native = getattr(self, "_native", None)  # None when the construction failed
        if native is not None:
            native.close()
            self._native = None


# The registry's vector entry points: gym.make_vec("auv_fmu/CrossTrack-v0", n, vectorization_mode="vector_entry_point")
# builds the native batch.
class PathFollowingVectorEnv(NativeVectorEnv):
    agent = "PathFollowing"


class CrossTrackVectorEnv(NativeVectorEnv):
    agent = "CrossTrack"


class VerticalTrackVectorEnv(NativeVectorEnv):
    agent = "VerticalTrack"


class ResidualRudderVectorEnv(NativeVectorEnv):
    agent = "ResidualRudder"


class ResidualElevatorVectorEnv(NativeVectorEnv):
    agent = "ResidualElevator"


class PathColavVectorEnv(NativeVectorEnv):
    agent = "PathColav"


class ResidualColavVectorEnv(NativeVectorEnv):
    agent = "ResidualColav"


class PathColavTrackVectorEnv(NativeVectorEnv):
    agent = "PathColavTrack"

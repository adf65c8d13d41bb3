"""What each env runner builds: the agent's environments from the env config (on their own FMU instances or one
native batch), wrapped as the preset asks, under the creator registered with Ray Tune."""

from __future__ import annotations

import itertools
import os
from typing import Any

import gymnasium as gym
import numpy as np

from auv_fmu_gym.envs import ENVS

_ENVS_MADE = itertools.count()


ENV_NAME = "auv-fmu"  # the creator registered with Ray Tune's registry; the agent is in the env config


def make_env(config) -> Any:
    """The env creator each env runner calls: the agent's environment on its own FMU instance, wrapped as the
    preset asks (`wrap`). With `num_envs` in the config (RLlib's "vector_entry_point" mode, the preset's
    `vector = "native"`): `num_envs` environments on one native batch, each wrapped alike (`PerEnv`). The first
    reset happens here, so that an FMU that refuses its set-up fails the runner with the FMU's own message."""
    if "num_envs" in config:
        env = native_vector_env(config)
    else:
        env = wrap(ENVS[config["agent"]](**config["env"]), config)
    env.reset(seed=None)
    return env


def wrap(env, config) -> Any:
    """One environment's wrappers, as the preset asks: SB3's Monitor when the run folder is reachable from this
    node, then reward normalization (Gymnasium's NormalizeReward, statistics of this environment's own, and
    ClipReward)."""
    monitor = config.get("monitor")
    if monitor and os.path.isdir(monitor):
        from stable_baselines3.common.monitor import Monitor

        # RLlib's vector env passes the same context to each of a runner's envs: a counter tells them apart. The
        # Ray node (the first 8 hex digits of its id) says where each runner ran on a cluster.
        name = f"runner{getattr(config, 'worker_index', 0)}-node{ray_node()}-pid{os.getpid()}-env{next(_ENVS_MADE)}"
        env = Monitor(env, os.path.join(monitor, name), info_keywords=("is_success",))
    if config.get("normalize_reward"):
        env = gym.wrappers.NormalizeReward(env, gamma=float(config["gamma"]))
        env = gym.wrappers.ClipReward(env, -10.0, 10.0)
    return env


def native_vector_env(config) -> Any:
    """`num_envs` environments of the agent on one native batch (`envs.native.NativeVectorEnv`, autoreset in the
    next step, as RLlib's env runner expects), each with `wrap`'s wrappers."""
    from auv_fmu_gym.envs.native import NativeVectorEnv

    vector = NativeVectorEnv(
        int(config["num_envs"]),
        agent=config["agent"],
        threads=int(config.get("vector_threads", 1)),
        autoreset_mode="NextStep",
        **config["env"],
    )
    return PerEnv(vector, lambda env: wrap(env, config))


class _Row(gym.Env):
    """One environment of a vector environment as a single environment's wrappers see it: `step` and `reset`
    return what the vector environment returned for it (`result`)."""

    metadata: dict[str, Any] = {}  # noqa: RUF012

    def __init__(self, observation_space, action_space):
        self.observation_space, self.action_space = observation_space, action_space
        self.result: tuple = ()

    def step(self, action):
        return self.result

    def reset(self, *, seed=None, options=None):
        return self.result


class PerEnv(gym.vector.VectorWrapper):
    """`env` (a Gymnasium VectorEnv in NEXT_STEP autoreset mode) with `wrappers(single_env)` applied to each of its
    environments: each environment's results pass through a chain of single-environment wrappers of its own
    (Monitor, NormalizeReward, ClipReward), so that the rewards and the monitor files are those of the same wrappers
    over separate environments, bitwise."""

    def __init__(self, env, wrappers):
        super().__init__(env)
        self.rows = [_Row(env.single_observation_space, env.single_action_space) for _ in range(env.num_envs)]
        self.chains = [wrappers(row) for row in self.rows]
        self.ended = np.zeros(env.num_envs, dtype=bool)

    def reset(self, *, seed=None, options=None):
        obs, infos = self.env.reset(seed=seed, options=options)
        for i, (row, chain) in enumerate(zip(self.rows, self.chains, strict=True)):
            row.result = (obs[i], {})
            chain.reset()
        self.ended[:] = False
        return obs, infos

    def step(self, actions):
        obs, rewards, terminated, truncated, infos = self.env.step(actions)
        rewards = np.array(rewards, dtype=np.float64)
        success, has = infos.get("is_success"), infos.get("_is_success")
        for i, (row, chain) in enumerate(zip(self.rows, self.chains, strict=True)):
            if self.ended[i]:  # NEXT_STEP's reset step: the chain starts its next episode, unstepped
                row.result = (obs[i], {})
                chain.reset()
                continue
            info = {"is_success": bool(success[i])} if has is not None and has[i] else {}
            row.result = (obs[i], rewards[i], bool(terminated[i]), bool(truncated[i]), info)
            rewards[i] = chain.step(actions[i])[1]
        self.ended = np.logical_or(terminated, truncated)
        return obs, rewards, terminated, truncated, infos


def ray_node() -> str:
    """The first 8 hex digits of the Ray node this process runs on ("local" outside Ray)."""
    import ray

    return ray.get_runtime_context().get_node_id()[:8] if ray.is_initialized() else "local"


def register() -> None:
    from ray.tune.registry import register_env

    register_env(ENV_NAME, make_env)

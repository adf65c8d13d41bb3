"""The SB3 `VecEnv` over the native batch (`envs.native.NativeEnvs`): what `LeanVecEnv` returns over the FMPy
environments, bitwise, from one Rust call per step instead of N Python `step`s.

It is SB3's `DummyVecEnv` over the native batch's environments, so `reset` (with the VecEnv's seeds and
options), `env_method`, `get_attr`, `set_attr`, `seed` and the generator states a resumed run restores are
DummyVecEnv's over real environments of the agent's class; only `step_wait` is the batch's. It returns a new
observation array, float32 rewards, bool dones and a list of new info dicts with `e`, `h`, `segment`,
"TimeLimit.truncated" and, for a finished episode, `is_success` and "terminal_observation" before the automatic
reset, as LeanVecEnv does. `get_attr("steps")` and `get_attr("episode_reward")` read the batch's counters.
"""

from __future__ import annotations

import os
from typing import Any

import numpy as np
from stable_baselines3.common.vec_env import DummyVecEnv

from auv_fmu_gym.envs.native import NativeEnvs

VECTORS = ("fmpy", "native")
VECTOR_ENV = "AUV_VECTOR"
THREADS_ENV = "AUV_VECTOR_THREADS"


def native_available() -> bool:
    """Whether the native vector environment's extension (`auv_fmu_native`, make native or the wheel) is installed."""
    from auv_fmu_gym.basics.packages import installed

    return installed("auv_fmu_native")


def chosen_vector(choice: str | None = None) -> str | None:
    """The vector asked for: `choice` if given (a preset's `vector`, `train --vector`), else $AUV_VECTOR, else None
    (nothing asked: the caller's default applies)."""
    return choice if choice is not None else os.environ.get(VECTOR_ENV) or None


def resolve_vector(choice: str | None = None, default: str = "fmpy") -> str:
    """The vector asked for (`chosen_vector`), else `default`; one of VECTORS."""
    vector = chosen_vector(choice) or default
    if vector not in VECTORS:
        raise ValueError(f"vector must be one of {', '.join(VECTORS)}, not {vector!r}")
    return vector


def vector_threads(choice: int | None = None) -> int:
    """`choice` if given (a preset's `vector_threads`), else $AUV_VECTOR_THREADS (which `train --jobs` sets to the
    cores per job), else 1. The numbers do not depend on it: each instance is stepped by one thread."""
    raw = choice if choice is not None else os.environ.get(THREADS_ENV) or 1
    try:
        threads = int(raw)
    except (TypeError, ValueError):
        raise ValueError(f"vector_threads must be a whole number, not {raw!r}") from None
    if threads < 1:
        raise ValueError(f"vector_threads must be at least 1, not {threads}")
    return threads


class NativeVecEnv(DummyVecEnv):
    """`n_envs` environments of `agent` with `env_kwargs` on one native batch of `threads` threads."""

    def __init__(self, agent: str, n_envs: int, env_kwargs: dict[str, Any], threads: int = 1):
        self.native = NativeEnvs(agent, n_envs, env_kwargs, threads)
        super().__init__(self.native.env_fns)
        self.native.attach([env.unwrapped for env in self.envs])

    @property
    def threads(self) -> int:
        """The batch's threads."""
        return self.native.instances.threads

    def step_wait(self):
        native = self.native
        native.step(self.actions)
        obs = native.obs.copy()
        rews = native.rewards.astype(np.float32)
        terminated, truncated = native.terminated, native.truncated
        dones = terminated | truncated
        e, h, segment, collisions = native.e, native.h, native.segment, native.collisions
        if collisions is None:
            infos = [
                {"e": e[i], "h": h[i], "segment": segment[i], "TimeLimit.truncated": False}
                for i in range(self.num_envs)
            ]
        else:
            infos = [
                {**native.info(i, e, h, segment, collisions), "TimeLimit.truncated": False}
                for i in range(self.num_envs)
            ]
        if dones.any():
            for i in np.flatnonzero(dones).tolist():
                term = bool(terminated[i])
                info = native.info(i, e, h, segment, collisions)
                info["is_success"] = native.success(i)
                info["TimeLimit.truncated"] = bool(truncated[i]) and not term
                info["terminal_observation"] = obs[i].copy()
                infos[i] = info
                obs[i], self.reset_infos[i] = self.envs[i].reset()
        return obs, rews, dones, infos

    def get_attr(self, attr_name: str, indices=None) -> list[Any]:
        if attr_name in ("steps", "episode_reward"):
            which = 0 if attr_name == "steps" else 1
            return [self.native.episode_state(i)[which] for i in self._get_indices(indices)]
        return super().get_attr(attr_name, indices)

    def set_attr(self, attr_name: str, value: Any, indices=None) -> None:
        super().set_attr(attr_name, value, indices)
        self.native.configure()

    def env_method(self, method_name: str, *method_args, indices=None, **method_kwargs) -> list[Any]:
        result = super().env_method(method_name, *method_args, indices=indices, **method_kwargs)
        self.native.configure()
        return result

    def close(self) -> None:
        super().close()
        self.native.close()

"""PPO training of one agent with a preset: DummyVecEnv of FMU instances, logs, periodic test-path evaluation."""

from __future__ import annotations

import json
import time
from pathlib import Path
from typing import Any

import numpy as np

from . import ENV_IDS
from .envs import ENVS


def make_vec_env(agent: str, n_envs: int, seed: int, env_kwargs: dict[str, Any]):
    """n_envs environments, each with its own FMU instance, stepped in this process."""
    from stable_baselines3.common.vec_env import DummyVecEnv

    cls = ENVS[agent]
    venv = DummyVecEnv([lambda: cls(**env_kwargs) for _ in range(n_envs)])
    venv.seed(seed)
    return venv


def build_model(agent: str, preset: dict[str, Any], venv, seed: int):
    import torch
    from stable_baselines3 import PPO

    policy = preset["policy"]
    activation = {"tanh": torch.nn.Tanh, "relu": torch.nn.ReLU}[policy.get("activation", "tanh")]
    policy_kwargs = {
        "net_arch": {"pi": list(policy["pi"]), "vf": list(policy["vf"])},
        "activation_fn": activation,
        "log_std_init": float(policy.get("log_std_init", 0.0)),
    }
    ppo = dict(preset["ppo"])
    if preset.get("lr_schedule", "constant") == "linear":
        start = float(ppo["learning_rate"])
        ppo["learning_rate"] = lambda progress_remaining: start * progress_remaining
    elif preset.get("lr_schedule", "constant") != "constant":
        raise ValueError(f"lr_schedule must be constant or linear, not {preset['lr_schedule']!r}")
    return PPO("MlpPolicy", venv, seed=seed, device="cpu", policy_kwargs=policy_kwargs, verbose=0, **ppo)


def train(
    agent: str,
    preset: dict[str, Any],
    out: str | Path,
    fmu: str | None = None,
    seed: int = 0,
    timesteps: int | None = None,
    progress: bool = True,
) -> dict[str, Any]:
    """Train `agent` ("PathFollowing", "CrossTrack" or "VerticalTrack"); everything goes to folder `out`."""
    import stable_baselines3
    import torch
    from stable_baselines3.common.callbacks import BaseCallback, EvalCallback
    from stable_baselines3.common.logger import configure
    from stable_baselines3.common.vec_env import DummyVecEnv, VecMonitor, VecNormalize

    if agent not in ENVS:
        raise ValueError(f"unknown agent {agent!r}; one of {', '.join(ENVS)}")
    torch.set_num_threads(1)
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    total = int(timesteps if timesteps is not None else preset["timesteps"][agent])
    n_envs = int(preset["n_envs"])
    env_kwargs = dict(preset["env"], fmu=fmu)

    venv = VecMonitor(
        make_vec_env(agent, n_envs, seed, env_kwargs), filename=str(out / "monitor.csv"), info_keywords=("is_success",)
    )
    norm = preset["normalize"]
    if norm.get("obs") or norm.get("reward"):
        venv = VecNormalize(
            venv,
            norm_obs=bool(norm.get("obs")),
            norm_reward=bool(norm.get("reward")),
            gamma=float(preset["ppo"]["gamma"]),
            clip_obs=10.0,
        )

    eval_kwargs = dict(env_kwargs, path="test", start="waypoint", current="none")
    eval_env = VecMonitor(DummyVecEnv([lambda: ENVS[agent](**eval_kwargs)]))  # wrapped as the training env
    if isinstance(venv, VecNormalize):
        eval_env = VecNormalize(eval_env, training=False, norm_obs=venv.norm_obs, norm_reward=False, clip_obs=10.0)

    class SaveNormalization(BaseCallback):
        """Keeps the normalization statistics of the best model beside it."""

        def _on_step(self) -> bool:
            vn = self.model.get_vec_normalize_env()
            if vn is not None:
                vn.save(str(out / "best_vecnormalize.pkl"))
            return True

    model = build_model(agent, preset, venv, seed)
    model.set_logger(configure(str(out), ["csv", "tensorboard"]))
    evaluation = EvalCallback(
        eval_env,
        callback_on_new_best=SaveNormalization(),
        n_eval_episodes=int(preset.get("eval_episodes", 1)),
        eval_freq=max(int(preset["eval_freq"]) // n_envs, 1),
        best_model_save_path=str(out),
        log_path=str(out),
        deterministic=True,
        verbose=0,
    )

    started = time.perf_counter()
    model.learn(total_timesteps=total, callback=evaluation, progress_bar=progress)
    wall = time.perf_counter() - started
    model.save(str(out / "final_model.zip"))
    if isinstance(venv, VecNormalize):
        venv.save(str(out / "final_vecnormalize.pkl"))

    summary = {
        "agent": agent,
        "env_id": ENV_IDS[agent],
        "preset": preset["name"],
        "config": preset["config"],
        "config_version": preset["config_version"],
        "seed": seed,
        "timesteps": int(model.num_timesteps),
        "wall_seconds": round(wall, 1),
        "fps": round(model.num_timesteps / wall, 1),
        "best_eval_reward": float(evaluation.best_mean_reward) if np.isfinite(evaluation.best_mean_reward) else None,
        "n_envs": n_envs,
        "versions": {"stable_baselines3": stable_baselines3.__version__, "torch": torch.__version__},
        "preset_values": {k: preset[k] for k in ("ppo", "policy", "normalize", "env")},
    }
    (out / "run.json").write_text(json.dumps(summary, indent=1) + "\n")
    venv.close()
    eval_env.close()
    return summary


def load_run(folder: str | Path, which: str = "best"):
    """(model, VecNormalize or None) of a training folder; `which` is "best" or "final"."""
    from stable_baselines3 import PPO
    from stable_baselines3.common.vec_env.vec_normalize import VecNormalize

    folder = Path(folder)
    zip_path = folder / f"{which}_model.zip"
    if not zip_path.is_file():
        raise FileNotFoundError(f"no {zip_path.name} in {folder}")
    model = PPO.load(str(zip_path), device="cpu")
    stats = folder / f"{which}_vecnormalize.pkl"
    vec_normalize = None
    if stats.is_file():
        import pickle

        with open(stats, "rb") as f:
            vec_normalize = pickle.load(f)
        if not isinstance(vec_normalize, VecNormalize):
            raise ValueError(f"{stats} is not a VecNormalize")
    return model, vec_normalize

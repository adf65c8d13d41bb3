"""PPO training of one agent with a preset: DummyVecEnv of FMU instances, logs, and checkpoint selection on the
validation split of the scenario suite (flown by the Rust policy runtime), never on the test path or test split."""

from __future__ import annotations

import json
import time
from pathlib import Path
from typing import Any

import numpy as np

from . import ENV_IDS
from .envs import ENVS

# The agent's own paper reward, summed over an episode: the validation score is its mean over the scenarios.
OWN_RETURN = {"PathFollowing": "e2e_return", "CrossTrack": "ct_return", "VerticalTrack": "vt_return"}
VALIDATION_FIELDS = ("timesteps", "score", "rms_e", "rms_h", "success_rate", "seconds")


def validation_score(agent: str, rows: list[dict[str, Any]]) -> float:
    """The mean of the agent's own episode return over the validation rows (a refused scenario scores -inf)."""
    key = OWN_RETURN[agent]
    values = [r[key] if r.get("error") is None and r.get(key) is not None else -np.inf for r in rows]
    return float(np.mean(values)) if values else float("nan")


def make_validation_callback(agent: str, out: Path, fmu: str, preset: dict[str, Any]):
    """Every `validation_freq` steps (and at the end), export the policy as it stands, fly it with the runtime on
    the validation scenarios of the conditions the preset trains in, log the score to progress.csv and
    validation.csv, and keep the best model and its normalization statistics."""
    import csv

    from stable_baselines3.common.callbacks import BaseCallback

    from . import suite
    from .export import export_policy, save
    from .fmu import load_model

    description = load_model(fmu).description
    validation = preset["validation"]
    conditions = list(validation["conditions"])
    freq = int(validation["freq"])
    limit = validation.get("limit")
    threads = int(validation.get("threads", 2))

    class Validation(BaseCallback):
        def __init__(self):
            super().__init__()
            self.best_score = -np.inf
            self.best_timesteps = None
            self.seconds = 0.0
            self.passes = 0
            self.last = -1
            self.log = out / "validation.csv"
            with open(self.log, "w", newline="") as f:
                csv.writer(f).writerow(VALIDATION_FIELDS)

        def _on_step(self) -> bool:
            calls = max(freq // self.training_env.num_envs, 1)
            if self.n_calls % calls == 0:
                self.validate()
            return True

        def _on_training_end(self) -> None:
            if self.last != self.num_timesteps:
                self.validate()

        def validate(self) -> None:
            started = time.perf_counter()
            self.last = self.num_timesteps
            normalize = self.model.get_vec_normalize_env()
            policy = out / "validation_policy.json"
            save(export_policy(self.model, agent, description, normalize), policy)
            try:
                document = suite.fly_suite(
                    [f"agent={policy}"],
                    split="validation",
                    conditions=conditions,
                    limit=limit,
                    fmu=fmu,
                    threads=threads,
                )
            finally:
                policy.unlink(missing_ok=True)
            rows = document["rows"]
            score = validation_score(agent, rows)
            figures = {
                "score": score,
                "rms_e": float(np.mean([r["rms_e"] for r in rows if r["rms_e"] is not None])),
                "rms_h": float(np.mean([r["rms_h"] for r in rows if r["rms_h"] is not None])),
                "success_rate": float(np.mean([bool(r["completed"]) for r in rows])),
            }
            if score > self.best_score:
                self.best_score, self.best_timesteps = score, self.num_timesteps
                self.model.save(str(out / "best_model.zip"))
                if normalize is not None:
                    normalize.save(str(out / "best_vecnormalize.pkl"))
            for k, v in figures.items():
                self.logger.record(f"validation/{k}", v)
            self.passes += 1
            spent = time.perf_counter() - started
            self.seconds += spent
            with open(self.log, "a", newline="") as f:
                row = [self.num_timesteps, *(figures[k] for k in VALIDATION_FIELDS[1:-1]), round(spent, 3)]
                csv.writer(f).writerow(row)

        def summary(self) -> dict[str, Any]:
            return {
                "suite": "standard",
                "split": "validation",
                "conditions": conditions,
                "limit": limit,
                "score": f"mean {OWN_RETURN[agent]} over the scenarios",
                "freq": freq,
                "passes": self.passes,
                "best_score": float(self.best_score) if np.isfinite(self.best_score) else None,
                "best_timesteps": self.best_timesteps,
                "seconds": round(self.seconds, 2),
            }

    return Validation()


def make_vec_env(agent: str, n_envs: int, seed: int, env_kwargs: dict[str, Any], impl: str | None = None):
    """n_envs environments, each with its own FMU instance, stepped in this process: a `LeanVecEnv` for the
    lean PPO implementation, SB3's `DummyVecEnv` for "sb3" (`impl`, else $AUV_PPO_IMPL, else lean)."""
    from stable_baselines3.common.vec_env import DummyVecEnv

    from .fast_ppo import LeanVecEnv, resolve_impl

    cls = ENVS[agent]
    vec_env = LeanVecEnv if resolve_impl(impl) == "lean" else DummyVecEnv
    venv = vec_env([lambda: cls(**env_kwargs) for _ in range(n_envs)])
    venv.seed(seed)
    return venv


def build_model(agent: str, preset: dict[str, Any], venv, seed: int):
    """The preset's PPO on `venv`: `fast_ppo.LeanPPO` (SB3's PPO with a lean rollout path; its saved models are
    ordinary PPO zips) or SB3's `PPO`, by the preset's `ppo_impl` ("lean" or "sb3"), else $AUV_PPO_IMPL, else
    lean."""
    import torch
    from stable_baselines3 import PPO

    from .fast_ppo import LeanPPO, resolve_impl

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
    algorithm = LeanPPO if resolve_impl(preset.get("ppo_impl")) == "lean" else PPO
    return algorithm("MlpPolicy", venv, seed=seed, device="cpu", policy_kwargs=policy_kwargs, verbose=0, **ppo)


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
    from stable_baselines3.common.logger import configure
    from stable_baselines3.common.vec_env import VecMonitor, VecNormalize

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

    model = build_model(agent, preset, venv, seed)
    model.set_logger(configure(str(out), ["csv", "tensorboard"]))
    validation = make_validation_callback(agent, out, fmu, preset)

    started = time.perf_counter()
    model.learn(total_timesteps=total, callback=validation, progress_bar=progress)
    wall = time.perf_counter() - started
    selection = validation.summary()
    selection["fraction_of_wall_time"] = round(selection["seconds"] / wall, 4) if wall > 0 else None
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
        "validation_score": selection["best_score"],
        "validation": selection,
        "n_envs": n_envs,
        "versions": {"stable_baselines3": stable_baselines3.__version__, "torch": torch.__version__},
        "preset_values": {k: preset[k] for k in ("ppo", "policy", "normalize", "env", "validation")},
    }
    (out / "run.json").write_text(json.dumps(summary, indent=1) + "\n")
    venv.close()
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

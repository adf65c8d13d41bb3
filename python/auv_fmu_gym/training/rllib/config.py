"""A preset of configs/ppo.toml as RLlib's PPOConfig (one to one where the libraries allow; what differs is in
`DIFFERENCES`), the env runners' layout, and SB3's initialization of the networks."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

from auv_fmu_gym.training.rllib.env_runners import ENV_NAME
from auv_fmu_gym.training.rllib.errors import require_ray
from auv_fmu_gym.training.run import linear_lr

# The preset keys that RLlib's PPO takes under another name, and what has no counterpart (README, "RLlib").
DIFFERENCES = {
    "batch": "n_envs x n_steps per update as RLlib's train_batch_size_per_learner, collected by the env runners "
    "(n_envs spread over them, rounded up to a multiple of the runners)",
    "normalize.obs": "RLlib's MeanStdFilter connector (statistics merged over the env runners; sample std, "
    "divides by std + 1e-6) instead of VecNormalize",
    "normalize.reward": "Gymnasium's NormalizeReward + ClipReward(-10, 10) in each env (statistics per env, "
    "not shared by the envs as VecNormalize's are)",
    "clip_range_vf": "not available: RLlib's vf_clip_param clips the value loss, not the change of the value; "
    "runs use no value clipping (vf_clip_param = inf)",
    "advantages": "normalized over the whole train batch (SB3: per minibatch)",
    "adam": "torch's Adam defaults (eps 1e-8; SB3 1e-5)",
}


def runner_layout(n_envs: int, env_runners: int) -> tuple[int, int]:
    """(envs per env runner, total envs): the preset's n_envs spread over the runners (0 runners: the driver
    samples), rounded up so that every runner steps as many envs."""
    if env_runners < 0:
        raise ValueError(f"--env-runners {env_runners}: give 0 (sample in the driver) or more")
    per = math.ceil(n_envs / max(env_runners, 1))
    return per, per * max(env_runners, 1)


def ppo_config(
    agent: str,
    preset: dict[str, Any],
    fmu: str,
    seed: int,
    env_runners: int,
    cpus_per_env_runner: float = 0.5,
    monitor: str | None = None,
    total_timesteps: int | None = None,
):
    """RLlib's PPOConfig for a preset of configs/ppo.toml (new API stack, one local learner)."""
    require_ray()
    from ray.rllib.algorithms.ppo import PPOConfig
    from ray.rllib.core.rl_module.default_model_config import DefaultModelConfig

    ppo, policy, norm = preset["ppo"], preset["policy"], preset["normalize"]
    if list(policy["pi"]) != list(policy["vf"]):
        raise ValueError("the rllib backend builds the actor and the critic with the same hidden layers: pi == vf")
    per_runner, total_envs = runner_layout(int(preset["n_envs"]), env_runners)
    n_steps = int(ppo.get("n_steps", 2048))
    batch = n_steps * total_envs
    env = dict(preset["env"], fmu=str(Path(fmu).resolve()))
    if env.get("partner"):
        env["partner"] = str(Path(env["partner"]).resolve())
    gamma = float(ppo.get("gamma", 0.99))
    lr: Any = float(ppo.get("learning_rate", 3e-4))
    if linear_lr(preset):
        lr = [[0, lr], [int(total_timesteps or preset["timesteps"][agent]), 0.0]]

    from auv_fmu_gym.training.native_vec import resolve_vector, vector_threads

    native = resolve_vector(preset.get("vector")) == "native"
    connector = None
    if norm.get("obs"):

        def connector(env, spaces=None, device=None):
            from ray.rllib.connectors.env_to_module import MeanStdFilter

            return MeanStdFilter(clip_by_value=10.0)

    config = (
        PPOConfig()
        .environment(
            ENV_NAME,
            env_config={
                "agent": agent,
                "env": env,
                "normalize_reward": bool(norm.get("reward")),
                "gamma": gamma,
                "monitor": monitor,
                **({"vector_threads": vector_threads(preset.get("vector_threads"))} if native else {}),
            },
            # Our action boxes are [-1, 1]: the env receives clip(sample, -1, 1), as SB3's PPO clips its actions.
            normalize_actions=False,
            clip_actions=True,
        )
        .env_runners(
            num_env_runners=env_runners,
            num_envs_per_env_runner=per_runner,
            num_cpus_per_env_runner=cpus_per_env_runner,
            rollout_fragment_length=n_steps,
            env_to_module_connector=connector,
            # native: each runner's envs are one native batch, built by the env creator (`make_env`)
            gym_env_vectorize_mode="vector_entry_point" if native else "sync",
        )
        .training(
            lr=lr,
            gamma=gamma,
            lambda_=float(ppo.get("gae_lambda", 0.95)),
            clip_param=float(ppo.get("clip_range", 0.2)),
            vf_clip_param=float("inf"),
            entropy_coeff=float(ppo.get("ent_coef", 0.0)),
            vf_loss_coeff=float(ppo.get("vf_coef", 0.5)),
            grad_clip=float(ppo.get("max_grad_norm", 0.5)),
            grad_clip_by="global_norm",
            use_kl_loss=False,
            train_batch_size_per_learner=batch,
            minibatch_size=int(ppo.get("batch_size", 64)),
            num_epochs=int(ppo.get("n_epochs", 10)),
        )
        .rl_module(
            model_config=DefaultModelConfig(
                fcnet_hiddens=list(policy["pi"]),
                fcnet_activation=policy.get("activation", "tanh"),
                vf_share_layers=False,
                free_log_std=True,  # SB3's state-independent log std
            )
        )
        .learners(num_learners=0)
        .fault_tolerance(restart_failed_env_runners=True, max_num_env_runner_restarts=100)
        .debugging(seed=seed, log_level="ERROR")
    )
    return config


def sb3_initialization(module, log_std_init: float) -> None:
    """SB3's MlpPolicy initialization on RLlib's PPO module: orthogonal weights (gain sqrt 2 in the hidden
    layers, 0.01 on the action mean, 1 on the value), zero biases, the log std at the preset's value."""
    import torch

    def reset(sequential, last_gain: float) -> None:
        linears = [m for m in sequential if isinstance(m, torch.nn.Linear)]
        for k, layer in enumerate(linears):
            torch.nn.init.orthogonal_(layer.weight, gain=math.sqrt(2) if k < len(linears) - 1 else last_gain)
            torch.nn.init.zeros_(layer.bias)

    with torch.no_grad():
        reset(module.encoder.actor_encoder.net.mlp, math.sqrt(2))
        reset(module.encoder.critic_encoder.net.mlp, math.sqrt(2))
        reset(module.pi.net.mlp, 0.01)
        reset(module.vf.net.mlp, 1.0)
        module.pi.log_std.fill_(float(log_std_init))

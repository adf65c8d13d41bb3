"""PPO on Ray RLlib (the new API stack) over the same Gymnasium environments and FMU as the SB3 side.

`train_rllib` writes the run folder `train` writes (progress.csv with the validation score, TensorBoard events,
monitor files, run.json, validation.csv, a checkpoint to resume, the best checkpoint by validation score), and
`load_checkpoint` + `export_module` turn an RLlib checkpoint into the policy file the runtime, `eval` and the
agent FMUs take. Each env runner builds its own FMU instances from the path in its env config (nothing FMI-related
is pickled). A preset maps to RLlib's PPO one to one where the libraries allow (`ppo_config`; what differs is in
the README's table and in `DIFFERENCES`).
"""

from __future__ import annotations

import csv
import itertools
import json
import logging
import math
import os
import re
import shutil
import time
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np

from auv_fmu_gym.basics.files import recorded_path
from auv_fmu_gym.basics.registry import ENV_IDS
from auv_fmu_gym.envs import ENVS
from auv_fmu_gym.training import provenance
from auv_fmu_gym.training.run import CHECKPOINT, linear_lr, swap_in

_ENVS_MADE = itertools.count()
ENV_NAME = "auv-fmu"  # the creator registered with Ray Tune's registry; the agent is in the env config
# The resumable state, CHECKPOINT/: RLlib's checkpoint in CHECKPOINT/algorithm, beside our state.json.
BEST, FINAL = "best_checkpoint", "final_checkpoint"
MODULE_PATH = ("learner_group", "learner", "rl_module", "default_policy")
FILTER_PATH = ("env_runner", "env_to_module_connector", "MeanStdFilter")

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


def require_ray() -> None:
    """Ray RLlib and Tune importable, or a one-line reason naming the extra to install."""
    try:
        import ray  # noqa: F401
        from ray.rllib.algorithms.ppo import PPOConfig  # noqa: F401
    except ModuleNotFoundError as err:
        raise RuntimeError(
            f"this needs Ray RLlib and Tune ({err.name} is missing): pip install -e './python[ray]'"
        ) from None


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


def _checkpoint_parts(path: Path) -> tuple[Path, Path]:
    path = Path(path)
    if (path / "algorithm" / "rllib_checkpoint.json").is_file():
        path = path / "algorithm"  # a run's checkpoint/ folder
    if not (path / "rllib_checkpoint.json").is_file():
        raise FileNotFoundError(f"{path} is not an RLlib checkpoint (no rllib_checkpoint.json)")
    return path.joinpath(*MODULE_PATH), path.joinpath(*FILTER_PATH)


def load_filter(path: str | Path, observation_space):
    """RLlib's observation filter (ray.rllib.utils.filter.MeanStdFilter, callable as `f(obs, update=False)`) of a
    checkpoint, or None when the run normalized no observations."""
    from ray.rllib.connectors.env_to_module import MeanStdFilter
    from ray.rllib.utils import filter as rllib_filter

    _, filter_path = _checkpoint_parts(Path(path))
    if not filter_path.is_dir():
        return None
    restored = MeanStdFilter()
    # Set after construction: the constructor's recomputation of the output space needs the clip set first.
    restored.input_observation_space = observation_space
    restored.restore_from_path(filter_path)
    state = restored.get_state()
    if list(state) != [None]:
        raise ValueError(f"{filter_path}: a multi-agent filter ({list(state)}) is not a single agent's")
    agent = state[None]
    (stats,) = [rllib_filter.RunningStat.from_state(s) for s in agent["running_stats"]]
    obs_filter = rllib_filter.MeanStdFilter(
        stats.shape, demean=agent["de_mean_to_zero"], destd=agent["de_std_to_one"], clip=agent["clip_by_value"]
    )
    obs_filter.running_stats = stats
    return obs_filter


def load_checkpoint(path: str | Path):
    """(the PPO RLModule, its observation normalization as the policy file states it, or None) of an RLlib
    checkpoint folder (Algorithm.save_to_path) or of a run's checkpoint/ folder."""
    require_ray()
    from ray.rllib.core.rl_module.rl_module import RLModule

    module_path, _ = _checkpoint_parts(Path(path))
    module = RLModule.from_checkpoint(module_path)
    obs_filter = load_filter(path, module.observation_space)
    if obs_filter is None:
        return module, None
    if not (obs_filter.demean and obs_filter.destd):
        raise ValueError(f"{path}: only an observation filter that both centres and scales can be exported")
    from ray.rllib.utils.numpy import SMALL_NUMBER

    # RLlib's filter divides by the float32 std + SMALL_NUMBER (1e-6 in Ray 2.61): as the policy file's
    # (obs - mean) / sqrt(var + epsilon) with var = (std + SMALL_NUMBER)^2 and epsilon 0.
    std = np.asarray(obs_filter.running_stats.std + SMALL_NUMBER, np.float64)
    return module, {
        "mean": np.asarray(obs_filter.running_stats.mean, np.float64).tolist(),
        "var": (std * std).tolist(),
        "epsilon": 0.0,
        "clip": float(obs_filter.clip) if obs_filter.clip else float("inf"),
    }


def export_module(
    module,
    normalization,
    agent: str,
    description,
    metadata: dict[str, Any] | None = None,
    residual_scale: float | None = None,
):
    """The policy file's document for RLlib's PPO module: the actor encoder and the pi head's mean (the log std
    of the free-log-std head is not part of the deterministic action)."""
    from auv_fmu_gym.export.policy import policy_document
    from auv_fmu_gym.training.torch_layers import dense_layers

    encoder = getattr(getattr(module, "encoder", None), "actor_encoder", None)
    head = getattr(getattr(module, "pi", None), "net", None)
    if encoder is None or head is None or not hasattr(module.pi, "log_std"):
        raise ValueError(
            f"cannot export {type(module).__name__}: a PPO module with an MLP actor encoder and a free-log-std "
            "pi head (vf_share_layers=False, free_log_std=True) is what `train --backend rllib` builds"
        )
    layers = dense_layers([*encoder.net.mlp, *head.mlp])
    return policy_document(agent, description, layers, normalization, module.action_space, metadata, residual_scale)


PROGRESS_FIELDS = (
    "time/total_timesteps",
    "time/iterations",
    "time/time_elapsed",
    "time/fps",
    "rollout/ep_rew_mean",
    "rollout/ep_len_mean",
    "train/policy_loss",
    "train/value_loss",
    "train/entropy",
    "train/learning_rate",
    "fault_tolerance/healthy_env_runners",
    "fault_tolerance/env_runner_restarts",
    "validation/score",
    "validation/rms_e",
    "validation/rms_h",
    "validation/success_rate",
)


def _figures(result: dict[str, Any]) -> dict[str, Any]:
    runners = result.get("env_runners", {})
    learner = result.get("learners", {}).get("default_policy", {})
    faults = result.get("fault_tolerance", {})
    return {
        "rollout/ep_rew_mean": runners.get("episode_return_mean"),
        "rollout/ep_len_mean": runners.get("episode_len_mean"),
        "train/policy_loss": learner.get("policy_loss"),
        "train/value_loss": learner.get("vf_loss"),
        "train/entropy": learner.get("entropy"),
        "train/learning_rate": learner.get("default_optimizer_learning_rate"),
        "fault_tolerance/healthy_env_runners": faults.get("num_healthy_workers"),
        "fault_tolerance/env_runner_restarts": faults.get("num_remote_worker_restarts"),
    }


def _number(x) -> float | None:
    try:
        value = float(x)
    except (TypeError, ValueError):
        return None
    return value if math.isfinite(value) else None


# The last line of a traceback that says what failed in an env runner: our FMU driver's errors (FmuError), a missing
# FMU, a set-up our environments refuse.
_REASON = re.compile(r"^(?:auv_fmu_gym\.[\w.]*Error|FileNotFoundError|ValueError): .+$", re.M)


class EnvRunnerErrors(logging.Handler):
    """Collects the errors RLlib logs about its env runners (an env runner's exception reaches the driver only as
    RLlib's log line, and its build then fails with an IndexError of its own); appends them to `log` and gives the
    FMU's message, the last error line of the last record that has one."""

    def __init__(self, log: Path):
        super().__init__(level=logging.ERROR)
        self.log = log
        self.reason: str | None = None

    def emit(self, record: logging.LogRecord) -> None:
        text = record.getMessage()
        found = _REASON.findall(text)
        if found:
            self.reason = found[-1].strip()
        with open(self.log, "a") as f:
            f.write(f"{time.strftime('%Y-%m-%dT%H:%M:%S')} {text}\n")

    def __enter__(self) -> EnvRunnerErrors:
        self.reason = None  # only what is logged inside this block explains an error raised in it
        logging.getLogger("ray.rllib").addHandler(self)
        return self

    def __exit__(self, kind, err, tb) -> None:
        logging.getLogger("ray.rllib").removeHandler(self)
        if err is not None and self.reason is not None and not isinstance(err, KeyboardInterrupt):
            raise RuntimeError(f"an env runner failed: {self.reason}") from err


def build_algo(config: Any, logdir: Path) -> Any:
    """`config.build_algo()` with the algorithm's Trainable log folder in `logdir`. Outside a Tune trial with storage,
    Ray makes that folder as a new dated one under ~/ray_results for every algorithm (nothing here reads it) and offers
    no setting for it: the module's default is swapped for the time of the build."""
    from ray.tune.trainable import trainable

    logdir.mkdir(parents=True, exist_ok=True)
    default = trainable.DEFAULT_STORAGE_PATH
    trainable.DEFAULT_STORAGE_PATH = str(logdir)
    try:
        return config.build_algo()
    finally:
        trainable.DEFAULT_STORAGE_PATH = default


def init_ray(address: str | None) -> bool:
    """Connect to the cluster at `address`, or start a local Ray sized to this machine; False when Ray was
    already running in this process (a Tune trial, a test), which is then left as it is."""
    import ray

    if ray.is_initialized():
        return False
    if address:
        from ray.exceptions import AuthenticationError

        try:
            ray.init(address=address, log_to_driver=False)
        except AuthenticationError as err:
            # Ray's own message is a paragraph; the user needs the one thing to do (README, "A cluster").
            raise RuntimeError(
                f"the Ray cluster at {address} needs its authentication token: put the head's token (`ray "
                f"get-auth-token` there) in a file and set RAY_AUTH_TOKEN_PATH to it ({str(err).split('.')[0]})"
            ) from err
    else:
        ray.init(num_cpus=os.cpu_count() or 1, include_dashboard=False, log_to_driver=False)
    return True


def train_rllib(
    agent: str,
    preset: dict[str, Any],
    out: str | Path,
    fmu: str,
    seed: int = 0,
    timesteps: int | None = None,
    env_runners: int = 2,
    cpus_per_env_runner: float = 0.5,
    address: str | None = None,
    progress: bool = True,
    folder: str = "new",
    report=None,
) -> dict[str, Any]:
    """Train `agent` with RLlib's PPO; the run folder as `sb3.train` writes it (`folder` new, overwrite or
    resume). `report(figures, checkpoint_folder)`, if given, is called after every validation pass, once the
    checkpoint that holds the state at that pass is written (Tune's trials report through it)."""
    require_ray()
    import ray
    import torch

    from auv_fmu_gym.fmu import load_model
    from auv_fmu_gym.training.run import Validator, start_run

    if "curriculum" in preset:
        raise ValueError(
            f"preset {preset['name']!r} has a curriculum, which the sb3 backend runs (its stages switch the "
            "environments between rollouts); on rllib give the environments one level or a mix ([env] level)"
        )
    out = Path(out)
    state, done, total = start_run(agent, preset, out, folder, timesteps)
    resumed = state is not None
    description = load_model(fmu).description
    (out / "monitor").mkdir(exist_ok=True)
    validator = Validator(agent, out, fmu, preset, done if resumed else None)
    checkpoint_freq = int(preset.get("checkpoint_freq", validator.freq))
    if resumed:
        validator.restore(state["validation"])

    started_ray = init_ray(address)
    register()
    config = ppo_config(
        agent, preset, fmu, seed, env_runners, cpus_per_env_runner, str((out / "monitor").resolve()), total
    )
    # One env built here first: an FMU that refuses the preset's set-up says why in one line, instead of an env
    # runner dying in its constructor (RLlib then reports an IndexError of its own).
    try:
        native = config.gym_env_vectorize_mode == "vector_entry_point"
        make_env(dict(config.env_config, monitor=None, **({"num_envs": 1} if native else {}))).close()
    except Exception as err:
        raise RuntimeError(f"the env runners' environment cannot start: {err}") from err
    algo = None
    writer = None
    errors = EnvRunnerErrors(out / "env_runners.log")  # what RLlib logs about failed env runners, kept in the run
    try:
        with errors:
            algo = build_algo(config, out / "trainable")
        if resumed:
            algo.restore_from_path(str((out / CHECKPOINT / "algorithm").resolve()))
        else:

            def initialize(learner):
                sb3_initialization(learner.module["default_policy"], preset["policy"].get("log_std_init", 0.0))

            algo.learner_group.foreach_learner(initialize)
            algo.env_runner_group.sync_weights(
                from_worker_or_learner_group=algo.learner_group, inference_only=True, timeout_seconds=60.0
            )
        from torch.utils.tensorboard import SummaryWriter

        writer = SummaryWriter(str(out / f"RLlib_{seed}"))
        progress_path = out / "progress.csv"
        if resumed and progress_path.is_file():
            progress_path.rename(out / f"progress.before-{done}.csv")
        with open(progress_path, "w", newline="") as f:
            csv.writer(f).writerow(PROGRESS_FIELDS)

        bar = _progress_bar(total, done) if progress else None
        steps, iterations, started = done, 0, time.perf_counter()
        last_checkpoint = done
        while steps < total:
            with errors:
                result = algo.train()
            iterations += 1
            sampled = int(result["env_runners"].get("num_env_steps_sampled", 0) or 0)
            steps += sampled
            if bar is not None:
                bar.update(sampled)
            figures = _figures(result)
            elapsed = time.perf_counter() - started
            figures.update(
                {
                    "time/total_timesteps": steps,
                    "time/iterations": iterations,
                    "time/time_elapsed": round(elapsed, 2),
                    "time/fps": round((steps - done) / elapsed, 1) if elapsed > 0 else None,
                }
            )
            passed = validator.due(steps) or steps >= total
            due_checkpoint = steps // checkpoint_freq > last_checkpoint // checkpoint_freq
            if passed or due_checkpoint:
                figures.update(_checkpoint(algo, out, steps, validator, (agent, description) if passed else None))
                last_checkpoint = steps
            with open(progress_path, "a", newline="") as f:
                csv.writer(f).writerow([_csv(figures.get(k)) for k in PROGRESS_FIELDS])
            for k, v in figures.items():
                if _number(v) is not None:
                    writer.add_scalar(k, float(v), steps)
            if passed and report is not None:
                report({"timesteps": steps, **validator.latest}, out / CHECKPOINT)
        if bar is not None:
            bar.close()
        wall = time.perf_counter() - started
        _copy_in(out / CHECKPOINT / "algorithm", out / FINAL)  # the last pass's checkpoint is the final state
    finally:
        if writer is not None:
            writer.close()
        if algo is not None:
            algo.stop()
        if started_ray:
            ray.shutdown()

    selection = validator.summary()
    selection["fraction_of_wall_time"] = round(selection["seconds"] / wall, 4) if wall > 0 else None
    summary = {
        "agent": agent,
        "env_id": ENV_IDS[agent],
        "backend": "rllib",
        "preset": preset["name"],
        "config": recorded_path(preset["config"]),
        "config_version": preset["config_version"],
        "seed": seed,
        "timesteps": int(steps),
        "wall_seconds": round(wall, 1),
        "resumed_from": done if resumed else None,
        "fps": round((steps - done) / wall, 1) if wall > 0 else None,
        "validation_score": selection["best_score"],
        "validation": selection,
        "n_envs": runner_layout(int(preset["n_envs"]), env_runners)[1],
        "env_runners": env_runners,
        "address": address,
        "ppo_impl": "RLlib PPO (new API stack)",
        "versions": {"ray": ray.__version__, "torch": torch.__version__},
        "provenance": provenance.collect(fmu),
        "preset_values": {k: preset[k] for k in ("ppo", "policy", "normalize", "env", "validation")},
        "differences_from_sb3": DIFFERENCES,
    }
    (out / "run.json").write_text(json.dumps(summary, indent=1) + "\n")
    return summary


def _csv(value) -> Any:
    return "" if value is None else value


def _progress_bar(total: int, done: int):
    from tqdm import tqdm

    return tqdm(total=total, initial=done, unit="step", desc="rllib ppo")


def _checkpoint(algo, out: Path, steps: int, validator, validate: tuple[str, Any] | None) -> dict[str, Any]:
    """The resumable checkpoint of step `steps`, swapped in whole: RLlib's state saved once, and with `validate`
    (agent, model description) a validation pass on it through the export path itself; the checkpoint is copied
    to best_checkpoint/ when its score is the best so far, and state.json records the validation state after the
    pass. The pass's figures, under `validation/`."""
    new = out / f"{CHECKPOINT}.new"
    shutil.rmtree(new, ignore_errors=True)
    new.mkdir()
    saved = new / "algorithm"
    algo.save_to_path(str(saved.resolve()))
    figures: dict[str, Any] = {}
    if validate is not None:
        agent, description = validate
        module, normalization = load_checkpoint(saved)
        document = export_module(module, normalization, agent, description, residual_scale=validator.residual_scale)
        figures, best = validator.validate(steps, document)
        if best:
            _copy_in(saved, out / BEST)
    (new / "state.json").write_text(json.dumps({"num_timesteps": steps, "validation": validator.state()}) + "\n")
    swap_in(new, out / CHECKPOINT)
    return {f"validation/{k}": v for k, v in figures.items()}


def _copy_in(source: Path, final: Path) -> None:
    """Folder `source` copied to `final`, swapped in whole."""
    new = final.with_name(final.name + ".new")
    shutil.rmtree(new, ignore_errors=True)
    shutil.copytree(source, new)
    swap_in(new, final)


def is_rllib_run(path: str | Path) -> bool:
    """Whether `path` is an RLlib run folder (run.json says so, or it holds an RLlib checkpoint) or checkpoint."""
    path = Path(path)
    run = path / "run.json"
    if run.is_file():
        try:
            return json.loads(run.read_text()).get("backend") == "rllib"
        except json.JSONDecodeError:
            return False
    return any((path / sub / "rllib_checkpoint.json").is_file() for sub in ("", BEST, FINAL, "algorithm"))


def run_checkpoint(path: str | Path, which: str = "best") -> Path:
    """The checkpoint folder of an RLlib run folder (`which` best or final), or `path` itself if it is one."""
    path = Path(path)
    if (path / "rllib_checkpoint.json").is_file() or (path / "algorithm" / "rllib_checkpoint.json").is_file():
        return path
    folder = path / (BEST if which == "best" else FINAL)
    if not (folder / "rllib_checkpoint.json").is_file():
        hint = " (no validation pass kept a checkpoint: export --which final)" if which == "best" else ""
        raise FileNotFoundError(f"no {folder.name} in {path}{hint}")
    return folder

"""PPO training of one agent with a preset: DummyVecEnv of FMU instances, logs, and checkpoint selection on the
validation split of the scenario suite (flown by the Rust policy runtime), never on the test path or test split."""

from __future__ import annotations

import base64
import json
import shutil
import time
from pathlib import Path
from typing import Any

import numpy as np

from auv_fmu_gym.basics.agents import AGENTS
from auv_fmu_gym.basics.files import recorded_path
from auv_fmu_gym.basics.registry import ENV_IDS
from auv_fmu_gym.envs import ENVS
from auv_fmu_gym.training import provenance
from auv_fmu_gym.training.presets import Curriculum
from auv_fmu_gym.training.run import CHECKPOINT, Validator, linear_lr, start_run, swap_in


def export_policy(
    model,
    agent: str,
    model_description,
    vec_normalize=None,
    metadata: dict[str, Any] | None = None,
    residual_scale: float | None = None,
    history: int = 1,
) -> dict[str, Any]:
    """The JSON document for an SB3 PPO `model` of `agent`; `vec_normalize` is the training VecNormalize, if any;
    `residual_scale` a residual agent's preset value (`env.residual_scale`); `history` its `policy.history`."""
    import torch.nn as nn

    from auv_fmu_gym.export.policy import observation_variables, policy_document
    from auv_fmu_gym.training.torch_layers import dense_layers

    if agent not in AGENTS:
        raise ValueError(f"unknown agent {agent!r}; one of {', '.join(AGENTS)}")
    policy = model.policy
    extractor = getattr(policy, "pi_features_extractor", policy.features_extractor)
    if not isinstance(getattr(extractor, "flatten", None), nn.Flatten) or policy.squash_output:
        raise ValueError("only an MlpPolicy with a flat observation and no squashing can be exported")
    n_obs = policy.observation_space.shape[0]
    if history > 1:  # the stacked input: history * (observations + actions)
        n_obs = n_obs // history - policy.action_space.shape[0]
    observation_variables(agent, model_description, n_obs)  # the FMU's count first: the clearer message

    normalization = None
    if vec_normalize is not None and vec_normalize.norm_obs:
        rms = vec_normalize.obs_rms
        normalization = {
            "mean": np.asarray(rms.mean, np.float64).tolist(),
            "var": np.asarray(rms.var, np.float64).tolist(),
            "epsilon": float(vec_normalize.epsilon),
            "clip": float(vec_normalize.clip_obs),
        }
    layers = dense_layers([*policy.mlp_extractor.policy_net, policy.action_net])
    return policy_document(
        agent, model_description, layers, normalization, policy.action_space, metadata, residual_scale, history
    )


def make_validation_callback(
    agent: str,
    out: Path,
    fmu: str,
    preset: dict[str, Any],
    resumed_at: int | None = None,
    curriculum: Curriculum | None = None,
):
    """SB3's side of the validation passes: the policy exported with its normalization statistics, the best model
    and its statistics kept as best_model.zip and best_vecnormalize.pkl, the figures in SB3's logger."""
    from stable_baselines3.common.callbacks import BaseCallback

    from auv_fmu_gym.fmu import load_model

    description = load_model(fmu).description

    class Validation(BaseCallback):
        def __init__(self):
            super().__init__()
            self.validator = Validator(agent, out, fmu, preset, resumed_at, curriculum)

        def _on_step(self) -> bool:
            if self.validator.due(self.num_timesteps):
                self.validate()
            return True

        def _on_training_end(self) -> None:
            if self.validator.last != self.num_timesteps:
                self.validate()

        def validate(self) -> None:
            normalize = self.model.get_vec_normalize_env()
            document = export_policy(
                self.model,
                agent,
                description,
                normalize,
                residual_scale=self.validator.residual_scale,
                history=int(preset["policy"].get("history", 1)),
            )
            figures, best = self.validator.validate(self.num_timesteps, document)
            if best:
                self.model.save(str(out / "best_model.zip"))
                if normalize is not None:
                    normalize.save(str(out / "best_vecnormalize.pkl"))
            for k, v in figures.items():
                self.logger.record(f"validation/{k}", v)

        def state(self) -> dict[str, Any]:
            return self.validator.state()

        def restore(self, state: dict[str, Any]) -> None:
            self.validator.restore(state)

        def summary(self) -> dict[str, Any]:
            return self.validator.summary()

    return Validation()


def make_curriculum_callback(curriculum: Curriculum, out: Path, start: int = 0):
    """The stages of a curriculum: at each stage's first step the environments' level changes (`set_level`, from
    their next episode on) and the model that ends the stage before is kept as stages/K-LEVEL.zip."""
    from stable_baselines3.common.callbacks import BaseCallback

    class Stages(BaseCallback):
        def __init__(self):
            super().__init__()
            self.stage = curriculum.stage_at(start)[0]

        def _on_step(self) -> bool:
            k, level = curriculum.stage_at(self.num_timesteps)
            if k != self.stage:
                self.keep(self.stage)
                self.stage = k
                self.training_env.env_method("set_level", level)
            self.logger.record("curriculum/stage", k)
            return True

        def _on_training_end(self) -> None:
            self.keep(self.stage)

        def keep(self, k: int) -> None:
            folder = out / "stages"
            folder.mkdir(exist_ok=True)
            self.model.save(str(folder / f"{k}-{curriculum.levels[k]}.zip"))

    return Stages()


def _rng_state(venv) -> dict[str, Any]:
    import torch

    envs = venv.unwrapped.envs
    return {
        "torch": base64.b64encode(torch.get_rng_state().numpy().tobytes()).decode(),
        # SB3 shuffles its minibatches with numpy's legacy global generator.
        "numpy": _jsonable(np.random.get_state()),  # noqa: NPY002
        "envs": [e.unwrapped.np_random.bit_generator.state for e in envs],
    }


def _jsonable(state) -> list:
    return [x.tolist() if isinstance(x, np.ndarray) else x for x in state]


def _restore_rng(venv, state: dict[str, Any]) -> None:
    import torch

    torch.set_rng_state(torch.from_numpy(np.frombuffer(base64.b64decode(state["torch"]), dtype=np.uint8).copy()))
    kind, keys, pos, has_gauss, cached = state["numpy"]
    np.random.set_state((kind, np.array(keys, dtype=np.uint32), pos, has_gauss, cached))  # noqa: NPY002
    for env, s in zip(venv.unwrapped.envs, state["envs"], strict=True):
        env.unwrapped.np_random.bit_generator.state = s


def make_checkpoint_callback(out: Path, freq: int, validation, start: int = 0):
    """Every `freq` steps: the model (with its optimizer), the normalization statistics, the step count, the
    validation state and the random states, written beside the old checkpoint and swapped in whole. `start`: the
    step of the checkpoint a resumed run continues from."""
    from stable_baselines3.common.callbacks import BaseCallback

    class Checkpoint(BaseCallback):
        def __init__(self):
            super().__init__()
            self.last = start

        def _on_step(self) -> bool:
            if self.num_timesteps // freq > self.last // freq:
                self.save()
            return True

        def save(self) -> None:
            self.last = self.num_timesteps
            new = out / f"{CHECKPOINT}.new"
            shutil.rmtree(new, ignore_errors=True)
            new.mkdir()
            self.model.save(str(new / "model.zip"))
            normalize = self.model.get_vec_normalize_env()
            if normalize is not None:
                normalize.save(str(new / "vecnormalize.pkl"))
            state = {
                "num_timesteps": int(self.num_timesteps),
                "validation": validation.state(),
                "rng": _rng_state(self.model.get_env()),
            }
            (new / "state.json").write_text(json.dumps(state) + "\n")
            swap_in(new, out / CHECKPOINT)

    return Checkpoint()


def make_report_callback(report, validation, checkpoint, out: Path):
    """After each validation pass (the callbacks run in order: validation, checkpoint, this), a checkpoint of
    that step unless one was just written, then `report(figures, out / "checkpoint")`."""
    from stable_baselines3.common.callbacks import BaseCallback

    class Report(BaseCallback):
        def __init__(self):
            super().__init__()
            self.reported = validation.validator.passes

        def _on_step(self) -> bool:
            self.send()
            return True

        def _on_training_end(self) -> None:
            self.send()

        def send(self) -> None:
            v = validation.validator
            if v.passes == self.reported:
                return
            self.reported = v.passes
            if checkpoint.last != self.num_timesteps:
                checkpoint.save()
            report({"timesteps": int(self.num_timesteps), **v.latest}, out / CHECKPOINT)

    return Report()


def make_vec_env(
    agent: str,
    n_envs: int,
    seed: int,
    env_kwargs: dict[str, Any],
    impl: str | None = None,
    vector: str | None = None,
    threads: int | None = None,
):
    """n_envs environments stepped in this process, by `vector` (a preset's), else $AUV_VECTOR, else the native
    batch where its extension is installed and covers the environment, else FMPy. "native": one native batch of
    n_envs instances (`native_vec.NativeVecEnv`, the same numbers bitwise, python/tests/test_native.py) over
    `threads` threads (else $AUV_VECTOR_THREADS, else 1); "fmpy": each environment with its own FMPy FMU instance,
    in a `LeanVecEnv`, or SB3's `DummyVecEnv` for the stock implementation (`impl` "sb3", whose default vector is
    FMPy: the reference stays stock throughout)."""
    from stable_baselines3.common.vec_env import DummyVecEnv

    from auv_fmu_gym.training.lean_ppo import LeanVecEnv, resolve_impl
    from auv_fmu_gym.training.native_vec import (
        NativeVecEnv,
        chosen_vector,
        native_available,
        resolve_vector,
        vector_threads,
    )

    chosen = chosen_vector(vector)
    stock = resolve_impl(impl) == "sb3"  # the reference: stock SB3 on FMPy unless told otherwise
    venv = None
    if resolve_vector(chosen, default="native" if native_available() and not stock else "fmpy") == "native":
        try:
            venv = NativeVecEnv(agent, n_envs, env_kwargs, vector_threads(threads))
        except ValueError:
            if chosen is not None:
                raise
            # The default only: an environment the batch has no twin of (a reward variant, rendering) steps on FMPy.
    if venv is None:
        cls = ENVS[agent]
        vec_env = DummyVecEnv if stock else LeanVecEnv
        venv = vec_env([lambda: cls(**env_kwargs) for _ in range(n_envs)])
    # SB3's venv.seed(seed) gives env i the seed seed + i, so runs with seeds 0 and 1 would share 9 of their 10
    # episode streams. Independent streams per run and env instead (the VecEnv's next reset consumes them).
    venv._seeds = env_seeds(seed, n_envs)
    return venv


def env_seeds(seed: int, n_envs: int) -> list[int]:
    """One independent seed per env of a run, from numpy's SeedSequence of the run's seed."""
    return [int(child.generate_state(1)[0]) for child in np.random.SeedSequence(seed).spawn(n_envs)]


def build_model(agent: str, preset: dict[str, Any], venv, seed: int):
    """The preset's PPO on `venv`, by the preset's `ppo_impl`, else $AUV_PPO_IMPL, else the fastest installed
    (`lean_ppo.resolve_impl`): "jax", `jax_ppo.JaxPPO` (LeanPPO with its update compiled by JAX); "lean",
    `lean_ppo.LeanPPO` (SB3's PPO with a lean rollout path); "sb3", SB3's `PPO`. All three save ordinary PPO zips."""
    import torch
    from stable_baselines3 import PPO

    from auv_fmu_gym.training.lean_ppo import LeanPPO, resolve_impl

    policy = preset["policy"]
    activation = {"tanh": torch.nn.Tanh, "relu": torch.nn.ReLU}[policy.get("activation", "tanh")]
    policy_kwargs = {
        "net_arch": {"pi": list(policy["pi"]), "vf": list(policy["vf"])},
        "activation_fn": activation,
        "log_std_init": float(policy.get("log_std_init", 0.0)),
    }
    ppo = dict(preset["ppo"])
    if linear_lr(preset):
        start = float(ppo["learning_rate"])
        ppo["learning_rate"] = lambda progress_remaining: start * progress_remaining
    impl = resolve_impl(preset.get("ppo_impl"))
    if impl == "jax":
        from auv_fmu_gym.training.jax_ppo import JaxPPO

        algorithm = JaxPPO
    else:
        algorithm = LeanPPO if impl == "lean" else PPO
    model = algorithm("MlpPolicy", venv, seed=seed, device="cpu", policy_kwargs=policy_kwargs, verbose=0, **ppo)
    model.set_logger(silent_logger())
    return model


def silent_logger():
    """An SB3 logger with no outputs. Without a logger of its own, `learn()` makes SB3's default one, which creates
    an empty folder $TMPDIR/SB3-<date> per call and never removes it; `train` replaces this one with its run
    folder's."""
    from stable_baselines3.common.logger import Logger

    return Logger(folder=None, output_formats=[])


def train(
    agent: str,
    preset: dict[str, Any],
    out: str | Path,
    fmu: str | None = None,
    seed: int = 0,
    timesteps: int | None = None,
    progress: bool = True,
    folder: str = "new",
    report=None,
) -> dict[str, Any]:
    """Train `agent` ("PathFollowing", "CrossTrack" or "VerticalTrack"); everything goes to folder `out`, which
    must be empty (`folder="new"`), is emptied first (`"overwrite"`) or holds the checkpoint to continue
    (`"resume"`: the model, optimizer, normalization, step count, validation state and random states; the
    episodes in flight start again, so a resumed run is not bitwise an uninterrupted one).
    `report(figures, checkpoint_folder)`, if given, is called after every validation pass with a checkpoint of
    the state at that pass written first (Tune's trials report through it)."""
    import stable_baselines3
    import torch
    from stable_baselines3.common.logger import configure
    from stable_baselines3.common.vec_env import VecMonitor, VecNormalize

    torch.set_num_threads(1)
    out = Path(out)
    state, done, total = start_run(agent, preset, out, folder, timesteps)
    resumed = state is not None
    if resumed:
        # SB3's CSV writers start their files anew: keep what the run logged before the checkpoint.
        for name in ("progress.csv", "monitor.csv"):
            if (out / name).is_file():
                (out / name).rename(out / f"{Path(name).stem}.before-{done}.csv")
    n_envs = int(preset["n_envs"])
    env_kwargs = dict(preset["env"], fmu=fmu)
    curriculum = None
    if "curriculum" in preset:
        curriculum = Curriculum(preset["curriculum"])
        if "level" in env_kwargs:
            raise ValueError(f"preset {preset['name']!r}: a curriculum sets the level; [env] must not")
        env_kwargs["level"] = curriculum.stage_at(done)[1]

    venv = VecMonitor(
        make_vec_env(
            agent,
            n_envs,
            seed,
            env_kwargs,
            impl=preset.get("ppo_impl"),
            vector=preset.get("vector"),
            threads=preset.get("vector_threads"),
        ),
        filename=str(out / "monitor.csv"),
        info_keywords=("is_success",),
    )
    history = int(preset["policy"].get("history", 1))
    if history > 1:  # the policy sees its recent past (export.policy.History), stacked under the normalization
        from auv_fmu_gym.training.history import VecHistory

        venv = VecHistory(venv, history)
    norm = preset["normalize"]
    if resumed and (out / CHECKPOINT / "vecnormalize.pkl").is_file():
        venv = VecNormalize.load(str(out / CHECKPOINT / "vecnormalize.pkl"), venv)
        venv.training = True
    elif norm.get("obs") or norm.get("reward"):
        venv = VecNormalize(
            venv,
            norm_obs=bool(norm.get("obs")),
            norm_reward=bool(norm.get("reward")),
            gamma=float(preset["ppo"]["gamma"]),
            clip_obs=10.0,
        )

    model = build_model(agent, preset, venv, seed)
    model.set_logger(configure(str(out), ["csv", "tensorboard"]))
    validation = make_validation_callback(agent, out, fmu, preset, done if resumed else None, curriculum)
    checkpoint = make_checkpoint_callback(
        out, int(preset.get("checkpoint_freq", preset["validation"]["freq"])), validation, start=done
    )
    if resumed:
        model.set_parameters(str(out / CHECKPOINT / "model.zip"), exact_match=True, device="cpu")
        model.num_timesteps = done
        validation.restore(state["validation"])
        _restore_rng(venv, state["rng"])

    from stable_baselines3.common.callbacks import CallbackList

    callbacks = [validation, checkpoint]
    if curriculum is not None:  # first: a pass at a stage's first step validates that stage's level
        callbacks.insert(0, make_curriculum_callback(curriculum, out, done))
    if report is not None:
        callbacks.append(make_report_callback(report, validation, checkpoint, out))
    started = time.perf_counter()
    model.learn(
        total_timesteps=total - done,
        callback=CallbackList(callbacks),
        progress_bar=progress,
        reset_num_timesteps=not resumed,
    )
    checkpoint.save()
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
        "config": recorded_path(preset["config"]),
        "config_version": preset["config_version"],
        "seed": seed,
        "timesteps": int(model.num_timesteps),
        "wall_seconds": round(wall, 1),
        "resumed_from": done if resumed else None,
        "fps": round((model.num_timesteps - done) / wall, 1),
        "validation_score": selection["best_score"],
        "validation": selection,
        "n_envs": n_envs,
        "ppo_impl": type(model).__name__,
        # which vector environment stepped the run (the numbers do not depend on it, the wall time does)
        "vector": type(venv.unwrapped).__name__,
        "vector_threads": getattr(venv.unwrapped, "threads", 1),
        "versions": {"stable_baselines3": stable_baselines3.__version__, "torch": torch.__version__},
        "provenance": provenance.collect(fmu),
        "preset_values": {k: preset[k] for k in ("ppo", "policy", "normalize", "env", "validation")},
        **({"curriculum": curriculum.summary()} if curriculum is not None else {}),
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
        hint = " (no validation pass kept a model: export --which final)" if which == "best" else ""
        raise FileNotFoundError(f"no {zip_path.name} in {folder}{hint}")
    model = PPO.load(str(zip_path), device="cpu")
    model.set_logger(silent_logger())  # a zip keeps no logger: learning on would make SB3's temporary folder
    stats = folder / f"{which}_vecnormalize.pkl"
    vec_normalize = None
    if stats.is_file():
        import pickle

        with open(stats, "rb") as f:
            vec_normalize = pickle.load(f)
        if not isinstance(vec_normalize, VecNormalize):
            raise ValueError(f"{stats} is not a VecNormalize")
    return model, vec_normalize

"""RLlib's checkpoints in a run folder (the best, the final, the resumable one) and the module of one as the policy
file the runtime, `eval` and the agent FMUs take."""

from __future__ import annotations

import json
import shutil
from pathlib import Path
from typing import Any

import numpy as np

from auv_fmu_gym.training.rllib.errors import require_ray
from auv_fmu_gym.training.run import swap_in

# The resumable state, CHECKPOINT/: RLlib's checkpoint in CHECKPOINT/algorithm, beside our state.json.
BEST, FINAL = "best_checkpoint", "final_checkpoint"


MODULE_PATH = ("learner_group", "learner", "rl_module", "default_policy")


FILTER_PATH = ("env_runner", "env_to_module_connector", "MeanStdFilter")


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


def copy_in(source: Path, final: Path) -> None:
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

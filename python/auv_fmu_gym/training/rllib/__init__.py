"""PPO on Ray RLlib (the new API stack) over the same Gymnasium environments and FMU as the SB3 side.

`train_rllib` writes the run folder `train` writes (progress.csv with the validation score, TensorBoard events,
monitor files, run.json, validation.csv, a checkpoint to resume, the best checkpoint by validation score), and
`load_checkpoint` + `export_module` turn an RLlib checkpoint into the policy file the runtime, `eval` and the
agent FMUs take. Each env runner builds its own FMU instances from the path in its env config (nothing FMI-related
is pickled). A preset maps to RLlib's PPO one to one where the libraries allow (`ppo_config`; what differs is in
the README's table and in `DIFFERENCES`).

The modules, each importing only those below it: `loop` (the training), `checkpoints` (the run folder's
checkpoints, the export) and `config` (the preset as a PPOConfig), `env_runners` (what each runner builds),
`errors` (one-line reasons). What the rest of the package and the tests use is re-exported here.
"""

from auv_fmu_gym.training.rllib.checkpoints import (
    export_module,
    is_rllib_run,
    load_checkpoint,
    load_filter,
    run_checkpoint,
)
from auv_fmu_gym.training.rllib.config import DIFFERENCES, ppo_config, runner_layout
from auv_fmu_gym.training.rllib.env_runners import ray_node, register
from auv_fmu_gym.training.rllib.errors import EnvRunnerErrors, require_ray
from auv_fmu_gym.training.rllib.loop import build_algo, init_ray, train_rllib
from auv_fmu_gym.training.run import CHECKPOINT

__all__ = [
    "CHECKPOINT",
    "DIFFERENCES",
    "EnvRunnerErrors",
    "build_algo",
    "export_module",
    "init_ray",
    "is_rllib_run",
    "load_checkpoint",
    "load_filter",
    "ppo_config",
    "ray_node",
    "register",
    "require_ray",
    "run_checkpoint",
    "runner_layout",
    "train_rllib",
]

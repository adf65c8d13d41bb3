"""Gymnasium environments over the auv_fmu FMI 2.0 co-simulation FMU, and PPO training of the paper's agents.

Importing the package registers `auv_fmu/PathFollowing-v0`, `auv_fmu/CrossTrack-v0` and `auv_fmu/VerticalTrack-v0`
with `max_episode_steps` equal to the environments' own `max_steps` default (`MAX_EPISODE_STEPS`), so that
the `TimeLimit` of `gym.make` and the environment truncate at the same step (see `envs` for which one applies).

The subpackages are layers, each importing only from those below it (docs/ARCHITECTURE.md; `make lint` checks it
with import-linter): `basics`, `fmu`, `suite` and `export`, `envs`, `training`, `evaluation` and `cosim`, and on top
the command line (`cli`) and the benchmarks (`bench`).
"""

from auv_fmu_gym.basics.registry import ENV_IDS, MAX_EPISODE_STEPS, NAMESPACE, register

register()

__all__ = ["ENV_IDS", "MAX_EPISODE_STEPS", "NAMESPACE"]

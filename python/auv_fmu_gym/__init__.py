"""Gymnasium environments over the auv_fmu FMI 2.0 co-simulation FMU, and PPO training of the paper's agents.

Importing the package registers `auv_fmu/PathFollowing-v0`, `auv_fmu/CrossTrack-v0` and `auv_fmu/VerticalTrack-v0`
with `max_episode_steps` equal to the environments' own `max_steps` default (`MAX_EPISODE_STEPS`), so that
the `TimeLimit` of `gym.make` and the environment truncate at the same step (see `envs` for which one applies).
"""

import gymnasium as gym

NAMESPACE = "auv_fmu"
ENV_IDS = {
    "PathFollowing": f"{NAMESPACE}/PathFollowing-v0",
    "CrossTrack": f"{NAMESPACE}/CrossTrack-v0",
    "VerticalTrack": f"{NAMESPACE}/VerticalTrack-v0",
}
MAX_EPISODE_STEPS = 10_000  # the registry's max_episode_steps and the environments' max_steps default

for _name, _id in ENV_IDS.items():
    if _id not in gym.registry:
        gym.register(id=_id, entry_point=f"auv_fmu_gym.envs:{_name}Env", max_episode_steps=MAX_EPISODE_STEPS)

__all__ = ["ENV_IDS", "MAX_EPISODE_STEPS", "NAMESPACE"]

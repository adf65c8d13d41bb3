"""Gymnasium environments over the auv_fmu FMI 2.0 co-simulation FMU, and PPO training of the paper's agents.

Importing the package registers `auv_fmu/PathFollowing-v0`, `auv_fmu/CrossTrack-v0` and `auv_fmu/VerticalTrack-v0`.
"""

import gymnasium as gym

NAMESPACE = "auv_fmu"
ENV_IDS = {
    "PathFollowing": f"{NAMESPACE}/PathFollowing-v0",
    "CrossTrack": f"{NAMESPACE}/CrossTrack-v0",
    "VerticalTrack": f"{NAMESPACE}/VerticalTrack-v0",
}

for _name, _id in ENV_IDS.items():
    if _id not in gym.registry:
        gym.register(id=_id, entry_point=f"auv_fmu_gym.envs:{_name}Env")

__all__ = ["ENV_IDS", "NAMESPACE"]

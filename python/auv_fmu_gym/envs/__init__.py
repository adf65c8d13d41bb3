"""The Gymnasium environments (`environments`), their rewards (`rewards`) and their optional picture (`render`).

The registered entry points (`auv_fmu_gym.envs:CrossTrackEnv`, ...) name the classes re-exported here.
"""

from auv_fmu_gym.envs.environments import (
    ENVS,
    AuvFmuEnv,
    CrossTrackEnv,
    PathFollowingEnv,
    VerticalTrackEnv,
    parse_waypoints,
)

__all__ = ["ENVS", "AuvFmuEnv", "CrossTrackEnv", "PathFollowingEnv", "VerticalTrackEnv", "parse_waypoints"]

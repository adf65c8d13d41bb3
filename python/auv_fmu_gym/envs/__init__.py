"""The Gymnasium environments (`environments`), their rewards (`rewards`), their optional picture (`render`) and the
per-episode draws of training under uncertainty (`randomize`).

The registered entry points (`auv_fmu_gym.envs:CrossTrackEnv`, ...) name the classes re-exported here.
"""

from auv_fmu_gym.envs.environments import (
    ENVS,
    AuvFmuEnv,
    CrossTrackEnv,
    PathColavEnv,
    PathFollowingEnv,
    ResidualElevatorEnv,
    ResidualRudderEnv,
    VerticalTrackEnv,
    parse_waypoints,
)

__all__ = [
    "ENVS",
    "AuvFmuEnv",
    "CrossTrackEnv",
    "PathColavEnv",
    "PathFollowingEnv",
    "ResidualElevatorEnv",
    "ResidualRudderEnv",
    "VerticalTrackEnv",
    "parse_waypoints",
]

"""The Gymnasium environments (one module each over `base`; `environments.ENVS` by name), their rewards (`rewards`),
their optional picture (`render`) and the per-episode draws of training under uncertainty (`randomize`).

The registered entry points (`auv_fmu_gym.envs:CrossTrackEnv`, ...) name the classes re-exported here.
"""

from auv_fmu_gym.envs.base import AuvFmuEnv
from auv_fmu_gym.envs.cross_track import CrossTrackEnv
from auv_fmu_gym.envs.environments import ENVS
from auv_fmu_gym.envs.episode import parse_waypoints
from auv_fmu_gym.envs.path_colav import PathColavEnv, PathColavTrackEnv, ResidualColavEnv
from auv_fmu_gym.envs.path_following import PathFollowingEnv
from auv_fmu_gym.envs.residual import ResidualElevatorEnv, ResidualRudderEnv
from auv_fmu_gym.envs.vertical_track import VerticalTrackEnv

__all__ = [
    "ENVS",
    "AuvFmuEnv",
    "CrossTrackEnv",
    "PathColavEnv",
    "PathColavTrackEnv",
    "PathFollowingEnv",
    "ResidualColavEnv",
    "ResidualElevatorEnv",
    "ResidualRudderEnv",
    "VerticalTrackEnv",
    "parse_waypoints",
]

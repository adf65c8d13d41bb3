"""The environments by agent name (`ENVS`), each from its own module over `envs.base`."""

from __future__ import annotations

from auv_fmu_gym.envs.base import AuvFmuEnv
from auv_fmu_gym.envs.cross_track import CrossTrackEnv
from auv_fmu_gym.envs.path_colav import PathColavEnv, PathColavTrackEnv, ResidualColavEnv
from auv_fmu_gym.envs.path_following import PathFollowingEnv
from auv_fmu_gym.envs.residual import ResidualElevatorEnv, ResidualRudderEnv
from auv_fmu_gym.envs.vertical_track import VerticalTrackEnv

ENVS: dict[str, type[AuvFmuEnv]] = {
    cls.agent: cls
    for cls in (
        PathFollowingEnv,
        CrossTrackEnv,
        VerticalTrackEnv,
        ResidualRudderEnv,
        ResidualElevatorEnv,
        PathColavEnv,
        ResidualColavEnv,
        PathColavTrackEnv,
    )
}

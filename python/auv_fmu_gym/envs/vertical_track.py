"""The PID-assisted vertical-track agent: the elevator from 16 observations; rudder by the FMU's PID, thrust by its
PI; the paper's quadratic reward and the metre variants."""

from __future__ import annotations

from typing import Any, ClassVar

from auv_fmu_gym.envs import rewards
from auv_fmu_gym.envs.one_fin import _OneFinEnv


class VerticalTrackEnv(_OneFinEnv, agent="VerticalTrack"):
    """PID-assisted vertical-track agent: elevator; rudder by the FMU's PID, thrust by its PI; quadratic reward."""

    reward_functions: ClassVar[dict[str, Any]] = {
        "paper": rewards.vertical_track,
        "metres": rewards.vertical_track_metres,
        "metres-gauss": rewards.vertical_track_metres_gauss,
        "metres-gaussian": rewards.vertical_track_gaussian_metres,
        "metres-gaussian-wide": rewards.vertical_track_gaussian_wide_metres,
    }

"""The PID-assisted cross-track agent: the rudder from 16 observations; elevator by the FMU's PID, thrust by its PI;
the paper's Gaussian reward."""

from __future__ import annotations

from typing import Any, ClassVar

from auv_fmu_gym.envs import rewards
from auv_fmu_gym.envs.one_fin import _OneFinEnv


class CrossTrackEnv(_OneFinEnv, agent="CrossTrack"):
    """PID-assisted cross-track agent: rudder; elevator by the FMU's PID, thrust by its PI; Gaussian reward."""

    reward_functions: ClassVar[dict[str, Any]] = {
        "paper": rewards.cross_track,
        "metres": rewards.cross_track_metres,
    }

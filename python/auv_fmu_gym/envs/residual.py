"""The residual agents: a correction on top of a fin's autopilot, the rudder's (`ResidualRudderEnv`) or the
elevator's (`ResidualElevatorEnv`); the two differ only in their row of the agents' table and their reward."""

from __future__ import annotations

from typing import Any, ClassVar

import numpy as np
from gymnasium import spaces

from auv_fmu_gym.envs.base import AuvFmuEnv
from auv_fmu_gym.envs.cross_track import CrossTrackEnv
from auv_fmu_gym.envs.vertical_track import VerticalTrackEnv


class _ResidualEnv(AuvFmuEnv):
    """A correction on top of a fin's autopilot: the action (in [-1, 1], x `residual_scale` rad) is written to the
    residual input, every autopilot stays on (with the gains of `gains`, if given), and the observation carries the
    autopilot's own command. The reward is the one-fin agent's of that fin, with the residual as its command term
    (so that the cost of acting is the cost of departing from the PID)."""

    one_fin = True

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.action_space = spaces.Box(-1.0, 1.0, (1,), np.float32)

    def _apply(self, action) -> float:
        return self._apply_one(action)


class ResidualRudderEnv(_ResidualEnv, agent="ResidualRudder"):
    """A residual on the rudder's PID (delta_r_residual); the cross-track agent's observation and reward."""

    reward_functions: ClassVar[dict[str, Any]] = CrossTrackEnv.reward_functions


class ResidualElevatorEnv(_ResidualEnv, agent="ResidualElevator"):
    """A residual on the elevator's PID (delta_s_residual); the vertical-track agent's observation and reward."""

    reward_functions: ClassVar[dict[str, Any]] = VerticalTrackEnv.reward_functions

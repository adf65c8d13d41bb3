"""The end-to-end agent: thrust, rudder and elevator from 11 observations; the paper's Eq. (PF_reward)."""

from __future__ import annotations

import math
from typing import Any, ClassVar

import numpy as np
from gymnasium import spaces

from auv_fmu_gym.envs import rewards
from auv_fmu_gym.envs.base import AuvFmuEnv


class PathFollowingEnv(AuvFmuEnv, agent="PathFollowing"):
    """End-to-end: the agent drives thrust, rudder and elevator; 11 observations; the paper's Eq. (PF_reward)."""

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        # Every action in [-1, 1], the thrust mapped to n = (a + 1) / 2: a [0, 1] box would clip about half of the
        # early Gaussian samples (mean near 0) to zero thrust, and SB3's checker warns about asymmetric boxes.
        self.action_space = spaces.Box(-1.0, 1.0, (3,), np.float32)

    def _apply(self, action) -> float:
        try:  # the fast path: a float array of shape (3,) (anything else goes through _action's checks)
            n, rudder, elevator = action.tolist()
        except (AttributeError, TypeError, ValueError):
            n = None
        if type(n) is not float or type(rudder) is not float or type(elevator) is not float:
            n, rudder, elevator = self._action(action, (3,))
        if not (-1.0 <= n <= 1.0 and -1.0 <= rudder <= 1.0 and -1.0 <= elevator <= 1.0):
            if not (math.isfinite(n) and math.isfinite(rudder) and math.isfinite(elevator)):
                self._refuse_action(action)
            n = -1.0 if n < -1.0 else 1.0 if n > 1.0 else n
            rudder = -1.0 if rudder < -1.0 else 1.0 if rudder > 1.0 else rudder
            elevator = -1.0 if elevator < -1.0 else 1.0 if elevator > 1.0 else elevator
        u = self._u
        (s0, o0), (s1, o1), (s2, o2) = self._affine
        u[0] = n * s0 + o0
        u[1] = rudder * s1 + o1
        u[2] = elevator * s2 + o2
        return 0.0

    reward_functions: ClassVar[dict[str, Any]] = {
        "paper": lambda values, applied: rewards.end_to_end(values),
        "metres": lambda values, applied: rewards.end_to_end_metres(values),
    }

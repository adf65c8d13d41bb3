"""The PID-assisted agents' common part: one fin driven by the agent, the FMU's autopilots on the rest, and the
co-training partner that may fly the other fin instead of its PID."""

from __future__ import annotations

from typing import ClassVar

import numpy as np
from gymnasium import spaces

from auv_fmu_gym.basics.agents import SWITCHES
from auv_fmu_gym.envs.base import AuvFmuEnv


class _OneFinEnv(AuvFmuEnv):
    """An agent that drives one fin (normalized command in [-1, 1], x 30 deg); the FMU's autopilots the rest.

    `partner` (an `AuvFmuEnv` argument): an exported policy file (`auv-fmu-export`, the other PID-assisted
    agent) that flies the other fin instead of the FMU's PID, as the pair flies in `auv-policy-run` (co-training):
    at every step its input is computed in numpy (`export.policy.NumpyPolicy`) from its observation before the step, the
    same instant as the agent's own, and written with the agent's action. The reward is the agent's own.
    """

    one_fin = True
    # The other fin: (its input, its autopilot switch), what a partner policy must drive.
    other_fin: ClassVar[tuple[str, str]] = ("", "")

    def __init_subclass__(cls, **kwargs):
        super().__init_subclass__(**kwargs)
        (other,) = (fin for fin in ("delta_r", "delta_s") if fin not in cls.action_inputs)
        cls.other_fin = (other, SWITCHES[other])

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.action_space = spaces.Box(-1.0, 1.0, (1,), np.float32)
        if self.partner is not None:  # where the partner's observation sits in the output buffer
            self._partner_obs = np.array([self.output_names.index(v) for v in self.partner.observation_variables])
            self._partner_out = self.fmu.outputs

    def _take_partner(self, partner: str, extra_outputs: tuple[str, ...]) -> tuple[str, ...]:
        from auv_fmu_gym.export.policy import NumpyPolicy

        policy = NumpyPolicy.load(partner)
        if policy.history > 1:
            raise ValueError(f"partner {partner}: a policy with a history cannot fly as a co-training partner yet")
        fin, switch = self.other_fin
        if policy.action_variables != [fin]:
            raise ValueError(
                f"partner {partner}: drives {policy.action_variables}, but {type(self).__name__}'s other fin is {fin!r}"
            )
        self.partner = policy
        self.action_inputs = (*self.action_inputs, fin)
        self.autopilots = {**self.autopilots, switch: False}
        return tuple(extra_outputs) + tuple(v for v in policy.observation_variables if v not in extra_outputs)

    def _fly_partner(self) -> None:
        """Write the partner's fin input, from its observation now (before the step): `NumpyPolicy.inputs` with
        fewer numpy calls (the test checks that they agree)."""
        p = self.partner
        x = self._partner_out[self._partner_obs]
        if p.laws is not None:  # a control law as a partner: its formula (NumpyPolicy.network evaluates it)
            self._u[1] = float(p.inputs(x)[0])
            return
        if p.norm is not None:
            mean, std, clip = p.norm
            x = np.minimum(np.maximum((x - mean) / std, -clip), clip)
        for weights, bias, act in p.layers:
            x = act(weights @ x + bias)
        a = min(max(float(x[0]), float(p.low[0])), float(p.high[0]))
        self._u[1] = a * float(p.scale[0]) + float(p.offset[0])

    def _apply(self, action) -> float:
        c = self._apply_one(action)
        if self.partner is not None:
            self._fly_partner()
        return c

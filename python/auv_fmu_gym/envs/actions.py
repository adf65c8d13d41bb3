"""An environment's actions: the checks every `_apply` shares (shape, NaN and infinities refused, the rest clipped
to [-1, 1]) and the mapping of each action to its FMU input, input = a x scale + offset, read from the agents'
table (`basics.agents.AGENTS`, the same numbers the policy file carries)."""

from __future__ import annotations

import math

import numpy as np

from auv_fmu_gym.basics.agents import AGENTS, action_scales


class Actions:
    """A mixin of `AuvFmuEnv`: `_u` is the FMU instance's input buffer, in the order of the agent's actions."""

    agent: str
    _u: object

    def _map_actions(self, residual_scale: float | None) -> None:
        """The scale and offset of each action (a residual agent's scale: `residual_scale` when given)."""
        if not self.agent:
            self.action_scales, self.action_offsets, self.action_scale = (), (), None
            return
        self.action_scales = tuple(action_scales(self.agent, residual_scale))
        self.action_offsets = tuple(float(a[2]) for a in AGENTS[self.agent]["actions"])
        # the first action's scale: what the native batch takes of a one-fin agent
        self.action_scale = self.action_scales[0]
        # A zero offset as -0.0: x + -0.0 is x for every x (x + 0.0 would turn -0.0 into +0.0), so that an input
        # is the product a x scale bit for bit when there is no offset.
        pairs = zip(self.action_scales, self.action_offsets, strict=True)
        self._affine = tuple((s, o if o else -0.0) for s, o in pairs)

    def _apply_one(self, action) -> float:
        """A one-entry action checked and written to the first input; returns it clipped (the one-fin agents')."""
        c = self._one_command(action)
        scale, offset = self._affine[0]
        self._u[0] = c * scale + offset
        return c

    def _action(self, action, shape: tuple[int, ...]) -> list[float]:
        """The slow path of `_apply`: any array-like of the action space's shape, as floats."""
        try:
            array = np.asarray(action, dtype=np.float64)
        except (TypeError, ValueError) as err:
            raise ValueError(f"{type(self).__name__}: action {action!r} is not an array of numbers: {err}") from None
        if array.shape != shape:
            raise ValueError(
                f"{type(self).__name__}: action of shape {array.shape} refused: the action space is {shape}"
            )
        return array.tolist()

    def _one_command(self, action) -> float:
        """A one-entry action as a float clipped to [-1, 1] (the one-fin and residual agents' `_apply`)."""
        try:  # the fast path: a float array of shape (1,) (anything else goes through _action's checks)
            (c,) = action.tolist()
        except (AttributeError, TypeError, ValueError):
            c = None
        if type(c) is not float:
            c = self._action(action, (1,))[0]
        if not -1.0 <= c <= 1.0:
            if not math.isfinite(c):
                self._refuse_action(action)
            c = -1.0 if c < -1.0 else 1.0
        return c

    def _refuse_action(self, action):
        raise ValueError(
            f"{type(self).__name__}: action {np.asarray(action).tolist()} refused: every entry must be a finite "
            "number (NaN and infinities are not clipped and never reach the FMU)"
        )

"""The rule with a memory in Python, the evaluation backend's twin of policy-runtime/src/detour.rs (which documents
it): the FMU rule's blocking of the sonar's rays, a remembered detour direction, hysteresis on its end and a turn
away when nothing is free. Written operation for operation as the Rust, so that the two backends fly the same rows
(test_avoidance_search)."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from auv_fmu_gym.evaluation.field import PERIOD, RAYS, READINGS, SONAR, ray_angle, ssa

TIE = 1e-9  # rad: free rays this close in angle count as equal


def _separation(a1: float, e1: float, a2: float, e2: float) -> float:
    c = math.sin(e1) * math.sin(e2) + math.cos(e1) * math.cos(e2) * math.cos(a1 - a2)
    return math.acos(min(max(c, -1.0), 1.0))


class Detour:
    """One flight's rule: `targets(k, readings, pose)` before the step from communication point k."""

    def __init__(self, parameters: dict[str, Any], sonar: dict[str, float]):
        self.distance = parameters["detour.distance"]
        self.margin = parameters["detour.margin"]
        self.gain = parameters["detour.gain"]
        self.hold = int(parameters["detour.hold"])
        self.range, self.span_h, self.span_v = (float(sonar[n]) for n in SONAR)
        self.period = max(int(sonar[PERIOD]), 1)
        self.pose = (0.0, 0.0)
        self.blocked = np.zeros(READINGS, bool)
        self.detour: tuple[float, float] | None = None
        self.free_run = 0

    def _block(self, readings: np.ndarray) -> None:
        threshold = 1.0 - self.distance / self.range
        reach_h = math.floor(self.margin * (RAYS - 1) / self.span_h + 1e-9)
        reach_v = math.floor(self.margin * (RAYS - 1) / self.span_v + 1e-9)
        grid = np.zeros((RAYS, RAYS), bool)  # rows j from the lowest ray up, columns i from port
        for k in np.flatnonzero(readings > threshold).tolist():
            j, i = divmod(k, RAYS)
            grid[max(j - reach_v, 0) : j + reach_v + 1, max(i - reach_h, 0) : i + reach_h + 1] = True
        self.blocked = grid.reshape(READINGS)

    def _angles(self, k: int) -> tuple[float, float]:
        return ray_angle(k % RAYS, self.span_h), ray_angle(k // RAYS, self.span_v)

    def _nearest_free(self, h: float, v: float) -> int | None:
        free = [(k, _separation(*self._angles(k), h, v)) for k in np.flatnonzero(~self.blocked).tolist()]
        if not free:
            return None
        least = min(d for _, d in free)
        near = [k for k, d in free if d <= least + TIE]
        flattest = min(abs(self._angles(k)[1] - v) for k in near)
        best = None
        for k in near:  # the most starboard; of equals the last, as Rust's max_by takes it
            if abs(self._angles(k)[1] - v) <= flattest + TIE and (
                best is None or self._angles(k)[0] >= self._angles(best)[0]
            ):
                best = k
        return best

    def _nearest_ray(self, h: float, v: float) -> int:
        def nearest(x: float, span: float) -> int:
            scaled = (x + 0.5 * span) * (RAYS - 1) / span
            whole = math.floor(abs(scaled))
            k = math.copysign(whole + (abs(scaled) - whole >= 0.5), scaled)  # Rust's round: half away from zero
            return int(min(max(k, 0.0), RAYS - 1.0))

        return RAYS * nearest(v, self.span_v) + nearest(h, self.span_h)

    def targets(self, k: int, readings, pose) -> tuple[float, float]:
        psi, theta, chi_los, upsilon_los = (float(x) for x in pose)
        updated = k % self.period == 0
        if updated:
            self.pose = (psi, theta)
            self._block(np.asarray(readings, dtype=float))
        psi_p, theta_p = self.pose
        free_ahead = not self.blocked[self._nearest_ray(ssa(chi_los - psi_p), upsilon_los - theta_p)]
        if updated:
            self.free_run = self.free_run + 1 if free_ahead else 0
        if free_ahead and (self.detour is None or self.free_run > self.hold):
            self.detour = None
            return chi_los, upsilon_los
        chi_ref, upsilon_ref = self.detour if self.detour is not None else (chi_los, upsilon_los)
        r = self._nearest_free(ssa(chi_ref - psi_p), upsilon_ref - theta_p)
        if r is not None:
            h, v = self._angles(r)
            direction = (psi_p + h, theta_p + v)
        else:  # nothing free: turn away to the detour's side, starboard without one
            side = -1.0 if self.detour is not None and ssa(self.detour[0] - psi_p) < 0.0 else 1.0
            direction = (psi_p + side * (math.pi / 2), theta_p)
        self.detour = direction
        return chi_los + self.gain * ssa(direction[0] - chi_los), upsilon_los + self.gain * (direction[1] - upsilon_los)

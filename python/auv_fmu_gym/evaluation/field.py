"""The potential-field avoidance in Python, the evaluation backend's twin of policy-runtime/src/field.rs (which
documents it): a repulsion from every sonar ray nearer than the influence distance, a circulation along the
obstacle with a memory of its way, and the targets the course and elevation of the sum. Written operation for
operation as the Rust, so that the two backends fly the same rows (test_suite_eval)."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

RAYS = 15
READINGS = RAYS * RAYS
POSE = ["psi", "theta", "chi_los", "upsilon_los"]
INPUTS = ["chi_d_cmd", "upsilon_d_cmd"]
SONAR = ["sonar.range", "sonar.span_horizontal", "sonar.span_vertical"]
PERIOD = "sonar.period"


def readings() -> list[str]:
    return [f"sonar.closeness[{k}]" for k in range(1, READINGS + 1)]


def ssa(a: float) -> float:
    return (a + math.pi) % (2.0 * math.pi) - math.pi  # Python's float % is Rust's rem_euclid for a positive divisor


def ray_angle(k: int, span: float) -> float:
    return -0.5 * span + span * k / (RAYS - 1)


def _direction(chi: float, upsilon: float) -> list[float]:
    return [math.cos(chi) * math.cos(upsilon), math.sin(chi) * math.cos(upsilon), -math.sin(upsilon)]


def _dot(a, b) -> float:
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


class Field:
    """One flight's field: `targets(k, readings, pose)` before the step from communication point k."""

    def __init__(self, parameters: dict[str, Any], sonar: dict[str, float]):
        self.distance = parameters["field.distance"]
        self.repulsion = parameters["field.repulsion"]
        self.circulation = parameters["field.circulation"]
        self.memory = parameters["field.memory"]
        self.range, self.span_h, self.span_v = (float(sonar[n]) for n in SONAR)
        self.period = max(int(sonar[PERIOD]), 1)
        self.pose = (0.0, 0.0)
        self.along: list[float] | None = None

    def targets(self, k: int, closeness, pose) -> tuple[float, float]:
        psi, theta, chi_los, upsilon_los = (float(v) for v in pose)
        if k % self.period == 0:
            self.pose = (psi, theta)
        r = [0.0, 0.0, 0.0]
        closeness = np.asarray(closeness, dtype=float)
        # the rays that repel, in the Rust's order; numpy's elementwise products round as the scalar ones do
        near = np.flatnonzero((closeness > 0.0) & (self.range * (1.0 - closeness) < self.distance))
        for index in near.tolist():
            d = self.range * (1.0 - float(closeness[index]))
            i, j = index % RAYS, index // RAYS
            b = _direction(self.pose[0] + ray_angle(i, self.span_h), self.pose[1] + ray_angle(j, self.span_v))
            w = (self.distance - d) / self.distance
            w = w * w
            for x in range(3):
                r[x] += w * b[x]
        if near.size == 0:
            self.along = None
            return chi_los, upsilon_los
        r = [v / RAYS for v in r]
        a = _direction(chi_los, upsilon_los)
        n = math.sqrt(_dot(r, r))
        r_hat = [r[0] / n, r[1] / n, r[2] / n]
        ar = _dot(a, r_hat)
        t = [a[0] - ar * r_hat[0], a[1] - ar * r_hat[1], a[2] - ar * r_hat[2]]
        if self.along is not None:
            t = [(1.0 - self.memory) * t[x] + self.memory * self.along[x] for x in range(3)]
        m = math.sqrt(_dot(t, t))
        if m < 1e-9:  # head-on with nothing remembered: starboard of the path's direction
            t, m = [-math.sin(chi_los), math.cos(chi_los), 0.0], 1.0
        t_hat = [t[0] / m, t[1] / m, t[2] / m]
        self.along = t_hat
        f = [a[x] - self.repulsion * r[x] + self.circulation * n * t_hat[x] for x in range(3)]
        chi = math.atan2(f[1], f[0])
        upsilon = math.atan2(-f[2], math.sqrt(f[0] * f[0] + f[1] * f[1]))
        return chi_los + ssa(chi - chi_los), upsilon

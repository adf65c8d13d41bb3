"""A reference sonar in numpy, independent of the FMU's Rust: the exact ray-sphere intersection of the 15 x 15
fan (MODEL.md section 11's angles and frame) and the authors' march of each ray in fixed steps. The tests hold the
FMU's readings to the exact one and compare it with the march; `make bench` times the 1 m march beside the FMU's
sonar."""

from __future__ import annotations

import math

import numpy as np

RAYS, RANGE, SPAN = 15, 25.0, math.radians(140.0)


def directions(psi: float, theta: float) -> np.ndarray:
    """The 225 unit rays in the FMU's order (row j from the lowest up, column i from port): shape (225, 3)."""
    angles = -0.5 * SPAN + SPAN * np.arange(RAYS) / (RAYS - 1)
    b, a = np.meshgrid(theta + angles, psi + angles, indexing="ij")  # b: rows (elevation), a: columns (azimuth)
    return np.stack([np.cos(a) * np.cos(b), np.sin(a) * np.cos(b), -np.sin(b)], axis=-1).reshape(-1, 3)


def exact(p: np.ndarray, psi: float, theta: float, spheres: np.ndarray) -> np.ndarray:
    """Closeness 1 - d/25 to the first sphere along each ray (1 inside one, 0 for none within range)."""
    d = directions(psi, theta)
    best = np.full(len(d), np.inf)
    for x, y, z, r in spheres:
        m = p - np.array([x, y, z])
        c = m @ m - r * r
        if c <= 0:
            best[:] = 0.0
            continue
        b = d @ m
        disc = b * b - c
        hit = (disc >= 0) & (b < 0)
        t = np.where(hit, -b - np.sqrt(np.maximum(disc, 0)), np.inf)
        best = np.minimum(best, t)
    return np.where(best <= RANGE, 1 - best / RANGE, 0.0)


def march(p: np.ndarray, psi: float, theta: float, spheres: np.ndarray, step: float) -> np.ndarray:
    """The authors' sonar: each ray marched from the vehicle in steps of `step` m to the range, the first point
    inside a sphere giving 1 - distance/25."""
    d = directions(psi, theta)
    out = np.zeros(len(d))
    left = np.ones(len(d), bool)
    for k in range(round(RANGE / step) + 1):
        s = k * step
        q = p + s * d
        inside = np.zeros(len(d), bool)
        for x, y, z, r in spheres:
            inside |= np.sum((q - np.array([x, y, z])) ** 2, axis=1) <= r * r
        new = inside & left
        out[new] = 1 - s / RANGE
        left &= ~inside
    return out

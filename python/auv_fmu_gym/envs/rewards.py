"""The paper's reward functions (MODEL.md section 8), on the FMU's normalized observations and the clamped action,
and one variant of each with its track errors in metres.

Each function takes the observation vector in the paper's order (as `obs_e2e`, `obs_ct` or `obs_vt` give it) and
the clamped, normalized action, and returns the reward as a Python float.

Variants (`VARIANTS`, the environments' `reward` argument):
- `paper`: the paper's, every term on the normalized observation (e/25 m, h/25 m).
- `metres`: the same terms and weights with the track error in metres (the observation's e or h times 25 m).
  With the paper's normalization a 10% fin deflection costs about as much as 1 m of track error, so an agent
  trades sub-metre tracking for fin economy; in metres 1 m of error costs 25x (Gaussian, near the path) to 625x
  (quadratic) what it did. Everything else (course and elevation errors, fin terms, widths) is the paper's.
- `metres-smooth`: `metres` plus `FIN_RATE_WEIGHT (a_k - a_(k-1))^2` on the agent's fin command (the PID-assisted
  agents only): in metres the fin term is relatively so cheap that vertical-track agents learned to chatter
  (elevator RMS 0.43 of full scale against the PID's 0.08) around a steady offset.
- `metres-gauss` (vertical-track agent only): `metres` plus the cross-track agent's Gaussian shape on h in metres,
  `VT_GAUSS_WEIGHT (1 - exp(-5 h^2))`. The quadratic term alone is flat near the path (0.3 m of h costs 0.0045 a
  step, a 5 m start 1.25), so the start transients dominate the returns and the agents settle for 0.3-0.5 m of RMS
  h; the Gaussian term, the shape with which the cross-track agents out-track the PID, is steepest at 0.3 m (it
  costs 0.018 there) and saturates beyond 1.5 m, where the quadratic term keeps pulling. `metres-gauss-smooth`
  adds the fin-rate cost of `metres-smooth`.
- `metres-gaussian` (vertical-track agent only): the cross-track agent's reward on the vertical plane, every term
  Gaussian (elevation error, h in metres, elevator; the cross-track weights and width). Near the path it is the
  quadratic reward times about 5 (1 - exp(-5 x^2) ~ 5 x^2, the same ratios between the terms), but it is bounded
  (-0.08 a step at most), so a 5 m start no longer outweighs sub-metre tracking in the returns. The cross-track
  agents, trained on it, fly their rudder smoothly (0.0026 rad a step) and out-track the PID; the quadratic
  vertical-track agents fly a limit cycle.
- `metres-gaussian-wide` (vertical-track agent only): `metres-gaussian` plus a wide Gaussian on h in metres,
  `VT_WIDE_WEIGHT (1 - exp(-VT_WIDE_WIDTH h^2))`: the narrow term has saturated at 1 m (1 m and 2 m of h cost the
  same), so the `metres-gaussian` agents, better than the PID between waypoints, still let the transients after
  a waypoint reach 1-2 m; the wide term prices 1-3 m (at 1 m it costs 0.020, at 2 m 0.043) and stays bounded.

- `track` (the collision-avoidance agents only, issue 44): the authors' reward (`path_colav`) plus a wide Gaussian on
  the distance from the path, `COLAV_TRACK_WEIGHT (1 - exp(-COLAV_TRACK_WIDTH (e^2 + h^2)))` with e and h in metres:
  the authors' reward prices the angles to the line of sight only, so their agents leave the path by 3-13 m RMS
  between obstacles. The width (sigma 5 m) prices the detours of 1-10 m an avoidance makes; at 5 m off the path it
  costs 0.032 a step, as much as flying 45 degrees off the line of sight does in the path term.
- `track-heavy` (the collision-avoidance agents only, issue 44): `track` with 10 times the weight (-0.5): the
  `track` agents kept 2-3 m of depth error even with nothing in sight, their track term outweighed by the authors'
  terms; here 2 m off the path costs 0.074 a step and 5 m 0.32, as much as flying 63 and 131 degrees off the line
  of sight in the path term, and the farthest detour 0.5, about the path term's whole range (0.6).

Collision avoidance (`path_colav`, the PathColav agent, MODEL.md section 11): the authors' reward on the raw
15 x 15 sonar readings, the course and elevation errors of `obs_colav`, the true roll and roll rate, and both fin
commands. Its sum over the readings runs in one fixed order, row by row from the lowest ray up and, in each row,
from port to starboard (the order of `sonar.closeness[1..225]`), one addition after the other, so that a native
twin can reproduce it bitwise.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

# End-to-end: r = sum(alpha_i |obs_i|) over phi, theta, psi, p, q, r, u~, chi~, upsilon~, e, h.
E2E_ALPHA = (-5e-3, 0.0, 0.0, -5e-3, -5e-4, -5e-4, -5e-3, -2.5e-3, -2.5e-3, -5e-3, -5e-3)

# Indices (0-based) into the 16 PID-assisted observations.
CT_CHI_ERR, CT_UPSILON_ERR, CT_E, CT_H = 10, 11, 12, 13

# Cross-track (Gaussian) and vertical-track (quadratic) weights: course/elevation error, track error, fin.
CT_WEIGHTS = (-0.02, -0.05, -0.01)
VT_WEIGHTS = (-0.02, -0.05, -0.01)
GAUSSIAN_WIDTH = 5.0
TRACK_SCALE = 25.0  # m: the observations carry e/25 m and h/25 m (MODEL.md section 8)
VARIANTS = (
    "paper",
    "metres",
    "metres-smooth",
    "metres-gauss",
    "metres-gauss-smooth",
    "metres-gaussian",
    "metres-gaussian-wide",
    "track",
    "track-heavy",
)
# metres-smooth: the fin's change from one 0.1 s step to the next, (a_k - a_(k-1))^2 in normalized units, costs this
# much: a chattering fin (+-0.4 every step) pays about 0.03 a step, a smooth one nothing to speak of.
FIN_RATE_WEIGHT = -0.05
# metres-gauss: the weight of the Gaussian vertical-track term (the cross-track agent's track weight).
VT_GAUSS_WEIGHT = -0.05
# metres-gaussian-wide: the wide Gaussian term on h, weight and width (1/m^2: 1 - exp(-0.5 h^2), sigma 1 m).
VT_WIDE_WEIGHT = -0.05
VT_WIDE_WIDTH = 0.5


def end_to_end(obs: Sequence[float]) -> float:
    """Reward of the end-to-end agent for the observation after the step."""
    a = E2E_ALPHA
    return (
        a[0] * abs(obs[0])
        + a[3] * abs(obs[3])
        + a[4] * abs(obs[4])
        + a[5] * abs(obs[5])
        + a[6] * abs(obs[6])
        + a[7] * abs(obs[7])
        + a[8] * abs(obs[8])
        + a[9] * abs(obs[9])
        + a[10] * abs(obs[10])
    )


def end_to_end_metres(obs: Sequence[float]) -> float:
    """`end_to_end` with e and h in metres."""
    a = E2E_ALPHA
    return end_to_end(obs) + (TRACK_SCALE - 1.0) * (a[9] * abs(obs[9]) + a[10] * abs(obs[10]))


def _gaussian(angle_error: float, track_error: float, fin: float) -> float:
    """The cross-track agent's Gaussian reward terms (weights `CT_WEIGHTS`, width `GAUSSIAN_WIDTH`), for any plane."""
    k = GAUSSIAN_WIDTH
    w1, w2, w3 = CT_WEIGHTS
    return (
        w1 * (1.0 - math.exp(-k * angle_error * angle_error))
        + w2 * (1.0 - math.exp(-k * track_error * track_error))
        + w3 * (1.0 - math.exp(-k * fin * fin))
    )


def cross_track(obs: Sequence[float], rudder: float, e_scale: float = 1.0) -> float:
    """Gaussian reward of the cross-track agent: course error, cross-track error, rudder command (all normalized;
    the cross-track error times `e_scale`)."""
    return _gaussian(obs[CT_CHI_ERR], obs[CT_E] * e_scale, rudder)


def vertical_track(obs: Sequence[float], elevator: float, h_scale: float = 1.0) -> float:
    """Quadratic reward of the vertical-track agent: elevation error, vertical-track error, elevator command (all
    normalized; the vertical-track error times `h_scale`)."""
    w1, w2, w3 = VT_WEIGHTS
    ups, h = obs[CT_UPSILON_ERR], obs[CT_H] * h_scale
    return w1 * ups * ups + w2 * h * h + w3 * elevator * elevator


def cross_track_metres(obs: Sequence[float], rudder: float) -> float:
    """`cross_track` with e in metres."""
    return cross_track(obs, rudder, TRACK_SCALE)


def vertical_track_metres(obs: Sequence[float], elevator: float) -> float:
    """`vertical_track` with h in metres."""
    return vertical_track(obs, elevator, TRACK_SCALE)


def vertical_track_metres_gauss(obs: Sequence[float], elevator: float) -> float:
    """`vertical_track_metres` plus `VT_GAUSS_WEIGHT (1 - exp(-5 h^2))`, h in metres."""
    h = obs[CT_H] * TRACK_SCALE
    return vertical_track(obs, elevator, TRACK_SCALE) + VT_GAUSS_WEIGHT * (1.0 - math.exp(-GAUSSIAN_WIDTH * h * h))


def vertical_track_gaussian_metres(obs: Sequence[float], elevator: float) -> float:
    """`cross_track`'s Gaussian reward on the vertical plane: elevation error, h in metres, elevator command."""
    return _gaussian(obs[CT_UPSILON_ERR], obs[CT_H] * TRACK_SCALE, elevator)


def vertical_track_gaussian_wide_metres(obs: Sequence[float], elevator: float) -> float:
    """`vertical_track_gaussian_metres` plus `VT_WIDE_WEIGHT (1 - exp(-VT_WIDE_WIDTH h^2))`, h in metres."""
    h = obs[CT_H] * TRACK_SCALE
    return vertical_track_gaussian_metres(obs, elevator) + VT_WIDE_WEIGHT * (1.0 - math.exp(-VT_WIDE_WIDTH * h * h))


# Collision avoidance (MODEL.md section 11)
COLAV_PATH_WEIGHT, COLAV_AVOID_WEIGHT = 0.6, 0.4
COLAV_FIN_WEIGHT = 0.1  # per fin: 0.1 delta_r^2 + 0.1 delta_s^2 (normalized commands)
COLAV_SCALE = 12.5  # m: gamma_c, half the sonar's range
COLAV_EPSILON = 0.05  # the floor of 1 - c (and the weights' offset)
SONAR_SIDE = 15  # rays per row and per column
COLAV_CHI_ERR, COLAV_UPSILON_ERR = 12, 13  # 0-based indices into obs_colav (chi~/pi, upsilon~/pi)


def _ray_weights() -> np.ndarray:
    """w_ij = (1 - |h_i|/70)(1 - |v_j|/70) + 0.05 over the 15 x 15 rays in the readings' order (row j, then column
    i), with the angles evenly spaced over [-70, 70] degrees: 1 - |angle|/70 = 1 - |k - 7| / 7."""
    half = (SONAR_SIDE - 1) // 2
    factor = [1.0 - abs(k - half) / half for k in range(SONAR_SIDE)]
    return np.array([factor[i] * factor[j] + COLAV_EPSILON for j in range(SONAR_SIDE) for i in range(SONAR_SIDE)])


RAY_WEIGHTS = _ray_weights()
RAY_WEIGHT_SUM = float(np.cumsum(RAY_WEIGHTS)[-1])  # summed in the readings' order, as the penalty is


def colav_closeness(closeness: np.ndarray) -> float:
    """r_colav: -sum_ij (w_ij / (12.5 max(1 - c_ij, 0.05)^2))^2 / sum_ij w_ij over the 225 raw readings (in the order
    of `sonar.closeness[1..225]`; the sum is sequential, numpy's cumsum, not its pairwise sum)."""
    m = np.maximum(1.0 - closeness, COLAV_EPSILON)
    q = RAY_WEIGHTS / (COLAV_SCALE * (m * m))
    return -float(np.cumsum(q * q)[-1]) / RAY_WEIGHT_SUM


# track: the weight and width (1/m^2: sigma 5 m) of the Gaussian on the distance from the path
COLAV_TRACK_WEIGHT = -0.05
COLAV_TRACK_WIDTH = 0.04
# The colav variants with a track term: variant -> (weight, width); track-heavy weighs it 10 times (issue 44).
COLAV_TRACK = {"track": (COLAV_TRACK_WEIGHT, COLAV_TRACK_WIDTH), "track-heavy": (-0.5, COLAV_TRACK_WIDTH)}


def path_colav_track(
    chi_err: float,
    upsilon_err: float,
    phi: float,
    p: float,
    closeness: np.ndarray,
    rudder: float,
    elevator: float,
    e: float,
    h: float,
    weight: float = COLAV_TRACK_WEIGHT,
    width: float = COLAV_TRACK_WIDTH,
) -> float:
    """`path_colav` plus weight (1 - exp(-width (e^2 + h^2))), e and h the track errors (m): `track`'s by default,
    `COLAV_TRACK[variant]` for the others."""
    d2 = e * e + h * h
    return path_colav(chi_err, upsilon_err, phi, p, closeness, rudder, elevator) + weight * (
        1.0 - math.exp(-width * d2)
    )


def path_colav(
    chi_err: float, upsilon_err: float, phi: float, p: float, closeness: np.ndarray, rudder: float, elevator: float
) -> float:
    """The collision-avoidance agent's reward: 0.6 r_path + 0.4 r_colav - phi^2 - p^2 - 0.1 delta_r^2 - 0.1 delta_s^2,
    with r_path = -(chi~/pi)^2 - (upsilon~/pi)^2 from `obs_colav`'s normalized errors, phi (rad) and p (rad/s) the
    vehicle's true roll and roll rate, the fin commands normalized to [-1, 1]."""
    r_path = -chi_err * chi_err - upsilon_err * upsilon_err
    return (
        COLAV_PATH_WEIGHT * r_path
        + COLAV_AVOID_WEIGHT * colav_closeness(closeness)
        - phi * phi
        - p * p
        - COLAV_FIN_WEIGHT * rudder * rudder
        - COLAV_FIN_WEIGHT * elevator * elevator
    )

"""The LAUV model of MODEL.md sections 1-5 in plain numpy, written the way the authors' Python environment is.

Every step builds M, C, D, G, B and J afresh from the state, solves for the acceleration and takes one explicit
Euler step of h = 0.1 s after the discrete fin filter. It serves two purposes: the baseline of `make bench` (how
fast a straightforward Python simulator steps), and an independent check of the FMU against `golden/`.
"""

from __future__ import annotations

import math

import numpy as np

from auv_fmu_gym.basics.agents import FIN_MAX

# Rigid body (MODEL.md section 2)
m = 18.0  # kg
g = 9.81  # m/s^2
W = m * g  # N
B_buoy = W + 1.0  # N, slightly buoyant
L = 1.08  # m
d = 0.15  # m
r_body = d / 2  # m
r_G = np.array([0.0, 0.0, 0.01])  # m, CG below CB
I_x = 2 / 5 * m * r_body**2  # kg m^2
I_y = I_z = 1 / 5 * m * ((L / 2) ** 2 + r_body**2)  # kg m^2

# Added mass of a prolate spheroid (the authors' formulas)
_e = 1 - (r_body / (L / 2)) ** 2
_log = math.log((1 + _e) / (1 - _e))
_alpha0 = 2 * (1 - _e**2) / _e**3 * (0.5 * _log - _e)
_beta0 = 1 / _e**2 - (1 - _e**2) / (2 * _e**3) * _log
_k1 = _alpha0 / (2 - _alpha0)
_k2 = _beta0 / (2 - _beta0)
_kp = _e**4 * (_beta0 - _alpha0) / ((2 - _e**2) * (2 * _e**2 - (2 - _e**2) * (_beta0 - _alpha0)))
X_udot = -m * _k1  # kg
Y_vdot = Z_wdot = -m * _k2  # kg
K_pdot = 0.0  # kg m^2
M_qdot = N_rdot = -_kp * I_y  # kg m^2

# Damping (MODEL.md section 3)
X_u, Y_v, Y_r, Z_w, Z_q, K_p, M_w, M_q, N_v, N_r = -2.4, -23.0, 11.5, -23.0, -11.5, -0.3, 3.1, -9.7, -3.1, -9.7
X_uu, Y_vv, Y_rr, Z_ww, Z_qq, K_pp, M_ww, M_qq, N_vv, N_rr = -2.4, -80.0, 0.3, -80.0, -0.3, -6e-4, 1.5, -9.1, -1.5, -9.1

# Lift (multiplied by |u_r|)
rho = 1000.0  # kg/m^3
C_LB, C_LF, S_fin, x_b, x_fin = 1.24, 3.0, 64e-4, -0.4, -0.4
Y_uvb = Z_uwb = -0.5 * rho * math.pi * r_body**2 * C_LB
M_uwb = -(-0.65 * L - x_b) * Z_uwb
N_uvb = -M_uwb
Y_uvf = Z_uwf = -rho * C_LF * S_fin
N_uvf = x_fin * Y_uvf
M_uwf = -x_fin * Z_uwf
Y_urf = rho * C_LF * S_fin * (-x_fin)
Z_uqf = -Y_urf
N_urf = M_uqf = x_fin * Y_urf

# Actuators (MODEL.md section 4)
Y_uudr, N_uudr, Z_uuds, M_uuds = 19.2, -7.68, -19.2, -7.68
THRUST_MAX = 14.0  # N at n = 1
FIN_TIME_CONSTANT = 0.2  # s


def S(a):
    """Skew-symmetric matrix: S(a) b = a x b."""
    return np.array([[0.0, -a[2], a[1]], [a[2], 0.0, -a[0]], [-a[1], a[0], 0.0]])


def ssa(angle):
    """Smallest signed angle, in [-pi, pi)."""
    return (angle + np.pi) % (2 * np.pi) - np.pi


def Rzyx(phi, theta, psi):
    """Rotation from body to NED."""
    cphi, sphi, cth, sth, cpsi, spsi = (
        math.cos(phi),
        math.sin(phi),
        math.cos(theta),
        math.sin(theta),
        math.cos(psi),
        math.sin(psi),
    )
    return np.array(
        [
            [cpsi * cth, -spsi * cphi + cpsi * sth * sphi, spsi * sphi + cpsi * cphi * sth],
            [spsi * cth, cpsi * cphi + sphi * sth * spsi, -cpsi * sphi + sth * spsi * cphi],
            [-sth, cth * sphi, cth * cphi],
        ]
    )


def Tzyx(phi, theta):
    """Euler-angle rates from body rates (p, q, r)."""
    cphi, sphi, cth, tth = math.cos(phi), math.sin(phi), math.cos(theta), math.tan(theta)
    return np.array([[1.0, sphi * tth, cphi * tth], [0.0, cphi, -sphi], [0.0, sphi / cth, cphi / cth]])


def mass_matrix():
    """M = M_RB (moved from CG to CO) + M_A."""
    M_CG = np.diag([m, m, m, I_x, I_y, I_z])
    H = np.eye(6)
    H[0:3, 3:6] = S(r_G).T
    M_RB = H.T @ M_CG @ H
    M_A = -np.diag([X_udot, Y_vdot, Z_wdot, K_pdot, M_qdot, N_rdot])
    return M_RB + M_A


def coriolis(nu_r):
    """C(nu_r) = C_RB + C_A in Fossen's form."""
    v, w = nu_r[0:3], nu_r[3:6]
    I_b = np.diag([I_x, I_y, I_z]) - m * S(r_G) @ S(r_G)
    C_RB = np.block([[m * S(w), -m * S(w) @ S(r_G)], [m * S(r_G) @ S(w), -S(I_b @ w)]])
    a1 = np.array([X_udot * v[0], Y_vdot * v[1], Z_wdot * v[2]])
    a2 = np.array([K_pdot * w[0], M_qdot * w[1], N_rdot * w[2]])
    C_A = np.block([[np.zeros((3, 3)), S(a1)], [S(a1), S(a2)]])
    return C_RB + C_A


def damping(nu_r):
    """D(nu_r) = D_lin + D_n(|nu_r|) + L |u_r|."""
    u, v, w, p, q, r = np.abs(nu_r)
    D_lin = -np.array(
        [
            [X_u, 0, 0, 0, 0, 0],
            [0, Y_v, 0, 0, 0, Y_r],
            [0, 0, Z_w, 0, Z_q, 0],
            [0, 0, 0, K_p, 0, 0],
            [0, 0, M_w, 0, M_q, 0],
            [0, N_v, 0, 0, 0, N_r],
        ]
    )
    D_n = -np.array(
        [
            [X_uu * u, 0, 0, 0, 0, 0],
            [0, Y_vv * v, 0, 0, 0, Y_rr * r],
            [0, 0, Z_ww * w, 0, Z_qq * q, 0],
            [0, 0, 0, K_pp * p, 0, 0],
            [0, 0, M_ww * w, 0, M_qq * q, 0],
            [0, N_vv * v, 0, 0, 0, N_rr * r],
        ]
    )
    L_lift = -np.array(
        [
            [0, 0, 0, 0, 0, 0],
            [0, Y_uvb + Y_uvf, 0, 0, 0, Y_urf],
            [0, 0, Z_uwb + Z_uwf, 0, Z_uqf, 0],
            [0, 0, 0, 0, 0, 0],
            [0, 0, M_uwb + M_uwf, 0, M_uqf, 0],
            [0, N_uvb + N_uvf, 0, 0, 0, N_urf],
        ]
    )
    return D_lin + D_n + L_lift * u


def restoring(eta):
    """G(eta): gravity and buoyancy."""
    phi, theta = eta[3], eta[4]
    return np.array(
        [
            (W - B_buoy) * math.sin(theta),
            -(W - B_buoy) * math.cos(theta) * math.sin(phi),
            -(W - B_buoy) * math.cos(theta) * math.cos(phi),
            r_G[2] * W * math.cos(theta) * math.sin(phi),
            r_G[2] * W * math.sin(theta),
            0.0,
        ]
    )


def control_matrix(u_r):
    """B(nu_r): thrust, rudder and elevator to forces and moments."""
    u2 = u_r**2
    return np.array(
        [
            [1.0, 0, 0],
            [0, Y_uudr * u2, 0],
            [0, 0, Z_uuds * u2],
            [0, 0, 0],
            [0, 0, M_uuds * u2],
            [0, N_uudr * u2, 0],
        ]
    )


def state_dot(state, tau_in, nu_c):
    """f(state): [eta_dot, nu_r_dot] for the inputs tau_in = [T, delta_r, delta_s] and body current nu_c."""
    eta, nu_r = state[0:6], state[6:12]
    J = np.zeros((6, 6))
    J[0:3, 0:3] = Rzyx(eta[3], eta[4], eta[5])
    J[3:6, 3:6] = Tzyx(eta[3], eta[4])
    eta_dot = J @ (nu_r + nu_c)
    M = mass_matrix()
    rhs = control_matrix(nu_r[0]) @ tau_in - coriolis(nu_r) @ nu_r - damping(nu_r) @ nu_r - restoring(eta)
    nu_r_dot = np.linalg.solve(M, rhs)
    return np.concatenate([eta_dot, nu_r_dot])


class LauvEuler:
    """The authors' stepping: fin filter, current frozen over the step, one Euler step, wrapped angles."""

    def __init__(self, h=0.1, fin_time_constant=FIN_TIME_CONSTANT):
        self.h = h
        self.a = h / (h + fin_time_constant) if fin_time_constant > 0 else 1.0
        self.state = np.zeros(12)
        self.fins = np.zeros(2)

    def step(self, n, rudder, elevator, current_ned=(0.0, 0.0, 0.0)):
        """Advance by h with normalized commands n in [0, 1], fins in [-1, 1]; returns the new state."""
        cmd = np.clip(np.array([rudder, elevator]), -1.0, 1.0) * FIN_MAX
        self.fins = self.a * cmd + (1 - self.a) * self.fins
        tau_in = np.array([THRUST_MAX * min(max(n, 0.0), 1.0), self.fins[0], self.fins[1]])
        R = Rzyx(self.state[3], self.state[4], self.state[5])
        nu_c = np.concatenate([R.T @ np.asarray(current_ned, dtype=float), np.zeros(3)])
        self.state = self.state + self.h * state_dot(self.state, tau_in, nu_c)
        self.state[3:6] = ssa(self.state[3:6])
        return self.state

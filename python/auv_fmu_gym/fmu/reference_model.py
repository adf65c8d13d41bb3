"""The LAUV model of MODEL.md sections 1-5 in plain numpy, written the way the authors' Python environment is.

`Vehicle` holds the coefficients of one set of the FMU's `vehicle.*` parameters (the paper's by default). Every
step builds M, C, D, G, B and J afresh from the state, solves for the acceleration and takes one explicit
Euler step of h = 0.1 s after the discrete fin filter. It serves two purposes: the baseline of `make bench` (how
fast a straightforward Python simulator steps), and an independent check of the FMU against `golden/`.
"""

from __future__ import annotations

import math

import numpy as np

from auv_fmu_gym.basics.agents import FIN_MAX

# The paper's LAUV (MODEL.md sections 2-4), by the names of the FMU's `vehicle.*` parameters (whose starts
# python/tests/test_fmu_driver.py checks against these).
PAPER = {
    "m": 18.0,  # kg
    "g": 9.81,  # m/s^2
    "net_buoyancy": 1.0,  # N, slightly buoyant
    "length": 1.08,  # m
    "diameter": 0.15,  # m
    "z_g": 0.01,  # m, CG below CB
    "inertia_scale": 1.0,
    "added_mass_scale": 1.0,
    # linear and quadratic damping (X_u, ..., X_u|u|, ...)
    "x_u": -2.4,
    "y_v": -23.0,
    "y_r": 11.5,
    "z_w": -23.0,
    "z_q": -11.5,
    "k_p": -0.3,
    "m_w": 3.1,
    "m_q": -9.7,
    "n_v": -3.1,
    "n_r": -9.7,
    "x_uu": -2.4,
    "y_vv": -80.0,
    "y_rr": 0.3,
    "z_ww": -80.0,
    "z_qq": -0.3,
    "k_pp": -0.0006,
    "m_ww": 1.5,
    "m_qq": -9.1,
    "n_vv": -1.5,
    "n_rr": -9.1,
    # lift, multiplied by |u_r|
    "rho": 1000.0,  # kg/m^3
    "c_lb": 1.24,
    "c_lf": 3.0,
    "s_fin": 64e-4,  # m^2
    "x_b": -0.4,  # m
    "x_fin": -0.4,  # m
    "thrust_max": 14.0,  # N at n = 1
}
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


class Vehicle:
    """The LAUV's coefficients for a set of `vehicle.*` values (the paper's unless given), written out as the
    authors' environment has them, and its equations of motion."""

    def __init__(self, **values: float):
        unknown = set(values) - set(PAPER)
        if unknown:
            raise ValueError(f"no vehicle parameter {sorted(unknown)[0]!r}; known: {', '.join(PAPER)}")
        self.values = p = {**PAPER, **values}
        m, L, d = p["m"], p["length"], p["diameter"]
        self.m = m
        self.W = m * p["g"]
        self.B_buoy = self.W + p["net_buoyancy"]
        r_body = d / 2
        self.r_G = np.array([0.0, 0.0, p["z_g"]])
        # the spheroid's moments of inertia; the added mass is the displaced water's, from the spheroid's
        I_y_spheroid = 1 / 5 * m * ((L / 2) ** 2 + r_body**2)
        self.I_x = 2 / 5 * m * r_body**2 * p["inertia_scale"]
        self.I_y = self.I_z = I_y_spheroid * p["inertia_scale"]
        e = 1 - (r_body / (L / 2)) ** 2
        log = math.log((1 + e) / (1 - e))
        alpha0 = 2 * (1 - e**2) / e**3 * (0.5 * log - e)
        beta0 = 1 / e**2 - (1 - e**2) / (2 * e**3) * log
        k1, k2 = alpha0 / (2 - alpha0), beta0 / (2 - beta0)
        kp = e**4 * (beta0 - alpha0) / ((2 - e**2) * (2 * e**2 - (2 - e**2) * (beta0 - alpha0)))
        scale = p["added_mass_scale"]
        self.X_udot = -m * k1 * scale
        self.Y_vdot = self.Z_wdot = -m * k2 * scale
        self.K_pdot = 0.0 * scale
        self.M_qdot = self.N_rdot = -kp * I_y_spheroid * scale
        rho, C_LF, S_fin, x_fin = p["rho"], p["c_lf"], p["s_fin"], p["x_fin"]
        self.Y_uvb = self.Z_uwb = -0.5 * rho * math.pi * r_body**2 * p["c_lb"]
        self.M_uwb = -(-0.65 * L - p["x_b"]) * self.Z_uwb
        self.N_uvb = -self.M_uwb
        self.Y_uvf = self.Z_uwf = -rho * C_LF * S_fin
        self.N_uvf = x_fin * self.Y_uvf
        self.M_uwf = -x_fin * self.Z_uwf
        self.Y_urf = rho * C_LF * S_fin * (-x_fin)
        self.Z_uqf = -self.Y_urf
        self.N_urf = self.M_uqf = x_fin * self.Y_urf
        c = rho * C_LF * S_fin
        self.Y_uudr, self.N_uudr, self.Z_uuds, self.M_uuds = c, x_fin * c, -c, x_fin * c
        self.thrust_max = p["thrust_max"]

    def mass_matrix(self):
        """M = M_RB (moved from CG to CO) + M_A."""
        M_CG = np.diag([self.m, self.m, self.m, self.I_x, self.I_y, self.I_z])
        H = np.eye(6)
        H[0:3, 3:6] = S(self.r_G).T
        M_RB = H.T @ M_CG @ H
        M_A = -np.diag([self.X_udot, self.Y_vdot, self.Z_wdot, self.K_pdot, self.M_qdot, self.N_rdot])
        return M_RB + M_A

    def coriolis(self, nu_r):
        """C(nu_r) = C_RB + C_A in Fossen's form."""
        m, r_G = self.m, self.r_G
        v, w = nu_r[0:3], nu_r[3:6]
        I_b = np.diag([self.I_x, self.I_y, self.I_z]) - m * S(r_G) @ S(r_G)
        C_RB = np.block([[m * S(w), -m * S(w) @ S(r_G)], [m * S(r_G) @ S(w), -S(I_b @ w)]])
        a1 = np.array([self.X_udot * v[0], self.Y_vdot * v[1], self.Z_wdot * v[2]])
        a2 = np.array([self.K_pdot * w[0], self.M_qdot * w[1], self.N_rdot * w[2]])
        C_A = np.block([[np.zeros((3, 3)), S(a1)], [S(a1), S(a2)]])
        return C_RB + C_A

    def damping(self, nu_r):
        """D(nu_r) = D_lin + D_n(|nu_r|) + L |u_r|."""
        p = self.values
        u, v, w, pp, q, r = np.abs(nu_r)
        D_lin = -np.array(
            [
                [p["x_u"], 0, 0, 0, 0, 0],
                [0, p["y_v"], 0, 0, 0, p["y_r"]],
                [0, 0, p["z_w"], 0, p["z_q"], 0],
                [0, 0, 0, p["k_p"], 0, 0],
                [0, 0, p["m_w"], 0, p["m_q"], 0],
                [0, p["n_v"], 0, 0, 0, p["n_r"]],
            ]
        )
        D_n = -np.array(
            [
                [p["x_uu"] * u, 0, 0, 0, 0, 0],
                [0, p["y_vv"] * v, 0, 0, 0, p["y_rr"] * r],
                [0, 0, p["z_ww"] * w, 0, p["z_qq"] * q, 0],
                [0, 0, 0, p["k_pp"] * pp, 0, 0],
                [0, 0, p["m_ww"] * w, 0, p["m_qq"] * q, 0],
                [0, p["n_vv"] * v, 0, 0, 0, p["n_rr"] * r],
            ]
        )
        L_lift = -np.array(
            [
                [0, 0, 0, 0, 0, 0],
                [0, self.Y_uvb + self.Y_uvf, 0, 0, 0, self.Y_urf],
                [0, 0, self.Z_uwb + self.Z_uwf, 0, self.Z_uqf, 0],
                [0, 0, 0, 0, 0, 0],
                [0, 0, self.M_uwb + self.M_uwf, 0, self.M_uqf, 0],
                [0, self.N_uvb + self.N_uvf, 0, 0, 0, self.N_urf],
            ]
        )
        return D_lin + D_n + L_lift * u

    def restoring(self, eta):
        """G(eta): gravity and buoyancy."""
        phi, theta = eta[3], eta[4]
        W, B = self.W, self.B_buoy
        return np.array(
            [
                (W - B) * math.sin(theta),
                -(W - B) * math.cos(theta) * math.sin(phi),
                -(W - B) * math.cos(theta) * math.cos(phi),
                self.r_G[2] * W * math.cos(theta) * math.sin(phi),
                self.r_G[2] * W * math.sin(theta),
                0.0,
            ]
        )

    def control_matrix(self, u_r):
        """B(nu_r): thrust, rudder and elevator to forces and moments."""
        u2 = u_r**2
        return np.array(
            [
                [1.0, 0, 0],
                [0, self.Y_uudr * u2, 0],
                [0, 0, self.Z_uuds * u2],
                [0, 0, 0],
                [0, 0, self.M_uuds * u2],
                [0, self.N_uudr * u2, 0],
            ]
        )

    def state_dot(self, state, tau_in, nu_c):
        """f(state): [eta_dot, nu_r_dot] for the inputs tau_in = [T, delta_r, delta_s] and body current nu_c."""
        eta, nu_r = state[0:6], state[6:12]
        J = np.zeros((6, 6))
        J[0:3, 0:3] = Rzyx(eta[3], eta[4], eta[5])
        J[3:6, 3:6] = Tzyx(eta[3], eta[4])
        eta_dot = J @ (nu_r + nu_c)
        rhs = (
            self.control_matrix(nu_r[0]) @ tau_in
            - self.coriolis(nu_r) @ nu_r
            - self.damping(nu_r) @ nu_r
            - self.restoring(eta)
        )
        nu_r_dot = np.linalg.solve(self.mass_matrix(), rhs)
        return np.concatenate([eta_dot, nu_r_dot])


NOMINAL = Vehicle()
# The paper's vehicle, as functions (the golden checks and the bench use these).
mass_matrix, state_dot = NOMINAL.mass_matrix, NOMINAL.state_dot


class LauvEuler:
    """The authors' stepping: fin filter, current frozen over the step, one Euler step, wrapped angles."""

    def __init__(self, h=0.1, fin_time_constant=FIN_TIME_CONSTANT, vehicle: Vehicle = NOMINAL):
        self.h = h
        self.vehicle = vehicle
        self.a = h / (h + fin_time_constant) if fin_time_constant > 0 else 1.0
        self.state = np.zeros(12)
        self.fins = np.zeros(2)

    def step(self, n, rudder, elevator, current_ned=(0.0, 0.0, 0.0)):
        """Advance by h with normalized commands n in [0, 1], fins in [-1, 1]; returns the new state."""
        cmd = np.clip(np.array([rudder, elevator]), -1.0, 1.0) * FIN_MAX
        self.fins = self.a * cmd + (1 - self.a) * self.fins
        tau_in = np.array([self.vehicle.thrust_max * min(max(n, 0.0), 1.0), self.fins[0], self.fins[1]])
        R = Rzyx(self.state[3], self.state[4], self.state[5])
        nu_c = np.concatenate([R.T @ np.asarray(current_ned, dtype=float), np.zeros(3)])
        self.state = self.state + self.h * self.vehicle.state_dot(self.state, tau_in, nu_c)
        self.state[3:6] = ssa(self.state[3:6])
        return self.state

//! The LAUV's parameters (MODEL.md §2-4), in one typed table with units.

/// Physical parameters of the LAUV, SI units.
#[derive(Clone, Debug, PartialEq)]
pub struct LauvParams {
    /// Mass, kg.
    pub m: f64,
    /// Gravity, m/s^2.
    pub g: f64,
    /// Buoyancy minus weight, N (slightly buoyant: 1 N).
    pub net_buoyancy: f64,
    /// Length and diameter, m.
    pub length: f64,
    pub diameter: f64,
    /// Centre of gravity below the centre of buoyancy (at the CO), m.
    pub z_g: f64,
    /// Linear damping coefficients (Fossen's notation, negative = dissipative).
    pub x_u: f64,
    pub y_v: f64,
    pub y_r: f64,
    pub z_w: f64,
    pub z_q: f64,
    pub k_p: f64,
    pub m_w: f64,
    pub m_q: f64,
    pub n_v: f64,
    pub n_r: f64,
    /// Quadratic damping coefficients (`X_u|u|`, ...).
    pub x_uu: f64,
    pub y_vv: f64,
    pub y_rr: f64,
    pub z_ww: f64,
    pub z_qq: f64,
    pub k_pp: f64,
    pub m_ww: f64,
    pub m_qq: f64,
    pub n_vv: f64,
    pub n_rr: f64,
    /// Water density, kg/m^3.
    pub rho: f64,
    /// Body and fin lift coefficients, fin area (m^2), body and fin lift positions (m).
    pub c_lb: f64,
    pub c_lf: f64,
    pub s_fin: f64,
    pub x_b: f64,
    pub x_fin: f64,
    /// Thrust per unit command, N: `T = thrust_max n`, n in [0, 1].
    pub thrust_max: f64,
}

impl Default for LauvParams {
    fn default() -> Self {
        LauvParams {
            m: 18.0,
            g: 9.81,
            net_buoyancy: 1.0,
            length: 1.08,
            diameter: 0.15,
            z_g: 0.01,
            x_u: -2.4,
            y_v: -23.0,
            y_r: 11.5,
            z_w: -23.0,
            z_q: -11.5,
            k_p: -0.3,
            m_w: 3.1,
            m_q: -9.7,
            n_v: -3.1,
            n_r: -9.7,
            x_uu: -2.4,
            y_vv: -80.0,
            y_rr: 0.3,
            z_ww: -80.0,
            z_qq: -0.3,
            k_pp: -6e-4,
            m_ww: 1.5,
            m_qq: -9.1,
            n_vv: -1.5,
            n_rr: -9.1,
            rho: 1000.0,
            c_lb: 1.24,
            c_lf: 3.0,
            s_fin: 64e-4,
            x_b: -0.4,
            x_fin: -0.4,
            thrust_max: 14.0,
        }
    }
}

impl LauvParams {
    /// Weight W = m g, N.
    pub fn weight(&self) -> f64 {
        self.m * self.g
    }

    /// Buoyancy B = W + 1 N.
    pub fn buoyancy(&self) -> f64 {
        self.weight() + self.net_buoyancy
    }

    /// Moments of inertia of a spheroid about the CG: `I_x = 2/5 m r^2`, `I_y = I_z = 1/5 m ((L/2)^2 + r^2)`.
    pub fn inertia(&self) -> [f64; 3] {
        let r = self.diameter / 2.0;
        let a = self.length / 2.0;
        let ix = 0.4 * self.m * r * r;
        let iy = 0.2 * self.m * (a * a + r * r);
        [ix, iy, iy]
    }

    /// Added mass of a prolate spheroid (the authors' form): `[X_udot, Y_vdot, Z_wdot, K_pdot, M_qdot, N_rdot]`.
    pub fn added_mass(&self) -> [f64; 6] {
        let r = self.diameter / 2.0;
        let a = self.length / 2.0;
        let e = 1.0 - (r / a).powi(2);
        let ln = ((1.0 + e) / (1.0 - e)).ln();
        let alpha0 = 2.0 * (1.0 - e * e) / e.powi(3) * (0.5 * ln - e);
        let beta0 = 1.0 / (e * e) - (1.0 - e * e) / (2.0 * e.powi(3)) * ln;
        let k1 = alpha0 / (2.0 - alpha0);
        let k2 = beta0 / (2.0 - beta0);
        let kp = e.powi(4) * (beta0 - alpha0)
            / ((2.0 - e * e) * (2.0 * e * e - (2.0 - e * e) * (beta0 - alpha0)));
        let iy = self.inertia()[1];
        [
            -self.m * k1,
            -self.m * k2,
            -self.m * k2,
            0.0,
            -kp * iy,
            -kp * iy,
        ]
    }

    /// Body lift `(Y_uvb, Z_uwb, M_uwb, N_uvb)`.
    pub fn body_lift(&self) -> [f64; 4] {
        let r = self.diameter / 2.0;
        let y_uvb = -0.5 * self.rho * std::f64::consts::PI * r * r * self.c_lb;
        let z_uwb = y_uvb;
        let m_uwb = -(-0.65 * self.length - self.x_b) * z_uwb;
        [y_uvb, z_uwb, m_uwb, -m_uwb]
    }

    /// Fin lift `(Y_uvf, Z_uwf, N_uvf, M_uwf, Y_urf, Z_uqf, N_urf, M_uqf)`.
    pub fn fin_lift(&self) -> [f64; 8] {
        let y_uvf = -self.rho * self.c_lf * self.s_fin;
        let z_uwf = y_uvf;
        let y_urf = self.rho * self.c_lf * self.s_fin * (-self.x_fin);
        let n_urf = self.x_fin * y_urf;
        [
            y_uvf,
            z_uwf,
            self.x_fin * y_uvf,
            -self.x_fin * z_uwf,
            y_urf,
            -y_urf,
            n_urf,
            n_urf,
        ]
    }

    /// Fin control coefficients `(Y_uudr, N_uudr, Z_uuds, M_uuds)`: positive rudder turns to port, positive
    /// elevator pitches nose down.
    pub fn fin_control(&self) -> [f64; 4] {
        let c = self.rho * self.c_lf * self.s_fin;
        [c, self.x_fin * c, -c, self.x_fin * c]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64, tol: f64) -> bool {
        (a - b).abs() <= tol
    }

    #[test]
    fn derived_values_match_the_model_table() {
        let p = LauvParams::default();
        assert!(close(p.weight(), 176.58, 1e-12));
        assert!(close(p.buoyancy(), 177.58, 1e-12));
        let i = p.inertia();
        assert!(close(i[0], 0.0405, 1e-12));
        assert!(close(i[1], 1.070010, 1e-6));
        let a = p.added_mass();
        assert!(close(a[0], -1.029121, 1e-6), "{}", a[0]);
        assert!(close(a[1], -16.152961, 1e-6), "{}", a[1]);
        assert!(close(a[4], -0.757909, 1e-6), "{}", a[4]);
        let b = p.body_lift();
        assert!(close(b[0], -10.956304, 1e-6));
        assert!(close(b[2], -3.308804, 1e-6));
        assert!(close(b[3], 3.308804, 1e-6));
        let f = p.fin_lift();
        let expected = [-19.2, -19.2, 7.68, -7.68, 7.68, -7.68, -3.072, -3.072];
        for (got, want) in f.iter().zip(expected) {
            assert!(close(*got, want, 1e-12), "{f:?}");
        }
        let c = p.fin_control();
        for (got, want) in c.iter().zip([19.2, -7.68, -19.2, -7.68]) {
            assert!(close(*got, want, 1e-12), "{c:?}");
        }
    }
}

//! The LAUV's parameters (MODEL.md §2-4), in one typed table with units, rules and the FMU's names, and the terms
//! derived from them.

/// What a value of one field may be, checked when a configuration is built (the model description carries the
/// same bound as an inclusive min or max, which a setter enforces; "strictly" is checked here).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Rule {
    /// Strictly positive: masses, sizes, density, areas, thrust, scales.
    Positive,
    /// Dissipative damping: zero or negative.
    NonPositive,
    /// Any finite value (cross terms, offsets, lift coefficients).
    Finite,
}

/// One field of [`LauvParams`] as the FMU exposes it: `vehicle.NAME`, its unit and rule, and its accessors.
#[derive(Clone, Copy, Debug)]
pub struct Field {
    pub name: &'static str,
    pub unit: &'static str,
    pub rule: Rule,
    pub description: &'static str,
    pub get: fn(&LauvParams) -> f64,
    pub set: fn(&mut LauvParams, f64),
}

/// The parameter table, once: the struct, its paper values and [`FIELDS`], from one list.
macro_rules! lauv_params {
    ($($name:ident : $unit:literal, $rule:ident, $value:expr, $doc:literal;)*) => {
        /// Physical parameters of the LAUV, SI units (MODEL.md §2-4): each field is the FMU parameter
        /// `vehicle.NAME`, with the paper's value as its default.
        #[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
        pub struct LauvParams {
            $(#[doc = $doc] pub $name: f64,)*
        }

        impl Default for LauvParams {
            fn default() -> Self {
                LauvParams { $($name: $value,)* }
            }
        }

        /// Every field, in the order of the model description's `vehicle.*` parameters.
        pub const FIELDS: &[Field] = &[
            $(Field {
                name: stringify!($name),
                unit: $unit,
                rule: Rule::$rule,
                description: $doc,
                get: |p| p.$name,
                set: |p, v| p.$name = v,
            },)*
        ];
    };
}

lauv_params! {
    m: "kg", Positive, 18.0, "Mass";
    g: "m/s2", Positive, 9.81, "Gravity";
    net_buoyancy: "N", Finite, 1.0, "Buoyancy minus weight (slightly buoyant: 1 N)";
    length: "m", Positive, 1.08, "Length";
    diameter: "m", Positive, 0.15, "Diameter";
    z_g: "m", Finite, 0.01, "Centre of gravity below the centre of buoyancy (at the CO)";
    inertia_scale: "1", Positive, 1.0, "Factor on the spheroid's moments of inertia (1: the paper's, from mass and size)";
    added_mass_scale: "1", Positive, 1.0, "Factor on the spheroid's added mass (1: the paper's, from mass and size)";
    x_u: "kg/s", NonPositive, -2.4, "Linear surge damping X_u";
    y_v: "kg/s", NonPositive, -23.0, "Linear sway damping Y_v";
    y_r: "kg.m/s", Finite, 11.5, "Linear sway damping from yaw rate Y_r";
    z_w: "kg/s", NonPositive, -23.0, "Linear heave damping Z_w";
    z_q: "kg.m/s", Finite, -11.5, "Linear heave damping from pitch rate Z_q";
    k_p: "kg.m2/s", NonPositive, -0.3, "Linear roll damping K_p";
    m_w: "kg.m/s", Finite, 3.1, "Linear pitch damping from heave M_w";
    m_q: "kg.m2/s", NonPositive, -9.7, "Linear pitch damping M_q";
    n_v: "kg.m/s", Finite, -3.1, "Linear yaw damping from sway N_v";
    n_r: "kg.m2/s", NonPositive, -9.7, "Linear yaw damping N_r";
    x_uu: "kg/m", NonPositive, -2.4, "Quadratic surge damping X_u|u|";
    y_vv: "kg/m", NonPositive, -80.0, "Quadratic sway damping Y_v|v|";
    y_rr: "kg.m", Finite, 0.3, "Quadratic sway damping from yaw rate Y_r|r|";
    z_ww: "kg/m", NonPositive, -80.0, "Quadratic heave damping Z_w|w|";
    z_qq: "kg.m", Finite, -0.3, "Quadratic heave damping from pitch rate Z_q|q|";
    k_pp: "kg.m2", NonPositive, -6e-4, "Quadratic roll damping K_p|p|";
    m_ww: "kg", Finite, 1.5, "Quadratic pitch damping from heave M_w|w|";
    m_qq: "kg.m2", NonPositive, -9.1, "Quadratic pitch damping M_q|q|";
    n_vv: "kg", Finite, -1.5, "Quadratic yaw damping from sway N_v|v|";
    n_rr: "kg.m2", NonPositive, -9.1, "Quadratic yaw damping N_r|r|";
    rho: "kg/m3", Positive, 1000.0, "Water density";
    c_lb: "1", Finite, 1.24, "Body lift coefficient";
    c_lf: "1", Finite, 3.0, "Fin lift coefficient";
    s_fin: "m2", Positive, 64e-4, "Fin area";
    x_b: "m", Finite, -0.4, "Body lift position";
    x_fin: "m", Finite, -0.4, "Fin lift position";
    thrust_max: "N", Positive, 14.0, "Thrust per unit command: T = thrust_max n, n in [0, 1]";
}

impl LauvParams {
    /// The single-value rules of every field, then the rule across fields: the diameter below the length (the
    /// spheroid's added mass needs it). The message names the rule and the values. The mass matrix these values
    /// build is checked where it is built (`mass::positive_definite`), once these rules hold.
    pub fn validate(&self) -> Result<(), String> {
        for f in FIELDS {
            let v = (f.get)(self);
            let ok = match f.rule {
                Rule::Positive => v.is_finite() && v > 0.0,
                Rule::NonPositive => v.is_finite() && v <= 0.0,
                Rule::Finite => v.is_finite(),
            };
            if !ok {
                let rule = match f.rule {
                    Rule::Positive => "positive and finite",
                    Rule::NonPositive => "zero or negative (dissipative) and finite",
                    Rule::Finite => "finite",
                };
                return Err(format!("vehicle.{} must be {rule}, got {v}", f.name));
            }
        }
        if self.diameter >= self.length {
            return Err(format!(
                "vehicle.diameter ({}) must be below vehicle.length ({}): the added mass is a prolate spheroid's",
                self.diameter, self.length
            ));
        }
        Ok(())
    }

    /// Weight W = m g, N.
    pub fn weight(&self) -> f64 {
        self.m * self.g
    }

    /// Buoyancy B = W + 1 N.
    pub fn buoyancy(&self) -> f64 {
        self.weight() + self.net_buoyancy
    }

    /// Moments of inertia of a spheroid of mass `m` about the CG: `I_x = 2/5 m r^2`, `I_y = I_z = 1/5 m ((L/2)^2 +
    /// r^2)`, before `inertia_scale`.
    fn spheroid_inertia(&self) -> [f64; 3] {
        let r = self.diameter / 2.0;
        let a = self.length / 2.0;
        let ix = 0.4 * self.m * r * r;
        let iy = 0.2 * self.m * (a * a + r * r);
        [ix, iy, iy]
    }

    /// The moments of inertia about the CG: the spheroid's times `inertia_scale` (a vehicle's mass distribution
    /// is not a uniform spheroid's; the scale lets a Monte Carlo vary it apart from mass and size).
    pub fn inertia(&self) -> [f64; 3] {
        self.spheroid_inertia().map(|i| i * self.inertia_scale)
    }

    /// Added mass of a prolate spheroid (the authors' form): `[X_udot, Y_vdot, Z_wdot, K_pdot, M_qdot, N_rdot]`,
    /// times `added_mass_scale`. A property of the displaced water, so from the spheroid's inertia, not the
    /// scaled one.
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
        let iy = self.spheroid_inertia()[1];
        [
            -self.m * k1,
            -self.m * k2,
            -self.m * k2,
            0.0,
            -kp * iy,
            -kp * iy,
        ]
        .map(|a| a * self.added_mass_scale)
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
    fn the_paper_values_pass_and_every_rule_refuses_with_the_name_and_value() {
        let p = LauvParams::default();
        assert_eq!(p.validate(), Ok(()));
        assert_eq!(FIELDS.len(), 35);
        let with = |name: &str, v: f64| {
            let mut q = LauvParams::default();
            let f = FIELDS.iter().find(|f| f.name == name).unwrap();
            (f.set)(&mut q, v);
            assert_eq!((f.get)(&q).to_bits(), v.to_bits());
            q.validate().unwrap_err()
        };
        assert_eq!(
            with("m", 0.0),
            "vehicle.m must be positive and finite, got 0"
        );
        assert!(with("y_v", 1.0).starts_with("vehicle.y_v must be zero or negative"));
        assert!(with("y_r", f64::NAN).starts_with("vehicle.y_r must be finite"));
        assert!(with("diameter", 1.2)
            .starts_with("vehicle.diameter (1.2) must be below vehicle.length (1.08)"));
        assert!(
            with("added_mass_scale", -0.5).starts_with("vehicle.added_mass_scale must be positive")
        );
        // Every name is a field of the struct, once.
        let mut names: Vec<_> = FIELDS.iter().map(|f| f.name).collect();
        names.sort();
        names.dedup();
        assert_eq!(names.len(), FIELDS.len());
    }

    #[test]
    fn the_scales_multiply_their_group_and_nothing_else() {
        let p = LauvParams::default();
        let q = LauvParams {
            inertia_scale: 1.5,
            added_mass_scale: 0.5,
            ..LauvParams::default()
        };
        for (a, b) in p.inertia().iter().zip(q.inertia()) {
            assert_eq!(b, a * 1.5);
        }
        for (a, b) in p.added_mass().iter().zip(q.added_mass()) {
            assert_eq!(b, a * 0.5);
        }
        assert_eq!(p.fin_lift(), q.fin_lift());
        assert_eq!(p.body_lift(), q.body_lift());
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

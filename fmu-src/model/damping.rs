//! Hydrodynamic damping and lift: `D(nu_r) = D_lin + D_n(|nu_r|) + L |u_r|` (MODEL.md §3).

use super::lauv::LauvParams;
use nalgebra::{Matrix6, Vector6};

/// The constant parts of the damping: linear damping and the lift matrix (to be scaled by `|u_r|`).
#[derive(Clone, Debug, PartialEq)]
pub struct Damping {
    linear: Matrix6<f64>,
    lift: Matrix6<f64>,
    /// Quadratic coefficients in the order of `D_n`'s entries.
    quadratic: [f64; 10],
}

/// The ten entries shared by `D_lin` and `D_n`, as (row, column) pairs.
const PATTERN: [(usize, usize); 10] = [
    (0, 0),
    (1, 1),
    (1, 5),
    (2, 2),
    (2, 4),
    (3, 3),
    (4, 2),
    (4, 4),
    (5, 1),
    (5, 5),
];

/// Which velocity's magnitude scales each quadratic entry: `|u|, |v|, |r|, |w|, |q|, |p|, |w|, |q|, |v|, |r|`.
const QUADRATIC_SCALE: [usize; 10] = [0, 1, 5, 2, 4, 3, 2, 4, 1, 5];

impl Damping {
    pub fn new(p: &LauvParams) -> Self {
        let lin = [
            p.x_u, p.y_v, p.y_r, p.z_w, p.z_q, p.k_p, p.m_w, p.m_q, p.n_v, p.n_r,
        ];
        let mut linear = Matrix6::zeros();
        for (k, &(i, j)) in PATTERN.iter().enumerate() {
            linear[(i, j)] = -lin[k];
        }
        let [y_uvb, z_uwb, m_uwb, n_uvb] = p.body_lift();
        let [y_uvf, z_uwf, n_uvf, m_uwf, y_urf, z_uqf, n_urf, m_uqf] = p.fin_lift();
        let mut lift = Matrix6::zeros();
        lift[(1, 1)] = -(y_uvb + y_uvf);
        lift[(1, 5)] = -y_urf;
        lift[(2, 2)] = -(z_uwb + z_uwf);
        lift[(2, 4)] = -z_uqf;
        lift[(4, 2)] = -(m_uwb + m_uwf);
        lift[(4, 4)] = -m_uqf;
        lift[(5, 1)] = -(n_uvb + n_uvf);
        lift[(5, 5)] = -n_urf;
        Damping {
            linear,
            lift,
            quadratic: [
                p.x_uu, p.y_vv, p.y_rr, p.z_ww, p.z_qq, p.k_pp, p.m_ww, p.m_qq, p.n_vv, p.n_rr,
            ],
        }
    }

    /// `D(nu_r) nu_r` without forming the matrix: every entry of `D` sits on the ten places of `PATTERN`.
    pub fn force(&self, nu_r: &Vector6<f64>) -> Vector6<f64> {
        let speed = nu_r[0].abs();
        let mut f = Vector6::zeros();
        for (k, &(i, j)) in PATTERN.iter().enumerate() {
            let d = self.linear[(i, j)] + self.lift[(i, j)] * speed
                - self.quadratic[k] * nu_r[QUADRATIC_SCALE[k]].abs();
            f[i] += d * nu_r[j];
        }
        f
    }

    /// `D(nu_r)`, so that the damping force on the vehicle is `-D(nu_r) nu_r`.
    pub fn matrix(&self, nu_r: &Vector6<f64>) -> Matrix6<f64> {
        let mut d = self.linear + self.lift * nu_r[0].abs();
        for (k, &(i, j)) in PATTERN.iter().enumerate() {
            d[(i, j)] -= self.quadratic[k] * nu_r[QUADRATIC_SCALE[k]].abs();
        }
        d
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn surge_damping_balances_nine_newtons_at_one_and_a_half_metres_per_second() {
        let d = Damping::new(&LauvParams::default());
        let nu = Vector6::new(1.5, 0.0, 0.0, 0.0, 0.0, 0.0);
        let force = d.matrix(&nu) * nu;
        assert!((force[0] - 9.0).abs() < 1e-12, "{}", force[0]);
    }

    #[test]
    fn the_vector_form_equals_the_matrix() {
        let d = Damping::new(&LauvParams::default());
        for k in 0..50 {
            let f = k as f64;
            let nu = Vector6::new(
                1.6 - 0.06 * f,
                (0.3 * f).sin() * 0.3,
                (0.9 * f).cos() * 0.2,
                0.2 * f.sin(),
                -0.3 * (1.1 * f).cos(),
                0.25 * (0.5 * f).sin(),
            );
            assert!((d.force(&nu) - d.matrix(&nu) * nu).norm() < 1e-12);
        }
    }

    #[test]
    fn pure_damping_dissipates_energy_at_rest_speed() {
        // Without forward speed there is no lift, and the linear + quadratic damping is dissipative.
        let d = Damping::new(&LauvParams::default());
        let nu = Vector6::new(0.0, 0.2, -0.1, 0.3, 0.05, -0.2);
        assert!(nu.dot(&(d.matrix(&nu) * nu)) > 0.0);
    }
}

//! The LAUV's equations of motion (MODEL.md §1):
//! `eta_dot = J(eta) (nu_r + nu_c)`, `M nu_r_dot = B(nu_r) tau_in - C(nu_r) nu_r - D(nu_r) nu_r - G(eta)`.

use super::actuators::InputMatrix;
use super::damping::Damping;
use super::gnc::{rzyx, tzyx};
use super::lauv::LauvParams;
use super::{coriolis, mass, restoring};
use nalgebra::{Matrix3, Matrix6, SVector, Vector3, Vector6};

/// `[x, y, z, phi, theta, psi, u_r, v_r, w_r, p, q, r]`: NED pose and velocity relative to the water.
pub type State = SVector<f64, 12>;

/// The vehicle with every constant matrix computed once.
#[derive(Clone, Debug, PartialEq)]
pub struct Lauv {
    pub params: LauvParams,
    m_inv: Matrix6<f64>,
    r_g: Vector3<f64>,
    i_b: Matrix3<f64>,
    added: [f64; 6],
    damping: Damping,
    pub input: InputMatrix,
    weight: f64,
    buoyancy: f64,
}

impl Default for Lauv {
    fn default() -> Self {
        Lauv::new(LauvParams::default())
    }
}

impl Lauv {
    pub fn new(params: LauvParams) -> Self {
        let m = mass::rigid_body(&params) + mass::added(&params);
        Lauv {
            m_inv: m
                .try_inverse()
                .expect("the mass matrix is positive definite"),
            r_g: Vector3::new(0.0, 0.0, params.z_g),
            i_b: mass::inertia_at_co(&params),
            added: params.added_mass(),
            damping: Damping::new(&params),
            input: InputMatrix::new(&params),
            weight: params.weight(),
            buoyancy: params.buoyancy(),
            params,
        }
    }

    /// `f(x)`: the state derivative for generalized inputs `tau_in = (T, delta_r, delta_s)` and a body-frame
    /// current `nu_c = (u_c, v_c, w_c, 0, 0, 0)`.
    pub fn derivative(&self, x: &State, tau_in: &Vector3<f64>, nu_c: &Vector6<f64>) -> State {
        let r = rzyx(x[3], x[4], x[5]);
        self.derivative_with(
            x,
            tau_in,
            &(r * Vector3::new(nu_c[0], nu_c[1], nu_c[2])),
            &r,
        )
    }

    /// `f(x)` for a NED current `v_c^n`: the same equations, with `R(Theta) nu_c = v_c^n` so that the rotation
    /// is computed once per evaluation (the integrators' hot path).
    pub fn derivative_in_current(
        &self,
        x: &State,
        tau_in: &Vector3<f64>,
        current_ned: &Vector3<f64>,
    ) -> State {
        self.derivative_with(x, tau_in, current_ned, &rzyx(x[3], x[4], x[5]))
    }

    fn derivative_with(
        &self,
        x: &State,
        tau_in: &Vector3<f64>,
        current_ned: &Vector3<f64>,
        r: &Matrix3<f64>,
    ) -> State {
        let (phi, theta) = (x[3], x[4]);
        let nu_r: Vector6<f64> = x.fixed_rows::<6>(6).into_owned();
        // Kinematics: the vehicle moves with the water, p_dot = R(Theta) (v_r + v_c) = R(Theta) v_r + v_c^n.
        let v = nu_r.fixed_rows::<3>(0);
        let w = nu_r.fixed_rows::<3>(3);
        let p_dot = r * v + current_ned;
        let theta_dot = tzyx(phi, theta) * w;
        // Kinetics on the relative velocity (irrotational current, constant over a step). The products
        // C(nu_r) nu_r, D(nu_r) nu_r and B(u_r) tau_in are formed directly; tests check them against the matrices.
        let coriolis = coriolis::rigid_body_force(self.params.m, &self.r_g, &self.i_b, &nu_r)
            + coriolis::added_mass_force(&self.added, &nu_r);
        let damping = self.damping.force(&nu_r);
        let g = restoring::restoring(self.weight, self.buoyancy, self.params.z_g, phi, theta);
        let tau = self.input.force(nu_r[0], tau_in);
        let nu_dot = self.m_inv * (tau - coriolis - damping - g);
        let mut dx = State::zeros();
        dx.fixed_rows_mut::<3>(0).copy_from(&p_dot);
        dx.fixed_rows_mut::<3>(3).copy_from(&theta_dot);
        dx.fixed_rows_mut::<6>(6).copy_from(&nu_dot);
        dx
    }
}

/// The NED velocity over ground `p_dot = R(Theta) nu_r + v_c^n`.
pub fn ground_velocity(x: &State, current_ned: &Vector3<f64>) -> Vector3<f64> {
    rzyx(x[3], x[4], x[5]) * Vector3::new(x[6], x[7], x[8]) + current_ned
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The same equations of motion with every matrix formed, as the Handbook writes them.
    fn matrix_form(l: &Lauv, x: &State, tau_in: &Vector3<f64>) -> Vector6<f64> {
        let nu_r: Vector6<f64> = x.fixed_rows::<6>(6).into_owned();
        let c = coriolis::rigid_body(l.params.m, &l.r_g, &l.i_b, &nu_r)
            + coriolis::added_mass(&l.added, &nu_r);
        let d = l.damping.matrix(&nu_r);
        let g = restoring::restoring(l.weight, l.buoyancy, l.params.z_g, x[3], x[4]);
        l.m_inv * (l.input.matrix(nu_r[0]) * tau_in - c * nu_r - d * nu_r - g)
    }

    #[test]
    fn the_fast_kinetics_equal_the_matrix_form() {
        let l = Lauv::default();
        for k in 0..100 {
            let f = k as f64;
            let mut x = State::zeros();
            for i in 3..12 {
                x[i] = (0.37 * f + i as f64).sin() * if i < 6 { 0.6 } else { 0.8 };
            }
            x[6] += 1.0;
            let tau = Vector3::new(
                14.0 * (0.1 * f).cos().abs(),
                0.5 * (0.2 * f).sin(),
                -0.4 * (0.3 * f).cos(),
            );
            let fast = l
                .derivative(&x, &tau, &Vector6::zeros())
                .fixed_rows::<6>(6)
                .into_owned();
            let slow = matrix_form(&l, &x, &tau);
            assert!(
                (fast - slow).norm() <= 1e-12 * slow.norm().max(1.0),
                "case {k}: {fast} vs {slow}"
            );
        }
    }
}

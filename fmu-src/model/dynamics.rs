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
        let (phi, theta, psi) = (x[3], x[4], x[5]);
        let nu_r: Vector6<f64> = x.fixed_rows::<6>(6).into_owned();
        // Kinematics: the vehicle moves with the water, so position integrates nu_r + nu_c.
        let v = nu_r.fixed_rows::<3>(0) + nu_c.fixed_rows::<3>(0);
        let w = nu_r.fixed_rows::<3>(3);
        let p_dot = rzyx(phi, theta, psi) * v;
        let theta_dot = tzyx(phi, theta) * w;
        // Kinetics on the relative velocity (irrotational current, constant over a step).
        let c = coriolis::rigid_body(self.params.m, &self.r_g, &self.i_b, &nu_r)
            + coriolis::added_mass(&self.added, &nu_r);
        let d = self.damping.matrix(&nu_r);
        let g = restoring::restoring(self.weight, self.buoyancy, self.params.z_g, phi, theta);
        let tau = self.input.matrix(nu_r[0]) * tau_in;
        let nu_dot = self.m_inv * (tau - c * nu_r - d * nu_r - g);
        let mut dx = State::zeros();
        dx.fixed_rows_mut::<3>(0).copy_from(&p_dot);
        dx.fixed_rows_mut::<3>(3).copy_from(&theta_dot);
        dx.fixed_rows_mut::<6>(6).copy_from(&nu_dot);
        dx
    }
}

/// The body-frame current `nu_c = [R(Theta)^T v_c^n, 0, 0, 0]` for a NED current `v_c^n`.
pub fn current_in_body(x: &State, current_ned: &Vector3<f64>) -> Vector6<f64> {
    let v = rzyx(x[3], x[4], x[5]).transpose() * current_ned;
    Vector6::new(v.x, v.y, v.z, 0.0, 0.0, 0.0)
}

/// The NED velocity over ground `p_dot = R(Theta) nu_r + v_c^n`.
pub fn ground_velocity(x: &State, current_ned: &Vector3<f64>) -> Vector3<f64> {
    rzyx(x[3], x[4], x[5]) * Vector3::new(x[6], x[7], x[8]) + current_ned
}

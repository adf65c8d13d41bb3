//! Coriolis and centripetal matrices in Fossen's form (MODEL.md §2).

use super::gnc::smtrx;
use nalgebra::{Matrix3, Matrix6, Vector3, Vector6};

/// Rigid-body Coriolis matrix at the CO:
/// `C_RB = [[m S(w), -m S(w) S(r_G)], [m S(r_G) S(w), -S(I_b w)]]`, `w = (p, q, r)`.
pub fn rigid_body(
    m: f64,
    r_g: &Vector3<f64>,
    i_b: &Matrix3<f64>,
    nu: &Vector6<f64>,
) -> Matrix6<f64> {
    let w = nu.fixed_rows::<3>(3).into_owned();
    let sw = smtrx(&w);
    let sr = smtrx(r_g);
    let mut c = Matrix6::zeros();
    c.fixed_view_mut::<3, 3>(0, 0).copy_from(&(sw * m));
    c.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-(sw * sr) * m));
    c.fixed_view_mut::<3, 3>(3, 0).copy_from(&(sr * sw * m));
    c.fixed_view_mut::<3, 3>(3, 3)
        .copy_from(&(-smtrx(&(i_b * w))));
    c
}

/// Added-mass Coriolis matrix for a diagonal added mass:
/// `C_A = [[0, S(a1)], [S(a1), S(a2)]]`, `a1 = (X_udot u, Y_vdot v, Z_wdot w)`, `a2 = (K_pdot p, M_qdot q, N_rdot r)`.
pub fn added_mass(added: &[f64; 6], nu: &Vector6<f64>) -> Matrix6<f64> {
    let a1 = Vector3::new(added[0] * nu[0], added[1] * nu[1], added[2] * nu[2]);
    let a2 = Vector3::new(added[3] * nu[3], added[4] * nu[4], added[5] * nu[5]);
    let s1 = smtrx(&a1);
    let mut c = Matrix6::zeros();
    c.fixed_view_mut::<3, 3>(0, 3).copy_from(&s1);
    c.fixed_view_mut::<3, 3>(3, 0).copy_from(&s1);
    c.fixed_view_mut::<3, 3>(3, 3).copy_from(&smtrx(&a2));
    c
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::lauv::LauvParams;
    use crate::model::mass;

    /// Coriolis forces do no work: `nu^T C(nu) nu = 0` for any `nu` (C skew-symmetric in this sense).
    #[test]
    fn coriolis_forces_do_no_work() {
        let p = LauvParams::default();
        let i_b = mass::inertia_at_co(&p);
        let r_g = Vector3::new(0.0, 0.0, p.z_g);
        let nu = Vector6::new(1.2, -0.3, 0.2, 0.5, -0.4, 0.7);
        let c = rigid_body(p.m, &r_g, &i_b, &nu) + added_mass(&p.added_mass(), &nu);
        let power = nu.dot(&(c * nu));
        assert!(power.abs() < 1e-12, "nu' C nu = {power}");
    }
}

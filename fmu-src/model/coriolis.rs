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

/// `C_RB(nu) nu` without forming the matrix: `[m w x v - m w x (r_G x w), m r_G x (w x v) - (I_b w) x w]`.
pub fn rigid_body_force(
    m: f64,
    r_g: &Vector3<f64>,
    i_b: &Matrix3<f64>,
    nu: &Vector6<f64>,
) -> Vector6<f64> {
    let v = Vector3::new(nu[0], nu[1], nu[2]);
    let w = Vector3::new(nu[3], nu[4], nu[5]);
    let linear = (w.cross(&v) - w.cross(&r_g.cross(&w))) * m;
    let angular = r_g.cross(&w.cross(&v)) * m - (i_b * w).cross(&w);
    Vector6::new(
        linear.x, linear.y, linear.z, angular.x, angular.y, angular.z,
    )
}

/// `C_A(nu) nu` without forming the matrix: `[a1 x w, a1 x v + a2 x w]`.
pub fn added_mass_force(added: &[f64; 6], nu: &Vector6<f64>) -> Vector6<f64> {
    let v = Vector3::new(nu[0], nu[1], nu[2]);
    let w = Vector3::new(nu[3], nu[4], nu[5]);
    let a1 = Vector3::new(added[0] * nu[0], added[1] * nu[1], added[2] * nu[2]);
    let a2 = Vector3::new(added[3] * nu[3], added[4] * nu[4], added[5] * nu[5]);
    let linear = a1.cross(&w);
    let angular = a1.cross(&v) + a2.cross(&w);
    Vector6::new(
        linear.x, linear.y, linear.z, angular.x, angular.y, angular.z,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::lauv::LauvParams;
    use crate::model::mass;

    #[test]
    fn vector_forms_equal_the_matrices() {
        let p = LauvParams::default();
        let i_b = mass::inertia_at_co(&p);
        let r_g = Vector3::new(0.0, 0.0, p.z_g);
        for k in 0..50 {
            let f = k as f64;
            let nu = Vector6::new(
                1.5 - 0.05 * f,
                (0.3 * f).sin(),
                (0.7 * f).cos() * 0.2,
                0.1 * (f).sin(),
                -0.2 * (1.3 * f).cos(),
                0.3 * (0.4 * f).sin(),
            );
            let m = rigid_body(p.m, &r_g, &i_b, &nu) * nu;
            assert!((rigid_body_force(p.m, &r_g, &i_b, &nu) - m).norm() < 1e-13);
            let a = added_mass(&p.added_mass(), &nu) * nu;
            assert!((added_mass_force(&p.added_mass(), &nu) - a).norm() < 1e-13);
        }
    }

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

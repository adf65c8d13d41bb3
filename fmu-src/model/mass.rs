//! Rigid-body and added mass at the CO (MODEL.md §2).

use super::gnc::smtrx;
use super::lauv::LauvParams;
use nalgebra::{Matrix3, Matrix6, Vector3};

/// Rigid-body mass matrix moved from the CG to the CO: `H(r_G)^T diag(m, m, m, I_x, I_y, I_z) H(r_G)`.
pub fn rigid_body(p: &LauvParams) -> Matrix6<f64> {
    let r_g = Vector3::new(0.0, 0.0, p.z_g);
    let s = smtrx(&r_g);
    let [ix, iy, iz] = p.inertia();
    let i_cg = Matrix3::from_diagonal(&Vector3::new(ix, iy, iz));
    let mut m = Matrix6::zeros();
    m.fixed_view_mut::<3, 3>(0, 0)
        .copy_from(&(Matrix3::identity() * p.m));
    m.fixed_view_mut::<3, 3>(0, 3)
        .copy_from(&(s.transpose() * p.m));
    m.fixed_view_mut::<3, 3>(3, 0).copy_from(&(s * p.m));
    m.fixed_view_mut::<3, 3>(3, 3)
        .copy_from(&(i_cg - s * s * p.m));
    m
}

/// Added mass `M_A = -diag(X_udot, Y_vdot, Z_wdot, K_pdot, M_qdot, N_rdot)`.
pub fn added(p: &LauvParams) -> Matrix6<f64> {
    let a = p.added_mass();
    Matrix6::from_diagonal(&nalgebra::Vector6::from_iterator(a.iter().map(|x| -x)))
}

/// Inertia about the CO as used by the rigid-body Coriolis matrix: `I_b = I_CG - m S(r_G)^2`.
pub fn inertia_at_co(p: &LauvParams) -> Matrix3<f64> {
    let s = smtrx(&Vector3::new(0.0, 0.0, p.z_g));
    let [ix, iy, iz] = p.inertia();
    Matrix3::from_diagonal(&Vector3::new(ix, iy, iz)) - s * s * p.m
}

/// `M_RB + M_A` of a vehicle that passed [`LauvParams::validate`] is positive definite, or the message names the
/// values it was built from.
pub fn positive_definite(p: &LauvParams) -> Result<(), String> {
    if (rigid_body(p) + added(p)).cholesky().is_none() {
        return Err(format!(
            "the mass matrix M_RB + M_A of vehicle.m = {}, vehicle.length = {}, vehicle.diameter = {}, \
             vehicle.z_g = {}, vehicle.inertia_scale = {} and vehicle.added_mass_scale = {} is not positive \
             definite",
            p.m, p.length, p.diameter, p.z_g, p.inertia_scale, p.added_mass_scale
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mass_matrix_and_its_inverse_match_the_model_table() {
        let p = LauvParams::default();
        let m_rb = rigid_body(&p);
        assert!((m_rb[(0, 4)] - 0.18).abs() < 1e-12 && (m_rb[(4, 0)] - 0.18).abs() < 1e-12);
        assert!((m_rb[(1, 3)] + 0.18).abs() < 1e-12 && (m_rb[(3, 1)] + 0.18).abs() < 1e-12);
        assert!((m_rb[(3, 3)] - 0.0423).abs() < 1e-12);
        assert!((m_rb[(4, 4)] - 1.0718).abs() < 1e-4);
        assert!((m_rb[(5, 5)] - 1.0700).abs() < 1e-4);
        let m_inv = (m_rb + added(&p)).try_inverse().unwrap();
        let expected = [0.052600, 0.029952, 0.029280, 24.183021, 0.547041, 0.547070];
        for (i, want) in expected.iter().enumerate() {
            assert!(
                (m_inv[(i, i)] - want).abs() < 1e-6,
                "M^-1[{i},{i}] = {}",
                m_inv[(i, i)]
            );
        }
        assert!(
            (m_rb - m_rb.transpose()).norm() < 1e-15,
            "M_RB is symmetric"
        );
    }

    #[test]
    fn extreme_but_valid_vehicles_have_a_positive_definite_mass_matrix() {
        // Within the single-value rules the mass matrix stays positive definite (M_RB is a congruence of
        // diag(m, I), the spheroid's added mass is non-negative).
        for (d, z_g, scale) in [(0.01, 0.5, 0.01), (1.079, -2.0, 100.0), (0.5, 10.0, 1e-6)] {
            let q = LauvParams {
                diameter: d,
                z_g,
                inertia_scale: scale,
                added_mass_scale: 1.0 / scale,
                ..LauvParams::default()
            };
            assert_eq!(q.validate(), Ok(()), "{q:?}");
            assert_eq!(positive_definite(&q), Ok(()), "{q:?}");
        }
    }
}

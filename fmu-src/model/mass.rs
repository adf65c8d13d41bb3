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
}

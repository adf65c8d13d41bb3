//! Shared kinematics in Fossen's notation: `ssa`, `S(a)` (`smtrx`), `R_zyx`, `T_zyx`.

use nalgebra::{Matrix3, Vector3};
use std::f64::consts::PI;

/// Smallest signed angle: wraps `a` to [-pi, pi).
pub fn ssa(a: f64) -> f64 {
    (a + PI).rem_euclid(2.0 * PI) - PI
}

/// The skew-symmetric matrix `S(a)` with `S(a) b = a x b`.
pub fn smtrx(a: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -a.z, a.y, a.z, 0.0, -a.x, -a.y, a.x, 0.0)
}

/// Rotation from body to NED, zyx convention: `R_zyx(phi, theta, psi) = R_z(psi) R_y(theta) R_x(phi)`.
pub fn rzyx(phi: f64, theta: f64, psi: f64) -> Matrix3<f64> {
    let (sphi, cphi) = phi.sin_cos();
    let (sth, cth) = theta.sin_cos();
    let (spsi, cpsi) = psi.sin_cos();
    Matrix3::new(
        cpsi * cth,
        -spsi * cphi + cpsi * sth * sphi,
        spsi * sphi + cpsi * cphi * sth,
        spsi * cth,
        cpsi * cphi + sphi * sth * spsi,
        -cpsi * sphi + sth * spsi * cphi,
        -sth,
        cth * sphi,
        cth * cphi,
    )
}

/// Euler-angle rates from body rates `(p, q, r)`: `Theta_dot = T_zyx w`. Singular at theta = +-pi/2.
pub fn tzyx(phi: f64, theta: f64) -> Matrix3<f64> {
    let (sphi, cphi) = phi.sin_cos();
    let cth = theta.cos();
    let tth = theta.tan();
    Matrix3::new(
        1.0,
        sphi * tth,
        cphi * tth,
        0.0,
        cphi,
        -sphi,
        0.0,
        sphi / cth,
        cphi / cth,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ssa_wraps_to_half_open_interval() {
        assert_eq!(ssa(0.0), 0.0);
        assert!((ssa(3.0 * PI / 2.0) + PI / 2.0).abs() < 1e-15);
        assert!((ssa(-3.0 * PI / 2.0) - PI / 2.0).abs() < 1e-15);
        assert_eq!(ssa(PI), -PI);
        assert_eq!(ssa(-PI), -PI);
        assert!((ssa(7.0 * PI + 0.1) - (-PI + 0.1)).abs() < 1e-12);
    }

    #[test]
    fn skew_matrix_is_the_cross_product() {
        let a = Vector3::new(1.0, -2.0, 0.5);
        let b = Vector3::new(0.3, 0.7, -1.1);
        assert!((smtrx(&a) * b - a.cross(&b)).norm() < 1e-15);
    }

    #[test]
    fn rotation_is_orthonormal_and_yaws_to_the_east() {
        let r = rzyx(0.3, -0.2, 1.1);
        assert!((r.transpose() * r - Matrix3::identity()).norm() < 1e-14);
        assert!((r.determinant() - 1.0).abs() < 1e-14);
        // Heading east (psi = pi/2): body x points east.
        let east = rzyx(0.0, 0.0, PI / 2.0) * Vector3::x();
        assert!((east - Vector3::y()).norm() < 1e-15);
        // Nose up (theta > 0): body x points up, i.e. negative z in NED.
        let up = rzyx(0.0, 0.3, 0.0) * Vector3::x();
        assert!(up.z < 0.0);
    }

    #[test]
    fn euler_rates_are_body_rates_when_level() {
        let t = tzyx(0.0, 0.0);
        assert!((t - Matrix3::identity()).norm() < 1e-15);
        // Yaw rate while rolled 90 deg shows up as pitch-rate coupling through T_zyx, not as (q, p, r).
        let t = tzyx(PI / 2.0, 0.0);
        let rates = t * Vector3::new(0.0, 1.0, 0.0);
        assert!((rates - Vector3::new(0.0, 0.0, 1.0)).norm() < 1e-15);
    }
}

//! Restoring forces and moments from weight and buoyancy (MODEL.md §4), CB at the CO.

use nalgebra::Vector6;

/// `G(eta)` for weight `w`, buoyancy `b` and CG offset `z_g` below the CB.
pub fn restoring(w: f64, b: f64, z_g: f64, phi: f64, theta: f64) -> Vector6<f64> {
    let (sphi, cphi) = phi.sin_cos();
    let (sth, cth) = theta.sin_cos();
    Vector6::new(
        (w - b) * sth,
        -(w - b) * cth * sphi,
        -(w - b) * cth * cphi,
        z_g * w * cth * sphi,
        z_g * w * sth,
        0.0,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_heeled_vehicle_rights_itself() {
        // Rolled to starboard (phi > 0): G's roll moment is positive, so -G pushes phi back.
        let g = restoring(176.58, 177.58, 0.01, 0.2, 0.0);
        assert!(g[3] > 0.0);
        // Slightly buoyant: net vertical force -G[2] is upward (negative z).
        assert!(-g[2] < 0.0);
    }
}

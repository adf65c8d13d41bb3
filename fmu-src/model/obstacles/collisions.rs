//! The vehicle's clearance to the spheres and the collision outputs it drives (INTERFACE.md "Obstacles and sonar").

use super::Sphere;
use nalgebra::Vector3;

/// `collision.clearance` with no obstacle (INTERFACE.md), m; a real sphere never reads it.
pub const NO_OBSTACLE: f64 = 1e6;

/// Distance from the vehicle's safety sphere (radius `safety` around `p`) to the nearest obstacle surface: negative
/// inside a safety zone, uncapped, [`NO_OBSTACLE`] only with no obstacle.
pub fn clearance(p: &Vector3<f64>, spheres: &[Sphere], safety: f64) -> f64 {
    if spheres.is_empty() {
        return NO_OBSTACLE;
    }
    let nearest = spheres
        .iter()
        .map(|s| distance(p, &s.centre) - s.radius - safety)
        .fold(f64::INFINITY, f64::min);
    // A sphere exactly that far would read as none: one ulp (1.2e-10 m) farther says that there is one.
    if nearest == NO_OBSTACLE {
        f64::from_bits(NO_OBSTACLE.to_bits() + 1)
    } else {
        nearest
    }
}

/// |p - c| without overflow: the plain norm (the spheres' bounds keep it finite unless the vehicle itself is
/// beyond 1e154 m), else the norm of the difference scaled by its largest component.
fn distance(p: &Vector3<f64>, c: &Vector3<f64>) -> f64 {
    let d = p - c;
    let norm = d.norm();
    if norm.is_finite() {
        return norm;
    }
    let scale = d.amax();
    scale * (d / scale).norm()
}

/// The collision outputs since reset (INTERFACE.md): whether the vehicle has been within a safety zone, how many
/// times it entered their union (starting inside counts one), the clearance now and the least one. The caller
/// updates it at the end of every internal integration step.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Collisions {
    pub occurred: bool,
    pub count: u32,
    pub inside: bool,
    pub clearance: f64,
    pub clearance_min: f64,
}

impl Collisions {
    /// At the initial pose, with its clearance.
    pub fn start(clearance: f64) -> Collisions {
        let inside = clearance <= 0.0;
        Collisions {
            occurred: inside,
            count: u32::from(inside),
            inside,
            clearance,
            clearance_min: clearance,
        }
    }

    /// After an internal step that ended at this clearance.
    pub fn update(&mut self, clearance: f64) {
        let inside = clearance <= 0.0;
        if inside && !self.inside {
            self.count += 1;
        }
        self.occurred |= inside;
        self.inside = inside;
        self.clearance = clearance;
        self.clearance_min = self.clearance_min.min(clearance);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn collisions_latch_count_entries_and_keep_the_least_clearance() {
        let mut c = Collisions::start(2.0);
        assert!(!c.occurred && c.count == 0);
        for (clearance, occurred, count) in [
            (0.5, false, 0),
            (0.0, true, 1), // touching the safety sphere is a collision
            (-0.3, true, 1),
            (0.4, true, 1), // out again: it latches
            (-0.1, true, 2),
        ] {
            c.update(clearance);
            assert_eq!(
                (c.occurred, c.count, c.clearance),
                (occurred, count, clearance)
            );
        }
        assert_eq!(c.clearance_min, -0.3);
        let inside = Collisions::start(-1.0);
        assert!(inside.occurred && inside.count == 1 && inside.clearance_min == -1.0);
    }

    #[test]
    fn clearance_is_the_gap_between_the_safety_sphere_and_the_nearest_surface() {
        let scene = [
            Sphere::new(10.0, 0.0, 0.0, 4.0),
            Sphere::new(0.0, -20.0, 0.0, 1.0),
        ];
        assert!((clearance(&Vector3::zeros(), &scene, 1.0) - 5.0).abs() < 1e-12);
        assert!((clearance(&Vector3::new(6.5, 0.0, 0.0), &scene, 1.0) + 1.5).abs() < 1e-12);
        assert_eq!(clearance(&Vector3::zeros(), &[], 1.0), NO_OBSTACLE);
    }

    #[test]
    fn a_real_sphere_never_reads_as_none_and_far_distances_do_not_overflow() {
        // Farther than the no-obstacle value: uncapped (this read 1e6 when the fold started there).
        let far = [Sphere::new(2e6, 0.0, 0.0, 1.0)];
        assert_eq!(clearance(&Vector3::zeros(), &far, 1.0), 2e6 - 2.0);
        // Exactly that far: one ulp more, never the sentinel.
        let exact = [Sphere::new(1e6 + 2.0, 0.0, 0.0, 1.0)];
        let c = clearance(&Vector3::zeros(), &exact, 1.0);
        assert!(c > NO_OBSTACLE && c - NO_OBSTACLE < 1e-9, "{c}");
        // A vehicle beyond the squares' range: the true distance, not infinity.
        let p = Vector3::new(1e200, 1e200, 0.0);
        let c = clearance(&p, &[Sphere::new(0.0, 0.0, 0.0, 1.0)], 1.0);
        assert!((c / (1e200 * 2f64.sqrt()) - 1.0).abs() < 1e-12, "{c}");
    }
}

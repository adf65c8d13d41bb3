//! The classical avoidance rule (INTERFACE.md `avoidance.*`): a gap-seeking rule on the sonar's readings that
//! bends the line-of-sight targets the autopilots follow, in the manner of the vector field histogram (Borenstein and
//! Koren, "The vector field histogram - fast obstacle avoidance for mobile robots", IEEE Trans. Robotics and
//! Automation 7(3), 1991) and its three-dimensional form (Vanneste, Bellekens and Weyn, "3DVFH+: real-time
//! three-dimensional obstacle avoidance using an Octomap", MORSE 2014):
//!
//! 1. a ray is blocked when it sees an obstacle nearer than `distance` (closeness above `1 - distance/range`);
//! 2. every blocked ray blocks its neighbours within `margin` (the enlargement by the vehicle's size and a safety
//!    distance: a gap must be wider than the vehicle to count);
//! 3. if the ray nearest the line-of-sight direction (inside the fan) is free, the targets stay the path's;
//! 4. else the targets turn to the free ray nearest that direction (angular distance on the sphere of directions;
//!    ties to the smaller elevation change, then to starboard), by the fraction `gain` of the way;
//! 5. with no free ray, to the ray of the lowest closeness.
//!
//! Plain functions of the readings and the pose, held between sonar updates by the caller.

use super::gnc::ssa;
use super::sonar::{ray_angle, Sonar, RAYS, READINGS};

/// The rule's parameters.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Avoidance {
    /// Obstacles nearer than this along a ray block it (m).
    pub distance: f64,
    /// A blocked ray blocks the rays within this angle of it, horizontally and vertically (rad).
    pub margin: f64,
    /// The fraction of the way from the path's target to the free direction, in (0, 1].
    pub gain: f64,
}

/// The values tuned on the `colav` suite's train split and chosen on its validation split
/// (`policies/colav_classical.json`, written by `auv-fmu-gym tune-avoidance`: experiments/colav-classical); the FMU's
/// `avoidance.*` start values are the same numbers (a test holds the three equal).
impl Default for Avoidance {
    fn default() -> Self {
        Avoidance {
            distance: 10.386758695144339,
            margin: 1.244091636204726,
            gain: 0.7008295573352156,
        }
    }
}

/// Angular distance between two directions given by azimuth and elevation (the great-circle angle).
fn separation(a1: f64, e1: f64, a2: f64, e2: f64) -> f64 {
    let c = e1.sin() * e2.sin() + e1.cos() * e2.cos() * (a1 - a2).cos();
    c.clamp(-1.0, 1.0).acos()
}

impl Avoidance {
    /// The bent targets (course, elevation) for the path's `chi_los`, `upsilon_los`, from `readings` taken at
    /// heading `psi` and pitch `theta` by `sonar`; the path's targets when the way along them is free.
    pub fn bend(
        &self,
        sonar: &Sonar,
        readings: &[f64; READINGS],
        psi: f64,
        theta: f64,
        chi_los: f64,
        upsilon_los: f64,
    ) -> (f64, f64) {
        let threshold = 1.0 - self.distance / sonar.range;
        let h = |i: usize| ray_angle(i, sonar.span_horizontal);
        let v = |j: usize| ray_angle(j, sonar.span_vertical);
        let reach_h =
            (self.margin * (RAYS - 1) as f64 / sonar.span_horizontal + 1e-9).floor() as usize;
        let reach_v =
            (self.margin * (RAYS - 1) as f64 / sonar.span_vertical + 1e-9).floor() as usize;
        let mut blocked = [false; READINGS];
        for j in 0..RAYS {
            for i in 0..RAYS {
                if readings[RAYS * j + i] > threshold {
                    for jj in j.saturating_sub(reach_v)..(j + reach_v + 1).min(RAYS) {
                        for ii in i.saturating_sub(reach_h)..(i + reach_h + 1).min(RAYS) {
                            blocked[RAYS * jj + ii] = true;
                        }
                    }
                }
            }
        }
        // the path's direction in the fan's angles, and the ray nearest it
        let (h_los, v_los) = (ssa(chi_los - psi), upsilon_los - theta);
        let nearest = |x: f64, span: f64| {
            let k = ((x + 0.5 * span) * (RAYS - 1) as f64 / span).round();
            k.clamp(0.0, (RAYS - 1) as f64) as usize
        };
        let (i_los, j_los) = (
            nearest(h_los, sonar.span_horizontal),
            nearest(v_los, sonar.span_vertical),
        );
        if !blocked[RAYS * j_los + i_los] {
            return (chi_los, upsilon_los);
        }
        let target = (0..READINGS)
            .filter(|k| !blocked[*k])
            .map(|k| {
                let (i, j) = (k % RAYS, k / RAYS);
                // compared to 1e-9 rad: mirrored rays are equally far up to rounding, and a tie is a tie
                let key = (
                    (separation(h(i), v(j), h_los, v_los) * 1e9).round(),
                    ((v(j) - v_los).abs() * 1e9).round(),
                    -h(i),
                );
                (key, k)
            })
            .min_by(|a, b| a.0.partial_cmp(&b.0).expect("finite angles"))
            .map(|(_, k)| k)
            .unwrap_or_else(|| {
                (0..READINGS)
                    .min_by(|a, b| readings[*a].total_cmp(&readings[*b]))
                    .expect("the grid is not empty")
            });
        let (chi_free, upsilon_free) = (psi + h(target % RAYS), theta + v(target / RAYS));
        (
            chi_los + self.gain * ssa(chi_free - chi_los),
            upsilon_los + self.gain * (upsilon_free - upsilon_los),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::obstacles::Sphere;
    use nalgebra::Vector3;

    fn readings(spheres: &[Sphere], psi: f64, theta: f64) -> [f64; READINGS] {
        let mut out = [0.0; READINGS];
        Sonar::default().read(&Vector3::zeros(), psi, theta, spheres, &mut out);
        out
    }

    fn sphere(x: f64, y: f64, z: f64, r: f64) -> Sphere {
        Sphere {
            centre: Vector3::new(x, y, z),
            radius: r,
        }
    }

    /// The rule of these tests, whatever the defaults.
    fn rule() -> Avoidance {
        Avoidance {
            distance: 15.0,
            margin: 15f64.to_radians(),
            gain: 1.0,
        }
    }

    fn bend(spheres: &[Sphere], chi: f64, upsilon: f64) -> (f64, f64) {
        rule().bend(
            &Sonar::default(),
            &readings(spheres, 0.0, 0.0),
            0.0,
            0.0,
            chi,
            upsilon,
        )
    }

    #[test]
    fn a_free_way_leaves_the_targets_as_they_are() {
        assert_eq!(bend(&[], 0.2, -0.1), (0.2, -0.1));
        // an obstacle beyond the distance, and one off to the side
        assert_eq!(bend(&[sphere(22.0, 0.0, 0.0, 2.0)], 0.0, 0.0), (0.0, 0.0));
        assert_eq!(bend(&[sphere(8.0, -8.0, 0.0, 2.0)], 0.0, 0.0), (0.0, 0.0));
    }

    #[test]
    fn an_obstacle_on_the_way_turns_the_targets_away_from_it() {
        // slightly to port of the path's direction: the way out is to starboard
        let (chi, upsilon) = bend(&[sphere(10.0, -1.5, 0.0, 3.0)], 0.0, 0.0);
        assert!(chi > 0.2, "{chi}");
        assert!(upsilon.abs() < 1e-12, "{upsilon}");
        // slightly below: the way out is up (elevation positive, z decreasing in NED)
        let (chi, upsilon) = bend(&[sphere(10.0, 0.0, 1.5, 3.0)], 0.0, 0.0);
        assert!(chi.abs() < 1e-12 && upsilon > 0.2, "{chi} {upsilon}");
        // dead ahead: a side is chosen (starboard on a tie), never straight on
        let (chi, upsilon) = bend(&[sphere(10.0, 0.0, 0.0, 3.0)], 0.0, 0.0);
        assert!(chi > 0.2 && upsilon.abs() < 1e-12, "{chi} {upsilon}");
        // a horizontal wall (the fixed scenario's, seen from 30 m before it): over or under it
        let wall: Vec<Sphere> = (0..7)
            .map(|k| sphere(12.0, -30.0 + 10.0 * k as f64, 0.0, 5.0))
            .collect();
        let (chi, upsilon) = bend(&wall, 0.0, 0.0);
        assert!(upsilon.abs() > 0.2, "{chi} {upsilon}");
    }

    #[test]
    fn the_gain_takes_part_of_the_way_and_the_heading_turns_the_fan() {
        let half_way = Avoidance {
            gain: 0.5,
            ..rule()
        };
        let scene = [sphere(10.0, -1.5, 0.0, 3.0)];
        let full = bend(&scene, 0.0, 0.0);
        let half = half_way.bend(
            &Sonar::default(),
            &readings(&scene, 0.0, 0.0),
            0.0,
            0.0,
            0.0,
            0.0,
        );
        assert!((half.0 - 0.5 * full.0).abs() < 1e-12);
        // the same scene turned by the heading: the same bend, turned
        let psi: f64 = 1.0;
        let turned = [sphere(
            10.0 * psi.cos() + 1.5 * psi.sin(),
            10.0 * psi.sin() - 1.5 * psi.cos(),
            0.0,
            3.0,
        )];
        let (chi, _) = rule().bend(
            &Sonar::default(),
            &readings(&turned, psi, 0.0),
            psi,
            0.0,
            psi,
            0.0,
        );
        assert!((chi - psi - full.0).abs() < 1e-9, "{chi}");
    }
}

//! Serret-Frenet tracking errors, line-of-sight targets and the vehicle's course (MODEL.md §6).

use super::gnc::rzyx;
use super::path::Path;
use nalgebra::Vector3;

/// Below this ground speed (m/s) course and elevation are undefined and taken from the attitude.
const REST_SPEED: f64 = 1e-6;

/// Everything guidance says about one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Guidance {
    /// 0-based active segment.
    pub segment: usize,
    pub s: f64,
    /// Cross-track and vertical-track errors, m.
    pub e: f64,
    pub h: f64,
    /// Course and elevation of the vehicle over ground, and their line-of-sight targets.
    pub chi: f64,
    pub upsilon: f64,
    pub chi_d: f64,
    pub upsilon_d: f64,
}

impl Guidance {
    /// Guidance for position `p`, attitude `(theta, psi)` and ground velocity `p_dot`, look-ahead `delta`.
    pub fn evaluate(
        path: &Path,
        p: &Vector3<f64>,
        theta: f64,
        psi: f64,
        p_dot: &Vector3<f64>,
        delta: f64,
    ) -> Guidance {
        let c = path.closest(p);
        let chi_p = path.azimuth(c.segment);
        let upsilon_p = path.elevation(c.segment);
        let err = rzyx(0.0, upsilon_p, chi_p).transpose() * (p - c.point);
        let (e, h) = (err.y, err.z);
        let horizontal = p_dot.x.hypot(p_dot.y);
        let chi = if horizontal < REST_SPEED {
            psi
        } else {
            p_dot.y.atan2(p_dot.x)
        };
        let upsilon = if p_dot.norm() < REST_SPEED {
            theta
        } else {
            (-p_dot.z).atan2(horizontal)
        };
        Guidance {
            segment: c.segment,
            s: c.s,
            e,
            h,
            chi,
            upsilon,
            chi_d: chi_p + (-e).atan2(delta),
            upsilon_d: upsilon_p + h.atan2(e.hypot(delta)),
        }
    }

    /// Path complete: within 0.5 m of the end in arc length, or within 1 m of the last waypoint while on the last
    /// segment.
    pub fn at_end(&self, path: &Path, p: &Vector3<f64>) -> bool {
        end_reached(path, self.s, self.segment, p)
    }
}

/// The path-complete test for a closest point at arc length `s` on `segment`, vehicle at `p`.
pub fn end_reached(path: &Path, s: f64, segment: usize, p: &Vector3<f64>) -> bool {
    let last = path.waypoints()[path.waypoints().len() - 1];
    (s - path.length()).abs() <= 0.5 || (segment + 1 == path.segments() && (p - last).norm() <= 1.0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::FRAC_PI_2;

    fn eval(path: &Path, p: Vector3<f64>, v: Vector3<f64>) -> Guidance {
        Guidance::evaluate(path, &p, 0.0, 0.0, &v, 3.0)
    }

    #[test]
    fn errors_have_the_serret_frenet_signs() {
        let north = Path::parse("0,0,0; 100,0,0").unwrap();
        // East of a northbound path: positive cross-track error; the LOS steers back west (chi_d < 0).
        let g = eval(
            &north,
            Vector3::new(10.0, 2.0, 0.0),
            Vector3::new(1.0, 0.0, 0.0),
        );
        assert!((g.e - 2.0).abs() < 1e-12 && g.h.abs() < 1e-12);
        assert!((g.chi_d - (-2.0f64).atan2(3.0)).abs() < 1e-12);
        assert!((g.s - 10.0).abs() < 1e-12);
        // Below the path (z > 0): positive vertical error; the LOS climbs (upsilon_d > 0).
        let g = eval(
            &north,
            Vector3::new(10.0, 0.0, 4.0),
            Vector3::new(1.0, 0.0, 0.0),
        );
        assert!((g.h - 4.0).abs() < 1e-12 && g.upsilon_d > 0.0);
        assert!((g.upsilon_d - 4.0f64.atan2(3.0)).abs() < 1e-12);
        // A path heading east: a vehicle north of it is to its left, negative e.
        let east = Path::parse("0,0,0; 0,100,0").unwrap();
        let g = eval(
            &east,
            Vector3::new(3.0, 10.0, 0.0),
            Vector3::new(0.0, 1.0, 0.0),
        );
        assert!((g.e + 3.0).abs() < 1e-12);
        assert!((g.chi - FRAC_PI_2).abs() < 1e-12);
    }

    #[test]
    fn climbing_path_gives_positive_elevation() {
        let up = Path::parse("0,0,0; 10,0,-10").unwrap();
        assert!((up.elevation(0) - std::f64::consts::FRAC_PI_4).abs() < 1e-12);
        let g = eval(
            &up,
            Vector3::new(5.0, 0.0, -5.0),
            Vector3::new(1.0, 0.0, -1.0),
        );
        assert!(g.e.abs() < 1e-12 && g.h.abs() < 1e-12);
        assert!((g.upsilon - std::f64::consts::FRAC_PI_4).abs() < 1e-12);
    }

    #[test]
    fn at_rest_course_and_elevation_come_from_the_attitude() {
        let p = Path::test_path();
        let g = Guidance::evaluate(&p, &Vector3::zeros(), 0.2, -0.7, &Vector3::zeros(), 3.0);
        assert_eq!((g.chi, g.upsilon), (-0.7, 0.2));
        // Moving straight down: course from psi, elevation from the velocity.
        let g = Guidance::evaluate(
            &p,
            &Vector3::zeros(),
            0.2,
            -0.7,
            &Vector3::new(0.0, 0.0, 1.0),
            3.0,
        );
        assert_eq!(g.chi, -0.7);
        assert!((g.upsilon + FRAC_PI_2).abs() < 1e-12);
    }

    #[test]
    fn path_end_is_detected() {
        let p = Path::parse("0,0,0; 10,0,0; 20,0,0").unwrap();
        let at = |x: f64, y: f64| {
            let q = Vector3::new(x, y, 0.0);
            eval(&p, q, Vector3::x()).at_end(&p, &q)
        };
        assert!(!at(15.0, 0.0));
        assert!(at(19.6, 0.0));
        assert!(at(19.0, 0.9) || at(19.6, 0.9));
        assert!(at(20.4, 0.0));
        assert!(!at(10.0, 0.0));
    }
}

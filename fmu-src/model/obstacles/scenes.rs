//! The fixed scenes of the `colav` suite (configs/scenarios.toml holds their spheres, which
//! `cargo run --release --example colav_scenes` prints and a test checks): the authors' walls and dead ends and the
//! sphere on the test path. Used by the example, the benches and the tests; the FMU itself takes spheres only
//! through `obstacles`.

use super::Sphere;
use crate::model::path::Path;
use nalgebra::Vector3;

/// The authors' dead end (MODEL.md section 11): spheres of `radius` centred at
/// `(30 + 25 cos a cos b, 25 cos a sin b, -25 sin a)` for `a`, `b` each over 10 evenly spaced angles in [-90, 90]
/// degrees, a cup opening toward the start; the 100 centres hold 82 distinct ones (ten coincide at each pole), and
/// those are returned, in the authors' order of first appearance. Their radius is `25 (20 pi/180) / 2`; the closed
/// dead end's is 5.5 m.
pub fn dead_end(radius: f64) -> Vec<Sphere> {
    let angle = |k: usize| (-90.0 + 20.0 * k as f64).to_radians();
    let mut spheres: Vec<Sphere> = Vec::new();
    for ka in 0..10 {
        for kb in 0..10 {
            let (a, b) = (angle(ka), angle(kb));
            let centre = Vector3::new(
                30.0 + 25.0 * a.cos() * b.cos(),
                25.0 * a.cos() * b.sin(),
                -25.0 * a.sin(),
            );
            if spheres.iter().all(|s| (s.centre - centre).norm() > 1e-9) {
                spheres.push(Sphere { centre, radius });
            }
        }
    }
    spheres
}

/// The radius of the authors' dead-end spheres, `25 (20 pi/180) / 2` (about 4.36 m).
pub fn dead_end_radius() -> f64 {
    25.0 * 20f64.to_radians() / 2.0
}

/// The path of the walls and the dead ends: 100 m north from the origin in two segments.
pub const STRAIGHT_PATH: &str = "0,0,0; 50,0,0; 100,0,0";

/// A sphere of radius 10 m centred on `path` at half its length (`test-sphere` on the test path).
pub fn sphere_at_half(path: &Path) -> Sphere {
    Sphere {
        centre: path.point_at(0.5 * path.length()),
        radius: 10.0,
    }
}

/// The authors' wall across [`STRAIGHT_PATH`] at 50 m: 7 spheres of radius 5 m, 10 m apart, from -30 m to 30 m
/// east (`horizontal`) or from 30 m up to 30 m down (`vertical`, turned upright).
pub fn wall(upright: bool) -> Vec<Sphere> {
    (0..7)
        .map(|k| {
            let offset = -30.0 + 10.0 * k as f64;
            let centre = if upright {
                Vector3::new(50.0, 0.0, offset)
            } else {
                Vector3::new(50.0, offset, 0.0)
            };
            Sphere {
                centre,
                radius: 5.0,
            }
        })
        .collect()
}

/// The fixed scenarios of the `colav` suite (configs/scenarios.toml): `(name, path, spheres)`, the path `None`
/// for the FMU's test path.
pub fn fixed_scenes() -> Vec<(&'static str, Option<&'static str>, Vec<Sphere>)> {
    let test = Path::test_path();
    vec![
        ("test-sphere", None, vec![sphere_at_half(&test)]),
        ("test-sphere-current", None, vec![sphere_at_half(&test)]),
        ("horizontal", Some(STRAIGHT_PATH), wall(false)),
        ("vertical", Some(STRAIGHT_PATH), wall(true)),
        ("deadend", Some(STRAIGHT_PATH), dead_end(dead_end_radius())),
        ("deadend-closed", Some(STRAIGHT_PATH), dead_end(5.5)),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_dead_end_is_a_cup_of_82_spheres_opening_toward_the_start() {
        let cup = dead_end(dead_end_radius());
        assert_eq!(cup.len(), 82);
        assert!((dead_end_radius() - 4.3633).abs() < 1e-4);
        for s in &cup {
            assert!(((s.centre - Vector3::new(30.0, 0.0, 0.0)).norm() - 25.0).abs() < 1e-9);
            assert!(s.centre.x >= 30.0 - 1e-9, "the open side faces the start");
        }
    }
}

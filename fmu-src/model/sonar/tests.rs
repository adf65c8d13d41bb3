//! The sonar against every ray tried on every sphere, against the authors' march, and in the scenes it meets.

use super::*;
use crate::model::obstacles::scenes::dead_end;
use rand::{Rng, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;

fn read(p: Vector3<f64>, psi: f64, theta: f64, spheres: &[Sphere]) -> [f64; READINGS] {
    let mut out = [0.0; READINGS];
    Sonar::default().read(&p, psi, theta, spheres, &mut out);
    out
}

/// Every ray against every sphere, no culling: what the culled read must equal.
fn brute(p: Vector3<f64>, psi: f64, theta: f64, spheres: &[Sphere]) -> [f64; READINGS] {
    let sonar = Sonar::default();
    let mut out = [0.0f64; READINGS];
    for j in 0..RAYS {
        for i in 0..RAYS {
            let d = direction(
                psi + ray_angle(i, sonar.span_horizontal),
                theta + ray_angle(j, sonar.span_vertical),
            );
            for s in spheres {
                if let Some(t) = hit(&p, &d, s) {
                    if t <= sonar.range {
                        out[RAYS * j + i] = out[RAYS * j + i].max(1.0 - t / sonar.range);
                    }
                }
            }
        }
    }
    out
}

/// 1 to `most - 1` spheres centred within `extent` of the origin per axis, radii in `radii`.
fn scene(rng: &mut Xoshiro256PlusPlus, most: usize, extent: f64, radii: Range<f64>) -> Vec<Sphere> {
    (0..rng.gen_range(1..most))
        .map(|_| {
            let mut c = || rng.gen_range(-extent..extent);
            let centre = Vector3::new(c(), c(), c());
            Sphere {
                centre,
                radius: rng.gen_range(radii.clone()),
            }
        })
        .collect()
}

const CENTRE: usize = RAYS * 7 + 7;

#[test]
fn a_sphere_dead_ahead_reads_one_minus_its_distance_over_the_range_in_the_centre_ray() {
    for d in [0.5, 3.0, 12.5, 24.0] {
        let out = read(
            Vector3::zeros(),
            0.0,
            0.0,
            &[Sphere::new(d + 2.0, 0.0, 0.0, 2.0)],
        );
        assert!(
            (out[CENTRE] - (1.0 - d / 25.0)).abs() < 1e-12,
            "{d}: {}",
            out[CENTRE]
        );
    }
    // beyond the range: nothing
    assert!(read(
        Vector3::zeros(),
        0.0,
        0.0,
        &[Sphere::new(28.0, 0.0, 0.0, 2.0)]
    )
    .iter()
    .all(|c| *c == 0.0));
    // inside a sphere: every ray reads 1
    assert!(read(
        Vector3::zeros(),
        0.3,
        0.1,
        &[Sphere::new(1.0, 1.0, 0.0, 3.0)]
    )
    .iter()
    .all(|c| *c == 1.0));
    // behind the vehicle: nothing
    assert!(read(
        Vector3::zeros(),
        0.0,
        0.0,
        &[Sphere::new(-8.0, 0.0, 0.0, 2.0)]
    )
    .iter()
    .all(|c| *c == 0.0));
}

/// (mean row, mean column) of the returns, weighted by closeness.
fn centroid(out: &[f64; READINGS]) -> (f64, f64) {
    let (mut w, mut row, mut col) = (0.0, 0.0, 0.0);
    for (k, c) in out.iter().enumerate() {
        w += c;
        row += c * (k / RAYS) as f64;
        col += c * (k % RAYS) as f64;
    }
    assert!(w > 0.0, "no return");
    (row / w, col / w)
}

#[test]
fn pitching_up_moves_returns_to_lower_rows_and_turning_to_starboard_to_port_columns() {
    let scene = [Sphere::new(15.0, 0.0, 0.0, 3.0)];
    let (row0, col0) = centroid(&read(Vector3::zeros(), 0.0, 0.0, &scene));
    assert!((row0 - 7.0).abs() < 1e-9 && (col0 - 7.0).abs() < 1e-9);
    let (row_up, _) = centroid(&read(Vector3::zeros(), 0.0, 0.3, &scene));
    assert!(row_up < row0 - 1.0, "{row_up}");
    let (_, col_starboard) = centroid(&read(Vector3::zeros(), 0.3, 0.0, &scene));
    assert!(col_starboard < col0 - 1.0, "{col_starboard}");
    // a sphere above the vehicle (z negative, NED) is seen in the upper rows, one to starboard in the right columns
    let (row_above, _) = centroid(&read(
        Vector3::zeros(),
        0.0,
        0.0,
        &[Sphere::new(12.0, 0.0, -8.0, 3.0)],
    ));
    assert!(row_above > 9.0, "{row_above}");
    let (_, col_right) = centroid(&read(
        Vector3::zeros(),
        0.0,
        0.0,
        &[Sphere::new(12.0, 8.0, 0.0, 3.0)],
    ));
    assert!(col_right > 9.0, "{col_right}");
}

#[test]
fn the_culled_read_equals_every_ray_against_every_sphere_on_random_scenes() {
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(7);
    let (mut returns, mut tests, mut brute_tests) = (0, 0, 0);
    for _ in 0..400 {
        let p = Vector3::new(
            rng.gen_range(-5.0..5.0),
            rng.gen_range(-5.0..5.0),
            rng.gen_range(-5.0..5.0),
        );
        let psi = rng.gen_range(-4.0..4.0);
        let theta = rng.gen_range(-1.4..1.4); // beyond the culling's +-20 degrees too
        let scene = scene(&mut rng, 12, 40.0, 0.3..10.0);
        let (got, want) = (read(p, psi, theta, &scene), brute(p, psi, theta, &scene));
        assert_eq!(got, want);
        let mut out = [0.0; READINGS];
        tests += Sonar::default().read(&p, psi, theta, &scene, &mut out);
        brute_tests += READINGS * scene.len();
        returns += got.iter().filter(|c| **c > 0.0).count();
    }
    assert!(returns > 1000, "{returns}");
    assert!(
        tests * 5 < brute_tests,
        "{tests} of {brute_tests} ray-sphere tests"
    );
}

/// The authors' sonar: each ray marched in steps of `step` metres up to the range, the first sample inside a
/// sphere read as `1 - t/range`.
fn march(p: Vector3<f64>, psi: f64, theta: f64, spheres: &[Sphere], step: f64) -> [f64; READINGS] {
    let sonar = Sonar::default();
    let mut out = [0.0f64; READINGS];
    let samples = (sonar.range / step).round() as usize;
    for j in 0..RAYS {
        for i in 0..RAYS {
            let d = direction(
                psi + ray_angle(i, sonar.span_horizontal),
                theta + ray_angle(j, sonar.span_vertical),
            );
            let first = (0..=samples).map(|k| k as f64 * step).find(|t| {
                let q = p + d * *t;
                spheres.iter().any(|s| (q - s.centre).norm() <= s.radius)
            });
            if let Some(t) = first {
                out[RAYS * j + i] = 1.0 - t / sonar.range;
            }
        }
    }
    out
}

#[test]
fn the_authors_march_reads_at_most_one_step_lower_and_a_fine_march_agrees() {
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(11);
    let (mut hits, mut misses) = (0, 0);
    for _ in 0..100 {
        let p = Vector3::new(
            rng.gen_range(-3.0..3.0),
            rng.gen_range(-3.0..3.0),
            rng.gen_range(-3.0..3.0),
        );
        let (psi, theta) = (rng.gen_range(-3.0..3.0), rng.gen_range(-0.5..0.5));
        let scene = scene(&mut rng, 6, 25.0, 2.0..8.0);
        let exact = read(p, psi, theta, &scene);
        let coarse = march(p, psi, theta, &scene, 1.0);
        let fine = march(p, psi, theta, &scene, 0.01);
        for k in 0..READINGS {
            if coarse[k] > 0.0 && coarse[k] < 1.0 {
                // the march's first sample inside lies at most one step past the surface the exact ray meets,
                // unless the nearest chord is shorter than a step (then a later sphere's, further on)
                let gap = exact[k] - coarse[k];
                assert!(
                    gap >= -1e-12,
                    "the march cannot read nearer than the surface: {gap}"
                );
                if gap <= 1.0 / 25.0 + 1e-12 {
                    hits += 1;
                } else {
                    assert!(
                        (exact[k] - fine[k]).abs() <= 0.01 / 25.0 + 1e-12,
                        "a grazing chord missed"
                    );
                }
            } else if coarse[k] == 0.0 {
                misses += 1;
                // where the 1 m march misses, the exact ray either misses or grazes a chord a 0.01 m march finds
                assert!(
                    (exact[k] - fine[k]).abs() <= 0.01 / 25.0 + 1e-12,
                    "ray {k}: {} {}",
                    exact[k],
                    fine[k]
                );
            }
        }
    }
    assert!(hits > 500 && misses > 500, "{hits} {misses}");
}

#[test]
fn inside_the_closed_dead_end_most_rays_return_but_the_centre_one_leaves_through_the_gap() {
    // from inside the closed cup, looking at its bottom: most rays return, but the centre ray leaves through
    // the gap on the axis, 6.1 m from the four nearest centres (the 0.6 m left by the 5.5 m spheres)
    let mut out = [0.0; READINGS];
    let closed = dead_end(5.5);
    let p = Vector3::new(25.0, 0.0, 0.0);
    Sonar::default().read(&p, 0.0, 0.0, &closed, &mut out);
    let returns = out.iter().filter(|c| **c > 0.0).count();
    assert!(returns > 150, "{returns}");
    assert_eq!(out[CENTRE], 0.0);
    let axis = Vector3::new(55.0, 0.0, 0.0);
    let gap = closed
        .iter()
        .map(|s| (s.centre - axis).norm())
        .fold(f64::INFINITY, f64::min);
    assert!((gap - 6.1).abs() < 0.05, "{gap}");
}

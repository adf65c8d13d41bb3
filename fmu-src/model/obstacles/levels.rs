//! The levels of `obstacle.level` (MODEL.md section 11): spheres drawn on a path from a seed of their own stream.

use super::{ObstacleError, Sphere};
use crate::model::path::Path;
use rand::{Rng, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;

/// The drawn levels of `obstacle.level` (MODEL.md section 11), each adding to the one before.
/// Their integers and names are the model description's items of `obstacle.level`, which the policy runtime reads
/// (a test in `fmi/bindings.rs` holds the two equal).
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Level {
    None = 0,
    /// A sphere on the path at half its length, one more at a third unless it overlaps.
    Intermediate = 1,
    /// Then on-path spheres at arc lengths U(L/3, 2L/3) until there are 3.
    Proficient = 2,
    /// Then spheres off the path (a path point at U(L/3, 2L/3) plus up to `r + 10` m per axis) until there are 8.
    Advanced = 3,
}

impl Level {
    pub fn from_index(k: i32) -> Option<Level> {
        match k {
            0 => Some(Level::None),
            1 => Some(Level::Intermediate),
            2 => Some(Level::Proficient),
            3 => Some(Level::Advanced),
            _ => None,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Level::None => "none",
            Level::Intermediate => "intermediate",
            Level::Proficient => "proficient",
            Level::Advanced => "advanced",
        }
    }
}

/// The drawn spheres' radii, uniform in this range (m).
pub const RADIUS: (f64, f64) = (4.0, 10.0);
/// The gap a drawn sphere keeps to every other sphere and to the path's end, beyond the radii (m).
pub const GAP: f64 = 5.0;
/// An off-path sphere's offset per axis is uniform in `[-(r + OFFSET), r + OFFSET]` (m).
pub const OFFSET: f64 = 10.0;
/// Candidates a level may draw before it reports that it cannot place its spheres.
pub const TRIES: usize = 10_000;

/// The spheres `level` draws on `path` from `seed`, clear of the `given` ones. The stream is a xoshiro256++ seeded
/// with `seed` and moved on by one long jump (2^192 draws), so that a path and obstacles of the same seed draw
/// unrelated numbers. Draws, in order: intermediate, the radius of the sphere at L/2 (redrawn while it overlaps a
/// given sphere), then the radius at L/3; proficient and advanced, per candidate, the arc length, the radius and
/// (advanced) the offsets along x, y and z. A candidate that overlaps is dropped; a level that has not placed its
/// spheres after [`TRIES`] candidates is an error that names it.
pub fn draw(
    level: Level,
    seed: u64,
    path: &Path,
    given: &[Sphere],
) -> Result<Vec<Sphere>, ObstacleError> {
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed);
    rng.long_jump();
    let length = path.length();
    let end = *path.waypoints().last().expect("a path has waypoints");
    let mut drawn: Vec<Sphere> = Vec::new();
    let clear = |candidate: &Sphere, drawn: &[Sphere]| {
        (candidate.centre - end).norm() > candidate.radius + GAP
            && given
                .iter()
                .chain(drawn)
                .all(|o| (candidate.centre - o.centre).norm() > candidate.radius + o.radius + GAP)
    };
    let radius = |rng: &mut Xoshiro256PlusPlus| rng.gen_range(RADIUS.0..RADIUS.1);
    let failed = |placed: usize, wanted: usize| {
        ObstacleError(format!(
            "obstacle.level = {} ({}): {placed} of {wanted} spheres placed after {TRIES} draws; the path (length {length:.1} m) leaves no room clear of the path's end and of the {} given spheres",
            level as i32,
            level.name(),
            given.len()
        ))
    };
    if level == Level::None {
        return Ok(drawn);
    }
    let middle = path.point_at(0.5 * length);
    let first = (0..TRIES)
        .map(|_| Sphere {
            centre: middle,
            radius: radius(&mut rng),
        })
        .find(|s| clear(s, &drawn))
        .ok_or_else(|| failed(0, 1))?;
    drawn.push(first);
    let third = Sphere {
        centre: path.point_at(length / 3.0),
        radius: radius(&mut rng),
    };
    if clear(&third, &drawn) {
        drawn.push(third);
    }
    let wanted = match level {
        Level::Proficient => 3,
        Level::Advanced => 8,
        _ => return Ok(drawn),
    };
    let mut tries = 0;
    while drawn.len() < wanted {
        if tries == TRIES {
            return Err(failed(drawn.len(), wanted));
        }
        tries += 1;
        // on the path until there are 3; off it from then on (advanced)
        let s = rng.gen_range(length / 3.0..2.0 * length / 3.0);
        let r = radius(&mut rng);
        let mut centre = path.point_at(s);
        if drawn.len() >= 3 {
            let reach = r + OFFSET;
            for k in 0..3 {
                centre[k] += rng.gen_range(-reach..=reach);
            }
        }
        let candidate = Sphere { centre, radius: r };
        if clear(&candidate, &drawn) {
            drawn.push(candidate);
        }
    }
    Ok(drawn)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector3;

    /// Every rule of section 11 over many paths and seeds, with and without given spheres.
    #[test]
    fn drawn_levels_obey_every_rule() {
        let mut counts = [[0usize; 9]; 4]; // [level][spheres drawn]
        for seed in 0..300u64 {
            let path = Path::random_colav(seed, 7);
            let (length, end) = (path.length(), *path.waypoints().last().unwrap());
            let given = if seed % 3 == 0 {
                vec![Sphere::new(end.x - 30.0, end.y, end.z, 3.0)]
            } else {
                vec![]
            };
            let mut previous: Vec<Sphere> = vec![];
            for level in [
                Level::None,
                Level::Intermediate,
                Level::Proficient,
                Level::Advanced,
            ] {
                let drawn = draw(level, seed, &path, &given).unwrap();
                assert_eq!(
                    drawn,
                    draw(level, seed, &path, &given).unwrap(),
                    "reproducible"
                );
                counts[level as usize][drawn.len()] += 1;
                // each level adds to the one before (the same stream: the same first spheres)
                assert_eq!(
                    drawn[..previous.len()],
                    previous[..],
                    "seed {seed} {level:?}"
                );
                match level {
                    Level::None => assert!(drawn.is_empty()),
                    Level::Intermediate => assert!((1..=2).contains(&drawn.len())),
                    Level::Proficient => assert_eq!(drawn.len(), 3),
                    Level::Advanced => assert_eq!(drawn.len(), 8),
                }
                for (k, s) in drawn.iter().enumerate() {
                    assert!(s.radius >= RADIUS.0 && s.radius < RADIUS.1);
                    assert!((s.centre - end).norm() > s.radius + GAP);
                    for o in given.iter().chain(&drawn[..k]) {
                        assert!((s.centre - o.centre).norm() > s.radius + o.radius + GAP);
                    }
                    let on = path.closest(&s.centre);
                    let off = s.centre - path.point_at(on.s);
                    if k == 0 {
                        assert!((s.centre - path.point_at(0.5 * length)).norm() < 1e-9);
                    } else if k < 3 {
                        assert!(off.norm() < 1e-9, "on the path");
                        assert!(on.s >= length / 3.0 - 1e-9 && on.s <= 2.0 * length / 3.0 + 1e-9);
                    } else {
                        // within r + 10 per axis of some path point of the middle third: of its own, at least
                        // within sqrt(3) (r + 10) of the path
                        assert!(off.norm() <= 3f64.sqrt() * (s.radius + OFFSET) + 1e-9);
                    }
                }
                previous = drawn;
            }
        }
        // on 300 m paths the spheres at L/2 and L/3 never overlap: intermediate is always 2
        assert_eq!(counts[1][2], 300, "{counts:?}");
        // the second one is dropped when it would overlap a given sphere
        let path = Path::random_colav(2, 7);
        let near = [Sphere {
            centre: path.point_at(path.length() / 3.0) + Vector3::new(0.0, 3.0, 0.0),
            radius: 1.0,
        }];
        assert_eq!(draw(Level::Intermediate, 2, &path, &near).unwrap().len(), 1);
        // a path whose middle is taken by a given sphere: the level says it cannot place its spheres
        let path = Path::random_colav(1, 7);
        let blocked = [Sphere {
            centre: path.point_at(0.5 * path.length()),
            radius: 200.0,
        }];
        let err = draw(Level::Proficient, 1, &path, &blocked).unwrap_err().0;
        assert!(
            err.starts_with("obstacle.level = 2 (proficient): 0 of 1 spheres placed"),
            "{err}"
        );
        // the stream is not the path's: the same seed draws other numbers
        let mut path_rng = Xoshiro256PlusPlus::seed_from_u64(5);
        let first_path_draw: f64 = path_rng.gen_range(RADIUS.0..RADIUS.1);
        let spheres = draw(Level::Intermediate, 5, &Path::random_colav(5, 7), &[]).unwrap();
        assert_ne!(spheres[0].radius, first_path_draw);
    }
}

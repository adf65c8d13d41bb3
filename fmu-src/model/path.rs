//! The waypoint path (MODEL.md §6): parsing, the random generator, the test path and closest-point geometry.

use nalgebra::Vector3;
use rand::{Rng, SeedableRng};
use rand_distr::{Distribution, Normal};
use rand_xoshiro::Xoshiro256PlusPlus;
use std::fmt;

/// The authors' test path, 157.85 m.
pub const TEST_PATH: &str = "0,0,0; 50,15,5; 80,5,-5; 120,10,0; 150,0,0";

/// Straight segments between waypoints, with their lengths and angles precomputed. It is saved as its
/// waypoints alone and rebuilt (and so checked) on loading.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(try_from = "Vec<Vector3<f64>>", into = "Vec<Vector3<f64>>")]
pub struct Path {
    waypoints: Vec<Vector3<f64>>,
    lengths: Vec<f64>,
    /// Arc length at the start of each segment.
    starts: Vec<f64>,
    /// Azimuth `chi_p` and elevation `upsilon_p` of each segment.
    azimuth: Vec<f64>,
    elevation: Vec<f64>,
}

/// Why a `waypoints` string is not a path: what is wrong and where.
#[derive(Clone, Debug, PartialEq)]
pub struct PathError(pub String);

impl fmt::Display for PathError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl TryFrom<Vec<Vector3<f64>>> for Path {
    type Error = PathError;

    fn try_from(waypoints: Vec<Vector3<f64>>) -> Result<Self, Self::Error> {
        Path::new(waypoints)
    }
}

impl From<Path> for Vec<Vector3<f64>> {
    fn from(path: Path) -> Self {
        path.waypoints
    }
}

/// The point of the path nearest to a position.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Closest {
    /// 0-based segment index.
    pub segment: usize,
    /// Arc length of the closest point along the whole path.
    pub s: f64,
    pub point: Vector3<f64>,
}

impl Path {
    /// Builds a path; at least two waypoints, finite coordinates, no zero-length segment.
    pub fn new(waypoints: Vec<Vector3<f64>>) -> Result<Path, PathError> {
        if waypoints.len() < 2 {
            return Err(PathError(format!(
                "a path needs at least 2 waypoints, got {}",
                waypoints.len()
            )));
        }
        if let Some(i) = waypoints
            .iter()
            .position(|w| !w.iter().all(|c| c.is_finite()))
        {
            return Err(PathError(format!("waypoint {} is not finite", i + 1)));
        }
        let mut path = Path {
            waypoints,
            lengths: Vec::new(),
            starts: Vec::new(),
            azimuth: Vec::new(),
            elevation: Vec::new(),
        };
        let mut s = 0.0;
        for i in 0..path.waypoints.len() - 1 {
            let d = path.waypoints[i + 1] - path.waypoints[i];
            let len = d.norm();
            if len <= 0.0 {
                return Err(PathError(format!(
                    "segment {} (waypoints {} and {}) has zero length",
                    i + 1,
                    i + 1,
                    i + 2
                )));
            }
            if !len.is_finite() {
                return Err(PathError(format!("segment {} is too long", i + 1)));
            }
            path.starts.push(s);
            path.lengths.push(len);
            path.azimuth.push(d.y.atan2(d.x));
            path.elevation.push((-d.z).atan2(d.x.hypot(d.y)));
            s += len;
        }
        Ok(path)
    }

    /// Parses `"x,y,z; x,y,z; ..."` (whitespace allowed, a trailing `;` tolerated).
    pub fn parse(text: &str) -> Result<Path, PathError> {
        let mut points = Vec::new();
        let groups: Vec<&str> = text.split(';').collect();
        for (i, group) in groups.iter().enumerate() {
            if group.trim().is_empty() {
                if i + 1 == groups.len() && i > 0 {
                    continue;
                }
                return Err(PathError(format!("waypoint {} is empty", i + 1)));
            }
            let coords: Vec<&str> = group.split(',').map(str::trim).collect();
            if coords.len() != 3 {
                return Err(PathError(format!(
                    "waypoint {} ({:?}) has {} coordinates, expected 3 (x,y,z)",
                    i + 1,
                    group.trim(),
                    coords.len()
                )));
            }
            let mut p = [0.0; 3];
            for (k, c) in coords.iter().enumerate() {
                p[k] = c.parse::<f64>().map_err(|_| {
                    PathError(format!("waypoint {}: {:?} is not a number", i + 1, c))
                })?;
            }
            points.push(Vector3::new(p[0], p[1], p[2]));
        }
        Path::new(points)
    }

    /// The training path generator: from the origin, each segment `d [c(az)c(el), s(az)c(el), -s(el)]` with `d`
    /// a uniform integer in [50, 99] m and `az, el ~ N(0, (pi/12)^2)`.
    pub fn random(seed: u64, n_waypoints: usize) -> Path {
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed);
        let angle = Normal::new(0.0, std::f64::consts::PI / 12.0).expect("valid std");
        let mut points = vec![Vector3::zeros()];
        for _ in 1..n_waypoints.max(2) {
            let d = rng.gen_range(50..=99) as f64;
            let az: f64 = angle.sample(&mut rng);
            let el: f64 = angle.sample(&mut rng);
            let last = *points.last().expect("not empty");
            points
                .push(last + Vector3::new(az.cos() * el.cos(), az.sin() * el.cos(), -el.sin()) * d);
        }
        Path::new(points).expect("generated segments are 50 m or longer")
    }

    /// The collision-avoidance generator (MODEL.md section 11): from the origin, `n_waypoints - 1` segments of
    /// 50 m, each `[c(az)c(el), s(az)c(el), -s(el)]` with azimuth and elevation each uniform in [-45, 45] degrees,
    /// absolute (not relative to the segment before), drawn in that order.
    pub fn random_colav(seed: u64, n_waypoints: usize) -> Path {
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed);
        let limit = std::f64::consts::FRAC_PI_4;
        let mut points = vec![Vector3::zeros()];
        for _ in 1..n_waypoints.max(2) {
            let az: f64 = rng.gen_range(-limit..=limit);
            let el: f64 = rng.gen_range(-limit..=limit);
            let last = *points.last().expect("not empty");
            points.push(
                last + Vector3::new(az.cos() * el.cos(), az.sin() * el.cos(), -el.sin()) * 50.0,
            );
        }
        Path::new(points).expect("generated segments are 50 m long")
    }

    pub fn test_path() -> Path {
        Path::parse(TEST_PATH).expect("the test path is valid")
    }

    pub fn waypoints(&self) -> &[Vector3<f64>] {
        &self.waypoints
    }

    pub fn segments(&self) -> usize {
        self.lengths.len()
    }

    pub fn length(&self) -> f64 {
        self.starts.last().copied().unwrap_or(0.0) + self.lengths.last().copied().unwrap_or(0.0)
    }

    pub fn azimuth(&self, segment: usize) -> f64 {
        self.azimuth[segment]
    }

    pub fn elevation(&self, segment: usize) -> f64 {
        self.elevation[segment]
    }

    /// The point at arc length `s` along the path, `s` clamped to [0, length].
    pub fn point_at(&self, s: f64) -> Vector3<f64> {
        let k = self
            .starts
            .iter()
            .rposition(|start| *start <= s)
            .unwrap_or(0);
        let t = ((s - self.starts[k]) / self.lengths[k]).clamp(0.0, 1.0);
        self.waypoints[k] + (self.waypoints[k + 1] - self.waypoints[k]) * t
    }

    /// Exact projection onto every segment; the nearest wins, a later one only if nearer by more than 1e-12 m
    /// (so a shared waypoint belongs to the earlier segment).
    pub fn closest(&self, p: &Vector3<f64>) -> Closest {
        let mut best: Option<(f64, Closest)> = None;
        for i in 0..self.segments() {
            let a = self.waypoints[i];
            let d = self.waypoints[i + 1] - a;
            let t = ((p - a).dot(&d) / (self.lengths[i] * self.lengths[i])).clamp(0.0, 1.0);
            let point = a + d * t;
            let dist = (p - point).norm();
            let candidate = Closest {
                segment: i,
                s: self.starts[i] + t * self.lengths[i],
                point,
            };
            match best {
                Some((b, _)) if dist >= b - 1e-12 => {}
                _ => best = Some((dist, candidate)),
            }
        }
        best.expect("a path has at least one segment").1
    }

    /// The waypoints in the `waypoints` grammar, at full precision (shortest round-trip form).
    pub fn format(&self) -> String {
        self.waypoints
            .iter()
            .map(|w| format!("{:?},{:?},{:?}", w.x, w.y, w.z))
            .collect::<Vec<_>>()
            .join("; ")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn test_path_is_157_85_m() {
        let p = Path::test_path();
        assert_eq!(p.segments(), 4);
        assert!((p.length() - 157.85).abs() < 0.01, "{}", p.length());
        // Segment 1 heads north-east and down: azimuth > 0, elevation < 0 (z grows downward).
        assert!(p.azimuth(0) > 0.0 && p.elevation(0) < 0.0);
    }

    #[test]
    fn parse_reports_what_is_wrong_and_where() {
        let cases = [
            ("", "waypoint 1 is empty"),
            ("0,0,0", "at least 2 waypoints"),
            ("0,0,0; 1,2", "waypoint 2 (\"1,2\") has 2 coordinates"),
            ("0,0,0; 1,x,3", "waypoint 2: \"x\" is not a number"),
            (
                "0,0,0; 0,0,0",
                "segment 1 (waypoints 1 and 2) has zero length",
            ),
            ("0,0,0; nan,1,1", "waypoint 2 is not finite"),
            ("0,0,0;; 1,1,1", "waypoint 2 is empty"),
            ("0,0,0; 1e300,0,0", "segment 1 is too long"),
        ];
        for (text, want) in cases {
            let err = Path::parse(text).unwrap_err();
            assert!(err.0.contains(want), "{text:?}: {err}");
        }
        assert!(Path::parse(" 0 , 0 , 0 ;\n 10,0,0 ; ").is_ok());
    }

    #[test]
    fn format_round_trips_exactly() {
        let p = Path::random(7, 12);
        let q = Path::parse(&p.format()).unwrap();
        assert_eq!(p, q);
    }

    #[test]
    fn random_paths_follow_the_generator_and_are_reproducible() {
        let p = Path::random(3, 12);
        assert_eq!(p, Path::random(3, 12));
        assert_ne!(p, Path::random(4, 12));
        assert_eq!(p.waypoints().len(), 12);
        assert_eq!(p.waypoints()[0], Vector3::zeros());
        for i in 0..p.segments() {
            let len = p.lengths[i];
            assert!((len - len.round()).abs() < 1e-9 && (50.0..=99.0).contains(&len.round()));
        }
        // Regression: the first draws for seed 0 (rand 0.8.5, rand_distr 0.4.3, rand_xoshiro 0.6.0).
        let w = Path::random(0, 3).format();
        assert_eq!(w, REGRESSION_SEED0);
    }

    const REGRESSION_SEED0: &str = "0.0,0.0,0.0; 64.82847546525217,-12.245728512866437,1.8195884260921764; 111.93870764202356,-12.32894089758123,18.5712778916274";

    #[test]
    fn closest_point_prefers_the_earlier_segment_at_a_shared_waypoint() {
        let p = Path::parse("0,0,0; 10,0,0; 10,10,0").unwrap();
        // Exactly at the corner's bisector outside: equidistant to both segments' ends.
        let c = p.closest(&Vector3::new(10.0, 0.0, 0.0));
        assert_eq!(c.segment, 0);
        assert!((c.s - 10.0).abs() < 1e-12);
        let c = p.closest(&Vector3::new(11.0, 5.0, 0.0));
        assert_eq!(c.segment, 1);
        assert!((c.s - 15.0).abs() < 1e-12);
        assert!((c.point - Vector3::new(10.0, 5.0, 0.0)).norm() < 1e-12);
        // Before the start the projection clamps to the first waypoint.
        let c = p.closest(&Vector3::new(-5.0, 1.0, 0.0));
        assert_eq!((c.segment, c.s), (0, 0.0));
    }

    #[test]
    fn the_colav_paths_are_50_m_segments_within_45_degrees() {
        for seed in 0..100 {
            let path = Path::random_colav(seed, 7);
            assert_eq!(path.segments(), 6);
            assert!((path.length() - 300.0).abs() < 1e-9);
            for k in 0..6 {
                assert!(path.azimuth(k).abs() <= std::f64::consts::FRAC_PI_4 + 1e-12);
                assert!(path.elevation(k).abs() <= std::f64::consts::FRAC_PI_4 + 1e-12);
            }
        }
        let path = Path::test_path();
        assert_eq!(path.point_at(0.0), path.waypoints()[0]);
        assert!((path.point_at(path.length()) - path.waypoints()[4]).norm() < 1e-9);
        assert!((path.closest(&path.point_at(70.0)).s - 70.0).abs() < 1e-9);
    }
}

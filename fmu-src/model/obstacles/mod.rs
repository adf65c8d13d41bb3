//! Spherical obstacles (MODEL.md section 11, INTERFACE.md "Obstacles and sonar"): the sphere, its grammar in the
//! `obstacles` string, the levels drawn on a path, the collision check against them, and the fixed scenes of the
//! `colav` suite. The sonar that sees them is a sensor ([`super::sonar`]); a run's whole obstacle setup is
//! [`super::colav::ObstacleConfig`].

pub mod collisions;
pub mod grammar;
pub mod levels;
pub mod scenes;

use nalgebra::Vector3;
use std::fmt;

/// The most spheres an instance takes (given and drawn together).
pub const MAX_OBSTACLES: usize = 256;

/// The largest |x|, |y|, |z| of a sphere's centre, m. The NED frame is a flat-Earth tangent plane: 100 km from its
/// origin the sea surface has fallen 785 m below it (d^2 / 2R), so a sphere placed farther is not where the frame
/// says, and no path of the suites reaches a kilometre. It also keeps every squared distance to a sphere finite.
pub const MAX_COORDINATE: f64 = 1e5;

/// The largest sphere radius, m: no obstacle larger than the region the frame describes ([`MAX_COORDINATE`]).
pub const MAX_RADIUS: f64 = 1e5;

/// A sphere within [`MAX_COORDINATE`] and [`MAX_RADIUS`]; `which` names it in the refusal (for example "sphere 2").
pub fn check_extent(which: &str, s: &Sphere) -> Result<(), ObstacleError> {
    for (axis, c) in ["x", "y", "z"].iter().zip(s.centre.iter()) {
        if c.abs() > MAX_COORDINATE {
            return Err(ObstacleError(format!(
                "{which}: {axis} = {c:?} is too far: a centre coordinate is at most {MAX_COORDINATE:e} m from \
                 the origin (the flat NED frame)"
            )));
        }
    }
    if s.radius > MAX_RADIUS {
        return Err(ObstacleError(format!(
            "{which}: radius {:?} is too large: at most {MAX_RADIUS:e} m",
            s.radius
        )));
    }
    Ok(())
}

/// A sphere in NED, metres.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Sphere {
    pub centre: Vector3<f64>,
    pub radius: f64,
}

impl Sphere {
    pub fn new(x: f64, y: f64, z: f64, radius: f64) -> Sphere {
        Sphere {
            centre: Vector3::new(x, y, z),
            radius,
        }
    }
}

/// Why an `obstacles` string is not a list of spheres: what is wrong and where.
#[derive(Clone, Debug, PartialEq)]
pub struct ObstacleError(pub String);

impl fmt::Display for ObstacleError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

/// At most [`MAX_OBSTACLES`] spheres in use.
pub fn check_count(n: usize) -> Result<(), ObstacleError> {
    if n > MAX_OBSTACLES {
        return Err(ObstacleError(format!(
            "{n} spheres, at most {MAX_OBSTACLES} are taken"
        )));
    }
    Ok(())
}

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

//! A run's obstacle setup (INTERFACE.md "Obstacles and sonar"): the spheres given and drawn, the sonar and its
//! period, the safety radius.

use super::obstacles::levels::{draw, Level};
use super::obstacles::{check_count, check_extent, ObstacleError, Sphere};
use super::path::Path;
use super::sonar::Sonar;

/// Everything about the obstacles fixed for a run (INTERFACE.md "Obstacles and sonar").
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ObstacleConfig {
    /// The explicit spheres (`obstacles`).
    pub given: Vec<Sphere>,
    /// Spheres drawn on the path by section 11's rules, clear of the given ones, added to them.
    pub level: Level,
    pub seed: u64,
    pub sonar: Sonar,
    /// The readings are computed at the start and then every `period` controller ticks.
    pub period: u64,
    pub safety_radius: f64,
}

impl Default for ObstacleConfig {
    fn default() -> Self {
        ObstacleConfig {
            given: Vec::new(),
            level: Level::None,
            seed: 0,
            sonar: Sonar::default(),
            period: 10,
            safety_radius: 1.0,
        }
    }
}

impl ObstacleConfig {
    pub fn validate(&self) -> Result<(), String> {
        let s = &self.sonar;
        if !(s.range.is_finite() && s.range > 0.0) {
            return Err(format!(
                "sonar.range must be positive and finite, got {}",
                s.range
            ));
        }
        for (name, span) in [
            ("sonar.span_horizontal", s.span_horizontal),
            ("sonar.span_vertical", s.span_vertical),
        ] {
            if !(span.is_finite() && span > 0.0 && span <= std::f64::consts::TAU) {
                return Err(format!("{name} must lie in (0, 2 pi], got {span}"));
            }
        }
        if self.period < 1 {
            return Err(format!(
                "sonar.period must be at least 1, got {}",
                self.period
            ));
        }
        if !(self.safety_radius.is_finite() && self.safety_radius >= 0.0) {
            return Err(format!(
                "collision.safety_radius must be finite and not negative, got {}",
                self.safety_radius
            ));
        }
        Ok(())
    }

    /// Every sphere in use on `path`: the given ones, then the drawn ones; at most [`MAX_OBSTACLES`](super::obstacles::MAX_OBSTACLES),
    /// each within the extent the given ones obey (a sphere drawn on a path far from the origin can leave it).
    pub fn spheres(&self, path: &Path) -> Result<Vec<Sphere>, ObstacleError> {
        let mut spheres = self.given.clone();
        let drawn = draw(self.level, self.seed, path, &self.given)?;
        for (k, s) in drawn.iter().enumerate() {
            check_extent(
                &format!(
                    "obstacle.level = {} ({}): drawn sphere {} on the path",
                    self.level as i32,
                    self.level.name(),
                    k + 1
                ),
                s,
            )?;
        }
        spheres.extend(drawn);
        check_count(spheres.len())?;
        Ok(spheres)
    }
}

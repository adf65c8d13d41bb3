//! What is fixed for a run of the simulator (`Config`: the vehicle, the path's source, the integrator, the sensors,
//! actuators, current, obstacles and autopilots) and the checks it passes before a run starts.

use crate::model::actuators::ActuatorConfig;
use crate::model::autopilot::AutopilotSettings;
use crate::model::avoidance::Avoidance;
use crate::model::colav::ObstacleConfig;
use crate::model::current::CurrentConfig;
use crate::model::integrator::Integrator;
use crate::model::lauv::LauvParams;
use crate::model::mass;
use crate::model::path::{Path, PathError};
use crate::model::sensors::SensorConfig;
use std::fmt;

/// Where the path comes from.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum PathSource {
    /// `"x,y,z; x,y,z; ..."`.
    Waypoints(String),
    /// The seeded training generator.
    Random { seed: u64, n_waypoints: usize },
    /// The seeded collision-avoidance generator (50 m segments, absolute angles within 45 degrees).
    RandomColav { seed: u64, n_waypoints: usize },
}

/// Everything fixed for a run.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Config {
    pub integrator: Integrator,
    pub internal_step: f64,
    pub path: PathSource,
    /// Initial `[x, y, z, phi, theta, psi, u_r, v_r, w_r, p, q, r]`.
    pub start: [f64; 12],
    /// Replace the initial theta and psi by the first segment's elevation and azimuth.
    pub align_to_path: bool,
    pub current: CurrentConfig,
    /// The vehicle's physics (the paper's LAUV by default).
    pub vehicle: LauvParams,
    /// What the sensors add to the truth (nothing by default).
    pub sensors: SensorConfig,
    /// The actuators' dynamics (the fin lag only, by default).
    pub actuators: ActuatorConfig,
    pub stop_at_path_end: bool,
    pub tunables: Tunables,
    /// The spheres, the sonar and the collision check (none by default).
    pub obstacles: ObstacleConfig,
}

/// What may change between steps.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Tunables {
    pub lookahead: f64,
    pub autopilot: AutopilotSettings,
    pub external: ExternalSetpoints,
    /// The classical avoidance rule bending the line-of-sight targets on the sonar's readings (off: None).
    pub avoidance: Option<Avoidance>,
}

/// Which autopilot setpoints come from the inputs instead of `u_d` and the line-of-sight guidance: a master's own
/// guidance over our autopilots.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ExternalSetpoints {
    pub surge: bool,
    pub course: bool,
    pub elevation: bool,
}

/// The setpoint inputs, in effect where [`ExternalSetpoints`] says so.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Setpoints {
    pub u_d: f64,
    pub chi_d: f64,
    pub upsilon_d: f64,
}

impl Default for Config {
    fn default() -> Self {
        Config {
            integrator: Integrator::Rk4,
            internal_step: 0.01,
            path: PathSource::Waypoints(crate::model::path::TEST_PATH.into()),
            start: [0.0; 12],
            align_to_path: true,
            current: CurrentConfig::default(),
            vehicle: LauvParams::default(),
            sensors: SensorConfig::default(),
            actuators: ActuatorConfig::default(),
            stop_at_path_end: false,
            tunables: Tunables {
                lookahead: 3.0,
                autopilot: AutopilotSettings::default(),
                external: ExternalSetpoints::default(),
                avoidance: None,
            },
            obstacles: ObstacleConfig::default(),
        }
    }
}

/// Why a configuration cannot run.
#[derive(Clone, Debug, PartialEq)]
pub struct ConfigError(pub String);

impl fmt::Display for ConfigError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl From<PathError> for ConfigError {
    fn from(e: PathError) -> Self {
        ConfigError(format!("waypoints: {e}"))
    }
}

impl Config {
    pub(super) fn validate(&self) -> Result<(), ConfigError> {
        let positive = |name: &str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(ConfigError(format!(
                    "{name} must be positive and finite, got {v}"
                )))
            }
        };
        positive("internal_step", self.internal_step)?;
        positive("lookahead", self.tunables.lookahead)?;
        self.vehicle.validate().map_err(ConfigError)?;
        mass::positive_definite(&self.vehicle).map_err(ConfigError)?;
        self.sensors.validate().map_err(ConfigError)?;
        self.actuators.validate().map_err(ConfigError)?;
        if let Some(i) = self.start.iter().position(|v| !v.is_finite()) {
            return Err(ConfigError(format!(
                "start state component {} is not finite",
                i + 1
            )));
        }
        let c = &self.current;
        if c.v_min.is_nan() || c.v_max.is_nan() || c.v_min > c.v_max {
            return Err(ConfigError(format!(
                "current.V_min ({}) must not exceed current.V_max ({})",
                c.v_min, c.v_max
            )));
        }
        self.obstacles.validate().map_err(ConfigError)?;
        if let PathSource::Random { n_waypoints, .. }
        | PathSource::RandomColav { n_waypoints, .. } = self.path
        {
            if n_waypoints < 2 {
                return Err(ConfigError(format!(
                    "n_waypoints must be at least 2, got {n_waypoints}"
                )));
            }
        }
        Ok(())
    }

    /// The path this configuration flies.
    pub fn build_path(&self) -> Result<Path, ConfigError> {
        Ok(match &self.path {
            PathSource::Waypoints(text) => Path::parse(text)?,
            PathSource::Random { seed, n_waypoints } => Path::random(*seed, *n_waypoints),
            PathSource::RandomColav { seed, n_waypoints } => {
                Path::random_colav(*seed, *n_waypoints)
            }
        })
    }
}

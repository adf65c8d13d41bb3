//! The suites file's schema: suites, their splits and conditions, as serde reads them, and what a suite answers
//! about them (a condition, a split, how many scenarios).

use super::kinds::{CurrentKind, Obstacles, PathKind, StartKind};
use crate::uncertainty::Uncertainty;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::PathBuf;

pub const SPLITS: [&str; 3] = ["train", "validation", "test"];

#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Split {
    pub first: i64,
    pub last: i64,
    /// Scenarios in the split (none for `train`, which is a range to draw from).
    #[serde(default)]
    pub count: Option<usize>,
}

#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Condition {
    pub name: String,
    pub path: PathKind,
    #[serde(default)]
    pub n_waypoints: Option<i64>,
    /// The path of a `given` condition, in the FMU's grammar.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub waypoints: Option<String>,
    /// [`StartKind::Ball`] when not given.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub start: Option<StartKind>,
    /// Spheres drawn on the path by the FMU (`obstacle.level`, an item of the FMU's) from a seed of the
    /// scenario's own stream; or the explicit spheres `obstacles` ("x,y,z,r; ..."): never both ([`Obstacles`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub obstacle_level: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub obstacles: Option<String>,
    pub current: CurrentKind,
    #[serde(default)]
    pub current_speed: Option<f64>,
    /// The suite's `start_radius` for this condition (0: every run starts on the first waypoint, so that steady
    /// tracking is measured apart from the recovery from a start offset).
    #[serde(default)]
    pub start_radius: Option<f64>,
    /// Version 2: earlier conditions whose vehicle, sensor and actuator settings this one adds to its own.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub include: Vec<String>,
    /// Version 2: the raw settings ([`crate::uncertainty`]), resolved into `uncertainty`.
    #[serde(default, skip_serializing)]
    pub vehicle: Option<toml::Value>,
    #[serde(default, skip_serializing)]
    pub sensor: Option<toml::Value>,
    #[serde(default, skip_serializing)]
    pub actuator: Option<toml::Value>,
    #[serde(skip_deserializing, skip_serializing_if = "Uncertainty::is_empty")]
    pub uncertainty: Uncertainty,
}

impl Condition {
    /// The spheres, typed; both kinds at once is an error (a row carries one or the other).
    pub fn obstacles(&self) -> Result<Obstacles<'_>, String> {
        match (&self.obstacle_level, &self.obstacles) {
            (Some(_), Some(_)) => Err(
                "obstacle_level and obstacles exclude each other (a row carries one or the other)"
                    .into(),
            ),
            (Some(level), None) => Ok(Obstacles::Drawn { level }),
            (None, Some(spheres)) => Ok(Obstacles::Given { spheres }),
            (None, None) => Ok(Obstacles::None),
        }
    }
}

#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Suite {
    #[serde(skip_deserializing)]
    pub name: String,
    pub description: String,
    pub step: f64,
    pub cap_factor: f64,
    pub start_radius: f64,
    /// Among obstacles, a run succeeds only if it ends within this distance (m) of the path's last waypoint
    /// (`path_complete` alone fires where the closest point reaches the end, however far the vehicle is from it).
    #[serde(default)]
    pub goal_radius: Option<f64>,
    pub splits: BTreeMap<String, Split>,
    /// Version 2: named groups of `vehicle.*` coefficients (names without the prefix) that a condition's
    /// `vehicle` perturbations move.
    #[serde(default)]
    pub groups: BTreeMap<String, Vec<String>>,
    pub conditions: Vec<Condition>,
}

/// A suites file: its path, version and suites.
#[derive(Clone, Debug)]
pub struct Suites {
    pub file: PathBuf,
    pub version: i64,
    pub suites: BTreeMap<String, Suite>,
}

impl Suite {
    pub fn condition(&self, name: &str) -> Result<&Condition, String> {
        self.conditions
            .iter()
            .find(|c| c.name == name)
            .ok_or_else(|| {
                format!(
                    "suite {:?} has no condition {name:?}; conditions: {}",
                    self.name,
                    self.conditions
                        .iter()
                        .map(|c| c.name.as_str())
                        .collect::<Vec<_>>()
                        .join(", ")
                )
            })
    }

    pub fn split(&self, name: &str) -> Result<&Split, String> {
        self.splits.get(name).ok_or_else(|| {
            format!(
                "suite {:?} has no split {name:?}; splits: train, validation, test",
                self.name
            )
        })
    }

    /// How many scenarios `condition` has in `split`. The test path is one scenario, and it belongs to the test
    /// split only: the same flight in the validation split would select checkpoints on a test scenario.
    pub fn count(&self, condition: &Condition, split: &str) -> Result<usize, String> {
        let s = self.split(split)?;
        if split == "train" {
            // Scenario i of the train split is seed first + 2 i, as in the other splits: the whole range, which
            // training draws from at random; flown only as its first `--limit` scenarios (tuning on train).
            return Ok(if condition.path.drawn() {
                usize::try_from((s.last - s.first) / 2 + 1).unwrap_or(usize::MAX)
            } else {
                0
            });
        }
        // A fixed scenario (the test path, a given path) is one scenario of the test split only.
        Ok(match (condition.path.drawn(), split) {
            (false, "test") => 1,
            (false, _) => 0,
            (true, _) => s.count.unwrap_or(0),
        })
    }
}

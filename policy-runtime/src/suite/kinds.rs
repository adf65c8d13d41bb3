//! The kinds of a condition's path, start and current, as the suites file names them, and its obstacles.

use serde::{Deserialize, Serialize, Serializer};

/// A kind read from its name in the suites file (`key = "name"`), or the message that lists the names.
fn named<T: Copy>(key: &str, text: &str, names: &[(&'static str, T)]) -> Result<T, String> {
    names
        .iter()
        .find(|(name, _)| *name == text)
        .map(|(_, kind)| *kind)
        .ok_or_else(|| {
            let all: Vec<&str> = names.iter().map(|(name, _)| *name).collect();
            format!("{key} {text:?}, expected one of {}", all.join(", "))
        })
}

/// A kind's name in the suites file; every kind is in its table.
fn name_of<T: Copy + PartialEq>(kind: T, names: &[(&'static str, T)]) -> &'static str {
    names
        .iter()
        .find(|(_, k)| *k == kind)
        .map(|(name, _)| *name)
        .expect("every kind has a name")
}

/// Each kind is its name in the suites file and in the expanded document, read and written through its table.
macro_rules! named_kind {
    ($kind:ident, $key:literal, [$(($name:literal, $variant:ident)),+ $(,)?]) => {
        impl $kind {
            const NAMES: &'static [(&'static str, $kind)] = &[$(($name, $kind::$variant)),+];

            pub fn name(self) -> &'static str {
                name_of(self, Self::NAMES)
            }
        }

        impl TryFrom<String> for $kind {
            type Error = String;

            fn try_from(text: String) -> Result<$kind, String> {
                named($key, &text, Self::NAMES)
            }
        }

        impl Serialize for $kind {
            fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
                s.serialize_str(self.name())
            }
        }
    };
}

/// Where a condition's path comes from.
#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq)]
#[serde(try_from = "String")]
pub enum PathKind {
    /// The FMU's test path, from rest at its first waypoint.
    Test,
    /// The paper's generator (`n_waypoints` from the path seed).
    Random,
    /// The collision-avoidance generator: 50 m segments, azimuth and elevation U(-45, 45) degrees.
    Colav,
    /// `waypoints`, in the FMU's grammar.
    Given,
}

named_kind!(
    PathKind,
    "path",
    [
        ("test", Test),
        ("random", Random),
        ("colav", Colav),
        ("given", Given)
    ]
);

impl PathKind {
    /// Drawn by the FMU from the scenario's seed, and started away from the first waypoint; the test and given
    /// paths are one fixed scenario each.
    pub fn drawn(self) -> bool {
        matches!(self, PathKind::Random | PathKind::Colav)
    }
}

/// Where a run on a drawn path starts, aligned with the first segment either way.
#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq)]
#[serde(try_from = "String")]
pub enum StartKind {
    /// Uniform within `start_radius` of the first waypoint (the default).
    Ball,
    /// The authors' start: x ~ -U(0, 10), y, z ~ N(0, 5^2) m from the first waypoint.
    Colav,
}

named_kind!(StartKind, "start", [("ball", Ball), ("colav", Colav)]);

/// A condition's ocean current.
#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq)]
#[serde(try_from = "String")]
pub enum CurrentKind {
    Calm,
    /// The paper's test current: constant 0.75 m/s, alpha = pi/4, beta = pi/6.
    Test,
    /// MODEL.md section 7's training current, randomized from the current seed.
    GaussMarkov,
    /// `current_speed` in a direction uniform on the sphere.
    Constant,
}

named_kind!(
    CurrentKind,
    "current",
    [
        ("calm", Calm),
        ("test", Test),
        ("gauss-markov", GaussMarkov),
        ("constant", Constant)
    ]
);

/// A condition's spheres: none, drawn by the FMU at one of its `obstacle.level` items (the FMU's model
/// description names them; the runtime reads them there), or given in the FMU's grammar.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Obstacles<'a> {
    None,
    Drawn { level: &'a str },
    Given { spheres: &'a str },
}

//! The one expansion of a scenario into FMU parameter values: one function per part of a condition (path, start,
//! current, obstacles), the vehicle's uncertainty drawn by [`crate::uncertainty`].

use super::kinds::{CurrentKind, Obstacles, PathKind, StartKind};
use super::schema::{Condition, Suite};
use crate::rng::SplitMix64;
use fmi_import::{Fmu, Instance};
use serde::{Deserialize, Serialize};
use serde_json::Value;
use std::collections::BTreeMap;

/// The paper's test current: constant 0.75 m/s, alpha = pi/4, beta = pi/6.
const TEST_CURRENT: (f64, f64, f64) = (
    0.75,
    std::f64::consts::FRAC_PI_4,
    std::f64::consts::PI / 6.0,
);
/// MODEL.md section 7's Gauss-Markov parameters of the training current.
const GAUSS_MARKOV: (f64, f64, f64) = (0.2, 0.5, 1.0);

/// FMU parameter values by name.
type Parameters = BTreeMap<String, Value>;

/// A scenario ready to fly: every FMU parameter value it sets, its step and its step cap.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Scenario {
    pub suite: String,
    pub condition: String,
    pub split: String,
    pub index: usize,
    /// `suite/condition/split/index`.
    pub scenario: String,
    /// The scenario's seed and current seed (see configs/scenarios.toml).
    pub seed: i64,
    pub current_seed: i64,
    pub parameters: Parameters,
    pub step: f64,
    pub max_steps: usize,
    pub path_length: f64,
    pub u_d: f64,
    /// Each perturbed `vehicle.*` coefficient's factor on the nominal vehicle (its value is in `parameters`);
    /// empty, and absent from the JSON, for a nominal vehicle.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub factors: BTreeMap<String, f64>,
    /// Among obstacles: the last waypoint and the suite's `goal_radius`, within which a successful run ends.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub goal: Option<Goal>,
    /// Every sphere in use (the FMU's `obstacles_in_use`), given or drawn; absent without obstacles.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub obstacles_in_use: Option<String>,
}

/// The integer of item `item` of the choice `name` (an Integer whose description lists its items).
fn choice_item(fmu: &Fmu, name: &str, item: &str) -> Result<i64, String> {
    fmu.model_description
        .variable(name)
        .ok_or_else(|| format!("the FMU has no variable {name:?}"))?
        .choice_value(item)
        .map(i64::from)
}

/// The expansion of scenario `index` of `condition` in `split`, resolved with the FMU instance `inst` (which it
/// initializes to read the path; the caller resets it before use).
pub fn expand(
    suite: &Suite,
    condition: &Condition,
    split: &str,
    index: usize,
    fmu: &Fmu,
    inst: &mut Instance,
) -> Result<Scenario, String> {
    let count = suite.count(condition, split)?;
    if index >= count {
        return Err(format!(
            "{} has {count} scenarios in split {split:?}, no index {index}",
            condition.name
        ));
    }
    let range = suite.split(split)?;
    let seed = range.first + 2 * index as i64;
    let current_seed = seed + 1;
    let mut p = path_parameters(condition, seed, fmu)?;
    let resolved = resolve_path(fmu, inst, &p)?;
    // the path is set explicitly from here on, so the generator's settings would only be warned about
    p.remove("path_seed");
    p.remove("n_waypoints");
    p.remove("path_generator");
    p.insert("waypoints".into(), resolved.path.clone().into());
    let start = start(suite, condition, seed, resolved.first_waypoint);
    for (k, axis) in ["x", "y", "z"].iter().enumerate() {
        p.insert(format!("start.{axis}"), Value::from(start[k]));
    }
    p.insert("start.align_to_path".into(), true.into());
    p.extend(current_parameters(condition, current_seed, fmu)?);
    let drawn = condition.uncertainty.draw(seed, &suite.groups, fmu)?;
    p.extend(drawn.values);
    let factors = drawn.factors;
    let obstacles = condition.obstacles()?;
    p.extend(
        obstacle_parameters(obstacles, seed, fmu)
            .map_err(|e| format!("{}: {e}", condition.name))?,
    );
    let obstacles_in_use = if obstacles == Obstacles::None {
        None
    } else {
        // drawn on the path in use: set up the whole scenario once to read (and check) them
        crate::session::initialize(fmu, inst, &p)
            .map_err(|e| format!("{}: {e}", condition.name))?;
        let (code, strings) = inst.get_string(&[fmu.vr("obstacles_in_use")?]);
        crate::session::check(code, "reading obstacles_in_use", inst)?;
        Some(strings.into_iter().next().unwrap_or_default())
    };

    let goal = match (&obstacles_in_use, suite.goal_radius) {
        (Some(_), Some(radius)) => Some(Goal {
            point: resolved.last_waypoint,
            radius,
        }),
        _ => None,
    };
    let max_steps =
        (suite.cap_factor * resolved.length / resolved.u_d / suite.step).ceil() as usize;
    Ok(Scenario {
        suite: suite.name.clone(),
        condition: condition.name.clone(),
        split: split.to_owned(),
        index,
        scenario: format!("{}/{}/{split}/{index}", suite.name, condition.name),
        seed,
        current_seed,
        parameters: p,
        step: suite.step,
        max_steps,
        path_length: resolved.length,
        u_d: resolved.u_d,
        factors,
        goal,
        obstacles_in_use,
    })
}

/// The parameters that make the FMU set up the condition's path: a drawn one from the scenario's seed, given
/// waypoints, or nothing for the FMU's test path.
fn path_parameters(condition: &Condition, seed: i64, fmu: &Fmu) -> Result<Parameters, String> {
    let mut p = Parameters::new();
    match condition.path {
        PathKind::Random | PathKind::Colav => {
            p.insert("waypoints".into(), "".into());
            p.insert("path_seed".into(), seed.into());
            p.insert(
                "n_waypoints".into(),
                condition.n_waypoints.unwrap_or(12).into(),
            );
            if condition.path == PathKind::Colav {
                p.insert(
                    "path_generator".into(),
                    choice_item(fmu, "path_generator", "colav")?.into(),
                );
            }
        }
        PathKind::Given => {
            if let Some(w) = &condition.waypoints {
                p.insert("waypoints".into(), w.clone().into());
            }
        }
        PathKind::Test => {}
    }
    Ok(p)
}

/// The start: the first waypoint, moved on a drawn path by the condition's start (from the seed's own stream).
fn start(suite: &Suite, condition: &Condition, seed: i64, first_waypoint: [f64; 3]) -> [f64; 3] {
    let mut start = first_waypoint;
    if !condition.path.drawn() {
        return start;
    }
    match condition.start.unwrap_or(StartKind::Ball) {
        StartKind::Colav => {
            let mut rng = SplitMix64::new(seed as u64, "start-colav");
            let offset = [
                -10.0 * rng.uniform(),
                5.0 * rng.normal(),
                5.0 * rng.normal(),
            ];
            for k in 0..3 {
                start[k] += offset[k];
            }
        }
        StartKind::Ball => {
            let offset = SplitMix64::new(seed as u64, "start").in_unit_ball();
            let radius = condition.start_radius.unwrap_or(suite.start_radius);
            if radius > 0.0 {
                for k in 0..3 {
                    start[k] += radius * offset[k];
                }
            }
        }
    }
    start
}

/// `current.model` and the current's settings (a constant one's direction from the current seed's stream).
fn current_parameters(
    condition: &Condition,
    current_seed: i64,
    fmu: &Fmu,
) -> Result<Parameters, String> {
    let (model, values): (&str, Vec<(&str, Value)>) = match condition.current {
        CurrentKind::Calm => ("input_only", vec![]),
        CurrentKind::Test => (
            "constant",
            vec![
                ("current.V0", TEST_CURRENT.0.into()),
                ("current.alpha", TEST_CURRENT.1.into()),
                ("current.beta", TEST_CURRENT.2.into()),
            ],
        ),
        CurrentKind::GaussMarkov => (
            "gauss_markov",
            vec![
                ("current.seed", current_seed.into()),
                ("current.randomize", true.into()),
                ("current.mu", GAUSS_MARKOV.0.into()),
                ("current.V_min", GAUSS_MARKOV.1.into()),
                ("current.V_max", GAUSS_MARKOV.2.into()),
            ],
        ),
        CurrentKind::Constant => {
            let d = SplitMix64::new(current_seed as u64, "direction").on_unit_sphere();
            // v_c = V [c(alpha) c(beta), s(beta), s(alpha) c(beta)] (NED).
            let alpha = d[2].atan2(d[0]);
            let beta = d[1].clamp(-1.0, 1.0).asin();
            (
                "constant",
                vec![
                    ("current.V0", condition.current_speed.unwrap_or(0.0).into()),
                    ("current.alpha", alpha.into()),
                    ("current.beta", beta.into()),
                ],
            )
        }
    };
    let mut p = Parameters::new();
    p.insert(
        "current.model".into(),
        choice_item(fmu, "current.model", model)?.into(),
    );
    p.extend(values.into_iter().map(|(k, v)| (k.to_owned(), v)));
    Ok(p)
}

/// `obstacle.level` (the FMU's item of that name) and `obstacle.seed` from the seed's own stream, or the given
/// spheres.
fn obstacle_parameters(
    obstacles: Obstacles<'_>,
    seed: i64,
    fmu: &Fmu,
) -> Result<Parameters, String> {
    let mut p = Parameters::new();
    match obstacles {
        Obstacles::Drawn { level } => {
            p.insert(
                "obstacle.level".into(),
                choice_item(fmu, "obstacle.level", level)?.into(),
            );
            // the FMU reads an Integer seed bit for bit, so any 32 bits do
            let obstacle_seed = SplitMix64::new(seed as u64, "obstacles").next_u64() as u32 as i32;
            p.insert("obstacle.seed".into(), obstacle_seed.into());
        }
        Obstacles::Given { spheres } => {
            p.insert("obstacles".into(), spheres.into());
        }
        Obstacles::None => {}
    }
    Ok(p)
}

/// Where a run among obstacles must end to succeed.
#[derive(Clone, Copy, Debug, Deserialize, Serialize, PartialEq)]
pub struct Goal {
    /// The path's last waypoint (NED, m).
    pub point: [f64; 3],
    /// m.
    pub radius: f64,
}

/// Every scenario of `conditions` (all of the suite's when empty) in `split`, the first `limit` of each.
pub fn expand_all(
    suite: &Suite,
    conditions: &[String],
    split: &str,
    limit: Option<usize>,
    fmu: &Fmu,
    inst: &mut Instance,
) -> Result<Vec<Scenario>, String> {
    let chosen: Vec<&Condition> = if conditions.is_empty() {
        suite.conditions.iter().collect()
    } else {
        conditions
            .iter()
            .map(|c| suite.condition(c))
            .collect::<Result<_, _>>()?
    };
    if split == "train" && limit.is_none() {
        return Err(
            "the train split is the range training draws from (about 5.7e8 scenarios per condition): \
             fly its first scenarios with --limit N"
                .into(),
        );
    }
    let mut out = Vec::new();
    for c in chosen {
        let n = suite.count(c, split)?.min(limit.unwrap_or(usize::MAX));
        for i in 0..n {
            out.push(expand(suite, c, split, i, fmu, inst)?);
        }
    }
    Ok(out)
}

struct ResolvedPath {
    path: String,
    first_waypoint: [f64; 3],
    last_waypoint: [f64; 3],
    length: f64,
    u_d: f64,
}

fn resolve_path(
    fmu: &Fmu,
    inst: &mut Instance,
    parameters: &Parameters,
) -> Result<ResolvedPath, String> {
    crate::session::initialize(fmu, inst, parameters)?;
    let (code, strings) = inst.get_string(&[fmu.vr("path")?]);
    let path = strings.into_iter().next().unwrap_or_default();
    let mut reals = [0.0; 2];
    let code = code.max(inst.get_real(&[fmu.vr("path_length")?, fmu.vr("u_d")?], &mut reals));
    crate::session::check(code, "reading the path", inst)?;
    let point = |text: &str| -> Result<[f64; 3], String> {
        let numbers: Vec<f64> = text
            .split(',')
            .map(|c| c.trim().parse::<f64>())
            .collect::<Result<_, _>>()
            .map_err(|_| format!("the FMU's path {path:?} does not parse"))?;
        match numbers[..] {
            [x, y, z] => Ok([x, y, z]),
            _ => Err(format!(
                "the FMU's path {path:?} has a waypoint that is no 3D point"
            )),
        }
    };
    let mut waypoints = path.split(';').filter(|w| !w.trim().is_empty());
    let first_waypoint = point(waypoints.next().unwrap_or(""))?;
    let last_waypoint = match waypoints.next_back() {
        Some(w) => point(w)?,
        None => first_waypoint,
    };
    Ok(ResolvedPath {
        first_waypoint,
        last_waypoint,
        path,
        length: reals[0],
        u_d: reals[1],
    })
}

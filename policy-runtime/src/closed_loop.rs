//! One scenario flown by one controller, through the FMU's C API: each step reads the agents' observations,
//! evaluates the networks, writes their commands and steps the FMU; then the metrics of the run.
//!
//! [`Transfer`] says when a command reaches the FMU: at once (`ordered`, the default: the step from t_k applies
//! the command computed from the observation at t_k), or one communication step late (`delayed`: the command
//! computed from the observation at t_(k-1), and at the first step the one from t_0), which is what libcosim and
//! Ecos do with an agent FMU beside the vehicle FMU, as they transfer values only after all FMUs have stepped.

use crate::adaptive::{self, Adapter, LoopSummary};
use crate::controller::Controller;
use crate::detour::Detour;
use crate::field::{self, Field};
use crate::metrics::{Accumulator, Metrics, Signals};
use crate::session::{check, initialize};
use crate::suite::{Goal, Scenario};
use fmi_import::{Fmu, Instance, Library};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// When the commands computed from an observation reach the FMU.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Transfer {
    /// Before the step from the observation's time: the runtime's own loop, and a master that orders its FMUs.
    #[default]
    Ordered,
    /// One communication step later (the first step uses the command from the initial observation): a Jacobi
    /// master (libcosim, Ecos), which moves every output to its inputs only after all FMUs have stepped.
    Delayed,
}

impl Transfer {
    pub fn as_str(self) -> &'static str {
        match self {
            Transfer::Ordered => "ordered",
            Transfer::Delayed => "delayed",
        }
    }
}

impl std::str::FromStr for Transfer {
    type Err = String;
    fn from_str(s: &str) -> Result<Transfer, String> {
        match s {
            "ordered" => Ok(Transfer::Ordered),
            "delayed" => Ok(Transfer::Delayed),
            _ => Err(format!("transfer {s:?}: expected ordered or delayed")),
        }
    }
}

impl std::fmt::Display for Transfer {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// One row of the trajectory, for plots.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Sample {
    pub time: f64,
    pub x: f64,
    pub y: f64,
    pub z: f64,
    pub e: f64,
    pub h: f64,
    pub rudder: f64,
    pub elevator: f64,
}

/// A result row: the controller, the scenario with every parameter set, and the metrics.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Row {
    pub controller: String,
    #[serde(flatten)]
    pub scenario: Scenario,
    pub completed: bool,
    pub steps: usize,
    /// The FMU's message when it refused the scenario or a step (the metrics then cover the steps flown).
    pub error: Option<String>,
    #[serde(flatten)]
    pub metrics: Metrics,
    /// With obstacles only (absent otherwise): what the FMU's collision outputs say at the end of the run, and
    /// whether it succeeded (the path completed within the step cap, no collision).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub colav: Option<Colav>,
    /// With an adaptive PID only: what each loop's estimator found and how it rescaled the gains.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub adaptation: Option<BTreeMap<String, LoopSummary>>,
}

/// A run among obstacles.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Colav {
    pub success: bool,
    pub collided: bool,
    /// Entries into the union of the safety zones.
    pub collisions: i32,
    /// The least distance from the safety sphere to an obstacle surface, m (negative: inside).
    pub clearance_min: f64,
    /// When the path completed, s; null when it did not.
    #[serde(deserialize_with = "crate::metrics::number_or_nan")]
    pub time_to_finish: f64,
    /// RMS e and RMS h over the steps with no obstacle surface within the sonar's range of the safety sphere (the
    /// stretches where the path can be held), m; null when there were none (and in documents written before it).
    #[serde(
        default = "not_a_number",
        deserialize_with = "crate::metrics::number_or_nan"
    )]
    pub rms_e_clear: f64,
    #[serde(
        default = "not_a_number",
        deserialize_with = "crate::metrics::number_or_nan"
    )]
    pub rms_h_clear: f64,
    /// How many steps those were, of the run's.
    #[serde(default)]
    pub clear_steps: usize,
    /// The vehicle's distance from the path's last waypoint at the end of the run, m; a successful run ends within
    /// the suite's `goal_radius` of it (absent when the suite sets none).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub end_distance: Option<f64>,
}

/// One FMU instance and the value references a closed loop needs; one per worker thread.
pub struct Worker<'a> {
    fmu: &'a Fmu,
    pub inst: Instance<'a>,
    signals: Signals,
    complete_vr: u32,
    /// When the commands reach the FMU (default `Ordered`).
    pub transfer: Transfer,
}

impl<'a> Worker<'a> {
    pub fn new(fmu: &'a Fmu, lib: &'a Library, name: &str) -> Result<Worker<'a>, String> {
        let inst = Instance::new(lib, name, &fmu.model_description.guid, false)?;
        Ok(Worker {
            fmu,
            inst,
            signals: Signals::new(fmu)?,
            complete_vr: fmu.vr("path_complete")?,
            transfer: Transfer::Ordered,
        })
    }

    /// The collision outputs at the end of `row`, flown to time `t`, with the tracking on its `clear` stretches.
    fn colav(
        &mut self,
        row: &Row,
        t: f64,
        goal: Option<Goal>,
        clear: &Clear,
    ) -> Result<Colav, String> {
        let fmu = self.fmu;
        let inst = &mut self.inst;
        let (mut occurred, mut count, mut least) = ([false], [0], [0.0]);
        check(
            inst.get_boolean(&[fmu.vr("collision.occurred")?], &mut occurred),
            "reading collision.occurred",
            inst,
        )?;
        check(
            inst.get_integer(&[fmu.vr("collision.count")?], &mut count),
            "reading collision.count",
            inst,
        )?;
        check(
            inst.get_real(&[fmu.vr("collision.clearance_min")?], &mut least),
            "reading collision.clearance_min",
            inst,
        )?;
        let end_distance = match goal {
            Some(g) => {
                let mut p = [0.0; 3];
                check(
                    inst.get_real(&[fmu.vr("x")?, fmu.vr("y")?, fmu.vr("z")?], &mut p),
                    "reading the position",
                    inst,
                )?;
                Some(
                    (0..3)
                        .map(|k| (p[k] - g.point[k]).powi(2))
                        .sum::<f64>()
                        .sqrt(),
                )
            }
            None => None,
        };
        let at_goal = match (goal, end_distance) {
            (Some(g), Some(d)) => d <= g.radius,
            _ => true,
        };
        Ok(Colav {
            success: row.completed && !occurred[0] && at_goal,
            end_distance,
            collided: occurred[0],
            collisions: count[0],
            clearance_min: least[0],
            time_to_finish: if row.completed { t } else { f64::NAN },
            rms_e_clear: clear.rms(clear.e2),
            rms_h_clear: clear.rms(clear.h2),
            clear_steps: clear.n,
        })
    }

    /// Resets the instance and flies `scenario` with `controller` (whose policies act with their own scratch).
    pub fn fly(
        &mut self,
        controller: &mut Controller,
        scenario: &Scenario,
        mut trace: Option<&mut Vec<Sample>>,
    ) -> Result<Row, String> {
        let fmu = self.fmu;
        let obs_vrs: Vec<Vec<u32>> = controller
            .policies
            .iter()
            .map(|p| p.observation_variables.iter().map(|n| fmu.vr(n)).collect())
            .collect::<Result<_, _>>()?;
        let act_vrs: Vec<Vec<u32>> = controller
            .policies
            .iter()
            .map(|p| p.action_variables.iter().map(|n| fmu.vr(n)).collect())
            .collect::<Result<_, _>>()?;
        let mut parameters = scenario.parameters.clone();
        for (switch, on) in controller.autopilots() {
            parameters.insert(switch, on.into());
        }
        for (gain, value) in controller.gains.iter().chain(&controller.avoidance) {
            parameters.insert(gain.clone(), (*value).into());
        }
        if !controller.avoidance.is_empty() {
            parameters.insert(crate::avoidance::SWITCH.into(), true.into());
        }
        if controller.field.is_some() || controller.detour.is_some() {
            // the autopilots follow the setpoints the master writes
            for switch in field::SWITCHES {
                parameters.insert(switch.into(), true.into());
            }
        }
        let mut row = Row {
            controller: controller.label.clone(),
            scenario: Scenario {
                parameters,
                ..scenario.clone()
            },
            completed: false,
            steps: 0,
            error: None,
            metrics: Metrics::default(),
            colav: None,
            adaptation: None,
        };
        // The adaptive PID: the signals it reads and the gains it sets before every step.
        let mut adapter = controller.adaptive.as_ref().map(Adapter::new);
        let adapt_vrs = match &adapter {
            Some(a) => Some((
                adaptive::SIGNALS
                    .iter()
                    .map(|n| fmu.vr(n))
                    .collect::<Result<Vec<_>, _>>()?,
                a.names
                    .iter()
                    .map(|n| fmu.vr(n))
                    .collect::<Result<Vec<_>, _>>()?,
            )),
            None => None,
        };
        let mut adapt_signals = [0.0; adaptive::SIGNALS.len()];
        // An avoidance the master flies (the field, the detour rule): the readings and the pose it reads, the
        // setpoints it writes.
        let steered = controller.field.is_some() || controller.detour.is_some();
        let field_vrs = if steered {
            Some((
                field::readings()
                    .iter()
                    .map(|n| fmu.vr(n))
                    .chain(field::POSE.iter().map(|n| fmu.vr(n)))
                    .collect::<Result<Vec<_>, _>>()?,
                field::INPUTS
                    .iter()
                    .map(|n| fmu.vr(n))
                    .collect::<Result<Vec<_>, _>>()?,
            ))
        } else {
            None
        };
        let mut field_signals = vec![0.0; field::READINGS + field::POSE.len()];
        let inst = &mut self.inst;
        if let Err(e) = initialize(fmu, inst, &row.scenario.parameters) {
            row.error = Some(e);
            row.metrics = Accumulator::new(scenario.step).finish();
            return Ok(row);
        }
        // The sonar, read once: its range bounds the clear stretches among obstacles; the avoidances need all of it.
        let obstacles = scenario.obstacles_in_use.is_some();
        let fan = if steered || obstacles {
            Some(sonar(fmu, inst)?)
        } else {
            None
        };
        let mut clear = Clear {
            range: fan.filter(|_| obstacles).map_or(f64::INFINITY, |f| f.range),
            ..Clear::default()
        };
        let mut potential: Option<Box<dyn Steer>> =
            match (&controller.field, &controller.detour, fan) {
                (Some(p), _, Some(f)) => Some(Box::new(Field::new(p, f))),
                (_, Some(p), Some(f)) => Some(Box::new(Detour::new(p, f))),
                _ => None,
            };
        // A history policy starts each flight with no past.
        for p in controller.policies.iter_mut() {
            p.reset();
        }
        let mut obs: Vec<Vec<f64>> = obs_vrs.iter().map(|v| vec![0.0; v.len()]).collect();
        let mut actions: Vec<Vec<f64>> = act_vrs.iter().map(|v| vec![0.0; v.len()]).collect();
        let mut inputs = actions.clone();
        // Delayed transfer: the commands computed at the previous communication point.
        let mut pending = actions.clone();
        let transfer = self.transfer;
        let mut done = [false];
        let mut acc = Accumulator::new(scenario.step);
        let mut t = 0.0;
        let outcome = (|| {
            while row.steps < scenario.max_steps {
                for (k, p) in controller.policies.iter_mut().enumerate() {
                    check(
                        inst.get_real(&obs_vrs[k], &mut obs[k]),
                        "reading the observations",
                        inst,
                    )?;
                    p.action(&obs[k], &mut actions[k]);
                    p.commit(&obs[k], &actions[k]);
                    p.inputs(&actions[k], &mut inputs[k]);
                    let applied = match transfer {
                        Transfer::Delayed if row.steps > 0 => &mut pending[k],
                        _ => &mut inputs[k],
                    };
                    check(
                        inst.set_real(&act_vrs[k], applied),
                        "writing the commands",
                        inst,
                    )?;
                    if transfer == Transfer::Delayed {
                        pending[k].copy_from_slice(&inputs[k]);
                    }
                }
                if let (Some(a), Some((signal_vrs, gain_vrs))) = (adapter.as_mut(), &adapt_vrs) {
                    check(
                        inst.get_real(signal_vrs, &mut adapt_signals),
                        "reading the adaptive PID's signals",
                        inst,
                    )?;
                    a.tick(&adapt_signals);
                    check(
                        inst.set_real(gain_vrs, &a.values),
                        "setting the adaptive PID's gains",
                        inst,
                    )?;
                }
                if let (Some(f), Some((signal_vrs, input_vrs))) = (potential.as_mut(), &field_vrs) {
                    check(
                        inst.get_real(signal_vrs, &mut field_signals),
                        "reading the sonar and the pose",
                        inst,
                    )?;
                    let (readings, pose) = field_signals.split_at(field::READINGS);
                    let pose: &[f64; 4] = pose.try_into().expect("the four pose signals");
                    let (chi, upsilon) = f.targets(row.steps, readings, pose);
                    check(
                        inst.set_real(input_vrs, &[chi, upsilon]),
                        "setting the avoidance's setpoints",
                        inst,
                    )?;
                }
                check(inst.do_step(t, scenario.step), "fmi2DoStep", inst)?;
                // t as the product keeps the master's clock free of accumulated rounding.
                row.steps += 1;
                t = row.steps as f64 * scenario.step;
                let s = self.signals.read(inst)?;
                clear.add(s.clearance, s.e, s.h);
                acc.add(s);
                if let Some(tr) = trace.as_deref_mut() {
                    tr.push(Sample {
                        time: t,
                        x: s.x,
                        y: s.y,
                        z: s.z,
                        e: s.e,
                        h: s.h,
                        rudder: s.delta_r,
                        elevator: s.delta_s,
                    });
                }
                check(
                    inst.get_boolean(&[self.complete_vr], &mut done),
                    "reading path_complete",
                    inst,
                )?;
                if done[0] {
                    row.completed = true;
                    break;
                }
            }
            Ok::<(), String>(())
        })();
        row.error = outcome.err();
        row.metrics = acc.finish();
        row.adaptation = adapter.map(|a| a.summary());
        if scenario.obstacles_in_use.is_some() && row.error.is_none() {
            row.colav = Some(self.colav(&row, t, scenario.goal, &clear)?);
        }
        Ok(row)
    }
}

/// An avoidance the master flies through the autopilots' setpoints: the targets at communication point `k` from
/// the readings and the pose signals ([`field::POSE`]).
trait Steer {
    fn targets(&mut self, k: usize, readings: &[f64], pose: &[f64; 4]) -> (f64, f64);
}

impl Steer for Field {
    fn targets(&mut self, k: usize, readings: &[f64], pose: &[f64; 4]) -> (f64, f64) {
        Field::targets(self, k, readings, pose)
    }
}

impl Steer for Detour {
    fn targets(&mut self, k: usize, readings: &[f64], pose: &[f64; 4]) -> (f64, f64) {
        Detour::targets(self, k, readings, pose)
    }
}

/// The sonar of an initialized instance, as the setpoint avoidances need it.
fn sonar(fmu: &Fmu, inst: &mut Instance) -> Result<field::Sonar, String> {
    let vrs = field::SONAR
        .iter()
        .map(|n| fmu.vr(n))
        .collect::<Result<Vec<_>, _>>()?;
    let (mut real, mut period) = ([0.0; 3], [0]);
    check(
        inst.get_real(&vrs, &mut real),
        "reading the sonar's fan",
        inst,
    )?;
    check(
        inst.get_integer(&[fmu.vr(field::PERIOD)?], &mut period),
        "reading sonar.period",
        inst,
    )?;
    Ok(field::Sonar {
        range: real[0],
        span_horizontal: real[1],
        span_vertical: real[2],
        period: usize::try_from(period[0].max(1)).expect("a positive period"),
    })
}

fn not_a_number() -> f64 {
    f64::NAN
}

/// The sums of e^2 and h^2 over the steps whose clearance exceeds `range`.
#[derive(Default)]
struct Clear {
    range: f64,
    e2: f64,
    h2: f64,
    n: usize,
}

impl Clear {
    fn add(&mut self, clearance: f64, e: f64, h: f64) {
        if clearance > self.range {
            self.e2 += e * e;
            self.h2 += h * h;
            self.n += 1;
        }
    }

    fn rms(&self, sum: f64) -> f64 {
        if self.n == 0 {
            f64::NAN
        } else {
            (sum / self.n as f64).sqrt()
        }
    }
}

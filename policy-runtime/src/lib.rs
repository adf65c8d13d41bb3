//! The policy runtime: runs agents exported by `auv-fmu-gym export` in closed loop with the `auv_fmu` FMU,
//! through its FMI 2.0 C API (no Python). Each 0.1 s step reads every agent's observation variables, evaluates
//! the networks, writes their fin (or thrust) commands, and steps the FMU; the actuators no agent drives stay
//! on the FMU's own PI/PID autopilots, as in the paper's PID-assisted set-up.

pub mod policy;

use fmi_import::{status, Fmu, Instance, Library};
use policy::Policy;
use std::collections::BTreeMap;

/// Which current the run meets.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Current {
    Calm,
    /// The paper's test current: constant 0.75 m/s, alpha = pi/4, beta = pi/6 (`current.model = constant`).
    Test,
}

impl Current {
    pub fn name(self) -> &'static str {
        match self {
            Current::Calm => "calm",
            Current::Test => "test current",
        }
    }
}

#[derive(Clone, Debug)]
pub struct Scenario {
    pub current: Current,
    /// Communication step, s (the agents were trained at 0.1 s).
    pub step: f64,
    pub max_steps: usize,
    /// `None`: the FMU's default, the test path.
    pub waypoints: Option<String>,
}

impl Default for Scenario {
    fn default() -> Self {
        Scenario {
            current: Current::Calm,
            step: 0.1,
            max_steps: 3000,
            waypoints: None,
        }
    }
}

/// What a closed-loop run achieved.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Report {
    pub steps: usize,
    pub complete: bool,
    pub rms_e: f64,
    pub max_e: f64,
    /// Integral of |e| over time, m s.
    pub iae_e: f64,
    pub rms_h: f64,
    pub max_h: f64,
    pub iae_h: f64,
    /// RMS of the surge error u_d - u_r, m/s.
    pub rms_surge_error: f64,
    /// RMS of the normalized fin commands in effect (both fins).
    pub fin_rms: f64,
}

/// One row of the trajectory, for plots.
#[derive(Clone, Debug, PartialEq)]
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

const FIN_MAX: f64 = std::f64::consts::PI / 6.0;

/// The autopilot switches for a set of agents: an actuator that any agent drives is taken off its autopilot.
pub fn autopilot_switches(policies: &[Policy]) -> BTreeMap<String, bool> {
    let mut switches: BTreeMap<String, bool> =
        ["autopilot.surge", "autopilot.rudder", "autopilot.elevator"]
            .iter()
            .map(|s| (s.to_string(), true))
            .collect();
    for p in policies {
        for variable in &p.action_variables {
            let switch = match variable.as_str() {
                "n" => "autopilot.surge",
                "delta_r" => "autopilot.rudder",
                "delta_s" => "autopilot.elevator",
                _ => continue,
            };
            switches.insert(switch.into(), false);
        }
    }
    switches
}

fn check(code: i32, what: &str, inst: &Instance) -> Result<(), String> {
    if code <= status::WARNING {
        return Ok(());
    }
    let why: Vec<String> = inst.take_log().into_iter().map(|r| r.message).collect();
    Err(format!("{what} returned status {code}: {}", why.join("; ")))
}

/// Runs `policies` (none: the PID baseline) on `scenario`; the report and the trajectory.
pub fn run(
    fmu: &Fmu,
    lib: &Library,
    policies: &mut [Policy],
    scenario: &Scenario,
) -> Result<(Report, Vec<Sample>), String> {
    let md = &fmu.model_description;
    for p in policies.iter() {
        if p.guid != md.guid {
            return Err(format!(
                "the {} agent was exported for the FMU {}, not {}",
                p.agent, p.guid, md.guid
            ));
        }
    }
    let obs_vrs: Vec<Vec<u32>> = policies
        .iter()
        .map(|p| {
            p.observation_variables
                .iter()
                .map(|n| fmu.vr(n))
                .collect::<Result<_, _>>()
        })
        .collect::<Result<_, _>>()?;
    let act_vrs: Vec<Vec<u32>> = policies
        .iter()
        .map(|p| {
            p.action_variables
                .iter()
                .map(|n| fmu.vr(n))
                .collect::<Result<_, _>>()
        })
        .collect::<Result<_, _>>()?;
    let switches = autopilot_switches(policies);
    let switch_vrs: Vec<u32> = switches
        .keys()
        .map(|k| fmu.vr(k))
        .collect::<Result<_, _>>()?;
    let switch_values: Vec<bool> = switches.values().copied().collect();
    let watch = [
        "e",
        "h",
        "u_r",
        "x",
        "y",
        "z",
        "delta_r_cmd",
        "delta_s_cmd",
        "u_d",
    ]
    .iter()
    .map(|n| fmu.vr(n))
    .collect::<Result<Vec<_>, _>>()?;
    let complete_vr = fmu.vr("path_complete")?;

    let mut inst = Instance::new(lib, "policy-runtime", &md.guid, false)?;
    let code = inst.initialize(0.0, None, |i| {
        let mut code = i.set_boolean(&switch_vrs, &switch_values);
        if scenario.current == Current::Test {
            code = code.max(i.set_integer(&[fmu.vr("current.model").unwrap_or(u32::MAX)], &[3]));
        }
        if let Some(w) = &scenario.waypoints {
            code = code.max(i.set_string(&[fmu.vr("waypoints").unwrap_or(u32::MAX)], &[w]));
        }
        code
    });
    check(code, "initialization", &inst)?;

    let mut obs: Vec<Vec<f64>> = policies
        .iter()
        .map(|p| vec![0.0; p.observation_variables.len()])
        .collect();
    let mut actions: Vec<Vec<f64>> = policies
        .iter()
        .map(|p| vec![0.0; p.action_variables.len()])
        .collect();
    let mut inputs = actions.clone();
    let mut values = vec![0.0; watch.len()];
    let mut done = [false];
    let (mut se, mut sh, mut su, mut sf) = (0.0, 0.0, 0.0, 0.0);
    let mut report = Report::default();
    let mut trace = Vec::new();
    let mut t = 0.0;
    while report.steps < scenario.max_steps {
        for (k, p) in policies.iter_mut().enumerate() {
            check(
                inst.get_real(&obs_vrs[k], &mut obs[k]),
                "reading the observations",
                &inst,
            )?;
            p.action(&obs[k], &mut actions[k]);
            p.inputs(&actions[k], &mut inputs[k]);
            check(
                inst.set_real(&act_vrs[k], &inputs[k]),
                "writing the commands",
                &inst,
            )?;
        }
        check(inst.do_step(t, scenario.step), "fmi2DoStep", &inst)?;
        t += scenario.step;
        report.steps += 1;
        check(
            inst.get_real(&watch, &mut values),
            "reading the outputs",
            &inst,
        )?;
        let [e, h, u_r, x, y, z, dr, ds, u_d] = values[..] else {
            unreachable!("nine outputs are watched")
        };
        se += e * e;
        sh += h * h;
        su += (u_d - u_r).powi(2);
        sf += ((dr / FIN_MAX).powi(2) + (ds / FIN_MAX).powi(2)) / 2.0;
        report.max_e = report.max_e.max(e.abs());
        report.max_h = report.max_h.max(h.abs());
        report.iae_e += e.abs() * scenario.step;
        report.iae_h += h.abs() * scenario.step;
        trace.push(Sample {
            time: t,
            x,
            y,
            z,
            e,
            h,
            rudder: dr,
            elevator: ds,
        });
        check(
            inst.get_boolean(&[complete_vr], &mut done),
            "reading path_complete",
            &inst,
        )?;
        if done[0] {
            report.complete = true;
            break;
        }
    }
    let n = report.steps.max(1) as f64;
    report.rms_e = (se / n).sqrt();
    report.rms_h = (sh / n).sqrt();
    report.rms_surge_error = (su / n).sqrt();
    report.fin_rms = (sf / n).sqrt();
    Ok((report, trace))
}

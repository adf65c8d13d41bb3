//! One FMU instance: the standard's call-sequence state machine, value access checked against the generated
//! variable table, and the co-simulation step. Safe Rust; `api.rs` adapts it to the C ABI.

use super::bindings;
use super::logging::{Category, Logger};
use super::types::fmi2Status;
use super::variables::{lookup, Causality, Store, Values, Variability, Variable};
use crate::model::simulator::{Simulator, StepEnd};
use std::ffi::CString;

/// The states of the FMI 2.0 co-simulation state machine (no asynchronous steps, so no step in progress).
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Machine {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
}

impl Machine {
    pub fn name(self) -> &'static str {
        match self {
            Machine::Instantiated => "instantiated",
            Machine::InitializationMode => "initialization mode",
            Machine::StepComplete => "step complete",
            Machine::StepFailed => "step failed",
            Machine::Terminated => "terminated",
            Machine::Error => "error",
        }
    }

    fn bit(self) -> u8 {
        1 << (self as u8)
    }
}

/// Sets of states, one bit each, for the table of allowed calls.
pub mod allowed {
    use super::Machine::*;
    const fn bits(states: &[super::Machine]) -> u8 {
        let mut b = 0;
        let mut i = 0;
        while i < states.len() {
            b |= 1 << (states[i] as u8);
            i += 1;
        }
        b
    }
    pub const ANY: u8 = bits(&[
        Instantiated,
        InitializationMode,
        StepComplete,
        StepFailed,
        Terminated,
        Error,
    ]);
    pub const INSTANTIATED: u8 = bits(&[Instantiated]);
    pub const INITIALIZATION: u8 = bits(&[InitializationMode]);
    pub const STEP_COMPLETE: u8 = bits(&[StepComplete]);
    pub const TERMINATE: u8 = bits(&[StepComplete, StepFailed]);
    pub const GET: u8 = bits(&[
        InitializationMode,
        StepComplete,
        StepFailed,
        Terminated,
        Error,
    ]);
    pub const SET: u8 = bits(&[Instantiated, InitializationMode, StepComplete]);
    pub const STATUS: u8 = bits(&[StepComplete, StepFailed, Terminated, Error]);
    pub const NONE: u8 = 0;
}

/// A guard against one call computing for long (about 1-2 s with rk4): a master that wants a longer step
/// splits it. At the default h = 0.01 s that is a communication step of up to 10^4 s.
const MAX_INTERNAL_STEPS: f64 = 1e6;

/// A refused call: the reason, logged as `function: reason`.
pub type Refusal = String;

pub type Outcome = Result<fmi2Status, Refusal>;

/// Everything a saved FMU state holds.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Snapshot {
    pub machine: Machine,
    pub values: Values,
    pub sim: Option<Simulator>,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub time: f64,
    pub terminated: bool,
}

pub struct Instance {
    pub logger: Logger,
    pub name: String,
    machine: Machine,
    values: Values,
    sim: Option<Simulator>,
    start_time: f64,
    stop_time: Option<f64>,
    time: f64,
    /// The model stopped itself (path end): what `fmi2GetBooleanStatus(fmi2Terminated)` answers.
    terminated: bool,
    /// Initialization mode: the outputs are out of date with the values set so far.
    outputs_stale: bool,
    /// Keeps the strings handed out by `fmi2GetString` alive until the next call.
    string_cache: Vec<CString>,
    /// The ignored inputs already warned about (bit per `bindings::ignored_inputs` slot): once per instance.
    warned: u8,
}

fn finite(v: f64, var: &Variable) -> Result<(), Refusal> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(format!(
            "{} = {v} refused: not a finite number; the value is unchanged",
            var.name
        ))
    }
}

fn in_bounds(v: f64, var: &Variable) -> Result<(), Refusal> {
    if let Some(min) = var.min {
        if v < min {
            return Err(format!(
                "{} = {v} refused: below its minimum {min}",
                var.name
            ));
        }
    }
    if let Some(max) = var.max {
        if v > max {
            return Err(format!(
                "{} = {v} refused: above its maximum {max}",
                var.name
            ));
        }
    }
    Ok(())
}

impl Instance {
    pub fn new(name: &str, logger: Logger) -> Instance {
        Instance {
            logger,
            name: name.to_owned(),
            machine: Machine::Instantiated,
            values: Values::default(),
            sim: None,
            start_time: 0.0,
            stop_time: None,
            time: 0.0,
            terminated: false,
            outputs_stale: true,
            string_cache: Vec::new(),
            warned: 0,
        }
    }

    pub fn machine(&self) -> Machine {
        self.machine
    }

    pub fn values(&self) -> &Values {
        &self.values
    }

    pub fn time(&self) -> f64 {
        self.time
    }

    /// Refuses a call made in a state where the standard does not allow it.
    pub fn check_state(&self, mask: u8) -> Result<(), Refusal> {
        if mask & self.machine.bit() != 0 {
            Ok(())
        } else {
            Err(format!(
                "illegal call sequence: not allowed in state '{}'",
                self.machine.name()
            ))
        }
    }

    /// Logs a refusal and enters the error state, from which `fmi2Reset` recovers.
    pub fn refuse(&mut self, function: &str, reason: &str) {
        self.logger.log(
            fmi2Status::Error,
            Category::Error,
            &format!("{function}: {reason}"),
        );
        self.machine = Machine::Error;
    }

    /// A request the standard answers with `fmi2Discard` (a status that cannot be provided, FMI 2.0.4 section
    /// 4.2.3): logged under `logStatusDiscard`; the instance's state is unchanged.
    pub fn discard(&self, function: &str, reason: &str) -> Outcome {
        self.logger.log(
            fmi2Status::Discard,
            Category::Discard,
            &format!("{function}: {reason}"),
        );
        Ok(fmi2Status::Discard)
    }

    pub fn log_event(&self, message: &str) {
        self.logger.log(fmi2Status::OK, Category::Events, message);
    }

    pub fn warn(&self, message: &str) {
        self.logger
            .log(fmi2Status::Warning, Category::Warning, message);
    }

    // ---- life cycle -------------------------------------------------------------------------------------

    pub fn setup_experiment(&mut self, start_time: f64, stop_time: Option<f64>) -> Outcome {
        if !start_time.is_finite() {
            return Err(format!("start time {start_time} is not finite"));
        }
        if let Some(stop) = stop_time {
            if stop.is_nan() || stop < start_time {
                return Err(format!(
                    "stop time {stop} is before the start time {start_time}"
                ));
            }
        }
        self.start_time = start_time;
        self.stop_time = stop_time;
        self.time = start_time;
        self.outputs_stale = true;
        Ok(fmi2Status::OK)
    }

    pub fn enter_initialization_mode(&mut self) -> Outcome {
        self.machine = Machine::InitializationMode;
        self.outputs_stale = true;
        Ok(fmi2Status::OK)
    }

    /// Builds the model from the values set so far (a malformed `waypoints` is reported here).
    fn build(&self) -> Result<Simulator, Refusal> {
        let config = bindings::config(&self.values).map_err(|e| e.to_string())?;
        Simulator::new(config, self.start_time, &bindings::inputs(&self.values))
            .map_err(|e| e.to_string())
    }

    /// In initialization mode, brings the outputs up to date with the parameters set so far.
    fn refresh_initial_outputs(&mut self) -> Result<(), Refusal> {
        if self.machine == Machine::InitializationMode && self.outputs_stale {
            let sim = self.build()?;
            bindings::write_outputs(&sim, &mut self.values);
            bindings::write_path(&sim, &mut self.values);
            self.sim = Some(sim);
            self.outputs_stale = false;
        }
        Ok(())
    }

    pub fn exit_initialization_mode(&mut self) -> Outcome {
        self.refresh_initial_outputs()?;
        self.machine = Machine::StepComplete;
        self.terminated = false;
        let path_length = self.sim.as_ref().map_or(0.0, |s| s.path().length());
        self.log_event(&format!(
            "initialized at t = {}: path of {} waypoints, {:.2} m",
            self.time,
            self.sim.as_ref().map_or(0, |s| s.path().waypoints().len()),
            path_length
        ));
        Ok(fmi2Status::OK)
    }

    pub fn terminate(&mut self) -> Outcome {
        self.machine = Machine::Terminated;
        Ok(fmi2Status::OK)
    }

    /// Back to the state after instantiation: start values, no model, no experiment.
    pub fn reset(&mut self) -> Outcome {
        self.machine = Machine::Instantiated;
        self.values = Values::default();
        self.sim = None;
        self.start_time = 0.0;
        self.stop_time = None;
        self.time = 0.0;
        self.terminated = false;
        self.outputs_stale = true;
        Ok(fmi2Status::OK)
    }

    // ---- values -----------------------------------------------------------------------------------------

    fn variable(&self, vr: u32, store: Store) -> Result<&'static Variable, Refusal> {
        let var = lookup(vr).ok_or_else(|| format!("unknown value reference {vr}"))?;
        if var.store != store {
            return Err(format!(
                "value reference {vr} ({}) is a {}, not a {}",
                var.name,
                var.store.name(),
                store.name()
            ));
        }
        Ok(var)
    }

    /// May `var` be set now?
    fn check_settable(&self, var: &Variable) -> Result<(), Refusal> {
        let before_init = matches!(
            self.machine,
            Machine::Instantiated | Machine::InitializationMode
        );
        match (var.causality, var.variability) {
            (Causality::Input, _) | (Causality::Parameter, Variability::Tunable) => Ok(()),
            (Causality::Parameter, Variability::Fixed) if before_init => Ok(()),
            (Causality::Parameter, Variability::Fixed) => Err(format!(
                "{} is a fixed parameter: it can be set only before fmi2ExitInitializationMode \
                 (use fmi2Reset and a new initialization)",
                var.name
            )),
            (Causality::Output, _) => Err(format!("{} is an output and cannot be set", var.name)),
            (Causality::CalculatedParameter, _) => Err(format!(
                "{} is a calculated parameter and cannot be set",
                var.name
            )),
            _ => Err(format!("{} cannot be set", var.name)),
        }
    }

    fn needs_outputs(&self, vrs: &[u32]) -> bool {
        self.machine == Machine::InitializationMode
            && vrs.iter().any(|vr| {
                lookup(*vr).is_some_and(|v| {
                    matches!(
                        v.causality,
                        Causality::Output | Causality::CalculatedParameter
                    )
                })
            })
    }

    /// Checks every value reference (and, for a setter, that it may be set) before anything is read or
    /// written, so that a refused call changes nothing. No allocation: this is the hot path of every step.
    fn check_all(&self, vrs: &[u32], store: Store, setting: bool) -> Result<(), Refusal> {
        for vr in vrs {
            let var = self.variable(*vr, store)?;
            if setting {
                self.check_settable(var)?;
            }
        }
        Ok(())
    }

    /// The variables behind already checked value references.
    fn checked(vrs: &[u32]) -> impl Iterator<Item = &'static Variable> + '_ {
        vrs.iter().filter_map(|vr| lookup(*vr))
    }

    fn prepare_get(&mut self, vrs: &[u32], store: Store) -> Result<(), Refusal> {
        self.check_all(vrs, store, false)?;
        if self.needs_outputs(vrs) {
            self.refresh_initial_outputs()?;
        }
        Ok(())
    }

    /// Reads the variables of one store into `out`, converted by `read`.
    fn get<T>(
        &mut self,
        vrs: &[u32],
        out: &mut [T],
        store: Store,
        read: impl Fn(&Values, usize) -> T,
    ) -> Outcome {
        self.prepare_get(vrs, store)?;
        for (o, var) in out.iter_mut().zip(Self::checked(vrs)) {
            *o = read(&self.values, var.index);
        }
        Ok(fmi2Status::OK)
    }

    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Outcome {
        self.get(vrs, out, Store::Real, |v, i| v.real[i])
    }

    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Outcome {
        self.get(vrs, out, Store::Integer, |v, i| v.integer[i])
    }

    /// Booleans as `fmi2Boolean` (0 false, anything else true).
    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [i32]) -> Outcome {
        self.get(vrs, out, Store::Boolean, |v, i| i32::from(v.boolean[i]))
    }

    /// The strings, as C strings that stay valid until the next `fmi2GetString` on this instance.
    pub fn get_string(&mut self, vrs: &[u32]) -> Result<&[CString], Refusal> {
        self.prepare_get(vrs, Store::String)?;
        self.string_cache = Self::checked(vrs)
            .map(|v| CString::new(self.values.string[v.index].clone()).unwrap_or_default())
            .collect();
        Ok(&self.string_cache)
    }

    fn after_set(&mut self) {
        if self.machine == Machine::InitializationMode {
            self.outputs_stale = true;
        }
    }

    /// Checks every value with `valid`, then writes them all with `write`: a refused call changes nothing.
    fn set<T: Copy>(
        &mut self,
        vrs: &[u32],
        values: &[T],
        store: Store,
        valid: impl Fn(&Variable, T) -> Result<(), Refusal>,
        write: impl Fn(&mut Values, usize, T),
    ) -> Outcome {
        self.check_all(vrs, store, true)?;
        for (var, v) in Self::checked(vrs).zip(values) {
            valid(var, *v)?;
        }
        for (var, v) in Self::checked(vrs).zip(values) {
            write(&mut self.values, var.index, *v);
        }
        self.after_set();
        Ok(fmi2Status::OK)
    }

    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Outcome {
        let valid = |var: &Variable, v: f64| {
            finite(v, var)?;
            if var.causality == Causality::Parameter {
                in_bounds(v, var)?;
            }
            Ok(())
        };
        self.set(vrs, values, Store::Real, valid, |s, i, v| s.real[i] = v)
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Outcome {
        let valid = |var: &Variable, v: i32| in_bounds(f64::from(v), var);
        self.set(vrs, values, Store::Integer, valid, |s, i, v| {
            s.integer[i] = v
        })
    }

    pub fn set_boolean(&mut self, vrs: &[u32], values: &[i32]) -> Outcome {
        self.set(
            vrs,
            values,
            Store::Boolean,
            |_, _| Ok(()),
            |s, i, v| s.boolean[i] = v != 0,
        )
    }

    pub fn set_string(&mut self, vrs: &[u32], values: &[String]) -> Outcome {
        self.check_all(vrs, Store::String, true)?;
        for (var, v) in Self::checked(vrs).zip(values) {
            self.values.string[var.index] = v.clone();
        }
        self.after_set();
        Ok(fmi2Status::OK)
    }

    // ---- stepping ---------------------------------------------------------------------------------------

    pub fn do_step(&mut self, t: f64, h: f64) -> Outcome {
        if !(h.is_finite() && h > 0.0) {
            return Err(format!(
                "the communication step size must be positive and finite, got {h}"
            ));
        }
        let tol = 1e-9 * self.time.abs().max(1.0);
        if !t.is_finite() || (t - self.time).abs() > tol {
            return Err(format!(
                "the step starts at t = {t}, but the last communication point is t = {}",
                self.time
            ));
        }
        if let Some(stop) = self.stop_time {
            if t + h > stop + 1e-9 * stop.abs().max(1.0) {
                return Err(format!(
                    "the step to t = {} goes past the stop time {stop}",
                    t + h
                ));
            }
        }
        // Internal steps restart at every controller tick, so a step is never longer than a tick.
        let internal = self.values.real[super::variables::real::INTERNAL_STEP]
            .min(crate::model::autopilot::TICK);
        let needed = h / internal;
        if needed > MAX_INTERNAL_STEPS {
            return Err(format!(
                "the step of {h} s needs {needed:.3e} internal steps of {internal} s; at most {MAX_INTERNAL_STEPS:.0e} per call"
            ));
        }
        let mut status = fmi2Status::OK;
        for (slot, message) in bindings::ignored_inputs(&self.values) {
            if self.warned & (1 << slot) == 0 {
                self.warned |= 1 << slot;
                self.warn(&format!("fmi2DoStep: {message}"));
                status = fmi2Status::Warning;
            }
        }
        let tunables = bindings::tunables(&self.values);
        let inputs = bindings::inputs(&self.values);
        let Some(sim) = self.sim.as_mut() else {
            return Err("no model: the instance was not initialized".into());
        };
        sim.set_tunables(tunables);
        let end = sim.step(h, &inputs);
        if end == StepEnd::Diverged {
            return Err(format!(
                "the model diverged (a state became infinite or NaN) in the step from t = {t}; it is left as it \
                 was before the step. Check the start state (e.g. |theta| near pi/2) and the current inputs"
            ));
        }
        self.time = sim.time();
        bindings::write_outputs(sim, &mut self.values);
        if let StepEnd::PathEnd { time } = end {
            self.machine = Machine::StepFailed;
            self.terminated = true;
            self.logger.log(
                fmi2Status::Discard,
                Category::Discard,
                &format!("fmi2DoStep: the path is complete at t = {time}; the simulation ends here (stop_at_path_end)"),
            );
            return Ok(fmi2Status::Discard);
        }
        Ok(status)
    }

    /// What `fmi2GetBooleanStatus(fmi2Terminated)` answers.
    pub fn terminated(&self) -> bool {
        self.terminated
    }

    // ---- saved states -----------------------------------------------------------------------------------

    pub fn snapshot(&self) -> Snapshot {
        Snapshot {
            machine: self.machine,
            values: self.values.clone(),
            sim: self.sim.clone(),
            start_time: self.start_time,
            stop_time: self.stop_time,
            time: self.time,
            terminated: self.terminated,
        }
    }

    pub fn restore(&mut self, s: &Snapshot) {
        self.machine = s.machine;
        self.values = s.values.clone();
        self.sim = s.sim.clone();
        self.start_time = s.start_time;
        self.stop_time = s.stop_time;
        self.time = s.time;
        self.terminated = s.terminated;
        self.outputs_stale = true;
    }
}

#[cfg(test)]
mod tests {
    use super::super::variables::{boolean, by_name, real, string};
    use super::*;

    fn vr(name: &str) -> u32 {
        by_name(name).unwrap().vr
    }

    fn in_initialization_mode() -> Instance {
        let mut i = Instance::new("t", Logger::new(None, std::ptr::null_mut(), "t", false));
        i.setup_experiment(0.0, None).unwrap();
        i.enter_initialization_mode().unwrap();
        i
    }

    fn initialized() -> Instance {
        let mut i = in_initialization_mode();
        i.exit_initialization_mode().unwrap();
        i
    }

    #[test]
    fn bad_values_are_refused_and_change_nothing() {
        let mut i = initialized();
        let before = i.values().clone();
        let err = i
            .set_real(&[vr("n"), vr("delta_r")], &[0.5, f64::NAN])
            .unwrap_err();
        assert!(err.contains("delta_r") && err.contains("finite"), "{err}");
        assert_eq!(
            i.values(),
            &before,
            "the valid first value was not applied either"
        );
        let err = i.set_real(&[vr("start.x")], &[1.0]).unwrap_err();
        assert!(err.contains("fixed parameter"), "{err}");
        let err = i.set_integer(&[vr("n")], &[1]).unwrap_err();
        assert!(err.contains("is a Real, not a Integer"), "{err}");
        let err = i.set_real(&[vr("x")], &[1.0]).unwrap_err();
        assert!(err.contains("output"), "{err}");
        let err = i.set_real(&[123_456], &[1.0]).unwrap_err();
        assert!(err.contains("unknown value reference 123456"), "{err}");
        // Tunables may change between steps.
        i.set_real(&[vr("lookahead")], &[5.0]).unwrap();
        assert_eq!(i.values().real[real::LOOKAHEAD], 5.0);
        let err = i.set_real(&[vr("lookahead")], &[0.0]).unwrap_err();
        assert!(err.contains("below its minimum"), "{err}");
    }

    #[test]
    fn malformed_waypoints_fail_exit_initialization_with_the_reason() {
        let mut i = in_initialization_mode();
        i.set_string(&[vr("waypoints")], &["0,0,0; 1,2".into()])
            .unwrap();
        let err = i.exit_initialization_mode().unwrap_err();
        assert!(
            err.contains("waypoints: waypoint 2 (\"1,2\") has 2 coordinates"),
            "{err}"
        );
    }

    #[test]
    fn getters_in_initialization_mode_answer_from_the_parameters_set_so_far() {
        let mut i = in_initialization_mode();
        i.set_boolean(&[vr("start.align_to_path")], &[0]).unwrap();
        i.set_real(&[vr("start.y")], &[2.0]).unwrap();
        i.set_string(&[vr("waypoints")], &["0,0,0; 100,0,0".into()])
            .unwrap();
        let mut out = [0.0; 2];
        i.get_real(&[vr("y"), vr("e")], &mut out).unwrap();
        assert_eq!(out, [2.0, 2.0]);
        let s = i.get_string(&[vr("path")]).unwrap();
        assert_eq!(s[0].to_str().unwrap(), "0.0,0.0,0.0; 100.0,0.0,0.0");
        assert!(!i.values().boolean[boolean::PATH_COMPLETE]);
        assert_eq!(i.values().string[string::WAYPOINTS], "0,0,0; 100,0,0");
    }

    #[test]
    fn steps_must_continue_from_the_last_communication_point() {
        let mut i = initialized();
        assert!(i.do_step(0.0, 0.1).is_ok());
        let err = i.do_step(0.0, 0.1).unwrap_err();
        assert!(err.contains("last communication point is t = 0.1"), "{err}");
        assert!(
            i.do_step(0.1 + 1e-12, 0.1).is_ok(),
            "within 1e-9 is the same point"
        );
        assert!(i.do_step(i.time(), 0.0).unwrap_err().contains("positive"));
        assert!(i.do_step(i.time(), -1.0).is_err());
        assert!(i.do_step(i.time(), f64::INFINITY).is_err());
    }

    #[test]
    fn a_diverging_model_is_refused_and_keeps_its_last_good_values() {
        let mut i = in_initialization_mode();
        i.set_boolean(&[vr("start.align_to_path")], &[0]).unwrap();
        i.set_real(&[vr("start.u_r")], &[1e200]).unwrap();
        i.exit_initialization_mode().unwrap();
        let before = i.values().clone();
        let err = i.do_step(0.0, 0.1).unwrap_err();
        assert!(err.contains("diverged"), "{err}");
        assert_eq!(i.values(), &before);
        let err = i.do_step(0.0, 1e6).unwrap_err();
        assert!(err.contains("internal steps"), "{err}");
    }
}

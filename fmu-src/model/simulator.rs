//! The whole model of one FMU instance in plain Rust: vehicle, integrator, guidance, current and autopilots on
//! their 0.1 s clock. The FMI layer only moves numbers in and out of it.

use super::actuators::Commands;
use super::autopilot::{AutopilotSettings, Autopilots, TICK};
use super::current::{Current, CurrentConfig};
use super::dynamics::{ground_velocity, Lauv, State};
use super::guidance::{end_reached, Guidance};
use super::integrator::{partition, Integrator, Plant};
use super::observation::{ObservationInputs, Observations};
use super::path::{Path, PathError};
use nalgebra::{Vector2, Vector3};
use std::fmt;

/// Where the path comes from.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum PathSource {
    /// `"x,y,z; x,y,z; ..."`.
    Waypoints(String),
    /// The seeded training generator.
    Random { seed: u64, n_waypoints: usize },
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
    pub fin_time_constant: f64,
    pub current: CurrentConfig,
    pub stop_at_path_end: bool,
    pub tunables: Tunables,
}

/// What may change between steps.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Tunables {
    pub lookahead: f64,
    pub autopilot: AutopilotSettings,
    pub external: ExternalSetpoints,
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
            path: PathSource::Waypoints(super::path::TEST_PATH.into()),
            start: [0.0; 12],
            align_to_path: true,
            fin_time_constant: 0.2,
            current: CurrentConfig::default(),
            stop_at_path_end: false,
            tunables: Tunables {
                lookahead: 3.0,
                autopilot: AutopilotSettings::default(),
                external: ExternalSetpoints::default(),
            },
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
    fn validate(&self) -> Result<(), ConfigError> {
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
        if !(self.fin_time_constant.is_finite() && self.fin_time_constant >= 0.0) {
            return Err(ConfigError(format!(
                "fin_time_constant must be >= 0, got {}",
                self.fin_time_constant
            )));
        }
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
        if let PathSource::Random { n_waypoints, .. } = self.path {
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
        })
    }
}

/// Inputs held over a communication step.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Inputs {
    pub commands: Commands,
    pub current: Vector3<f64>,
    pub setpoints: Setpoints,
}

/// How a step ended.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum StepEnd {
    /// The whole communication step was taken.
    Complete,
    /// `stop_at_path_end`: the path completed at this time, inside the step.
    PathEnd { time: f64 },
    /// The integration blew up (a state became infinite or NaN); the model is as it was before the step.
    Diverged,
}

#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Simulator {
    #[serde(skip)]
    lauv: Lauv,
    config: Config,
    path: Path,
    start_time: f64,
    m: Motion,
}

/// Everything that changes as the model runs; no heap data, so a step can save and restore it for free.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
struct Motion {
    plant: Plant,
    time: f64,
    /// Controller ticks taken; tick k is due at `start_time + k TICK`.
    ticks: u64,
    autopilots: Autopilots,
    current: Current,
    applied: Commands,
    current_total: Vector3<f64>,
    guidance: Guidance,
    /// The setpoint inputs held over the current communication step.
    setpoints: Setpoints,
    path_complete: bool,
}

impl Simulator {
    pub fn new(config: Config, start_time: f64, inputs: &Inputs) -> Result<Simulator, ConfigError> {
        config.validate()?;
        let path = config.build_path()?;
        let mut x = State::from_column_slice(&config.start);
        if config.align_to_path {
            x[4] = path.elevation(0);
            x[5] = path.azimuth(0);
        }
        let mut sim = Simulator {
            lauv: Lauv::default(),
            m: Motion {
                current: Current::new(config.current),
                plant: Plant {
                    x,
                    fins: Vector2::zeros(),
                },
                time: start_time,
                ticks: 0,
                autopilots: Autopilots::default(),
                applied: Commands::default(),
                current_total: Vector3::zeros(),
                guidance: Guidance::default(),
                setpoints: inputs.setpoints,
                path_complete: false,
            },
            config,
            path,
            start_time,
        };
        sim.refresh(inputs);
        sim.update_guidance();
        Ok(sim)
    }

    pub fn time(&self) -> f64 {
        self.m.time
    }

    pub fn path(&self) -> &Path {
        &self.path
    }

    pub fn set_tunables(&mut self, tunables: Tunables) {
        self.config.tunables = tunables;
    }

    fn tick_time(&self, k: u64) -> f64 {
        self.start_time + k as f64 * TICK
    }

    /// The commands and current in effect from now on.
    fn refresh(&mut self, inputs: &Inputs) {
        self.m.applied = self
            .m
            .autopilots
            .select(&self.config.tunables.autopilot, &inputs.commands);
        self.m.current_total = inputs.current + self.m.current.velocity();
        self.m.setpoints = inputs.setpoints;
        // The tick at the start of a step sees the setpoints set at this communication point.
        self.apply_setpoints();
    }

    /// The external setpoints replace the line-of-sight targets where switched on.
    fn apply_setpoints(&mut self) {
        let external = self.config.tunables.external;
        if external.course {
            self.m.guidance.chi_d = self.m.setpoints.chi_d;
        }
        if external.elevation {
            self.m.guidance.upsilon_d = self.m.setpoints.upsilon_d;
        }
    }

    /// The surge speed the surge PI and the observations aim at.
    fn desired_speed(&self) -> f64 {
        if self.config.tunables.external.surge {
            self.m.setpoints.u_d
        } else {
            self.config.tunables.autopilot.u_d
        }
    }

    fn update_guidance(&mut self) {
        let x = &self.m.plant.x;
        let p = Vector3::new(x[0], x[1], x[2]);
        let p_dot = ground_velocity(x, &self.m.current_total);
        self.m.guidance = Guidance::evaluate(
            &self.path,
            &p,
            x[4],
            x[5],
            &p_dot,
            self.config.tunables.lookahead,
        );
        self.apply_setpoints();
        if !self.m.path_complete && self.m.guidance.at_end(&self.path, &p) {
            self.m.path_complete = true;
        }
    }

    fn tick(&mut self, inputs: &Inputs) {
        let settings = AutopilotSettings {
            u_d: self.desired_speed(),
            ..self.config.tunables.autopilot
        };
        self.m
            .autopilots
            .tick(&settings, self.m.plant.x[6], &self.m.guidance);
        if self.m.ticks > 0 {
            self.m.current.tick(TICK);
        }
        self.m.ticks += 1;
        self.refresh(inputs);
    }

    /// One internal step; true when it completed the path and the run is to stop there.
    fn internal_step(&mut self, h: f64) -> bool {
        let was_complete = self.m.path_complete;
        self.m.plant.step(
            &self.lauv,
            self.config.integrator,
            &self.m.applied,
            &self.m.current_total,
            h,
            self.config.fin_time_constant,
        );
        self.latch_path_end();
        self.config.stop_at_path_end && self.m.path_complete && !was_complete
    }

    /// After every internal step: only the closest point, to latch the end of the path at the exact internal
    /// step. The rest of the guidance is needed at the ticks and the communication points only.
    fn latch_path_end(&mut self) {
        if !self.m.path_complete {
            let x = &self.m.plant.x;
            let p = Vector3::new(x[0], x[1], x[2]);
            let c = self.path.closest(&p);
            self.m.path_complete = end_reached(&self.path, c.s, c.segment, &p);
        }
    }

    /// Advances by the communication step `h` (> 0) with inputs held. Internal steps restart at every
    /// controller tick, so the result does not depend on how a master cuts its steps at the ticks. A step
    /// that diverges is undone.
    pub fn step(&mut self, h: f64, inputs: &Inputs) -> StepEnd {
        let before = self.m.clone();
        let end = self.advance(h, inputs);
        if self.is_finite() {
            end
        } else {
            self.m = before;
            StepEnd::Diverged
        }
    }

    fn advance(&mut self, h: f64, inputs: &Inputs) -> StepEnd {
        let t_end = self.m.time + h;
        let tol = 1e-9 * t_end.abs().max(1.0);
        self.refresh(inputs);
        loop {
            if self.tick_time(self.m.ticks) <= self.m.time + tol {
                self.tick(inputs);
            }
            let next_tick = self.tick_time(self.m.ticks);
            let segment_end = if next_tick < t_end - tol {
                next_tick
            } else {
                t_end
            };
            let start = self.m.time;
            let cut = partition(segment_end - start, self.config.internal_step);
            for i in 0..cut.count {
                let stop = self.internal_step(cut.step);
                self.m.time = start + (i + 1) as f64 * cut.step;
                if stop {
                    self.update_guidance();
                    return StepEnd::PathEnd { time: self.m.time };
                }
            }
            if cut.partial > 0.0 && self.internal_step(cut.partial) {
                self.m.time = segment_end;
                self.update_guidance();
                return StepEnd::PathEnd { time: self.m.time };
            }
            self.m.time = segment_end;
            // What the next tick and the outputs see: the guidance with the current of this segment.
            self.update_guidance();
            if segment_end == t_end {
                return StepEnd::Complete;
            }
        }
    }

    /// False once the integration has blown up (NaN or infinite state or fins).
    fn is_finite(&self) -> bool {
        self.m.plant.x.iter().all(|v| v.is_finite())
            && self.m.plant.fins.iter().all(|v| v.is_finite())
    }

    pub fn outputs(&self) -> Outputs {
        let x = self.m.plant.x;
        let observations = Observations::new(&ObservationInputs {
            x: &x,
            guidance: &self.m.guidance,
            u_d: self.desired_speed(),
            n: self.m.applied.n,
            rudder: self.m.plant.fins[0],
            elevator: self.m.plant.fins[1],
        });
        Outputs {
            state: x.into(),
            rudder: self.m.plant.fins[0],
            elevator: self.m.plant.fins[1],
            applied: self.m.applied,
            current_total: self.m.current_total.into(),
            guidance: self.m.guidance,
            path_complete: self.m.path_complete,
            observations,
        }
    }
}

/// Every output of the model at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Outputs {
    pub state: [f64; 12],
    pub rudder: f64,
    pub elevator: f64,
    pub applied: Commands,
    pub current_total: [f64; 3],
    pub guidance: Guidance,
    pub path_complete: bool,
    pub observations: Observations,
}

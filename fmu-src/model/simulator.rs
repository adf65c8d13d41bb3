//! The whole model of one FMU instance in plain Rust: vehicle, integrator, guidance, current and autopilots on
//! their 0.1 s clock. The FMI layer only moves numbers in and out of it.

use super::actuators::{Commands, DelayLine};
use super::autopilot::{AutopilotSettings, Autopilots, TICK};
use super::current::Current;
use super::dynamics::{ground_velocity, Lauv, State};
use super::gnc::rzyx;
use super::guidance::{end_reached, Guidance};
use super::integrator::{partition, Plant};
use super::observation::{self, ObservationInputs, Observations};
use super::obstacles::collisions::{clearance, Collisions, NO_OBSTACLE};
use super::obstacles::Sphere;
use super::path::Path;
use super::sensors::Sensors;
use super::sonar::Readings;
use nalgebra::{Vector2, Vector3};

mod config;
pub use config::{Config, ConfigError, ExternalSetpoints, PathSource, Setpoints, Tunables};

/// Inputs held over a communication step.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Inputs {
    pub commands: Commands,
    pub current: Vector3<f64>,
    pub setpoints: Setpoints,
    /// Added to the rudder and elevator autopilots' commands, rad (a residual policy's correction).
    pub residual: [f64; 2],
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
#[serde(from = "Saved")]
pub struct Simulator {
    /// Built from `config.vehicle`, and rebuilt from it when a serialized state is read.
    #[serde(skip_serializing)]
    lauv: Lauv,
    config: Config,
    path: Path,
    /// Every sphere in use: the given ones, then the drawn ones.
    spheres: Vec<Sphere>,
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
    sensors: Sensors,
    /// The commands in effect, after the transport delay.
    applied: Commands,
    /// The commands of the last `actuators.delay` ticks, on their way to the actuators.
    delay: DelayLine,
    current_total: Vector3<f64>,
    /// Guidance from the true state: what the scoring outputs, the segment and the end of the path follow.
    guidance: Guidance,
    /// Guidance from the measured state: what the autopilots, the line-of-sight targets and the observations see
    /// (the truth's, copied, with exact sensors).
    control: Guidance,
    /// The setpoint inputs held over the current communication step.
    setpoints: Setpoints,
    path_complete: bool,
    /// The path's line-of-sight targets of the controller side, before the avoidance rule and the setpoints.
    los: [f64; 2],
    /// The sonar's readings, held between its updates.
    sonar: Readings,
    collisions: Collisions,
}

/// A serialized simulator: everything but the vehicle's constant matrices, which come back from the config.
#[derive(serde::Deserialize)]
struct Saved {
    config: Config,
    path: Path,
    spheres: Vec<Sphere>,
    start_time: f64,
    m: Motion,
}

impl From<Saved> for Simulator {
    fn from(s: Saved) -> Simulator {
        Simulator {
            lauv: Lauv::new(s.config.vehicle.clone()),
            config: s.config,
            path: s.path,
            spheres: s.spheres,
            start_time: s.start_time,
            m: s.m,
        }
    }
}

impl Simulator {
    pub fn new(config: Config, start_time: f64, inputs: &Inputs) -> Result<Simulator, ConfigError> {
        config.validate()?;
        let path = config.build_path()?;
        let spheres = config
            .obstacles
            .spheres(&path)
            .map_err(|e| ConfigError(format!("obstacles: {e}")))?;
        let mut x = State::from_column_slice(&config.start);
        if config.align_to_path {
            x[4] = path.elevation(0);
            x[5] = path.azimuth(0);
        }
        let mut sim = Simulator {
            lauv: Lauv::new(config.vehicle.clone()),
            m: Motion {
                current: Current::new(config.current),
                sensors: Sensors::new(config.sensors),
                plant: Plant {
                    x,
                    fins: Vector2::zeros(),
                    thrust: 0.0,
                },
                time: start_time,
                ticks: 0,
                autopilots: Autopilots::default(),
                applied: Commands::default(),
                delay: DelayLine::default(),
                current_total: Vector3::zeros(),
                guidance: Guidance::default(),
                control: Guidance::default(),
                setpoints: inputs.setpoints,
                path_complete: false,
                los: [0.0; 2],
                sonar: Readings::default(),
                collisions: Collisions::start(NO_OBSTACLE),
            },
            config,
            path,
            spheres,
            start_time,
        };
        sim.refresh(inputs);
        sim.m.collisions = Collisions::start(sim.clearance());
        sim.read_sonar();
        sim.update_guidance();
        Ok(sim)
    }

    /// Every sphere in use (`obstacles_in_use`).
    pub fn spheres(&self) -> &[Sphere] {
        &self.spheres
    }

    /// The clearance of the true position to the spheres.
    fn clearance(&self) -> f64 {
        let x = &self.m.plant.x;
        let safety = self.config.obstacles.safety_radius;
        clearance(&Vector3::new(x[0], x[1], x[2]), &self.spheres, safety)
    }

    /// The sonar's readings from the true pose (it sees the obstacles relative to the vehicle, whatever the
    /// navigation error); nothing to do without spheres (the readings stay 0).
    fn read_sonar(&mut self) {
        if self.spheres.is_empty() {
            return;
        }
        let x = &self.m.plant.x;
        let (psi, theta) = (x[5], x[4]);
        let mut closeness = [0.0; observation::READINGS];
        self.config.obstacles.sonar.read(
            &Vector3::new(x[0], x[1], x[2]),
            psi,
            theta,
            &self.spheres,
            &mut closeness,
        );
        self.m.sonar = Readings {
            closeness,
            psi,
            theta,
        };
    }

    /// At the instant of every `period`-th tick (t = 1 s, 2 s, ... by default), whether a step ends there or runs
    /// through it: the sonar from the pose of that instant, and the targets from its readings (the outputs at that
    /// communication point and the tick's autopilots see them).
    fn sonar_if_due(&mut self, tol: f64) {
        let k = self.m.ticks;
        if !self.spheres.is_empty()
            && k > 0
            && k % self.config.obstacles.period == 0
            && (self.tick_time(k) - self.m.time).abs() <= tol
        {
            self.read_sonar();
            self.set_targets();
        }
    }

    /// The controller side's targets: the path's, bent by the avoidance rule on the held readings when it is on
    /// (and there is something to avoid), then replaced by the setpoints where those drive the autopilots.
    fn set_targets(&mut self) {
        let [chi_los, upsilon_los] = self.m.los;
        let (mut chi_d, mut upsilon_d) = (chi_los, upsilon_los);
        if let Some(rule) = self.config.tunables.avoidance {
            if !self.spheres.is_empty() {
                let r = &self.m.sonar;
                (chi_d, upsilon_d) = rule.bend(
                    &self.config.obstacles.sonar,
                    &r.closeness,
                    r.psi,
                    r.theta,
                    chi_los,
                    upsilon_los,
                );
            }
        }
        self.m.control.chi_d = chi_d;
        self.m.control.upsilon_d = upsilon_d;
        self.apply_setpoints();
    }

    pub fn time(&self) -> f64 {
        self.m.time
    }

    pub fn path(&self) -> &Path {
        &self.path
    }

    pub fn config(&self) -> &Config {
        &self.config
    }

    pub fn set_tunables(&mut self, tunables: Tunables) {
        self.config.tunables = tunables;
    }

    fn tick_time(&self, k: u64) -> f64 {
        self.start_time + k as f64 * TICK
    }

    /// The commands the autopilots and the inputs give now, before the transport delay.
    fn selected(&self, inputs: &Inputs) -> Commands {
        self.m.autopilots.select(
            &self.config.tunables.autopilot,
            &inputs.commands,
            inputs.residual,
        )
    }

    /// The commands and current in effect from now on. Without a transport delay a command takes effect at the
    /// communication point it is set at; with one, commands go through the delay line at the ticks only.
    fn refresh(&mut self, inputs: &Inputs) {
        if self.config.actuators.delay == 0 {
            self.m.applied = self.selected(inputs);
        }
        self.m.current_total = inputs.current + self.m.current.velocity();
        self.m.setpoints = inputs.setpoints;
        // The tick at the start of a step sees the setpoints set at this communication point.
        self.apply_setpoints();
    }

    /// The external setpoints replace the line-of-sight targets where switched on.
    fn apply_setpoints(&mut self) {
        let external = self.config.tunables.external;
        if external.course {
            self.m.control.chi_d = self.m.setpoints.chi_d;
        }
        if external.elevation {
            self.m.control.upsilon_d = self.m.setpoints.upsilon_d;
        }
    }

    /// The state as the sensors report it.
    fn measured(&self) -> State {
        self.m.sensors.measure(&self.m.plant.x)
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
        let lookahead = self.config.tunables.lookahead;
        self.m.guidance = Guidance::evaluate(&self.path, &p, x[4], x[5], &p_dot, lookahead);
        self.update_control();
        if !self.m.path_complete && self.m.guidance.at_end(&self.path, &p) {
            self.m.path_complete = true;
        }
    }

    /// The controller side's guidance: the truth's with exact sensors, else evaluated from the measured state.
    fn update_control(&mut self) {
        self.m.control = if self.m.sensors.exact() {
            self.m.guidance
        } else {
            let xm = self.measured();
            let pm = Vector3::new(xm[0], xm[1], xm[2]);
            let pm_dot = ground_velocity(&xm, &self.m.current_total);
            let lookahead = self.config.tunables.lookahead;
            Guidance::evaluate(&self.path, &pm, xm[4], xm[5], &pm_dot, lookahead)
        };
        self.m.los = [self.m.control.chi_d, self.m.control.upsilon_d];
        self.set_targets();
    }

    fn tick(&mut self, inputs: &Inputs) {
        let settings = AutopilotSettings {
            u_d: self.desired_speed(),
            ..self.config.tunables.autopilot
        };
        if self.m.ticks > 0 {
            // The measurement of this tick, and the controller-side guidance from it (the truth's guidance is
            // already that of this instant: the segment that ends at a tick evaluates it).
            self.m.sensors.tick(TICK);
            if !self.m.sensors.exact() {
                self.update_control();
            }
        }
        let u_r = self.measured()[6];
        self.m.autopilots.tick(&settings, u_r, &self.m.control);
        if self.m.ticks > 0 {
            self.m.current.tick(TICK);
        }
        self.m.ticks += 1;
        self.refresh(inputs);
        let delay = self.config.actuators.delay;
        if delay > 0 {
            self.m.applied = self.m.delay.push(self.selected(inputs), delay);
        }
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
            &self.config.actuators,
        );
        if !self.spheres.is_empty() {
            let c = self.clearance();
            self.m.collisions.update(c);
        }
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
            self.sonar_if_due(tol);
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
        let measured = self.measured();
        let observations = Observations::new(&ObservationInputs {
            x: &measured,
            guidance: &self.m.control,
            u_d: self.desired_speed(),
            n: self.m.applied.n,
            rudder: self.m.plant.fins[0],
            elevator: self.m.plant.fins[1],
        });
        // The scoring outputs are the truth's; the line-of-sight targets are what the controllers aim at.
        let guidance = Guidance {
            chi_d: self.m.control.chi_d,
            upsilon_d: self.m.control.upsilon_d,
            ..self.m.guidance
        };
        Outputs {
            state: x.into(),
            measured: measured.into(),
            rudder: self.m.plant.fins[0],
            elevator: self.m.plant.fins[1],
            thrust: self.m.plant.thrust,
            applied: self.m.applied,
            autopilot: self.m.autopilots.output,
            current_total: self.m.current_total.into(),
            guidance,
            path_complete: self.m.path_complete,
            observations,
        }
    }
}

/// The collision-avoidance outputs at one instant (kept apart from [`Outputs`]: nothing computes them unless asked).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ColavOutputs {
    pub state: ColavState,
    /// The held readings, row by row.
    pub sonar: [f64; observation::READINGS],
    pub obs_colav: [f64; observation::COLAV],
}

/// The collision-avoidance outputs that change at every step: all but the readings and their pooled blocks,
/// which change only at the sonar's updates (and never without obstacles).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ColavState {
    /// The path's line-of-sight targets, whatever the avoidance rule and the setpoint switches do with them.
    pub chi_los: f64,
    pub upsilon_los: f64,
    /// The first [`observation::COLAV_STATE`] entries of `obs_colav`.
    pub obs_colav: [f64; observation::COLAV_STATE],
    pub collisions: Collisions,
}

impl Simulator {
    pub fn colav_state(&self) -> ColavState {
        let measured = self.measured();
        let [chi_los, upsilon_los] = self.m.los;
        // the total current acting on the vehicle, in the body frame of the measured attitude
        let current_body =
            rzyx(measured[3], measured[4], measured[5]).transpose() * self.m.current_total;
        ColavState {
            chi_los,
            upsilon_los,
            obs_colav: observation::colav_state(
                &measured,
                &current_body,
                &self.m.control,
                chi_los,
                upsilon_los,
            ),
            collisions: self.m.collisions,
        }
    }

    /// The held readings, row by row (rows from the lowest ray up, columns from port to starboard).
    pub fn sonar(&self) -> &[f64; observation::READINGS] {
        &self.m.sonar.closeness
    }

    pub fn colav_outputs(&self) -> ColavOutputs {
        let state = self.colav_state();
        let mut obs_colav = [0.0; observation::COLAV];
        obs_colav[..observation::COLAV_STATE].copy_from_slice(&state.obs_colav);
        obs_colav[observation::COLAV_STATE..].copy_from_slice(&observation::pool(self.sonar()));
        ColavOutputs {
            state,
            sonar: *self.sonar(),
            obs_colav,
        }
    }
}

/// Every output of the model at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Outputs {
    pub state: [f64; 12],
    /// The state as the sensors report it.
    pub measured: [f64; 12],
    pub rudder: f64,
    pub elevator: f64,
    /// The thrust in effect after the thrust lag, a fraction of `thrust_max`.
    pub thrust: f64,
    /// The commands in effect (after the residuals, the clamp and the transport delay).
    pub applied: Commands,
    /// The autopilots' own commands, before the residuals (held while an autopilot is switched off).
    pub autopilot: Commands,
    pub current_total: [f64; 3],
    pub guidance: Guidance,
    pub path_complete: bool,
    pub observations: Observations,
}

//! The classical controllers of MODEL.md §9: discrete PI/PID on a 0.1 s clock with anti-windup.

use super::actuators::{Commands, FIN_MAX};
use super::gnc::ssa;
use super::guidance::Guidance;

/// The controllers' sample time, s, and the communication step every agent acts at: the Rust side's one constant
/// for it (the suites file's `step` and Python's `basics.registry.STEP` hold the same 0.1 s).
pub const TICK: f64 = 0.1;

/// A discrete PID: integral `I += err dt` unless the last output saturated, derivative by backward difference
/// (0 at the first tick), output clamped to `[lo, hi]`.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Pid {
    integral: f64,
    previous: Option<f64>,
    last_output: f64,
    lo: f64,
    hi: f64,
}

#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Gains {
    pub kp: f64,
    pub ki: f64,
    pub kd: f64,
}

impl Pid {
    pub fn new(lo: f64, hi: f64) -> Pid {
        Pid {
            integral: 0.0,
            previous: None,
            last_output: 0.0,
            lo,
            hi,
        }
    }

    pub fn tick(&mut self, err: f64, gains: &Gains, dt: f64) -> f64 {
        if self.last_output.abs() < 1.0 {
            self.integral += err * dt;
        }
        let derivative = self.previous.map_or(0.0, |p| (err - p) / dt);
        self.previous = Some(err);
        let out = (gains.kp * err + gains.ki * self.integral + gains.kd * derivative)
            .clamp(self.lo, self.hi);
        self.last_output = out;
        out
    }

    pub fn integral(&self) -> f64 {
        self.integral
    }
}

/// Which actuators the autopilots drive, their gains and the desired speed (the FMU's tunable parameters).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct AutopilotSettings {
    pub surge: bool,
    pub rudder: bool,
    pub elevator: bool,
    pub surge_gains: Gains,
    pub rudder_gains: Gains,
    pub elevator_gains: Gains,
    pub u_d: f64,
}

impl Default for AutopilotSettings {
    fn default() -> Self {
        AutopilotSettings {
            surge: true,
            rudder: true,
            elevator: true,
            surge_gains: Gains {
                kp: 2.0,
                ki: 1.5,
                kd: 0.0,
            },
            rudder_gains: Gains {
                kp: 1.8,
                ki: 0.01,
                kd: 0.035,
            },
            elevator_gains: Gains {
                kp: 3.5,
                ki: 0.05,
                kd: 0.03,
            },
            u_d: 1.5,
        }
    }
}

/// The three controllers and their held outputs.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Autopilots {
    surge: Pid,
    course: Pid,
    elevation: Pid,
    /// Outputs held between ticks.
    pub output: Commands,
}

impl Default for Autopilots {
    fn default() -> Self {
        Autopilots {
            surge: Pid::new(0.0, 1.0),
            course: Pid::new(-1.0, 1.0),
            elevation: Pid::new(-1.0, 1.0),
            output: Commands::default(),
        }
    }
}

impl Autopilots {
    /// One tick of the enabled controllers from the surge speed `u_r` and the guidance. The errors are desired
    /// minus actual, normalized as the observations; a positive fin reduces chi and upsilon, hence the minus.
    pub fn tick(&mut self, settings: &AutopilotSettings, u_r: f64, g: &Guidance) {
        if settings.surge {
            let err = (settings.u_d - u_r) / 2.0;
            self.output.n = self.surge.tick(err, &settings.surge_gains, TICK);
        }
        if settings.rudder {
            let err = ssa(g.chi_d - g.chi) / std::f64::consts::PI;
            self.output.rudder = -self.course.tick(err, &settings.rudder_gains, TICK) * FIN_MAX;
        }
        if settings.elevator {
            let err = ssa(g.upsilon_d - g.upsilon) / std::f64::consts::PI;
            self.output.elevator =
                -self.elevation.tick(err, &settings.elevator_gains, TICK) * FIN_MAX;
        }
    }

    /// The commands in effect: the autopilot's for the actuators it drives, plus the fin `residual` (rudder,
    /// elevator) on the fins it drives, and the inputs for the others; clamped into range.
    pub fn select(
        &self,
        settings: &AutopilotSettings,
        inputs: &Commands,
        residual: [f64; 2],
    ) -> Commands {
        // A zero residual leaves the autopilot's command as it is, bit for bit (-0.0 + 0.0 would be +0.0).
        let plus = |command: f64, r: f64| if r != 0.0 { command + r } else { command };
        Commands {
            n: if settings.surge {
                self.output.n
            } else {
                inputs.n
            },
            rudder: if settings.rudder {
                plus(self.output.rudder, residual[0])
            } else {
                inputs.rudder
            },
            elevator: if settings.elevator {
                plus(self.output.elevator, residual[1])
            } else {
                inputs.elevator
            },
        }
        .clamped()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const G: Gains = Gains {
        kp: 2.0,
        ki: 1.5,
        kd: 0.0,
    };

    #[test]
    fn pid_integrates_differentiates_and_clamps() {
        let mut pid = Pid::new(-1.0, 1.0);
        let gains = Gains {
            kp: 1.0,
            ki: 2.0,
            kd: 0.1,
        };
        // First tick: no derivative; I = 0.1 * 0.1.
        let out = pid.tick(0.1, &gains, 0.1);
        assert!((out - (0.1 + 2.0 * 0.01)).abs() < 1e-15);
        // Second: derivative (0.3 - 0.1)/0.1 = 2.
        let out = pid.tick(0.3, &gains, 0.1);
        assert!((out - (0.3 + 2.0 * 0.04 + 0.1 * 2.0)).abs() < 1e-12);
        // Clamped, and while saturated the integral holds.
        let out = pid.tick(5.0, &gains, 0.1);
        assert_eq!(out, 1.0);
        let i = pid.integral();
        pid.tick(5.0, &gains, 0.1);
        assert_eq!(pid.integral(), i);
    }

    #[test]
    fn surge_pi_pushes_when_slow_and_rests_when_fast() {
        let mut pid = Pid::new(0.0, 1.0);
        assert!(pid.tick(0.75, &G, 0.1) > 0.9);
        let mut pid = Pid::new(0.0, 1.0);
        assert_eq!(pid.tick(-0.2, &G, 0.1), 0.0);
    }

    #[test]
    fn autopilots_steer_towards_the_line_of_sight() {
        let mut ap = Autopilots::default();
        let s = AutopilotSettings::default();
        // Desired course to starboard of the actual (chi_d > chi) and desired climb: both fins negative.
        let g = Guidance {
            chi: 0.0,
            chi_d: 0.3,
            upsilon: 0.0,
            upsilon_d: 0.2,
            ..Guidance::default()
        };
        ap.tick(&s, 1.0, &g);
        assert!(ap.output.rudder < 0.0 && ap.output.elevator < 0.0 && ap.output.n > 0.0);
        // Switched off: the inputs pass through, clamped.
        let off = AutopilotSettings { rudder: false, ..s };
        let c = ap.select(
            &off,
            &Commands {
                n: 0.0,
                rudder: 3.0,
                elevator: 0.0,
            },
            [0.0, 0.0],
        );
        assert_eq!(c.rudder, FIN_MAX);
        assert_eq!(c.n, ap.output.n);
    }

    #[test]
    fn a_residual_moves_the_autopilots_fin_by_itself_until_saturation_and_only_there() {
        let mut ap = Autopilots::default();
        let s = AutopilotSettings::default();
        let g = Guidance {
            chi_d: 0.05,
            upsilon_d: -0.02,
            ..Guidance::default()
        };
        ap.tick(&s, 1.0, &g);
        let inputs = Commands::default();
        let plain = ap.select(&s, &inputs, [0.0, 0.0]);
        let moved = ap.select(&s, &inputs, [0.1, -0.05]);
        assert_eq!(moved.rudder, ap.output.rudder + 0.1);
        assert_eq!(moved.elevator, ap.output.elevator - 0.05);
        assert_eq!(plain.rudder, ap.output.rudder);
        assert_eq!(moved.n, plain.n);
        // Beyond the fin limit, the clamp holds it at the limit.
        assert_eq!(ap.select(&s, &inputs, [2.0, -2.0]).rudder, FIN_MAX);
        assert_eq!(ap.select(&s, &inputs, [2.0, -2.0]).elevator, -FIN_MAX);
        // A fin on its input ignores the residual.
        let off = AutopilotSettings { rudder: false, ..s };
        assert_eq!(ap.select(&off, &inputs, [0.3, 0.0]).rudder, 0.0);
    }
}

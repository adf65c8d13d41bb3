//! Thrust and fins (MODEL.md §4): command ranges, the input matrix `B(nu_r)`, and the actuators' dynamics: the fin
//! lag, and (INTERFACE.md, "Uncertainty") a thrust lag, a fin rate limit and a transport delay of the commands.

use super::lauv::LauvParams;
use nalgebra::{Matrix6x3, Vector3};

/// Largest fin angle, rad (30 deg).
/// `np.pi / 6` as the authors compute it: 0.5235987755982988 (one ulp below the correctly rounded pi/6).
pub const FIN_MAX: f64 = std::f64::consts::PI / 6.0;

/// Commands to the actuators: thrust `n` in [0, 1] and fin angles in rad.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Commands {
    pub n: f64,
    pub rudder: f64,
    pub elevator: f64,
}

impl Commands {
    /// The commands brought into range: `n` to [0, 1], fins to +-pi/6.
    pub fn clamped(self) -> Commands {
        Commands {
            n: self.n.clamp(0.0, 1.0),
            rudder: self.rudder.clamp(-FIN_MAX, FIN_MAX),
            elevator: self.elevator.clamp(-FIN_MAX, FIN_MAX),
        }
    }
}

/// `B(u_r)` maps `(T, delta_r, delta_s)` to generalized forces.
#[derive(Clone, Debug, PartialEq)]
pub struct InputMatrix {
    y_uudr: f64,
    n_uudr: f64,
    z_uuds: f64,
    m_uuds: f64,
    pub thrust_max: f64,
}

impl InputMatrix {
    pub fn new(p: &LauvParams) -> Self {
        let [y_uudr, n_uudr, z_uuds, m_uuds] = p.fin_control();
        InputMatrix {
            y_uudr,
            n_uudr,
            z_uuds,
            m_uuds,
            thrust_max: p.thrust_max,
        }
    }

    pub fn matrix(&self, u_r: f64) -> Matrix6x3<f64> {
        let uu = u_r * u_r;
        let mut b = Matrix6x3::zeros();
        b[(0, 0)] = 1.0;
        b[(1, 1)] = self.y_uudr * uu;
        b[(5, 1)] = self.n_uudr * uu;
        b[(2, 2)] = self.z_uuds * uu;
        b[(4, 2)] = self.m_uuds * uu;
        b
    }

    /// `B(u_r) tau_in` without forming the matrix.
    pub fn force(&self, u_r: f64, tau_in: &Vector3<f64>) -> nalgebra::Vector6<f64> {
        let uu = u_r * u_r;
        let (rudder, elevator) = (tau_in[1] * uu, tau_in[2] * uu);
        nalgebra::Vector6::new(
            tau_in[0],
            self.y_uudr * rudder,
            self.z_uuds * elevator,
            0.0,
            self.m_uuds * elevator,
            self.n_uudr * rudder,
        )
    }

    /// `tau_in = (T, delta_r, delta_s)` for thrust command `n` and actual fin angles.
    pub fn tau_in(&self, n: f64, rudder: f64, elevator: f64) -> Vector3<f64> {
        Vector3::new(self.thrust_max * n, rudder, elevator)
    }
}

/// The actuators' dynamics between a command and the force it makes. All zero but the fin lag: ideal actuators.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ActuatorConfig {
    /// First-order lag of the fins, s (0: none).
    pub fin_time_constant: f64,
    /// First-order lag of the thrust, s (0: none).
    pub thrust_time_constant: f64,
    /// Largest fin angle rate, rad/s (0: none).
    pub fin_rate_limit: f64,
    /// Transport delay of every command, in 0.1 s controller ticks (0: none).
    pub delay: usize,
}

/// The longest transport delay, in ticks (2 s): the delay line is a fixed array, part of the state that a step
/// copies to undo a diverged step.
pub const MAX_DELAY: usize = 20;

impl Default for ActuatorConfig {
    fn default() -> Self {
        ActuatorConfig {
            fin_time_constant: 0.2,
            thrust_time_constant: 0.0,
            fin_rate_limit: 0.0,
            delay: 0,
        }
    }
}

impl ActuatorConfig {
    pub fn validate(&self) -> Result<(), String> {
        for (name, v) in [
            ("fin_time_constant", self.fin_time_constant),
            ("actuator.thrust_time_constant", self.thrust_time_constant),
            ("actuator.fin_rate_limit", self.fin_rate_limit),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(format!("{name} must be >= 0 and finite, got {v}"));
            }
        }
        if self.delay > MAX_DELAY {
            return Err(format!(
                "actuator.delay must be at most {MAX_DELAY} ticks, got {}",
                self.delay
            ));
        }
        Ok(())
    }

    /// A fin's move over an internal step of length `h`, bounded by the rate limit.
    pub fn limit_fin_step(&self, change: f64, h: f64) -> f64 {
        if self.fin_rate_limit > 0.0 {
            let most = self.fin_rate_limit * h;
            change.clamp(-most, most)
        } else {
            change
        }
    }

    /// A fin's rate, bounded by the rate limit.
    pub fn limit_fin_rate(&self, rate: f64) -> f64 {
        if self.fin_rate_limit > 0.0 {
            rate.clamp(-self.fin_rate_limit, self.fin_rate_limit)
        } else {
            rate
        }
    }
}

/// The transport delay: the commands of the last `delay` ticks, oldest first out.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct DelayLine {
    buffer: [Commands; MAX_DELAY],
    next: usize,
}

impl Default for DelayLine {
    /// Filled with zero commands: no thrust and the fins centred until the first command comes through.
    fn default() -> Self {
        DelayLine {
            buffer: [Commands::default(); MAX_DELAY],
            next: 0,
        }
    }
}

impl DelayLine {
    /// Puts the command of this tick in and returns the one of `delay` ticks ago (`delay` >= 1).
    pub fn push(&mut self, command: Commands, delay: usize) -> Commands {
        let out = self.buffer[self.next];
        self.buffer[self.next] = command;
        self.next = (self.next + 1) % delay;
        out
    }
}

/// One discrete fin-filter step of length `h` (the Euler integrator's lag): `delta <- a cmd + (1 - a) delta`.
pub fn filter_fin(delta: f64, cmd: f64, h: f64, time_constant: f64) -> f64 {
    let a = if time_constant > 0.0 {
        h / (h + time_constant)
    } else {
        1.0
    };
    a * cmd + (1.0 - a) * delta
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn commands_are_clamped_into_range() {
        let c = Commands {
            n: 1.7,
            rudder: -2.0,
            elevator: 0.1,
        }
        .clamped();
        assert_eq!(c.n, 1.0);
        assert_eq!(c.rudder, -FIN_MAX);
        assert_eq!(c.elevator, 0.1);
        assert_eq!(FIN_MAX, 0.5235987755982988);
    }

    #[test]
    fn the_delay_line_returns_each_command_exactly_k_pushes_later() {
        for k in [1, 3, MAX_DELAY] {
            let mut line = DelayLine::default();
            let command = |i: usize| Commands {
                n: i as f64,
                rudder: -(i as f64),
                elevator: 0.5 * i as f64,
            };
            for i in 0..60 {
                let out = line.push(command(i + 1), k);
                let expected = if i >= k {
                    command(i + 1 - k)
                } else {
                    Commands::default()
                };
                assert_eq!(out, expected, "delay {k}, push {i}");
            }
        }
    }

    #[test]
    fn the_rate_limit_bounds_a_move_and_a_rate() {
        let a = ActuatorConfig {
            fin_rate_limit: 0.5,
            ..ActuatorConfig::default()
        };
        assert_eq!(a.limit_fin_step(0.3, 0.01), 0.005);
        assert_eq!(a.limit_fin_step(-0.3, 0.01), -0.005);
        assert_eq!(a.limit_fin_step(0.001, 0.01), 0.001);
        assert_eq!(a.limit_fin_rate(-2.0), -0.5);
        assert_eq!(ActuatorConfig::default().limit_fin_rate(-2.0), -2.0);
        let bad = ActuatorConfig {
            delay: MAX_DELAY + 1,
            ..ActuatorConfig::default()
        };
        assert!(bad
            .validate()
            .unwrap_err()
            .starts_with("actuator.delay must be at most 20"));
    }

    #[test]
    fn fin_filter_follows_the_lag() {
        assert!((filter_fin(0.0, 0.3, 0.1, 0.2) - 0.1).abs() < 1e-15);
        assert_eq!(filter_fin(0.0, 0.3, 0.1, 0.0), 0.3);
    }
}

//! The two fixed-step integrators of MODEL.md §5 and the partition of a step into internal steps.

use super::actuators::{filter_fin, ActuatorConfig, Commands};
use super::dynamics::{Lauv, State};
use super::gnc::ssa;
use nalgebra::{Vector2, Vector3};

#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Integrator {
    /// Classical RK4 on the state with the fin angles appended, the current evaluated at every stage.
    Rk4,
    /// Explicit Euler after a discrete fin filter, current frozen at the start of the step (the authors' step).
    Euler,
}

/// The integrated part of the vehicle: the 12 states, the actual fin angles `(rudder, elevator)` and the thrust in
/// effect (a fraction of `thrust_max`; the command itself without a thrust lag).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Plant {
    pub x: State,
    pub fins: Vector2<f64>,
    pub thrust: f64,
}

impl Plant {
    /// Advances by one internal step of length `h` with the (clamped) commands and a NED current.
    pub fn step(
        &mut self,
        lauv: &Lauv,
        integrator: Integrator,
        cmd: &Commands,
        current_ned: &Vector3<f64>,
        h: f64,
        actuators: &ActuatorConfig,
    ) {
        match integrator {
            Integrator::Euler => self.euler(lauv, cmd, current_ned, h, actuators),
            Integrator::Rk4 => self.rk4(lauv, cmd, current_ned, h, actuators),
        }
        for i in 3..6 {
            self.x[i] = ssa(self.x[i]);
        }
    }

    fn euler(
        &mut self,
        lauv: &Lauv,
        cmd: &Commands,
        current_ned: &Vector3<f64>,
        h: f64,
        a: &ActuatorConfig,
    ) {
        let t_fin = a.fin_time_constant;
        let targets = [cmd.rudder, cmd.elevator];
        for (fin, target) in self.fins.iter_mut().zip(targets) {
            *fin = moved(a, *fin, filter_fin(*fin, target, h, t_fin), h);
        }
        self.thrust = if a.thrust_time_constant > 0.0 {
            filter_fin(self.thrust, cmd.n, h, a.thrust_time_constant)
        } else {
            cmd.n
        };
        let tau = lauv.input.tau_in(self.thrust, self.fins[0], self.fins[1]);
        // The current is the NED one at the start of the step, held: one Euler stage.
        self.x += lauv.derivative_in_current(&self.x, &tau, current_ned) * h;
    }

    fn rk4(
        &mut self,
        lauv: &Lauv,
        cmd: &Commands,
        current_ned: &Vector3<f64>,
        h: f64,
        a: &ActuatorConfig,
    ) {
        let target = Vector2::new(cmd.rudder, cmd.elevator);
        let t_fin = a.fin_time_constant;
        if t_fin <= 0.0 {
            // No lag: the fins jump to the command at the step's start, as far as the rate limit lets them.
            self.fins = Vector2::new(
                moved(a, self.fins[0], target[0], h),
                moved(a, self.fins[1], target[1], h),
            );
        }
        let t_thrust = a.thrust_time_constant;
        // The actuators' states ride along with the vehicle's: (x, fins, thrust).
        let f = |x: &State, fins: &Vector2<f64>, thrust: f64| -> (State, Vector2<f64>, f64) {
            let n = if t_thrust > 0.0 { thrust } else { cmd.n };
            let tau = lauv.input.tau_in(n, fins[0], fins[1]);
            let fin_rate = if t_fin > 0.0 {
                ((target - fins) / t_fin).map(|r| a.limit_fin_rate(r))
            } else {
                Vector2::zeros()
            };
            let thrust_rate = if t_thrust > 0.0 {
                (cmd.n - thrust) / t_thrust
            } else {
                0.0
            };
            // nu_c = R(Theta)^T v_c^n at this stage's attitude, through derivative_in_current.
            (
                lauv.derivative_in_current(x, &tau, current_ned),
                fin_rate,
                thrust_rate,
            )
        };
        let (x0, d0, n0) = (self.x, self.fins, self.thrust);
        let (k1, l1, m1) = f(&x0, &d0, n0);
        let (k2, l2, m2) = f(
            &(x0 + k1 * (h / 2.0)),
            &(d0 + l1 * (h / 2.0)),
            n0 + m1 * (h / 2.0),
        );
        let (k3, l3, m3) = f(
            &(x0 + k2 * (h / 2.0)),
            &(d0 + l2 * (h / 2.0)),
            n0 + m2 * (h / 2.0),
        );
        let (k4, l4, m4) = f(&(x0 + k3 * h), &(d0 + l3 * h), n0 + m3 * h);
        self.x = x0 + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
        self.fins = d0 + (l1 + l2 * 2.0 + l3 * 2.0 + l4) * (h / 6.0);
        self.thrust = if t_thrust > 0.0 {
            n0 + (m1 + m2 * 2.0 + m3 * 2.0 + m4) * (h / 6.0)
        } else {
            cmd.n
        };
    }
}

/// A fin's new angle `to` from `from` after an internal step of `h`, within the rate limit (without one, `to`
/// itself, bit for bit).
fn moved(a: &ActuatorConfig, from: f64, to: f64, h: f64) -> f64 {
    if a.fin_rate_limit > 0.0 {
        from + a.limit_fin_step(to - from, h)
    } else {
        to
    }
}

/// How an interval of length `span` is cut into internal steps of nominal length `h`: `count` equal steps of
/// `step`, then, if `partial > 0`, one partial step of that length. A span within `1e-9 h` of a multiple of
/// `h` is that multiple (masters' step sizes drift by an ulp: 0.7 - 0.6 < 0.1).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Partition {
    pub count: u64,
    pub step: f64,
    pub partial: f64,
}

pub fn partition(span: f64, h: f64) -> Partition {
    let k = (span / h).round();
    if k >= 1.0 && (span - k * h).abs() <= 1e-9 * h {
        return Partition {
            count: k as u64,
            step: span / k,
            partial: 0.0,
        };
    }
    let full = (span / h).floor().max(0.0);
    Partition {
        count: full as u64,
        step: h,
        partial: span - full * h,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn partition_absorbs_ulp_drift_and_ends_with_an_exact_partial_step() {
        let p = partition(0.7 - 0.6, 0.1);
        assert_eq!((p.count, p.partial), (1, 0.0));
        assert!((p.step - (0.7 - 0.6)).abs() < 1e-17);
        let p = partition(0.1, 0.01);
        assert_eq!((p.count, p.partial), (10, 0.0));
        let p = partition(0.25, 0.1);
        assert_eq!(p.count, 2);
        assert!((p.partial - 0.05).abs() < 1e-15);
        assert_eq!(p.count as f64 * p.step + p.partial, 0.25);
        let p = partition(0.004, 0.01);
        assert_eq!((p.count, p.partial), (0, 0.004));
    }
}

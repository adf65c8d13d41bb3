//! The two fixed-step integrators of MODEL.md §5 and the partition of a step into internal steps.

use super::actuators::{filter_fin, Commands};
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

/// The integrated part of the vehicle: the 12 states and the actual fin angles `(rudder, elevator)`.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Plant {
    pub x: State,
    pub fins: Vector2<f64>,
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
        fin_time_constant: f64,
    ) {
        match integrator {
            Integrator::Euler => self.euler(lauv, cmd, current_ned, h, fin_time_constant),
            Integrator::Rk4 => self.rk4(lauv, cmd, current_ned, h, fin_time_constant),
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
        t_fin: f64,
    ) {
        self.fins[0] = filter_fin(self.fins[0], cmd.rudder, h, t_fin);
        self.fins[1] = filter_fin(self.fins[1], cmd.elevator, h, t_fin);
        let tau = lauv.input.tau_in(cmd.n, self.fins[0], self.fins[1]);
        // The current is the NED one at the start of the step, held: one Euler stage.
        self.x += lauv.derivative_in_current(&self.x, &tau, current_ned) * h;
    }

    fn rk4(&mut self, lauv: &Lauv, cmd: &Commands, current_ned: &Vector3<f64>, h: f64, t_fin: f64) {
        let target = Vector2::new(cmd.rudder, cmd.elevator);
        if t_fin <= 0.0 {
            self.fins = target;
        }
        let f = |x: &State, fins: &Vector2<f64>| -> (State, Vector2<f64>) {
            let tau = lauv.input.tau_in(cmd.n, fins[0], fins[1]);
            let fin_rate = if t_fin > 0.0 {
                (target - fins) / t_fin
            } else {
                Vector2::zeros()
            };
            // nu_c = R(Theta)^T v_c^n at this stage's attitude, through derivative_in_current.
            (lauv.derivative_in_current(x, &tau, current_ned), fin_rate)
        };
        let (x0, d0) = (self.x, self.fins);
        let (k1, l1) = f(&x0, &d0);
        let (k2, l2) = f(&(x0 + k1 * (h / 2.0)), &(d0 + l1 * (h / 2.0)));
        let (k3, l3) = f(&(x0 + k2 * (h / 2.0)), &(d0 + l2 * (h / 2.0)));
        let (k4, l4) = f(&(x0 + k3 * h), &(d0 + l3 * h));
        self.x = x0 + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
        self.fins = d0 + (l1 + l2 * 2.0 + l3 * 2.0 + l4) * (h / 6.0);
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

//! Thrust and fins (MODEL.md §4): command ranges, the input matrix `B(nu_r)` and the fin lag.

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
    fn fin_filter_follows_the_lag() {
        assert!((filter_fin(0.0, 0.3, 0.1, 0.2) - 0.1).abs() < 1e-15);
        assert_eq!(filter_fin(0.0, 0.3, 0.1, 0.0), 0.3);
    }
}

//! The paper's normalized observation vectors (MODEL.md §8, Tables 2 and 3).

use super::actuators::FIN_MAX;
use super::gnc::ssa;
use super::guidance::Guidance;
use nalgebra::SVector;
use std::f64::consts::PI;

/// What the observations are made of.
pub struct ObservationInputs<'a> {
    pub x: &'a SVector<f64, 12>,
    pub guidance: &'a Guidance,
    pub u_d: f64,
    /// Thrust command applied over the last step.
    pub n: f64,
    pub rudder: f64,
    pub elevator: f64,
}

#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Observations {
    pub e2e: [f64; 11],
    pub ct: [f64; 16],
    pub vt: [f64; 16],
}

fn norm(value: f64, max: f64) -> f64 {
    (value / max).clamp(-1.0, 1.0)
}

impl Observations {
    pub fn new(o: &ObservationInputs) -> Observations {
        let x = o.x;
        let g = o.guidance;
        let u_err = o.u_d - x[6];
        let chi_err = ssa(g.chi_d - g.chi);
        let ups_err = ssa(g.upsilon_d - g.upsilon);
        let attitude_rates = [
            norm(x[3], PI),
            norm(x[4], PI),
            norm(x[5], PI),
            norm(x[9], 1.2),
            norm(x[10], 0.4),
            norm(x[11], 0.4),
        ];
        let errors = [
            norm(u_err, 2.0),
            norm(chi_err, PI),
            norm(ups_err, PI),
            norm(g.e, 25.0),
            norm(g.h, 25.0),
        ];
        let mut e2e = [0.0; 11];
        e2e[..6].copy_from_slice(&attitude_rates);
        e2e[6..].copy_from_slice(&errors);
        let mut ct = [0.0; 16];
        ct[0] = norm(x[6], 2.0);
        ct[1] = norm(x[7], 0.3);
        ct[2] = norm(x[8], 0.3);
        ct[3..9].copy_from_slice(&attitude_rates);
        ct[9..14].copy_from_slice(&errors);
        ct[14] = o.n.clamp(-1.0, 1.0);
        let mut vt = ct;
        ct[15] = norm(o.elevator, FIN_MAX);
        vt[15] = norm(o.rudder, FIN_MAX);
        Observations { e2e, ct, vt }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn observations_are_in_the_papers_order_and_clipped() {
        let mut x = SVector::<f64, 12>::zeros();
        x[3] = 0.5; // phi
        x[6] = 1.0; // u_r
        x[7] = 0.9; // v_r: clipped
        x[11] = -0.2; // r
        let g = Guidance {
            e: 5.0,
            h: -50.0,
            chi: 0.1,
            chi_d: 0.3,
            ..Guidance::default()
        };
        let o = Observations::new(&ObservationInputs {
            x: &x,
            guidance: &g,
            u_d: 1.5,
            n: 0.6,
            rudder: 0.1,
            elevator: -FIN_MAX,
        });
        assert!((o.e2e[0] - 0.5 / PI).abs() < 1e-15);
        assert_eq!(o.e2e[5], -0.5);
        assert_eq!(o.e2e[6], 0.25);
        assert!((o.e2e[7] - 0.2 / PI).abs() < 1e-15);
        assert_eq!(o.e2e[9], 0.2);
        assert_eq!(o.e2e[10], -1.0);
        assert_eq!(o.ct[0], 0.5);
        assert_eq!(o.ct[1], 1.0);
        assert_eq!(&o.ct[3..14], &o.e2e[..]);
        assert_eq!(o.ct[14], 0.6);
        assert_eq!(o.ct[15], -1.0);
        assert!((o.vt[15] - 0.1 / FIN_MAX).abs() < 1e-15);
        assert_eq!(&o.vt[..15], &o.ct[..15]);
    }
}

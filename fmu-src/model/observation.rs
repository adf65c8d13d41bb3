//! The paper's normalized observation vectors (MODEL.md §8, Tables 2 and 3).

use super::actuators::FIN_MAX;
use super::gnc::ssa;
use super::guidance::Guidance;
use super::sonar::RAYS;
pub use super::sonar::READINGS;
use nalgebra::{SVector, Vector3};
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

/// `u/2, v/0.3, w/0.3` of the state's velocities (relative to the water), clipped.
fn velocities(x: &SVector<f64, 12>) -> [f64; 3] {
    [norm(x[6], 2.0), norm(x[7], 0.3), norm(x[8], 0.3)]
}

/// `phi/pi, theta/pi, psi/pi, p/1.2, q/0.4, r/0.4`, clipped.
fn attitude_rates(x: &SVector<f64, 12>) -> [f64; 6] {
    [
        norm(x[3], PI),
        norm(x[4], PI),
        norm(x[5], PI),
        norm(x[9], 1.2),
        norm(x[10], 0.4),
        norm(x[11], 0.4),
    ]
}

impl Observations {
    pub fn new(o: &ObservationInputs) -> Observations {
        let x = o.x;
        let g = o.guidance;
        let u_err = o.u_d - x[6];
        let chi_err = ssa(g.chi_d - g.chi);
        let ups_err = ssa(g.upsilon_d - g.upsilon);
        let attitude_rates = attitude_rates(x);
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
        ct[..3].copy_from_slice(&velocities(x));
        ct[3..9].copy_from_slice(&attitude_rates);
        ct[9..14].copy_from_slice(&errors);
        ct[14] = o.n.clamp(-1.0, 1.0);
        let mut vt = ct;
        ct[15] = norm(o.elevator, FIN_MAX);
        vt[15] = norm(o.rudder, FIN_MAX);
        Observations { e2e, ct, vt }
    }
}

/// The pooled sonar block count per side: the 15 x 15 readings padded with zeros to 16 x 16, max-pooled in 2 x 2.
pub const POOLED: usize = 8;
/// The length of `obs_colav`.
pub const COLAV: usize = COLAV_STATE + POOLED * POOLED;

/// The sonar readings max-pooled in 2 x 2 blocks (MODEL.md section 11): block (J, I), 0-based, at `POOLED J + I`
/// covers rows `2J, 2J + 1` and columns `2I, 2I + 1` of the grid (row-major, [`RAYS`] per row); the 16th row and
/// column are zero padding.
pub fn pool(readings: &[f64; READINGS]) -> [f64; POOLED * POOLED] {
    let mut out = [0.0f64; POOLED * POOLED];
    for (k, c) in readings.iter().enumerate() {
        let (j, i) = (k / RAYS, k % RAYS);
        let block = &mut out[POOLED * (j / 2) + i / 2];
        *block = block.max(*c);
    }
    out
}

/// `obs_colav` (MODEL.md section 11): the relative velocities, attitude and rates of `x` (its entries 3-11 are
/// the attitude, the velocities relative to the water and the rates here), the total current in the body frame,
/// the course and elevation errors against the path's line-of-sight targets (desired minus actual, as in section 8),
/// then the pooled readings; every entry clipped to [-1, 1].
pub fn colav(
    x: &SVector<f64, 12>,
    current_body: &Vector3<f64>,
    guidance: &Guidance,
    chi_los: f64,
    upsilon_los: f64,
    readings: &[f64; READINGS],
) -> [f64; COLAV] {
    let mut o = [0.0; COLAV];
    o[..COLAV_STATE].copy_from_slice(&colav_state(
        x,
        current_body,
        guidance,
        chi_los,
        upsilon_los,
    ));
    o[COLAV_STATE..].copy_from_slice(&pool(readings));
    o
}

/// The entries of `obs_colav` before the pooled readings: those that change at every step.
pub const COLAV_STATE: usize = 14;

/// The first [`COLAV_STATE`] entries of [`colav`], without the readings (which change only at the sonar's
/// updates): what an output written at every step needs to recompute.
pub fn colav_state(
    x: &SVector<f64, 12>,
    current_body: &Vector3<f64>,
    guidance: &Guidance,
    chi_los: f64,
    upsilon_los: f64,
) -> [f64; COLAV_STATE] {
    let mut o = [0.0; COLAV_STATE];
    o[..3].copy_from_slice(&velocities(x));
    o[3..9].copy_from_slice(&attitude_rates(x));
    o[9..12].copy_from_slice(current_body.map(|c| norm(c, 1.0)).as_slice());
    o[12] = norm(ssa(chi_los - guidance.chi), PI);
    o[13] = norm(ssa(upsilon_los - guidance.upsilon), PI);
    o
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_colav_observation_pools_the_sonar_in_the_documented_blocks() {
        let mut readings = [0.0; READINGS];
        readings[0] = 0.3; // row 1, column 1 (lowest, port): block (1, 1)
        readings[RAYS + 1] = 0.5; // row 2, column 2: the same block, the larger wins
        readings[RAYS * 14 + 14] = 0.9; // the corner reading: block (8, 8), with the padding
        readings[RAYS * 3 + 6] = 0.2; // row 4, column 7: block (2, 4)
        let pooled = pool(&readings);
        assert_eq!(pooled[0], 0.5);
        assert_eq!(pooled[63], 0.9);
        assert_eq!(pooled[POOLED + 3], 0.2);
        assert_eq!(pooled.iter().filter(|c| **c > 0.0).count(), 3);
        let mut x = SVector::<f64, 12>::zeros();
        x[6] = 1.5;
        x[7] = -0.6; // v_r, clipped
        x[5] = 0.5; // psi
        let g = Guidance {
            chi: 0.4,
            upsilon: 0.0,
            ..Guidance::default()
        };
        let o = colav(&x, &Vector3::new(0.2, -2.0, 0.0), &g, 0.6, -0.1, &readings);
        assert_eq!(o.len(), 78);
        assert_eq!((o[0], o[1]), (0.75, -1.0));
        assert!((o[5] - 0.5 / PI).abs() < 1e-15);
        assert_eq!((o[9], o[10]), (0.2, -1.0));
        assert!((o[12] - 0.2 / PI).abs() < 1e-12, "desired minus actual");
        assert!((o[13] + 0.1 / PI).abs() < 1e-12);
        // the pooled block (J, I) at 14 + 8 (J - 1) + I, 1-based, as INTERFACE.md numbers obs_colav
        let index = |big_j: usize, big_i: usize| 14 + 8 * (big_j - 1) + big_i;
        assert_eq!(o[index(2, 4) - 1], 0.2);
        assert_eq!(&o[14..], &pooled[..]);
    }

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

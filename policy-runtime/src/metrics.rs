//! What a run achieved: tracking errors, effort, and the paper's rewards (MODEL.md section 8), accumulated step by
//! step from the FMU's outputs after each step. `python/auv_fmu_gym/evaluate.py` computes the same figures from
//! an FMPy trajectory; a test holds the two to 1e-6.

use fmi_import::{Fmu, Instance};
use serde::{Deserialize, Serialize};

pub const FIN_MAX: f64 = std::f64::consts::PI / 6.0;

/// The start transient ends at the first step with the vehicle within this distance of the path in both planes
/// (|e| and |h|), m: what follows is how well a controller holds the path, what precedes how it gets there.
pub const SETTLE_BAND: f64 = 0.5;

/// The figures of one run. Sums run over the steps flown (the initial state excluded).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Metrics {
    #[serde(deserialize_with = "number_or_nan")]
    pub rms_e: f64,
    #[serde(deserialize_with = "number_or_nan")]
    pub max_e: f64,
    /// Integral of |e| over time, m s.
    #[serde(deserialize_with = "number_or_nan")]
    pub iae_e: f64,
    #[serde(deserialize_with = "number_or_nan")]
    pub mean_e: f64,
    #[serde(deserialize_with = "number_or_nan")]
    pub rms_h: f64,
    #[serde(deserialize_with = "number_or_nan")]
    pub max_h: f64,
    #[serde(deserialize_with = "number_or_nan")]
    pub iae_h: f64,
    /// Its sign shows a steady vertical offset.
    #[serde(deserialize_with = "number_or_nan")]
    pub mean_h: f64,
    /// RMS of u_d - u_r, m/s.
    #[serde(deserialize_with = "number_or_nan")]
    pub rms_surge_error: f64,
    #[serde(deserialize_with = "number_or_nan")]
    pub mean_thrust: f64,
    /// RMS of both normalized fin commands in effect (delta / (pi/6)).
    #[serde(deserialize_with = "number_or_nan")]
    pub fin_rms: f64,
    /// Total variation of both normalized fin commands, step to step.
    #[serde(deserialize_with = "number_or_nan")]
    pub fin_variation: f64,
    /// The paper's episode returns: end-to-end, cross-track (Gaussian), vertical-track (quadratic), whatever
    /// drives the fins.
    #[serde(deserialize_with = "number_or_nan")]
    pub e2e_return: f64,
    #[serde(deserialize_with = "number_or_nan")]
    pub ct_return: f64,
    #[serde(deserialize_with = "number_or_nan")]
    pub vt_return: f64,
    /// Time from the start to the first step within `SETTLE_BAND` of the path in both planes, s; NaN (null) when
    /// the run never got there, and then every step is transient. (Documents of version 1 lack the split: NaN.)
    #[serde(default = "nan", deserialize_with = "number_or_nan")]
    pub settle_time: f64,
    /// RMS e and h over the steps before settling; NaN when the run starts within the band.
    #[serde(default = "nan", deserialize_with = "number_or_nan")]
    pub rms_e_transient: f64,
    #[serde(default = "nan", deserialize_with = "number_or_nan")]
    pub rms_h_transient: f64,
    /// RMS and largest e and h from the settling step on; NaN when the run never settles.
    #[serde(default = "nan", deserialize_with = "number_or_nan")]
    pub rms_e_steady: f64,
    #[serde(default = "nan", deserialize_with = "number_or_nan")]
    pub rms_h_steady: f64,
    #[serde(default = "nan", deserialize_with = "number_or_nan")]
    pub max_e_steady: f64,
    #[serde(default = "nan", deserialize_with = "number_or_nan")]
    pub max_h_steady: f64,
}

fn nan() -> f64 {
    f64::NAN
}

/// JSON has no NaN: serde_json writes it as null, and this reads null back as NaN.
pub fn number_or_nan<'de, D: serde::Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
    Ok(Option::<f64>::deserialize(d)?.unwrap_or(f64::NAN))
}

const WATCHED: [&str; 11] = [
    "e",
    "h",
    "u_r",
    "u_d",
    "x",
    "y",
    "z",
    "delta_r_cmd",
    "delta_s_cmd",
    "n_cmd",
    "collision.clearance",
];
const N_E2E: usize = 11;
const N_PA: usize = 16;

/// The outputs read after each step, with one `fmi2GetReal`.
pub struct Signals {
    vrs: Vec<u32>,
    values: Vec<f64>,
}

#[derive(Clone, Copy, Debug)]
pub struct Step<'a> {
    pub e: f64,
    pub h: f64,
    pub u_r: f64,
    pub u_d: f64,
    pub x: f64,
    pub y: f64,
    pub z: f64,
    pub delta_r: f64,
    pub delta_s: f64,
    pub n: f64,
    /// From the safety sphere to the nearest obstacle surface, m (1e6 without obstacles).
    pub clearance: f64,
    pub obs_e2e: &'a [f64],
    pub obs_ct: &'a [f64],
    pub obs_vt: &'a [f64],
}

impl Signals {
    pub fn new(fmu: &Fmu) -> Result<Signals, String> {
        let mut names: Vec<String> = WATCHED.iter().map(|s| s.to_string()).collect();
        names.extend((1..=N_E2E).map(|i| format!("obs_e2e[{i}]")));
        names.extend((1..=N_PA).map(|i| format!("obs_ct[{i}]")));
        names.extend((1..=N_PA).map(|i| format!("obs_vt[{i}]")));
        let vrs = names
            .iter()
            .map(|n| fmu.vr(n))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Signals {
            values: vec![0.0; vrs.len()],
            vrs,
        })
    }

    pub fn read(&mut self, inst: &mut Instance) -> Result<Step<'_>, String> {
        crate::session::check(
            inst.get_real(&self.vrs, &mut self.values),
            "reading the outputs",
            inst,
        )?;
        let v = &self.values;
        let w = WATCHED.len();
        Ok(Step {
            e: v[0],
            h: v[1],
            u_r: v[2],
            u_d: v[3],
            x: v[4],
            y: v[5],
            z: v[6],
            delta_r: v[7],
            delta_s: v[8],
            n: v[9],
            clearance: v[10],
            obs_e2e: &v[w..w + N_E2E],
            obs_ct: &v[w + N_E2E..w + N_E2E + N_PA],
            obs_vt: &v[w + N_E2E + N_PA..],
        })
    }
}

/// The reward weights of Havenstrom et al. (MODEL.md section 8), one home per agent in Rust;
/// `python/auv_fmu_gym/envs/rewards.py` trains with the same numbers under the same names, and a Python test reads
/// these constants and holds the two equal.
///
/// End-to-end: `alpha_i` of `|obs_i|` over phi, theta, psi, p, q, r, u~, chi~, upsilon~, e, h.
pub const E2E_ALPHA: [f64; 11] = [
    -5e-3, 0.0, 0.0, -5e-3, -5e-4, -5e-4, -5e-3, -2.5e-3, -2.5e-3, -5e-3, -5e-3,
];
/// Cross-track (Gaussian): the normalized course error, the cross-track error and the rudder command.
pub const CT_WEIGHTS: [f64; 3] = [-0.02, -0.05, -0.01];
/// The cross-track terms' width `k` in `1 - exp(-k x^2)`.
pub const GAUSSIAN_WIDTH: f64 = 5.0;
/// Vertical-track (quadratic): the normalized elevation error, the vertical-track error and the elevator command.
pub const VT_WEIGHTS: [f64; 3] = [-0.02, -0.05, -0.01];

/// End-to-end reward: sum alpha_i |obs_i|.
pub fn end_to_end_reward(obs: &[f64]) -> f64 {
    E2E_ALPHA.iter().zip(obs).map(|(a, o)| a * o.abs()).sum()
}

/// Cross-track (Gaussian) reward on the normalized course error, cross-track error and rudder command.
pub fn cross_track_reward(obs: &[f64], rudder: f64) -> f64 {
    let g = |x: f64| 1.0 - (-GAUSSIAN_WIDTH * x * x).exp();
    let [w1, w2, w3] = CT_WEIGHTS;
    w1 * g(obs[10]) + w2 * g(obs[12]) + w3 * g(rudder)
}

/// Vertical-track (quadratic) reward on the normalized elevation error, vertical-track error and elevator.
pub fn vertical_track_reward(obs: &[f64], elevator: f64) -> f64 {
    let [w1, w2, w3] = VT_WEIGHTS;
    w1 * obs[11] * obs[11] + w2 * obs[13] * obs[13] + w3 * elevator * elevator
}

pub struct Accumulator {
    dt: f64,
    n: usize,
    e2: f64,
    h2: f64,
    /// The step (from 1) at which the run first came within `SETTLE_BAND` of the path.
    settled_at: Option<usize>,
    /// Sums of e^2 and h^2 and the step count before settling (transient) and from it on (steady).
    transient: (f64, f64, usize),
    steady: (f64, f64, usize),
    m: Metrics,
    surge2: f64,
    fin2: f64,
    thrust: f64,
    last_fins: Option<(f64, f64)>,
}

impl Accumulator {
    pub fn new(dt: f64) -> Accumulator {
        Accumulator {
            dt,
            n: 0,
            e2: 0.0,
            h2: 0.0,
            settled_at: None,
            transient: (0.0, 0.0, 0),
            steady: (0.0, 0.0, 0),
            m: Metrics::default(),
            surge2: 0.0,
            fin2: 0.0,
            thrust: 0.0,
            last_fins: None,
        }
    }

    pub fn add(&mut self, s: Step) {
        let m = &mut self.m;
        self.n += 1;
        self.e2 += s.e * s.e;
        self.h2 += s.h * s.h;
        if self.settled_at.is_none() && s.e.abs() <= SETTLE_BAND && s.h.abs() <= SETTLE_BAND {
            self.settled_at = Some(self.n);
        }
        let part = if self.settled_at.is_some() {
            m.max_e_steady = m.max_e_steady.max(s.e.abs());
            m.max_h_steady = m.max_h_steady.max(s.h.abs());
            &mut self.steady
        } else {
            &mut self.transient
        };
        part.0 += s.e * s.e;
        part.1 += s.h * s.h;
        part.2 += 1;
        m.max_e = m.max_e.max(s.e.abs());
        m.max_h = m.max_h.max(s.h.abs());
        m.iae_e += s.e.abs();
        m.iae_h += s.h.abs();
        m.mean_e += s.e;
        m.mean_h += s.h;
        self.surge2 += (s.u_d - s.u_r).powi(2);
        self.thrust += s.n;
        let (r, el) = (s.delta_r / FIN_MAX, s.delta_s / FIN_MAX);
        self.fin2 += r * r + el * el;
        if let Some((r0, e0)) = self.last_fins {
            m.fin_variation += (r - r0).abs() + (el - e0).abs();
        }
        self.last_fins = Some((r, el));
        m.e2e_return += end_to_end_reward(s.obs_e2e);
        m.ct_return += cross_track_reward(s.obs_ct, r);
        m.vt_return += vertical_track_reward(s.obs_vt, el);
    }

    /// The metrics; with no step flown every average is NaN (null in JSON).
    pub fn finish(self) -> Metrics {
        let n = self.n as f64;
        let mut m = self.m;
        if self.n == 0 {
            return Metrics {
                rms_e: f64::NAN,
                max_e: f64::NAN,
                iae_e: f64::NAN,
                mean_e: f64::NAN,
                rms_h: f64::NAN,
                max_h: f64::NAN,
                iae_h: f64::NAN,
                mean_h: f64::NAN,
                rms_surge_error: f64::NAN,
                mean_thrust: f64::NAN,
                fin_rms: f64::NAN,
                fin_variation: f64::NAN,
                e2e_return: f64::NAN,
                ct_return: f64::NAN,
                vt_return: f64::NAN,
                settle_time: f64::NAN,
                rms_e_transient: f64::NAN,
                rms_h_transient: f64::NAN,
                rms_e_steady: f64::NAN,
                rms_h_steady: f64::NAN,
                max_e_steady: f64::NAN,
                max_h_steady: f64::NAN,
            };
        }
        m.rms_e = (self.e2 / n).sqrt();
        m.rms_h = (self.h2 / n).sqrt();
        m.iae_e *= self.dt;
        m.iae_h *= self.dt;
        m.mean_e /= n;
        m.mean_h /= n;
        m.rms_surge_error = (self.surge2 / n).sqrt();
        m.mean_thrust = self.thrust / n;
        m.fin_rms = (self.fin2 / (2.0 * n)).sqrt();
        let rms = |(e2, h2, k): (f64, f64, usize)| {
            if k == 0 {
                (f64::NAN, f64::NAN)
            } else {
                ((e2 / k as f64).sqrt(), (h2 / k as f64).sqrt())
            }
        };
        (m.rms_e_transient, m.rms_h_transient) = rms(self.transient);
        (m.rms_e_steady, m.rms_h_steady) = rms(self.steady);
        m.settle_time = self.settled_at.map_or(f64::NAN, |k| k as f64 * self.dt);
        if self.settled_at.is_none() {
            (m.max_e_steady, m.max_h_steady) = (f64::NAN, f64::NAN);
        }
        m
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn step(e: f64, h: f64) -> Step<'static> {
        static OBS: [f64; 16] = [0.0; 16];
        Step {
            e,
            h,
            u_r: 1.5,
            u_d: 1.5,
            x: 0.0,
            y: 0.0,
            z: 0.0,
            delta_r: 0.0,
            delta_s: 0.0,
            n: 0.6,
            clearance: 1e6,
            obs_e2e: &OBS[..11],
            obs_ct: &OBS,
            obs_vt: &OBS,
        }
    }

    #[test]
    fn the_start_transient_ends_at_the_first_step_within_the_band_in_both_planes() {
        let mut a = Accumulator::new(0.1);
        // e gets within 0.5 m at step 2, h only at step 4: the transient is steps 1-3.
        for (e, h) in [
            (3.0, 2.0),
            (0.4, 1.0),
            (0.3, 0.6),
            (0.2, 0.5),
            (-0.7, 0.1),
            (0.1, 0.0),
        ] {
            a.add(step(e, h));
        }
        let m = a.finish();
        assert!((m.settle_time - 0.4).abs() < 1e-15, "{}", m.settle_time);
        let rms = |v: &[f64]| (v.iter().map(|x| x * x).sum::<f64>() / v.len() as f64).sqrt();
        assert_eq!(m.rms_e_transient, rms(&[3.0, 0.4, 0.3]));
        assert_eq!(m.rms_h_transient, rms(&[2.0, 1.0, 0.6]));
        // Leaving the band again is still steady: the transient ends once.
        assert_eq!(m.rms_e_steady, rms(&[0.2, -0.7, 0.1]));
        assert_eq!(m.rms_h_steady, rms(&[0.5, 0.1, 0.0]));
        assert_eq!((m.max_e_steady, m.max_h_steady), (0.7, 0.5));
        assert_eq!(m.rms_e, rms(&[3.0, 0.4, 0.3, 0.2, -0.7, 0.1]));
    }

    #[test]
    fn a_run_that_never_settles_is_all_transient_and_one_that_starts_settled_has_none() {
        let mut never = Accumulator::new(0.1);
        for e in [3.0, 2.0, 1.0, 0.6] {
            never.add(step(e, 0.0));
        }
        let m = never.finish();
        assert!(m.settle_time.is_nan() && m.rms_e_steady.is_nan() && m.max_h_steady.is_nan());
        assert_eq!(m.rms_e_transient, m.rms_e);
        let mut on = Accumulator::new(0.1);
        for e in [0.1, 0.9, 0.2] {
            on.add(step(e, 0.0));
        }
        let m = on.finish();
        assert!((m.settle_time - 0.1).abs() < 1e-15);
        assert!(m.rms_e_transient.is_nan());
        assert_eq!(m.rms_e_steady, m.rms_e);
    }

    #[test]
    fn a_version_1_row_reads_with_the_split_unknown() {
        let old = serde_json::json!({
            "rms_e": 0.5, "max_e": 1.0, "iae_e": 2.0, "mean_e": 0.0, "rms_h": 0.2, "max_h": 0.4, "iae_h": 1.0,
            "mean_h": 0.0, "rms_surge_error": 0.1, "mean_thrust": 0.6, "fin_rms": 0.1, "fin_variation": 1.0,
            "e2e_return": -1.0, "ct_return": -1.0, "vt_return": -1.0
        });
        let m: Metrics = serde_json::from_value(old).unwrap();
        assert_eq!(m.rms_e, 0.5);
        assert!(m.settle_time.is_nan() && m.rms_e_steady.is_nan());
    }

    #[test]
    fn rewards_are_zero_on_the_path_and_negative_off_it() {
        let zero = [0.0; 16];
        assert_eq!(end_to_end_reward(&zero[..11]), 0.0);
        assert_eq!(cross_track_reward(&zero, 0.0), 0.0);
        assert_eq!(vertical_track_reward(&zero, 0.0), 0.0);
        let mut off = zero;
        off[12] = 0.2; // e / 25
        off[13] = 0.2; // h / 25
        let g = 1.0 - (-5.0f64 * 0.04).exp();
        assert!((cross_track_reward(&off, 0.0) + 0.05 * g).abs() < 1e-15);
        assert!((vertical_track_reward(&off, 0.5) - (-0.05 * 0.04 - 0.01 * 0.25)).abs() < 1e-15);
        // The end-to-end reward weighs |e| and |h| (obs 10 and 11) with -5e-3 each.
        let mut e2e = [0.0; 11];
        e2e[9] = -0.4;
        e2e[10] = 0.2;
        assert!((end_to_end_reward(&e2e) + 5e-3 * 0.6).abs() < 1e-15);
    }
}

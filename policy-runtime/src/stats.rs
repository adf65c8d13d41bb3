//! Statistics over a suite's rows: per controller and condition, and paired against a baseline flown on the same
//! scenarios. Intervals are percentile bootstraps of the mean (seeded, so a report is reproducible bit for bit).

use crate::closed_loop::Row;
use crate::rng::SplitMix64;
use serde::Serialize;
use std::collections::BTreeMap;

/// Which way a metric improves: the worst case is the largest (`Lower`), the smallest (`Higher`) or the largest in
/// magnitude (`Neither`); only directional metrics have a win rate.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Better {
    Lower,
    Higher,
    Neither,
}

type Extract = fn(&Row) -> f64;

/// The metrics summarized, with the direction in which each improves. A metric that is not defined for a run
/// (NaN: the steady part of a run that never settled, the transient of one that started on the path) is left out
/// of that metric's summary, whose `n` says how many runs it covers.
pub const SUMMARIZED: [(&str, Better, Extract); 24] = [
    ("rms_e", Better::Lower, |r| r.metrics.rms_e),
    ("max_e", Better::Lower, |r| r.metrics.max_e),
    ("iae_e", Better::Lower, |r| r.metrics.iae_e),
    ("mean_e", Better::Neither, |r| r.metrics.mean_e),
    ("rms_h", Better::Lower, |r| r.metrics.rms_h),
    ("max_h", Better::Lower, |r| r.metrics.max_h),
    ("iae_h", Better::Lower, |r| r.metrics.iae_h),
    ("mean_h", Better::Neither, |r| r.metrics.mean_h),
    // The steady vertical offset: per scenario |mean h|.
    ("abs_mean_h", Better::Lower, |r| r.metrics.mean_h.abs()),
    ("rms_surge_error", Better::Lower, |r| {
        r.metrics.rms_surge_error
    }),
    ("fin_rms", Better::Lower, |r| r.metrics.fin_rms),
    ("fin_variation", Better::Lower, |r| r.metrics.fin_variation),
    ("e2e_return", Better::Higher, |r| r.metrics.e2e_return),
    ("ct_return", Better::Higher, |r| r.metrics.ct_return),
    ("vt_return", Better::Higher, |r| r.metrics.vt_return),
    ("steps", Better::Lower, |r| r.steps as f64),
    ("mean_thrust", Better::Neither, |r| r.metrics.mean_thrust),
    // The start transient apart from the rest (metrics::SETTLE_BAND).
    ("settle_time", Better::Lower, |r| r.metrics.settle_time),
    ("rms_e_transient", Better::Lower, |r| {
        r.metrics.rms_e_transient
    }),
    ("rms_h_transient", Better::Lower, |r| {
        r.metrics.rms_h_transient
    }),
    ("rms_e_steady", Better::Lower, |r| r.metrics.rms_e_steady),
    ("rms_h_steady", Better::Lower, |r| r.metrics.rms_h_steady),
    ("max_e_steady", Better::Lower, |r| r.metrics.max_e_steady),
    ("max_h_steady", Better::Lower, |r| r.metrics.max_h_steady),
];

/// The figures of runs among obstacles ([`crate::closed_loop::Colav`]), summarized for the groups whose rows have
/// them (and only those, so that documents without obstacles keep their keys): success and collided as 0/1, so
/// that their mean is a rate with its interval; the time to finish over the runs that finished.
pub const COLAV_SUMMARIZED: [(&str, Better, Extract); 5] = [
    ("success", Better::Higher, |r| {
        r.colav.map_or(f64::NAN, |c| f64::from(u8::from(c.success)))
    }),
    ("collided", Better::Lower, |r| {
        r.colav
            .map_or(f64::NAN, |c| f64::from(u8::from(c.collided)))
    }),
    ("collisions", Better::Lower, |r| {
        r.colav.map_or(f64::NAN, |c| f64::from(c.collisions))
    }),
    ("clearance_min", Better::Higher, |r| {
        r.colav.map_or(f64::NAN, |c| c.clearance_min)
    }),
    ("time_to_finish", Better::Lower, |r| {
        r.colav.map_or(f64::NAN, |c| c.time_to_finish)
    }),
];

#[derive(Clone, Copy, Debug, Serialize)]
pub struct Bootstrap {
    pub resamples: usize,
    pub seed: u64,
    pub confidence: f64,
}

impl Default for Bootstrap {
    fn default() -> Self {
        Bootstrap {
            resamples: 10_000,
            seed: 0,
            confidence: 0.95,
        }
    }
}

#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Summary {
    /// Runs summarized: those for which the metric is defined.
    pub n: usize,
    pub mean: f64,
    pub ci_low: f64,
    pub ci_high: f64,
    pub median: f64,
    pub p95: f64,
    pub worst: f64,
}

#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Paired {
    /// Scenarios paired: those for which the metric is defined for both.
    pub n: usize,
    /// Share of scenarios where the controller is better than the baseline (ties count half).
    pub win_rate: Option<f64>,
    /// Mean of (controller - baseline), with its interval.
    pub mean_diff: f64,
    pub ci_low: f64,
    pub ci_high: f64,
    pub median_diff: f64,
    /// Mean of the controller over mean of the baseline.
    pub ratio_of_means: f64,
}

#[derive(Clone, Debug, Serialize)]
pub struct PairedGroup {
    pub baseline: String,
    /// Scenarios both flew without an FMU error.
    pub n: usize,
    pub metrics: BTreeMap<String, Paired>,
}

#[derive(Clone, Debug, Serialize)]
pub struct Group {
    pub controller: String,
    pub condition: String,
    pub scenarios: usize,
    pub completed: usize,
    /// Scenarios the FMU refused (a step or the set-up); their metrics are left out of the summaries.
    pub errors: usize,
    pub success_rate: f64,
    /// Runs that came within `metrics::SETTLE_BAND` of the path (the others are all transient).
    pub settled: usize,
    pub metrics: BTreeMap<String, Summary>,
    pub paired: Option<PairedGroup>,
}

/// Quantile `q` with linear interpolation between order statistics (numpy's default); `sorted` ascending.
pub fn quantile(sorted: &[f64], q: f64) -> f64 {
    if sorted.is_empty() {
        return f64::NAN;
    }
    let pos = q.clamp(0.0, 1.0) * (sorted.len() - 1) as f64;
    let (lo, frac) = (pos.floor() as usize, pos - pos.floor());
    let hi = (lo + 1).min(sorted.len() - 1);
    sorted[lo] + frac * (sorted[hi] - sorted[lo])
}

fn mean(x: &[f64]) -> f64 {
    x.iter().sum::<f64>() / x.len() as f64
}

fn sorted(x: &[f64]) -> Vec<f64> {
    let mut s = x.to_vec();
    s.sort_by(f64::total_cmp);
    s
}

/// The percentile bootstrap interval of the mean of `x`.
pub fn bootstrap_mean(x: &[f64], b: &Bootstrap, tag: &str) -> (f64, f64) {
    if x.len() < 2 {
        let m = x.first().copied().unwrap_or(f64::NAN);
        return (m, m);
    }
    let mut rng = SplitMix64::new(b.seed, tag);
    let n = x.len();
    let means: Vec<f64> = (0..b.resamples)
        .map(|_| (0..n).map(|_| x[rng.below(n)]).sum::<f64>() / n as f64)
        .collect();
    let means = sorted(&means);
    let tail = (1.0 - b.confidence) / 2.0;
    (quantile(&means, tail), quantile(&means, 1.0 - tail))
}

pub fn summarize(x: &[f64], better: Better, b: &Bootstrap, tag: &str) -> Summary {
    let s = sorted(x);
    let (ci_low, ci_high) = bootstrap_mean(x, b, tag);
    let worst = match better {
        Better::Lower => s.last().copied(),
        Better::Higher => s.first().copied(),
        Better::Neither => x.iter().copied().max_by(|a, c| a.abs().total_cmp(&c.abs())),
    };
    Summary {
        n: x.len(),
        mean: if x.is_empty() { f64::NAN } else { mean(x) },
        ci_low,
        ci_high,
        median: quantile(&s, 0.5),
        p95: quantile(&s, 0.95),
        worst: worst.unwrap_or(f64::NAN),
    }
}

pub fn pair(ours: &[f64], base: &[f64], better: Better, b: &Bootstrap, tag: &str) -> Paired {
    let d: Vec<f64> = ours.iter().zip(base).map(|(o, p)| o - p).collect();
    let win_rate = match better {
        Better::Neither => None,
        _ if d.is_empty() => None,
        _ => {
            let sign = if better == Better::Lower { -1.0 } else { 1.0 };
            let wins: f64 = d
                .iter()
                .map(|x| match (sign * x).partial_cmp(&0.0) {
                    Some(std::cmp::Ordering::Greater) => 1.0,
                    Some(std::cmp::Ordering::Equal) => 0.5,
                    _ => 0.0,
                })
                .sum();
            Some(wins / d.len() as f64)
        }
    };
    let (ci_low, ci_high) = bootstrap_mean(&d, b, tag);
    Paired {
        n: d.len(),
        win_rate,
        mean_diff: if d.is_empty() { f64::NAN } else { mean(&d) },
        ci_low,
        ci_high,
        median_diff: quantile(&sorted(&d), 0.5),
        ratio_of_means: mean(ours) / mean(base),
    }
}

/// Statistics per controller and condition, in the order the rows first name them; paired against `baseline`
/// (when it flew the same condition) on the scenarios both flew without an FMU error.
pub fn statistics(rows: &[Row], baseline: Option<&str>, b: &Bootstrap) -> Vec<Group> {
    let mut keys: Vec<(String, String)> = Vec::new();
    for r in rows {
        let k = (r.controller.clone(), r.scenario.condition.clone());
        if !keys.contains(&k) {
            keys.push(k);
        }
    }
    let of = |c: &str, cond: &str| -> Vec<&Row> {
        rows.iter()
            .filter(|r| r.controller == c && r.scenario.condition == cond)
            .collect()
    };
    keys.iter()
        .map(|(c, cond)| {
            let group = of(c, cond);
            let ok: Vec<&Row> = group
                .iter()
                .copied()
                .filter(|r| r.error.is_none())
                .collect();
            let completed = group.iter().filter(|r| r.completed).count();
            let summarized: Vec<&(&str, Better, Extract)> =
                // among obstacles: a group whose every flight failed has its colav figures too (of no run)
                if group
                    .iter()
                    .any(|r| r.colav.is_some() || r.scenario.obstacles_in_use.is_some())
                {
                    SUMMARIZED.iter().chain(&COLAV_SUMMARIZED).collect()
                } else {
                    SUMMARIZED.iter().collect()
                };
            let metrics = summarized
                .iter()
                .map(|(name, better, get)| {
                    let x: Vec<f64> = ok.iter().map(|r| get(r)).filter(|v| !v.is_nan()).collect();
                    let tag = format!("{c}/{cond}/{name}");
                    (name.to_string(), summarize(&x, *better, b, &tag))
                })
                .collect();
            let paired = baseline.filter(|base| base != c).and_then(|base| {
                let by_scenario: BTreeMap<&str, &Row> = of(base, cond)
                    .into_iter()
                    .filter(|r| r.error.is_none())
                    .map(|r| (r.scenario.scenario.as_str(), r))
                    .collect();
                if by_scenario.is_empty() {
                    return None;
                }
                let both: Vec<(&Row, &Row)> = ok
                    .iter()
                    .filter_map(|r| {
                        by_scenario
                            .get(r.scenario.scenario.as_str())
                            .map(|p| (*r, *p))
                    })
                    .collect();
                let metrics = summarized
                    .iter()
                    .map(|(name, better, get)| {
                        let defined: Vec<(f64, f64)> = both
                            .iter()
                            .map(|(r, p)| (get(r), get(p)))
                            .filter(|(a, c)| !a.is_nan() && !c.is_nan())
                            .collect();
                        let ours: Vec<f64> = defined.iter().map(|(a, _)| *a).collect();
                        let base_values: Vec<f64> = defined.iter().map(|(_, c)| *c).collect();
                        let tag = format!("{c}-{base}/{cond}/{name}");
                        (
                            name.to_string(),
                            pair(&ours, &base_values, *better, b, &tag),
                        )
                    })
                    .collect();
                Some(PairedGroup {
                    baseline: base.to_string(),
                    n: both.len(),
                    metrics,
                })
            });
            Group {
                controller: c.clone(),
                condition: cond.clone(),
                scenarios: group.len(),
                completed,
                errors: group.len() - ok.len(),
                success_rate: completed as f64 / group.len().max(1) as f64,
                settled: ok
                    .iter()
                    .filter(|r| !r.metrics.settle_time.is_nan())
                    .count(),
                metrics,
                paired,
            }
        })
        .collect()
}

/// `Metrics` is summarized field by field above; this keeps the two lists from drifting apart silently.
#[cfg(test)]
fn metric_fields() -> Vec<String> {
    let v = serde_json::to_value(crate::metrics::Metrics::default()).unwrap();
    v.as_object().unwrap().keys().cloned().collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quantiles_interpolate_as_numpy() {
        let x = [1.0, 2.0, 3.0, 4.0];
        assert_eq!(quantile(&x, 0.5), 2.5);
        assert!((quantile(&x, 0.95) - 3.85).abs() < 1e-12);
        assert_eq!(quantile(&x, 0.0), 1.0);
        assert_eq!(quantile(&x, 1.0), 4.0);
    }

    #[test]
    fn the_bootstrap_interval_covers_the_mean_and_shrinks_with_n() {
        let b = Bootstrap::default();
        let mut rng = SplitMix64::new(1, "data");
        let small: Vec<f64> = (0..20).map(|_| rng.uniform()).collect();
        let large: Vec<f64> = (0..500).map(|_| rng.uniform()).collect();
        let (l1, h1) = bootstrap_mean(&small, &b, "a");
        let (l2, h2) = bootstrap_mean(&large, &b, "a");
        assert!(l1 < mean(&small) && mean(&small) < h1);
        assert!(l2 < 0.5 && 0.5 < h2, "{l2} {h2}");
        assert!(h2 - l2 < (h1 - l1) / 2.0);
        // Standard error of a U(0,1) mean over 500: 0.0129; the 95% interval is about 4 of them wide.
        assert!(((h2 - l2) - 4.0 * 0.0129).abs() < 0.01, "{}", h2 - l2);
        assert_eq!(bootstrap_mean(&small, &b, "a"), (l1, h1), "seeded");
    }

    #[test]
    fn paired_differences_and_win_rates() {
        let b = Bootstrap::default();
        let ours = [1.0, 2.0, 3.0, 4.0];
        let base = [2.0, 2.0, 4.0, 5.0];
        let p = pair(&ours, &base, Better::Lower, &b, "t");
        assert_eq!(p.win_rate, Some(3.5 / 4.0));
        assert_eq!(p.mean_diff, -0.75);
        assert!(p.ci_high <= 0.0 && p.ci_low >= -1.0);
        assert_eq!(p.ratio_of_means, 10.0 / 13.0);
        assert_eq!(
            pair(&ours, &base, Better::Higher, &b, "t").win_rate,
            Some(0.5 / 4.0)
        );
        assert_eq!(pair(&ours, &base, Better::Neither, &b, "t").win_rate, None);
    }

    #[test]
    fn every_metric_is_summarized() {
        for field in metric_fields() {
            assert!(
                SUMMARIZED.iter().any(|(n, _, _)| *n == field),
                "{field} is not summarized"
            );
        }
    }
}

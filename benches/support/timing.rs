//! The timing loop shared by the benchmarks of the workspace (`benches/step.rs`, the policy runtime's).
//!
//! `AUV_BENCH_SMOKE=1` (`make bench-smoke`) turns every measurement into one round of a hundredth of its
//! calls: each bench runs through once in a fraction of a second and still prints its table, whose figures
//! then only show that the code runs.

use std::time::Instant;

/// Whether `AUV_BENCH_SMOKE` is set to anything but empty or `0`.
pub fn smoke() -> bool {
    std::env::var_os("AUV_BENCH_SMOKE").is_some_and(|v| !v.is_empty() && v != "0")
}

/// How the figures were taken, for the tables' headings: `median of 15 rounds`, or the smoke mode.
pub fn method(rounds: usize) -> String {
    if smoke() {
        "AUV_BENCH_SMOKE: one short round, figures not representative".to_owned()
    } else {
        format!("median of {rounds} rounds")
    }
}

/// Median over `rounds` of the mean time per call of `f` over `n` calls, in nanoseconds; one round of
/// `n / 100` calls (at least one) in the smoke mode.
pub fn time_ns(rounds: usize, n: usize, mut f: impl FnMut()) -> f64 {
    let (rounds, n) = if smoke() {
        (1, (n / 100).max(1))
    } else {
        (rounds, n)
    };
    let mut samples: Vec<f64> = (0..rounds)
        .map(|_| {
            let t = Instant::now();
            for _ in 0..n {
                f();
            }
            t.elapsed().as_nanos() as f64 / n as f64
        })
        .collect();
    samples.sort_by(|a, b| a.total_cmp(b));
    samples[rounds / 2]
}

//! The timing loop shared by the benchmarks of the workspace (`benches/step.rs`, the policy runtime's).

use std::time::Instant;

/// Median over `rounds` of the mean time per call of `f` over `n` calls, in nanoseconds.
pub fn time_ns(rounds: usize, n: usize, mut f: impl FnMut()) -> f64 {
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

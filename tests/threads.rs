//! Several instances stepped in several threads give bitwise the same results as the same instances stepped
//! one after another: no process-global mutable state.

mod common;

use common::*;
use fmi_import::status;

/// One instance flying its own random path with the Gauss-Markov current; the trajectory, bit for bit.
fn fly(seed: i32) -> Vec<u64> {
    let mut inst = instance(&format!("thread-{seed}"));
    let code = inst.initialize(0.0, None, |i| {
        [
            i.set_string(&[vr("waypoints")], &[""]),
            i.set_integer(
                &vrs(&["path_seed", "current.seed", "current.model"]),
                &[seed, seed + 100, 2],
            ),
            i.set_boolean(&[vr("current.randomize")], &[true]),
        ]
        .into_iter()
        .max()
        .unwrap()
    });
    assert_eq!(code, status::OK);
    let mut out = Vec::new();
    let mut t = 0.0;
    for k in 0..400 {
        // Vary the step size too: 0.1 and 0.05 alternate.
        let h = if k % 2 == 0 { 0.1 } else { 0.05 };
        assert_eq!(inst.do_step(t, h), status::OK);
        t += h;
        out.extend(state(&mut inst).iter().map(|v| v.to_bits()));
    }
    out
}

#[test]
fn threads_give_bitwise_the_sequential_results() {
    let seeds: Vec<i32> = (1..=8).collect();
    let sequential: Vec<Vec<u64>> = seeds.iter().map(|s| fly(*s)).collect();
    let threaded: Vec<Vec<u64>> = std::thread::scope(|scope| {
        let handles: Vec<_> = seeds.iter().map(|s| scope.spawn(move || fly(*s))).collect();
        handles
            .into_iter()
            .map(|h| h.join().expect("thread"))
            .collect()
    });
    assert_eq!(sequential, threaded);
    // And the seeds matter: different paths and currents give different trajectories.
    assert_ne!(sequential[0], sequential[1]);
}

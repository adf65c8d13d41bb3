//! Several instances stepped in several threads give bitwise the same results as the same instances stepped
//! one after another: no process-global mutable state. One instance called from two threads at once is refused
//! (one instance, one thread at a time), and the refused call changes nothing.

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

/// A component pointer handed to a second thread, as a master that breaks the rule would.
#[derive(Clone, Copy)]
struct Shared(fmi_import::Component);
unsafe impl Send for Shared {}

/// Steps of 1 s (100 internal steps each) from t = 0 while `go` says so, at most `steps` accepted: the accepted
/// steps (fmi2OK) and the refused ones (fmi2Error, retried from the same time), and nothing else.
fn step_while(c: Shared, go: &std::sync::atomic::AtomicBool, steps: usize) -> (usize, usize) {
    let f = library().fmi2();
    let (mut ok, mut refused) = (0, 0);
    let mut t = 0.0;
    while ok < steps && go.load(std::sync::atomic::Ordering::Relaxed) {
        match unsafe { (f.fmi2DoStep)(c.0, t, 1.0, 1) } {
            status::OK => {
                ok += 1;
                t += 1.0;
            }
            status::ERROR => refused += 1,
            other => panic!("fmi2DoStep returned {other}"),
        }
    }
    (ok, refused)
}

#[test]
fn two_threads_on_one_instance_are_refused_and_change_nothing() {
    let mut inst = instance("two-threads");
    assert_eq!(inst.initialize(0.0, None, |_| status::OK), status::OK);
    let shared = Shared(inst.component);
    let go = std::sync::atomic::AtomicBool::new(true);
    let current = [vr("current_north")];
    // One thread steps; the other sets an input to the value it already has (so an accepted set changes
    // nothing) until one of its calls is refused, or gives up after a bounded number of tries.
    let (stepped, refused_sets) = std::thread::scope(|scope| {
        let go = &go;
        let current = &current;
        let stepper = scope.spawn(move || step_while(shared, go, 100_000));
        let setter = scope.spawn(move || {
            let shared = shared;
            let f = library().fmi2();
            let mut refused = 0;
            for _ in 0..20_000_000 {
                match unsafe { (f.fmi2SetReal)(shared.0, current.as_ptr(), 1, [0.0].as_ptr()) } {
                    status::OK => {}
                    status::ERROR => {
                        refused += 1;
                        if refused >= 3 {
                            break;
                        }
                    }
                    other => panic!("fmi2SetReal returned {other}"),
                }
            }
            go.store(false, std::sync::atomic::Ordering::Relaxed);
            refused
        });
        (stepper.join().unwrap(), setter.join().unwrap())
    });
    let refused = stepped.1 + refused_sets;
    assert!(
        refused > 0,
        "no call was refused: the threads never overlapped"
    );
    let log = inst.take_log();
    let overlaps: Vec<_> = log
        .iter()
        .filter(|r| {
            r.message
                .contains("another call on this instance is in progress")
        })
        .collect();
    assert_eq!(overlaps.len(), refused, "{log:#?}");
    for r in &overlaps {
        assert_eq!(r.status, status::ERROR);
        assert!(
            r.message.starts_with("fmi2DoStep: refused")
                || r.message.starts_with("fmi2SetReal: refused"),
            "{}",
            r.message
        );
        assert!(r
            .message
            .contains("one instance must not be called from two threads at once"));
    }
    // Nothing changed silently: the instance is where the accepted steps alone bring it, bit for bit, and it
    // goes on stepping.
    let mut reference = instance("one-thread");
    assert_eq!(reference.initialize(0.0, None, |_| status::OK), status::OK);
    for k in 0..stepped.0 {
        assert_eq!(reference.do_step(k as f64, 1.0), status::OK);
    }
    assert_eq!(
        state(&mut inst).map(f64::to_bits),
        state(&mut reference).map(f64::to_bits)
    );
    assert_eq!(inst.do_step(stepped.0 as f64, 1.0), status::OK);
}

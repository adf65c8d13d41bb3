//! The built library driven through the FMI 2.0 C ABI: golden values, the test path, refusals, saved states
//! and several instances per process.

mod common;

use common::*;
use fmi_import::{status, status_kind, FmuState};
use std::f64::consts::PI;

/// Autopilots off, Euler with h = 0.1, at 1 m/s from the origin: the golden fin-lag set-up.
fn euler_reference(inst: &mut fmi_import::Instance) -> i32 {
    inst.initialize(0.0, None, |i| {
        [
            i.set_integer(&[vr("integrator")], &[2]),
            i.set_real(&vrs(&["internal_step", "start.u_r"]), &[0.1, 1.0]),
            i.set_boolean(
                &vrs(&[
                    "start.align_to_path",
                    "autopilot.surge",
                    "autopilot.rudder",
                    "autopilot.elevator",
                ]),
                &[false; 4],
            ),
        ]
        .into_iter()
        .max()
        .unwrap()
    })
}

#[test]
fn golden_fin_lag_trajectory_through_the_c_abi() {
    let mut inst = instance("golden");
    assert_eq!(euler_reference(&mut inst), status::OK);
    let g = golden("fin_lag_trajectory.json");
    let mut t = 0.0;
    for step in g["steps"].as_array().unwrap() {
        let c = floats(&step["command"]);
        let cmd = [c[0], c[1] * PI / 6.0, c[2] * PI / 6.0];
        assert_eq!(
            inst.set_real(&vrs(&["n", "delta_r", "delta_s"]), &cmd),
            status::OK
        );
        assert_eq!(inst.do_step(t, 0.1), status::OK);
        t += 0.1;
        let s = state(&mut inst);
        for (k, (got, want)) in s.iter().zip(floats(&step["state"])).enumerate() {
            assert!(
                (got - want).abs() <= 1e-9,
                "step {} state {k}: {got} vs {want}",
                step["step"]
            );
        }
        let mut fins = [0.0; 2];
        inst.get_real(&vrs(&["rudder", "elevator"]), &mut fins);
        for (got, want) in fins.iter().zip(floats(&step["fins_rad"])) {
            assert!((got - want).abs() <= 1e-9);
        }
    }
}

#[test]
fn default_experiment_flies_the_test_path_on_the_autopilots() {
    let mut inst = instance("pid");
    assert_eq!(
        inst.initialize(0.0, Some(150.0), |_| status::OK),
        status::OK
    );
    let (mut t, mut se, mut sh, mut n) = (0.0, 0.0, 0.0, 0);
    let mut done = [false];
    while !done[0] && t < 150.0 - 1e-9 {
        assert_eq!(inst.do_step(t, 0.1), status::OK);
        t += 0.1;
        let mut eh = [0.0; 2];
        inst.get_real(&vrs(&["e", "h"]), &mut eh);
        se += eh[0] * eh[0];
        sh += eh[1] * eh[1];
        n += 1;
        inst.get_boolean(&[vr("path_complete")], &mut done);
    }
    assert!(done[0], "the path completes");
    let (rms_e, rms_h) = ((se / n as f64).sqrt(), (sh / n as f64).sqrt());
    assert!(
        rms_e < 0.5 && rms_h < 0.5,
        "RMS e {rms_e}, h {rms_h} over {n} steps"
    );
    let mut seg = [0];
    inst.get_integer(&[vr("segment")], &mut seg);
    assert_eq!(seg[0], 4);
}

#[test]
fn a_nan_input_is_refused_and_reset_recovers() {
    let mut inst = instance("nan");
    assert_eq!(inst.initialize(0.0, None, |_| status::OK), status::OK);
    assert_eq!(inst.do_step(0.0, 0.5), status::OK);
    let before = state(&mut inst);
    assert_eq!(
        inst.set_real(&[vr("current_north")], &[f64::NAN]),
        status::ERROR
    );
    let log = inst.take_log();
    assert!(
        log.iter().any(|r| r.status == status::ERROR
            && r.category == "logStatusError"
            && r.message.contains("fmi2SetReal")
            && r.message.contains("current_north")),
        "{log:?}"
    );
    // Values untouched and still readable in the error state; stepping is refused there.
    assert_eq!(state(&mut inst), before);
    assert_eq!(inst.do_step(0.5, 0.1), status::ERROR);
    assert!(inst.take_log()[0].message.contains("illegal call sequence"));
    assert_eq!(inst.reset(), status::OK);
    assert_eq!(inst.initialize(0.0, None, |_| status::OK), status::OK);
    assert_eq!(inst.do_step(0.0, 0.1), status::OK);
}

#[test]
fn malformed_waypoints_fail_initialization_with_a_message() {
    let mut inst = instance("waypoints");
    let code = inst.initialize(0.0, None, |i| {
        i.set_string(&[vr("waypoints")], &["0,0,0; 10,0"])
    });
    assert_eq!(code, status::ERROR);
    let log = inst.take_log();
    assert!(
        log.iter()
            .any(|r| r.message.contains("fmi2ExitInitializationMode")
                && r.message
                    .contains("waypoint 2 (\"10,0\") has 2 coordinates")),
        "{log:?}"
    );
    assert_eq!(inst.reset(), status::OK);
}

#[test]
fn fixed_parameters_are_refused_after_initialization_and_commands_are_clamped() {
    let mut inst = instance("fixed");
    assert_eq!(
        inst.initialize(0.0, None, |i| i
            .set_boolean(&[vr("autopilot.rudder")], &[false])),
        status::OK
    );
    assert_eq!(
        inst.set_real(&[vr("internal_step")], &[0.02]),
        status::ERROR
    );
    assert!(inst
        .take_log()
        .iter()
        .any(|r| r.message.contains("fixed parameter")));
    assert_eq!(inst.reset(), status::OK);
    assert_eq!(
        inst.initialize(0.0, None, |i| i
            .set_boolean(&[vr("autopilot.rudder")], &[false])),
        status::OK
    );
    assert_eq!(inst.set_real(&[vr("delta_r")], &[5.0]), status::OK);
    assert_eq!(inst.do_step(0.0, 0.1), status::OK);
    let mut cmd = [0.0];
    inst.get_real(&[vr("delta_r_cmd")], &mut cmd);
    assert_eq!(cmd[0], PI / 6.0);
}

#[test]
fn saved_states_replay_bitwise_and_survive_serialization() {
    let mut a = instance("saver");
    assert_eq!(
        a.initialize(0.0, None, |i| i.set_integer(&[vr("current.model")], &[2])),
        status::OK
    );
    let mut t = 0.0;
    for _ in 0..50 {
        a.do_step(t, 0.1);
        t += 0.1;
    }
    let mut saved: FmuState = std::ptr::null_mut();
    assert_eq!(a.get_fmu_state(&mut saved), status::OK);
    let (code, bytes) = unsafe { a.serialize_fmu_state(saved) };
    assert_eq!(code, status::OK);
    let run = |inst: &mut fmi_import::Instance, mut t: f64| {
        let mut out = Vec::new();
        for _ in 0..80 {
            assert_eq!(inst.do_step(t, 0.1), status::OK);
            t += 0.1;
            out.push(state(inst));
        }
        out
    };
    let first = run(&mut a, t);
    assert_eq!(unsafe { a.set_fmu_state(saved) }, status::OK);
    assert_eq!(
        run(&mut a, t),
        first,
        "restored replay is bitwise identical"
    );
    assert_eq!(a.free_fmu_state(&mut saved), status::OK);
    assert!(saved.is_null());

    let mut b = instance("loader");
    let mut loaded: FmuState = std::ptr::null_mut();
    assert_eq!(b.deserialize_fmu_state(&bytes, &mut loaded), status::OK);
    assert_eq!(unsafe { b.set_fmu_state(loaded) }, status::OK);
    assert_eq!(
        run(&mut b, t),
        first,
        "a deserialized state in another instance replays bitwise"
    );
    b.free_fmu_state(&mut loaded);
    let mut bad: FmuState = std::ptr::null_mut();
    assert_eq!(
        b.deserialize_fmu_state(&bytes[..bytes.len() - 3], &mut bad),
        status::ERROR
    );
    assert!(bad.is_null());
}

#[test]
fn early_stop_at_the_path_end_discards_and_reports_terminated() {
    let mut inst = instance("early");
    assert_eq!(
        inst.initialize(0.0, None, |i| i
            .set_boolean(&[vr("stop_at_path_end")], &[true])),
        status::OK
    );
    let mut t = 0.0;
    let code = loop {
        let c = inst.do_step(t, 0.7);
        if c != status::OK {
            break c;
        }
        t += 0.7;
        assert!(t < 200.0);
    };
    assert_eq!(code, status::DISCARD);
    assert_eq!(
        inst.get_boolean_status(status_kind::TERMINATED),
        (status::OK, true)
    );
    let (s, last) = inst.get_real_status(status_kind::LAST_SUCCESSFUL_TIME);
    assert_eq!(s, status::OK);
    assert!(
        last > t && last < t + 0.7 - 1e-6,
        "stopped inside the step from {t}: {last}"
    );
    let mut done = [false];
    inst.get_boolean(&[vr("path_complete")], &mut done);
    assert!(done[0]);
    assert_eq!(
        inst.do_step(last, 0.1),
        status::ERROR,
        "no step after a discard"
    );
    assert_eq!(
        inst.terminate(),
        status::ERROR,
        "terminate is not allowed from the error state"
    );
}

#[test]
fn instances_are_independent() {
    let mut a = instance("a");
    let mut b = instance("b");
    assert_eq!(a.initialize(0.0, None, |_| status::OK), status::OK);
    assert_eq!(
        b.initialize(0.0, None, |i| i
            .set_string(&[vr("waypoints")], &["0,0,0; 100,0,0"])),
        status::OK
    );
    for k in 0..30 {
        a.do_step(k as f64 * 0.1, 0.1);
        b.do_step(k as f64 * 0.1, 0.1);
    }
    let (sa, sb) = (state(&mut a), state(&mut b));
    assert_ne!(sa, sb);
    let mut c = instance("c");
    assert_eq!(c.initialize(0.0, None, |_| status::OK), status::OK);
    for k in 0..30 {
        c.do_step(k as f64 * 0.1, 0.1);
    }
    assert_eq!(state(&mut c), sa);
}

#[test]
fn instantiate_refuses_a_wrong_guid_or_type() {
    let err = fmi_import::Instance::new(library(), "x", "{not-ours}", false)
        .err()
        .unwrap();
    assert!(err.contains("does not match"), "{err}");
}

#[test]
fn debug_logging_is_honoured() {
    let mut inst = instance("log");
    assert_eq!(inst.set_debug_logging(false, &[]), status::OK);
    assert_eq!(inst.do_step(0.0, 0.1), status::ERROR);
    assert!(inst.take_log().is_empty(), "errors silenced");
    inst.reset();
    assert_eq!(inst.set_debug_logging(true, &["logEvents"]), status::OK);
    assert_eq!(inst.initialize(0.0, None, |_| status::OK), status::OK);
    let log = inst.take_log();
    assert!(
        log.iter()
            .any(|r| r.category == "logEvents" && r.message.contains("initialized")),
        "{log:?}"
    );
    assert_eq!(
        inst.set_debug_logging(true, &["logNothing"]),
        status::WARNING
    );
}

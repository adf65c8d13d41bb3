//! A master's own controllers and guidance around the vehicle: ignored inputs warn once, the setpoint inputs
//! drive the autopilots, and a master that computes our guidance itself reproduces the built-in loop bit for bit.

mod common;

use common::*;
use fmi_import::{status, Instance};
use std::f64::consts::PI;

const H: f64 = 0.1;

fn get(inst: &mut Instance, name: &str) -> f64 {
    let mut v = [0.0];
    assert_eq!(inst.get_real(&[vr(name)], &mut v), status::OK, "{name}");
    v[0]
}

fn ssa(a: f64) -> f64 {
    (a + PI).rem_euclid(2.0 * PI) - PI
}

fn warnings(inst: &Instance) -> Vec<String> {
    inst.take_log()
        .into_iter()
        .filter(|r| r.status == status::WARNING)
        .map(|r| r.message)
        .collect()
}

#[test]
fn an_input_the_autopilot_overrides_warns_once_naming_the_switch() {
    let mut inst = instance("ignored");
    assert_eq!(inst.initialize(0.0, None, |_| status::OK), status::OK);
    assert_eq!(inst.set_real(&[vr("delta_r")], &[0.3]), status::OK);
    assert_eq!(inst.do_step(0.0, H), status::WARNING);
    let w = warnings(&inst);
    assert_eq!(w.len(), 1, "{w:?}");
    assert!(
        w[0].contains("delta_r = 0.3 is ignored") && w[0].contains("set autopilot.rudder = false"),
        "{}",
        w[0]
    );
    // The autopilot's command is in effect, not the input.
    assert!((get(&mut inst, "delta_r_cmd") - 0.3).abs() > 0.1);
    // Once per instance and input: the next steps are quiet, another ignored input warns once in turn.
    assert_eq!(inst.do_step(H, H), status::OK);
    assert_eq!(inst.set_real(&[vr("u_d_cmd")], &[1.0]), status::OK);
    assert_eq!(inst.do_step(2.0 * H, H), status::WARNING);
    let w = warnings(&inst);
    assert!(
        w.len() == 1 && w[0].contains("set setpoint.surge_external = true"),
        "{w:?}"
    );
    assert_eq!(inst.do_step(3.0 * H, H), status::OK);
    assert!(warnings(&inst).is_empty());
}

#[test]
fn inputs_left_at_their_start_or_in_use_do_not_warn() {
    let mut inst = instance("quiet");
    assert_eq!(
        inst.initialize(0.0, None, |i| i
            .set_boolean(&[vr("autopilot.rudder")], &[false])),
        status::OK
    );
    // A master that writes every connected input, zeros included, hears nothing.
    assert_eq!(
        inst.set_real(&vrs(&["n", "delta_s"]), &[0.0, 0.0]),
        status::OK
    );
    assert_eq!(inst.set_real(&[vr("delta_r")], &[0.2]), status::OK);
    for k in 0..5 {
        assert_eq!(inst.do_step(k as f64 * H, H), status::OK);
    }
    assert!(warnings(&inst).is_empty());
    assert_eq!(get(&mut inst, "delta_r_cmd"), 0.2);
}

/// Flies `steps` steps of H with the given switches on, the setpoint inputs held at `setpoints`.
fn fly_on_setpoints(
    switches: &[&str],
    setpoints: &[(&str, f64)],
    steps: usize,
) -> Instance<'static> {
    let mut inst = instance("setpoints");
    let on = vec![true; switches.len()];
    assert_eq!(
        inst.initialize(0.0, None, |i| i.set_boolean(&vrs(switches), &on)),
        status::OK
    );
    let names: Vec<&str> = setpoints.iter().map(|(n, _)| *n).collect();
    let values: Vec<f64> = setpoints.iter().map(|(_, v)| *v).collect();
    for k in 0..steps {
        assert_eq!(inst.set_real(&vrs(&names), &values), status::OK);
        assert_eq!(inst.do_step(k as f64 * H, H), status::OK, "step {k}");
    }
    assert!(warnings(&inst).is_empty());
    inst
}

#[test]
fn the_surge_autopilot_follows_the_speed_setpoint_input() {
    let mut inst = fly_on_setpoints(&["setpoint.surge_external"], &[("u_d_cmd", 1.0)], 400);
    let u = get(&mut inst, "u_r");
    assert!(
        (u - 1.0).abs() < 0.01,
        "u_r = {u}, not the setpoint 1.0 (u_d is 1.5)"
    );
    // The observations' surge error is against the setpoint in effect.
    assert!((get(&mut inst, "obs_ct[10]") - (1.0 - u) / 2.0).abs() < 1e-12);
}

#[test]
fn the_course_and_elevation_autopilots_follow_their_setpoint_inputs() {
    let (chi_d, ups_d) = (-0.8, 0.15);
    let mut inst = fly_on_setpoints(
        &["setpoint.course_external", "setpoint.elevation_external"],
        &[("chi_d_cmd", chi_d), ("upsilon_d_cmd", ups_d)],
        600,
    );
    let (chi, ups) = (get(&mut inst, "chi"), get(&mut inst, "upsilon"));
    assert!(
        ssa(chi - chi_d).abs() < 0.02,
        "chi = {chi}, setpoint {chi_d}"
    );
    assert!(
        (ups - ups_d).abs() < 0.02,
        "upsilon = {ups}, setpoint {ups_d}"
    );
    // The outputs and the observations use the setpoints, not the line of sight.
    assert_eq!(get(&mut inst, "chi_d"), chi_d);
    assert_eq!(get(&mut inst, "upsilon_d"), ups_d);
    let course_error = get(&mut inst, "obs_ct[11]");
    assert!((course_error - ssa(chi_d - chi) / PI).abs() < 1e-12);
    let elevation_error = get(&mut inst, "obs_vt[12]");
    assert!((elevation_error - ssa(ups_d - ups) / PI).abs() < 1e-12);
}

#[test]
fn a_master_that_feeds_our_own_guidance_back_flies_the_built_in_loop_bit_for_bit() {
    // The cascade with a user's guidance over our autopilots: here the "user's guidance" is the line of sight of
    // a twin instance, read at each communication point and fed to the setpoint inputs.
    let mut builtin = instance("builtin");
    assert_eq!(builtin.initialize(0.0, None, |_| status::OK), status::OK);
    let switches = vrs(&[
        "setpoint.surge_external",
        "setpoint.course_external",
        "setpoint.elevation_external",
    ]);
    let mut external = instance("external");
    assert_eq!(
        external.initialize(0.0, None, |i| i.set_boolean(&switches, &[true; 3])),
        status::OK
    );
    let setpoints = vrs(&["u_d_cmd", "chi_d_cmd", "upsilon_d_cmd"]);
    for k in 0..1100 {
        let t = k as f64 * H;
        let guidance = [
            1.5,
            get(&mut builtin, "chi_d"),
            get(&mut builtin, "upsilon_d"),
        ];
        assert_eq!(external.set_real(&setpoints, &guidance), status::OK);
        assert_eq!(builtin.do_step(t, H), status::OK);
        assert_eq!(external.do_step(t, H), status::OK);
        assert_eq!(state(&mut builtin), state(&mut external), "step {k}");
    }
    let mut complete = [false];
    builtin.get_boolean(&[vr("path_complete")], &mut complete);
    assert!(complete[0], "the twin flew the whole test path");
}

#[test]
fn a_positive_rudder_turns_to_port_and_a_positive_elevator_dives() {
    // The sign conventions the documentation states, from a level start on a straight path.
    let fly = |input: &str| {
        let mut inst = instance("signs");
        let off = vrs(&["autopilot.rudder", "autopilot.elevator"]);
        assert_eq!(
            inst.initialize(0.0, None, |i| {
                i.set_boolean(&off, &[false, false])
                    .max(i.set_string(&[vr("waypoints")], &["0,0,0; 100,0,0"]))
            }),
            status::OK
        );
        assert_eq!(inst.set_real(&[vr(input)], &[0.3]), status::OK);
        for k in 0..50 {
            assert_eq!(inst.do_step(k as f64 * H, H), status::OK);
        }
        (
            get(&mut inst, "psi"),
            get(&mut inst, "theta"),
            get(&mut inst, "z"),
        )
    };
    let (psi, _, _) = fly("delta_r");
    assert!(psi < -0.1, "psi = {psi}: a positive rudder turns to port");
    let (_, theta, z) = fly("delta_s");
    assert!(
        theta < -0.05 && z > 0.1,
        "theta = {theta}, z = {z}: a positive elevator dives"
    );
}

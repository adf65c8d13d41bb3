//! The collision-avoidance variables on the generic layer: obstacles set, drawn, refused; the sonar and the
//! collision outputs as a master reads them; the avoidance rule as a tunable; saved states mid-avoidance.

use super::variables::{boolean, integer, real, string, table, REAL_START};
use super::{Context, Vehicle};
use crate::model::autopilot::TICK;
use crate::model::avoidance::Avoidance;
use fmi_slave::instance::Instance;
use fmi_slave::logging::Logger;
use fmi_slave::state::{deserialize, serialize};

fn vr(name: &str) -> u32 {
    table()
        .by_name(name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .vr
}

fn in_initialization_mode() -> Instance<Vehicle> {
    let logger = Logger::new(None, std::ptr::null_mut(), "t", false);
    let mut i = Instance::new("t", logger, table(), Context::default());
    i.setup_experiment(0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    i
}

/// A straight path north at 2 m depth with `obstacles` on it, the vehicle at its start.
fn straight(obstacles: &str) -> Instance<Vehicle> {
    let mut i = in_initialization_mode();
    i.set_string(
        &[vr("waypoints"), vr("obstacles")],
        &["0,0,2; 200,0,2".into(), obstacles.into()],
    )
    .unwrap();
    i.set_real(&[vr("start.z")], &[2.0]).unwrap();
    i
}

#[test]
fn without_obstacles_the_sonar_reads_nothing_and_the_clearance_is_a_million() {
    let mut i = in_initialization_mode();
    i.exit_initialization_mode().unwrap();
    for _ in 0..30 {
        i.do_step(i.time(), TICK).unwrap();
    }
    let v = i.values();
    assert!(real::SONAR_CLOSENESS.iter().all(|k| v.real[*k] == 0.0));
    assert_eq!(v.real[real::COLLISION_CLEARANCE], 1e6);
    assert_eq!(v.real[real::COLLISION_CLEARANCE_MIN], 1e6);
    assert!(!v.boolean[boolean::COLLISION_OCCURRED]);
    assert_eq!(v.integer[integer::COLLISION_COUNT], 0);
    assert_eq!(v.string[string::OBSTACLES_IN_USE], "");
    // without the rule and the setpoint inputs, the autopilots follow the path's own targets
    assert_eq!(v.real[real::CHI_D], v.real[real::CHI_LOS]);
    assert_eq!(v.real[real::UPSILON_D], v.real[real::UPSILON_LOS]);
}

#[test]
fn a_sphere_dead_ahead_reads_one_minus_its_distance_in_the_centre_ray_in_initialization_mode() {
    // its surface 10 m ahead of the vehicle's origin
    let mut i = straight("15,0,2,5");
    let centre = vr("sonar.closeness[113]"); // column 8 of 15 from port, row 8 from the lowest
    let mut out = [0.0; 3];
    i.get_real(
        &[
            centre,
            vr("sonar.closeness[112]"),
            vr("collision.clearance"),
        ],
        &mut out,
    )
    .unwrap();
    assert!((out[0] - (1.0 - 10.0 / 25.0)).abs() < 1e-12, "{out:?}");
    // the ray one column to port crosses the sphere farther away
    assert!(out[1] > 0.0 && out[1] < out[0], "{out:?}");
    // the safety sphere (1 m) is 9 m from the surface
    assert!((out[2] - 9.0).abs() < 1e-12, "{out:?}");
    let s = i.get_string(&[vr("obstacles_in_use")]).unwrap();
    assert_eq!(s[0].to_str().unwrap(), "15.0,0.0,2.0,5.0");
    // the pooled block holding the centre ray (rows 7-8, columns 7-8: block (4, 4))
    let mut pooled = [0.0];
    i.get_real(&[vr("obs_colav[42]")], &mut pooled).unwrap();
    assert_eq!(pooled[0], out[0]);
}

#[test]
fn flying_into_a_sphere_latches_a_collision_and_counts_one_entry() {
    let mut i = straight("30,0,2,3");
    i.exit_initialization_mode().unwrap();
    let mut least = f64::INFINITY;
    for _ in 0..300 {
        i.do_step(i.time(), TICK).unwrap();
        least = least.min(i.values().real[real::COLLISION_CLEARANCE]);
    }
    let v = i.values();
    assert!(v.boolean[boolean::COLLISION_OCCURRED]);
    assert_eq!(v.integer[integer::COLLISION_COUNT], 1);
    // the per-internal-step minimum is at most what the communication points saw
    assert!(v.real[real::COLLISION_CLEARANCE_MIN] <= least);
    assert!(v.real[real::COLLISION_CLEARANCE_MIN] < -3.0);
    // past the sphere, the clearance grows again
    assert!(v.real[real::COLLISION_CLEARANCE] > 0.0);
}

#[test]
fn the_rule_is_a_tunable_that_bends_chi_d_and_leaves_chi_los_alone() {
    let run = |enabled: bool| {
        let mut i = straight("40,0,2,4");
        i.exit_initialization_mode().unwrap();
        i.set_boolean(&[vr("avoidance.enabled")], &[i32::from(enabled)])
            .unwrap();
        let mut bent = 0;
        for _ in 0..300 {
            i.do_step(i.time(), TICK).unwrap();
            let r = &i.values().real;
            if (r[real::CHI_D] - r[real::CHI_LOS]).abs() > 1e-3
                || (r[real::UPSILON_D] - r[real::UPSILON_LOS]).abs() > 1e-3
            {
                bent += 1;
            }
        }
        (bent, i.values().boolean[boolean::COLLISION_OCCURRED])
    };
    assert_eq!(run(false), (0, true));
    let (bent, collided) = run(true);
    assert!(bent > 10, "the rule bent the targets at {bent} steps");
    assert!(
        !collided,
        "the rule steers clear of a lone sphere on the path"
    );
}

#[test]
fn chi_los_stays_the_paths_target_while_a_setpoint_input_drives_the_course_autopilot() {
    let mut i = straight("");
    i.set_boolean(&[vr("setpoint.course_external")], &[1])
        .unwrap();
    i.set_real(&[vr("chi_d_cmd")], &[0.5]).unwrap();
    i.exit_initialization_mode().unwrap();
    for _ in 0..200 {
        i.do_step(i.time(), TICK).unwrap();
    }
    let r = &i.values().real;
    assert_eq!(r[real::CHI_D], 0.5);
    // the vehicle turned east of the path (y > 0), so the path's target points back west of north
    assert!(r[real::Y] > 5.0, "{}", r[real::Y]);
    assert!(r[real::CHI_LOS] < -0.1, "{}", r[real::CHI_LOS]);
    // and the observation's course error is against chi_los
    let chi = r[real::CHI];
    let expect =
        (crate::model::gnc::ssa(r[real::CHI_LOS] - chi) / std::f64::consts::PI).clamp(-1.0, 1.0);
    assert_eq!(r[real::OBS_COLAV_13], expect);
}

#[test]
fn malformed_or_too_many_obstacles_fail_exit_initialization_naming_what_and_where() {
    let mut i = straight("10,0,0,2; 20,0,0,-1");
    let err = i.exit_initialization_mode().unwrap_err();
    assert!(err.contains("obstacles: sphere 2"), "{err}");
    assert!(err.contains("r"), "{err}");
    let many: Vec<String> = (0..257).map(|k| format!("{},50,0,1", 3 * k)).collect();
    let mut i = straight(&many.join("; "));
    let err = i.exit_initialization_mode().unwrap_err();
    assert!(err.contains("257") && err.contains("256"), "{err}");
}

#[test]
fn spheres_far_away_or_huge_are_refused_and_a_far_one_is_not_read_as_none() {
    // Squared distances overflowed: the vehicle inside this sphere read clearance 1e6 and no collision.
    for (obstacles, message) in [
        (
            "1e160,0,0,1e160",
            "obstacles: sphere 1: x = 1e160 is too far: a centre coordinate is at most 1e5 m",
        ),
        (
            "10,0,0,2; 0,0,0,2e5",
            "obstacles: sphere 2: radius 200000.0 is too large: at most 1e5 m",
        ),
    ] {
        let mut i = straight(obstacles);
        let err = i.exit_initialization_mode().unwrap_err();
        assert!(err.contains(message), "{obstacles}: {err}");
    }
    // Drawn on a path beyond the bound: refused the same way, naming the level.
    let mut i = in_initialization_mode();
    i.set_string(&[vr("waypoints")], &["2e5,0,0; 2.001e5,0,0".into()])
        .unwrap();
    i.set_integer(&[vr("obstacle.level")], &[1]).unwrap();
    let err = i.exit_initialization_mode().unwrap_err();
    assert!(
        err.contains("obstacle.level = 1 (intermediate): drawn sphere 1 on the path: x = ")
            && err.contains("is too far"),
        "{err}"
    );
    // The farthest sphere allowed, 1e5 m away (radius 1, safety radius 1): its true clearance, never the no-obstacle 1e6 (this read 1e6 for
    // a sphere 2e6 m away).
    let mut i = straight("1e5,0,0,1");
    i.exit_initialization_mode().unwrap();
    let c = i.values().real[real::COLLISION_CLEARANCE];
    assert!((c - (1e5 - 2.0)).abs() < 1e-3, "{c}");
}

#[test]
fn drawn_levels_answer_in_initialization_mode_on_the_colav_path() {
    let mut i = in_initialization_mode();
    i.set_string(&[vr("waypoints")], &["".into()]).unwrap();
    i.set_integer(
        &[
            vr("path_generator"),
            vr("n_waypoints"),
            vr("path_seed"),
            vr("obstacle.level"),
            vr("obstacle.seed"),
        ],
        &[2, 7, 3, 2, 9],
    )
    .unwrap();
    let path = i.get_string(&[vr("path")]).unwrap()[0]
        .to_str()
        .unwrap()
        .to_owned();
    let points: Vec<Vec<f64>> = path
        .split(';')
        .map(|p| p.split(',').map(|x| x.trim().parse().unwrap()).collect())
        .collect();
    assert_eq!(points.len(), 7);
    for w in points.windows(2) {
        let d: f64 = (0..3)
            .map(|k| (w[1][k] - w[0][k]).powi(2))
            .sum::<f64>()
            .sqrt();
        assert!((d - 50.0).abs() < 1e-9, "colav segments are 50 m: {d}");
    }
    let in_use = i.get_string(&[vr("obstacles_in_use")]).unwrap()[0]
        .to_str()
        .unwrap()
        .to_owned();
    assert_eq!(in_use.split(';').count(), 3, "{in_use}");
    // another obstacle seed, other spheres on the same path
    i.set_integer(&[vr("obstacle.seed")], &[10]).unwrap();
    let other = i.get_string(&[vr("obstacles_in_use")]).unwrap()[0]
        .to_str()
        .unwrap()
        .to_owned();
    assert_ne!(other, in_use);
    i.exit_initialization_mode().unwrap();
    assert_eq!(i.values().string[string::OBSTACLES_IN_USE], other);
}

#[test]
fn settings_without_effect_are_warned_at_exit() {
    let mut i = in_initialization_mode();
    i.set_integer(&[vr("obstacle.seed"), vr("path_generator")], &[5, 2])
        .unwrap();
    let found = super::bindings::overridden(i.values());
    assert_eq!(found.len(), 2, "{found:#?}");
    assert!(found
        .iter()
        .any(|m| m.contains("obstacle.seed = 5 has no effect: obstacle.level is none")));
    assert!(found
        .iter()
        .any(|m| m.contains("path_generator = 2 has no effect: waypoints is given")));
}

#[test]
fn restored_mid_avoidance_a_run_continues_bit_for_bit() {
    let start = || {
        let mut i = straight("35,0,2,3; 60,6,1,4");
        i.set_boolean(&[vr("avoidance.enabled")], &[1]).unwrap();
        i.set_integer(&[vr("sonar.period")], &[3]).unwrap();
        i.exit_initialization_mode().unwrap();
        i
    };
    let mut straight_on = start();
    let mut saved = start();
    for _ in 0..137 {
        straight_on.do_step(straight_on.time(), TICK).unwrap();
        saved.do_step(saved.time(), TICK).unwrap();
    }
    // mid-avoidance, between two sonar updates
    let snapshot = saved.snapshot();
    let bytes = serialize(&snapshot, &table()).unwrap();
    for _ in 0..40 {
        saved.do_step(saved.time(), TICK).unwrap();
    }
    let mut restored = start();
    restored.restore(&snapshot);
    let mut deserialized = start();
    deserialized.restore(&deserialize::<Vehicle>(&bytes, &table()).unwrap());
    for _ in 0..40 {
        for i in [&mut straight_on, &mut restored, &mut deserialized] {
            i.do_step(i.time(), TICK).unwrap();
        }
    }
    let bits = |i: &Instance<Vehicle>| {
        let v = i.values();
        (
            v.real.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
            v.integer.clone(),
            v.boolean.clone(),
        )
    };
    assert_eq!(bits(&restored), bits(&straight_on));
    assert_eq!(bits(&deserialized), bits(&straight_on));
    assert_eq!(bits(&saved), bits(&straight_on));
    let r = &straight_on.values().real;
    assert!(real::SONAR_CLOSENESS.iter().any(|k| r[*k] > 0.0));
}

#[test]
fn the_rules_start_values_are_the_models_defaults() {
    let d = Avoidance::default();
    assert_eq!(
        [
            REAL_START[real::AVOIDANCE_DISTANCE],
            REAL_START[real::AVOIDANCE_MARGIN],
            REAL_START[real::AVOIDANCE_GAIN]
        ],
        [d.distance, d.margin, d.gain]
    );
}

#[test]
fn readings_of_spheres_removed_in_initialization_mode_do_not_linger() {
    // without obstacles the readings are written once per model, not per step: a model rebuilt without the spheres
    // of the one before must still answer 0
    let mut i = straight("15,0,2,5");
    let (centre, pooled) = (vr("sonar.closeness[113]"), vr("obs_colav[42]"));
    let mut out = [0.0; 2];
    i.get_real(&[centre, pooled], &mut out).unwrap();
    assert!(out[0] > 0.5 && out[1] == out[0], "{out:?}");
    i.set_string(&[vr("obstacles")], &["".into()]).unwrap();
    i.get_real(&[centre, pooled], &mut out).unwrap();
    assert_eq!(out, [0.0, 0.0]);
    i.exit_initialization_mode().unwrap();
    for _ in 0..15 {
        i.do_step(i.time(), TICK).unwrap();
    }
    let r = &i.values().real;
    assert!(real::SONAR_CLOSENESS
        .iter()
        .chain(&real::OBS_COLAV[14..])
        .all(|k| r[*k] == 0.0));
}

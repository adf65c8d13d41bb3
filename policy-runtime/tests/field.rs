//! The avoidances the master flies through the autopilots' setpoints (the potential field, the rule with a memory) as
//! controller files: each is the PID path follower to the bit where nothing is near, avoids what the PID hits, and
//! the files and combinations it cannot fly with are refused by name.

mod common;

use common::{colav_scenarios, root, with_fmu};
use policy_runtime::closed_loop::Transfer;
use policy_runtime::controller::{Controller, Spec};
use policy_runtime::runner::fly_all;
use serde_json::Value;
use std::path::PathBuf;

fn file(name: &str, format: &str, parameters: &str) -> PathBuf {
    let path = std::env::temp_dir().join(format!("field-{}-{name}.json", std::process::id()));
    let text = format!(r#"{{"format": "{format}", "version": 1, "parameters": {parameters}}}"#);
    std::fs::write(&path, text).unwrap();
    path
}

const FIELD: &str = r#"{"field.distance": 12.0, "field.repulsion": 4.0, "field.circulation": 1.0, "field.memory": 0.5}"#;
const DETOUR: &str =
    r#"{"detour.distance": 10.4, "detour.margin": 1.24, "detour.gain": 0.7, "detour.hold": 3}"#;

#[test]
fn each_is_the_pid_where_nothing_is_near_and_avoids_what_the_pid_hits() {
    with_fmu(|fmu, lib| {
        let field_file = file("fly", "auv-fmu-potential-field", FIELD);
        let detour_file = file("fly-detour", "auv-fmu-detour", DETOUR);
        let load = |label: &str, path: &PathBuf| {
            Spec::parse(&format!("{label}={}", path.display()))
                .unwrap()
                .load()
                .unwrap()
        };
        let (field, detour) = (load("field", &field_file), load("detour", &detour_file));
        assert!(field.description().ends_with("+ potential field"));
        assert!(detour.description().ends_with("+ detour rule"));
        let mut scenarios = colav_scenarios(fmu, lib, &["beginner", "advanced"], "validation", 2);
        scenarios.extend(colav_scenarios(fmu, lib, &["test-sphere"], "test", 2));
        let controllers = [Controller::pid(), field, detour];
        let rows = fly_all(fmu, lib, &controllers, &scenarios, 2, Transfer::Ordered).unwrap();
        let of = |controller: &str, condition: &str| {
            rows.iter()
                .filter(|r| r.controller == controller && r.scenario.condition == condition)
                .collect::<Vec<_>>()
        };
        for r in rows.iter().filter(|r| r.controller != "pid") {
            assert!(r.error.is_none(), "{:?}", r.error);
            for switch in ["setpoint.course_external", "setpoint.elevation_external"] {
                assert_eq!(r.scenario.parameters.get(switch), Some(&Value::Bool(true)));
            }
        }
        for steered in ["field", "detour"] {
            // nothing to avoid: the setpoints are the line-of-sight targets the FMU would have used, to the bit
            for (p, f) in of("pid", "beginner").iter().zip(of(steered, "beginner")) {
                assert_eq!(p.steps, f.steps);
                assert_eq!(p.metrics.rms_e.to_bits(), f.metrics.rms_e.to_bits());
                assert_eq!(p.metrics.rms_h.to_bits(), f.metrics.rms_h.to_bits());
            }
            // among obstacles: the PID collides where each passes and completes
            for condition in ["advanced", "test-sphere"] {
                for (p, f) in of("pid", condition).iter().zip(of(steered, condition)) {
                    assert!(p.colav.unwrap().collided, "{condition}");
                    let c = f.colav.unwrap();
                    assert!(c.success, "{steered} on {condition}: {c:?}");
                    assert!(
                        f.metrics.rms_e > p.metrics.rms_e,
                        "it left the path to pass"
                    );
                }
            }
        }
        std::fs::remove_file(field_file).ok();
        std::fs::remove_file(detour_file).ok();
    });
}

#[test]
fn bad_field_files_and_what_a_field_cannot_fly_with_are_refused_by_name() {
    let good = file("good", "auv-fmu-potential-field", FIELD);
    let rule = file(
        "rule",
        "auv-fmu-avoidance",
        r#"{"avoidance.distance": 24.0, "avoidance.margin": 0.7, "avoidance.gain": 1.0}"#,
    );
    let detour = file("detour", "auv-fmu-detour", DETOUR);
    let bad = file(
        "bad",
        "auv-fmu-potential-field",
        &FIELD.replace("\"field.memory\": 0.5", "\"field.memory\": 1.5"),
    );
    let load = |files: &[&PathBuf]| {
        let list: Vec<String> = files.iter().map(|f| f.display().to_string()).collect();
        Spec::parse(&format!("x={}", list.join("+")))
            .unwrap()
            .load()
    };
    let cross_track = root().join("policies/cross_track.json");
    for (files, why) in [
        (
            vec![&bad],
            "field.memory = 1.5: the memory is a finite number from 0 up to, not including, 1",
        ),
        (vec![&good, &good], "more than one potential-field file"),
        (
            vec![&good, &rule],
            "a potential-field file beside the avoidance rule's",
        ),
        (
            vec![&good, &cross_track],
            "the potential field steers through the rudder autopilot, which an agent drives",
        ),
    ] {
        let err = load(&files).unwrap_err();
        assert!(err.contains(why), "{err}");
    }
    for f in [good, rule, bad, detour] {
        std::fs::remove_file(f).ok();
    }
}

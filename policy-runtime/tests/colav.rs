//! The `colav` suite in the runtime: rows that carry the drawn level and seed or the explicit spheres (never both)
//! and the spheres in use, that replay from their parameters, success and collisions in the rows and statistics,
//! and the avoidance rule as a controller file.

mod common;

use common::{colav_scenarios, with_fmu};
use policy_runtime::closed_loop::Transfer;
use policy_runtime::controller::{Controller, Spec};
use policy_runtime::runner::fly_all;
use policy_runtime::stats::{statistics, Bootstrap};
use policy_runtime::suite::Scenario;
use serde_json::Value;
use std::path::PathBuf;

fn rule_file(name: &str, parameters: &str) -> PathBuf {
    let path = std::env::temp_dir().join(format!("rule-{}-{name}.json", std::process::id()));
    let text =
        format!(r#"{{"format": "auv-fmu-avoidance", "version": 1, "parameters": {parameters}}}"#);
    std::fs::write(&path, text).unwrap();
    path
}

const RULE: &str =
    r#"{"avoidance.distance": 24.0, "avoidance.margin": 0.7, "avoidance.gain": 1.0}"#;

#[test]
fn rows_carry_the_level_and_seed_or_the_spheres_never_both_and_the_spheres_in_use() {
    with_fmu(|fmu, lib| {
        let drawn = colav_scenarios(
            fmu,
            lib,
            &[
                "beginner",
                "intermediate",
                "proficient",
                "advanced",
                "expert",
            ],
            "validation",
            3,
        );
        assert_eq!(drawn.len(), 15);
        for s in &drawn {
            let p = &s.parameters;
            assert!(!p.contains_key("obstacles"), "{}", s.scenario);
            assert!(!p.contains_key("path_generator") && !p.contains_key("path_seed"));
            assert_eq!(s.max_steps, 4000, "the authors' 4000 steps for 300 m");
            assert!((s.path_length - 300.0).abs() < 1e-9);
            let spheres = s.obstacles_in_use.as_deref().map(|o| o.split(';').count());
            let (level, count) = match s.condition.as_str() {
                "beginner" => (None, None),
                "intermediate" => (Some(1), spheres),
                "proficient" => (Some(2), Some(3)),
                _ => (Some(3), Some(8)),
            };
            assert_eq!(
                p.get("obstacle.level").and_then(Value::as_i64),
                level,
                "{}",
                s.scenario
            );
            assert_eq!(p.contains_key("obstacle.seed"), level.is_some());
            assert_eq!(spheres, count, "{}", s.scenario);
            // the authors' start: behind the first waypoint (the origin), within a few metres of the path
            let x = p["start.x"].as_f64().unwrap();
            assert!((-10.0..=0.0).contains(&x), "{x}");
        }
        // the levels nest: the same seed's intermediate spheres begin the proficient ones
        let of = |c: &str| {
            drawn
                .iter()
                .find(|s| s.condition == c && s.index == 1)
                .unwrap()
        };
        let (i, p) = (of("intermediate"), of("proficient"));
        assert!(p
            .obstacles_in_use
            .as_ref()
            .unwrap()
            .starts_with(i.obstacles_in_use.as_ref().unwrap().as_str()));
        assert_eq!(
            i.parameters["start.y"],
            of("beginner").parameters["start.y"]
        );
        // the fixed scenarios: explicit spheres, given or test paths, the test split only
        assert!(colav_scenarios(fmu, lib, &["horizontal"], "validation", 3).is_empty());
        let fixed = colav_scenarios(
            fmu,
            lib,
            &["test-sphere", "horizontal", "deadend-closed"],
            "test",
            3,
        );
        assert_eq!(fixed.len(), 3);
        for s in &fixed {
            assert!(!s.parameters.contains_key("obstacle.level"));
            assert_eq!(
                s.parameters["obstacles"].as_str(),
                s.obstacles_in_use.as_deref(),
                "{}",
                s.scenario
            );
        }
        assert_eq!(
            fixed[2]
                .obstacles_in_use
                .as_ref()
                .unwrap()
                .split(';')
                .count(),
            82
        );
        assert_eq!(fixed[1].max_steps, 1334, "2 x 100 m / 1.5 m/s / 0.1 s");
    });
}

#[test]
fn a_row_replays_from_its_spheres_in_use_and_scores_success_and_collisions() {
    with_fmu(|fmu, lib| {
        let mut scenarios = colav_scenarios(fmu, lib, &["proficient"], "validation", 3);
        scenarios.extend(colav_scenarios(
            fmu,
            lib,
            &["test-sphere", "deadend-closed"],
            "test",
            3,
        ));
        let rule = rule_file("replay", RULE);
        let classical = Spec::parse(&format!("classical={}", rule.display()))
            .unwrap()
            .load()
            .unwrap();
        assert!(classical.description().ends_with("+ avoidance rule"));
        let controllers = [Controller::pid(), classical];
        let rows = fly_all(fmu, lib, &controllers, &scenarios, 2, Transfer::Ordered).unwrap();
        for r in &rows {
            let c = r
                .colav
                .expect("a row among obstacles has its colav figures");
            assert!(r.error.is_none(), "{:?}", r.error);
            assert_eq!(c.success, r.completed && !c.collided);
            assert_eq!(c.collided, c.collisions > 0);
            assert_eq!(
                c.collided,
                c.clearance_min < 0.0,
                "{}: {c:?}",
                r.scenario.scenario
            );
            assert_eq!(c.time_to_finish.is_nan(), !r.completed);
            let on = r.scenario.parameters.get("avoidance.enabled") == Some(&Value::Bool(true));
            assert_eq!(on, r.controller == "classical");
        }
        let pid = |name: &str| {
            rows.iter()
                .find(|r| r.controller == "pid" && r.scenario.condition == name)
                .unwrap()
        };
        assert!(pid("test-sphere").colav.unwrap().collided);
        assert!(pid("deadend-closed").colav.unwrap().collided);
        assert!(rows
            .iter()
            .filter(|r| r.controller == "pid")
            .all(|r| r.colav.unwrap().collided));
        let cl = rows
            .iter()
            .find(|r| r.controller == "classical" && r.scenario.condition == "test-sphere")
            .unwrap();
        assert!(cl.colav.unwrap().success, "{:?}", cl.colav);

        // the same flights from the explicit spheres instead of the level and seed: bitwise the same
        let explicit: Vec<Scenario> = scenarios
            .iter()
            .map(|s| {
                let mut s = s.clone();
                s.parameters.remove("obstacle.level");
                s.parameters.remove("obstacle.seed");
                s.parameters.insert(
                    "obstacles".into(),
                    s.obstacles_in_use.clone().unwrap().into(),
                );
                s
            })
            .collect();
        let again = fly_all(fmu, lib, &controllers, &explicit, 1, Transfer::Ordered).unwrap();
        for (a, b) in rows.iter().zip(&again) {
            assert_eq!(a.steps, b.steps);
            assert_eq!(a.metrics.rms_e.to_bits(), b.metrics.rms_e.to_bits());
            assert_eq!(format!("{:?}", a.colav), format!("{:?}", b.colav));
        }

        // statistics: success and collisions as rates with intervals, for these groups only
        let groups = statistics(&rows, Some("pid"), &Bootstrap::default());
        let g = groups
            .iter()
            .find(|g| g.controller == "classical" && g.condition == "proficient")
            .unwrap();
        assert_eq!(g.metrics["success"].n, 3);
        assert!(g.metrics["collided"].mean + g.metrics["success"].mean <= 1.0 + 1e-12);
        assert!(g.paired.as_ref().unwrap().metrics.contains_key("success"));
        let table = policy_runtime::report::colav_table(&groups);
        assert!(
            table.contains("success [95% CI]") && table.contains("deadend-closed"),
            "{table}"
        );
        std::fs::remove_file(rule).ok();
    });
}

#[test]
fn bad_avoidance_files_and_two_of_them_are_refused_by_name() {
    let good = rule_file("good", RULE);
    let bad = rule_file(
        "bad",
        r#"{"avoidance.distance": 24.0, "avoidance.margin": 0.7}"#,
    );
    let err = Spec::parse(&format!("x={}", bad.display()))
        .unwrap()
        .load()
        .unwrap_err();
    assert!(
        err.contains("avoidance.gain is missing") && err.contains("rule-"),
        "{err}"
    );
    let err = Spec::parse(&format!("x={}+{}", good.display(), good.display()))
        .unwrap()
        .load()
        .unwrap_err();
    assert!(err.contains("more than one avoidance file"), "{err}");
    for f in [good, bad] {
        std::fs::remove_file(f).ok();
    }
}

#[test]
fn the_tracking_on_clear_stretches_counts_the_steps_with_nothing_within_the_sonars_range() {
    with_fmu(|fmu, lib| {
        let near = colav_scenarios(fmu, lib, &["test-sphere"], "test", 3).remove(0);
        // the same flight with the sphere moved 1 km off the path: every step is clear
        let mut far = near.clone();
        let moved = "73.95602945829488,1007.014656847235,-2.9853431527649583,10.0";
        far.parameters.insert("obstacles".into(), moved.into());
        far.obstacles_in_use = Some(moved.into());
        let rows = fly_all(
            fmu,
            lib,
            &[Controller::pid()],
            &[near, far],
            1,
            Transfer::Ordered,
        )
        .unwrap();
        let (hit, clear) = (rows[0].colav.unwrap(), rows[1].colav.unwrap());
        assert_eq!(clear.clear_steps, rows[1].steps);
        assert_eq!(clear.rms_e_clear.to_bits(), rows[1].metrics.rms_e.to_bits());
        assert_eq!(clear.rms_h_clear.to_bits(), rows[1].metrics.rms_h.to_bits());
        // the sphere on the path: some steps see it (the approach), the rest are clear
        assert!(
            hit.clear_steps > 0 && hit.clear_steps < rows[0].steps,
            "{hit:?}"
        );
    });
}

//! The runtime against the packaged FMU: the expansion of the standard suite, the PID baseline as the FMU flies
//! it, agents that steer, rows independent of the thread count, refusals reported without stopping the suite.

mod common;

use common::{agent, packaged, proportional_rudder, root, scenarios_of, standard, with_fmu};
use fmi_import::{Fmu, Library};
use policy_runtime::closed_loop::{Transfer, Worker};
use policy_runtime::controller::{Controller, PID};
use policy_runtime::runner::fly_all;
use policy_runtime::suite::{expand, expand_all, Scenario};
use serde_json::Value;
use std::path::{Path, PathBuf};

fn scenarios(
    fmu: &Fmu,
    lib: &Library,
    conditions: &[&str],
    split: &str,
    limit: usize,
) -> Vec<Scenario> {
    scenarios_of(&standard(), fmu, lib, conditions, split, limit)
}

fn golden_path(suite: &str) -> PathBuf {
    root().join(format!(
        "policy-runtime/tests/golden/expansion_{suite}.json"
    ))
}

#[test]
fn the_expansion_matches_its_golden_file() {
    for name in ["standard", "robust", "colav"] {
        the_expansion_of_a_suite_matches_its_golden_file(name);
    }
}

fn the_expansion_of_a_suite_matches_its_golden_file(name: &str) {
    with_fmu(|fmu, lib| {
        let s = common::suite(name);
        let mut all = scenarios_of(&s, fmu, lib, &[], "test", 2);
        all.extend(scenarios_of(&s, fmu, lib, &[], "validation", 2));
        let got = serde_json::to_value(&all).unwrap();
        let path = golden_path(name);
        if std::env::var_os("AUV_UPDATE_GOLDEN").is_some() {
            std::fs::write(&path, serde_json::to_string_pretty(&got).unwrap() + "\n").unwrap();
        }
        let want: Value = serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
        // Floats round-trip exactly through serde_json (float_roundtrip), so this is a bitwise comparison.
        assert_eq!(got, want, "the expansion changed: bump configs/scenarios.toml's version and update the golden file");
    });
}

#[test]
fn expanded_scenarios_have_the_suites_properties() {
    with_fmu(|fmu, lib| {
        let suite = standard();
        let test = scenarios(fmu, lib, &[], "test", 100);
        assert_eq!(test.len(), 2 + 6 * 100);
        let validation = scenarios(fmu, lib, &[], "validation", 100);
        assert_eq!(
            validation.len(),
            6 * 10,
            "the test path is in the test split only"
        );
        let range = |s: &str| {
            let r = suite.split(s).unwrap();
            r.first..=r.last
        };
        for (list, split) in [(&test, "test"), (&validation, "validation")] {
            for s in list.iter().filter(|s| s.condition.starts_with("random")) {
                assert!(range(split).contains(&s.seed) && range(split).contains(&s.current_seed));
                assert!(!range("train").contains(&s.seed), "{}", s.scenario);
                let p = &s.parameters;
                let waypoints = p["waypoints"].as_str().unwrap();
                assert_eq!(waypoints.split(';').count(), 12, "{}", s.scenario);
                let start: Vec<f64> = ["start.x", "start.y", "start.z"]
                    .iter()
                    .map(|k| p[*k].as_f64().unwrap())
                    .collect();
                let r = start.iter().map(|x| x * x).sum::<f64>().sqrt();
                assert!(
                    r <= suite.start_radius,
                    "a random start within 5 m of the origin: {r}"
                );
                assert_eq!(
                    s.max_steps,
                    (2.0 * s.path_length / 1.5 / 0.1).ceil() as usize
                );
                if s.condition.starts_with("random-constant") {
                    let v = p["current.V0"].as_f64().unwrap();
                    assert_eq!(
                        v,
                        if s.condition.ends_with("0.5") {
                            0.5
                        } else {
                            1.0
                        }
                    );
                    let beta = p["current.beta"].as_f64().unwrap();
                    assert!(beta.abs() <= std::f64::consts::FRAC_PI_2);
                }
            }
        }
        // Conditions share their index's path and start: they differ by the current only.
        let by = |c: &str, i: usize| {
            test.iter()
                .find(|s| s.condition == c && s.index == i)
                .unwrap()
        };
        for i in [0, 57, 99] {
            let a = &by("random-calm", i).parameters;
            let b = &by("random-constant-1.0", i).parameters;
            for k in ["waypoints", "start.x", "start.y", "start.z"] {
                assert_eq!(a[k], b[k]);
            }
            // The on-path twin flies the same path (and current) from its first waypoint exactly.
            let on = &by("random-calm-on-path", i).parameters;
            assert_eq!(on["waypoints"], a["waypoints"]);
            let first: Vec<f64> = a["waypoints"]
                .as_str()
                .unwrap()
                .split(';')
                .next()
                .unwrap()
                .split(',')
                .map(|x| x.trim().parse().unwrap())
                .collect();
            for (k, axis) in ["start.x", "start.y", "start.z"].iter().enumerate() {
                assert_eq!(on[*axis].as_f64().unwrap(), first[k], "{axis}");
            }
            assert_ne!(on["start.x"], a["start.x"]);
            let gm = &by("random-gauss-markov-on-path", i).parameters;
            assert_eq!(
                gm["current.seed"],
                by("random-gauss-markov", i).parameters["current.seed"]
            );
        }
        // Scenarios differ from one another.
        let mut paths: Vec<&str> = test
            .iter()
            .filter(|s| s.condition == "random-calm")
            .map(|s| s.parameters["waypoints"].as_str().unwrap())
            .collect();
        paths.sort();
        paths.dedup();
        assert_eq!(paths.len(), 100);
        // Constant currents point everywhere: the mean direction of 100 is near zero, and some point up.
        let downward = test
            .iter()
            .filter(|s| s.condition == "random-constant-0.5")
            .filter(|s| s.parameters["current.alpha"].as_f64().unwrap().sin() > 0.0)
            .count();
        assert!(
            (30..=70).contains(&downward),
            "{downward} of 100 currents point down"
        );
    });
}

#[test]
fn an_explicit_waypoint_string_flies_the_generated_path_bitwise() {
    with_fmu(|fmu, lib| {
        let s = scenarios(fmu, lib, &["random-gauss-markov"], "test", 1).remove(0);
        let mut from_seed = s.clone();
        from_seed.parameters.insert("waypoints".into(), "".into());
        from_seed
            .parameters
            .insert("path_seed".into(), s.seed.into());
        from_seed.parameters.insert("n_waypoints".into(), 12.into());
        from_seed.max_steps = 400;
        let mut explicit = s.clone();
        explicit.max_steps = 400;
        let rows = fly_all(
            fmu,
            lib,
            &[Controller::pid()],
            &[from_seed, explicit],
            1,
            Transfer::Ordered,
        )
        .unwrap();
        assert_eq!(rows[0].steps, 400);
        assert_eq!(
            serde_json::to_string(&rows[0].metrics).unwrap(),
            serde_json::to_string(&rows[1].metrics).unwrap()
        );
    });
}

#[test]
fn the_pid_baseline_flies_the_test_path() {
    with_fmu(|fmu, lib| {
        let s = scenarios(
            fmu,
            lib,
            &["test-path-calm", "test-path-current"],
            "test",
            1,
        );
        let rows = fly_all(fmu, lib, &[Controller::pid()], &s, 1, Transfer::Ordered).unwrap();
        let (calm, current) = (&rows[0], &rows[1]);
        assert!(
            calm.completed && (1000..1150).contains(&calm.steps),
            "{calm:?}"
        );
        // MODEL.md section 9: RMS e 0.39 m, RMS h 0.15 m in calm water; about 0.7 and 0.3 m in the test current.
        assert!(
            (calm.metrics.rms_e - 0.39).abs() < 0.01 && (calm.metrics.rms_h - 0.15).abs() < 0.01
        );
        assert!(
            (current.metrics.rms_e - 0.69).abs() < 0.02
                && (current.metrics.rms_h - 0.30).abs() < 0.02
        );
        assert!(current.completed);
        assert_eq!(
            calm.scenario.parameters["autopilot.rudder"],
            Value::Bool(true)
        );
        // The PID's fins have the sign of the errors they correct; the returns are negative and finite.
        assert!(
            calm.metrics.ct_return < 0.0
                && calm.metrics.vt_return < 0.0
                && calm.metrics.e2e_return < 0.0
        );
        assert!(calm.metrics.fin_rms > 0.0 && calm.metrics.fin_variation > 0.0);
        assert!(
            (calm.metrics.mean_thrust - 0.0).abs() > 0.1,
            "the PI drives the thrust"
        );
    });
}

#[test]
fn an_agent_drives_its_fin_and_the_autopilot_lets_go() {
    with_fmu(|fmu, lib| {
        let guid = &fmu.model_description.guid;
        let steer = agent("p", proportional_rudder(guid, 3.0, 2.0));
        assert!(!steer.autopilots()["autopilot.rudder"]);
        let mut s = scenarios(fmu, lib, &["test-path-calm"], "test", 1);
        let rows = fly_all(fmu, lib, &[steer], &s, 1, Transfer::Ordered).unwrap();
        assert!(
            rows[0].completed,
            "a proportional rudder on e and chi~ follows the path: {:?}",
            rows[0]
        );
        assert!(rows[0].metrics.rms_e < 2.0);
        assert_eq!(
            rows[0].scenario.parameters["autopilot.rudder"],
            Value::Bool(false)
        );
        // A rudder held at zero by a null agent: the autopilot no longer steers, the vehicle leaves the path.
        s[0].max_steps = 600;
        let mut idle = agent("idle", proportional_rudder(guid, 0.0, 0.0));
        let mut w = Worker::new(fmu, lib, "idle").unwrap();
        let mut trace = Vec::new();
        let r = w.fly(&mut idle, &s[0], Some(&mut trace)).unwrap();
        assert!(trace.iter().all(|t| t.rudder == 0.0));
        assert!(r.metrics.max_e > 5.0, "{r:?}");
        assert!(
            !r.completed && r.steps == 600 && r.error.is_none(),
            "a capped run is a failure with its metrics"
        );
    });
}

#[test]
fn rows_are_bitwise_the_same_for_any_thread_count() {
    with_fmu(|fmu, lib| {
        let guid = &fmu.model_description.guid;
        let mut s = scenarios(fmu, lib, &[], "validation", 2);
        for x in &mut s {
            x.max_steps = x.max_steps.min(700);
        }
        let controllers = [
            Controller::pid(),
            agent("p", proportional_rudder(guid, 3.0, 2.0)),
        ];
        let one = fly_all(fmu, lib, &controllers, &s, 1, Transfer::Ordered).unwrap();
        let three = fly_all(fmu, lib, &controllers, &s, 3, Transfer::Ordered).unwrap();
        assert_eq!(one.len(), 2 * s.len());
        assert_eq!(
            serde_json::to_string(&one).unwrap(),
            serde_json::to_string(&three).unwrap()
        );
    });
}

#[test]
fn a_refused_scenario_is_reported_and_the_suite_goes_on() {
    with_fmu(|fmu, lib| {
        let mut s = scenarios(fmu, lib, &["test-path-calm"], "test", 1);
        let mut diverging = s[0].clone();
        diverging.scenario = "diverging".into();
        diverging
            .parameters
            .insert("start.v_r".into(), 1e300.into());
        let mut bad = s[0].clone();
        bad.scenario = "bad".into();
        bad.parameters
            .insert("waypoints".into(), "0,0,0; 1,2".into());
        s.insert(0, diverging);
        s.insert(1, bad);
        let rows = fly_all(fmu, lib, &[Controller::pid()], &s, 1, Transfer::Ordered).unwrap();
        let e0 = rows[0].error.as_deref().unwrap_or_default();
        assert!(e0.contains("fmi2DoStep") && !rows[0].completed, "{e0}");
        let e1 = rows[1].error.as_deref().unwrap_or_default();
        assert!(e1.contains("waypoint"), "the FMU's own message: {e1}");
        assert!(
            rows[2].error.is_none() && rows[2].completed,
            "the next scenario flies normally"
        );
    });
}

#[test]
fn a_policy_for_another_fmu_is_refused() {
    with_fmu(|fmu, lib| {
        let s = scenarios(fmu, lib, &["test-path-calm"], "test", 1);
        let other = agent("x", proportional_rudder("{another}", 1.0, 1.0));
        let err = fly_all(fmu, lib, &[other], &s, 1, Transfer::Ordered).unwrap_err();
        assert!(err.contains("exported for the FMU {another}"), "{err}");
    });
}

#[test]
fn an_index_past_the_split_is_refused() {
    with_fmu(|fmu, lib| {
        let suite = standard();
        let mut w = Worker::new(fmu, lib, "x").unwrap();
        let c = suite.condition("random-calm").unwrap();
        let err = expand(&suite, c, "test", 100, fmu, &mut w.inst).unwrap_err();
        assert!(err.contains("no index 100"), "{err}");
    });
}

#[test]
fn the_train_split_flies_its_first_scenarios_only_with_a_limit() {
    with_fmu(|fmu, lib| {
        let suite = standard();
        let mut w = Worker::new(fmu, lib, "x").unwrap();
        let names = vec!["random-calm".to_string()];
        let err = expand_all(&suite, &names, "train", None, fmu, &mut w.inst).unwrap_err();
        assert!(err.contains("--limit"), "{err}");
        let train = scenarios(fmu, lib, &["random-calm", "test-path-calm"], "train", 3);
        let seeds: Vec<i64> = train.iter().map(|s| s.seed).collect();
        assert_eq!(
            seeds,
            [1_000_000, 1_000_002, 1_000_004],
            "no test path in train"
        );
        let test = scenarios(fmu, lib, &["random-calm"], "test", 3);
        assert_ne!(
            train[0].parameters["waypoints"],
            test[0].parameters["waypoints"]
        );
    });
}

/// A gains file for `controller`'s file list.
fn gains_file(name: &str, gains: &str) -> PathBuf {
    let path = std::env::temp_dir().join(format!("gains-{}-{name}.json", std::process::id()));
    let text = format!(r#"{{"format": "auv-fmu-pid-gains", "version": 1, "gains": {gains}}}"#);
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn gains_files_retune_the_autopilots_and_bad_ones_are_refused() {
    use policy_runtime::controller::Spec;
    with_fmu(|fmu, lib| {
        let s = scenarios(fmu, lib, &["random-calm"], "validation", 2);
        let stiff = gains_file(
            "stiff",
            r#"{"autopilot.rudder_kp": 6.0, "autopilot.rudder_kd": 0.5}"#,
        );
        let same = gains_file("same", r#"{"autopilot.surge_kp": 0.0}"#);
        let spec = |text: String| Spec::parse(&text).unwrap().load().unwrap();
        let tuned = spec(format!("tuned={}", stiff.display()));
        assert!(tuned.description().ends_with("(tuned gains)"));
        assert!(
            tuned.autopilots().values().all(|on| *on),
            "a gains file drives nothing"
        );
        let rows = fly_all(
            fmu,
            lib,
            &[Controller::pid(), tuned],
            &s,
            1,
            Transfer::Ordered,
        )
        .unwrap();
        let (pid, tuned) = rows.split_at(2);
        for (a, b) in pid.iter().zip(tuned) {
            assert!(a.error.is_none() && b.error.is_none());
            assert_eq!(b.scenario.parameters["autopilot.rudder_kp"], 6.0);
            assert_ne!(
                a.metrics.rms_e, b.metrics.rms_e,
                "the gains reached the FMU"
            );
        }
        // Two gains files, and a file that is neither, are refused by name.
        let err = Spec::parse(&format!("x={}+{}", stiff.display(), same.display()))
            .unwrap()
            .load()
            .unwrap_err();
        assert!(err.contains("more than one gains file"), "{err}");
        let bad = gains_file("bad", r#"{"autopilot.rudder_kp": -1.0}"#);
        let err = Spec::parse(&format!("x={}", bad.display()))
            .unwrap()
            .load()
            .unwrap_err();
        assert!(err.contains(">= 0") && err.contains("gains-"), "{err}");
        for f in [stiff, same, bad] {
            std::fs::remove_file(f).ok();
        }
    });
}

fn cli(args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_auv-policy-run"))
        .args(args)
        .current_dir(root())
        .output()
        .unwrap()
}

#[test]
fn the_cli_refuses_bad_input_with_one_located_line() {
    let fmu = packaged();
    let fmu = fmu.to_str().unwrap();
    let dir = std::env::temp_dir().join(format!("runtime-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let bad_suite = dir.join("bad.toml");
    let text = std::fs::read_to_string(root().join("configs/scenarios.toml")).unwrap();
    std::fs::write(&bad_suite, text.replace("cap_factor", "cap_factr")).unwrap();
    let bad_policy = dir.join("bad.json");
    std::fs::write(&bad_policy, r#"{"format": "auv-fmu-policy", "version": 9}"#).unwrap();
    let policy_spec = format!("x={}", bad_policy.display());
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (
            vec![
                "suite",
                "--fmu",
                fmu,
                "--suites",
                bad_suite.to_str().unwrap(),
                "--controller",
                "pid",
            ],
            "cap_factr",
        ),
        (
            vec!["suite", "--fmu", fmu, "--controller", "agents"],
            "expected `pid` or `LABEL=A.json",
        ),
        (
            vec!["suite", "--fmu", fmu, "--controller", &policy_spec],
            "version 9",
        ),
        (
            vec![
                "suite",
                "--fmu",
                fmu,
                "--controller",
                "pid",
                "--condition",
                "storm",
            ],
            "no condition \"storm\"",
        ),
        (
            vec![
                "suite",
                "--fmu",
                fmu,
                "--controller",
                "pid",
                "--split",
                "holdout",
            ],
            "no split \"holdout\"",
        ),
        (vec!["suite", "--fmu", fmu], "at least one --controller"),
        (
            vec!["suite", "--fmu", "/nonexistent.fmu", "--controller", "pid"],
            "cannot open",
        ),
        (
            vec![
                "suite",
                "--fmu",
                fmu,
                "--controller",
                "pid",
                "--threads",
                "many",
            ],
            "many",
        ),
        (
            vec![
                "fly",
                "--fmu",
                fmu,
                "--controller",
                "pid",
                "--controller",
                "pid",
            ],
            "two controllers",
        ),
    ];
    for (args, expected) in cases {
        let out = cli(&args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{args:?}: one line: {err}");
        assert!(
            err.starts_with("auv-policy-run: ") && err.contains(expected),
            "{args:?}: {err}"
        );
    }
    std::fs::remove_dir_all(dir).ok();
}

#[test]
fn the_suite_command_writes_rows_statistics_and_csv() {
    let fmu = packaged();
    let dir = std::env::temp_dir().join(format!("runtime-suite-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    // Output folders that do not exist yet are created (make demo writes into target/eval/).
    let (json, csv) = (dir.join("new/eval.json"), dir.join("other/new/rows.csv"));
    let out = cli(&[
        "suite",
        "--fmu",
        fmu.to_str().unwrap(),
        "--condition",
        "test-path-calm",
        "--condition",
        "random-calm",
        "--limit",
        "2",
        "--controller",
        "pid",
        "--controller",
        "pair=policies/cross_track.json+policies/vertical_track.json",
        "--threads",
        "2",
        "--json",
        json.to_str().unwrap(),
        "--csv",
        csv.to_str().unwrap(),
        "--resamples",
        "500",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let doc: Value = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert_eq!(doc["format"], "auv-fmu-eval");
    assert_eq!(doc["baseline"], PID);
    let rows = doc["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 2 * 3);
    for key in [
        "controller",
        "condition",
        "scenario",
        "parameters",
        "step",
        "completed",
        "steps",
        "rms_e",
        "rms_h",
    ] {
        assert!(rows.iter().all(|r| r.get(key).is_some()), "{key}");
    }
    let stats = doc["statistics"].as_array().unwrap();
    assert_eq!(stats.len(), 2 * 2);
    let pair_random = stats
        .iter()
        .find(|g| g["controller"] == "pair" && g["condition"] == "random-calm")
        .unwrap();
    assert_eq!(pair_random["paired"]["baseline"], PID);
    assert_eq!(pair_random["paired"]["n"], 2);
    let m = &pair_random["metrics"]["rms_e"];
    assert!(
        m["ci_low"].as_f64() <= m["mean"].as_f64() && m["mean"].as_f64() <= m["ci_high"].as_f64()
    );
    // The CSV has a header and a line per row; `stats` recomputes the same statistics from the rows.
    assert_eq!(
        std::fs::read_to_string(&csv).unwrap().lines().count(),
        1 + rows.len()
    );
    let again = dir.join("again.json");
    let out = cli(&[
        "stats",
        "--rows",
        json.to_str().unwrap(),
        "--json",
        again.to_str().unwrap(),
        "--resamples",
        "500",
        "--quiet",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let again: Value = serde_json::from_str(&std::fs::read_to_string(&again).unwrap()).unwrap();
    assert_eq!(again["statistics"], doc["statistics"]);
    assert!(Path::new(&json).exists());
    std::fs::remove_dir_all(dir).ok();
}

/// An installed wheel's layout (`BUNDLE/bin/auv-policy-run` beside `configs/`, `fmu/` and `policies/`): run from a
/// folder outside any checkout, the binary finds the bundled suites, FMU and policy files by itself and records
/// them from the package's folder, not the machine's; a lone copy of the binary says what it misses in one line.
#[test]
fn a_bundled_runtime_finds_its_fmu_suites_and_policies_beside_itself() {
    let base = std::env::temp_dir().join(format!("runtime-bundle-{}", std::process::id()));
    let bundle = base.join("site-packages/auv_fmu_gym/_bundled");
    let elsewhere = base.join("elsewhere");
    for d in ["bin", "configs", "fmu", "policies"] {
        std::fs::create_dir_all(bundle.join(d)).unwrap();
    }
    std::fs::create_dir_all(&elsewhere).unwrap();
    let exe = bundle.join("bin/auv-policy-run");
    std::fs::copy(env!("CARGO_BIN_EXE_auv-policy-run"), &exe).unwrap();
    let run = |args: &[&str]| {
        std::process::Command::new(&exe)
            .args(args)
            .current_dir(&elsewhere)
            .env_remove("AUV_FMU")
            .output()
            .unwrap()
    };
    let args = [
        "suite",
        "--condition",
        "random-calm",
        "--limit",
        "1",
        "--controller",
        "pid",
        "--controller",
        "pair=policies/cross_track.json+policies/vertical_track.json",
    ];
    // what it misses, in the order it reads: the suites, the policy files, the FMU
    let out = run(&args);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains("no configs/scenarios.toml here, in a parent folder or bundled"),
        "{err}"
    );
    std::fs::copy(
        root().join("configs/scenarios.toml"),
        bundle.join("configs/scenarios.toml"),
    )
    .unwrap();
    let err = String::from_utf8_lossy(&run(&args).stderr).to_string();
    assert!(err.contains("policies/cross_track.json"), "{err}");
    for p in ["cross_track.json", "vertical_track.json"] {
        std::fs::copy(
            root().join("policies").join(p),
            bundle.join("policies").join(p),
        )
        .unwrap();
    }
    let err = String::from_utf8_lossy(&run(&args).stderr).to_string();
    assert!(err.contains("no FMU: pass --fmu FILE"), "{err}");
    std::fs::copy(packaged(), bundle.join("fmu/auv_fmu.fmu")).unwrap();
    let out = run(&[&args[..], &["--json", "eval.json"]].concat());
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let doc: Value =
        serde_json::from_str(&std::fs::read_to_string(elsewhere.join("eval.json")).unwrap())
            .unwrap();
    assert_eq!(doc["fmu"]["file"], "auv_fmu_gym/_bundled/fmu/auv_fmu.fmu");
    assert_eq!(
        doc["suite"]["file"],
        "auv_fmu_gym/_bundled/configs/scenarios.toml"
    );
    assert_eq!(
        doc["controllers"][1]["files"],
        serde_json::json!([
            "auv_fmu_gym/_bundled/policies/cross_track.json",
            "auv_fmu_gym/_bundled/policies/vertical_track.json"
        ])
    );
    let rows = doc["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 2);
    assert!(rows.iter().all(|r| r["error"].is_null()), "{rows:?}");
    std::fs::remove_dir_all(base).ok();
}

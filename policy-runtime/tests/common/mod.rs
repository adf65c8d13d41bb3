//! What the runtime's integration tests share: the packaged FMU extracted per test, the standard suite, and a
//! hand-set rudder agent whose output is known exactly.

#![allow(dead_code)]

use fmi_import::{Fmu, Library};
use policy_runtime::closed_loop::Worker;
use policy_runtime::controller::Controller;
use policy_runtime::policy::Policy;
use policy_runtime::suite::{expand_all, Scenario, Suite, Suites};
use std::path::PathBuf;

pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// `$AUV_FMU` (relative to the repository root) or `target/fmu/auv_fmu.fmu`.
pub fn packaged() -> PathBuf {
    let fmu = std::env::var_os("AUV_FMU")
        .map(PathBuf::from)
        .map(|p| if p.is_absolute() { p } else { root().join(p) })
        .unwrap_or_else(|| root().join("target/fmu/auv_fmu.fmu"));
    assert!(
        fmu.exists(),
        "{} not found: run `make fmu` first",
        fmu.display()
    );
    fmu
}

pub fn standard() -> Suite {
    suite("standard")
}

/// A suite of the committed configs/scenarios.toml.
pub fn suite(name: &str) -> Suite {
    Suites::load(&root().join("configs/scenarios.toml"))
        .unwrap()
        .get(name)
        .unwrap()
        .clone()
}

/// Runs `f` on the packaged FMU extracted into a folder of this process and thread, removed afterwards.
pub fn with_fmu(f: impl FnOnce(&Fmu, &Library)) {
    let dir = std::env::temp_dir().join(format!(
        "policy-runtime-test-{}-{:?}",
        std::process::id(),
        std::thread::current().id()
    ));
    let _ = std::fs::remove_dir_all(&dir);
    let fmu = Fmu::extract(&packaged(), &dir).unwrap();
    let lib = Library::load(&fmu.library_path).unwrap();
    f(&fmu, &lib);
    drop(lib);
    std::fs::remove_dir_all(dir).ok();
}

/// A one-layer rudder "agent" with a hand-set gain on the normalized cross-track error and course error:
/// enough to steer, and its output is known exactly.
pub fn proportional_rudder(guid: &str, gain_e: f64, gain_chi: f64) -> Policy {
    let mut w = vec![0.0; 16];
    w[12] = gain_e; // obs_ct[13] = e/25
    w[10] = -gain_chi; // obs_ct[11] = chi~/pi; a positive course error needs a negative rudder
    let names: Vec<String> = (1..=16).map(|i| format!("\"obs_ct[{i}]\"")).collect();
    let text = format!(
        r#"{{"format":"auv-fmu-policy","version":1,"agent":"CrossTrack","fmu":{{"guid":"{}"}},
        "observation":{{"variables":[{}],"normalization":null}},
        "layers":[{{"weights":[{:?}],"bias":[0.0],"activation":"identity"}}],
        "action":{{"variables":["delta_r"],"low":[-1.0],"high":[1.0],"scale":[0.5235987755982988]}},
        "autopilots":{{"autopilot.rudder":false}}}}"#,
        guid.replace('"', "\\\""),
        names.join(","),
        w
    );
    Policy::parse(&text).unwrap()
}

/// A controller of one policy.
pub fn agent(label: &str, p: Policy) -> Controller {
    Controller {
        label: label.into(),
        files: vec![],
        policies: vec![p],
        gains: Default::default(),
        avoidance: Default::default(),
        adaptive: None,
        field: None,
        detour: None,
        stamps: vec![],
    }
}

/// The standard suite's calm test path, its step cap lowered to `max_steps` where that is below its own.
pub fn test_path(fmu: &Fmu, lib: &Library, max_steps: usize) -> Scenario {
    let mut w = Worker::new(fmu, lib, "expand").unwrap();
    let mut s = expand_all(
        &standard(),
        &["test-path-calm".to_string()],
        "test",
        Some(1),
        fmu,
        &mut w.inst,
    )
    .unwrap()
    .remove(0);
    s.max_steps = s.max_steps.min(max_steps);
    s
}

/// The first `limit` scenarios of each of `conditions` in `split` of `suite`.
pub fn scenarios_of(
    suite: &Suite,
    fmu: &Fmu,
    lib: &Library,
    conditions: &[&str],
    split: &str,
    limit: usize,
) -> Vec<Scenario> {
    let mut w = Worker::new(fmu, lib, "expand").unwrap();
    let names: Vec<String> = conditions.iter().map(|s| s.to_string()).collect();
    expand_all(suite, &names, split, Some(limit), fmu, &mut w.inst).unwrap()
}

/// The first `limit` scenarios of each of `conditions` in `split` of the committed `colav` suite.
pub fn colav_scenarios(
    fmu: &Fmu,
    lib: &Library,
    conditions: &[&str],
    split: &str,
    limit: usize,
) -> Vec<Scenario> {
    scenarios_of(&suite("colav"), fmu, lib, conditions, split, limit)
}

//! The runtime against the packaged FMU: the PID baseline as the FMU flies it, and agents that steer.

use fmi_import::{Fmu, Library};
use policy_runtime::policy::Policy;
use policy_runtime::{autopilot_switches, run, Current, Scenario};
use std::path::PathBuf;

fn packaged() -> PathBuf {
    let fmu = std::env::var_os("AUV_FMU")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../target/fmu/auv_fmu.fmu")
        });
    assert!(
        fmu.exists(),
        "{} not found: run `make fmu` first",
        fmu.display()
    );
    fmu
}

fn with_fmu(f: impl FnOnce(&Fmu, &Library)) {
    let dir = std::env::temp_dir().join(format!(
        "policy-runtime-test-{}-{:?}",
        std::process::id(),
        std::thread::current().id()
    ));
    let fmu = Fmu::extract(&packaged(), &dir).unwrap();
    let lib = Library::load(&fmu.library_path).unwrap();
    f(&fmu, &lib);
    drop(lib);
    std::fs::remove_dir_all(dir).ok();
}

/// A one-layer rudder "agent" with a hand-set gain on the normalized cross-track error and course error:
/// enough to steer, and its output is known exactly.
fn proportional_rudder(guid: &str, gain_e: f64, gain_chi: f64) -> Policy {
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

#[test]
fn the_pid_baseline_flies_the_test_path() {
    with_fmu(|fmu, lib| {
        let (r, trace) = run(fmu, lib, &mut [], &Scenario::default()).unwrap();
        assert!(r.complete && (1000..1150).contains(&r.steps), "{r:?}");
        assert!(r.rms_e < 0.5 && r.rms_h < 0.5, "{r:?}");
        assert_eq!(trace.len(), r.steps);
        let (r2, _) = run(
            fmu,
            lib,
            &mut [],
            &Scenario {
                current: Current::Test,
                ..Scenario::default()
            },
        )
        .unwrap();
        assert!(
            r2.complete && r2.rms_e > r.rms_e,
            "the test current pushes the vehicle off: {r2:?}"
        );
    });
}

#[test]
fn an_agent_drives_its_fin_and_the_autopilot_lets_go() {
    with_fmu(|fmu, lib| {
        let guid = &fmu.model_description.guid;
        let mut steer = [proportional_rudder(guid, 3.0, 2.0)];
        assert_eq!(
            autopilot_switches(&steer).get("autopilot.rudder"),
            Some(&false)
        );
        let (r, _) = run(fmu, lib, &mut steer, &Scenario::default()).unwrap();
        assert!(
            r.complete,
            "a proportional rudder on e and chi~ follows the path: {r:?}"
        );
        assert!(r.rms_e < 2.0, "{r:?}");
        // A rudder held at zero by a null agent: the autopilot no longer steers, the vehicle leaves the path.
        let mut idle = [proportional_rudder(guid, 0.0, 0.0)];
        let (idle_r, trace) = run(
            fmu,
            lib,
            &mut idle,
            &Scenario {
                max_steps: 600,
                ..Scenario::default()
            },
        )
        .unwrap();
        assert!(trace.iter().all(|s| s.rudder == 0.0));
        assert!(idle_r.max_e > 5.0, "{idle_r:?}");
    });
}

#[test]
fn a_policy_for_another_fmu_is_refused() {
    with_fmu(|fmu, lib| {
        let mut other = [proportional_rudder("{another}", 1.0, 1.0)];
        let err = run(fmu, lib, &mut other, &Scenario::default()).unwrap_err();
        assert!(err.contains("exported for the FMU {another}"), "{err}");
    });
}

//! Control-law files (`auv-fmu-control-law`, docs/CONTROL-LAWS.md) flown by the runtime on the packaged FMU: a
//! pair of laws loads through the controller grammar and flies, the runtime names it a law, and the laws are
//! evaluated as written: a linear law flies bitwise the trajectory of the network that computes the same sums, an
//! algebraically identical text flies the same, a sign-flipped one does not.

mod common;

use common::{agent, packaged, proportional_rudder, root, test_path, with_fmu};
use policy_runtime::closed_loop::{Sample, Transfer, Worker};
use policy_runtime::controller::{Controller, Spec};
use policy_runtime::policy::Policy;
use policy_runtime::runner::fly_all;
use policy_runtime::suite::Scenario;
use serde_json::{json, Value};
use std::path::PathBuf;

/// A control-law document for the agent of the committed policy `policy` (its agent, observation, action and
/// autopilots copied, as the distillation copies them), for the FMU `guid`, with `laws`.
fn law_document(policy: &str, guid: &str, laws: &[&str]) -> String {
    let p: Value =
        serde_json::from_str(&std::fs::read_to_string(root().join(policy)).unwrap()).unwrap();
    let mut fmu = p["fmu"].clone();
    fmu["guid"] = json!(guid);
    json!({
        "format": "auv-fmu-control-law",
        "version": 1,
        "agent": p["agent"],
        "fmu": fmu,
        "observation": {"variables": p["observation"]["variables"]},
        "laws": laws,
        "action": p["action"],
        "autopilots": p["autopilots"],
        "metadata": {"distilled_from": policy},
    })
    .to_string()
}

fn law(policy: &str, guid: &str, text: &str) -> Policy {
    Policy::parse(&law_document(policy, guid, &[text])).unwrap()
}

/// The file of a law document, in a folder of this process.
fn law_file(name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("runtime-law-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

const CT: &str = "policies/cross_track.json";
const VT: &str = "policies/vertical_track.json";
/// Proportional laws on the cross-track error e/25 and the course error chi~/pi, and on the vertical-track
/// error h/25 and the elevation error upsilon~/pi.
const CT_LAW: &str = "3*obs_ct[13] - 2*obs_ct[11]";
const VT_LAW: &str = "clip(-3*obs_vt[14] - 2*obs_vt[12], -1, 1)";

fn trace(w: &mut Worker, c: &mut Controller, s: &Scenario) -> Vec<Sample> {
    let mut t = Vec::new();
    let row = w.fly(c, s, Some(&mut t)).unwrap();
    assert!(row.error.is_none(), "{row:?}");
    t
}

fn bits(t: &[Sample]) -> Vec<[u64; 6]> {
    t.iter()
        .map(|s| [s.x, s.y, s.z, s.e, s.h, s.rudder].map(f64::to_bits))
        .collect()
}

#[test]
fn a_pair_of_laws_flies_and_is_named_a_law() {
    with_fmu(|fmu, lib| {
        let guid = &fmu.model_description.guid;
        let ct = law_file("ct.json", &law_document(CT, guid, &[CT_LAW]));
        let vt = law_file("vt.json", &law_document(VT, guid, &[VT_LAW]));
        let spec = format!("laws={}+{}", ct.display(), vt.display());
        let pair = Spec::parse(&spec).unwrap().load().unwrap();
        assert!(pair.policies.iter().all(Policy::is_law));
        assert_eq!(
            pair.description(),
            "CrossTrack law + VerticalTrack law + PI surge"
        );
        pair.check_fmu(guid).unwrap();
        let s = test_path(fmu, lib, 3000);
        let rows = fly_all(fmu, lib, &[pair], &[s], 1, Transfer::Ordered).unwrap();
        let r = &rows[0];
        assert!(r.error.is_none() && r.steps > 100, "{r:?}");
        assert!(
            r.completed && r.metrics.rms_e < 2.0 && r.metrics.rms_h < 2.0,
            "proportional laws follow the path: {r:?}"
        );
        for f in [ct, vt] {
            std::fs::remove_file(f).ok();
        }
    });
}

#[test]
fn a_residual_law_is_named_so() {
    let guid = "{any}";
    let text = law_document("policies/residual_rudder.json", guid, &["0.1*obs_ct[13]"]);
    let p = Policy::parse(&text).unwrap();
    let c = agent("r", p);
    assert_eq!(
        c.description(),
        "ResidualRudder residual law + PI surge + PID rudder + PID elevator"
    );
}

#[test]
fn laws_are_evaluated_as_written_in_closed_loop() {
    with_fmu(|fmu, lib| {
        let guid = &fmu.model_description.guid;
        let s = test_path(fmu, lib, 800);
        let mut w = Worker::new(fmu, lib, "laws").unwrap();
        let mut fly = |p: Policy| trace(&mut w, &mut agent("x", p), &s);
        // The network 3 e - 2 chi~ (one identity layer: its dot product adds exact zeros to the two products)
        // and the law of the same sum fly bitwise the same trajectory, and so does the same sum written otherwise.
        let network = fly(proportional_rudder(guid, 3.0, 2.0));
        let linear = fly(law(CT, guid, CT_LAW));
        let reordered = fly(law(CT, guid, "-(2 * obs_ct[11]) + (3*obs_ct[13])"));
        assert_eq!(network.len(), linear.len());
        assert_eq!(bits(&network), bits(&linear));
        assert_eq!(bits(&linear), bits(&reordered));
        assert!(linear.iter().any(|t| t.rudder != 0.0), "the law steers");
        // The signs flipped: another flight.
        let flipped = fly(law(CT, guid, "2*obs_ct[11] - 3*obs_ct[13]"));
        assert_ne!(bits(&linear), bits(&flipped));
        // A law that is zero wherever it is evaluated holds the rudder at 0, as the null network does.
        let zero = fly(law(CT, guid, "clip(obs_ct[11]*0, -1, 1)"));
        let idle = fly(proportional_rudder(guid, 0.0, 0.0));
        assert!(zero.iter().all(|t| t.rudder == 0.0));
        let position = |t: &[Sample]| -> Vec<[u64; 3]> {
            t.iter()
                .map(|s| [s.x, s.y, s.z].map(f64::to_bits))
                .collect()
        };
        assert_eq!(position(&zero), position(&idle));
        // Clipped to the action's bounds: a law of 100 is the full rudder.
        let full = fly(law(CT, guid, "100"));
        assert!(
            full.iter().skip(20).all(|t| t.rudder > 0.5),
            "{:?}",
            &full[20]
        );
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
fn the_evaluation_document_records_a_law_as_an_agent_that_is_a_law() {
    let fmu = packaged();
    let guid = {
        let dir = std::env::temp_dir().join(format!("runtime-law-guid-{}", std::process::id()));
        let f = fmi_import::Fmu::extract(&fmu, &dir).unwrap();
        let g = f.model_description.guid.clone();
        std::fs::remove_dir_all(dir).ok();
        g
    };
    let ct = law_file("doc-ct.json", &law_document(CT, &guid, &[CT_LAW]));
    let vt = law_file("doc-vt.json", &law_document(VT, &guid, &[VT_LAW]));
    let json_path = ct.with_file_name("eval.json");
    let spec = format!("laws={}+{}", ct.display(), vt.display());
    let out = cli(&[
        "suite",
        "--fmu",
        fmu.to_str().unwrap(),
        "--condition",
        "random-calm",
        "--limit",
        "1",
        "--controller",
        "pid",
        "--controller",
        &spec,
        "--json",
        json_path.to_str().unwrap(),
        "--resamples",
        "100",
        "--quiet",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let doc: Value = serde_json::from_str(&std::fs::read_to_string(&json_path).unwrap()).unwrap();
    let laws = doc["controllers"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["label"] == "laws")
        .unwrap();
    assert_eq!(
        laws["description"],
        "CrossTrack law + VerticalTrack law + PI surge"
    );
    assert_eq!(laws["agents"], json!(["CrossTrack", "VerticalTrack"]));
    assert_eq!(laws["files"].as_array().unwrap().len(), 2);
    assert_eq!(laws["autopilots"]["autopilot.rudder"], false);
    let rows = doc["rows"].as_array().unwrap();
    assert!(rows
        .iter()
        .any(|r| r["controller"] == "laws" && r["error"].is_null()));
    for f in [ct, vt, json_path] {
        std::fs::remove_file(f).ok();
    }
}

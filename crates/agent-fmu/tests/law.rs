//! A control-law file (`auv-fmu-control-law`, docs/CONTROL-LAWS.md) makes an agent FMU as a policy file does:
//! `agent-describe` writes its model description (the variables and the GUID the library derives from the same
//! file), and the library's policy computes each output from the inputs by its law.

use auv_agent::{describe, guid, load};
use std::path::PathBuf;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The control law `laws` for the agent of the committed policy `policy` (its fields copied, as the
/// distillation copies them).
fn law_document(policy: &str, laws: &[&str]) -> String {
    let text = std::fs::read_to_string(root().join(policy)).unwrap();
    let p: serde_json::Value = serde_json::from_str(&text).unwrap();
    serde_json::json!({
        "format": "auv-fmu-control-law",
        "version": 1,
        "agent": p["agent"],
        "fmu": p["fmu"],
        "observation": {"variables": p["observation"]["variables"], "descriptions": p["observation"]["descriptions"]},
        "laws": laws,
        "action": p["action"],
        "autopilots": p["autopilots"],
        "metadata": {"distilled_from": policy},
    })
    .to_string()
}

const BAD_LAW: &str = "clip(3*obs_ct[13] - 2*obs_ct[11], -1, 1) & 0";

#[test]
fn a_control_law_makes_an_agent_fmu_description() {
    let text = law_document(
        "policies/cross_track.json",
        &["tanh(2.1*obs_ct[11] - 4.0*obs_ct[13]) - 0.3*obs_ct[9]"],
    );
    let d = describe(&text).unwrap();
    let md = model_description::parse(&d.xml).unwrap();
    assert_eq!(md.guid, guid(&text), "the GUID is the file's");
    let names: Vec<&str> = md.variables.iter().map(|v| v.name.as_str()).collect();
    let mut want: Vec<String> = (1..=16).map(|i| format!("obs_ct[{i}]")).collect();
    want.push("delta_r".into());
    assert_eq!(names, want);
    assert!(d.xml.contains("modelName=\"auv_agent_CrossTrack\""));
    assert!(d.xml.contains("The CrossTrack control law of auv-fmu"));
    assert!(d.xml.contains(
        "Command for the vehicle's input delta_r: the law tanh(2.1*obs_ct[11] - 4.0*obs_ct[13]) - 0.3*obs_ct[9] \
         (clipped to [-1, 1]) times 0.5235987755982988 plus 0"
    ));
    assert!(d
        .xml
        .contains("<VehicleParameter name=\"autopilot.rudder\" value=\"false\"/>"));
    assert!(d.notes.contains("format auv-fmu-control-law"));
    assert!(d.notes.contains("(12 nodes)"), "{}", d.notes);
    // The library derives the same table, and acts by the law.
    let (mut policy, table) = load(&text).unwrap();
    assert_eq!(table.guid, md.guid);
    assert!(policy.is_law());
    let mut obs = [0.0; 16];
    (obs[8], obs[10], obs[12]) = (0.5, 0.1, -0.2);
    let (mut action, mut command) = ([0.0], [0.0]);
    policy.action_with(&obs, &Default::default(), &mut action);
    policy.inputs(&action, &mut command);
    let want = (2.1f64 * 0.1 - 4.0 * -0.2).tanh() - 0.3 * 0.5;
    assert_eq!(action[0], want);
    assert_eq!(command[0], want * 0.5235987755982988);
    // Its FMI 3.0 variables too.
    auv_agent::layout3(&text, &table).unwrap();
}

#[test]
fn the_agent_describe_tool_writes_a_law_agents_description_and_refuses_a_bad_law() {
    let dir = std::env::temp_dir().join(format!("agent-describe-law-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let run = |name: &str, text: &str| {
        let file = dir.join(name);
        std::fs::write(&file, text).unwrap();
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_agent-describe"))
            .arg(&file)
            .arg("--out")
            .arg(dir.join("modelDescription.xml"))
            .arg("--notes")
            .arg(dir.join("notes.html"))
            .output()
            .unwrap();
        (
            out.status.success(),
            String::from_utf8_lossy(&out.stderr).into_owned(),
        )
    };
    let vt = law_document(
        "policies/vertical_track.json",
        &["clip(-3*obs_vt[14] - 2*obs_vt[12], -1, 1)"],
    );
    let (ok, err) = run("vt.json", &vt);
    assert!(ok, "{err}");
    let xml = std::fs::read_to_string(dir.join("modelDescription.xml")).unwrap();
    assert_eq!(model_description::parse(&xml).unwrap().guid, guid(&vt));
    assert!(xml.contains("The VerticalTrack control law"));
    let bad = law_document("policies/cross_track.json", &[BAD_LAW]);
    let (ok, err) = run("bad.json", &bad);
    assert!(!ok);
    assert!(
        err.contains("laws[1] (delta_r), column 42: unexpected \"&\" after the expression"),
        "{err}"
    );
    std::fs::remove_dir_all(dir).ok();
}

//! The runtime on the FMI 3.0 FMU (`make fmu3`: target/fmu3/auv_fmu.fmu, or `$AUV_FMU3`): the same flights give
//! the same rows as on the 2.0 FMU, bitwise (the rows' JSON text, in which every float is written exactly, the
//! same): the standard suite's validation split on the PID autopilots and the cross-track + vertical-track pair,
//! and colav scenarios with the avoidance rule and the colav agent (whose observation is the 3.0 array
//! `obs_colav`, read whole and picked element by element).

mod common;

use common::{packaged, root};
use serde_json::Value;
use std::path::PathBuf;
use std::process::Command;

fn packaged3() -> PathBuf {
    let fmu = std::env::var_os("AUV_FMU3")
        .map(PathBuf::from)
        .map(|p| if p.is_absolute() { p } else { root().join(p) })
        .unwrap_or_else(|| root().join("target/fmu3/auv_fmu.fmu"));
    assert!(
        fmu.exists(),
        "{} not found: run `make fmu3` first",
        fmu.display()
    );
    fmu
}

/// `auv-policy-run suite --fmu FMU ARGS --json OUT`: the evaluation document.
fn suite(fmu: &std::path::Path, args: &[&str], tag: &str) -> Value {
    let out = std::env::temp_dir().join(format!("fmi3-{tag}-{}.json", std::process::id()));
    let run = Command::new(env!("CARGO_BIN_EXE_auv-policy-run"))
        .current_dir(root())
        .arg("suite")
        .arg("--fmu")
        .arg(fmu)
        .args(args)
        .arg("--quiet")
        .arg("--json")
        .arg(&out)
        .output()
        .unwrap();
    assert!(
        run.status.success(),
        "{tag}: {}",
        String::from_utf8_lossy(&run.stderr)
    );
    let doc: Value = serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    std::fs::remove_file(out).ok();
    doc
}

/// Both FMUs fly `args`; their rows and statistics are the same text. Returns the number of rows.
fn same_rows(args: &[&str], tag: &str) -> usize {
    let two = suite(&packaged(), args, &format!("{tag}-2"));
    let three = suite(&packaged3(), args, &format!("{tag}-3"));
    assert_eq!(two["fmu"]["guid"], three["fmu"]["guid"]);
    let rows = |d: &Value| d["rows"].as_array().unwrap().clone();
    let (a, b) = (rows(&two), rows(&three));
    assert_eq!(a.len(), b.len(), "{tag}");
    for (k, (x, y)) in a.iter().zip(&b).enumerate() {
        assert_eq!(
            serde_json::to_string(x).unwrap(),
            serde_json::to_string(y).unwrap(),
            "{tag}: row {k} differs"
        );
    }
    assert_eq!(
        serde_json::to_string(&two["statistics"]).unwrap(),
        serde_json::to_string(&three["statistics"]).unwrap(),
        "{tag}: statistics"
    );
    let errors = a.iter().filter(|r| !r["error"].is_null()).count();
    println!(
        "{tag}: {} rows bitwise equal on the FMI 2.0 and 3.0 FMUs ({errors} with an error)",
        a.len()
    );
    a.len()
}

#[test]
fn the_standard_validation_split_flies_to_the_same_rows_on_the_3_0_fmu() {
    let n = same_rows(
        &[
            "--suite",
            "standard",
            "--split",
            "validation",
            "--controller",
            "pid",
            "--controller",
            "pair=policies/cross_track.json+policies/vertical_track.json",
        ],
        "standard",
    );
    assert!(n >= 100, "{n} rows");
}

#[test]
fn colav_scenarios_with_the_avoidance_rule_and_the_colav_agent_fly_to_the_same_rows_on_the_3_0_fmu()
{
    let n = same_rows(
        &[
            "--suite",
            "colav",
            "--split",
            "validation",
            "--limit",
            "2",
            "--controller",
            "pid",
            "--controller",
            "classical=policies/colav_classical.json",
            "--controller",
            "agent=policies/colav.json",
        ],
        "colav",
    );
    assert!(n >= 20, "{n} rows");
}

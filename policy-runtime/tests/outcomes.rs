//! What the binary answers besides rows (issue 41): parameter files of another FMU refused, each avoidance
//! parameter's own rule, `--threads 0` refused, a controller that fails on every flight (exit code 1, shown in the
//! tables), outputs written all or none, and no extraction folder left by a signal or by a crashed run.

mod common;

use common::{packaged, root, with_fmu};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn cli(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_auv-policy-run"))
        .args(args)
        .current_dir(root())
        .output()
        .unwrap()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// A fresh folder for one test.
fn folder(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("runtime-outcomes-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn guid() -> String {
    let mut guid = String::new();
    with_fmu(|fmu, _| guid = fmu.model_description.guid.clone());
    guid
}

/// A one-line refusal with exit code 2 that contains `expected`.
fn refused(args: &[&str], expected: &str) {
    let o = cli(args);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
    assert!(
        err.starts_with("auv-policy-run: ") && err.lines().count() == 1,
        "{err}"
    );
    assert!(err.contains(expected), "{args:?}: {err}");
}

#[test]
fn parameter_files_of_another_fmu_are_refused_as_agents_are() {
    let dir = folder("stamps");
    let fmu = packaged();
    let fmu = fmu.to_str().unwrap();
    let other = "{00000000-0000-0000-0000-000000000000}";
    for (file, suite, what) in [
        ("policies/colav_classical.json", "colav", "avoidance"),
        ("policies/pid_tuned.json", "standard", "gains"),
    ] {
        let text = std::fs::read_to_string(root().join(file)).unwrap();
        assert!(text.contains(&guid()), "{file} is stamped for this FMU");
        let moved = dir.join(Path::new(file).file_name().unwrap());
        std::fs::write(&moved, text.replace(&guid(), other)).unwrap();
        let spec = format!("x={}", moved.display());
        refused(
            &[
                "suite",
                "--fmu",
                fmu,
                "--suite",
                suite,
                "--controller",
                &spec,
                "--limit",
                "1",
            ],
            &format!(
                "controller \"x\": its {what} file {} was made for the FMU {other}, not {}",
                moved.display(),
                guid()
            ),
        );
    }
    std::fs::remove_dir_all(dir).ok();
}

#[test]
fn each_avoidance_parameter_is_refused_with_its_own_rule() {
    let dir = folder("rules");
    let fmu = packaged();
    let fmu = fmu.to_str().unwrap();
    for (name, value, rule) in [
        (
            "avoidance.distance",
            "-3",
            "the blocking distance is a finite number >= 0 (m)",
        ),
        (
            "avoidance.margin",
            "-0.5",
            "the blocking margin is a finite number >= 0 (rad)",
        ),
        (
            "avoidance.gain",
            "1.5",
            "the gain is a finite number from 0 to 1",
        ),
    ] {
        let mut parameters = serde_json::json!({
            "avoidance.distance": 10.0, "avoidance.margin": 0.5, "avoidance.gain": 0.5
        });
        parameters[name] = serde_json::from_str(value).unwrap();
        let file = dir.join("rule.json");
        let doc = serde_json::json!({"format": "auv-fmu-avoidance", "version": 1, "parameters": parameters});
        std::fs::write(&file, doc.to_string()).unwrap();
        let spec = format!("x={}", file.display());
        refused(
            &[
                "suite",
                "--fmu",
                fmu,
                "--suite",
                "colav",
                "--controller",
                &spec,
            ],
            &format!("{name} = {value}: {rule}"),
        );
    }
    std::fs::remove_dir_all(dir).ok();
}

#[test]
fn no_thread_is_refused() {
    refused(
        &["suite", "--controller", "pid", "--threads", "0"],
        "'--threads <THREADS>': give at least 1",
    );
}

/// An agent whose output is NaN (inf - inf from its weights): the FMU refuses every command it writes.
fn nan_agent(dir: &Path) -> PathBuf {
    let names: Vec<String> = (1..=16).map(|i| format!("obs_ct[{i}]")).collect();
    let doc = serde_json::json!({
        "format": "auv-fmu-policy", "version": 1, "agent": "CrossTrack", "fmu": {"guid": guid()},
        "observation": {"variables": names, "normalization": null},
        "layers": [
            {"weights": [vec![0.0; 16], vec![0.0; 16]], "bias": [1e308, 1e308], "activation": "identity"},
            {"weights": [[1e308, -1e308]], "bias": [0.0], "activation": "identity"}
        ],
        "action": {"variables": ["delta_r"], "low": [-1.0], "high": [1.0], "scale": [0.5]},
        "autopilots": {"autopilot.rudder": false}
    });
    let path = dir.join("nan.json");
    std::fs::write(&path, doc.to_string()).unwrap();
    path
}

#[test]
fn a_controller_that_fails_on_every_flight_ends_the_run_with_code_1_and_shows_in_the_tables() {
    let dir = folder("failed");
    let fmu = packaged();
    let spec = format!("nan={}", nan_agent(&dir).display());
    let json = dir.join("eval.json");
    let o = cli(&[
        "suite",
        "--fmu",
        fmu.to_str().unwrap(),
        "--suite",
        "colav",
        "--split",
        "validation",
        "--condition",
        "advanced",
        "--limit",
        "2",
        "--controller",
        "pid",
        "--controller",
        &spec,
        "--json",
        json.to_str().unwrap(),
    ]);
    let (out, err) = (String::from_utf8_lossy(&o.stdout), stderr(&o));
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(
        err.starts_with("auv-policy-run: controller \"nan\" failed on all 2 flights; the first: ")
            && err.contains("delta_r = NaN refused"),
        "{err}"
    );
    // both tables: the main one and the colav one, each with the failed controller at 0% and its 2 errors
    let lines: Vec<&str> = out
        .lines()
        .filter(|l| l.starts_with("nan ") && l.split_whitespace().nth(1) == Some("advanced"))
        .collect();
    assert_eq!(lines.len(), 2, "{out}");
    for l in lines {
        let cells: Vec<&str> = l.split_whitespace().collect();
        assert_eq!(&cells[..5], ["nan", "advanced", "2", "2", "0%"], "{l}");
    }
    let doc: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    let rows = doc["rows"].as_array().unwrap();
    assert_eq!(
        rows.len(),
        4,
        "the rows are written, their errors with them"
    );
    assert_eq!(rows.iter().filter(|r| r["error"].is_string()).count(), 2);
    std::fs::remove_dir_all(dir).ok();
}

#[test]
fn outputs_are_checked_before_flying_and_written_all_or_none() {
    let dir = folder("outputs");
    let file = dir.join("a-file");
    std::fs::write(&file, "").unwrap();
    let json = dir.join("x.json");
    let args = |csv: &Path| {
        vec![
            "suite".to_owned(),
            "--controller".into(),
            "pid".into(),
            "--condition".into(),
            "random-calm".into(),
            "--limit".into(),
            "1".into(),
            "--json".into(),
            json.display().to_string(),
            "--csv".into(),
            csv.display().to_string(),
        ]
    };
    for (csv, why) in [
        (file.join("x.csv"), "is not a folder"),
        (file.join("deeper/x.csv"), "cannot create"),
        (dir.clone(), "a folder, not a file"),
        (json.clone(), "--json and --csv name the same file"),
    ] {
        let a = args(&csv);
        let a: Vec<&str> = a.iter().map(String::as_str).collect();
        refused(&a, why);
        assert!(
            !json.exists(),
            "{}: a JSON left as if the run had succeeded",
            csv.display()
        );
    }
    assert_eq!(
        std::fs::read_dir(&dir).unwrap().count(),
        1,
        "nothing else written"
    );
    // a rename that fails at the end takes the files already renamed with it
    let blocked = dir.join("blocked");
    std::fs::create_dir_all(blocked.join("inside")).unwrap();
    let err = policy_runtime::report::write_all(&[(&json, "{}"), (&blocked, "a,b\n")]).unwrap_err();
    assert!(err.contains("blocked"), "{err}");
    assert!(
        !json.exists()
            && !dir.join("blocked.partial").exists()
            && !dir.join("x.json.partial").exists()
    );
    std::fs::remove_dir_all(dir).ok();
}

fn extraction(pid: u32) -> PathBuf {
    std::env::temp_dir().join(format!("auv-policy-run-{pid}"))
}

#[test]
fn a_terminating_signal_removes_the_extraction_folder() {
    let mut child = Command::new(env!("CARGO_BIN_EXE_auv-policy-run"))
        .args(["suite", "--controller", "pid", "--quiet"])
        .current_dir(root())
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let dir = extraction(child.id());
    let waited = std::time::Instant::now();
    while !dir.join("modelDescription.xml").exists() {
        assert!(
            waited.elapsed().as_secs() < 60,
            "no extraction in {}",
            dir.display()
        );
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    std::thread::sleep(std::time::Duration::from_millis(200));
    // SAFETY: a signal to the child this test started.
    assert_eq!(
        unsafe { libc::kill(child.id() as libc::pid_t, libc::SIGTERM) },
        0
    );
    let status = child.wait().unwrap();
    assert_eq!(status.code(), Some(128 + libc::SIGTERM), "{status:?}");
    assert!(!dir.exists(), "{} left behind", dir.display());
}

#[test]
fn a_crashed_runs_folder_is_removed_at_the_next_start() {
    // a process that no longer exists: one that this test started and waited for
    let mut gone = Command::new("true").spawn().unwrap();
    gone.wait().unwrap();
    let stale = extraction(gone.id());
    std::fs::create_dir_all(stale.join("binaries")).unwrap();
    std::fs::write(stale.join("modelDescription.xml"), "").unwrap();
    let o = cli(&[
        "suite",
        "--controller",
        "pid",
        "--condition",
        "random-calm",
        "--limit",
        "1",
        "--quiet",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(!stale.exists(), "{} left behind", stale.display());
}

//! The evaluation document (`"format": "auv-fmu-eval"`), its CSV form and its console table.
//!
//! Schema, version 3 (docs/EVALUATION.md describes every field):
//! `{format, version, suite: {name, file, version, description}, split, fmu: {file, guid}, controllers:
//! [{label, files, agents, description, autopilots}], baseline, bootstrap: {resamples, seed, confidence}, rows:
//! [Row], statistics: [Group]}`.

use crate::closed_loop::{Row, Transfer};
use crate::controller::{Controller, PID};
use crate::locate::recorded;
use crate::metrics::Metrics;
use crate::stats::{statistics, Bootstrap, Group};
use crate::suite::Suites;
use serde::Serialize;
use serde_json::{json, Value};
use std::path::Path;

pub const FORMAT: &str = "auv-fmu-eval";
/// 2: the start transient apart from the rest (`settle_time`, `*_transient`, `*_steady` in the rows; `n` in
/// every summary, `settled` per group); 3: suites file version 2, whose drawn vehicle, sensor and actuator values
/// are in each row's `parameters`, with `factors` (each perturbed coefficient's factor on the nominal vehicle).
/// Version 1 and 2 documents still read (a version 1 document's split is unknown: null).
pub const VERSION: u32 = 3;

#[derive(Serialize)]
pub struct ControllerInfo {
    pub label: String,
    pub files: Vec<String>,
    pub agents: Vec<String>,
    pub description: String,
    pub autopilots: std::collections::BTreeMap<String, bool>,
    /// The avoidance rule's parameters when the controller flies it (absent otherwise).
    #[serde(skip_serializing_if = "std::collections::BTreeMap::is_empty")]
    pub avoidance: std::collections::BTreeMap<String, f64>,
    /// The potential field's parameters when the controller flies one (absent otherwise).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub field: Option<std::collections::BTreeMap<String, f64>>,
    /// The detour rule's parameters when the controller flies it (absent otherwise).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub detour: Option<std::collections::BTreeMap<String, f64>>,
}

impl From<&Controller> for ControllerInfo {
    fn from(c: &Controller) -> Self {
        ControllerInfo {
            label: c.label.clone(),
            files: c.files.iter().map(|f| recorded(f)).collect(),
            agents: c.policies.iter().map(|p| p.agent.clone()).collect(),
            description: c.description(),
            autopilots: c.autopilots(),
            avoidance: c.avoidance.clone(),
            field: c.field.clone(),
            detour: c.detour.clone(),
        }
    }
}

/// Refuses, before anything flies, an output that could not be written: `outputs` are (option, path); each path's
/// folder is created when missing (`make eval` writes into target/eval/), the path must not be a folder, a file
/// must be creatable beside it, and no two options may name one file.
pub fn check_outputs(outputs: &[(&str, &Path)]) -> Result<(), String> {
    for (i, (flag, path)) in outputs.iter().enumerate() {
        let shown = path.display();
        if let Some((other, _)) = outputs[..i].iter().find(|(_, p)| p == path) {
            return Err(format!("{other} and {flag} name the same file {shown}"));
        }
        let folder = path
            .parent()
            .filter(|p| !p.as_os_str().is_empty())
            .unwrap_or(Path::new("."));
        if folder.exists() && !folder.is_dir() {
            return Err(format!(
                "{flag} {shown}: {} is not a folder",
                folder.display()
            ));
        }
        std::fs::create_dir_all(folder)
            .map_err(|e| format!("{flag} {shown}: cannot create {}: {e}", folder.display()))?;
        if path.is_dir() {
            return Err(format!("{flag} {shown}: a folder, not a file"));
        }
        let probe = partial(path);
        std::fs::write(&probe, "")
            .and_then(|()| std::fs::remove_file(&probe))
            .map_err(|e| format!("{flag} {shown}: cannot write there: {e}"))?;
    }
    Ok(())
}

/// The temporary file beside `path` that [`write_all`] writes first.
fn partial(path: &Path) -> std::path::PathBuf {
    let mut tmp = path.as_os_str().to_owned();
    tmp.push(".partial");
    tmp.into()
}

/// Writes every (path, text) or none: each to a temporary file beside it, then all renamed into place; when a write
/// or a rename fails, the temporary files and the files already renamed are removed (a file that was there before
/// is then gone, never left looking like this run's).
pub fn write_all(files: &[(&Path, &str)]) -> Result<(), String> {
    let remove = |paths: &[std::path::PathBuf]| {
        for p in paths {
            let _ = std::fs::remove_file(p);
        }
    };
    let temporaries: Vec<std::path::PathBuf> = files.iter().map(|(p, _)| partial(p)).collect();
    for (i, ((_, text), tmp)) in files.iter().zip(&temporaries).enumerate() {
        if let Err(e) = std::fs::write(tmp, text) {
            remove(&temporaries[..=i]);
            return Err(format!("cannot write {}: {e}", tmp.display()));
        }
    }
    for (i, ((path, _), tmp)) in files.iter().zip(&temporaries).enumerate() {
        if let Err(e) = std::fs::rename(tmp, path) {
            remove(&temporaries[i..]);
            let written: Vec<std::path::PathBuf> =
                files[..i].iter().map(|(p, _)| p.to_path_buf()).collect();
            remove(&written);
            return Err(format!("cannot write {}: {e}", path.display()));
        }
    }
    Ok(())
}

/// Writes `text` through a temporary file beside `path`, so that the file is complete or absent.
pub fn write_atomically(path: &Path, text: &str) -> Result<(), String> {
    write_all(&[(path, text)])
}

/// Per controller that had failed flights, in the order flown: (label, failed, flown, the first failure's error).
pub fn failures(rows: &[Row]) -> Vec<(String, usize, usize, String)> {
    let mut out: Vec<(String, usize, usize, String)> = Vec::new();
    for r in rows {
        let i = match out.iter().position(|f| f.0 == r.controller) {
            Some(i) => i,
            None => {
                out.push((r.controller.clone(), 0, 0, String::new()));
                out.len() - 1
            }
        };
        let f = &mut out[i];
        f.2 += 1;
        if let Some(e) = &r.error {
            if f.1 == 0 {
                f.3 = e.clone();
            }
            f.1 += 1;
        }
    }
    out.retain(|f| f.1 > 0);
    out
}

pub fn document(head: Value, rows: &[Row], statistics: &[Group]) -> Value {
    let mut doc = json!({"format": FORMAT, "version": VERSION});
    let obj = doc.as_object_mut().expect("an object");
    if let Value::Object(h) = head {
        obj.extend(h);
    }
    obj.insert(
        "rows".into(),
        serde_json::to_value(rows).expect("rows serialize"),
    );
    obj.insert(
        "statistics".into(),
        serde_json::to_value(statistics).expect("statistics serialize"),
    );
    doc
}

fn csv_field(text: &str) -> String {
    if text.contains([',', '"', '\n']) {
        format!("\"{}\"", text.replace('"', "\"\""))
    } else {
        text.to_owned()
    }
}

/// One line per row; the parameters as one JSON field.
pub fn csv(rows: &[Row]) -> String {
    let metric_names: Vec<String> = serde_json::to_value(Metrics::default())
        .ok()
        .and_then(|v| v.as_object().map(|o| o.keys().cloned().collect()))
        .unwrap_or_default();
    let mut out = String::from(
        "controller,condition,split,index,scenario,seed,current_seed,step,max_steps,path_length,completed,steps,error",
    );
    for m in &metric_names {
        out.push(',');
        out.push_str(m);
    }
    let colav = rows.iter().any(|r| r.colav.is_some());
    if colav {
        out.push_str(",success,collided,collisions,clearance_min,time_to_finish,obstacles_in_use");
    }
    out.push_str(",parameters\n");
    for r in rows {
        let s = &r.scenario;
        let metrics = serde_json::to_value(r.metrics).unwrap_or_default();
        let cells = [
            csv_field(&r.controller),
            csv_field(&s.condition),
            s.split.clone(),
            s.index.to_string(),
            csv_field(&s.scenario),
            s.seed.to_string(),
            s.current_seed.to_string(),
            s.step.to_string(),
            s.max_steps.to_string(),
            s.path_length.to_string(),
            r.completed.to_string(),
            r.steps.to_string(),
            csv_field(r.error.as_deref().unwrap_or("")),
        ];
        out.push_str(&cells.join(","));
        for m in &metric_names {
            out.push(',');
            match metrics.get(m).and_then(Value::as_f64) {
                Some(x) => out.push_str(&x.to_string()),
                None => out.push_str("nan"),
            }
        }
        if colav {
            match &r.colav {
                Some(c) => out.push_str(&format!(
                    ",{},{},{},{},{}",
                    c.success, c.collided, c.collisions, c.clearance_min, c.time_to_finish
                )),
                None => out.push_str(",,,,,"),
            }
            out.push(',');
            out.push_str(&csv_field(s.obstacles_in_use.as_deref().unwrap_or("")));
        }
        out.push(',');
        out.push_str(&csv_field(
            &serde_json::to_string(&s.parameters).unwrap_or_default(),
        ));
        out.push('\n');
    }
    out
}

/// The console table: per controller and condition, success, RMS e and h with their intervals, and the paired
/// differences against the baseline.
pub fn table(groups: &[Group]) -> String {
    let mut out = format!(
        "{:<16} {:<27} {:>5} {:>6} {:>7} {:>22} {:>22} {:>24} {:>24} {:>6} {:>6}\n",
        "controller",
        "condition",
        "n",
        "errors",
        "done",
        "RMS e m [95% CI]",
        "RMS h m [95% CI]",
        "d RMS e vs base [CI]",
        "d RMS h vs base [CI]",
        "win e",
        "win h"
    );
    let interval = |m: f64, lo: f64, hi: f64| format!("{m:.3} [{lo:.3}, {hi:.3}]");
    for g in groups {
        let (e, h) = (&g.metrics["rms_e"], &g.metrics["rms_h"]);
        let (pe, ph, we, wh) = match &g.paired {
            Some(p) => {
                let (a, b) = (&p.metrics["rms_e"], &p.metrics["rms_h"]);
                let pct =
                    |w: Option<f64>| w.map(|w| format!("{:.0}%", 100.0 * w)).unwrap_or_default();
                (
                    format!("{:+.3} [{:+.3}, {:+.3}]", a.mean_diff, a.ci_low, a.ci_high),
                    format!("{:+.3} [{:+.3}, {:+.3}]", b.mean_diff, b.ci_low, b.ci_high),
                    pct(a.win_rate),
                    pct(b.win_rate),
                )
            }
            None => Default::default(),
        };
        out.push_str(&format!(
            "{:<16} {:<27} {:>5} {:>6} {:>6.0}% {:>22} {:>22} {:>24} {:>24} {:>6} {:>6}\n",
            g.controller,
            g.condition,
            g.scenarios,
            g.errors,
            100.0 * g.success_rate,
            interval(e.mean, e.ci_low, e.ci_high),
            interval(h.mean, h.ci_low, h.ci_high),
            pe,
            ph,
            we,
            wh
        ));
    }
    out
}

/// The console table of the groups flown among obstacles (none: empty): success (the path complete within the
/// cap, no collision) and collisions as rates with their intervals, the least clearance (mean and worst), the time
/// to finish over the runs that finished, and the paired difference in success against the baseline. Every
/// controller flown in such a condition has its line: one whose every flight there failed shows 0% success, its
/// errors and nothing else.
pub fn colav_table(groups: &[Group]) -> String {
    let flown: Vec<&Group> = groups
        .iter()
        .filter(|g| g.metrics.contains_key("success"))
        .collect();
    if flown.is_empty() {
        return String::new();
    }
    let mut out = format!(
        "{:<16} {:<27} {:>5} {:>6} {:>20} {:>20} {:>17} {:>14} {:>22}\n",
        "controller",
        "condition",
        "n",
        "errors",
        "success [95% CI]",
        "collided [95% CI]",
        "clearance m, min",
        "finish s",
        "d success vs base [CI]"
    );
    let pct = |m: f64, lo: f64, hi: f64| {
        format!("{:.0}% [{:.0}, {:.0}]", 100.0 * m, 100.0 * lo, 100.0 * hi)
    };
    for g in flown {
        let Some(s) = g.metrics.get("success").filter(|s| s.n > 0) else {
            out.push_str(&format!(
                "{:<16} {:<27} {:>5} {:>6} {:>20} {:>20} {:>17} {:>14} {:>22}\n",
                g.controller, g.condition, g.scenarios, g.errors, "0%", "-", "-", "-", ""
            ));
            continue;
        };
        let m = |k: &str| &g.metrics[k];
        let (c, cl, f) = (m("collided"), m("clearance_min"), m("time_to_finish"));
        let paired = g
            .paired
            .as_ref()
            .and_then(|p| p.metrics.get("success"))
            .map(|d| {
                format!(
                    "{:+.0}% [{:+.0}, {:+.0}]",
                    100.0 * d.mean_diff,
                    100.0 * d.ci_low,
                    100.0 * d.ci_high
                )
            })
            .unwrap_or_default();
        out.push_str(&format!(
            "{:<16} {:<27} {:>5} {:>6} {:>20} {:>20} {:>17} {:>14} {:>22}\n",
            g.controller,
            g.condition,
            g.scenarios,
            g.errors,
            pct(s.mean, s.ci_low, s.ci_high),
            pct(c.mean, c.ci_low, c.ci_high),
            format!("{:.2}, {:.2}", cl.mean, cl.worst),
            if f.n > 0 {
                format!("{:.1}", f.mean)
            } else {
                "-".into()
            },
            paired
        ));
    }
    out
}

/// The controllers as the document lists them.
pub fn controllers(list: &[Controller]) -> Value {
    json!(list.iter().map(ControllerInfo::from).collect::<Vec<_>>())
}

/// The document's head: the suite, the split, the FMU, and the transfer when it is not the default.
pub fn head(
    suites: &Suites,
    name: &str,
    split: &str,
    fmu: &Path,
    guid: &str,
    transfer: Transfer,
) -> Value {
    let s = &suites.suites[name];
    let mut head = json!({
        "suite": {"name": name, "file": recorded(&suites.file), "version": suites.version,
                  "description": s.description},
        "split": split,
        "fmu": {"file": recorded(fmu), "guid": guid},
    });
    // Only a run in the non-default mode says so: the default documents stay as they were.
    if transfer != Transfer::Ordered {
        head["transfer"] = json!(transfer.as_str());
    }
    head
}

/// The document of `rows` under `head`, with their statistics against `baseline` (default: the PID when it flew),
/// and the statistics' groups for the console table.
pub fn with_statistics(
    mut head: Value,
    rows: &[Row],
    baseline: Option<String>,
    b: Bootstrap,
) -> (Value, Vec<Group>) {
    let baseline = baseline.or_else(|| {
        rows.iter()
            .any(|r| r.controller == PID)
            .then(|| PID.to_owned())
    });
    let groups = statistics(rows, baseline.as_deref(), &b);
    if let Value::Object(h) = &mut head {
        h.insert("baseline".into(), json!(baseline));
        h.insert(
            "bootstrap".into(),
            serde_json::to_value(b).unwrap_or_default(),
        );
    }
    (document(head, rows, &groups), groups)
}

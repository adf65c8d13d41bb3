//! `auv-policy-run`: flies the test path with exported agents (or the PID baseline) in closed loop with the
//! FMU and prints the tracking errors. Errors: a one-line reason and exit code 2.
//!
//!     auv-policy-run --fmu target/fmu/auv_fmu.fmu --policy policies/cross_track.json \
//!         --policy policies/vertical_track.json [--current calm|test|both] [--baseline] [--csv FILE]

use policy_runtime::{run, Current, Report, Scenario};
use std::path::PathBuf;
use std::process::ExitCode;

const USAGE: &str =
    "usage: auv-policy-run --fmu FILE.fmu [--policy FILE.json]... [--current calm|test|both] \
                     [--baseline] [--max-steps N] [--csv FILE] [--json FILE]";

struct Args {
    fmu: PathBuf,
    policies: Vec<PathBuf>,
    currents: Vec<Current>,
    baseline: bool,
    max_steps: usize,
    csv: Option<PathBuf>,
    json: Option<PathBuf>,
}

fn parse_args() -> Result<Args, String> {
    let mut args = Args {
        fmu: PathBuf::new(),
        policies: Vec::new(),
        currents: vec![Current::Calm, Current::Test],
        baseline: false,
        max_steps: 3000,
        csv: None,
        json: None,
    };
    let mut fmu = None;
    let mut it = std::env::args().skip(1);
    while let Some(flag) = it.next() {
        let mut value = || {
            it.next()
                .ok_or_else(|| format!("{flag} needs a value; {USAGE}"))
        };
        match flag.as_str() {
            "--fmu" => fmu = Some(PathBuf::from(value()?)),
            "--policy" => args.policies.push(PathBuf::from(value()?)),
            "--current" => {
                args.currents = match value()?.as_str() {
                    "calm" => vec![Current::Calm],
                    "test" => vec![Current::Test],
                    "both" => vec![Current::Calm, Current::Test],
                    other => {
                        return Err(format!("--current {other:?}: expected calm, test or both"))
                    }
                }
            }
            "--baseline" => args.baseline = true,
            "--max-steps" => {
                let v = value()?;
                args.max_steps = v
                    .parse()
                    .map_err(|_| format!("--max-steps {v:?} is not a count"))?;
            }
            "--csv" => args.csv = Some(PathBuf::from(value()?)),
            "--json" => args.json = Some(PathBuf::from(value()?)),
            "-h" | "--help" => return Err(USAGE.into()),
            other => return Err(format!("unknown argument {other:?}; {USAGE}")),
        }
    }
    args.fmu = fmu.ok_or_else(|| format!("--fmu is missing; {USAGE}"))?;
    if args.policies.is_empty() {
        args.baseline = true;
    }
    Ok(args)
}

/// Writes `text` to `path` through a temporary file, so the file is complete or absent.
fn write_atomically(path: &PathBuf, text: &str) -> Result<(), String> {
    let tmp = path.with_extension("partial");
    std::fs::write(&tmp, text).map_err(|e| format!("cannot write {}: {e}", tmp.display()))?;
    std::fs::rename(&tmp, path).map_err(|e| format!("cannot write {}: {e}", path.display()))
}

fn json_row(controller: &str, current: Current, r: &Report) -> String {
    format!(
        "{{\"controller\":{controller:?},\"condition\":{:?},\"steps\":{},\"complete\":{},\"rms_e\":{},\"max_e\":{},\"iae_e\":{},\"rms_h\":{},\"max_h\":{},\"iae_h\":{},\"rms_surge_error\":{},\"fin_rms\":{}}}",
        current.name(),
        r.steps,
        r.complete,
        r.rms_e,
        r.max_e,
        r.iae_e,
        r.rms_h,
        r.max_h,
        r.iae_h,
        r.rms_surge_error,
        r.fin_rms
    )
}

fn main_result() -> Result<(), String> {
    let args = parse_args()?;
    let dir = std::env::temp_dir().join(format!("auv-policy-run-{}", std::process::id()));
    let fmu = fmi_import::Fmu::extract(&args.fmu, &dir)?;
    let outcome = (|| {
        let lib = fmi_import::Library::load(&fmu.library_path)?;
        let mut policies = args
            .policies
            .iter()
            .map(|p| policy_runtime::policy::Policy::load(p))
            .collect::<Result<Vec<_>, _>>()?;
        let mut parts: Vec<String> = policies
            .iter()
            .map(|p| format!("{} agent", p.agent))
            .collect();
        for (switch, on) in policy_runtime::autopilot_switches(&policies) {
            if on {
                parts.push(match switch.as_str() {
                    "autopilot.surge" => "PI surge".into(),
                    "autopilot.rudder" => "PID rudder".into(),
                    _ => "PID elevator".into(),
                });
            }
        }
        let name = parts.join(" + ");
        let mut controllers: Vec<(String, bool)> = Vec::new();
        if args.baseline {
            controllers.push(("PID autopilots".into(), false));
        }
        if !policies.is_empty() {
            controllers.push((name, true));
        }
        println!(
            "Test path, 0.1 s steps, closed loop through the FMU's C API ({}):",
            args.fmu.display()
        );
        println!(
            "{:<50} {:<13} {:>6} {:>8} {:>8} {:>8} {:>8} {:>5}",
            "controller", "condition", "steps", "RMS e m", "max e m", "RMS h m", "max h m", "end"
        );
        let mut rows = Vec::new();
        let mut csv = String::from("controller,condition,time,x,y,z,e,h,rudder,elevator\n");
        for (controller, with_agents) in &controllers {
            for current in &args.currents {
                let scenario = Scenario {
                    current: *current,
                    max_steps: args.max_steps,
                    ..Scenario::default()
                };
                let agents: &mut [policy_runtime::policy::Policy] =
                    if *with_agents { &mut policies } else { &mut [] };
                let (r, trace) = run(&fmu, &lib, agents, &scenario)?;
                println!(
                    "{:<50} {:<13} {:>6} {:>8.3} {:>8.3} {:>8.3} {:>8.3} {:>5}",
                    controller,
                    current.name(),
                    r.steps,
                    r.rms_e,
                    r.max_e,
                    r.rms_h,
                    r.max_h,
                    if r.complete { "yes" } else { "no" }
                );
                rows.push(json_row(controller, *current, &r));
                for s in trace {
                    csv.push_str(&format!(
                        "{controller},{},{},{},{},{},{},{},{},{}\n",
                        current.name(),
                        s.time,
                        s.x,
                        s.y,
                        s.z,
                        s.e,
                        s.h,
                        s.rudder,
                        s.elevator
                    ));
                }
            }
        }
        if let Some(path) = &args.csv {
            write_atomically(path, &csv)?;
        }
        if let Some(path) = &args.json {
            write_atomically(path, &format!("[\n{}\n]\n", rows.join(",\n")))?;
        }
        Ok(())
    })();
    let _ = std::fs::remove_dir_all(&dir);
    outcome
}

fn main() -> ExitCode {
    match main_result() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("auv-policy-run: {e}");
            ExitCode::from(2)
        }
    }
}

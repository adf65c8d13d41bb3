//! `auv-policy-run`: flies exported agents (or the PID autopilots) in closed loop with the FMU on the scenarios of
//! a suite, and reports metrics and statistics. Exit codes: 0 when every controller flew (a flight the FMU
//! refused is a row with its error, and a count line on stderr); 1 when the run completed but a controller failed
//! on every flight (its rows and outputs are written; one line on stderr names it and its first error); 2 for
//! bad input or a run that could not complete (a one-line reason, and no output written). Outputs are all
//! written or none.

use clap::{Args, Parser, Subcommand};
use policy_runtime::closed_loop::{Row, Sample, Transfer, Worker};
use policy_runtime::controller::{self, Spec};
use policy_runtime::locate;
use policy_runtime::report::{self, write_atomically};
use policy_runtime::session::Extracted;
use policy_runtime::stats::Bootstrap;
use policy_runtime::suite::{self, Scenario};
use serde_json::{json, Value};
use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

/// Standard output that a closed pipe (`| head`) ends quietly instead of panicking as `print!` does.
fn say(text: &str) {
    let mut out = std::io::stdout().lock();
    if out
        .write_all(text.as_bytes())
        .and_then(|_| out.flush())
        .is_err()
    {
        std::process::exit(0);
    }
}

macro_rules! sayln {
    ($($arg:tt)*) => { say(&format!("{}\n", format!($($arg)*))) };
}

#[derive(Parser)]
#[command(
    name = "auv-policy-run",
    version,
    about = "Closed-loop runs of exported agents and the PID autopilots on the auv_fmu FMU",
    after_help = AFTER_HELP
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

const AFTER_HELP: &str = "Exit codes: 0 every controller flew (flights the FMU refused are rows with their error, \
counted on stderr); 1 the run completed but a controller failed on every flight (rows and outputs written, one \
line on stderr names it); 2 bad input or a run that could not complete (one line on stderr, no output written). \
The outputs (--json, --csv) are checked writable before anything flies (a missing folder is created then) and are \
written all or none. A signal (SIGTERM, SIGINT, SIGHUP) removes the FMU's extraction folder before the process ends (exit \
code 128 + the signal); folders left by a process that crashed are removed at the next start.";

#[derive(Subcommand)]
enum Command {
    /// Fly every scenario of a suite's split with each controller; rows and statistics.
    Suite(SuiteArgs),
    /// Fly one scenario per condition (default: the test path, calm and in the test current) and print a table;
    /// optionally the trajectories as CSV.
    Fly(FlyArgs),
    /// Statistics of the rows of an evaluation document (for example one written by `auv-fmu-gym eval`).
    Stats(StatsArgs),
}

#[derive(Args)]
struct Common {
    /// The FMU (default: $AUV_FMU, else target/fmu/auv_fmu.fmu here or in a parent folder, else the bundled one).
    #[arg(long)]
    fmu: Option<PathBuf>,
    /// The suites file (default: configs/scenarios.toml here or in a parent folder, else the bundled one).
    #[arg(long)]
    suites: Option<PathBuf>,
    #[arg(long, default_value = "standard")]
    suite: String,
    #[arg(long, default_value = "test")]
    split: String,
    /// A condition of the suite (repeatable; default: all).
    #[arg(long = "condition")]
    conditions: Vec<String>,
    /// When the agents' commands reach the FMU: `ordered` (before the step from the observation's time) or
    /// `delayed` (one communication step later, as libcosim and Ecos pass values between FMUs: the step from
    /// t_k applies the command computed from the observation at t_(k-1), the first step the one from t_0).
    #[arg(long, default_value = "ordered")]
    transfer: Transfer,
}

#[derive(Args)]
struct StatsOptions {
    /// The controller the others are paired against (default: pid when it flew).
    #[arg(long)]
    baseline: Option<String>,
    #[arg(long, default_value_t = 10_000)]
    resamples: usize,
    #[arg(long, default_value_t = 0)]
    bootstrap_seed: u64,
}

impl StatsOptions {
    fn bootstrap(&self) -> Bootstrap {
        Bootstrap {
            resamples: self.resamples.max(1),
            seed: self.bootstrap_seed,
            ..Bootstrap::default()
        }
    }
}

#[derive(Args)]
struct SuiteArgs {
    #[command(flatten)]
    common: Common,
    /// `pid` or `LABEL=A.json[+B.json]` (repeatable).
    #[arg(long = "controller")]
    controllers: Vec<String>,
    /// Only the first N scenarios of each condition.
    #[arg(long)]
    limit: Option<usize>,
    /// Worker threads, one FMU instance each (at least 1).
    #[arg(long, default_value_t = 1, value_parser = at_least_one)]
    threads: usize,
    /// Print (or write to --json) the expanded scenarios only, flying nothing.
    #[arg(long)]
    expand: bool,
    #[command(flatten)]
    stats: StatsOptions,
    /// The evaluation document.
    #[arg(long)]
    json: Option<PathBuf>,
    /// The rows as CSV.
    #[arg(long)]
    csv: Option<PathBuf>,
    /// No table on standard output.
    #[arg(long)]
    quiet: bool,
}

#[derive(Args)]
struct FlyArgs {
    #[command(flatten)]
    common: Common,
    #[arg(long = "controller", required = true)]
    controllers: Vec<String>,
    /// The scenario index within each condition.
    #[arg(long, default_value_t = 0)]
    index: usize,
    /// The trajectories as CSV.
    #[arg(long)]
    csv: Option<PathBuf>,
    /// The rows as JSON (an evaluation document without statistics).
    #[arg(long)]
    json: Option<PathBuf>,
}

#[derive(Args)]
struct StatsArgs {
    /// An evaluation document with rows.
    #[arg(long)]
    rows: PathBuf,
    #[command(flatten)]
    stats: StatsOptions,
    /// The document with the statistics added (default: standard output).
    #[arg(long)]
    json: Option<PathBuf>,
    #[arg(long)]
    quiet: bool,
}

/// `--threads`: a count of at least 1 (clap's message: "invalid value '0' for '--threads <THREADS>': ...").
fn at_least_one(text: &str) -> Result<usize, String> {
    match text.parse::<usize>() {
        Ok(0) => Err("give at least 1".into()),
        Ok(n) => Ok(n),
        Err(e) => Err(format!("{e}: give a count of at least 1")),
    }
}

fn pretty(doc: &Value) -> Result<String, String> {
    Ok(serde_json::to_string_pretty(doc).map_err(|e| e.to_string())? + "\n")
}

fn emit(doc: &Value, path: Option<&PathBuf>) -> Result<(), String> {
    let text = pretty(doc)?;
    match path {
        Some(p) => write_atomically(p, &text),
        None => {
            say(&text);
            Ok(())
        }
    }
}

/// The outputs named, for [`report::check_outputs`].
fn outputs<'a>(named: &[(&'a str, &'a Option<PathBuf>)]) -> Vec<(&'a str, &'a std::path::Path)> {
    named
        .iter()
        .filter_map(|(flag, p)| p.as_deref().map(|p| (*flag, p)))
        .collect()
}

/// After the outputs are written: one line on stderr per controller with failed flights; exit code 1 when one
/// failed on every flight, else 0.
fn outcome(rows: &[Row]) -> ExitCode {
    let mut code = ExitCode::SUCCESS;
    for (label, failed, flown, first) in report::failures(rows) {
        if failed == flown {
            eprintln!(
                "auv-policy-run: controller {label:?} failed on all {flown} flights; the first: {first}"
            );
            code = ExitCode::from(1);
        } else {
            eprintln!(
                "auv-policy-run: controller {label:?}: {failed} of {flown} flights failed; the first: {first}"
            );
        }
    }
    code
}

fn cmd_suite(a: SuiteArgs) -> Result<ExitCode, String> {
    let c = &a.common;
    let (suites, name) = (
        suite::select(c.suites.as_deref(), &c.suite, &c.split, &c.conditions)?,
        c.suite.clone(),
    );
    let s = &suites.suites[&name];
    if !a.expand && a.controllers.is_empty() {
        return Err(
            "give at least one --controller (pid or LABEL=A.json[+B.json]), or --expand".into(),
        );
    }
    if a.stats.baseline.as_ref().is_some_and(|b| {
        !a.controllers
            .iter()
            .any(|c| Spec::parse(c).is_ok_and(|s| &s.label == b))
    }) {
        return Err(format!(
            "--baseline {:?} is none of the controllers",
            a.stats.baseline.unwrap_or_default()
        ));
    }
    let list = controller::load_all(&a.controllers)?;
    report::check_outputs(&outputs(&[("--json", &a.json), ("--csv", &a.csv)]))?;
    let fmu = locate::fmu(a.common.fmu.as_deref())?;
    let ex = Extracted::open(&fmu)?;
    let lib = fmi_import::Library::load(&ex.fmu.library_path)?;
    let mut expander = Worker::new(&ex.fmu, &lib, "expand")?;
    let scenarios = suite::expand_all(
        s,
        &a.common.conditions,
        &a.common.split,
        a.limit,
        &ex.fmu,
        &mut expander.inst,
    )?;
    drop(expander);
    let head = report::head(
        &suites,
        &name,
        &a.common.split,
        &fmu,
        &ex.fmu.model_description.guid,
        a.common.transfer,
    );
    if a.expand {
        let mut doc = head;
        doc["format"] = json!("auv-fmu-scenarios");
        doc["version"] = json!(report::VERSION);
        // The suite's definitions as the runtime resolved them (each condition's uncertainty with its includes,
        // the coefficient groups): what other samplers (the training environments') draw from.
        doc["suite"]["groups"] = json!(s.groups);
        doc["suite"]["conditions"] =
            serde_json::to_value(&s.conditions).map_err(|e| e.to_string())?;
        doc["scenarios"] = serde_json::to_value(&scenarios).map_err(|e| e.to_string())?;
        return emit(&doc, a.json.as_ref()).map(|()| ExitCode::SUCCESS);
    }
    let started = std::time::Instant::now();
    let rows = policy_runtime::runner::fly_all(
        &ex.fmu,
        &lib,
        &list,
        &scenarios,
        a.threads,
        a.common.transfer,
    )?;
    let wall = started.elapsed().as_secs_f64();
    let steps: usize = rows.iter().map(|r| r.steps).sum();
    let mut head = head;
    head["controllers"] = report::controllers(&list);
    let (doc, groups) =
        report::with_statistics(head, &rows, a.stats.baseline.clone(), a.stats.bootstrap());
    let (json_text, csv_text) = (pretty(&doc)?, report::csv(&rows));
    let mut files = Vec::new();
    if let Some(p) = &a.json {
        files.push((p.as_path(), json_text.as_str()));
    }
    if let Some(p) = &a.csv {
        files.push((p.as_path(), csv_text.as_str()));
    }
    report::write_all(&files)?;
    if !a.quiet {
        sayln!(
            "suite {name}, split {}: {} scenarios x {} controllers, {steps} steps in {wall:.1} s \
             ({:.0} steps/s, {} threads){}",
            a.common.split,
            scenarios.len(),
            list.len(),
            steps as f64 / wall.max(1e-9),
            a.threads,
            match a.common.transfer {
                Transfer::Ordered => String::new(),
                t => format!(", transfer {t}"),
            }
        );
        say(&report::table(&groups));
        say(&report::colav_table(&groups));
        for r in rows.iter().filter(|r| r.error.is_some()) {
            sayln!(
                "{} on {}: {}",
                r.controller,
                r.scenario.scenario,
                r.error.as_deref().unwrap_or("")
            );
        }
    }
    Ok(outcome(&rows))
}

fn cmd_fly(a: FlyArgs) -> Result<ExitCode, String> {
    let mut common = a.common;
    if common.conditions.is_empty() {
        common.conditions = vec!["test-path-calm".into(), "test-path-current".into()];
    }
    let suites = suite::select(
        common.suites.as_deref(),
        &common.suite,
        &common.split,
        &common.conditions,
    )?;
    let name = common.suite.clone();
    let s = &suites.suites[&name];
    let mut list = controller::load_all(&a.controllers)?;
    report::check_outputs(&outputs(&[("--csv", &a.csv), ("--json", &a.json)]))?;
    let fmu = locate::fmu(common.fmu.as_deref())?;
    let ex = Extracted::open(&fmu)?;
    let lib = fmi_import::Library::load(&ex.fmu.library_path)?;
    let mut worker = Worker::new(&ex.fmu, &lib, "fly")?;
    worker.transfer = common.transfer;
    let mut scenarios: Vec<Scenario> = Vec::new();
    for c in &common.conditions {
        scenarios.push(suite::expand(
            s,
            s.condition(c)?,
            &common.split,
            a.index,
            &ex.fmu,
            &mut worker.inst,
        )?);
    }
    for c in &list {
        c.check_fmu(&ex.fmu.model_description.guid)?;
    }
    sayln!(
        "{:<12} {:<50} {:<20} {:>6} {:>8} {:>8} {:>8} {:>8} {:>5}",
        "controller",
        "what flies",
        "condition",
        "steps",
        "RMS e m",
        "max e m",
        "RMS h m",
        "max h m",
        "end"
    );
    let mut rows = Vec::new();
    let mut csv = String::from("controller,condition,time,x,y,z,e,h,rudder,elevator\n");
    for c in list.iter_mut() {
        for sc in &scenarios {
            let mut trace: Vec<Sample> = Vec::new();
            let r = worker.fly(c, sc, Some(&mut trace))?;
            sayln!(
                "{:<12} {:<50} {:<20} {:>6} {:>8.3} {:>8.3} {:>8.3} {:>8.3} {:>5}",
                c.label,
                c.description(),
                sc.condition,
                r.steps,
                r.metrics.rms_e,
                r.metrics.max_e,
                r.metrics.rms_h,
                r.metrics.max_h,
                if r.completed { "yes" } else { "no" }
            );
            if let Some(e) = &r.error {
                sayln!("  the FMU refused: {e}");
            }
            for t in trace {
                csv.push_str(&format!(
                    "{},{},{},{},{},{},{},{},{},{}\n",
                    c.label, sc.condition, t.time, t.x, t.y, t.z, t.e, t.h, t.rudder, t.elevator
                ));
            }
            rows.push(r);
        }
    }
    let mut head = report::head(
        &suites,
        &name,
        &common.split,
        &fmu,
        &ex.fmu.model_description.guid,
        common.transfer,
    );
    head["controllers"] = report::controllers(&list);
    let json_text = pretty(&report::document(head, &rows, &[]))?;
    let mut files = Vec::new();
    if let Some(p) = &a.csv {
        files.push((p.as_path(), csv.as_str()));
    }
    if let Some(p) = &a.json {
        files.push((p.as_path(), json_text.as_str()));
    }
    report::write_all(&files)?;
    Ok(outcome(&rows))
}

fn cmd_stats(a: StatsArgs) -> Result<ExitCode, String> {
    report::check_outputs(&outputs(&[("--json", &a.json)]))?;
    let text = std::fs::read_to_string(&a.rows)
        .map_err(|e| format!("cannot read {}: {e}", a.rows.display()))?;
    let mut doc: Value =
        serde_json::from_str(&text).map_err(|e| format!("{}: not JSON: {e}", a.rows.display()))?;
    if doc.get("format").and_then(Value::as_str) != Some(report::FORMAT) {
        return Err(format!(
            "{}: not an {} document",
            a.rows.display(),
            report::FORMAT
        ));
    }
    let rows: Vec<Row> = serde_json::from_value(doc.get("rows").cloned().unwrap_or(Value::Null))
        .map_err(|e| format!("{}: rows: {e}", a.rows.display()))?;
    if let Some(b) = &a.stats.baseline {
        if !rows.iter().any(|r| &r.controller == b) {
            return Err(format!(
                "--baseline {b:?} flew none of the rows of {}",
                a.rows.display()
            ));
        }
    }
    if let Some(obj) = doc.as_object_mut() {
        obj.remove("rows");
        obj.remove("statistics");
        obj.remove("format");
        obj.remove("version");
    }
    let (out, groups) =
        report::with_statistics(doc, &rows, a.stats.baseline.clone(), a.stats.bootstrap());
    emit(&out, a.json.as_ref())?;
    if !a.quiet && a.json.is_some() {
        say(&report::table(&groups));
        say(&report::colav_table(&groups));
    }
    Ok(ExitCode::SUCCESS)
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) if !e.use_stderr() => {
            // --help and --version
            say(&e.to_string());
            return ExitCode::SUCCESS;
        }
        Err(e) => {
            let first = e.to_string();
            let line = first
                .lines()
                .find(|l| !l.trim().is_empty())
                .unwrap_or("invalid arguments");
            eprintln!(
                "auv-policy-run: {} (see --help)",
                line.trim_start_matches("error: ")
            );
            return ExitCode::from(2);
        }
    };
    policy_runtime::session::clean_up_on_termination();
    let outcome = match cli.command {
        Command::Suite(a) => cmd_suite(a),
        Command::Fly(a) => cmd_fly(a),
        Command::Stats(a) => cmd_stats(a),
    };
    match outcome {
        Ok(code) => code,
        Err(e) => {
            eprintln!("auv-policy-run: {}", e.lines().next().unwrap_or("failed"));
            ExitCode::from(2)
        }
    }
}

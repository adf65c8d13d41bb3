//! The FMU session the closed loop, the metrics and the suites' expansion share: an extracted archive, a status
//! checked against the FMU's log, and an instance reset, parameterized and initialized.

use fmi_import::{status, Fmu, Instance};
use serde_json::Value;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::{Mutex, OnceLock};
use std::time::SystemTime;

/// An extracted FMU, removed again when dropped, or by [`clean_up_on_termination`]'s thread on a signal.
pub struct Extracted {
    pub fmu: Fmu,
}

/// The extraction folders of this process that exist now: what a terminating signal removes.
static FOLDERS: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());
/// When this process started (as [`clean_up_on_termination`] or the first extraction saw it).
static STARTED: OnceLock<SystemTime> = OnceLock::new();
const PREFIX: &str = "auv-policy-run-";

impl Extracted {
    pub fn open(path: &Path) -> Result<Extracted, String> {
        let tmp = std::env::temp_dir();
        sweep_stale(&tmp);
        let dir = tmp.join(format!("{PREFIX}{}", std::process::id()));
        // A folder of this name can only be left over by a killed run whose process id this one reuses.
        let _ = std::fs::remove_dir_all(&dir);
        FOLDERS.lock().unwrap().push(dir.clone());
        let fmu = Fmu::extract(path, &dir).inspect_err(|_| forget(&dir))?;
        Ok(Extracted { fmu })
    }
}

/// Removes `dir` and takes it off [`FOLDERS`].
fn forget(dir: &Path) {
    let mut folders = FOLDERS.lock().unwrap();
    let _ = std::fs::remove_dir_all(dir);
    folders.retain(|d| d != dir);
}

impl Drop for Extracted {
    fn drop(&mut self) {
        forget(&self.fmu.dir);
    }
}

/// On SIGTERM, SIGINT or SIGHUP, removes this process's extraction folders and exits with 128 + the signal. The
/// signals are blocked in the calling thread, which every thread started after it inherits (call it first, in
/// `main`), and one thread waits for them (`sigwait`), so that the clean-up runs as ordinary code, not in a handler.
/// A crash (SIGSEGV in the FMU's code) or SIGKILL cannot clean up: the next extraction removes what such a process
/// left ([`Extracted::open`]).
pub fn clean_up_on_termination() {
    STARTED.get_or_init(SystemTime::now);
    // SAFETY: a zeroed sigset_t is initialized by sigemptyset; the set lives in the waiting thread.
    unsafe {
        let mut set: libc::sigset_t = std::mem::zeroed();
        libc::sigemptyset(&mut set);
        for signal in [libc::SIGTERM, libc::SIGINT, libc::SIGHUP] {
            libc::sigaddset(&mut set, signal);
        }
        if libc::pthread_sigmask(libc::SIG_BLOCK, &set, std::ptr::null_mut()) != 0 {
            return;
        }
        std::thread::spawn(move || {
            let mut signal = 0;
            // SAFETY: `set` is an initialized signal set, `signal` a valid out pointer.
            if libc::sigwait(&set, &mut signal) == 0 {
                for dir in FOLDERS.lock().unwrap().iter() {
                    let _ = std::fs::remove_dir_all(dir);
                }
                std::process::exit(128 + signal);
            }
        });
    }
}

/// Removes the `auv-policy-run-PID` folders in `tmp` that a crashed run left: owned by this user, named with the
/// id of a process that no longer exists, and last changed before this process started.
fn sweep_stale(tmp: &Path) {
    use std::os::unix::fs::MetadataExt;
    let started = *STARTED.get_or_init(SystemTime::now);
    let Ok(entries) = std::fs::read_dir(tmp) else {
        return;
    };
    // SAFETY: geteuid has no preconditions.
    let me = unsafe { libc::geteuid() };
    for entry in entries.flatten() {
        let name = entry.file_name();
        let Some(pid) = name
            .to_str()
            .and_then(|n| n.strip_prefix(PREFIX))
            .and_then(|p| p.parse::<libc::pid_t>().ok())
            .filter(|p| *p > 0 && *p as u32 != std::process::id())
        else {
            continue;
        };
        let Ok(meta) = entry.path().symlink_metadata() else {
            continue;
        };
        let old = meta.modified().is_ok_and(|m| m < started);
        // SAFETY: signal 0 only checks that the process exists.
        let dead = unsafe { libc::kill(pid, 0) } != 0
            && std::io::Error::last_os_error().raw_os_error() == Some(libc::ESRCH);
        if meta.is_dir() && meta.uid() == me && old && dead {
            let _ = std::fs::remove_dir_all(entry.path());
        }
    }
}

/// `Ok` for OK and Warning; otherwise the FMU's log messages.
pub fn check(code: i32, what: &str, inst: &Instance) -> Result<(), String> {
    if code <= status::WARNING {
        return Ok(());
    }
    let why: Vec<String> = inst.take_log().into_iter().map(|r| r.message).collect();
    Err(format!("{what} returned status {code}: {}", why.join("; ")))
}

/// Resets the instance (`fmi2Reset`: a new instance's state), sets `parameters` by name with the type the model
/// description declares, and initializes.
pub fn initialize(
    fmu: &Fmu,
    inst: &mut Instance,
    parameters: &BTreeMap<String, Value>,
) -> Result<(), String> {
    inst.take_log();
    check(inst.reset(), "fmi2Reset", inst)?;
    let md = &fmu.model_description;
    let mut typed = Vec::with_capacity(parameters.len());
    for (name, value) in parameters {
        let var = md
            .variable(name)
            .ok_or_else(|| format!("the FMU has no parameter {name:?}"))?;
        // A choice may be given by item name, as the Python driver accepts it.
        let value = match (var.choices(), value) {
            (Some(_), Value::String(item)) => &Value::from(var.choice_value(item)?),
            _ => value,
        };
        typed.push((
            var.value_reference,
            var.var_type.as_str(),
            name,
            value.clone(),
        ));
    }
    let mut failure = None;
    let code = inst.initialize(0.0, None, |i| {
        let mut code = status::OK;
        for (vr, kind, name, value) in &typed {
            let c = match (*kind, value) {
                ("Real", Value::Number(x)) => i.set_real(&[*vr], &[x.as_f64().unwrap_or(f64::NAN)]),
                ("Integer", Value::Number(x)) if x.is_i64() => {
                    match i32::try_from(x.as_i64().unwrap_or_default()) {
                        Ok(v) => i.set_integer(&[*vr], &[v]),
                        Err(_) => status::ERROR,
                    }
                }
                ("Boolean", Value::Bool(b)) => i.set_boolean(&[*vr], &[*b]),
                ("String", Value::String(s)) => i.set_string(&[*vr], &[s]),
                _ => {
                    failure.get_or_insert(format!("{name} is a {kind}, not {value}"));
                    status::ERROR
                }
            };
            if c > status::WARNING && failure.is_none() {
                failure = Some(format!("setting {name} = {value}"));
            }
            code = code.max(c);
        }
        code
    });
    match failure {
        Some(what) => check(status::ERROR.max(code), &what, inst),
        None => check(code, "initialization", inst),
    }
}

//! The FMU session the closed loop, the metrics and the suites' expansion share: an extracted archive, a status
//! checked against the FMU's log, and an instance reset, parameterized and initialized.

use fmi_import::{status, Fmu, Instance};
use serde_json::Value;
use std::collections::BTreeMap;
use std::path::Path;

/// An extracted FMU, removed again when dropped.
pub struct Extracted {
    pub fmu: Fmu,
}

impl Extracted {
    pub fn open(path: &Path) -> Result<Extracted, String> {
        let dir = std::env::temp_dir().join(format!("auv-policy-run-{}", std::process::id()));
        // A folder of this name can only be left over by a killed run whose process id this one reuses.
        let _ = std::fs::remove_dir_all(&dir);
        let fmu = Fmu::extract(path, &dir).inspect_err(|_| {
            let _ = std::fs::remove_dir_all(&dir);
        })?;
        Ok(Extracted { fmu })
    }
}

impl Drop for Extracted {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.fmu.dir);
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

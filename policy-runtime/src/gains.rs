//! Autopilot gains (`auv-fmu-pid-gains` JSON, written by `auv-fmu-gym tune-pid`): FMU parameter values for the
//! PI surge and PID rudder/elevator autopilots that a controller flies with instead of the FMU's defaults (the
//! paper's untuned gains). A gains file sits in a controller's file list beside or instead of agents:
//! `tuned=pid.json` is the tuned PID alone, `ct-tuned=ct.json+pid.json` an agent with tuned autopilots.

use serde::Deserialize;
use std::collections::BTreeMap;

pub const FORMAT: &str = "auv-fmu-pid-gains";
pub const VERSION: u32 = 1;
/// The gain parameters a file may set: `autopilot.<loop>_<term>`.
pub const LOOPS: [&str; 3] = ["surge", "rudder", "elevator"];
pub const TERMS: [&str; 3] = ["kp", "ki", "kd"];

/// A parameter file of `format` (gains or the avoidance rule): `{"format", "version", "description"?, FIELD: {name:
/// number}}`, its numbers by name; the header checked, nothing else.
pub(crate) fn numbers(
    text: &str,
    format: &str,
    version: u32,
    field: &str,
) -> Result<BTreeMap<String, f64>, String> {
    #[derive(Deserialize)]
    struct Document {
        format: String,
        version: u32,
        // provenance for people, not for flying; named so that it is no unknown field
        #[serde(default)]
        #[allow(dead_code)]
        description: Option<serde_json::Value>,
        #[serde(flatten)]
        rest: BTreeMap<String, serde_json::Value>,
    }
    let mut doc: Document =
        serde_json::from_str(text).map_err(|e| format!("not an {format} file: {e}"))?;
    check_header(&doc.format, doc.version, format, version)?;
    let values = doc
        .rest
        .remove(field)
        .ok_or_else(|| format!("missing field `{field}`"))?;
    if let Some(unknown) = doc.rest.keys().next() {
        return Err(format!("unknown field `{unknown}`"));
    }
    serde_json::from_value(values).map_err(|e| format!("`{field}`: {e}"))
}

/// A parameter's rule: its name, the rule as a refusal states it, and whether a finite value keeps it.
pub(crate) type Rule = (&'static str, &'static str, fn(f64) -> bool);

/// The `parameters` of a parameter file of `format` (the avoidance rule, the potential field): every one of `rules`
/// and no other name (a refusal names `what` and the names it has), each finite and kept by its rule.
pub(crate) fn checked_parameters(
    text: &str,
    format: &str,
    version: u32,
    what: &str,
    rules: &[Rule],
) -> Result<BTreeMap<String, f64>, String> {
    let parameters = numbers(text, format, version, "parameters")?;
    let names: Vec<&str> = rules.iter().map(|(name, _, _)| *name).collect();
    if let Some(unknown) = parameters.keys().find(|k| !names.contains(&k.as_str())) {
        return Err(format!(
            "{unknown:?} is no parameter of {what} ({})",
            names.join(", ")
        ));
    }
    for (name, rule, keeps) in rules {
        let value = *parameters
            .get(*name)
            .ok_or_else(|| format!("{name} is missing"))?;
        if !value.is_finite() || !keeps(value) {
            return Err(format!("{name} = {value}: {rule}"));
        }
    }
    Ok(parameters)
}

/// A parameter file's `format` and `version` against the ones this runtime reads.
pub(crate) fn check_header(
    found: &str,
    found_version: u32,
    format: &str,
    version: u32,
) -> Result<(), String> {
    if found != format {
        return Err(format!("format {found:?}, expected {format:?}"));
    }
    if found_version != version {
        return Err(format!(
            "{format} version {found_version}, this runtime reads version {version}"
        ));
    }
    Ok(())
}

/// Whether `text` is a document of `format` (its `format` field).
pub(crate) fn has_format(text: &str, format: &str) -> bool {
    #[derive(Deserialize)]
    struct Header {
        format: Option<String>,
    }
    serde_json::from_str::<Header>(text).is_ok_and(|h| h.format.as_deref() == Some(format))
}

/// The GUID of the FMU a parameter file was made for (its `description.fmu_guid`, which `auv-fmu-gym tune-pid`,
/// `tune-avoidance` and `restamp` write), when it names one.
pub fn stamp(text: &str) -> Option<String> {
    let doc: serde_json::Value = serde_json::from_str(text).ok()?;
    doc.pointer("/description/fmu_guid")?
        .as_str()
        .map(str::to_owned)
}

/// Whether `text` is a gains document (its `format` field), so that a controller's file list can hold both.
pub fn is_gains(text: &str) -> bool {
    has_format(text, FORMAT)
}

/// The gains of a document, checked: known gain names only, finite and non-negative values, at least one.
pub fn parse(text: &str) -> Result<BTreeMap<String, f64>, String> {
    let gains = numbers(text, FORMAT, VERSION, "gains")?;
    if gains.is_empty() {
        return Err("no gains".into());
    }
    for (name, value) in &gains {
        let known = name
            .strip_prefix("autopilot.")
            .and_then(|rest| rest.split_once('_'))
            .is_some_and(|(l, t)| LOOPS.contains(&l) && TERMS.contains(&t));
        if !known {
            return Err(format!(
                "{name:?} is no autopilot gain (autopilot.LOOP_TERM, LOOP one of {}, TERM one of {})",
                LOOPS.join(", "),
                TERMS.join(", ")
            ));
        }
        if !value.is_finite() || *value < 0.0 {
            return Err(format!("{name} = {value}: a gain is a finite number >= 0"));
        }
    }
    Ok(gains)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn doc(gains: &str) -> String {
        format!(r#"{{"format": "{FORMAT}", "version": 1, "gains": {gains}}}"#)
    }

    #[test]
    fn reads_gains_and_refuses_what_is_not_a_gain() {
        let g = parse(&doc(
            r#"{"autopilot.rudder_kp": 2.5, "autopilot.elevator_kd": 0.0}"#,
        ))
        .unwrap();
        assert_eq!(g["autopilot.rudder_kp"], 2.5);
        assert!(is_gains(&doc("{}")) && !is_gains(r#"{"format": "auv-fmu-policy"}"#));
        for (bad, why) in [
            (doc(r#"{"autopilot.rudder": 1.0}"#), "no autopilot gain"),
            (doc(r#"{"autopilot.yaw_kp": 1.0}"#), "no autopilot gain"),
            (doc(r#"{"u_d": 1.0}"#), "no autopilot gain"),
            (doc(r#"{"autopilot.rudder_kp": -1.0}"#), ">= 0"),
            (doc("{}"), "no gains"),
            (
                doc(r#"{"autopilot.rudder_kp": 1}, "extra": 1"#),
                "unknown field",
            ),
            (
                r#"{"format": "auv-fmu-pid-gains", "version": 2, "gains": {}}"#.into(),
                "version 2",
            ),
        ] {
            let err = parse(&bad).unwrap_err();
            assert!(err.contains(why), "{bad}: {err}");
        }
    }
}

//! The FMU's classical avoidance rule as a controller part (`auv-fmu-avoidance` JSON, written by `auv-fmu-gym
//! tune-avoidance`): the `avoidance.*` parameter values a controller flies with, and the rule switched on. A rule
//! file sits in a controller's file list like a gains file: `classical=colav_classical.json` is the PID path
//! follower with the rule, `classical-tuned=colav_classical.json+pid_tuned.json` the same on tuned autopilots.

use std::collections::BTreeMap;

pub const FORMAT: &str = "auv-fmu-avoidance";
pub const VERSION: u32 = 1;
/// Each parameter's rule (the FMU's `min` and `max`), as the refusal states it.
const RULES: [crate::gains::Rule; 3] = [
    (
        "avoidance.distance",
        "the blocking distance is a finite number >= 0 (m)",
        |v| v >= 0.0,
    ),
    (
        "avoidance.margin",
        "the blocking margin is a finite number >= 0 (rad)",
        |v| v >= 0.0,
    ),
    (
        "avoidance.gain",
        "the gain is a finite number from 0 to 1",
        |v| (0.0..=1.0).contains(&v),
    ),
];
/// The switch that a file turns on.
pub const SWITCH: &str = "avoidance.enabled";

/// Whether `text` is a rule document (its `format` field).
pub fn is_avoidance(text: &str) -> bool {
    crate::gains::has_format(text, FORMAT)
}

/// The parameters of a document, checked: every one of `RULES`' names and no other, each by its rule (finite, not negative, the
/// gain at most 1); a refusal states the rule of the parameter at fault.
pub fn parse(text: &str) -> Result<BTreeMap<String, f64>, String> {
    crate::gains::checked_parameters(text, FORMAT, VERSION, "the rule", &RULES)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn doc(parameters: &str) -> String {
        format!(r#"{{"format": "{FORMAT}", "version": 1, "parameters": {parameters}}}"#)
    }

    #[test]
    fn reads_the_rule_and_refuses_what_is_not_it() {
        let full =
            r#"{"avoidance.distance": 20.0, "avoidance.margin": 0.5, "avoidance.gain": 0.8}"#;
        let p = parse(&doc(full)).unwrap();
        assert_eq!(p["avoidance.margin"], 0.5);
        assert!(is_avoidance(&doc("{}")) && !is_avoidance(r#"{"format": "auv-fmu-pid-gains"}"#));
        for (bad, why) in [
            (
                doc(r#"{"avoidance.distance": 20.0, "avoidance.margin": 0.5}"#),
                "avoidance.gain is missing",
            ),
            (
                doc(&full.replace("0.8", "1.5")),
                "avoidance.gain = 1.5: the gain is a finite number from 0 to 1",
            ),
            (
                doc(&full.replace("20.0", "-3.0")),
                "avoidance.distance = -3: the blocking distance is a finite number >= 0 (m)",
            ),
            (
                doc(&full.replace("0.5", "-0.5")),
                "avoidance.margin = -0.5: the blocking margin is a finite number >= 0 (rad)",
            ),
            (
                doc(&full.replace("\"avoidance.gain\"", "\"avoidance.enabled\"")),
                "no parameter of the rule",
            ),
            (
                full.replace(
                    '{',
                    r#"{"format": "auv-fmu-avoidance", "version": 2, "parameters": {"#,
                ) + "}",
                "version 2",
            ),
        ] {
            let err = parse(&bad).unwrap_err();
            assert!(err.contains(why), "{bad}: {err}");
        }
    }
}

//! Reading a control-law file (`auv-fmu-control-law` version 1) into a [`Policy`]: a policy file's fields with
//! `laws` in the place of `layers`, checked as a version 2 policy's, each law parsed over the observation's
//! variables.

use super::Law;
use crate::{check_action, Action, FmuRef, History, Policy, LAW_FORMAT, LAW_VERSION};
use serde::Deserialize;
use std::collections::BTreeMap;

/// A control-law file: a policy file's fields with `laws` in the place of `layers`, and no normalization or history
/// (refused by name before this is read).
#[derive(Deserialize)]
struct LawDocument {
    agent: String,
    fmu: FmuRef,
    observation: LawObservation,
    laws: Vec<String>,
    action: Action,
    #[serde(default)]
    autopilots: BTreeMap<String, bool>,
}

#[derive(Deserialize)]
struct LawObservation {
    variables: Vec<String>,
}

impl Policy {
    /// A control-law file (`auv-fmu-control-law`) of `version`: its fields checked as a version 2 policy's, each
    /// law parsed over the observation's variables.
    pub(crate) fn parse_law(text: &str, version: u32) -> Result<Policy, String> {
        if version != LAW_VERSION {
            return Err(format!(
                "{LAW_FORMAT} version {version}, this runtime reads version {LAW_VERSION}"
            ));
        }
        let value: serde_json::Value =
            serde_json::from_str(text).map_err(|e| format!("not an {LAW_FORMAT} file: {e}"))?;
        // The messages of Python's reader (export/law.py).
        if value.get("layers").is_some() {
            return Err("a control law has no layers (a policy file's)".into());
        }
        for field in ["normalization", "history"] {
            if value["observation"].get(field).is_some() {
                return Err(format!(
                    "a control law has no observation.{field} (a policy file's)"
                ));
            }
        }
        let doc: LawDocument =
            serde_json::from_value(value).map_err(|e| format!("not an {LAW_FORMAT} file: {e}"))?;
        let n_obs = doc.observation.variables.len();
        if n_obs == 0 {
            return Err("the law reads no observation".into());
        }
        let n_act = doc.action.variables.len();
        if n_act == 0 {
            return Err("the control law drives no action variable".into());
        }
        if doc.laws.len() != n_act {
            return Err(format!(
                "{} laws for {n_act} action variables",
                doc.laws.len()
            ));
        }
        if doc.action.offset.is_none() {
            return Err("a control-law file needs action.offset".into());
        }
        // Checked as a version 2 policy's action (the offset required).
        let offset = check_action(&doc.action, 2)?;
        let laws = doc
            .laws
            .iter()
            .zip(&doc.action.variables)
            .enumerate()
            .map(|(i, (text, var))| {
                Law::parse(text, &doc.observation.variables)
                    .map_err(|e| format!("laws[{}] ({var}), {e}", i + 1))
            })
            .collect::<Result<Vec<Law>, String>>()?;
        let depth = laws.iter().map(Law::depth).max().unwrap_or(0);
        Ok(Policy {
            agent: doc.agent,
            guid: doc.fmu.guid,
            observation_variables: doc.observation.variables,
            normalization: None,
            layers: Vec::new(),
            action_variables: doc.action.variables,
            low: doc.action.low,
            high: doc.action.high,
            scale: doc.action.scale,
            offset,
            autopilots: doc.autopilots,
            history: 1,
            laws,
            past: History::default(),
            scratch: (Vec::new(), vec![0.0; depth]),
        })
    }
}

#[cfg(test)]
mod tests {
    use crate::tests::TINY;
    use crate::{History, Law, Policy};

    const LAW: &str = r#"{"format":"auv-fmu-control-law","version":1,"agent":"CrossTrack","fmu":{"guid":"{g}"},
      "observation":{"variables":["a","b","c"]},
      "laws":["tanh(2.1*a - 4.0*b) - 0.3*c", "-0.5*c + square(a)"],
      "action":{"variables":["delta_r","delta_s"],"low":[-1.0,-0.5],"high":[1.0,0.5],"scale":[0.5,0.25],
                "offset":[0.0,0.125]},
      "autopilots":{"autopilot.rudder":false,"autopilot.elevator":false},
      "metadata":{"nodes":[12,6]}}"#;

    #[test]
    fn a_control_law_file_acts_as_its_formulas() {
        let mut p = Policy::parse(LAW).unwrap();
        assert!(p.is_law() && !Policy::parse(TINY).unwrap().is_law());
        assert!(p.layers.is_empty() && p.normalization.is_none() && p.history == 1);
        let texts: Vec<&str> = p.laws.iter().map(Law::text).collect();
        assert_eq!(texts, ["tanh(2.1*a - 4.0*b) - 0.3*c", "-0.5*c + square(a)"]);
        let nodes: Vec<usize> = p.laws.iter().map(Law::nodes).collect();
        assert_eq!(nodes, [12, 6]);
        assert_eq!(p.autopilots.get("autopilot.elevator"), Some(&false));
        let mut out = [0.0; 2];
        for obs in [
            [0.1, -0.2, 0.3],
            [0.9, 0.05, -1.0],
            [0.0, 0.0, 0.0],
            [-1.0, 1.0, 1.0f64],
        ] {
            let [a, b, c] = obs;
            let want = [
                ((2.1 * a - 4.0 * b).tanh() - 0.3 * c).clamp(-1.0, 1.0),
                (-0.5 * c + a * a).clamp(-0.5, 0.5),
            ];
            p.action(&obs, &mut out);
            assert_eq!(out.map(f64::to_bits), want.map(f64::to_bits), "{obs:?}");
            // The agent FMU's path, with a past that a law ignores.
            let mut again = [0.0; 2];
            p.action_with(&obs, &History::default(), &mut again);
            assert_eq!(again, out);
            let mut inputs = [0.0; 2];
            p.inputs(&out, &mut inputs);
            assert_eq!(inputs, [out[0] * 0.5, out[1] * 0.25 + 0.125]);
            p.commit(&obs, &out); // nothing to keep
        }
    }

    #[test]
    fn malformed_control_law_files_are_refused_with_the_reason() {
        let cases = [
            (
                LAW.replace("square(a)", "sqaure(a)"),
                "laws[2] (delta_s), column 10: unknown function \"sqaure\" (one of tanh, abs, square, exp, sin, \
                 cos, min, max, clip)",
            ),
            (
                LAW.replace("4.0*b", "4.0*d"),
                "laws[1] (delta_r), column 18: unknown variable \"d\"",
            ),
            (LAW.replace("\"version\":1", "\"version\":2"), "auv-fmu-control-law version 2"),
            (
                LAW.replace("\"laws\"", "\"layers\":[],\"laws\""),
                "a control law has no layers (a policy file's)",
            ),
            (
                LAW.replace("[\"a\",\"b\",\"c\"]", "[\"a\",\"b\",\"c\"],\"normalization\":null"),
                "a control law has no observation.normalization",
            ),
            (
                LAW.replace("[\"a\",\"b\",\"c\"]", "[\"a\",\"b\",\"c\"],\"history\":{\"length\":2}"),
                "a control law has no observation.history",
            ),
            (
                LAW.replace(", \"-0.5*c + square(a)\"", ""),
                "1 laws for 2 action variables",
            ),
            (
                LAW.replace(",\n                \"offset\":[0.0,0.125]", ""),
                "a control-law file needs action.offset",
            ),
            (
                LAW.replace("\"offset\":[0.0,0.125]", "\"offset\":[0.0]"),
                "action.offset must have one finite entry",
            ),
            (LAW.replace("\"low\":[-1.0,-0.5]", "\"low\":[2.0,-0.5]"), "low bound"),
            (
                LAW.replace("\"scale\":[0.5,0.25]", "\"scale\":[0.5]"),
                "low, high and scale",
            ),
            (LAW.replace("\"laws\"", "\"lawz\""), "not an auv-fmu-control-law file"),
            (
                LAW.replace("[\"a\",\"b\",\"c\"]", "[]"),
                "the law reads no observation",
            ),
            (
                LAW.replace("[\"delta_r\",\"delta_s\"]", "[]")
                    .replace("[\"tanh(2.1*a - 4.0*b) - 0.3*c\", \"-0.5*c + square(a)\"]", "[]"),
                "drives no action variable",
            ),
            (LAW.replace("\"tanh(2.1", "\"(tanh(2.1"), "laws[1] (delta_r), column 1: a parenthesis opened here is not closed"),
        ];
        for (text, want) in cases {
            let err = Policy::parse(&text).unwrap_err();
            assert!(err.contains(want), "{want}: {err}");
        }
        assert!(Policy::parse(LAW).is_ok());
    }
}

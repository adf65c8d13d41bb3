//! Controllers, named in one grammar everywhere (the runtime's commands and `auv-fmu-gym eval`):
//!
//! ```text
//! pid                       the FMU's PI surge and PID rudder/elevator autopilots
//! LABEL=A.json[+B.json]     exported agents, each on its own actuators; the autopilots hold the rest
//! ```
//!
//! An agent's file may be a control law (`auv-fmu-control-law`, docs/CONTROL-LAWS.md) instead of a network: it
//! flies the same way, and the description calls it a law.
//!
//! An end-to-end agent drives every actuator and so stands alone; two agents may not share an actuator. One of
//! the files may be autopilot gains (`gains`) instead of an agent: the autopilots fly with them; and one may be the
//! FMU's classical avoidance rule (`avoidance`): the rule, switched on with its parameters, bends the targets the
//! autopilots follow (`classical=colav_classical.json`).
//!
//! A **residual** agent acts on `delta_r_residual` or `delta_s_residual`: it corrects the fin's autopilot
//! instead of replacing it, so that autopilot stays on, and the PID it corrects is the one the gains file beside
//! it names (`LABEL=GAINS.json+RESIDUAL.json`; without one, the paper's gains). A fin cannot be both driven and
//! corrected.
//!
//! An **adaptive PID** file (`adaptive`, `auv-fmu-adaptive-pid`) stands where a gains file would: its base gains
//! fly, rescaled before every step by the estimate of each fin's effectiveness (`adaptive=pid_adaptive.json`, or
//! beneath residual agents).
//!
//! A **potential-field** file (`field`, `auv-fmu-potential-field`) is the second classical avoidance: the master
//! computes the course and elevation targets from the sonar before every step and the autopilots follow them
//! (`field=colav_field.json`, with a gains file beside it if wanted); it needs both fins on their autopilots and
//! may not stand beside the rule. A **detour** file (`auv-fmu-detour`) is the rule with a memory of its detour, flown
//! the same way (`detour=colav_detour.json`); at most one of the three avoidances flies.

use crate::adaptive;
use crate::avoidance;
use crate::detour;
use crate::field;
use crate::gains;
use crate::policy::Policy;
use std::collections::BTreeMap;
use std::path::PathBuf;

pub const PID: &str = "pid";

/// The autopilot switch of each actuator input.
pub const SWITCHES: [(&str, &str); 3] = [
    ("n", "autopilot.surge"),
    ("delta_r", "autopilot.rudder"),
    ("delta_s", "autopilot.elevator"),
];

#[derive(Clone, Debug)]
pub struct Controller {
    pub label: String,
    pub files: Vec<PathBuf>,
    pub policies: Vec<Policy>,
    /// Autopilot gains that replace the FMU's defaults (empty: the FMU's, the paper's).
    pub gains: BTreeMap<String, f64>,
    /// The avoidance rule's parameters, flown with the rule on (empty: the rule off, as the FMU's default).
    pub avoidance: BTreeMap<String, f64>,
    /// The adaptation of an adaptive PID file (its base gains are in `gains`).
    pub adaptive: Option<adaptive::Settings>,
    /// The potential field's parameters, flown through the autopilots' setpoints (None: no field).
    pub field: Option<BTreeMap<String, f64>>,
    /// The rule with a memory, flown through the autopilots' setpoints (None: none).
    pub detour: Option<BTreeMap<String, f64>>,
    /// The FMU each parameter file (gains, the avoidance rule) was made for: (what, file, its `description.fmu_guid`),
    /// for the files that name one; [`Controller::check_fmu`] refuses another FMU's, as it does an agent's.
    pub stamps: Vec<(&'static str, PathBuf, String)>,
}

/// The agent that corrects the FMU's avoidance rule (`auv_fmu_gym.basics.agents`): flown only with the rule on.
pub const AVOIDANCE_RESIDUAL: &str = "ResidualColav";

/// The residual inputs and the actuator each corrects.
pub const RESIDUALS: [(&str, &str); 2] = [
    ("delta_r_residual", "delta_r"),
    ("delta_s_residual", "delta_s"),
];

/// A parsed but not yet loaded SPEC.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Spec {
    pub label: String,
    pub files: Vec<PathBuf>,
}

impl Spec {
    pub fn parse(text: &str) -> Result<Spec, String> {
        let text = text.trim();
        if text == PID {
            return Ok(Spec {
                label: PID.into(),
                files: vec![],
            });
        }
        let Some((label, files)) = text.split_once('=') else {
            return Err(format!(
                "controller {text:?}: expected `pid` or `LABEL=A.json[+B.json]`"
            ));
        };
        let label = label.trim();
        if label.is_empty() || label == PID || label.contains(['+', ',', '"']) {
            return Err(format!(
                "controller {text:?}: the label must be non-empty, not `pid`, without `+`, `,` or quotes"
            ));
        }
        let files: Vec<PathBuf> = files.split('+').map(|f| PathBuf::from(f.trim())).collect();
        if files.iter().any(|f| f.as_os_str().is_empty()) {
            return Err(format!("controller {text:?}: an empty policy file name"));
        }
        // `policies/cross_track.json` names the bundled file when the current folder has none (an installed wheel)
        let files = files
            .into_iter()
            .map(|f| {
                if f.is_relative() && !f.exists() {
                    crate::locate::in_bundle(&f).unwrap_or(f)
                } else {
                    f
                }
            })
            .collect();
        Ok(Spec {
            label: label.into(),
            files,
        })
    }

    pub fn load(&self) -> Result<Controller, String> {
        let mut policies = Vec::new();
        let mut gains = None;
        let mut rule = None;
        let mut adapt: Option<adaptive::Settings> = None;
        let mut potential = None;
        let mut memory = None;
        let mut stamps = Vec::new();
        for f in &self.files {
            let text = std::fs::read_to_string(f).map_err(|e| {
                format!(
                    "controller {:?}: cannot read {}: {e}",
                    self.label,
                    f.display()
                )
            })?;
            let at = (self.label.as_str(), f, text.as_str());
            if avoidance::is_avoidance(&text) {
                parameter_file(
                    &mut rule,
                    avoidance::parse(&text),
                    "avoidance",
                    at,
                    &mut stamps,
                )?;
            } else if field::is_field(&text) {
                let parsed = field::parse(&text);
                parameter_file(&mut potential, parsed, "potential-field", at, &mut stamps)?;
            } else if detour::is_detour(&text) {
                parameter_file(&mut memory, detour::parse(&text), "detour", at, &mut stamps)?;
            } else if adaptive::is_adaptive(&text) {
                parameter_file(
                    &mut adapt,
                    adaptive::parse(&text),
                    "adaptive PID",
                    at,
                    &mut stamps,
                )?;
            } else if gains::is_gains(&text) {
                parameter_file(&mut gains, gains::parse(&text), "gains", at, &mut stamps)?;
            } else {
                policies.push(
                    Policy::parse(&text).map_err(|e| {
                        format!("controller {:?}: {}: {e}", self.label, f.display())
                    })?,
                );
            }
        }
        // actuator -> (agent, whether it corrects the autopilot rather than drives the actuator)
        let mut driver: BTreeMap<&str, (&str, bool)> = BTreeMap::new();
        for p in &policies {
            for a in &p.action_variables {
                let (actuator, residual) = match RESIDUALS.iter().find(|(r, _)| r == a) {
                    Some((_, actuator)) => (*actuator, true),
                    None if SWITCHES.iter().any(|(input, _)| input == a) => (a.as_str(), false),
                    None => {
                        return Err(format!(
                            "controller {:?}: the {} agent drives {a:?}, which is no actuator (n, delta_r, \
                             delta_s) nor a residual (delta_r_residual, delta_s_residual)",
                            self.label, p.agent
                        ))
                    }
                };
                if let Some((other, other_residual)) = driver.insert(actuator, (&p.agent, residual))
                {
                    if !(residual || other_residual) {
                        return Err(format!(
                            "controller {:?}: {actuator} is driven by both the {other} and the {} agent",
                            self.label, p.agent
                        ));
                    }
                    let how = |r: bool| if r { "corrected" } else { "driven" };
                    return Err(format!(
                        "controller {:?}: {actuator} is {} by the {other} agent and {} by the {} agent \
                         (a residual needs the fin's autopilot on)",
                        self.label,
                        how(other_residual),
                        how(residual),
                        p.agent
                    ));
                }
            }
        }
        // A residual on the avoidance rule corrects the rule's fins: flown without the rule, it corrects nothing it
        // was trained on.
        if let Some(p) = policies.iter().find(|p| p.agent == AVOIDANCE_RESIDUAL) {
            if rule.is_none() {
                return Err(format!(
                    "controller {:?}: the {} agent corrects the avoidance rule: give the rule's file beside it \
                     (LABEL=colav_classical.json+AGENT.json)",
                    self.label, p.agent
                ));
            }
        }
        let steering = [
            ("the avoidance rule's", rule.is_some()),
            ("a potential-field file", potential.is_some()),
            ("a detour file", memory.is_some()),
        ];
        let flown: Vec<&str> = steering
            .iter()
            .filter(|(_, on)| *on)
            .map(|(w, _)| *w)
            .collect();
        if flown.len() > 1 {
            return Err(format!(
                "controller {:?}: {} beside {} (two avoidances bend one pair of targets)",
                self.label, flown[1], flown[0]
            ));
        }
        if potential.is_some() || memory.is_some() {
            let what = if potential.is_some() {
                "potential field"
            } else {
                "detour rule"
            };
            let on = autopilots(&policies);
            if let Some(l) = ["rudder", "elevator"]
                .iter()
                .find(|l| !on[&format!("autopilot.{l}")])
            {
                return Err(format!(
                    "controller {:?}: the {what} steers through the {l} autopilot, which an agent drives",
                    self.label
                ));
            }
        }
        if let Some(a) = &adapt {
            if gains.is_some() {
                return Err(format!(
                    "controller {:?}: a gains file beside an adaptive PID file (which carries its base gains)",
                    self.label
                ));
            }
            gains = Some(a.gains.clone());
            let on = autopilots(&policies);
            if let Some(l) = a.loops.keys().find(|l| !on[&format!("autopilot.{l}")]) {
                return Err(format!(
                    "controller {:?}: the adaptive PID adapts the {l} loop, which an agent drives",
                    self.label
                ));
            }
        }
        Ok(Controller {
            label: self.label.clone(),
            files: self.files.clone(),
            policies,
            gains: gains.unwrap_or_default(),
            avoidance: rule.unwrap_or_default(),
            adaptive: adapt,
            field: potential,
            detour: memory,
            stamps,
        })
    }
}

/// A parameter file of `what` (the avoidance rule, the field, the detour rule, the adaptive PID, gains) read into
/// `slot`, a second one refused, its FMU stamp kept; `at` is the controller's label, the file and its text.
fn parameter_file<T>(
    slot: &mut Option<T>,
    parsed: Result<T, String>,
    what: &'static str,
    (label, file, text): (&str, &PathBuf, &str),
    stamps: &mut Vec<(&'static str, PathBuf, String)>,
) -> Result<(), String> {
    let value = parsed.map_err(|e| format!("controller {label:?}: {}: {e}", file.display()))?;
    if slot.replace(value).is_some() {
        return Err(format!("controller {label:?}: more than one {what} file"));
    }
    stamps.extend(gains::stamp(text).map(|g| (what, file.clone(), g)));
    Ok(())
}

impl Controller {
    pub fn pid() -> Controller {
        Controller {
            label: PID.into(),
            files: vec![],
            policies: vec![],
            gains: BTreeMap::new(),
            avoidance: BTreeMap::new(),
            adaptive: None,
            field: None,
            detour: None,
            stamps: vec![],
        }
    }

    /// The autopilot switches: an actuator that an agent drives is taken off its autopilot (one that a residual
    /// agent corrects keeps it: the residual inputs act on top of it).
    pub fn autopilots(&self) -> BTreeMap<String, bool> {
        autopilots(&self.policies)
    }

    /// Refuses agents exported for another FMU than the one with `guid`, and parameter files made for another
    /// (a file that names no FMU is taken as it is).
    pub fn check_fmu(&self, guid: &str) -> Result<(), String> {
        if let Some(p) = self.policies.iter().find(|p| p.guid != guid) {
            return Err(format!(
                "controller {:?}: its {} agent was exported for the FMU {}, not {guid}",
                self.label, p.agent, p.guid
            ));
        }
        match self.stamps.iter().find(|(_, _, g)| g != guid) {
            Some((what, file, g)) => Err(format!(
                "controller {:?}: its {what} file {} was made for the FMU {g}, not {guid} \
                 (auv-fmu-gym restamp moves it, with the evidence that its rows are unchanged)",
                self.label,
                file.display()
            )),
            None => Ok(()),
        }
    }

    /// What flies: "CrossTrack agent + VerticalTrack agent + PI surge"; a control-law file is a "law" where a
    /// network is an "agent" ("CrossTrack law + VerticalTrack law + PI surge", "ResidualRudder residual law").
    pub fn description(&self) -> String {
        let mut parts: Vec<String> = self
            .policies
            .iter()
            .map(|p| {
                let residual = p
                    .action_variables
                    .iter()
                    .any(|a| RESIDUALS.iter().any(|(r, _)| r == a));
                // A control law flies where an agent would, and is named as what it is.
                let what = if p.is_law() { "law" } else { "agent" };
                if residual {
                    format!("{} residual {what}", p.agent)
                } else {
                    format!("{} {what}", p.agent)
                }
            })
            .collect();
        let on = self.autopilots();
        for ((_, switch), name) in SWITCHES
            .iter()
            .zip(["PI surge", "PID rudder", "PID elevator"])
        {
            if on[*switch] {
                parts.push(name.into());
            }
        }
        let mut text = parts.join(" + ");
        if self.adaptive.is_some() {
            text.push_str(" (adaptive gains)");
        } else if !self.gains.is_empty() {
            text.push_str(" (tuned gains)");
        }
        if !self.avoidance.is_empty() {
            text.push_str(" + avoidance rule");
        }
        if self.field.is_some() {
            text.push_str(" + potential field");
        }
        if self.detour.is_some() {
            text.push_str(" + detour rule");
        }
        text
    }
}

/// The autopilot switches with `policies` flying: off where an agent drives the actuator.
fn autopilots(policies: &[Policy]) -> BTreeMap<String, bool> {
    SWITCHES
        .iter()
        .map(|(input, switch)| {
            let driven = policies
                .iter()
                .any(|p| p.action_variables.iter().any(|a| a == input));
            (switch.to_string(), !driven)
        })
        .collect()
}

/// The controllers of `specs` (the grammar of [`Spec`]), loaded; two with one label are refused.
pub fn load_all(specs: &[String]) -> Result<Vec<Controller>, String> {
    let list: Vec<Controller> = specs
        .iter()
        .map(|s| Spec::parse(s).and_then(|spec| spec.load()))
        .collect::<Result<_, _>>()?;
    for (i, c) in list.iter().enumerate() {
        if list[..i].iter().any(|d| d.label == c.label) {
            return Err(format!("two controllers are labelled {:?}", c.label));
        }
    }
    Ok(list)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_grammar() {
        assert_eq!(Spec::parse("pid").unwrap().files.len(), 0);
        let s = Spec::parse("pair=policies/a.json+policies/b.json").unwrap();
        assert_eq!(s.label, "pair");
        assert_eq!(
            s.files,
            [
                PathBuf::from("policies/a.json"),
                PathBuf::from("policies/b.json")
            ]
        );
        for bad in [
            "",
            "agents",
            "=a.json",
            "pid=a.json",
            "x=a.json+",
            "a+b=c.json",
        ] {
            let err = Spec::parse(bad).unwrap_err();
            assert!(err.starts_with("controller"), "{err}");
        }
    }

    #[test]
    fn the_pid_keeps_every_autopilot() {
        assert!(Controller::pid().autopilots().values().all(|on| *on));
        assert_eq!(
            Controller::pid().description(),
            "PI surge + PID rudder + PID elevator"
        );
    }
    /// A control-law file of one law for `agent`, driving `action` from the observation `x`.
    fn law(agent: &str, action: &str, text: &str) -> Policy {
        Policy::parse(&format!(
            r#"{{"format":"auv-fmu-control-law","version":1,"agent":"{agent}","fmu":{{"guid":"{{g}}"}},
              "observation":{{"variables":["x"]}},"laws":["{text}"],
              "action":{{"variables":["{action}"],"low":[-1.0],"high":[1.0],"scale":[0.5],"offset":[0.0]}}}}"#
        ))
        .unwrap()
    }

    #[test]
    fn a_residual_on_the_avoidance_rule_needs_the_rules_file() {
        let dir = std::env::temp_dir().join(format!("controller-rcolav-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let agent = dir.join("rcolav.json");
        std::fs::write(
            &agent,
            r#"{"format":"auv-fmu-control-law","version":1,"agent":"ResidualColav","fmu":{"guid":"{g}"},
              "observation":{"variables":["x"]},"laws":["x","-x"],
              "action":{"variables":["delta_r_residual","delta_s_residual"],"low":[-1.0,-1.0],"high":[1.0,1.0],
                        "scale":[0.1,0.1],"offset":[0.0,0.0]}}"#,
        )
        .unwrap();
        let rule = dir.join("rule.json");
        std::fs::write(
            &rule,
            r#"{"format": "auv-fmu-avoidance", "version": 1, "parameters": {"avoidance.distance": 20.0,
               "avoidance.margin": 0.5, "avoidance.gain": 0.8}}"#,
        )
        .unwrap();
        let alone = Spec::parse(&format!("r={}", agent.display()))
            .unwrap()
            .load();
        assert!(
            alone.unwrap_err().contains("corrects the avoidance rule"),
            "without the rule"
        );
        let c = Spec::parse(&format!("r={}+{}", rule.display(), agent.display()))
            .unwrap()
            .load()
            .unwrap();
        assert_eq!(c.avoidance["avoidance.gain"], 0.8);
        assert!(c.autopilots().values().all(|on| *on), "both fins corrected");
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_control_law_is_described_as_a_law() {
        let mut c = Controller::pid();
        c.policies = vec![
            law("CrossTrack", "delta_r", "-0.5*x"),
            law("VerticalTrack", "delta_s", "tanh(x)"),
        ];
        assert_eq!(
            c.description(),
            "CrossTrack law + VerticalTrack law + PI surge"
        );
        c.policies = vec![law("ResidualRudder", "delta_r_residual", "x")];
        assert_eq!(
            c.description(),
            "ResidualRudder residual law + PI surge + PID rudder + PID elevator"
        );
        assert!(
            c.autopilots()["autopilot.rudder"],
            "a residual keeps its autopilot"
        );
    }
}

//! A trained agent as an FMI 2.0 and an FMI 3.0 co-simulation FMU (the library exports both APIs; the archive's
//! model description says which one a master uses). One library serves every agent: it reads the exported policy
//! from `resources/policy.json` at `fmi2Instantiate` and derives its variables from it, the same way
//! [`describe`] derives the model description when the FMU is packaged (so the two cannot disagree):
//!
//! - inputs: the observation variables, with the vehicle's names (`obs_ct[1]`, ...), value references 1..;
//! - outputs: the commands (`delta_r`, `delta_s`, `n`), value references 1001.., computed when read from the
//!   inputs set (direct feedthrough, declared in the ModelStructure), so that a master that orders its FMUs
//!   sees no extra delay;
//! - the GUID: a hash of the policy file, so that two agents never share one (libcosim tells FMUs apart by it).
//!
//! A policy with a history (policy format version 3) keeps its past observations and actions in the agent's
//! state, taken in at each `doStep`; saved and serialized states carry it. Without one the agent has no state of
//! its own; saved states still work (masters and RL resets use them).
//!
//! The file may be a control law (`auv-fmu-control-law`, docs/CONTROL-LAWS.md) instead of a network: its formulas
//! compute the outputs from the inputs, with no state, and [`describe`] says so and writes them out.
//!
//! In FMI 3.0 the observation families (`obs_ct[1]`..`obs_ct[16]`) are arrays (`obs_ct`), by the rule of
//! `model_description::fmi3` applied to the 2.0 description [`describe`] writes.

use auv_policy::Policy;
use fmi_slave::{
    Causality, Dependencies, Layout3, Model, Refusal, Spec3, Stepped, Store, Table, Values,
    Variability, Variable,
};
use std::cell::RefCell;
use std::path::PathBuf;
use std::sync::Arc;

pub mod describe;
pub use describe::{describe, Described};

fmi_slave::export_fmi2!(crate::Agent);
fmi_slave::export_fmi3!(crate::Agent);

/// The model identifier (the library's name in `binaries/linux64/`).
pub const MODEL_IDENTIFIER: &str = "auv_agent";
/// Where the packaged FMU holds its policy.
pub const POLICY_RESOURCE: &str = "policy.json";
/// The first value reference of the outputs.
const FIRST_OUTPUT_VR: u32 = 1001;

/// The agent between steps: the past a history policy stacks beside its inputs (empty without a history, whose
/// commands are a function of the inputs alone); part of the saved state, so that a restored agent acts as it
/// did.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Agent {
    past: auv_policy::History,
}

/// The policy of an instance, and its action buffer.
pub struct Context {
    policy: RefCell<Policy>,
    action: RefCell<Vec<f64>>,
    /// A history policy's last action and what it was computed from (the inputs and the past), so that the step
    /// commits the action the master read without evaluating the network again; None before the first.
    computed: RefCell<Option<Computed>>,
    /// The policy file's text, which the FMI 3.0 variables are derived from.
    text: String,
}

/// An action and the inputs and past it was computed from.
struct Computed {
    obs: Vec<f64>,
    past: auv_policy::History,
    action: Vec<f64>,
}

/// The GUID of the agent FMU made from the policy file `text`, so that the same policy always packs to the same
/// GUID and another policy never does.
pub fn guid(text: &str) -> String {
    fmi_slave::guid::name_based(text.as_bytes())
}

/// The agent's variables, in model-description order: the observations (inputs), then the commands (outputs).
pub fn variables(policy: &Policy) -> Vec<Variable> {
    let n_obs = policy.observation_variables.len();
    let input = |(i, name): (usize, &String)| Variable {
        name: name.clone(),
        vr: i as u32 + 1,
        store: Store::Real,
        index: i,
        causality: Causality::Input,
        variability: Variability::Continuous,
        min: None,
        max: None,
    };
    let output = |(i, name): (usize, &String)| Variable {
        name: name.clone(),
        vr: FIRST_OUTPUT_VR + i as u32,
        store: Store::Real,
        index: n_obs + i,
        causality: Causality::Output,
        variability: Variability::Continuous,
        min: None,
        max: None,
    };
    let inputs = policy.observation_variables.iter().enumerate().map(input);
    inputs
        .chain(policy.action_variables.iter().enumerate().map(output))
        .collect()
}

/// The policy file behind a `file:` resource location (`file:///abs/path/resources` or `file:/abs/path/...`,
/// percent-escapes decoded).
pub fn policy_path(resource_location: &str) -> Result<PathBuf, String> {
    let rest = resource_location
        .strip_prefix("file://")
        .or_else(|| resource_location.strip_prefix("file:"))
        .ok_or_else(|| format!("the resource location {resource_location:?} is not a file: URI"))?;
    // `file://localhost/path` and `file:///path` name the same file.
    let rest = rest.strip_prefix("localhost").unwrap_or(rest);
    let mut bytes = Vec::with_capacity(rest.len());
    let mut it = rest.bytes();
    while let Some(b) = it.next() {
        if b == b'%' {
            let hex: Vec<u8> = it.by_ref().take(2).collect();
            let text = std::str::from_utf8(&hex).unwrap_or("");
            let v = u8::from_str_radix(text, 16).map_err(|_| {
                format!("the resource location {resource_location:?} has a bad escape %{text}")
            })?;
            bytes.push(v);
        } else {
            bytes.push(b);
        }
    }
    let path = String::from_utf8(bytes)
        .map_err(|_| format!("the resource location {resource_location:?} is not UTF-8"))?;
    Ok(PathBuf::from(path).join(POLICY_RESOURCE))
}

/// The policy and the table of an agent FMU, from the policy file's text.
pub fn load(text: &str) -> Result<(Policy, Arc<Table>), String> {
    let policy = Policy::parse(text)?;
    let vars = variables(&policy);
    let start = Values {
        real: vec![0.0; vars.len()],
        ..Values::default()
    };
    let table = Table::new(&guid(text), MODEL_IDENTIFIER, *b"AUVAGENT", vars, start)?;
    Ok((policy, Arc::new(table)))
}

impl Model for Agent {
    type Context = Context;
    const DIRECT_FEEDTHROUGH: bool = true;

    fn instantiate(resource_location: Option<&str>) -> Result<(Context, Arc<Table>), String> {
        let location = resource_location.ok_or(
            "no resource location: the agent reads its policy from the FMU's resources/policy.json",
        )?;
        let path = policy_path(location)?;
        let text = std::fs::read_to_string(&path)
            .map_err(|e| format!("cannot read the policy {}: {e}", path.display()))?;
        let (policy, table) = load(&text).map_err(|e| format!("{}: {e}", path.display()))?;
        let n_act = policy.action_variables.len();
        Ok((
            Context {
                policy: RefCell::new(policy),
                action: RefCell::new(vec![0.0; n_act]),
                computed: RefCell::new(None),
                text,
            },
            table,
        ))
    }

    fn build(_: &Context, _: &Values, _: f64) -> Result<Agent, String> {
        Ok(Agent {
            past: auv_policy::History::default(),
        })
    }

    fn write_outputs(&self, context: &Context, values: &mut Values) {
        let mut policy = context.policy.borrow_mut();
        let mut action = context.action.borrow_mut();
        let n_obs = policy.observation_variables.len();
        let (obs, commands) = values.real.split_at_mut(n_obs);
        policy.action_with(obs, &self.past, &mut action);
        policy.inputs(&action, commands);
        if policy.history > 1 {
            // kept for the step, in buffers reused from the last time (clone_from keeps their allocations)
            let mut computed = context.computed.borrow_mut();
            let c = computed.get_or_insert_with(|| Computed {
                obs: Vec::new(),
                past: auv_policy::History::default(),
                action: Vec::new(),
            });
            c.obs.clear();
            c.obs.extend_from_slice(obs);
            c.past.clone_from(&self.past);
            c.action.clone_from(&action);
        }
    }

    /// A history policy takes the step's observation and its action into its past: the commands the master read
    /// for this step are those the inputs now held give.
    fn step(
        &mut self,
        context: &Context,
        values: &Values,
        _: f64,
        _: f64,
    ) -> Result<Stepped, Refusal> {
        let mut policy = context.policy.borrow_mut();
        if policy.history > 1 {
            let mut action = context.action.borrow_mut();
            let obs = &values.real[..policy.observation_variables.len()];
            // The action the master read for these inputs and this past, if it read one; else computed now.
            match context.computed.borrow().as_ref() {
                Some(c) if c.obs == obs && c.past == self.past => action.copy_from_slice(&c.action),
                _ => policy.action_with(obs, &self.past, &mut action),
            }
            policy.commit_to(&mut self.past, obs, &action);
        }
        Ok(Stepped::Complete)
    }

    fn fmi3_layout(context: &Context, table: &Table) -> Result<Layout3, String> {
        layout3(&context.text, table)
    }
}

/// The FMI 3.0 variables of the agent for the policy file `text` over its `table`: those of the 3.0 description
/// that `fmi3-description` derives from [`describe`]'s.
pub fn layout3(text: &str, table: &Table) -> Result<Layout3, String> {
    use model_description::fmi3::Declared;
    let md = model_description::parse(&describe(text)?.xml).map_err(|e| e.to_string())?;
    let dep = |d: Declared| match d {
        Declared::NotAnUnknown => Dependencies::NotAnUnknown,
        Declared::All => Dependencies::All,
        Declared::Listed(l) => Dependencies::Listed(l),
    };
    let specs = model_description::fmi3::structure(&md)?
        .into_iter()
        .map(|v| Spec3 {
            vr: v.value_reference,
            elements: v.elements,
            output: dep(v.output),
            initial: dep(v.initial),
        })
        .collect();
    Layout3::new(table, specs)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn resource_locations_are_file_uris() {
        let p = policy_path("file:///tmp/a%20b/resources").unwrap();
        assert_eq!(p, PathBuf::from("/tmp/a b/resources/policy.json"));
        assert_eq!(
            policy_path("file:/x/resources").unwrap(),
            PathBuf::from("/x/resources/policy.json")
        );
        assert_eq!(
            policy_path("file://localhost/x").unwrap(),
            PathBuf::from("/x/policy.json")
        );
        assert!(policy_path("http://x/resources").is_err());
        assert!(policy_path("file:///x%zz").is_err());
    }

    #[test]
    fn the_guid_is_the_policys() {
        assert_eq!(guid("{}"), fmi_slave::guid::name_based(b"{}"));
        assert_ne!(guid("{} "), guid("{}"));
    }
}

//! An exported agent (`auv-fmu-policy` JSON, written by `auv-fmu-gym export`) evaluated in f64: optional
//! observation normalization, dense layers, then PPO's deterministic action (the Gaussian mean) clipped to the
//! action bounds, scaled and offset to the FMU's input units. Version 2 added `action.offset` (every action box is
//! [-1, 1]; the thrust n = (a + 1) / 2 needs scale 0.5 and offset 0.5); version 1 files have no offset (zero).
//!
//! Version 3 adds a **history** (`observation.history.length` k > 1): the network's input is the present
//! observation, the k - 1 before it and the policy's own k last actions (clipped, before scaling), most recent
//! first, `[o_t, o_t-1, .., o_t-k+1, a_t-1, .., a_t-k]`, so that a policy can tell a vehicle from its recent
//! response (how its rates answered its fins). A flight starts with the past observations equal to the first
//! and the past actions zero. The normalization covers the whole input. A [`History`] holds that past; the
//! policy keeps one of its own for [`Policy::action`] and [`Policy::commit`], and an agent FMU keeps its
//! instance's in its saved state ([`Policy::action_with`], [`Policy::commit_to`]).
//!
//! A **control law** (`auv-fmu-control-law` version 1, docs/CONTROL-LAWS.md) is read into the same [`Policy`]:
//! one formula per action ([`law::Law`], in [`Policy::laws`]) takes the network's place, with no normalization
//! and no history; the action is each formula's value on the observation, clipped, scaled and offset as a
//! network's output is. [`Policy::is_law`] tells the two apart.

pub mod law;
pub use law::{Law, LawError};

use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::Path;

pub const FORMAT: &str = "auv-fmu-policy";
/// The newest version this runtime reads; it reads every version from 1.
pub const VERSION: u32 = 3;
/// The format of a control-law file, and the one version of it this runtime reads.
pub const LAW_FORMAT: &str = "auv-fmu-control-law";
pub const LAW_VERSION: u32 = 1;

/// The format and version alone, read first so that a file of another version is named as such.
#[derive(Deserialize)]
struct Header {
    format: String,
    version: u32,
}

#[derive(Deserialize)]
struct Document {
    agent: String,
    fmu: FmuRef,
    observation: Observation,
    layers: Vec<LayerDoc>,
    action: Action,
    #[serde(default)]
    autopilots: BTreeMap<String, bool>,
}

#[derive(Deserialize)]
struct FmuRef {
    guid: String,
}

#[derive(Deserialize)]
struct Observation {
    variables: Vec<String>,
    normalization: Option<Normalization>,
    /// Version 3.
    #[serde(default)]
    history: Option<HistoryDoc>,
}

#[derive(Deserialize)]
struct HistoryDoc {
    length: usize,
}

/// The past a history policy stacks beside the present observation: the k - 1 last observations and the k last
/// actions, most recent first; empty before the flight's first step.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct History {
    pub observations: Vec<f64>,
    pub actions: Vec<f64>,
}

#[derive(Deserialize, Clone, Debug)]
pub struct Normalization {
    pub mean: Vec<f64>,
    pub var: Vec<f64>,
    pub epsilon: f64,
    pub clip: f64,
}

#[derive(Deserialize)]
struct LayerDoc {
    weights: Vec<Vec<f64>>,
    bias: Vec<f64>,
    activation: String,
}

#[derive(Deserialize)]
struct Action {
    variables: Vec<String>,
    low: Vec<f64>,
    high: Vec<f64>,
    scale: Vec<f64>,
    /// Version 2; absent in version 1 (zero).
    #[serde(default)]
    offset: Option<Vec<f64>>,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Activation {
    Tanh,
    Relu,
    Identity,
    Elu,
    LeakyRelu,
}

impl Activation {
    fn parse(name: &str) -> Option<Activation> {
        Some(match name {
            "tanh" => Activation::Tanh,
            "relu" => Activation::Relu,
            "identity" => Activation::Identity,
            "elu" => Activation::Elu,
            "leaky_relu" => Activation::LeakyRelu,
            _ => return None,
        })
    }

    fn apply(self, x: f64) -> f64 {
        match self {
            Activation::Tanh => tanh(x),
            Activation::Relu => x.max(0.0),
            Activation::Identity => x,
            Activation::Elu => {
                if x > 0.0 {
                    x
                } else {
                    x.exp_m1()
                }
            }
            Activation::LeakyRelu => {
                if x > 0.0 {
                    x
                } else {
                    0.01 * x
                }
            }
        }
    }
}

/// One dense layer, weights row-major `[outputs][inputs]` as PyTorch stores them.
#[derive(Clone, Debug)]
pub struct Layer {
    pub inputs: usize,
    pub outputs: usize,
    pub weights: Vec<f64>,
    pub bias: Vec<f64>,
    pub activation: Activation,
}

#[derive(Clone, Debug)]
pub struct Policy {
    pub agent: String,
    pub guid: String,
    pub observation_variables: Vec<String>,
    pub normalization: Option<Normalization>,
    pub layers: Vec<Layer>,
    pub action_variables: Vec<String>,
    pub low: Vec<f64>,
    pub high: Vec<f64>,
    pub scale: Vec<f64>,
    pub offset: Vec<f64>,
    /// The autopilot switches the agent was trained with.
    pub autopilots: BTreeMap<String, bool>,
    /// The observations (the present one included) and the actions the network sees: 1 without a history.
    pub history: usize,
    /// A control law's formulas, one per action variable, in their order (empty for a network, whose `layers`
    /// are then non-empty; a law has no layers, no normalization and a history of 1).
    pub laws: Vec<Law>,
    /// This policy's own past, for [`Policy::action`] and [`Policy::commit`].
    past: History,
    /// Scratch buffers, so that acting allocates nothing (a law's stack is the second).
    scratch: (Vec<f64>, Vec<f64>),
}

impl Policy {
    pub fn load(path: &Path) -> Result<Policy, String> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
        Policy::parse(&text).map_err(|e| format!("{}: {e}", path.display()))
    }

    pub fn parse(text: &str) -> Result<Policy, String> {
        let header: Header =
            serde_json::from_str(text).map_err(|e| format!("not an {FORMAT} file: {e}"))?;
        if header.format == LAW_FORMAT {
            return Policy::parse_law(text, header.version);
        }
        if header.format != FORMAT {
            return Err(format!(
                "format {:?}, expected {FORMAT:?} (or {LAW_FORMAT:?})",
                header.format
            ));
        }
        if !(1..=VERSION).contains(&header.version) {
            return Err(format!(
                "{FORMAT} version {}, this runtime reads versions 1 to {VERSION}",
                header.version
            ));
        }
        let doc: Document =
            serde_json::from_str(text).map_err(|e| format!("not an {FORMAT} file: {e}"))?;
        let n_obs = doc.observation.variables.len();
        if n_obs == 0 {
            return Err("the policy reads no observation".into());
        }
        let n_act = doc.action.variables.len();
        let history = match (&doc.observation.history, header.version) {
            (None, 1 | 2) => 1,
            (None, _) => return Err("version 3 needs observation.history".into()),
            (Some(_), 1 | 2) => {
                return Err("observation.history belongs to version 3, not 1 or 2".into())
            }
            (Some(h), _) if h.length < 2 => {
                return Err(format!(
                    "observation.history.length {}: a history is at least 2 (version 2 has none)",
                    h.length
                ))
            }
            (Some(h), _) => h.length,
        };
        // The network's input: the observations, and with a history the past ones and the past actions.
        let n_input = if history > 1 {
            history * (n_obs + n_act)
        } else {
            n_obs
        };
        if let Some(n) = &doc.observation.normalization {
            if n.mean.len() != n_input || n.var.len() != n_input {
                return Err(format!(
                    "normalization has {} means and {} variances for {n_input} network inputs",
                    n.mean.len(),
                    n.var.len()
                ));
            }
            let positive = |x: f64| x > 0.0 && x.is_finite();
            if !n.var.iter().all(|v| positive(v + n.epsilon)) || !positive(n.clip) {
                return Err("normalization variances + epsilon and clip must be positive".into());
            }
        }
        let mut layers = Vec::with_capacity(doc.layers.len());
        let mut width = n_input;
        for (i, l) in doc.layers.iter().enumerate() {
            let activation = Activation::parse(&l.activation)
                .ok_or_else(|| format!("layer {}: unknown activation {:?}", i + 1, l.activation))?;
            let outputs = l.weights.len();
            if outputs == 0 || l.bias.len() != outputs {
                return Err(format!(
                    "layer {}: {outputs} weight rows and {} biases",
                    i + 1,
                    l.bias.len()
                ));
            }
            if let Some(row) = l.weights.iter().position(|r| r.len() != width) {
                return Err(format!(
                    "layer {}: row {} has {} weights, expected {width}",
                    i + 1,
                    row + 1,
                    l.weights[row].len()
                ));
            }
            let weights: Vec<f64> = l.weights.iter().flatten().copied().collect();
            if weights.iter().chain(&l.bias).any(|w| !w.is_finite()) {
                return Err(format!("layer {}: a weight or bias is not finite", i + 1));
            }
            layers.push(Layer {
                inputs: width,
                outputs,
                weights,
                bias: l.bias.clone(),
                activation,
            });
            width = outputs;
        }
        if layers.is_empty() || width != n_act {
            return Err(format!(
                "the network ends with {width} outputs for {n_act} action variables"
            ));
        }
        let offset = check_action(&doc.action, header.version)?;
        let widest = layers
            .iter()
            .map(|l| l.outputs)
            .max()
            .unwrap_or(0)
            .max(n_input);
        Ok(Policy {
            agent: doc.agent,
            guid: doc.fmu.guid,
            observation_variables: doc.observation.variables,
            normalization: doc.observation.normalization,
            layers,
            action_variables: doc.action.variables,
            low: doc.action.low,
            high: doc.action.high,
            scale: doc.action.scale,
            offset,
            autopilots: doc.autopilots,
            history,
            laws: Vec::new(),
            past: History::default(),
            scratch: (vec![0.0; widest], vec![0.0; widest]),
        })
    }

    /// Whether this is a control law (formulas in [`Policy::laws`]) rather than a network.
    pub fn is_law(&self) -> bool {
        !self.laws.is_empty()
    }

    /// Forgets this policy's own past: a new flight.
    pub fn reset(&mut self) {
        self.past = History::default();
    }

    /// Takes the step from `obs` with `action` into this policy's own past (nothing without a history).
    pub fn commit(&mut self, obs: &[f64], action: &[f64]) {
        let mut past = std::mem::take(&mut self.past);
        self.commit_to(&mut past, obs, action);
        self.past = past;
    }

    /// Takes the step from `obs` with `action` into `past`: the present observation and the action become the
    /// most recent, the oldest drop out (before the first step, the past is the first observation and zero
    /// actions).
    pub fn commit_to(&self, past: &mut History, obs: &[f64], action: &[f64]) {
        let k = self.history;
        if k < 2 {
            return;
        }
        let (n_obs, n_act) = (obs.len(), action.len());
        if past.observations.is_empty() {
            past.observations = obs.repeat(k - 1);
            past.actions = vec![0.0; k * n_act];
        }
        past.observations.rotate_right(n_obs);
        past.observations[..n_obs].copy_from_slice(obs);
        past.actions.rotate_right(n_act);
        past.actions[..n_act].copy_from_slice(action);
    }

    /// The action for `obs` with `past` as the history (as [`Policy::action`] with the policy's own).
    pub fn action_with(&mut self, obs: &[f64], past: &History, out: &mut [f64]) {
        if self.is_law() {
            self.evaluate_laws(obs, out);
            return;
        }
        let n_obs = obs.len();
        let a = &mut self.scratch.0;
        a[..n_obs].copy_from_slice(obs);
        if self.history > 1 {
            let k = self.history;
            let n_act = self.action_variables.len();
            let (older, actions) = a[n_obs..k * (n_obs + n_act)].split_at_mut((k - 1) * n_obs);
            if past.observations.is_empty() {
                for frame in older.chunks_exact_mut(n_obs) {
                    frame.copy_from_slice(obs);
                }
                actions.fill(0.0);
            } else {
                older.copy_from_slice(&past.observations);
                actions.copy_from_slice(&past.actions);
            }
        }
        self.evaluate(out);
    }

    /// The normalized action in the policy's bounds (as SB3's deterministic `predict`), written to `out`.
    pub fn action(&mut self, obs: &[f64], out: &mut [f64]) {
        assert_eq!(
            obs.len(),
            self.observation_variables.len(),
            "observation length"
        );
        assert_eq!(out.len(), self.action_variables.len(), "action length");
        if self.is_law() {
            self.evaluate_laws(obs, out);
            return;
        }
        if self.history > 1 {
            let past = std::mem::take(&mut self.past);
            self.action_with(obs, &past, out);
            self.past = past;
            return;
        }
        self.scratch.0[..obs.len()].copy_from_slice(obs);
        self.evaluate(out);
    }

    /// Each law on `obs`, clipped to the action's bounds (as the network's output is).
    fn evaluate_laws(&mut self, obs: &[f64], out: &mut [f64]) {
        let stack = &mut self.scratch.1;
        for (i, (o, law)) in out.iter_mut().zip(&self.laws).enumerate() {
            *o = law.eval(obs, stack).clamp(self.low[i], self.high[i]);
        }
    }

    /// The network on the input written into the first scratch buffer.
    fn evaluate(&mut self, out: &mut [f64]) {
        let (a, b) = (&mut self.scratch.0, &mut self.scratch.1);
        if let Some(n) = &self.normalization {
            for ((x, mean), var) in a.iter_mut().zip(&n.mean).zip(&n.var) {
                *x = ((*x - mean) / (var + n.epsilon).sqrt()).clamp(-n.clip, n.clip);
            }
        }
        for layer in &self.layers {
            let x = &a[..layer.inputs];
            let rows = layer.weights.chunks_exact(layer.inputs);
            for ((row, bias), y) in rows.zip(&layer.bias).zip(b.iter_mut()) {
                *y = layer.activation.apply(dot(row, x) + bias);
            }
            std::mem::swap(a, b);
        }
        for (i, o) in out.iter_mut().enumerate() {
            *o = a[i].clamp(self.low[i], self.high[i]);
        }
    }

    /// The FMU inputs for an action: `clip(action) * scale + offset`.
    pub fn inputs(&self, action: &[f64], out: &mut [f64]) {
        for (((o, a), s), c) in out
            .iter_mut()
            .zip(action)
            .zip(&self.scale)
            .zip(&self.offset)
        {
            *o = a * s + c;
        }
    }
}

/// The action's bounds, scale and offset checked for a file of `version` (a control law's as version 2's): the
/// offset (zero in version 1).
fn check_action(a: &Action, version: u32) -> Result<Vec<f64>, String> {
    let n_act = a.variables.len();
    if a.low.len() != n_act || a.high.len() != n_act || a.scale.len() != n_act {
        return Err("action low, high and scale must have one entry per action variable".into());
    }
    if !a.low.iter().zip(&a.high).all(|(l, h)| l <= h) {
        return Err("an action's low bound exceeds its high bound".into());
    }
    Ok(match (&a.offset, version) {
        (None, 1) => vec![0.0; n_act],
        (None, _) => return Err("version 2 needs action.offset".into()),
        (Some(_), 1) => return Err("action.offset belongs to version 2, not 1".into()),
        (Some(o), _) if o.len() != n_act || !o.iter().all(|x| x.is_finite()) => {
            return Err("action.offset must have one finite entry per action variable".into())
        }
        (Some(o), _) => o.clone(),
    })
}

/// `tanh` through one `exp` of a non-positive argument (which cannot overflow): tanh|x| = (1 - q) / (1 + q),
/// q = exp(-2|x|). Its absolute error stays below 1e-15 (tested against libm), far inside the exported
/// weights' float32 precision, and it costs a fraction of libm's `tanh`.
fn tanh(x: f64) -> f64 {
    let q = (-2.0 * x.abs()).exp();
    ((1.0 - q) / (1.0 + q)).copysign(x)
}

/// A dot product in four interleaved partial sums, which the compiler can keep in vector registers (a single
/// running sum forces one addition after the other). The order differs from numpy's by rounding only.
fn dot(a: &[f64], b: &[f64]) -> f64 {
    let mut acc = [0.0; 4];
    let (a4, b4) = (a.chunks_exact(4), b.chunks_exact(4));
    let tail: f64 = a4
        .remainder()
        .iter()
        .zip(b4.remainder())
        .map(|(x, y)| x * y)
        .sum();
    for (p, q) in a4.zip(b4) {
        for k in 0..4 {
            acc[k] += p[k] * q[k];
        }
    }
    (acc[0] + acc[1]) + (acc[2] + acc[3]) + tail
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A small network file (law::file's tests tell a law from it).
    pub(crate) const TINY: &str = r#"{"format":"auv-fmu-policy","version":1,"agent":"CrossTrack","fmu":{"guid":"{g}"},
      "observation":{"variables":["a","b"],"normalization":{"mean":[1.0,0.0],"var":[3.0,1.0],"epsilon":1.0,"clip":10.0}},
      "layers":[{"weights":[[1.0,2.0],[0.5,-1.0]],"bias":[0.1,0.0],"activation":"tanh"},
                {"weights":[[2.0,-3.0]],"bias":[0.25],"activation":"identity"}],
      "action":{"variables":["delta_r"],"low":[-1.0],"high":[1.0],"scale":[0.5]},
      "autopilots":{"autopilot.rudder":false}}"#;

    #[test]
    fn evaluates_the_network_as_written() {
        let mut p = Policy::parse(TINY).unwrap();
        // Normalized: ((3 - 1)/2, (0.5 - 0)/sqrt(2)).
        let (x0, x1) = (1.0, 0.5 / 2f64.sqrt());
        let h0 = (x0 + 2.0 * x1 + 0.1f64).tanh();
        let h1 = (0.5 * x0 - x1).tanh();
        let y = (2.0 * h0 - 3.0 * h1 + 0.25f64).clamp(-1.0, 1.0);
        let mut out = [0.0];
        p.action(&[3.0, 0.5], &mut out);
        assert!((out[0] - y).abs() < 1e-15, "{} vs {y}", out[0]);
        let mut input = [0.0];
        p.inputs(&out, &mut input);
        assert_eq!(input[0], out[0] * 0.5);
        assert_eq!(p.autopilots.get("autopilot.rudder"), Some(&false));
        // Clipped to the bounds.
        p.action(&[100.0, -100.0], &mut out);
        assert!(out[0].abs() <= 1.0);
    }

    #[test]
    fn version_2_adds_the_offset_to_the_scaled_action() {
        // The end-to-end thrust: a in [-1, 1] to n = (a + 1) / 2.
        let v2 = TINY
            .replace("\"version\":1", "\"version\":2")
            .replace("\"scale\":[0.5]", "\"scale\":[0.5],\"offset\":[0.5]");
        let p = Policy::parse(&v2).unwrap();
        let mut n = [0.0];
        for (a, want) in [(-1.0, 0.0), (0.0, 0.5), (1.0, 1.0)] {
            p.inputs(&[a], &mut n);
            assert_eq!(n[0], want);
        }
        assert_eq!(
            Policy::parse(TINY).unwrap().offset,
            [0.0],
            "version 1: no offset"
        );
    }

    /// A history of 3 over one observation and one action: the network sees [o_t, o_t-1, o_t-2, a_t-1, a_t-2,
    /// a_t-3]; an identity layer that reads one input at a time shows what it was given.
    fn history_policy(pick: usize) -> Policy {
        let mut row = vec![0.0; 6];
        row[pick] = 1.0;
        let text = format!(
            r#"{{"format":"auv-fmu-policy","version":3,"agent":"CrossTrack","fmu":{{"guid":"{{g}}"}},
              "observation":{{"variables":["a"],"normalization":null,"history":{{"length":3}}}},
              "layers":[{{"weights":[{row:?}],"bias":[0.0],"activation":"identity"}}],
              "action":{{"variables":["delta_r"],"low":[-100.0],"high":[100.0],"scale":[1.0],"offset":[0.0]}}}}"#
        );
        Policy::parse(&text).unwrap()
    }

    #[test]
    fn a_history_stacks_the_past_observations_and_actions_most_recent_first() {
        let seen = |pick: usize| {
            let mut p = history_policy(pick);
            let mut out = [0.0];
            let mut trace = Vec::new();
            for t in 0..4 {
                let obs = [10.0 + t as f64];
                p.action(&obs, &mut out);
                trace.push(out[0]);
                p.commit(&obs, &[-(t as f64) - 1.0]); // the action taken: -1, -2, ...
            }
            trace
        };
        assert_eq!(seen(0), [10.0, 11.0, 12.0, 13.0]); // o_t
        assert_eq!(seen(1), [10.0, 10.0, 11.0, 12.0]); // o_t-1: the first observation before there was one
        assert_eq!(seen(2), [10.0, 10.0, 10.0, 11.0]); // o_t-2
        assert_eq!(seen(3), [0.0, -1.0, -2.0, -3.0]); // a_t-1: zero before the first action
        assert_eq!(seen(5), [0.0, 0.0, 0.0, -1.0]); // a_t-3
                                                    // An external past (an agent FMU's saved state) gives what the policy's own gives; reset forgets.
        let mut p = history_policy(2);
        let mut past = History::default();
        let mut out = [0.0];
        for t in 0..3 {
            let obs = [10.0 + t as f64];
            p.action_with(&obs, &past, &mut out);
            p.commit_to(&mut past, &obs, &[0.0]);
        }
        assert_eq!(out[0], 10.0);
        assert_eq!(past.observations, [12.0, 11.0]);
        p.commit(&[5.0], &[0.0]);
        p.reset();
        p.action(&[7.0], &mut out);
        assert_eq!(out[0], 7.0);
    }

    #[test]
    fn fast_tanh_matches_libm() {
        let mut worst: f64 = 0.0;
        for i in -200_000..=200_000 {
            let x = i as f64 * 1e-4;
            worst = worst.max((tanh(x) - x.tanh()).abs());
        }
        assert!(worst < 1e-15, "worst absolute error {worst:e}");
        assert_eq!(tanh(0.0), 0.0);
        assert_eq!(tanh(1e300), 1.0);
        assert_eq!(tanh(-1e300), -1.0);
        assert!(tanh(f64::NAN).is_nan());
    }

    #[test]
    fn dot_products_of_any_length() {
        for n in 0..11 {
            let a: Vec<f64> = (0..n).map(|i| i as f64 * 0.5 - 1.0).collect();
            let b: Vec<f64> = (0..n).map(|i| 2.0 - i as f64).collect();
            let want: f64 = a.iter().zip(&b).map(|(x, y)| x * y).sum();
            assert!((dot(&a, &b) - want).abs() < 1e-12, "n = {n}");
        }
    }

    #[test]
    fn malformed_files_are_refused_with_the_reason() {
        let cases = [
            (TINY.replace("\"version\":1", "\"version\":4"), "version 4"),
            (
                TINY.replace("\"version\":1", "\"version\":3")
                    .replace("\"scale\":[0.5]", "\"scale\":[0.5],\"offset\":[0.5]"),
                "version 3 needs observation.history",
            ),
            (
                TINY.replace(
                    "\"clip\":10.0}",
                    "\"clip\":10.0},\"history\":{\"length\":2}",
                ),
                "belongs to version 3",
            ),
            (
                TINY.replace("\"version\":1", "\"version\":2"),
                "version 2 needs action.offset",
            ),
            (
                TINY.replace("\"scale\":[0.5]", "\"scale\":[0.5],\"offset\":[0.5]"),
                "belongs to version 2",
            ),
            (
                TINY.replace("\"version\":1", "\"version\":2")
                    .replace("\"scale\":[0.5]", "\"scale\":[0.5],\"offset\":[]"),
                "one finite entry",
            ),
            (TINY.replace("auv-fmu-policy", "other"), "format \"other\""),
            (TINY.replace("[0.5,-1.0]", "[0.5]"), "row 2 has 1 weights"),
            (TINY.replace("\"tanh\"", "\"swish\""), "unknown activation"),
            (
                TINY.replace("\"var\":[3.0,1.0]", "\"var\":[3.0]"),
                "normalization",
            ),
            (TINY.replace("\"low\":[-1.0]", "\"low\":[2.0]"), "low bound"),
            ("{".to_string(), "not an auv-fmu-policy file"),
        ];
        for (text, want) in cases {
            let err = Policy::parse(&text).unwrap_err();
            assert!(err.contains(want), "{want}: {err}");
        }
    }
}

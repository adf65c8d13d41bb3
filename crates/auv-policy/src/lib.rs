//! An exported agent (`auv-fmu-policy` JSON, written by `auv-fmu-gym export`) evaluated in f64: optional
//! observation normalization, dense layers, then PPO's deterministic action (the Gaussian mean) clipped to the
//! action bounds, scaled and offset to the FMU's input units. Version 2 added `action.offset` (every action box is
//! [-1, 1]; the thrust n = (a + 1) / 2 needs scale 0.5 and offset 0.5); version 1 files have no offset (zero).

use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::Path;

pub const FORMAT: &str = "auv-fmu-policy";
/// The newest version this runtime reads; it reads every version from 1.
pub const VERSION: u32 = 2;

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
    /// Scratch buffers, so that acting allocates nothing.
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
        if header.format != FORMAT {
            return Err(format!("format {:?}, expected {FORMAT:?}", header.format));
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
        if let Some(n) = &doc.observation.normalization {
            if n.mean.len() != n_obs || n.var.len() != n_obs {
                return Err(format!(
                    "normalization has {} means and {} variances for {n_obs} observations",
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
        let mut width = n_obs;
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
        let n_act = doc.action.variables.len();
        if layers.is_empty() || width != n_act {
            return Err(format!(
                "the network ends with {width} outputs for {n_act} action variables"
            ));
        }
        let a = &doc.action;
        if a.low.len() != n_act || a.high.len() != n_act || a.scale.len() != n_act {
            return Err(
                "action low, high and scale must have one entry per action variable".into(),
            );
        }
        if !a.low.iter().zip(&a.high).all(|(l, h)| l <= h) {
            return Err("an action's low bound exceeds its high bound".into());
        }
        let offset = match (&a.offset, header.version) {
            (None, 1) => vec![0.0; n_act],
            (None, _) => return Err("version 2 needs action.offset".into()),
            (Some(_), 1) => return Err("action.offset belongs to version 2, not 1".into()),
            (Some(o), _) if o.len() != n_act || !o.iter().all(|x| x.is_finite()) => {
                return Err("action.offset must have one finite entry per action variable".into())
            }
            (Some(o), _) => o.clone(),
        };
        let widest = layers
            .iter()
            .map(|l| l.outputs)
            .max()
            .unwrap_or(0)
            .max(n_obs);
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
            scratch: (vec![0.0; widest], vec![0.0; widest]),
        })
    }

    /// The normalized action in the policy's bounds (as SB3's deterministic `predict`), written to `out`.
    pub fn action(&mut self, obs: &[f64], out: &mut [f64]) {
        assert_eq!(
            obs.len(),
            self.observation_variables.len(),
            "observation length"
        );
        assert_eq!(out.len(), self.action_variables.len(), "action length");
        let (a, b) = (&mut self.scratch.0, &mut self.scratch.1);
        a[..obs.len()].copy_from_slice(obs);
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

    const TINY: &str = r#"{"format":"auv-fmu-policy","version":1,"agent":"CrossTrack","fmu":{"guid":"{g}"},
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
            (TINY.replace("\"version\":1", "\"version\":3"), "version 3"),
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

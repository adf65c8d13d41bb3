//! The uncertain parts of a scenario (suites file version 2): the vehicle's coefficients, its sensors and its
//! actuators, drawn by the one expansion of a scenario into FMU parameter values.
//!
//! A condition may carry
//! - `vehicle = [{ groups = [..], p = 0.3 }, ..]`: a relative perturbation of named groups of `vehicle.*`
//!   coefficients (the suite's `[SUITE.groups]`): each coefficient multiplied by `exp(U(-ln(1+p), ln(1+p)))`,
//!   independently, or (`common = true`) each group by one common factor; the factor is positive, so a
//!   coefficient keeps its sign and its physical rule (damping stays dissipative). Version 3: `factor = 1.3`
//!   instead of `p` gives the factor (every coefficient of the groups times 1.3; nothing drawn), `factor =
//!   [1.2, 1.4]` draws it log-uniformly in the range (per coefficient, or per group with `common`);
//! - `sensor = { noise = { position = 0.2, .. }, bias = { .. } }` and `actuator = { delay = 1, .. }`: values of
//!   `sensor.*` and `actuator.*` parameters, each a number or a uniform range `[low, high]` (an Integer parameter
//!   draws an integer in `low..=high`); a condition with any sensor setting also draws `sensor.seed`;
//! - `include = ["NAME", ..]`: the vehicle, sensor and actuator settings of earlier conditions of the suite, so
//!   that a combined condition names its parts instead of repeating their numbers.
//!
//! Each kind draws from its own stream of the scenario's seed (`SplitMix64::new(seed, "vehicle")`, `"sensor"`,
//! `"actuator"`): the next scenario's path seed is another seed, so no two scenarios share a stream, and adding
//! noise to a condition does not move its vehicle draws. Every drawn value is written into the scenario's
//! parameters (and so into each result row), so that any FMI tool replays a row from its parameters alone.

use crate::rng::SplitMix64;
use fmi_import::Fmu;
use model_description::{Causality, VarType};
use serde::{Deserialize, Serialize};
use serde_json::Value;
use std::collections::BTreeMap;

/// What a scenario draws: parameter values by name, and each perturbed coefficient's factor.
pub struct Drawn {
    pub values: BTreeMap<String, Value>,
    pub factors: BTreeMap<String, f64>,
}

/// A relative perturbation of named groups of `vehicle.*` coefficients: drawn within `p`, or (version 3) a given
/// `factor`, a number or a log-uniform range.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Perturbation {
    pub groups: Vec<String>,
    /// Each factor lies in [1/(1+p), 1+p], log-uniform.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub p: Option<f64>,
    /// Version 3: the factor itself (every coefficient of the groups times it), or a range [low, high] it is drawn
    /// from log-uniformly: an operational change of the vehicle (a payload, fouling, a damaged fin) rather than
    /// an unknown one.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub factor: Option<Setting>,
    /// One factor per group instead of one per coefficient.
    #[serde(default)]
    pub common: bool,
}

impl Perturbation {
    /// ln of the factor's bounds: [-ln(1+p), ln(1+p)] or [ln low, ln high] (equal for a given factor).
    fn log_bounds(&self) -> (f64, f64) {
        match (self.p, self.factor) {
            (_, Some(Setting::Value(f))) => (f.ln(), f.ln()),
            (_, Some(Setting::Range([a, b]))) => (a.ln(), b.ln()),
            (Some(p), None) => (-(1.0 + p).ln(), (1.0 + p).ln()),
            (None, None) => (0.0, 0.0),
        }
    }
}

/// A parameter's setting: a value, or a uniform range `[low, high]`.
#[derive(Clone, Copy, Debug, Deserialize, Serialize, PartialEq)]
#[serde(untagged)]
pub enum Setting {
    Value(f64),
    Range([f64; 2]),
}

/// The uncertain parts of one condition, with its `include`s resolved.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct Uncertainty {
    pub vehicle: Vec<Perturbation>,
    /// Full parameter names (`sensor.noise.position`), in name order.
    pub sensor: BTreeMap<String, Setting>,
    pub actuator: BTreeMap<String, Setting>,
}

impl Uncertainty {
    pub fn is_empty(&self) -> bool {
        self.vehicle.is_empty() && self.sensor.is_empty() && self.actuator.is_empty()
    }

    /// Parses a condition's `vehicle`, `sensor` and `actuator` values (TOML), checking each against the suite's
    /// `groups`.
    pub fn parse(
        vehicle: Option<toml::Value>,
        sensor: Option<toml::Value>,
        actuator: Option<toml::Value>,
        groups: &BTreeMap<String, Vec<String>>,
    ) -> Result<Uncertainty, String> {
        let vehicle: Vec<Perturbation> = match vehicle {
            None => vec![],
            Some(v) => v
                .try_into()
                .map_err(|e: toml::de::Error| format!("vehicle: {}", e.message()))?,
        };
        for p in &vehicle {
            match (p.p, p.factor) {
                (Some(_), Some(_)) => return Err("vehicle: give p or factor, not both".into()),
                (None, None) => {
                    return Err("vehicle: a perturbation needs p (a spread) or factor".into())
                }
                (Some(v), None) if !(v.is_finite() && v >= 0.0) => {
                    return Err(format!("vehicle: p = {v} must be >= 0"));
                }
                (None, Some(f)) => {
                    let ok = match f {
                        Setting::Value(v) => v.is_finite() && v > 0.0,
                        Setting::Range([a, b]) => {
                            a.is_finite() && b.is_finite() && a > 0.0 && a <= b
                        }
                    };
                    if !ok {
                        return Err(format!(
                            "vehicle: factor {f:?} must be a positive number or a range [low, high] with 0 < low <= high \
                             (a factor keeps each coefficient's sign)"
                        ));
                    }
                }
                _ => {}
            }
            if p.groups.is_empty() {
                return Err("vehicle: a perturbation names no group".into());
            }
            for g in &p.groups {
                if !groups.contains_key(g) {
                    return Err(format!(
                        "vehicle: no group {g:?} in the suite's groups ({})",
                        groups.keys().cloned().collect::<Vec<_>>().join(", ")
                    ));
                }
            }
        }
        let out = Uncertainty {
            vehicle,
            sensor: settings("sensor", sensor)?,
            actuator: settings("actuator", actuator)?,
        };
        out.coefficients(groups)?;
        Ok(out)
    }

    /// Adds `other`'s settings (an included condition's); a setting given twice is refused.
    pub fn include(&mut self, other: &Uncertainty, name: &str) -> Result<(), String> {
        self.vehicle.extend(other.vehicle.iter().cloned());
        for (mine, theirs) in [
            (&mut self.sensor, &other.sensor),
            (&mut self.actuator, &other.actuator),
        ] {
            for (k, v) in theirs {
                if mine.insert(k.clone(), *v).is_some() {
                    return Err(format!("{k} is set here and by the included {name:?}"));
                }
            }
        }
        Ok(())
    }

    /// Refuses a coefficient moved twice (after includes).
    pub fn check(&self, groups: &BTreeMap<String, Vec<String>>) -> Result<(), String> {
        self.coefficients(groups).map(|_| ())
    }

    /// (group, coefficients) of every perturbation, in order; a coefficient moved twice is refused.
    fn coefficients<'a>(
        &self,
        groups: &'a BTreeMap<String, Vec<String>>,
    ) -> Result<Vec<(&Perturbation, &'a [String])>, String> {
        let mut seen = std::collections::BTreeSet::new();
        let mut out = vec![];
        for p in &self.vehicle {
            for g in &p.groups {
                let names = &groups[g];
                for n in names {
                    if !seen.insert(n.as_str()) {
                        return Err(format!("vehicle: vehicle.{n} is perturbed twice"));
                    }
                }
                out.push((p, names.as_slice()));
            }
        }
        Ok(out)
    }

    /// The parameter values of scenario `seed`: the vehicle's coefficients (the FMU's nominal values times the
    /// drawn factors), the sensor and actuator settings, and `sensor.seed` if any sensor is set, with each vehicle
    /// coefficient's factor.
    pub fn draw(
        &self,
        seed: i64,
        groups: &BTreeMap<String, Vec<String>>,
        fmu: &Fmu,
    ) -> Result<Drawn, String> {
        let mut values = BTreeMap::new();
        let mut factors = BTreeMap::new();
        let mut rng = SplitMix64::new(seed as u64, "vehicle");
        for (p, names) in self.coefficients(groups)? {
            let (low, high) = p.log_bounds();
            let mut common = None;
            for n in names {
                let name = format!("vehicle.{n}");
                let nominal = nominal(fmu, &name)?;
                let factor = match (p.common, common) {
                    (true, Some(f)) => f,
                    // A given factor draws nothing (the stream's next draws stay where they were).
                    _ if matches!(p.factor, Some(Setting::Value(_))) => low.exp(),
                    _ => {
                        let f = if p.p.is_some() {
                            // p's form, kept to the bit: exp(ln(1+p) (2u - 1))
                            (high * (2.0 * rng.uniform() - 1.0)).exp()
                        } else {
                            (low + (high - low) * rng.uniform()).exp()
                        };
                        if p.common {
                            common = Some(f);
                        }
                        f
                    }
                };
                values.insert(name.clone(), Value::from(nominal * factor));
                factors.insert(name, factor);
            }
        }
        let mut rng = SplitMix64::new(seed as u64, "sensor");
        if !self.sensor.is_empty() {
            // An Integer of the FMU: the noise stream's seed in 0..2^31.
            values.insert("sensor.seed".into(), Value::from(rng.below(1 << 31) as i64));
        }
        for (name, setting) in &self.sensor {
            values.insert(name.clone(), value(fmu, name, *setting, &mut rng)?);
        }
        let mut rng = SplitMix64::new(seed as u64, "actuator");
        for (name, setting) in &self.actuator {
            values.insert(name.clone(), value(fmu, name, *setting, &mut rng)?);
        }
        Ok(Drawn { values, factors })
    }
}

/// `sensor = { noise = { position = 0.2 } }` as `sensor.noise.position = 0.2`.
fn settings(kind: &str, table: Option<toml::Value>) -> Result<BTreeMap<String, Setting>, String> {
    fn flatten(
        prefix: &str,
        value: toml::Value,
        out: &mut BTreeMap<String, Setting>,
    ) -> Result<(), String> {
        match value {
            toml::Value::Table(t) => {
                for (k, v) in t {
                    flatten(&format!("{prefix}.{k}"), v, out)?;
                }
                Ok(())
            }
            other => {
                let setting: Setting = other
                    .try_into()
                    .map_err(|_| format!("{prefix}: a number or a range [low, high] of numbers"))?;
                let ok = match setting {
                    Setting::Value(v) => v.is_finite(),
                    Setting::Range([a, b]) => a.is_finite() && b.is_finite() && a <= b,
                };
                if !ok {
                    return Err(format!(
                        "{prefix}: finite, and a range's low at most its high"
                    ));
                }
                out.insert(prefix.to_owned(), setting);
                Ok(())
            }
        }
    }
    let mut out = BTreeMap::new();
    match table {
        None => {}
        Some(t @ toml::Value::Table(_)) => flatten(kind, t, &mut out)?,
        Some(_) => return Err(format!("{kind}: a table of settings")),
    }
    Ok(out)
}

/// The FMU's start value of a Real parameter (the nominal vehicle).
fn nominal(fmu: &Fmu, name: &str) -> Result<f64, String> {
    let v = parameter(fmu, name)?;
    if v.var_type != VarType::Real {
        return Err(format!("{name} is not a Real parameter"));
    }
    v.start
        .as_deref()
        .and_then(|s| s.parse::<f64>().ok())
        .ok_or_else(|| format!("{name} has no numeric start value"))
}

fn parameter<'a>(
    fmu: &'a Fmu,
    name: &str,
) -> Result<&'a model_description::ScalarVariable, String> {
    let v = fmu
        .model_description
        .variable(name)
        .ok_or_else(|| format!("the FMU has no variable {name:?}"))?;
    if v.causality != Causality::Parameter {
        return Err(format!("{name} is not a parameter of the FMU"));
    }
    Ok(v)
}

/// A setting's value for the FMU's parameter `name`: Integer parameters take integers (a range draws one in
/// `low..=high`).
fn value(fmu: &Fmu, name: &str, setting: Setting, rng: &mut SplitMix64) -> Result<Value, String> {
    match parameter(fmu, name)?.var_type {
        VarType::Real => Ok(Value::from(match setting {
            Setting::Value(v) => v,
            Setting::Range([a, b]) => a + (b - a) * rng.uniform(),
        })),
        VarType::Integer => {
            let integral = |x: f64| x.fract() == 0.0 && x.abs() < 2f64.powi(31);
            match setting {
                Setting::Value(v) if integral(v) => Ok(Value::from(v as i64)),
                Setting::Range([a, b]) if integral(a) && integral(b) => {
                    let n = (b - a) as usize + 1;
                    Ok(Value::from(a as i64 + rng.below(n) as i64))
                }
                _ => Err(format!("{name} is an Integer parameter: give integers")),
            }
        }
        other => Err(format!(
            "{name} is a {other:?} parameter: only Real and Integer ones are drawn"
        )),
    }
}

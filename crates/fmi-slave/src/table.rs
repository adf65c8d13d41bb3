//! The variable table an FMU is checked against (generated from its model description), and the typed stores
//! of the values.

use super::types::fmi2ValueReference;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Store {
    Real,
    Integer,
    Boolean,
    String,
}

impl Store {
    pub fn name(self) -> &'static str {
        match self {
            Store::Real => "Real",
            Store::Integer => "Integer",
            Store::Boolean => "Boolean",
            Store::String => "String",
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// One variable.
#[derive(Clone, Debug, PartialEq)]
pub struct Variable {
    pub name: String,
    pub vr: fmi2ValueReference,
    pub store: Store,
    /// Position in its store.
    pub index: usize,
    pub causality: Causality,
    pub variability: Variability,
    pub min: Option<f64>,
    pub max: Option<f64>,
}

/// Every variable's current value, by type.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Values {
    pub real: Vec<f64>,
    pub integer: Vec<i32>,
    pub boolean: Vec<bool>,
    pub string: Vec<String>,
}

/// An FMU's variables, GUID and start values.
#[derive(Clone, Debug)]
pub struct Table {
    pub guid: String,
    /// What the FMU calls itself in messages (`auv_fmu`).
    pub model_name: String,
    /// The magic of its serialized states: 8 bytes that tell its states from another FMU's.
    pub state_magic: [u8; 8],
    variables: Vec<Variable>,
    /// Value reference -> row of `variables` (u16::MAX: none), so that every get and set is O(1).
    rows: Vec<u16>,
    pub start: Values,
}

impl Table {
    /// The table of `variables` (any order) with `start` values; the value references must be unique, below
    /// 65535, and every store index inside `start`.
    pub fn new(
        guid: &str,
        model_name: &str,
        state_magic: [u8; 8],
        mut variables: Vec<Variable>,
        start: Values,
    ) -> Result<Table, String> {
        variables.sort_by_key(|v| v.vr);
        if let Some(pair) = variables.windows(2).find(|p| p[0].vr == p[1].vr) {
            return Err(format!(
                "value reference {} is used by {} and {}",
                pair[0].vr, pair[0].name, pair[1].name
            ));
        }
        let max_vr = variables.last().map_or(0, |v| v.vr) as usize;
        if max_vr >= usize::from(u16::MAX) || variables.len() >= usize::from(u16::MAX) {
            return Err("value references must stay below 65535".into());
        }
        for v in &variables {
            let len = match v.store {
                Store::Real => start.real.len(),
                Store::Integer => start.integer.len(),
                Store::Boolean => start.boolean.len(),
                Store::String => start.string.len(),
            };
            if v.index >= len {
                return Err(format!("{}: store index {} out of range", v.name, v.index));
            }
        }
        let mut rows = vec![u16::MAX; max_vr + 1];
        for (row, v) in variables.iter().enumerate() {
            rows[v.vr as usize] = row as u16;
        }
        Ok(Table {
            guid: guid.to_owned(),
            model_name: model_name.to_owned(),
            state_magic,
            variables,
            rows,
            start,
        })
    }

    /// The variables, by value reference.
    pub fn variables(&self) -> &[Variable] {
        &self.variables
    }

    /// The variable with value reference `vr`.
    pub fn lookup(&self, vr: fmi2ValueReference) -> Option<&Variable> {
        let row = *self.rows.get(usize::try_from(vr).ok()?)?;
        self.variables.get(usize::from(row))
    }

    /// The variable called `name`.
    pub fn by_name(&self, name: &str) -> Option<&Variable> {
        self.variables.iter().find(|v| v.name == name)
    }

    /// True when every store of `v` has the size of this table's (a deserialized state must).
    pub fn fits(&self, v: &Values) -> bool {
        let s = &self.start;
        v.real.len() == s.real.len()
            && v.integer.len() == s.integer.len()
            && v.boolean.len() == s.boolean.len()
            && v.string.len() == s.string.len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn var(name: &str, vr: u32, index: usize) -> Variable {
        Variable {
            name: name.into(),
            vr,
            store: Store::Real,
            index,
            causality: Causality::Input,
            variability: Variability::Continuous,
            min: None,
            max: None,
        }
    }

    #[test]
    fn lookup_by_value_reference_and_name() {
        let start = Values {
            real: vec![0.0, 1.0],
            ..Values::default()
        };
        let t = Table::new(
            "{g}",
            "m",
            *b"TESTSTAT",
            vec![var("b", 7, 1), var("a", 2, 0)],
            start,
        )
        .unwrap();
        assert_eq!(t.lookup(7).unwrap().name, "b");
        assert_eq!(t.by_name("a").unwrap().vr, 2);
        assert!(t.lookup(3).is_none() && t.lookup(99_999).is_none());
        assert_eq!(t.variables()[0].name, "a");
    }

    #[test]
    fn bad_tables_are_refused() {
        let start = Values {
            real: vec![0.0],
            ..Values::default()
        };
        let twice = Table::new(
            "{g}",
            "m",
            *b"TESTSTAT",
            vec![var("a", 1, 0), var("b", 1, 0)],
            start.clone(),
        );
        assert!(twice.unwrap_err().contains("used by a and b"));
        let outside = Table::new("{g}", "m", *b"TESTSTAT", vec![var("a", 1, 3)], start);
        assert!(outside.unwrap_err().contains("out of range"));
    }
}

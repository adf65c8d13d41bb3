//! The FMI 3.0 view of a variable table: each 3.0 value reference is a scalar of the table, an array whose
//! elements are scalars of the table (in the 3.0 element order), or the independent variable `time`. The same
//! [`Instance`](crate::instance::Instance) serves both versions: a 3.0 call is turned into the 2.0 value
//! references of its elements, checked and served by the same code.

use super::table::{Causality, Store, Table};

/// A declared dependency list of one unknown (`ModelStructure`), by 3.0 value reference.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Dependencies {
    /// Not listed as this kind of unknown.
    NotAnUnknown,
    /// Listed without a `dependencies` attribute: depends on every known.
    All,
    /// Listed with these (possibly none).
    Listed(Vec<u32>),
}

/// One 3.0 variable as a model declares it.
#[derive(Clone, Debug)]
pub struct Spec3 {
    pub vr: u32,
    /// The table's value references of its elements, in order; empty for the independent variable.
    pub elements: Vec<u32>,
    /// Its dependencies as an output (after initialization) and as an initial unknown.
    pub output: Dependencies,
    pub initial: Dependencies,
}

#[derive(Clone, Debug)]
pub struct Var3 {
    pub vr: u32,
    /// `None` for the independent variable (a Float64).
    pub store: Option<Store>,
    pub elements: Vec<u32>,
    pub causality: Causality,
    pub output: Dependencies,
    pub initial: Dependencies,
}

impl Var3 {
    /// How many values it holds (1 for a scalar and for `time`).
    pub fn len(&self) -> usize {
        self.elements.len().max(1)
    }

    pub fn is_empty(&self) -> bool {
        false
    }

    pub fn is_independent(&self) -> bool {
        self.store.is_none()
    }
}

/// The 3.0 type name of a store.
pub fn type_name(store: Store) -> &'static str {
    match store {
        Store::Real => "Float64",
        Store::Integer => "Int32",
        Store::Boolean => "Boolean",
        Store::String => "String",
    }
}

#[derive(Clone, Debug)]
pub struct Layout3 {
    vars: Vec<Var3>,
    /// 3.0 value reference -> row of `vars` (u32::MAX: none).
    rows: Vec<u32>,
}

/// A 3.0 call's value references turned into the table's: `table_vrs` in order, and where in the values the
/// independent variable's value goes (`time_at`).
#[derive(Default)]
pub struct Expanded {
    pub table_vrs: Vec<u32>,
    pub time_at: Vec<usize>,
}

impl Layout3 {
    /// Every variable of `table` a scalar under its own value reference (a model without arrays), no
    /// independent variable and no declared dependencies.
    pub fn scalars(table: &Table) -> Result<Layout3, String> {
        let specs = table
            .variables()
            .iter()
            .map(|v| Spec3 {
                vr: v.vr,
                elements: vec![v.vr],
                output: Dependencies::NotAnUnknown,
                initial: Dependencies::NotAnUnknown,
            })
            .collect();
        Layout3::new(table, specs)
    }

    /// The layout of `specs` over `table`: every element a variable of the table, of one store per 3.0 variable,
    /// no table variable in two 3.0 variables, the 3.0 value references unique and below 2^24.
    pub fn new(table: &Table, specs: Vec<Spec3>) -> Result<Layout3, String> {
        let mut used = vec![
            false;
            table
                .variables()
                .iter()
                .map(|v| v.vr as usize + 1)
                .max()
                .unwrap_or(0)
        ];
        let mut vars = Vec::with_capacity(specs.len());
        for s in specs {
            let (store, causality) = if s.elements.is_empty() {
                (None, Causality::Independent)
            } else {
                let first = table.lookup(s.elements[0]).ok_or_else(|| {
                    format!(
                        "3.0 value reference {}: element {} is not in the table",
                        s.vr, s.elements[0]
                    )
                })?;
                (Some(first.store), first.causality)
            };
            for e in &s.elements {
                let v = table.lookup(*e).ok_or_else(|| {
                    format!(
                        "3.0 value reference {}: element {e} is not in the table",
                        s.vr
                    )
                })?;
                if Some(v.store) != store || v.causality != causality {
                    return Err(format!(
                        "3.0 value reference {}: {} differs from its first element",
                        s.vr, v.name
                    ));
                }
                if std::mem::replace(&mut used[*e as usize], true) {
                    return Err(format!("{} is in two 3.0 variables", v.name));
                }
            }
            vars.push(Var3 {
                vr: s.vr,
                store,
                elements: s.elements,
                causality,
                output: s.output,
                initial: s.initial,
            });
        }
        vars.sort_by_key(|v| v.vr);
        if let Some(p) = vars.windows(2).find(|p| p[0].vr == p[1].vr) {
            return Err(format!("3.0 value reference {} is used twice", p[0].vr));
        }
        let max = vars.last().map_or(0, |v| v.vr as usize);
        if max >= 1 << 24 {
            return Err("3.0 value references must stay below 2^24".into());
        }
        let mut rows = vec![u32::MAX; max + 1];
        for (i, v) in vars.iter().enumerate() {
            rows[v.vr as usize] = i as u32;
        }
        Ok(Layout3 { vars, rows })
    }

    pub fn variables(&self) -> &[Var3] {
        &self.vars
    }

    pub fn lookup(&self, vr: u32) -> Option<&Var3> {
        let row = *self.rows.get(vr as usize)?;
        self.vars.get(row as usize)
    }

    /// The table's value references behind `vrs` for a call on `store` with `n_values` values: refused for an
    /// unknown value reference, one of another type, and a count of values that is not the elements' count.
    /// `allow_time`: the independent variable may be read (not set).
    pub fn expand(
        &self,
        vrs: &[u32],
        store: Store,
        n_values: usize,
        allow_time: bool,
        into: &mut Expanded,
    ) -> Result<(), String> {
        into.table_vrs.clear();
        into.time_at.clear();
        let mut n = 0usize;
        for vr in vrs {
            let v = self
                .lookup(*vr)
                .ok_or_else(|| format!("unknown value reference {vr}"))?;
            match v.store {
                None if store == Store::Real && allow_time => into.time_at.push(n),
                None if store == Store::Real => {
                    return Err(format!(
                        "value reference {vr} is the independent variable time, which cannot be set"
                    ))
                }
                None => {
                    return Err(format!(
                        "value reference {vr} (time) is a Float64, not a{} {}",
                        if store == Store::Integer { "n" } else { "" },
                        type_name(store)
                    ))
                }
                Some(s) if s != store => {
                    return Err(format!(
                        "value reference {vr} is a{} {}, not a{} {}",
                        if s == Store::Integer { "n" } else { "" },
                        type_name(s),
                        if store == Store::Integer { "n" } else { "" },
                        type_name(store)
                    ))
                }
                Some(_) => into.table_vrs.extend_from_slice(&v.elements),
            }
            n += v.len();
        }
        if n != n_values {
            return Err(format!(
                "nValues is {n_values}, but the {} value references hold {n} values (an array counts its elements)",
                vrs.len()
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::table::{Values, Variability, Variable};

    fn table() -> Table {
        let var = |name: &str, vr, store, index, causality| Variable {
            name: name.into(),
            vr,
            store,
            index,
            causality,
            variability: Variability::Continuous,
            min: None,
            max: None,
        };
        Table::new(
            "{g}",
            "m",
            *b"TESTSTAT",
            vec![
                var("u", 1, Store::Real, 0, Causality::Input),
                var("y[1]", 10, Store::Real, 1, Causality::Output),
                var("y[2]", 11, Store::Real, 2, Causality::Output),
                var("k", 20, Store::Integer, 0, Causality::Parameter),
            ],
            Values {
                real: vec![0.0; 3],
                integer: vec![0],
                ..Values::default()
            },
        )
        .unwrap()
    }

    fn spec(vr: u32, elements: Vec<u32>) -> Spec3 {
        Spec3 {
            vr,
            elements,
            output: Dependencies::NotAnUnknown,
            initial: Dependencies::NotAnUnknown,
        }
    }

    #[test]
    fn arrays_expand_to_their_elements_in_order() {
        let l = Layout3::new(
            &table(),
            vec![
                spec(0, vec![]),
                spec(1, vec![1]),
                spec(10, vec![11, 10]),
                spec(20, vec![20]),
            ],
        )
        .unwrap();
        let mut e = Expanded::default();
        l.expand(&[10, 0, 1], Store::Real, 4, true, &mut e).unwrap();
        assert_eq!(
            (e.table_vrs.clone(), e.time_at.clone()),
            (vec![11, 10, 1], vec![2])
        );
        let err = |vrs: &[u32], store, n, time| {
            l.expand(vrs, store, n, time, &mut Expanded::default())
                .unwrap_err()
        };
        assert!(err(&[10], Store::Real, 1, true).contains("hold 2 values"));
        assert!(err(&[11], Store::Real, 1, true).contains("unknown value reference 11"));
        assert!(err(&[20], Store::Real, 1, true).contains("is an Int32, not a Float64"));
        assert!(err(&[0], Store::Real, 1, false).contains("cannot be set"));
    }

    #[test]
    fn bad_layouts_are_refused() {
        let t = table();
        assert!(Layout3::new(&t, vec![spec(1, vec![1]), spec(2, vec![1])])
            .unwrap_err()
            .contains("two 3.0 variables"));
        assert!(Layout3::new(&t, vec![spec(1, vec![1, 10])])
            .unwrap_err()
            .contains("differs"));
        assert!(Layout3::new(&t, vec![spec(5, vec![99])])
            .unwrap_err()
            .contains("not in the table"));
        assert_eq!(Layout3::scalars(&t).unwrap().variables().len(), 4);
    }
}

//! The model description is the single source of truth: check its structure the way validators do, and
//! more (FMPy's `simulate_fmu` skips the ModelStructure checks).

mod common;

use common::*;
use model_description::{Causality, VarType, Variability};
use std::collections::HashSet;

#[test]
fn every_variable_has_explicit_variability_a_description_and_a_declared_unit() {
    let xml =
        std::fs::read_to_string(root().join("modelDescription/modelDescription.xml")).unwrap();
    let declared = xml.matches("<ScalarVariable ").count();
    assert_eq!(declared, model_description().variables.len());
    assert_eq!(
        declared,
        xml.matches(" variability=\"").count(),
        "every variable states its variability"
    );
    let units: HashSet<&str> = model_description()
        .units
        .iter()
        .map(|u| u.name.as_str())
        .collect();
    for v in &model_description().variables {
        assert!(!v.description.is_empty(), "{} has no description", v.name);
        if let Some(u) = &v.unit {
            assert!(
                units.contains(u.as_str()),
                "{}: unit {u} is not defined",
                v.name
            );
        }
        if let Some(d) = &v.display_unit {
            let unit = model_description()
                .units
                .iter()
                .find(|u| Some(&u.name) == v.unit.as_ref())
                .unwrap_or_else(|| panic!("{}: display unit {d} without a unit", v.name));
            assert!(
                unit.display_units.iter().any(|(n, _)| n == d),
                "{}: unit {} has no display unit {d}",
                v.name,
                unit.name
            );
        }
        // Angles display in degrees (and rates in deg/s) in the tools that honour display units.
        match v.unit.as_deref() {
            Some("rad") => assert_eq!(v.display_unit.as_deref(), Some("deg"), "{}", v.name),
            Some("rad/s") => assert_eq!(v.display_unit.as_deref(), Some("deg/s"), "{}", v.name),
            _ => {}
        }
        if v.var_type == VarType::Real && v.causality != Causality::Parameter {
            assert!(v.unit.is_some(), "{} has no unit", v.name);
        }
        if matches!(
            v.causality,
            Causality::Parameter | Causality::CalculatedParameter
        ) {
            assert!(
                matches!(v.variability, Variability::Fixed | Variability::Tunable),
                "{}: a parameter is fixed or tunable",
                v.name
            );
        }
        if v.causality == Causality::Parameter {
            assert!(
                v.start.is_some(),
                "{}: a parameter needs a start value",
                v.name
            );
        }
    }
}

#[test]
fn model_structure_lists_every_output_and_initial_unknown() {
    let md = model_description();
    let index_of = |causality: &[Causality]| -> Vec<usize> {
        md.variables
            .iter()
            .enumerate()
            .filter(|(_, v)| causality.contains(&v.causality))
            .map(|(i, _)| i + 1)
            .collect()
    };
    let outputs: Vec<usize> = md.outputs.iter().map(|u| u.index).collect();
    assert_eq!(outputs, index_of(&[Causality::Output]));
    for u in &md.outputs {
        assert_eq!(
            u.dependencies,
            Some(vec![]),
            "no output depends directly on an input"
        );
    }
    // FMI 2.0 co-simulation: outputs (initial calculated) and calculated parameters, ascending.
    let initial: Vec<usize> = md.initial_unknowns.iter().map(|u| u.index).collect();
    assert_eq!(
        initial,
        index_of(&[Causality::Output, Causality::CalculatedParameter])
    );
    for u in &md.initial_unknowns {
        assert!(
            u.dependencies.is_none(),
            "initial unknowns depend on all knowns"
        );
    }
}

const INPUTS: [&str; 9] = [
    "n",
    "delta_r",
    "delta_s",
    "current_north",
    "current_east",
    "current_down",
    "u_d_cmd",
    "chi_d_cmd",
    "upsilon_d_cmd",
];

#[test]
fn interface_names_are_the_specified_ones() {
    let md = model_description();
    let mut names: Vec<String> = INPUTS
        .iter()
        .chain(&[
            "rudder",
            "elevator",
            "n_cmd",
            "delta_r_cmd",
            "delta_s_cmd",
            "current_total_north",
            "current_total_east",
            "current_total_down",
            "s",
            "e",
            "h",
            "chi",
            "upsilon",
            "chi_d",
            "upsilon_d",
            "segment",
            "path_complete",
            "integrator",
            "internal_step",
            "waypoints",
            "path_seed",
            "n_waypoints",
            "path",
            "start.align_to_path",
            "fin_time_constant",
            "current.model",
            "current.seed",
            "current.V_min",
            "current.V_max",
            "current.mu",
            "current.V0",
            "current.alpha",
            "current.beta",
            "current.randomize",
            "lookahead",
            "u_d",
            "autopilot.surge",
            "autopilot.rudder",
            "autopilot.elevator",
            "autopilot.rudder_kp",
            "setpoint.surge_external",
            "setpoint.course_external",
            "setpoint.elevation_external",
        ])
        .map(|s| s.to_string())
        .collect();
    for s in STATE {
        names.push(s.into());
        names.push(format!("start.{s}"));
    }
    for (base, n) in [("obs_e2e", 11), ("obs_ct", 16), ("obs_vt", 16)] {
        for i in 1..=n {
            names.push(format!("{base}[{i}]"));
        }
    }
    for name in &names {
        assert!(md.variable(name).is_some(), "missing {name}");
    }
    for input in INPUTS {
        let v = md.variable(input).unwrap();
        assert_eq!(
            (v.causality, v.variability, v.start.as_deref()),
            (Causality::Input, Variability::Continuous, Some("0"))
        );
    }
    // Choices are Integers (libcosim ignores Enumerations) whose description lists the items, with the bounds of
    // the items; the names are those the Python driver and the runtime accept.
    for (name, items) in [
        ("integrator", vec![(1, "rk4"), (2, "euler")]),
        (
            "current.model",
            vec![(1, "input_only"), (2, "gauss_markov"), (3, "constant")],
        ),
    ] {
        let v = md.variable(name).unwrap();
        assert_eq!(v.var_type, VarType::Integer, "{name}");
        let parsed: Vec<(i32, String)> = v
            .choices()
            .unwrap()
            .unwrap()
            .into_iter()
            .map(|c| (c.value, c.name))
            .collect();
        let want: Vec<(i32, String)> = items.iter().map(|(v, n)| (*v, n.to_string())).collect();
        assert_eq!(parsed, want, "{name}");
        assert_eq!(v.min.as_deref(), Some("1"));
        assert_eq!(v.max.as_deref(), Some(items.len().to_string().as_str()));
        assert_eq!(v.start.as_deref(), Some("1"));
    }
    assert!(
        md.simple_types.is_empty()
            && md
                .variables
                .iter()
                .all(|v| v.var_type != VarType::Enumeration),
        "no Enumeration variables: libcosim cannot set them"
    );
    for s in ["surge", "course", "elevation"] {
        let v = md.variable(&format!("setpoint.{s}_external")).unwrap();
        assert_eq!(
            (v.var_type, v.causality, v.variability, v.start.as_deref()),
            (
                VarType::Boolean,
                Causality::Parameter,
                Variability::Tunable,
                Some("false")
            )
        );
    }
    assert_eq!(
        md.generation_tool,
        format!("auv-fmu {} (Rust, fmu-pack)", env!("CARGO_PKG_VERSION"))
    );
    let cs = md.co_simulation.as_ref().unwrap();
    for flag in [
        "canHandleVariableCommunicationStepSize",
        "canGetAndSetFMUstate",
        "canSerializeFMUstate",
    ] {
        assert!(cs.flag(flag), "{flag}");
    }
    assert!(!cs.flag("canBeInstantiatedOnlyOncePerProcess"));
    let d = &md.default_experiment;
    let steps = (d.stop_time.unwrap() - d.start_time.unwrap()) / d.step_size.unwrap();
    assert!(steps <= 1000.0, "{steps} output steps");
    // The test path completes at about 107 s on the autopilots (tests/golden): stop soon after, not 40 s beyond.
    let stop = d.stop_time.unwrap();
    assert!((107.0..=115.0).contains(&stop), "stop time {stop}");
    let categories: Vec<&str> = md.log_categories.iter().map(|c| c.name.as_str()).collect();
    // The categories the FMI layer logs under (fmi-slave's unit tests check them against the standard's names).
    assert_eq!(categories, fmi_slave::logging::LOG_CATEGORIES);
}

#[test]
fn every_variable_can_be_read_through_the_c_abi() {
    let md = model_description();
    let mut inst = instance("all");
    assert_eq!(inst.initialize(0.0, None, |_| 0), fmi_import::status::OK);
    for v in &md.variables {
        let code = match v.var_type {
            VarType::Real => inst.get_real(&[v.value_reference], &mut [0.0]),
            VarType::Integer | VarType::Enumeration => {
                inst.get_integer(&[v.value_reference], &mut [0])
            }
            VarType::Boolean => inst.get_boolean(&[v.value_reference], &mut [false]),
            VarType::String => inst.get_string(&[v.value_reference]).0,
        };
        assert_eq!(code, fmi_import::status::OK, "{}", v.name);
    }
    let (_, path) = inst.get_string(&[vr("path")]);
    assert_eq!(
        path[0],
        "0.0,0.0,0.0; 50.0,15.0,5.0; 80.0,5.0,-5.0; 120.0,10.0,0.0; 150.0,0.0,0.0"
    );
    let mut len = [0.0];
    inst.get_real(&[vr("path_length")], &mut len);
    assert!((len[0] - 157.85).abs() < 0.01);
}

//! The vehicle on the generic layer, in safe Rust: refusals, initialization mode, stepping, saved states.

use super::bindings::VEHICLE;
use super::variables::{boolean, real, start_values, string, table, REAL_START};
use super::{Context, Vehicle};
use crate::model::autopilot::TICK;
use crate::model::lauv::{LauvParams, FIELDS};
use crate::model::simulator::{Config, Inputs, Simulator};
use fmi_slave::instance::{Instance, Machine, Snapshot};
use fmi_slave::logging::Logger;
use fmi_slave::state::{deserialize, serialize};
use std::cell::Cell;

mod instance {
    use super::*;

    fn vr(name: &str) -> u32 {
        table().by_name(name).unwrap().vr
    }

    fn in_initialization_mode() -> Instance<Vehicle> {
        let logger = Logger::new(None, std::ptr::null_mut(), "t", false);
        let mut i = Instance::new("t", logger, table(), Context::default());
        i.setup_experiment(0.0, None).unwrap();
        i.enter_initialization_mode().unwrap();
        i
    }

    fn initialized() -> Instance<Vehicle> {
        let mut i = in_initialization_mode();
        i.exit_initialization_mode().unwrap();
        i
    }

    #[test]
    fn noise_and_bias_above_their_bounds_fail_exit_initialization_naming_the_bound() {
        // 1e308 initialized with fmi2OK, read NaN at t = 0 and failed the first step as "model diverged".
        for (name, value, message) in [
            (
                "sensor.noise.position",
                1e308,
                "sensor.noise.position = 1e308 refused: above its bound 1000.0 m (the largest noise intensity of the position group",
            ),
            (
                "sensor.noise.attitude",
                3.2,
                "sensor.noise.attitude = 3.2 refused: above its bound 3.141592653589793 rad",
            ),
            (
                "sensor.noise.velocity",
                10.5,
                "sensor.noise.velocity = 10.5 refused: above its bound 10.0 m/s",
            ),
            (
                "sensor.noise.rate",
                7.0,
                "sensor.noise.rate = 7.0 refused: above its bound 6.283185307179586 rad/s",
            ),
            (
                "sensor.bias.position",
                1e308,
                "sensor.bias.position = 1e308 refused: above its bound 1000.0 m/sqrt(s)",
            ),
            (
                "sensor.bias.attitude",
                4.0,
                "sensor.bias.attitude = 4.0 refused: above its bound 3.141592653589793 rad/sqrt(s)",
            ),
            (
                "sensor.bias.velocity",
                11.0,
                "sensor.bias.velocity = 11.0 refused: above its bound 10.0 m/s/sqrt(s)",
            ),
            (
                "sensor.bias.rate",
                1e10,
                "sensor.bias.rate = 10000000000.0 refused: above its bound 6.283185307179586 rad/s/sqrt(s)",
            ),
        ] {
            let mut i = in_initialization_mode();
            i.set_real(&[vr(name)], &[value]).unwrap();
            let err = i.exit_initialization_mode().unwrap_err();
            assert!(err.contains(message), "{name}: {err}");
            assert_eq!(i.machine(), Machine::InitializationMode);
        }
        // At the bound: taken, and the outputs are finite.
        let mut i = in_initialization_mode();
        i.set_real(
            &[vr("sensor.noise.position"), vr("sensor.bias.rate")],
            &[1e3, std::f64::consts::TAU],
        )
        .unwrap();
        i.exit_initialization_mode().unwrap();
        assert!(i.values().real[real::MEASURED_X].is_finite());
        i.do_step(0.0, 0.1).unwrap();
    }

    #[test]
    fn bad_values_are_refused_and_change_nothing() {
        let mut i = initialized();
        let before = i.values().clone();
        let err = i
            .set_real(&[vr("n"), vr("delta_r")], &[0.5, f64::NAN])
            .unwrap_err();
        assert!(err.contains("delta_r") && err.contains("finite"), "{err}");
        assert_eq!(
            i.values(),
            &before,
            "the valid first value was not applied either"
        );
        let err = i.set_real(&[vr("start.x")], &[1.0]).unwrap_err();
        assert!(err.contains("fixed parameter"), "{err}");
        let err = i.set_integer(&[vr("n")], &[1]).unwrap_err();
        assert!(err.contains("is a Real, not a Integer"), "{err}");
        let err = i.set_real(&[vr("x")], &[1.0]).unwrap_err();
        assert!(err.contains("output"), "{err}");
        let err = i.set_real(&[123_456], &[1.0]).unwrap_err();
        assert!(err.contains("unknown value reference 123456"), "{err}");
        // Tunables may change between steps.
        i.set_real(&[vr("lookahead")], &[5.0]).unwrap();
        assert_eq!(i.values().real[real::LOOKAHEAD], 5.0);
        let err = i.set_real(&[vr("lookahead")], &[0.0]).unwrap_err();
        assert!(err.contains("below its minimum"), "{err}");
    }

    #[test]
    fn malformed_waypoints_fail_exit_initialization_with_the_reason() {
        let mut i = in_initialization_mode();
        i.set_string(&[vr("waypoints")], &["0,0,0; 1,2".into()])
            .unwrap();
        let err = i.exit_initialization_mode().unwrap_err();
        assert!(
            err.contains("waypoints: waypoint 2 (\"1,2\") has 2 coordinates"),
            "{err}"
        );
    }

    #[test]
    fn getters_in_initialization_mode_answer_from_the_parameters_set_so_far() {
        let mut i = in_initialization_mode();
        i.set_boolean(&[vr("start.align_to_path")], &[0]).unwrap();
        i.set_real(&[vr("start.y")], &[2.0]).unwrap();
        i.set_string(&[vr("waypoints")], &["0,0,0; 100,0,0".into()])
            .unwrap();
        let mut out = [0.0; 2];
        i.get_real(&[vr("y"), vr("e")], &mut out).unwrap();
        assert_eq!(out, [2.0, 2.0]);
        let s = i.get_string(&[vr("path")]).unwrap();
        assert_eq!(s[0].to_str().unwrap(), "0.0,0.0,0.0; 100.0,0.0,0.0");
        assert!(!i.values().boolean[boolean::PATH_COMPLETE]);
        assert_eq!(i.values().string[string::WAYPOINTS], "0,0,0; 100,0,0");
    }

    #[test]
    fn every_vehicle_field_is_a_parameter_in_the_tables_order_with_the_papers_value() {
        let t = table();
        let paper = LauvParams::default();
        for (i, f) in FIELDS.iter().enumerate() {
            let v = t.by_name(&format!("vehicle.{}", f.name)).unwrap();
            assert_eq!(v.index, VEHICLE + i, "vehicle.{}", f.name);
            assert_eq!(
                REAL_START[VEHICLE + i],
                (f.get)(&paper),
                "vehicle.{}",
                f.name
            );
        }
        let count = t
            .variables()
            .iter()
            .filter(|v| v.name.starts_with("vehicle."))
            .count();
        // The fields, and the derived terms: weight, buoyancy, 3 + 6 + 4 + 8 + 4 array elements.
        assert_eq!(count, FIELDS.len() + 2 + 25);
    }

    #[test]
    fn the_derived_terms_follow_the_values_set_so_far_in_initialization_mode() {
        let mut i = in_initialization_mode();
        let derived = [
            vr("vehicle.inertia[2]"),
            vr("vehicle.weight"),
            vr("vehicle.added_mass[1]"),
        ];
        let mut out = [0.0; 3];
        i.get_real(&derived, &mut out).unwrap();
        let p = LauvParams::default();
        assert_eq!(out, [p.inertia()[1], p.weight(), p.added_mass()[0]]);
        i.set_real(
            &[vr("vehicle.m"), vr("vehicle.inertia_scale")],
            &[27.0, 2.0],
        )
        .unwrap();
        i.get_real(&derived, &mut out).unwrap();
        let q = LauvParams {
            m: 27.0,
            inertia_scale: 2.0,
            ..LauvParams::default()
        };
        assert_eq!(out, [q.inertia()[1], q.weight(), q.added_mass()[0]]);
        assert_eq!(out[0], 1.5 * 2.0 * p.inertia()[1]);
        assert_eq!(
            i.exit_initialization_mode(),
            Ok(fmi_slave::types::fmi2Status::OK)
        );
        // Fixed after initialization, and not rewritten by a step.
        assert!(i
            .set_real(&[vr("vehicle.m")], &[20.0])
            .unwrap_err()
            .contains("fixed parameter"));
        i.do_step(0.0, 0.1).unwrap();
        assert_eq!(i.values().real[real::VEHICLE_WEIGHT], q.weight());
    }

    #[test]
    fn a_vehicle_that_breaks_a_rule_is_refused_with_the_rule_and_the_values() {
        let mut i = in_initialization_mode();
        let err = i.set_real(&[vr("vehicle.m")], &[-1.0]).unwrap_err();
        assert!(
            err.contains("vehicle.m") && err.contains("below its minimum"),
            "{err}"
        );
        let err = i.set_real(&[vr("vehicle.y_v")], &[5.0]).unwrap_err();
        assert!(err.contains("above its maximum"), "{err}");
        i.set_real(&[vr("vehicle.m")], &[0.0]).unwrap();
        let err = i.exit_initialization_mode().unwrap_err();
        assert_eq!(err, "vehicle.m must be positive and finite, got 0");
        let mut i = in_initialization_mode();
        i.set_real(&[vr("vehicle.diameter"), vr("vehicle.length")], &[1.2, 1.0])
            .unwrap();
        let err = i.exit_initialization_mode().unwrap_err();
        assert!(
            err.contains("vehicle.diameter (1.2) must be below vehicle.length (1)"),
            "{err}"
        );
        let mut i = in_initialization_mode();
        let err = i.set_integer(&[vr("actuator.delay")], &[21]).unwrap_err();
        assert!(
            err.contains("actuator.delay") && err.contains("above its maximum"),
            "{err}"
        );
    }

    /// The status of `fmi2ExitInitializationMode` after `set`, and the warnings it logged (what
    /// `bindings::overridden` says of the values; the Python tests read the same through FMPy's logger).
    fn warnings_at_exit(
        set: impl FnOnce(&mut Instance<Vehicle>),
    ) -> (fmi_slave::types::fmi2Status, Vec<String>) {
        let mut i = in_initialization_mode();
        set(&mut i);
        let found = super::super::bindings::overridden(i.values());
        (i.exit_initialization_mode().unwrap(), found)
    }

    #[test]
    fn a_setting_another_overrides_is_warned_once_at_exit_naming_both() {
        use fmi_slave::types::fmi2Status;
        let (status, found) = warnings_at_exit(|_| {});
        assert_eq!((status, found.len()), (fmi2Status::OK, 0));
        let (status, found) = warnings_at_exit(|i| {
            i.set_real(&[vr("start.psi"), vr("start.theta")], &[0.7, 0.1])
                .unwrap();
            i.set_integer(&[vr("path_seed"), vr("current.seed")], &[4, 9])
                .unwrap();
            i.set_real(&[vr("current.V0")], &[0.3]).unwrap();
            i.set_integer(&[vr("sensor.seed")], &[2]).unwrap();
        });
        assert_eq!(status, fmi2Status::Warning);
        let expect = [
            "start.theta = 0.1 has no effect: start.align_to_path (true)",
            "start.psi = 0.7 has no effect: start.align_to_path (true)",
            "path_seed = 4 has no effect: waypoints is given",
            "current.V0 = 0.3 has no effect: current.model is input_only",
            "current.seed = 9 has no effect: current.model is input_only",
            "sensor.seed = 2 has no effect: every sensor.noise.* and sensor.bias.* is 0",
        ];
        assert_eq!(found.len(), expect.len(), "{found:#?}");
        for e in expect {
            assert!(found.iter().any(|m| m.contains(e)), "{e} not in {found:#?}");
        }
        // With the overriding setting off, the same values are used and nothing is warned.
        let (status, found) = warnings_at_exit(|i| {
            i.set_boolean(&[vr("start.align_to_path")], &[0]).unwrap();
            i.set_real(&[vr("start.psi")], &[0.7]).unwrap();
            i.set_real(&[vr("sensor.noise.position")], &[0.1]).unwrap();
            i.set_integer(&[vr("sensor.seed")], &[2]).unwrap();
        });
        assert_eq!((status, found.len()), (fmi2Status::OK, 0), "{found:#?}");
        // A drawn current overrides its own initial values.
        let (_, found) = warnings_at_exit(|i| {
            i.set_integer(&[vr("current.model")], &[2]).unwrap();
            i.set_boolean(&[vr("current.randomize")], &[1]).unwrap();
            i.set_real(&[vr("current.beta")], &[0.2]).unwrap();
        });
        assert_eq!(found.len(), 1, "{found:#?}");
        assert!(found[0].contains("current.beta = 0.2 has no effect: current.randomize (true)"));
    }

    #[test]
    fn a_residual_on_a_fin_without_its_autopilot_is_ignored_with_one_warning() {
        let mut i = in_initialization_mode();
        i.set_boolean(&[vr("autopilot.rudder")], &[0]).unwrap();
        i.exit_initialization_mode().unwrap();
        i.set_real(&[vr("delta_r_residual")], &[0.1]).unwrap();
        assert_eq!(
            i.do_step(0.0, 0.1),
            Ok(fmi_slave::types::fmi2Status::Warning)
        );
        assert_eq!(
            i.do_step(0.1, 0.1),
            Ok(fmi_slave::types::fmi2Status::OK),
            "once per instance"
        );
        assert_eq!(
            i.values().real[real::DELTA_R_CMD],
            0.0,
            "the rudder follows delta_r = 0"
        );
    }

    #[test]
    fn steps_must_continue_from_the_last_communication_point() {
        let mut i = initialized();
        assert!(i.do_step(0.0, 0.1).is_ok());
        let err = i.do_step(0.0, 0.1).unwrap_err();
        assert!(err.contains("last communication point is t = 0.1"), "{err}");
        assert!(
            i.do_step(0.1 + 1e-12, 0.1).is_ok(),
            "within 1e-9 is the same point"
        );
        assert!(i.do_step(i.time(), 0.0).unwrap_err().contains("positive"));
        assert!(i.do_step(i.time(), -1.0).is_err());
        assert!(i.do_step(i.time(), f64::INFINITY).is_err());
    }

    #[test]
    fn a_diverging_model_is_refused_and_keeps_its_last_good_values() {
        let mut i = in_initialization_mode();
        i.set_boolean(&[vr("start.align_to_path")], &[0]).unwrap();
        i.set_real(&[vr("start.u_r")], &[1e200]).unwrap();
        i.exit_initialization_mode().unwrap();
        let before = i.values().clone();
        let err = i.do_step(0.0, 0.1).unwrap_err();
        assert!(err.contains("diverged"), "{err}");
        assert_eq!(i.values(), &before);
        let err = i.do_step(0.0, 1e6).unwrap_err();
        assert!(err.contains("internal steps"), "{err}");
    }
}

mod state {
    use super::*;

    fn snapshot() -> Snapshot<Vehicle> {
        let mut sim = Simulator::new(Config::default(), 0.0, &Inputs::default()).unwrap();
        for _ in 0..30 {
            sim.step(TICK, &Inputs::default());
        }
        Snapshot {
            machine: Machine::StepComplete,
            values: start_values(),
            model: Some(Vehicle {
                sim,
                path_written: Cell::new(true),
            }),
            start_time: 0.0,
            stop_time: Some(100.0),
            time: 3.0,
            terminated: false,
        }
    }

    /// An instance with every uncertain part on: lags, rate limit, delay, noise and bias.
    fn uncertain() -> Instance<Vehicle> {
        let logger = Logger::new(None, std::ptr::null_mut(), "t", false);
        let mut i = Instance::new("t", logger, table(), Context::default());
        let vr = |name: &str| table().by_name(name).unwrap().vr;
        i.setup_experiment(0.0, None).unwrap();
        i.enter_initialization_mode().unwrap();
        let names = [
            "actuator.thrust_time_constant",
            "actuator.fin_rate_limit",
            "sensor.noise.position",
            "sensor.noise.attitude",
            "sensor.bias.velocity",
            "vehicle.m",
        ];
        i.set_real(&names.map(vr), &[0.8, 0.5, 0.2, 0.01, 0.003, 20.0])
            .unwrap();
        i.set_integer(&[vr("actuator.delay"), vr("sensor.seed")], &[3, 17])
            .unwrap();
        i.exit_initialization_mode().unwrap();
        i
    }

    #[test]
    fn restored_mid_delay_and_mid_lag_a_run_continues_bit_for_bit() {
        let residual = table().by_name("delta_s_residual").unwrap().vr;
        let step = |i: &mut Instance<Vehicle>, k: usize| {
            i.set_real(&[residual], &[0.02 * (k as f64 * 0.3).sin()])
                .unwrap();
            i.do_step(i.time(), TICK).unwrap();
        };
        let mut straight = uncertain();
        let mut saved = uncertain();
        for k in 0..25 {
            step(&mut straight, k);
            step(&mut saved, k);
        }
        // 2.5 s in: commands in the delay line, the thrust and fins on their way, a bias walked.
        let snapshot = saved.snapshot();
        let bytes = serialize(&snapshot, &table()).unwrap();
        for k in 25..60 {
            step(&mut saved, k);
        }
        let mut restored = uncertain();
        restored.restore(&snapshot);
        let mut deserialized = uncertain();
        deserialized.restore(&deserialize::<Vehicle>(&bytes, &table()).unwrap());
        for k in 25..60 {
            step(&mut straight, k);
            step(&mut restored, k);
            step(&mut deserialized, k);
        }
        let bits = |i: &Instance<Vehicle>| {
            i.values()
                .real
                .iter()
                .map(|v| v.to_bits())
                .collect::<Vec<_>>()
        };
        assert_eq!(bits(&restored), bits(&straight));
        assert_eq!(bits(&deserialized), bits(&straight));
        assert_eq!(bits(&saved), bits(&straight));
        // And the parts were at work: the measurement is not the truth, the thrust lags its command.
        let v = &straight.values().real;
        assert_ne!(v[real::MEASURED_X], v[real::X]);
        assert_ne!(v[real::THRUST], v[real::N_CMD]);
    }

    #[test]
    fn round_trip_is_exact() {
        let s = snapshot();
        let bytes = serialize(&s, &table()).unwrap();
        assert_eq!(deserialize::<Vehicle>(&bytes, &table()).unwrap(), s);
    }

    #[test]
    fn truncated_corrupted_and_foreign_buffers_are_refused() {
        let bytes = serialize(&snapshot(), &table()).unwrap();
        for n in [0, 3, 8, 12, 20, bytes.len() / 2, bytes.len() - 1] {
            assert!(
                deserialize::<Vehicle>(&bytes[..n], &table()).is_err(),
                "truncated to {n}"
            );
        }
        for i in (0..bytes.len()).step_by(97) {
            let mut b = bytes.clone();
            b[i] ^= 0x20;
            assert!(
                deserialize::<Vehicle>(&b, &table()).is_err(),
                "flipped byte {i}"
            );
        }
        let mut long = bytes.clone();
        long.push(0);
        assert!(deserialize::<Vehicle>(&long, &table())
            .unwrap_err()
            .contains("unexpected bytes"));
        let mut foreign = bytes.clone();
        let at = 16;
        foreign[at] = b'X';
        assert!(deserialize::<Vehicle>(&foreign, &table())
            .unwrap_err()
            .contains("another model"));
        let mut huge = bytes.clone();
        let len_at = 16 + table().guid.len();
        huge[len_at..len_at + 8].copy_from_slice(&u64::MAX.to_le_bytes());
        assert!(deserialize::<Vehicle>(&huge, &table())
            .unwrap_err()
            .contains("truncated"));
    }
}

//! The vehicle on the generic layer, in safe Rust: refusals, initialization mode, stepping, saved states.

use super::variables::{boolean, real, start_values, string, table};
use super::{Context, Vehicle};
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
            sim.step(0.1, &Inputs::default());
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

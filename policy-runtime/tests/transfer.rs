//! The transfer modes of the closed loop: `ordered` (the default, the runtime's loop as it always was) and
//! `delayed` (a Jacobi master's: the step from t_k applies the command computed from the observation at t_(k-1),
//! the first step the one from t_0), checked against a loop written out here by hand on the FMU's C API.

mod common;

use common::{agent, proportional_rudder, test_path, with_fmu};
use fmi_import::Fmu;
use policy_runtime::closed_loop::{Sample, Transfer, Worker};
use policy_runtime::controller::Controller;
use policy_runtime::runner::fly_all;
use policy_runtime::session::initialize;
use policy_runtime::suite::Scenario;

/// A rudder "agent" proportional to the normalized cross-track and course errors: it steers, and it reacts to
/// every step's observation, so that a delay shows.
fn steering(guid: &str) -> Controller {
    agent("p", proportional_rudder(guid, 3.0, 2.0))
}

/// The delayed loop by hand: x, y, z, e, h after each step.
fn by_hand(fmu: &Fmu, w: &mut Worker, c: &mut Controller, s: &Scenario) -> Vec<[f64; 5]> {
    let mut parameters = s.parameters.clone();
    for (switch, on) in c.autopilots() {
        parameters.insert(switch, on.into());
    }
    initialize(fmu, &mut w.inst, &parameters).unwrap();
    let p = &mut c.policies[0];
    let obs_vrs: Vec<u32> = p
        .observation_variables
        .iter()
        .map(|n| fmu.vr(n).unwrap())
        .collect();
    let rudder = [fmu.vr("delta_r").unwrap()];
    let watched: Vec<u32> = ["x", "y", "z", "e", "h"]
        .iter()
        .map(|n| fmu.vr(n).unwrap())
        .collect();
    let (mut obs, mut action, mut command) = (vec![0.0; obs_vrs.len()], [0.0], [0.0]);
    let mut previous: Option<[f64; 1]> = None;
    let mut rows = Vec::new();
    for k in 0..s.max_steps {
        assert_eq!(w.inst.get_real(&obs_vrs, &mut obs), 0);
        p.action(&obs, &mut action);
        p.inputs(&action, &mut command);
        // The first step applies the command from t_0, every later one the command from the previous point.
        let applied = previous.unwrap_or(command);
        assert_eq!(w.inst.set_real(&rudder, &applied), 0);
        previous = Some(command);
        assert_eq!(w.inst.do_step(k as f64 * s.step, s.step), 0);
        let mut v = [0.0; 5];
        assert_eq!(w.inst.get_real(&watched, &mut v), 0);
        rows.push(v);
    }
    rows
}

fn flown(trace: &[Sample]) -> Vec<[f64; 5]> {
    trace.iter().map(|t| [t.x, t.y, t.z, t.e, t.h]).collect()
}

#[test]
fn ordered_is_the_default_and_delayed_applies_the_previous_command() {
    with_fmu(|fmu, lib| {
        let s = test_path(fmu, lib, 400);
        let mut c = steering(&fmu.model_description.guid);
        let mut w = Worker::new(fmu, lib, "w").unwrap();
        assert_eq!(w.transfer, Transfer::Ordered);
        assert_eq!(Transfer::default(), Transfer::Ordered);
        let mut ordered = Vec::new();
        w.fly(&mut c, &s, Some(&mut ordered)).unwrap();
        w.transfer = Transfer::Delayed;
        let mut delayed = Vec::new();
        let row = w.fly(&mut c, &s, Some(&mut delayed)).unwrap();
        assert!(row.error.is_none() && row.steps == 400, "{row:?}");
        let hand = by_hand(fmu, &mut w, &mut c, &s);
        assert_eq!(
            flown(&delayed),
            hand,
            "bitwise the loop written out by hand"
        );
        // The first step is the same in both modes (the command from t_0), the later ones are not.
        assert_eq!(flown(&ordered)[0], flown(&delayed)[0]);
        let moved = ordered
            .iter()
            .zip(&delayed)
            .map(|(a, b)| (a.e - b.e).abs())
            .fold(0.0, f64::max);
        assert!(
            moved > 1e-4,
            "a one-step delay moves the trajectory ({moved})"
        );
    });
}

#[test]
fn the_mode_changes_nothing_without_an_agent_and_parses_from_its_name() {
    with_fmu(|fmu, lib| {
        let s = vec![test_path(fmu, lib, 300)];
        let pid = [Controller::pid()];
        let a = fly_all(fmu, lib, &pid, &s, 1, Transfer::Ordered).unwrap();
        let b = fly_all(fmu, lib, &pid, &s, 1, Transfer::Delayed).unwrap();
        assert_eq!(
            serde_json::to_string(&a).unwrap(),
            serde_json::to_string(&b).unwrap()
        );
        // an agent's rows in the ordered transfer do not depend on the thread count
        let agent = [steering(&fmu.model_description.guid)];
        let c = fly_all(fmu, lib, &agent, &s, 1, Transfer::Ordered).unwrap();
        let d = fly_all(fmu, lib, &agent, &s, 2, Transfer::Ordered).unwrap();
        assert_eq!(
            serde_json::to_string(&c).unwrap(),
            serde_json::to_string(&d).unwrap()
        );
    });
    assert_eq!("delayed".parse::<Transfer>(), Ok(Transfer::Delayed));
    assert_eq!("ordered".parse::<Transfer>(), Ok(Transfer::Ordered));
    assert!("jacobi"
        .parse::<Transfer>()
        .unwrap_err()
        .contains("ordered or delayed"));
    assert_eq!(Transfer::Delayed.to_string(), "delayed");
}

//! Golden values and physical invariants of the whole model.

use super::actuators::{ActuatorConfig, Commands, FIN_MAX};
use super::autopilot::TICK;
use super::dynamics::{Lauv, State};
use super::gnc::rzyx;
use super::integrator::{Integrator, Plant};
use super::path::Path;
use super::simulator::{Config, Inputs, PathSource, Simulator, StepEnd};
use nalgebra::{Vector2, Vector3, Vector6};
use serde_json::Value;

/// Ideal actuators but for a fin lag of `fin_time_constant` s.
fn lag(fin_time_constant: f64) -> ActuatorConfig {
    ActuatorConfig {
        fin_time_constant,
        ..ActuatorConfig::default()
    }
}

fn golden(name: &str) -> Value {
    let path = format!("{}/tests/golden/{name}", env!("CARGO_MANIFEST_DIR"));
    serde_json::from_str(&std::fs::read_to_string(&path).expect("golden file")).expect("json")
}

fn vec_of(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

fn assert_close(got: &[f64], want: &[f64], tol: f64, what: &str) {
    assert_eq!(got.len(), want.len(), "{what}: length");
    for (i, (g, w)) in got.iter().zip(want).enumerate() {
        assert!(
            (g - w).abs() <= tol,
            "{what}[{i}]: got {g}, want {w} (diff {:e})",
            g - w
        );
    }
}

#[test]
fn golden_state_derivatives_and_euler_steps() {
    let lauv = Lauv::default();
    let cases = golden("dynamics.json");
    let cases = cases["cases"].as_array().unwrap();
    assert!(cases.len() >= 4);
    for (k, case) in cases.iter().enumerate() {
        let x = State::from_column_slice(&vec_of(&case["state"]));
        let tau = Vector3::from_column_slice(&vec_of(&case["tau_in"]));
        let nu_c = Vector6::from_column_slice(&vec_of(&case["nu_c"]));
        let dx = lauv.derivative(&x, &tau, &nu_c);
        assert_close(
            dx.as_slice(),
            &vec_of(&case["state_dot"]),
            1e-9,
            &format!("case {k} state_dot"),
        );

        // The same step through the Euler integrator: thrust as a command, fins with no lag, and the
        // body-frame current given as the NED current that maps onto it.
        let v_ned = rzyx(x[3], x[4], x[5]) * Vector3::new(nu_c[0], nu_c[1], nu_c[2]);
        let mut plant = Plant {
            x,
            fins: Vector2::zeros(),
            thrust: 0.0,
        };
        let cmd = Commands {
            n: tau[0] / lauv.params.thrust_max,
            rudder: tau[1],
            elevator: tau[2],
        };
        plant.step(&lauv, Integrator::Euler, &cmd, &v_ned, 0.1, &lag(0.0));
        assert_close(
            plant.x.as_slice(),
            &vec_of(&case["euler_next"]),
            1e-9,
            &format!("case {k} euler_next"),
        );
    }
}

fn fin_lag_config(integrator: Integrator, h: f64) -> Config {
    let mut config = Config {
        integrator,
        internal_step: h,
        align_to_path: false,
        ..Config::default()
    };
    config.start[6] = 1.0;
    config.tunables.autopilot.surge = false;
    config.tunables.autopilot.rudder = false;
    config.tunables.autopilot.elevator = false;
    config
}

fn fin_lag_command(k: usize) -> Commands {
    let t = (k - 1) as f64 * 0.1;
    Commands {
        n: 0.8,
        rudder: 0.5 * (0.3 * t).cos() * FIN_MAX,
        elevator: -0.3 * FIN_MAX,
    }
}

#[test]
fn golden_fin_lag_trajectory_through_the_simulator() {
    let g = golden("fin_lag_trajectory.json");
    let mut sim = Simulator::new(
        fin_lag_config(Integrator::Euler, 0.1),
        0.0,
        &Inputs::default(),
    )
    .unwrap();
    for step in g["steps"].as_array().unwrap() {
        let k = step["step"].as_u64().unwrap() as usize;
        let want_cmd = vec_of(&step["command"]);
        let cmd = fin_lag_command(k);
        assert_close(
            &[cmd.n, cmd.rudder / FIN_MAX, cmd.elevator / FIN_MAX],
            &want_cmd,
            1e-12,
            "command",
        );
        let inputs = Inputs {
            commands: cmd,
            current: Vector3::zeros(),
            ..Inputs::default()
        };
        assert_eq!(sim.step(TICK, &inputs), StepEnd::Complete);
        let out = sim.outputs();
        assert_close(
            &[out.rudder, out.elevator],
            &vec_of(&step["fins_rad"]),
            1e-9,
            &format!("step {k} fins"),
        );
        assert_close(
            &out.state,
            &vec_of(&step["state"]),
            1e-9,
            &format!("step {k} state"),
        );
    }
}

/// Free run of the bare plant with constant commands.
fn run(integrator: Integrator, h: f64, seconds: f64, cmd: Commands, x0: State) -> Plant {
    let lauv = Lauv::default();
    let mut plant = Plant {
        x: x0,
        fins: Vector2::zeros(),
        thrust: 0.0,
    };
    let steps = (seconds / h).round() as usize;
    for _ in 0..steps {
        plant.step(&lauv, integrator, &cmd, &Vector3::zeros(), h, &lag(0.2));
    }
    plant
}

#[test]
fn at_rest_with_no_input_it_rises_slowly() {
    let p = run(
        Integrator::Rk4,
        0.01,
        20.0,
        Commands::default(),
        State::zeros(),
    );
    assert!(p.x[2] < -0.01 && p.x[2] > -1.0, "z after 20 s: {}", p.x[2]);
    assert!(p.x[8] < 0.0 && p.x[8] > -0.1, "w_r: {}", p.x[8]);
    // Heave couples into pitch (M_w w against z_G W sin(theta)), and the pitched net buoyancy
    // (W - B) sin(theta) pushes gently backwards; nothing excites sway, roll or yaw.
    assert!(p.x[4] < 0.0 && p.x[4] > -0.1, "theta: {}", p.x[4]);
    assert!(p.x[0].abs() < 0.5, "x: {}", p.x[0]);
    assert!(p.x[3].abs() < 1e-9 && p.x[5].abs() < 1e-9 && p.x[1].abs() < 1e-9);
}

#[test]
fn full_thrust_settles_near_1_96_metres_per_second() {
    let full = Commands {
        n: 1.0,
        ..Commands::default()
    };
    let p = run(Integrator::Rk4, 0.01, 60.0, full, State::zeros());
    eprintln!("full thrust, 60 s from rest: u_r = {:.4} m/s", p.x[6]);
    assert!((p.x[6] - 1.96).abs() < 0.01, "u_r = {}", p.x[6]);
    // About 9 N holds 1.5 m/s.
    let mut x0 = State::zeros();
    x0[6] = 1.5;
    let p = run(
        Integrator::Rk4,
        0.01,
        20.0,
        Commands {
            n: 9.0 / 14.0,
            ..Commands::default()
        },
        x0,
    );
    assert!((p.x[6] - 1.5).abs() < 0.01, "u_r = {}", p.x[6]);
}

#[test]
fn positive_rudder_turns_to_port_and_positive_elevator_pitches_down() {
    let mut x0 = State::zeros();
    x0[6] = 1.5;
    let rudder = Commands {
        n: 9.0 / 14.0,
        rudder: 0.2,
        elevator: 0.0,
    };
    let p = run(Integrator::Rk4, 0.01, 2.0, rudder, x0);
    assert!(
        p.x[11] < 0.0 && p.x[5] < 0.0,
        "r = {}, psi = {}",
        p.x[11],
        p.x[5]
    );
    let elevator = Commands {
        n: 9.0 / 14.0,
        rudder: 0.0,
        elevator: 0.2,
    };
    let p = run(Integrator::Rk4, 0.01, 2.0, elevator, x0);
    assert!(
        p.x[10] < 0.0 && p.x[4] < 0.0,
        "q = {}, theta = {}",
        p.x[10],
        p.x[4]
    );
    assert!(p.x[2] > 0.0, "pitching down dives: z = {}", p.x[2]);
}

#[test]
fn rk4_converges_at_fourth_order() {
    let mut x0 = State::zeros();
    x0[6] = 1.2;
    x0[7] = 0.1;
    x0[9] = 0.1;
    let cmd = Commands {
        n: 0.8,
        rudder: 0.3,
        elevator: -0.2,
    };
    let reference = run(Integrator::Rk4, 0.000625, 5.0, cmd, x0);
    let err = |h: f64| (run(Integrator::Rk4, h, 5.0, cmd, x0).x - reference.x).norm();
    let (e1, e2, e3) = (err(0.04), err(0.02), err(0.01));
    let (r1, r2) = (e1 / e2, e2 / e3);
    eprintln!("rk4 error after 5 s: h=0.04 {e1:.3e}, h=0.02 {e2:.3e}, h=0.01 {e3:.3e}; ratios {r1:.2} {r2:.2}");
    assert!(
        (12.0..25.0).contains(&r1) && (12.0..25.0).contains(&r2),
        "error ratios {r1} {r2} ({e1:e} {e2:e} {e3:e})"
    );
    // Euler, for contrast, is first order.
    let ee = |h: f64| (run(Integrator::Euler, h, 5.0, cmd, x0).x - reference.x).norm();
    let r = ee(0.02) / ee(0.01);
    assert!((1.6..2.4).contains(&r), "euler ratio {r}");
}

/// Flies the test path on the autopilots; RMS e, RMS h, steps of 0.1 s to the end.
fn fly_test_path(integrator: Integrator, h: f64, current: Vector3<f64>) -> (f64, f64, usize) {
    let config = Config {
        integrator,
        internal_step: h,
        ..Config::default()
    };
    let inputs = Inputs {
        commands: Commands::default(),
        current,
        ..Inputs::default()
    };
    let mut sim = Simulator::new(config, 0.0, &inputs).unwrap();
    let (mut se, mut sh, mut n) = (0.0, 0.0, 0);
    while !sim.outputs().path_complete && n < 5000 {
        sim.step(TICK, &inputs);
        let g = sim.outputs().guidance;
        se += g.e * g.e;
        sh += g.h * g.h;
        n += 1;
    }
    ((se / n as f64).sqrt(), (sh / n as f64).sqrt(), n)
}

#[test]
fn autopilots_fly_the_test_path() {
    for (integrator, h) in [(Integrator::Rk4, 0.01), (Integrator::Euler, 0.1)] {
        let (e, hh, n) = fly_test_path(integrator, h, Vector3::zeros());
        eprintln!("{integrator:?} h={h}: RMS e {e:.3} m, RMS h {hh:.3} m, {n} steps");
        assert!(e < 0.5 && hh < 0.5, "{integrator:?}: RMS e {e}, h {hh}");
        assert!((1000..1150).contains(&n), "{integrator:?}: {n} steps");
    }
    let test_current =
        super::current::direction(std::f64::consts::FRAC_PI_4, std::f64::consts::PI / 6.0) * 0.75;
    let (e, hh, n) = fly_test_path(Integrator::Rk4, 0.01, test_current);
    eprintln!("Rk4 with the test current: RMS e {e:.3} m, RMS h {hh:.3} m, {n} steps");
    assert!(
        e < 1.5 && hh < 1.0 && n < 2000,
        "with current: RMS e {e}, h {hh}, {n} steps"
    );
}

#[test]
fn results_do_not_depend_on_the_masters_step_size() {
    let config = Config::default();
    let inputs = Inputs::default();
    let mut a = Simulator::new(config.clone(), 0.0, &inputs).unwrap();
    let mut b = Simulator::new(config.clone(), 0.0, &inputs).unwrap();
    let mut c = Simulator::new(config, 0.0, &inputs).unwrap();
    for _ in 0..100 {
        a.step(TICK, &inputs);
        b.step(0.05, &inputs);
        b.step(0.05, &inputs);
    }
    for _ in 0..50 {
        c.step(0.2, &inputs);
    }
    for other in [&b, &c] {
        let (sa, so) = (a.outputs().state, other.outputs().state);
        for i in 0..12 {
            assert!(
                (sa[i] - so[i]).abs() < 1e-9,
                "state {i}: {} vs {}",
                sa[i],
                so[i]
            );
        }
    }
}

#[test]
fn random_path_configuration_and_start_alignment() {
    let config = Config {
        path: PathSource::Random {
            seed: 5,
            n_waypoints: 10,
        },
        ..Config::default()
    };
    let sim = Simulator::new(config, 0.0, &Inputs::default()).unwrap();
    assert_eq!(sim.path(), &Path::random(5, 10));
    let out = sim.outputs();
    assert_eq!(out.state[4], sim.path().elevation(0));
    assert_eq!(out.state[5], sim.path().azimuth(0));
    assert_eq!(out.guidance.segment, 0);
    assert!(!out.path_complete);
}

/// The two integrators at their default settings (euler h = 0.1, rk4 h = 0.01) on the test path with the
/// autopilots: how far apart the trajectories are (documented in docs/INTERFACE.md).
#[test]
fn euler_and_rk4_stay_close_on_the_test_path() {
    let run = |integrator, h| {
        let config = Config {
            integrator,
            internal_step: h,
            ..Config::default()
        };
        let mut sim = Simulator::new(config, 0.0, &Inputs::default()).unwrap();
        (0..1000)
            .map(|_| {
                sim.step(TICK, &Inputs::default());
                sim.outputs()
            })
            .collect::<Vec<_>>()
    };
    let (a, b) = (run(Integrator::Rk4, 0.01), run(Integrator::Euler, 0.1));
    let mut max_pos: f64 = 0.0;
    let mut max_e: f64 = 0.0;
    let mut max_u: f64 = 0.0;
    for (p, q) in a.iter().zip(&b) {
        let d = Vector3::new(
            p.state[0] - q.state[0],
            p.state[1] - q.state[1],
            p.state[2] - q.state[2],
        );
        max_pos = max_pos.max(d.norm());
        max_e = max_e.max(
            (p.guidance.e - q.guidance.e)
                .abs()
                .max((p.guidance.h - q.guidance.h).abs()),
        );
        max_u = max_u.max((p.state[6] - q.state[6]).abs());
    }
    eprintln!("euler(0.1) vs rk4(0.01) over 100 s: max position gap {max_pos:.3} m, max e/h gap {max_e:.3} m, max surge gap {max_u:.4} m/s");
    assert!(
        max_pos < 0.5 && max_e < 0.2 && max_u < 0.03,
        "{max_pos} {max_e} {max_u}"
    );
}

#[test]
fn a_step_that_is_not_a_multiple_ends_with_an_exact_partial_step() {
    let config = fin_lag_config(Integrator::Euler, 0.1);
    let inputs = Inputs {
        commands: fin_lag_command(1),
        current: Vector3::zeros(),
        ..Inputs::default()
    };
    let mut sim = Simulator::new(config.clone(), 0.0, &inputs).unwrap();
    assert_eq!(sim.step(0.25, &inputs), StepEnd::Complete);
    assert_eq!(sim.time(), 0.25);
    // By hand: steps to the ticks at 0.1 and 0.2, then the partial step that ends exactly at 0.25 (0.25 - 0.2 is
    // one ulp below 0.05), each with its own fin filter a = h / (h + T).
    let lauv = Lauv::default();
    let mut plant = Plant {
        x: State::from_column_slice(&config.start),
        fins: Vector2::zeros(),
        thrust: 0.0,
    };
    for h in [0.1, 0.2 - 0.1, 0.25 - 0.2] {
        plant.step(
            &lauv,
            Integrator::Euler,
            &inputs.commands,
            &Vector3::zeros(),
            h,
            &lag(0.2),
        );
    }
    assert_eq!(sim.outputs().state, <[f64; 12]>::from(plant.x));
    assert_eq!(
        [sim.outputs().rudder, sim.outputs().elevator],
        [plant.fins[0], plant.fins[1]]
    );
}

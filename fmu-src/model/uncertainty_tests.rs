//! The uncertain parts through the whole simulator (INTERFACE.md, "Uncertainty"): tests that would catch a wrong
//! sign or a wrong factor in the vehicle's parameters, the sensors, the actuators and the residuals.

use super::actuators::{ActuatorConfig, Commands, FIN_MAX};
use super::autopilot::TICK;
use super::lauv::LauvParams;
use super::sensors::SensorConfig;
use super::simulator::{Config, Inputs, Simulator};

/// Open loop from rest-free cruise: the autopilots off, thrust and fins from `commands`, 1.5 m/s to start.
fn open_loop(vehicle: LauvParams, actuators: ActuatorConfig) -> Config {
    let mut config = Config {
        align_to_path: false,
        vehicle,
        actuators,
        ..Config::default()
    };
    config.start[6] = 1.5;
    let a = &mut config.tunables.autopilot;
    (a.surge, a.rudder, a.elevator) = (false, false, false);
    config
}

fn commands(n: f64, rudder: f64, elevator: f64) -> Inputs {
    Inputs {
        commands: Commands {
            n,
            rudder,
            elevator,
        },
        ..Inputs::default()
    }
}

/// The state after `seconds` of constant commands, stepped at 0.1 s.
fn fly(config: Config, inputs: &Inputs, seconds: f64) -> [f64; 12] {
    let mut sim = Simulator::new(config, 0.0, inputs).unwrap();
    for _ in 0..(seconds / 0.1).round() as usize {
        sim.step(TICK, inputs);
    }
    sim.outputs().state
}

fn scaled(factor: f64, names: &[&str]) -> LauvParams {
    let mut p = LauvParams::default();
    for f in super::lauv::FIELDS
        .iter()
        .filter(|f| names.contains(&f.name))
    {
        let v = (f.get)(&p) * factor;
        (f.set)(&mut p, v);
    }
    p
}

#[test]
fn a_heavier_vehicle_turns_slower_at_first_and_the_munk_moment_turns_it_faster_later() {
    // A rudder step from a straight run: positive rudder turns to port (r < 0). In the first 0.3 s the yaw
    // inertia rules: more mass (and the inertia derived from it), or more inertia alone, a slower yaw rate. Once
    // the vehicle sideslips, the Munk moment (Y_vdot - X_udot) u v, which grows with the added mass, turns it
    // harder: a higher steady yaw rate with more mass or more added mass, none with more inertia alone.
    let turn = commands(9.0 / 14.0, 0.2, 0.0);
    let r = |p: LauvParams, seconds: f64| {
        fly(open_loop(p, ActuatorConfig::default()), &turn, seconds)[11]
    };
    let nominal = LauvParams::default;
    let (r0, r_steady) = (r(nominal(), 0.3), r(nominal(), 10.0));
    assert!(r0 < 0.0 && r_steady < 0.0);
    for group in [&["m"][..], &["inertia_scale"]] {
        let early = r(scaled(1.3, group), 0.3);
        assert!(
            r0 < early && early < 0.0,
            "{group:?}: r after 0.3 s {early} against {r0}"
        );
    }
    for group in [&["m"][..], &["added_mass_scale"]] {
        let steady = r(scaled(1.3, group), 10.0);
        assert!(
            steady < r_steady - 0.02,
            "{group:?}: steady r {steady} against {r_steady}"
        );
    }
    let steady = r(scaled(1.3, &["inertia_scale"]), 10.0);
    assert!(
        (steady - r_steady).abs() < 1e-3,
        "inertia alone: steady r {steady} against {r_steady}"
    );
}

#[test]
fn more_damping_means_a_lower_speed_at_equal_thrust() {
    let ahead = commands(9.0 / 14.0, 0.0, 0.0);
    let nominal = fly(
        open_loop(LauvParams::default(), ActuatorConfig::default()),
        &ahead,
        30.0,
    );
    let damped = fly(
        open_loop(scaled(1.3, &["x_u", "x_uu"]), ActuatorConfig::default()),
        &ahead,
        30.0,
    );
    assert!(
        (nominal[6] - 1.5).abs() < 0.01,
        "nominal u_r {}",
        nominal[6]
    );
    assert!(damped[6] < nominal[6] - 0.1, "damped u_r {}", damped[6]);
    // Less thrust per command: slower too.
    let weak = fly(
        open_loop(scaled(0.7, &["thrust_max"]), ActuatorConfig::default()),
        &ahead,
        30.0,
    );
    assert!(weak[6] < nominal[6] - 0.1, "weak u_r {}", weak[6]);
}

#[test]
fn weaker_fins_turn_slower() {
    let turn = commands(9.0 / 14.0, 0.2, 0.0);
    let nominal = fly(
        open_loop(LauvParams::default(), ActuatorConfig::default()),
        &turn,
        3.0,
    );
    let weak = fly(
        open_loop(scaled(0.7, &["c_lf"]), ActuatorConfig::default()),
        &turn,
        3.0,
    );
    assert!(
        weak[5] > nominal[5] && weak[5] < 0.0,
        "psi weak {} nominal {}",
        weak[5],
        nominal[5]
    );
}

#[test]
fn the_fin_rate_limit_bounds_the_fin_rate_exactly() {
    for fin_time_constant in [0.0, 0.2] {
        let limit = 0.4;
        let config = open_loop(
            LauvParams::default(),
            ActuatorConfig {
                fin_time_constant,
                fin_rate_limit: limit,
                ..ActuatorConfig::default()
            },
        );
        // A step from 0 to the full rudder: without the limit the fin gets there in about a lag's time.
        let inputs = commands(0.6, FIN_MAX, -FIN_MAX);
        let mut sim = Simulator::new(config, 0.0, &inputs).unwrap();
        let (mut last, mut fastest) = (0.0, 0.0_f64);
        for _ in 0..500 {
            sim.step(0.01, &inputs);
            let rudder = sim.outputs().rudder;
            fastest = fastest.max((rudder - last).abs() / 0.01);
            last = rudder;
        }
        assert!(
            fastest <= limit * (1.0 + 1e-9),
            "T = {fin_time_constant}: {fastest} rad/s"
        );
        assert!(
            fastest > limit * 0.999,
            "T = {fin_time_constant}: the limit is reached ({fastest})"
        );
        assert!((last - FIN_MAX).abs() < 1e-6, "the fin arrives: {last}");
    }
}

#[test]
fn the_delay_shifts_the_response_by_exactly_k_ticks() {
    let run = |delay: usize| {
        let config = open_loop(
            LauvParams::default(),
            ActuatorConfig {
                delay,
                ..ActuatorConfig::default()
            },
        );
        let mut sim = Simulator::new(config, 0.0, &commands(0.0, 0.0, 0.0)).unwrap();
        let mut trace = Vec::new();
        for k in 0..60 {
            // A rudder and thrust step at tick 10; the commands change only at the ticks.
            let inputs = if k >= 10 {
                commands(0.7, 0.2, 0.0)
            } else {
                commands(0.0, 0.0, 0.0)
            };
            sim.step(TICK, &inputs);
            let o = sim.outputs();
            trace.push((o.applied, o.rudder, o.state));
        }
        trace
    };
    let now = run(0);
    for k in [1, 3, 7] {
        let later = run(k);
        // The same commands k ticks later, and until then the zero command.
        for i in 0..60 {
            let expected = if i >= k {
                now[i - k].0
            } else {
                Commands::default()
            };
            assert_eq!(later[i].0, expected, "delay {k}, step {i}");
        }
        // The vehicle sees nothing of the step before tick 10 + k, and the fin then moves as without delay.
        assert_eq!(later[9 + k].1, 0.0);
        assert_ne!(later[10 + k].1, 0.0);
        // (to rounding: the internal steps at a later time differ from the earlier ones by ulps)
        let (a, b) = (later[10 + k].1, now[10].1);
        assert!(
            (a - b).abs() < 1e-14,
            "delay {k}: the first response {a} against {b}"
        );
    }
}

#[test]
fn the_thrust_lag_slows_the_thrust_and_the_speed() {
    let t = 2.0;
    let config = |thrust_time_constant| {
        let mut c = open_loop(
            LauvParams::default(),
            ActuatorConfig {
                thrust_time_constant,
                ..ActuatorConfig::default()
            },
        );
        c.start[6] = 0.0;
        c
    };
    let inputs = commands(1.0, 0.0, 0.0);
    let mut lagged = Simulator::new(config(t), 0.0, &inputs).unwrap();
    let mut ideal = Simulator::new(config(0.0), 0.0, &inputs).unwrap();
    for _ in 0..20 {
        lagged.step(TICK, &inputs);
        ideal.step(TICK, &inputs);
    }
    // First order from 0: 1 - exp(-t/T) after t = 2 s (rk4 at 0.01 s: to about 1e-10).
    let expected = 1.0 - (-2.0_f64 / t).exp();
    assert!(
        (lagged.outputs().thrust - expected).abs() < 1e-9,
        "{}",
        lagged.outputs().thrust
    );
    assert_eq!(ideal.outputs().thrust, 1.0);
    assert!(lagged.outputs().state[6] < ideal.outputs().state[6]);
}

#[test]
fn a_residual_moves_the_fin_by_itself_on_the_autopilot() {
    let config = Config::default();
    let plain = Inputs::default();
    let nudged = Inputs {
        residual: [0.05, -0.03],
        ..Inputs::default()
    };
    let mut a = Simulator::new(config.clone(), 0.0, &plain).unwrap();
    let mut b = Simulator::new(config, 0.0, &nudged).unwrap();
    a.step(TICK, &plain);
    b.step(TICK, &nudged);
    let (oa, ob) = (a.outputs(), b.outputs());
    // One tick in, the autopilots have seen the same state: their own commands agree, the residual adds.
    assert_eq!(oa.autopilot, ob.autopilot);
    assert_eq!(
        ob.applied.rudder,
        (oa.autopilot.rudder + 0.05).clamp(-FIN_MAX, FIN_MAX)
    );
    assert_eq!(
        ob.applied.elevator,
        (oa.autopilot.elevator - 0.03).clamp(-FIN_MAX, FIN_MAX)
    );
    assert_eq!(oa.applied.rudder, oa.autopilot.rudder);
}

#[test]
fn noise_reaches_the_controllers_but_not_the_scoring_outputs() {
    let noisy = Config {
        sensors: SensorConfig {
            noise: [0.2, 0.005, 0.02, 0.003],
            bias: [0.0; 4],
            seed: 11,
        },
        ..Config::default()
    };
    let inputs = Inputs::default();
    let mut sim = Simulator::new(noisy, 0.0, &inputs).unwrap();
    let mut exact = Simulator::new(Config::default(), 0.0, &inputs).unwrap();
    for _ in 0..300 {
        sim.step(TICK, &inputs);
        exact.step(TICK, &inputs);
    }
    let o = sim.outputs();
    // The measurement differs from the truth by the drawn error; the truth's guidance is the truth's.
    let diff: Vec<f64> = o.measured.iter().zip(o.state).map(|(m, x)| m - x).collect();
    assert!(diff[0].abs() > 0.0 && diff[0].abs() < 1.0, "{diff:?}");
    let x = nalgebra::Vector3::new(o.state[0], o.state[1], o.state[2]);
    let c = sim.path().closest(&x);
    assert_eq!(o.guidance.s, c.s);
    // The observations are the controller's: their cross-track error is the measured position's.
    let xm = nalgebra::Vector3::new(o.measured[0], o.measured[1], o.measured[2]);
    assert_ne!(o.observations.ct, exact.outputs().observations.ct);
    assert!((sim.path().closest(&xm).s - c.s).abs() < 1.0);
    // Still flies the path: noise of navigation grade does not break the autopilots.
    assert!(
        o.guidance.e.abs() < 2.0 && o.guidance.h.abs() < 2.0,
        "{:?}",
        o.guidance
    );
}

#[test]
fn defaults_are_the_nominal_vehicle_bit_for_bit() {
    // Every new part at its default against a configuration that names the defaults: the same trajectory.
    let named = Config {
        vehicle: scaled(1.0, &["m", "inertia_scale", "added_mass_scale"]),
        sensors: SensorConfig {
            seed: 99,
            ..SensorConfig::default()
        },
        actuators: ActuatorConfig::default(),
        ..Config::default()
    };
    let a = fly(Config::default(), &Inputs::default(), 20.0);
    let b = fly(named, &Inputs::default(), 20.0);
    assert_eq!(a.map(f64::to_bits), b.map(f64::to_bits));
}

#[test]
fn the_true_position_drives_the_segment_and_the_end_of_the_path() {
    // Position noise of 2 m: the line-of-sight targets follow the measured position, but the segment output and
    // path_complete follow the truth at every step (they score and end the run).
    let noisy = Config {
        sensors: SensorConfig {
            noise: [2.0, 0.0, 0.0, 0.0],
            bias: [0.0; 4],
            seed: 4,
        },
        ..Config::default()
    };
    let inputs = Inputs::default();
    let mut sim = Simulator::new(noisy, 0.0, &inputs).unwrap();
    let (mut measured_elsewhere, mut was_at_end) = (0, false);
    for _ in 0..1500 {
        sim.step(TICK, &inputs);
        let o = sim.outputs();
        let truth = nalgebra::Vector3::new(o.state[0], o.state[1], o.state[2]);
        let c = sim.path().closest(&truth);
        assert_eq!(o.guidance.segment, c.segment);
        let at_end = super::guidance::end_reached(sim.path(), c.s, c.segment, &truth);
        // The end latches within the step in which the truth reaches it, never before (a measured position
        // near the end while the vehicle is not would latch it early).
        assert!(
            !was_at_end,
            "the truth was at the end a step before path_complete"
        );
        if o.path_complete {
            assert!(
                at_end,
                "path_complete with the true position away from the end"
            );
            break;
        }
        was_at_end = at_end;
        let seen = nalgebra::Vector3::new(o.measured[0], o.measured[1], o.measured[2]);
        if sim.path().closest(&seen).segment != c.segment {
            measured_elsewhere += 1;
        }
    }
    assert!(
        sim.outputs().path_complete,
        "the noisy vehicle still completes the test path"
    );
    assert!(
        measured_elsewhere > 0,
        "the noise put the measured position on another segment at times"
    );
}

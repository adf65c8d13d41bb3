//! The behaviour fingerprint: the model flown through a fixed set of runs that exercise every part of it (both
//! integrators, the autopilots, the guidance and its observations, the fin lag, all current models, the random
//! path generator, a perturbed vehicle, sensor noise and bias, the actuators' lags, rate limit and delay, and
//! residuals, the collision-avoidance path generator, drawn obstacles, the sonar, the collision check and the
//! avoidance rule), with every output at every step written out at full precision. The FMU's GUID is derived
//! from it and the model description (`auv-fmu-guid`), so that a change of behaviour changes the GUID and an
//! agent trained on another behaviour is refused. Float results are those of this platform's libm (x86_64 glibc
//! for the shipped GUID).

use super::actuators::{ActuatorConfig, Commands};
use super::autopilot::TICK;
use super::avoidance::Avoidance;
use super::colav::ObstacleConfig;
use super::current::{CurrentConfig, CurrentKind};
use super::integrator::Integrator;
use super::lauv::{LauvParams, FIELDS};
use super::obstacles::levels::Level;
use super::sensors::SensorConfig;
use super::simulator::{Config, Inputs, PathSource, Simulator};
use nalgebra::Vector3;
use std::fmt::Write as _;

fn record(out: &mut String, sim: &Simulator) {
    let o = sim.outputs();
    let g = o.guidance;
    let fins = [
        o.rudder,
        o.elevator,
        o.applied.n,
        o.applied.rudder,
        o.applied.elevator,
        o.thrust,
        o.autopilot.rudder,
        o.autopilot.elevator,
    ];
    let guidance = [g.s, g.e, g.h, g.chi, g.upsilon, g.chi_d, g.upsilon_d];
    let values = o
        .state
        .iter()
        .chain(&o.measured)
        .chain(&fins)
        .chain(&o.current_total)
        .chain(&guidance)
        .chain(&o.observations.e2e)
        .chain(&o.observations.ct)
        .chain(&o.observations.vt);
    for v in values {
        // {:?} is the shortest text that reads back to the same f64: equal text, equal bits.
        let _ = write!(out, "{v:?} ");
    }
    let _ = writeln!(out, "{} {}", g.segment, o.path_complete);
}

/// The fingerprint text (about 1 MB; hash it).
pub fn behaviour() -> String {
    let mut out = String::new();
    // The test path on the autopilots, rk4, to its end: what the FMU's default experiment flies.
    let mut sim =
        Simulator::new(Config::default(), 0.0, &Inputs::default()).expect("default config");
    for _ in 0..1100 {
        sim.step(TICK, &Inputs::default());
        record(&mut out, &sim);
    }
    // A random path in a Gauss-Markov current, Euler at the authors' step, with an input current on top.
    let config = Config {
        integrator: Integrator::Euler,
        internal_step: 0.1,
        path: PathSource::Random {
            seed: 7,
            n_waypoints: 8,
        },
        current: CurrentConfig {
            kind: CurrentKind::GaussMarkov,
            seed: 3,
            randomize: true,
            ..CurrentConfig::default()
        },
        ..Config::default()
    };
    let inputs = Inputs {
        current: Vector3::new(0.1, -0.05, 0.02),
        ..Inputs::default()
    };
    let mut sim = Simulator::new(config, 0.0, &inputs).expect("random config");
    for _ in 0..600 {
        sim.step(TICK, &inputs);
        record(&mut out, &sim);
    }
    // Open loop: the commands as inputs (autopilots off), a constant current, uneven communication steps.
    let mut config = Config::default();
    config.tunables.autopilot.surge = false;
    config.tunables.autopilot.rudder = false;
    config.tunables.autopilot.elevator = false;
    config.current.kind = CurrentKind::Constant;
    let mut sim = Simulator::new(config, 0.0, &Inputs::default()).expect("open-loop config");
    for k in 0..400 {
        let commands = Commands {
            n: 0.5 + 0.4 * (k as f64 * 0.05).sin(),
            rudder: 0.4 * (k as f64 * 0.03).sin(),
            elevator: -0.3 * (k as f64 * 0.07).cos(),
        };
        let inputs = Inputs {
            commands,
            ..Inputs::default()
        };
        sim.step(if k % 3 == 0 { 0.05 } else { 0.15 }, &inputs);
        record(&mut out, &sim);
    }
    // The uncertain parts: a perturbed vehicle, noisy and biased sensors, lagged, rate-limited and delayed
    // actuators, residuals on the autopilots.
    let mut vehicle = LauvParams::default();
    for (k, field) in FIELDS.iter().enumerate() {
        let factor = 1.0 + 0.2 * ((k as f64) * 0.7).sin();
        let value = (field.get)(&vehicle) * factor;
        (field.set)(&mut vehicle, value);
    }
    let config = Config {
        vehicle,
        sensors: SensorConfig {
            noise: [0.2, 0.01, 0.02, 0.004],
            bias: [0.01, 0.001, 0.002, 0.0005],
            seed: 5,
        },
        actuators: ActuatorConfig {
            fin_time_constant: 0.2,
            thrust_time_constant: 0.5,
            fin_rate_limit: 0.6,
            delay: 2,
        },
        ..Config::default()
    };
    let mut sim = Simulator::new(config, 0.0, &Inputs::default()).expect("uncertain config");
    for k in 0..600 {
        let inputs = Inputs {
            residual: [
                0.05 * (k as f64 * 0.04).sin(),
                -0.04 * (k as f64 * 0.06).cos(),
            ],
            ..Inputs::default()
        };
        sim.step(TICK, &inputs);
        record(&mut out, &sim);
    }
    // Collision avoidance: a colav path among the advanced level's spheres, the sonar every 0.5 s, the rule on.
    let mut config = Config {
        path: PathSource::RandomColav {
            seed: 11,
            n_waypoints: 7,
        },
        obstacles: ObstacleConfig {
            level: Level::Advanced,
            seed: 4,
            period: 5,
            ..ObstacleConfig::default()
        },
        ..Config::default()
    };
    config.tunables.avoidance = Some(Avoidance::default());
    let mut sim = Simulator::new(config, 0.0, &Inputs::default()).expect("colav config");
    for _ in 0..700 {
        sim.step(TICK, &Inputs::default());
        record(&mut out, &sim);
        let c = sim.colav_outputs();
        let k = c.state.collisions;
        let values = [
            c.state.chi_los,
            c.state.upsilon_los,
            k.clearance,
            k.clearance_min,
        ]
        .into_iter()
        .chain(c.sonar)
        .chain(c.obs_colav);
        for v in values {
            let _ = write!(out, "{v:?} ");
        }
        let _ = writeln!(out, "{} {}", k.occurred, k.count);
    }
    out
}

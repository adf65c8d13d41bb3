//! The obstacles in the whole model: collisions per internal step, the sonar's instants and hold, the avoidance
//! rule on the autopilots, saved states, and nothing changed without obstacles.

use super::autopilot::TICK;
use super::avoidance::Avoidance;
use super::colav::ObstacleConfig;
use super::obstacles::grammar::format;
use super::obstacles::levels::Level;
use super::obstacles::scenes::{fixed_scenes, sphere_at_half};
use super::obstacles::Sphere;
use super::path::Path;
use super::simulator::{Config, Inputs, PathSource, Simulator};
use super::sonar::{Sonar, READINGS};

/// The test path with one sphere of radius 10 m centred on it at half its length (`test-sphere`).
fn test_sphere() -> Vec<Sphere> {
    vec![sphere_at_half(&Path::test_path())]
}

/// The fixed scenarios of configs/scenarios.toml hold the spheres (and paths) of [`fixed_scenes`], to the bit.
#[test]
fn the_suites_file_holds_the_fixed_scenes_geometry() {
    let text = include_str!("../../configs/scenarios.toml");
    for (name, path, spheres) in fixed_scenes() {
        let at = text
            .find(&format!("name = \"{name}\""))
            .unwrap_or_else(|| panic!("no condition {name} in configs/scenarios.toml"));
        let block = &text[at..];
        let block = &block[..block.find("[[").unwrap_or(block.len())];
        let value = |key: &str| {
            let line = block
                .lines()
                .find(|l| l.starts_with(&format!("{key} = ")))
                .unwrap_or_else(|| panic!("{name}: no {key}"));
            line[key.len() + 3..].trim().trim_matches('"').to_owned()
        };
        assert_eq!(value("obstacles"), format(&spheres), "{name}");
        match path {
            Some(p) => assert_eq!(
                (value("path"), value("waypoints")),
                ("given".into(), p.into())
            ),
            None => assert_eq!(value("path"), "test", "{name}"),
        }
    }
}

fn config(given: Vec<Sphere>, avoidance: Option<Avoidance>) -> Config {
    let mut config = Config {
        obstacles: ObstacleConfig {
            given,
            ..ObstacleConfig::default()
        },
        ..Config::default()
    };
    config.tunables.avoidance = avoidance;
    config
}

/// Flies on the autopilots until the path is complete or `steps` steps of 0.1 s; the simulator at the end.
fn fly(config: Config, steps: usize) -> Simulator {
    let inputs = Inputs::default();
    let mut sim = Simulator::new(config, 0.0, &inputs).unwrap();
    for _ in 0..steps {
        if sim.outputs().path_complete {
            break;
        }
        sim.step(TICK, &inputs);
    }
    sim
}

#[test]
fn without_obstacles_the_colav_outputs_are_idle_and_the_targets_the_paths() {
    let inputs = Inputs::default();
    let mut sim = Simulator::new(Config::default(), 0.0, &inputs).unwrap();
    for _ in 0..300 {
        sim.step(TICK, &inputs);
        let (c, o) = (sim.colav_outputs(), sim.outputs());
        assert!(c.sonar.iter().all(|r| *r == 0.0));
        assert!(!c.state.collisions.occurred && c.state.collisions.count == 0);
        assert_eq!(c.state.collisions.clearance, 1e6);
        assert_eq!(
            (c.state.chi_los, c.state.upsilon_los),
            (o.guidance.chi_d, o.guidance.upsilon_d)
        );
        assert!(c.obs_colav[14..].iter().all(|r| *r == 0.0));
    }
    // the avoidance rule on, with nothing to avoid: the same flight
    let mut on = Simulator::new(config(vec![], Some(Avoidance::default())), 0.0, &inputs).unwrap();
    let mut off = Simulator::new(Config::default(), 0.0, &inputs).unwrap();
    for _ in 0..300 {
        on.step(TICK, &inputs);
        off.step(TICK, &inputs);
        assert_eq!(on.outputs(), off.outputs());
    }
}

#[test]
fn the_pid_path_follower_collides_with_the_test_sphere_and_the_avoidance_rule_does_not() {
    let sim = fly(config(test_sphere(), None), 2000);
    let c = sim.colav_outputs().state.collisions;
    assert!(sim.outputs().path_complete, "it flies through");
    assert!(
        c.occurred && c.count >= 1 && c.clearance_min < -5.0,
        "{c:?}"
    );
    let sim = fly(config(test_sphere(), Some(Avoidance::default())), 3000);
    let c = sim.colav_outputs().state.collisions;
    eprintln!(
        "the classical rule at the test sphere: {c:?}, t = {:.1} s",
        sim.time()
    );
    assert!(!c.occurred && c.clearance_min > 0.0, "{c:?}");
    assert!(sim.outputs().path_complete, "and completes the path");
}

#[test]
fn the_sonar_reads_at_whole_seconds_from_the_pose_of_that_instant_and_holds() {
    let inputs = Inputs::default();
    let mut sim = Simulator::new(config(test_sphere(), None), 0.0, &inputs).unwrap();
    let sonar = Sonar::default();
    let fresh = |sim: &Simulator| {
        let x = sim.outputs().state;
        let mut out = [0.0; READINGS];
        sonar.read(
            &nalgebra::Vector3::new(x[0], x[1], x[2]),
            x[5],
            x[4],
            &test_sphere(),
            &mut out,
        );
        out
    };
    let mut held = sim.colav_outputs().sonar;
    assert_eq!(held, fresh(&sim), "the initial pose");
    let mut updates = 0;
    for k in 1..=600 {
        sim.step(TICK, &inputs);
        let now = sim.colav_outputs().sonar;
        if k % 10 == 0 {
            assert_eq!(now, fresh(&sim), "t = {:.1} s", sim.time());
            updates += usize::from(now != held);
            held = now;
        } else {
            assert_eq!(now, held, "held at t = {:.1} s", sim.time());
        }
    }
    assert!(updates > 10, "the sphere came into view: {updates}");
    // a master's steps that run through the instants: the same readings at the whole seconds
    let mut coarse = Simulator::new(config(test_sphere(), None), 0.0, &inputs).unwrap();
    let mut fine = Simulator::new(config(test_sphere(), None), 0.0, &inputs).unwrap();
    for k in 1..=200 {
        coarse.step(0.3, &inputs);
        for _ in 0..3 {
            fine.step(TICK, &inputs);
        }
        if k % 10 == 0 {
            // the same instants and poses (to rounding: the two cuttings reach t in different sums of steps)
            let (c, f) = (coarse.colav_outputs().sonar, fine.colav_outputs().sonar);
            assert!(
                c.iter().zip(&f).all(|(a, b)| (a - b).abs() < 1e-9),
                "t = {:.1} s",
                fine.time()
            );
            assert_eq!(
                c.iter().filter(|r| **r > 0.0).count(),
                f.iter().filter(|r| **r > 0.0).count()
            );
        }
    }
}

#[test]
fn a_saved_state_with_obstacles_flies_on_alike() {
    let inputs = Inputs::default();
    let mut sim = Simulator::new(
        config(test_sphere(), Some(Avoidance::default())),
        0.0,
        &inputs,
    )
    .unwrap();
    for _ in 0..455 {
        sim.step(TICK, &inputs);
    }
    let text = serde_json::to_string(&sim).unwrap();
    let mut copy: Simulator = serde_json::from_str(&text).unwrap();
    for _ in 0..300 {
        sim.step(TICK, &inputs);
        copy.step(TICK, &inputs);
        assert_eq!(sim.outputs(), copy.outputs());
        assert_eq!(sim.colav_outputs(), copy.colav_outputs());
    }
}

#[test]
fn drawn_levels_and_the_colav_generator_through_the_config() {
    let config = Config {
        path: PathSource::RandomColav {
            seed: 4,
            n_waypoints: 7,
        },
        obstacles: ObstacleConfig {
            level: Level::Advanced,
            seed: 9,
            ..ObstacleConfig::default()
        },
        ..Config::default()
    };
    let sim = Simulator::new(config.clone(), 0.0, &Inputs::default()).unwrap();
    assert!((sim.path().length() - 300.0).abs() < 1e-9);
    assert_eq!(sim.spheres().len(), 8);
    let bad = Config {
        obstacles: ObstacleConfig {
            period: 0,
            ..ObstacleConfig::default()
        },
        ..config
    };
    let err = Simulator::new(bad, 0.0, &Inputs::default()).unwrap_err().0;
    assert!(err.contains("sonar.period must be at least 1"), "{err}");
}

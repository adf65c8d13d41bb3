//! `cargo run --release --example avoidance_grid`: the classical avoidance rule (fmu-src/model/avoidance.rs) on the
//! autopilots over 30 drawn proficient scenes (colav paths and obstacle seeds 1000-1029, not a split of any suite),
//! for a grid of its distance and margin: how many collide, how many complete the path, the least clearance. The
//! exploration behind the rule's provisional defaults.

use auv_fmu::model::avoidance::Avoidance;
use auv_fmu::model::obstacles::{Level, ObstacleConfig};
use auv_fmu::model::simulator::{Config, Inputs, PathSource, Simulator};

fn main() {
    let inputs = Inputs::default();
    println!("distance  margin  collided  complete  least clearance");
    for distance in [15.0, 20.0, 24.0] {
        for margin_deg in [20.0f64, 30.0, 40.0] {
            let rule = Avoidance {
                distance,
                margin: margin_deg.to_radians(),
                gain: 1.0,
            };
            let (mut collided, mut complete, mut least) = (0, 0, f64::INFINITY);
            let scenes = 1000..1030u64;
            for seed in scenes.clone() {
                let mut config = Config {
                    path: PathSource::RandomColav {
                        seed,
                        n_waypoints: 7,
                    },
                    obstacles: ObstacleConfig {
                        level: Level::Proficient,
                        seed,
                        ..ObstacleConfig::default()
                    },
                    ..Config::default()
                };
                config.tunables.avoidance = Some(rule);
                let mut sim = Simulator::new(config, 0.0, &inputs).expect("a valid scene");
                for _ in 0..4000 {
                    if sim.outputs().path_complete {
                        break;
                    }
                    sim.step(0.1, &inputs);
                }
                let c = sim.colav_outputs().collisions;
                collided += usize::from(c.occurred);
                complete += usize::from(sim.outputs().path_complete);
                least = least.min(c.clearance_min);
            }
            let n = scenes.count();
            println!("{distance:6.0} m  {margin_deg:4.0} deg  {collided:4}/{n}   {complete:4}/{n}   {least:8.2} m");
        }
    }
}

//! Prints the fixed scenarios of the `colav` suite as the conditions of configs/scenarios.toml hold them (the
//! spheres at full precision, from `auv_fmu::model::obstacles::scenes::fixed_scenes`; a test checks the file against the
//! same function): `cargo run --release --example colav_scenes`.

use auv_fmu::model::obstacles::grammar::format;
use auv_fmu::model::obstacles::scenes::fixed_scenes;

fn main() {
    for (name, path, spheres) in fixed_scenes() {
        println!("[[colav.conditions]]\nname = \"{name}\"");
        match path {
            Some(p) => println!("path = \"given\"\nwaypoints = \"{p}\""),
            None => println!("path = \"test\""),
        }
        let current = if name.ends_with("-current") {
            "test"
        } else {
            "calm"
        };
        println!(
            "current = \"{current}\"\nobstacles = \"{}\"\n",
            format(&spheres)
        );
    }
}

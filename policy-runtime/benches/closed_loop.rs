//! The policy runtime's costs beside the FMU's: one network evaluation, one bare `fmi2DoStep`, and one whole
//! closed-loop step (read the observations, evaluate both agents, write the fins, step) on the packaged FMU
//! (`target/fmu/auv_fmu.fmu` or `$AUV_FMU`, relative to the workspace root). `AUV_BENCH_SMOKE=1` runs one
//! short round (`make bench-smoke`).

use fmi_import::{status, Instance};
use policy_runtime::policy::Policy;
use std::hint::black_box;
use std::path::Path;

#[path = "../../benches/support/shipped.rs"]
mod shipped;
#[path = "../../benches/support/timing.rs"]
mod timing;
use timing::time_ns;

fn main() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("the workspace root");
    let shipped = shipped::Shipped::extract(root, "policy-runtime-bench");
    let (fmu, lib) = (&shipped.fmu, &shipped.lib);
    let mut ct =
        Policy::load(&root.join("policies/cross_track.json")).expect("policies/cross_track.json");
    let mut vt = Policy::load(&root.join("policies/vertical_track.json"))
        .expect("policies/vertical_track.json");

    let obs = vec![0.1; ct.observation_variables.len()];
    let mut action = [0.0];
    let network = time_ns(15, 100_000, || {
        ct.action(black_box(&obs), &mut action);
        black_box(action);
    });

    let mut linear = ct.clone();
    for layer in &mut linear.layers {
        layer.activation = policy_runtime::policy::Activation::Identity;
    }
    let matrix_only = time_ns(15, 100_000, || {
        linear.action(black_box(&obs), &mut action);
        black_box(action);
    });

    let vr = |n: &str| fmu.vr(n).unwrap();
    let mut inst = Instance::new(lib, "bench", &fmu.model_description.guid, false).unwrap();
    let code = inst.initialize(0.0, None, |i| {
        i.set_boolean(
            &[vr("autopilot.rudder"), vr("autopilot.elevator")],
            &[false, false],
        )
    });
    assert_eq!(code, status::OK);
    let ct_obs: Vec<u32> = ct.observation_variables.iter().map(|n| vr(n)).collect();
    let vt_obs: Vec<u32> = vt.observation_variables.iter().map(|n| vr(n)).collect();
    let fins = [vr("delta_r"), vr("delta_s")];
    let (mut o1, mut o2) = (vec![0.0; ct_obs.len()], vec![0.0; vt_obs.len()]);
    let (mut a1, mut a2) = ([0.0], [0.0]);
    let mut inputs = [[0.0], [0.0]];
    let mut t = 0.0;
    let bare = time_ns(15, 1_000, || {
        inst.do_step(t, 0.1);
        t += 0.1;
    });
    let closed = time_ns(15, 1_000, || {
        inst.get_real(&ct_obs, &mut o1);
        inst.get_real(&vt_obs, &mut o2);
        ct.action(&o1, &mut a1);
        vt.action(&o2, &mut a2);
        ct.inputs(&a1, &mut inputs[0]);
        vt.inputs(&a2, &mut inputs[1]);
        inst.set_real(&fins, &[inputs[0][0], inputs[1][0]]);
        inst.do_step(t, 0.1);
        t += 0.1;
    });
    drop(inst);
    println!(
        "policy runtime costs ({}, packaged FMU, rk4)",
        timing::method(15)
    );
    println!("  the library shipped in {}", shipped.archive.display());
    println!("  one 16-64-64-1 network evaluation:            {network:>9.1} ns");
    println!("    of which the matrix products (no tanh):     {matrix_only:>9.1} ns");
    println!("  bare fmi2DoStep(0.1):                         {bare:>9.1} ns");
    println!(
        "  closed-loop step (2 agents, read, act, write, step): {closed:>9.1} ns = {:.3} x the bare step; {:.0} steps/s, {:.0}x real time",
        closed / bare,
        1e9 / closed,
        0.1e9 / closed
    );
}

//! The policy runtime's costs beside the FMU's: one network evaluation beside one control law's of about 20 nodes
//! on the same observation, one bare `fmi2DoStep`, and one whole closed-loop step (read the observations, evaluate
//! both agents, write the fins, step) on the packaged FMU
//! (`target/fmu/auv_fmu.fmu` or `$AUV_FMU`, relative to the workspace root); and whole flights among obstacles
//! (the `colav` suite's advanced validation scenarios, the closed dead end) beside the same paths without them,
//! and the cost of a step of each classical avoidance there: the FMU's rule, and the two the master computes from
//! the 225 readings before every step (the potential field, the rule with a memory).
//! `AUV_BENCH_SMOKE=1` runs one short round (`make bench-smoke`).

use fmi_import::{status, Fmu, Instance, Library};
use policy_runtime::closed_loop::Worker;
use policy_runtime::controller::{Controller, Spec};
use policy_runtime::policy::Policy;
use policy_runtime::suite::{expand_all, Scenario, Suites};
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

    // A control law on the same observation (docs/CONTROL-LAWS.md): the agent's fields, one formula of 21 nodes.
    let mut law = cross_track_law(root, LAW_21);
    let law_ns = time_ns(15, 100_000, || {
        law.action(black_box(&obs), &mut action);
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
    println!(
        "  one control law of {} nodes, the same observation: {law_ns:>6.1} ns = the network / {:.0}",
        law.laws[0].nodes(),
        network / law_ns
    );
    println!("  bare fmi2DoStep(0.1):                         {bare:>9.1} ns");
    println!(
        "  closed-loop step (2 agents, read, act, write, step): {closed:>9.1} ns = {:.3} x the bare step; {:.0} steps/s, {:.0}x real time",
        closed / bare,
        1e9 / closed,
        0.1e9 / closed
    );
    colav(root, fmu, lib);
}

/// A law of 21 nodes on the cross-track agent's observation: the shape the distillation's laws have.
const LAW_21: &str = "tanh(2.1*obs_ct[11] - 4.0*obs_ct[13]) - 0.3*obs_ct[9] \
                      + clip(0.5*obs_ct[12]*obs_ct[14], -0.2, 0.2)";

/// The control law `text` for the agent of policies/cross_track.json (its fields copied, as the distillation does).
fn cross_track_law(root: &Path, text: &str) -> Policy {
    let file =
        std::fs::read_to_string(root.join("policies/cross_track.json")).expect("cross_track.json");
    let p: serde_json::Value = serde_json::from_str(&file).expect("cross_track.json");
    let doc = serde_json::json!({
        "format": "auv-fmu-control-law",
        "version": 1,
        "agent": p["agent"],
        "fmu": p["fmu"],
        "observation": {"variables": p["observation"]["variables"]},
        "laws": [text],
        "action": p["action"],
        "autopilots": p["autopilots"],
    });
    Policy::parse(&doc.to_string()).expect("the bench's law")
}

/// The same scenarios without their obstacles: the drawn level and seed, or the given spheres, removed.
fn without_obstacles(scenarios: &[Scenario]) -> Vec<Scenario> {
    scenarios
        .iter()
        .map(|s| {
            let mut s = s.clone();
            for k in ["obstacle.level", "obstacle.seed", "obstacles"] {
                s.parameters.remove(k);
            }
            s.obstacles_in_use = None;
            s
        })
        .collect()
}

/// The mean wall time of one whole flight of `with` and of `free` by the PID path follower (which ignores the
/// obstacles, so that both sets fly the same trajectories), ms, medians over rounds that alternate the two sets (so
/// that a drift of the machine's speed weighs on both alike); and the steps per flight.
fn flights_ms(worker: &mut Worker, with: &[Scenario], free: &[Scenario]) -> (f64, f64, f64) {
    let mut pid = Controller::pid();
    let rounds = if timing::smoke() { 1 } else { 7 };
    let mut steps = 0;
    let mut fly = |set: &[Scenario], steps: &mut usize| {
        let t = std::time::Instant::now();
        *steps = 0;
        for s in set {
            *steps += worker.fly(&mut pid, s, None).expect("flight").steps;
        }
        t.elapsed().as_secs_f64() * 1e3 / set.len() as f64
    };
    let (mut a, mut b) = (Vec::new(), Vec::new());
    for _ in 0..rounds {
        a.push(fly(with, &mut steps));
        b.push(fly(free, &mut steps));
    }
    let median = |mut v: Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    (median(a), median(b), steps as f64 / free.len() as f64)
}

fn colav(root: &Path, fmu: &Fmu, lib: &Library) {
    let suites =
        Suites::load(&root.join("configs/scenarios.toml")).expect("configs/scenarios.toml");
    let colav = suites.get("colav").expect("the colav suite");
    let mut worker = Worker::new(fmu, lib, "colav-bench").expect("instance");
    let limit = if timing::smoke() { 2 } else { 10 };
    let expand = |worker: &mut Worker, condition: &str, split: &str| {
        expand_all(
            colav,
            &[condition.to_string()],
            split,
            Some(limit),
            fmu,
            &mut worker.inst,
        )
        .expect("expansion")
    };
    let advanced = expand(&mut worker, "advanced", "validation");
    let closed = expand(&mut worker, "deadend-closed", "test");
    avoidances(root, &mut worker, &advanced);
    println!("  whole flights, the PID path follower (mean wall time per flight, median of alternating rounds; the same paths without obstacles):");
    for (name, with) in [
        (
            format!(
                "colav advanced, {} validation scenarios, 8 spheres",
                advanced.len()
            ),
            advanced,
        ),
        ("closed dead end, 82 spheres".to_string(), closed),
    ] {
        let free = without_obstacles(&with);
        let (obstacles, none, steps) = flights_ms(&mut worker, &with, &free);
        println!(
            "    {name:<52} {obstacles:>8.2} ms against {none:>8.2} ms ({steps:.0} steps): {:.3} x",
            obstacles / none
        );
    }
}

/// The mean wall time of one step of each avoidance on `scenarios` (each flies its own trajectory: per step, not per
/// flight), ns, medians over alternating rounds, and each over the PID path follower's on the same scenarios.
fn avoidances(root: &Path, worker: &mut Worker, scenarios: &[Scenario]) {
    let spec = |text: String| {
        Spec::parse(&text)
            .and_then(|s| s.load())
            .expect("a committed file")
    };
    let policies = root.join("policies");
    let mut controllers = [
        Controller::pid(),
        spec(format!(
            "rule={}",
            policies.join("colav_classical.json").display()
        )),
        spec(format!(
            "field={}",
            policies.join("colav_field.json").display()
        )),
        spec(format!(
            "detour={}",
            policies.join("colav_detour.json").display()
        )),
    ];
    let rounds = if timing::smoke() { 1 } else { 5 };
    let mut per_step: Vec<Vec<f64>> = vec![Vec::new(); controllers.len()];
    for _ in 0..rounds {
        for (k, c) in controllers.iter_mut().enumerate() {
            let t = std::time::Instant::now();
            let steps: usize = scenarios
                .iter()
                .map(|s| worker.fly(c, s, None).expect("flight").steps)
                .sum();
            per_step[k].push(t.elapsed().as_secs_f64() * 1e9 / steps as f64);
        }
    }
    let median = |mut v: Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    let ns: Vec<f64> = per_step.into_iter().map(median).collect();
    println!("  a closed-loop step among obstacles (colav advanced, {} validation scenarios; mean per step, median of alternating rounds):", scenarios.len());
    for (c, t) in controllers.iter().zip(&ns) {
        println!(
            "    {:<56} {t:>9.1} ns = {:.3} x the PID path follower's",
            c.description(),
            t / ns[0]
        );
    }
}

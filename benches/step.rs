//! `make bench`: the cost of one 0.1 s `fmi2DoStep` with each integrator, through the C ABI of the library
//! shipped in `target/fmu/auv_fmu.fmu` (or `$AUV_FMU`) and as a plain Rust call, beside the floor: one
//! evaluation of the equations of motion. Figures and ratios measured side by side in one run;
//! `AUV_BENCH_SMOKE=1` runs one short round (`make bench-smoke`).

use auv_fmu::model::autopilot::TICK;
use auv_fmu::model::dynamics::{Lauv, State};
use auv_fmu::model::integrator::Integrator;
use auv_fmu::model::simulator::{Config, Inputs, Simulator};
use fmi_import::{status, Instance};
use nalgebra::{Vector3, Vector6};
use std::hint::black_box;
use std::path::Path;

#[path = "support/shipped.rs"]
mod shipped;
#[path = "support/timing.rs"]
mod timing;
use timing::time_ns;

fn main() {
    let lauv = Lauv::default();
    let mut x = State::zeros();
    x[6] = 1.5;
    x[9] = 0.01;
    let tau = Vector3::new(9.0, 0.1, -0.05);
    let nu_c = Vector6::new(0.1, 0.05, 0.0, 0.0, 0.0, 0.0);
    let floor = time_ns(15, 200_000, || {
        black_box(lauv.derivative(black_box(&x), black_box(&tau), black_box(&nu_c)));
    });

    let shipped = shipped::Shipped::extract(Path::new(env!("CARGO_MANIFEST_DIR")), "step-bench");
    let (md, lib) = (&shipped.fmu.model_description, &shipped.lib);
    let vr = |n: &str| md.variable(n).expect(n).value_reference;
    let outputs: Vec<u32> = md
        .variables
        .iter()
        .filter(|v| {
            v.causality == model_description::Causality::Output
                && v.var_type == model_description::VarType::Real
        })
        .map(|v| v.value_reference)
        .collect();

    println!("auv-fmu step costs ({})", timing::method(15));
    println!("  the library shipped in {}", shipped.archive.display());
    println!("  equations of motion, one evaluation (the floor): {floor:>10.1} ns");
    sonar(floor);
    for (name, integrator, h, evals) in [
        ("rk4, h = 0.01 s", 1, 0.01, 40.0),
        ("euler, h = 0.1 s", 2, 0.1, 1.0),
    ] {
        let mut inst = Instance::new(lib, "bench", &md.guid, false).expect("instantiate");
        let code = inst.initialize(0.0, None, |i| {
            i.set_integer(&[vr("integrator")], &[integrator])
                .max(i.set_real(&[vr("internal_step")], &[h]))
        });
        assert_eq!(code, status::OK);
        let mut t = 0.0;
        let ffi = time_ns(15, 2_000, || {
            assert_eq!(inst.do_step(t, TICK), status::OK);
            t += TICK;
        });
        let mut values = vec![0.0; outputs.len()];
        let inputs = [
            vr("n"),
            vr("delta_r"),
            vr("delta_s"),
            vr("current_north"),
            vr("current_east"),
            vr("current_down"),
        ];
        let mut t2 = t;
        let with_io = time_ns(15, 2_000, || {
            inst.set_real(&inputs, &[0.6, 0.0, 0.0, 0.0, 0.0, 0.0]);
            inst.do_step(t2, TICK);
            t2 += TICK;
            inst.get_real(&outputs, &mut values);
        });
        let config = Config {
            integrator: if integrator == 1 {
                Integrator::Rk4
            } else {
                Integrator::Euler
            },
            internal_step: h,
            ..Config::default()
        };
        let mut sim = Simulator::new(config, 0.0, &Inputs::default()).expect("simulator");
        let plain = time_ns(15, 2_000, || {
            black_box(sim.step(TICK, &Inputs::default()));
        });
        let get_ffi = time_ns(15, 20_000, || {
            inst.get_real(&outputs, &mut values);
        });
        let one = [vr("x")];
        let mut one_value = [0.0];
        let get_one = time_ns(15, 200_000, || {
            inst.get_real(&one, &mut one_value);
        });
        println!("  {name}:");
        println!("    Simulator::step(0.1), plain Rust:       {plain:>10.1} ns  = {:>6.1} x floor ({evals} evaluations: {:.2} x their cost)", plain / floor, plain / (evals * floor));
        println!("    fmi2DoStep(0.1) through the C ABI:      {ffi:>10.1} ns  = {:>6.1} x floor, {:.3} x plain", ffi / floor, ffi / plain);
        println!(
            "    set 6 inputs + doStep + get {} outputs: {with_io:>10.1} ns  = {:>6.1} x floor",
            outputs.len(),
            with_io / floor
        );
        println!(
            "    fmi2GetReal of {} outputs alone:        {get_ffi:>10.1} ns",
            outputs.len()
        );
        println!("    fmi2GetReal of 1 value (one FFI call):  {get_one:>10.1} ns");
        if integrator == 1 {
            // The same step with the uncertain parts on: sensor noise and bias (a second guidance evaluation and
            // 24 normal draws per tick), the thrust lag, the fin rate limit and a delay of 2 ticks.
            let mut noisy =
                Instance::new(lib, "bench-uncertain", &md.guid, false).expect("instantiate");
            let reals = [
                "sensor.noise.position",
                "sensor.noise.attitude",
                "sensor.noise.velocity",
                "sensor.noise.rate",
                "sensor.bias.velocity",
                "actuator.thrust_time_constant",
                "actuator.fin_rate_limit",
            ];
            let code = noisy.initialize(0.0, None, |i| {
                i.set_real(
                    &reals.map(vr),
                    &[0.2, 0.0087, 0.02, 0.0035, 0.001, 0.5, 0.5],
                )
                .max(i.set_integer(&[vr("actuator.delay")], &[2]))
            });
            assert_eq!(code, status::OK);
            let mut t3 = 0.0;
            let uncertain = time_ns(15, 2_000, || {
                assert_eq!(noisy.do_step(t3, TICK), status::OK);
                t3 += TICK;
            });
            println!(
                "    fmi2DoStep(0.1), noise, lags, rate limit and delay on: {uncertain:>10.1} ns = {:.3} x the nominal one",
                uncertain / ffi
            );
        }
    }
}

/// One sonar update (225 exact rays) inside the closed dead end, where its spheres are near and ahead, beside the
/// floor; the model's own code, not yet reached through the FMU.
fn sonar(floor: f64) {
    use auv_fmu::model::obstacles::scenes::dead_end;
    use auv_fmu::model::sonar::{Sonar, READINGS};
    let (sonar, closed) = (Sonar::default(), dead_end(5.5));
    let p = Vector3::new(25.0, 0.0, 0.0);
    let mut out = [0.0; READINGS];
    let mut tests = 0;
    let ns = time_ns(15, 2_000, || {
        tests = sonar.read(black_box(&p), 0.0, 0.0, black_box(&closed), &mut out);
        black_box(&out);
    });
    println!(
        "  sonar update, inside the closed dead end ({tests} ray-sphere tests of {}): {ns:>10.1} ns = {:>6.1} x floor",
        closed.len() * READINGS,
        ns / floor
    );
}

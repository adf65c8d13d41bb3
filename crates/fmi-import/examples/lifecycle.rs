//! One full life cycle of an FMU through the C ABI, for valgrind's memcheck (`make memcheck`): instantiate,
//! set parameters (the `waypoints` string among them), initialize, 200 steps, get, serialize, deserialize and
//! set the state (checking that the restored run repeats bitwise), a refused call, reset, initialize again
//! with other parameters, step, terminate, free and unload. Any unexpected status ends it with exit code 1.
//!
//! An FMI 3.0 FMU (`make fmu3`) goes through the same life cycle over its `fmi3*` functions (the importer maps
//! the calls), with the sonar read whole as the 3.0 array, the dependency functions, and the 3.0 calls on a freed
//! instance; `make memcheck` runs both.
//!
//! Usage: `lifecycle path/to/auv_fmu.fmu`

use fmi_import::{status, status_kind, FmiVersion, Fmu, FmuState, Instance, Library};
use std::path::PathBuf;
use std::process::ExitCode;

const STATE: [&str; 12] = [
    "x", "y", "z", "phi", "theta", "psi", "u_r", "v_r", "w_r", "p", "q", "r",
];

fn check(what: &str, got: i32, want: i32) -> Result<(), String> {
    if got == want {
        Ok(())
    } else {
        Err(format!("{what}: status {got}, expected {want}"))
    }
}

struct Vrs {
    state: Vec<u32>,
    waypoints: u32,
}

fn read_state(inst: &mut Instance, vrs: &Vrs) -> Result<[f64; 12], String> {
    let mut out = [0.0; 12];
    check(
        "fmi2GetReal(state)",
        inst.get_real(&vrs.state, &mut out),
        status::OK,
    )?;
    Ok(out)
}

/// `n` steps of `h` from `t`; returns the time reached and the state after every step.
fn steps(
    inst: &mut Instance,
    vrs: &Vrs,
    t: f64,
    h: f64,
    n: usize,
) -> Result<(f64, Vec<[f64; 12]>), String> {
    let mut t = t;
    let mut trace = Vec::with_capacity(n);
    for _ in 0..n {
        check(
            &format!("fmi2DoStep at t = {t}"),
            inst.do_step(t, h),
            status::OK,
        )?;
        t += h;
        trace.push(read_state(inst, vrs)?);
    }
    Ok((t, trace))
}

fn initialize(
    inst: &mut Instance,
    fmu: &Fmu,
    waypoints: &str,
    integrator: i32,
    seed: i32,
) -> Result<(), String> {
    let vr = |name: &str| fmu.vr(name);
    // Fixed parameters before initialization, tunable ones and the inputs in initialization mode.
    check(
        "fmi2SetString(waypoints)",
        inst.set_string(&[vr("waypoints")?], &[waypoints]),
        status::OK,
    )?;
    check(
        "fmi2SetInteger(integrator, current.model, current.seed)",
        inst.set_integer(
            &[vr("integrator")?, vr("current.model")?, vr("current.seed")?],
            &[integrator, 2, seed],
        ),
        status::OK,
    )?;
    check(
        "fmi2SetReal(internal_step, start.u_r)",
        inst.set_real(&[vr("internal_step")?, vr("start.u_r")?], &[0.02, 1.0]),
        status::OK,
    )?;
    // The uncertain parts on, so that their state (the sensors' stream, the delay line, the thrust lag) goes
    // through every call below, saved states and their serialization included.
    check(
        "fmi2SetReal(vehicle.m, sensor.noise.position, actuator.thrust_time_constant)",
        inst.set_real(
            &[
                vr("vehicle.m")?,
                vr("sensor.noise.position")?,
                vr("actuator.thrust_time_constant")?,
            ],
            &[20.0, 0.1, 0.3],
        ),
        status::OK,
    )?;
    check(
        "fmi2SetInteger(actuator.delay, sensor.seed)",
        inst.set_integer(&[vr("actuator.delay")?, vr("sensor.seed")?], &[2, seed]),
        status::OK,
    )?;
    check(
        "fmi2SetBoolean(current.randomize)",
        inst.set_boolean(&[vr("current.randomize")?], &[true]),
        status::OK,
    )?;
    // Obstacles, given and drawn, a sonar every 0.3 s and the avoidance rule: the sonar's hold and the collision
    // state go through the saved states too.
    check(
        "fmi2SetString(obstacles)",
        inst.set_string(&[vr("obstacles")?], &["20,25,2,3; 50,-25,0,2"]),
        status::OK,
    )?;
    check(
        "fmi2SetInteger(obstacle.level, obstacle.seed, sonar.period)",
        inst.set_integer(
            &[
                vr("obstacle.level")?,
                vr("obstacle.seed")?,
                vr("sonar.period")?,
            ],
            &[1, seed, 3],
        ),
        status::OK,
    )?;
    check(
        "fmi2SetBoolean(avoidance.enabled)",
        inst.set_boolean(&[vr("avoidance.enabled")?], &[true]),
        status::OK,
    )?;
    let lookahead = vr("lookahead")?;
    let code = inst.initialize(0.0, None, |i| i.set_real(&[lookahead], &[12.0]));
    check("initialization", code, status::OK)
}

fn run(path: PathBuf) -> Result<FmiVersion, String> {
    let dir = std::env::temp_dir().join(format!("auv-fmu-lifecycle-{}", std::process::id()));
    let fmu = Fmu::extract(&path, &dir)?;
    let result = (|| {
        let lib = Library::load(&fmu.library_path)?;
        let vrs = Vrs {
            state: STATE.iter().map(|n| fmu.vr(n)).collect::<Result<_, _>>()?,
            waypoints: fmu.vr("waypoints")?,
        };
        let mut inst = Instance::new(&lib, "lifecycle", &fmu.model_description.guid, true)?;
        check(
            "fmi2SetDebugLogging",
            inst.set_debug_logging(true, &["logAll"]),
            status::OK,
        )?;
        let waypoints = "0,0,0; 40,10,4; 70,0,-3; 100,8,0";
        initialize(&mut inst, &fmu, waypoints, 1, 7)?;
        let (s, got) = inst.get_string(&[vrs.waypoints]);
        check("fmi2GetString(waypoints)", s, status::OK)?;
        if got[0] != waypoints {
            return Err(format!("waypoints read back as {:?}", got[0]));
        }

        let h = 0.1;
        let (t, _) = steps(&mut inst, &vrs, 0.0, h, 200)?;
        inst.take_log();

        // Save, serialize, run on; then deserialize, restore and run the same steps again.
        let mut saved: FmuState = std::ptr::null_mut();
        check(
            "fmi2GetFMUstate",
            inst.get_fmu_state(&mut saved),
            status::OK,
        )?;
        // SAFETY: `saved` was just handed out by this instance.
        let (s, bytes) = unsafe { inst.serialize_fmu_state(saved) };
        check("fmi2SerializeFMUstate", s, status::OK)?;
        let (_, ahead) = steps(&mut inst, &vrs, t, h, 50)?;
        let mut restored: FmuState = std::ptr::null_mut();
        check(
            "fmi2DeSerializeFMUstate",
            inst.deserialize_fmu_state(&bytes, &mut restored),
            status::OK,
        )?;
        // SAFETY: `restored` was just handed out by this instance.
        check(
            "fmi2SetFMUstate",
            unsafe { inst.set_fmu_state(restored) },
            status::OK,
        )?;
        let (_, again) = steps(&mut inst, &vrs, t, h, 50)?;
        if ahead != again {
            return Err("the restored state does not repeat the same trajectory".into());
        }
        // SAFETY: `saved` is still live; it is overwritten with a fresh state and then freed.
        check(
            "fmi2SetFMUstate(saved)",
            unsafe { inst.set_fmu_state(saved) },
            status::OK,
        )?;
        check(
            "fmi2GetFMUstate(overwrite)",
            inst.get_fmu_state(&mut saved),
            status::OK,
        )?;
        let stale = saved;
        check(
            "fmi2FreeFMUstate",
            inst.free_fmu_state(&mut saved),
            status::OK,
        )?;
        // A freed state is refused without being read (valgrind reports any read of freed memory).
        // SAFETY: the FMU checks the pointer against its live states before touching it.
        check(
            "fmi2SetFMUstate(freed state)",
            unsafe { inst.set_fmu_state(stale) },
            status::ERROR,
        )?;
        check("fmi2Reset", inst.reset(), status::OK)?;
        initialize(&mut inst, &fmu, waypoints, 1, 7)?;
        let v3 = lib.version() == FmiVersion::V3;
        let mut pending = 0;
        if v3 {
            // The sonar grid as the 3.0 array (one value reference, 225 values) equals its elements read through
            // the importer's view; the dependencies of x as the model description declares them.
            let f = lib.fmi3();
            let mut grid = vec![0.0; 225];
            let first = fmu.vr("sonar.closeness[1]")?;
            // SAFETY: a live instance and buffers of the sizes given.
            let code = unsafe {
                (f.fmi3GetFloat64)(inst.component, &first, 1, grid.as_mut_ptr(), grid.len())
            };
            check("fmi3GetFloat64(sonar.closeness)", code, status::OK)?;
            let elements: Vec<u32> = (1..=225)
                .map(|k| fmu.vr(&format!("sonar.closeness[{k}]")))
                .collect::<Result<_, _>>()?;
            let mut picked = vec![0.0; 225];
            check(
                "get_real(sonar.closeness[k])",
                inst.get_real(&elements, &mut picked),
                status::OK,
            )?;
            if picked
                .iter()
                .zip(&grid)
                .any(|(a, b)| a.to_bits() != b.to_bits())
            {
                return Err("the sonar's elements differ from the array".into());
            }
            let x = fmu.vr("x")?;
            let mut n = 0usize;
            // SAFETY: as above.
            let code =
                unsafe { (f.fmi3GetNumberOfVariableDependencies)(inst.component, x, &mut n) };
            check("fmi3GetNumberOfVariableDependencies(x)", code, status::OK)?;
            let (mut de, mut ind, mut ie, mut kinds) = (
                vec![0usize; n],
                vec![0u32; n],
                vec![0usize; n],
                vec![0i32; n],
            );
            // SAFETY: four arrays of n elements.
            let code = unsafe {
                (f.fmi3GetVariableDependencies)(
                    inst.component,
                    x,
                    de.as_mut_ptr(),
                    ind.as_mut_ptr(),
                    ie.as_mut_ptr(),
                    kinds.as_mut_ptr(),
                    n,
                )
            };
            check("fmi3GetVariableDependencies(x)", code, status::OK)?;
            let (s, terminated) = inst.get_boolean_status(status_kind::TERMINATED);
            check("terminateSimulation after a step", s, status::OK)?;
            if terminated {
                return Err("fmi3DoStep asked to terminate in the middle of the path".into());
            }
        } else {
            // A status the FMU cannot provide is a Discard that leaves the instance stepping (FMI 2.0.4, 4.2.3).
            // SAFETY: a live instance and a valid out-pointer.
            let code = unsafe {
                (lib.fmi2().fmi2GetStatus)(inst.component, status_kind::DO_STEP, &mut pending)
            };
            check("fmi2GetStatus(fmi2DoStepStatus)", code, status::DISCARD)?;
        }
        steps(&mut inst, &vrs, 0.0, h, 5)?;
        check(
            "fmi2FreeFMUstate",
            inst.free_fmu_state(&mut restored),
            status::OK,
        )?;
        // A truncated buffer is refused with a log line.
        let mut bad: FmuState = std::ptr::null_mut();
        check(
            "fmi2DeSerializeFMUstate(truncated)",
            inst.deserialize_fmu_state(&bytes[..bytes.len() / 2], &mut bad),
            status::ERROR,
        )?;

        // A refused step (negative size), the error state, then reset and a second run.
        let (_, t_now) = inst.get_real_status(status_kind::LAST_SUCCESSFUL_TIME);
        check("fmi2DoStep(h < 0)", inst.do_step(t_now, -h), status::ERROR)?;
        if inst.take_log().is_empty() {
            return Err("the refused calls logged nothing".into());
        }
        check("fmi2Reset", inst.reset(), status::OK)?;
        initialize(&mut inst, &fmu, "0,0,0; 30,-10,2; 60,0,0", 2, 11)?;
        steps(&mut inst, &vrs, 0.0, h, 50)?;
        check("fmi2Terminate", inst.terminate(), status::OK)?;
        let freed = inst.component;
        drop(inst);
        // A freed instance is refused without being read, by every kind of call.
        // SAFETY: the FMU checks the pointer against its live instances before touching it.
        let codes = unsafe {
            if v3 {
                let f = lib.fmi3();
                let (mut a, mut b, mut e, mut t) = (0u8, 0u8, 0u8, 0.0);
                [
                    (f.fmi3DoStep)(freed, 0.0, 0.1, 1, &mut a, &mut b, &mut e, &mut t),
                    (f.fmi3Reset)(freed),
                    (f.fmi3EnterEventMode)(freed),
                ]
            } else {
                [
                    (lib.fmi2().fmi2DoStep)(freed, 0.0, 0.1, 1),
                    (lib.fmi2().fmi2Reset)(freed),
                    (lib.fmi2().fmi2GetStatus)(freed, status_kind::DO_STEP, &mut pending),
                ]
            }
        };
        if codes != [status::ERROR; 3] {
            return Err(format!(
                "calls on a freed instance answered {codes:?}, not an error"
            ));
        }
        // SAFETY: as above; freeing a freed instance does nothing.
        unsafe {
            if v3 {
                (lib.fmi3().fmi3FreeInstance)(freed)
            } else {
                (lib.fmi2().fmi2FreeInstance)(freed)
            }
        };
        drop(lib);
        Ok(if v3 { FmiVersion::V3 } else { FmiVersion::V2 })
    })();
    std::fs::remove_dir_all(&dir).map_err(|e| format!("cannot remove {}: {e}", dir.display()))?;
    result
}

fn main() -> ExitCode {
    let Some(path) = std::env::args_os().nth(1) else {
        eprintln!("usage: lifecycle path/to/auv_fmu.fmu");
        return ExitCode::from(2);
    };
    match run(PathBuf::from(path)) {
        Ok(version) => {
            println!(
                "life cycle complete ({version:?}): 350 steps, state saved, serialized, restored, reset"
            );
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("lifecycle: {e}");
            ExitCode::FAILURE
        }
    }
}

//! Random call sequences with random values through the C ABI: NaN, infinities, huge and tiny numbers,
//! huge steps, random strings for `waypoints`, spheres of every magnitude for `obstacles`, sensor noise and bias
//! of every magnitude, corrupted saved states, and calls from a second thread on the same instance while one is in
//! progress. Nothing may panic (the FMU logs a caught panic as an internal error), hang, or change a value when
//! it refuses a call; an accepted initialization has finite measurements and a clearance that reads the
//! no-obstacle 1e6 only without obstacles; and `fmi2Reset` must always recover.
//!
//! The same sequences run over the FMI 3.0 API of the same library (through the importer, which maps them onto
//! `fmi3*` calls and the 3.0 value references), with two more kinds of call there: raw `fmi3GetFloat64` /
//! `fmi3SetFloat64` on 3.0 value references (arrays among them) with right and wrong `nValues`, and the
//! functions the FMU refuses as its model description declares (event and configuration mode, clocks, other
//! types, output derivatives) beside the dependency functions.
//!
//! `make test` runs each for a few seconds; a longer run:
//! `AUV_FUZZ_SECONDS=600 AUV_FUZZ_SEED=7 cargo test --release --test fuzz_calls -- --nocapture`

mod common;

use common::*;
use fmi_import::{status, FmuState, Instance};
use model_description::VarType;
use rand::{Rng, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;
use std::sync::Mutex;
use std::time::{Duration, Instant};

struct Fuzzer {
    rng: Xoshiro256PlusPlus,
    variables: Vec<(u32, VarType)>,
    /// Over the FMI 3.0 API: the 3.0 variables (value reference, number of values, type).
    fmi3: Option<Vec<(u32, usize, VarType)>>,
}

impl Fuzzer {
    fn number(&mut self) -> f64 {
        match self.rng.gen_range(0..14) {
            0 => 0.0,
            1 => f64::NAN,
            2 => f64::INFINITY,
            3 => f64::NEG_INFINITY,
            4 => 1e300,
            5 => -1e300,
            6 => 1e-300,
            7 => f64::MIN_POSITIVE,
            8 => self.rng.gen_range(-1e6..1e6),
            9 => -0.0,
            _ => self.rng.gen_range(-3.0..3.0),
        }
    }

    fn vr(&mut self, want: Option<VarType>) -> u32 {
        if self.rng.gen_bool(0.08) {
            return self.rng.gen();
        }
        loop {
            let (vr, t) = self.variables[self.rng.gen_range(0..self.variables.len())];
            let t = if t == VarType::Enumeration {
                VarType::Integer
            } else {
                t
            };
            if want.is_none_or(|w| w == t) || self.rng.gen_bool(0.1) {
                return vr;
            }
        }
    }

    fn vrs(&mut self, want: VarType) -> Vec<u32> {
        let n = self.rng.gen_range(0..5);
        (0..n).map(|_| self.vr(Some(want))).collect()
    }

    /// A magnitude around the bounds of sphere coordinates and radii and of the sensor intensities.
    fn magnitude(&mut self) -> f64 {
        let m = [
            0.0, 0.5, 3.0, 7.0, 10.0, 1e3, 1e5, 1.000001e5, 2e6, 1e10, 1e160, 1e308, 1e-300,
        ][self.rng.gen_range(0..13)];
        if self.rng.gen_bool(0.3) {
            -m
        } else {
            m
        }
    }

    fn text(&mut self) -> String {
        match self.rng.gen_range(0..13) {
            // spheres far away or huge
            11 | 12 => (0..self.rng.gen_range(1..4))
                .map(|_| {
                    let v: Vec<String> =
                        (0..4).map(|_| format!("{:?}", self.magnitude())).collect();
                    v.join(",")
                })
                .collect::<Vec<_>>()
                .join("; "),
            // spheres for `obstacles`, good and bad (a waypoint list is refused there, and these in `waypoints`)
            8 => "20,0,0,3; 40,5,-2,2.5".into(),
            9 => "20,0,0,0; 1,2,3".into(),
            10 => (0..self.rng.gen_range(1..300))
                .map(|i| format!("{},{},0,{}", i * 5, i % 7, 1 + i % 3))
                .collect::<Vec<_>>()
                .join("; "),
            0 => String::new(),
            1 => "0,0,0; 50,15,5; 80,5,-5; 120,10,0; 150,0,0".into(),
            2 => "0,0,0; 0,0,0".into(),
            3 => "nan,1,2; 3,4,5".into(),
            4 => "1e999,0,0; 1,1,1".into(),
            5 => (0..self.rng.gen_range(2..40))
                .map(|i| format!("{},{},{}", i * 7, (i * 3) % 11, -(i as i64)))
                .collect::<Vec<_>>()
                .join("; "),
            _ => {
                let alphabet = b"0123456789,;. -+eEnaix\t";
                (0..self.rng.gen_range(0..60))
                    .map(|_| alphabet[self.rng.gen_range(0..alphabet.len())] as char)
                    .collect()
            }
        }
    }
}

/// Everything the instance holds but its state-machine state, read through a saved state (which works in
/// every state and changes nothing): its values, model, times and flags.
fn contents(inst: &mut Instance) -> serde_json::Value {
    let mut s: FmuState = std::ptr::null_mut();
    assert_eq!(inst.get_fmu_state(&mut s), status::OK);
    let (code, bytes) = unsafe { inst.serialize_fmu_state(s) };
    assert_eq!(code, status::OK);
    inst.free_fmu_state(&mut s);
    let guid_len = u32::from_le_bytes(bytes[12..16].try_into().unwrap()) as usize;
    let at = 16 + guid_len;
    let len = u64::from_le_bytes(bytes[at..at + 8].try_into().unwrap()) as usize;
    let mut v: serde_json::Value = serde_json::from_slice(&bytes[at + 8..at + 8 + len]).unwrap();
    v.as_object_mut().unwrap().remove("machine");
    v
}

#[derive(Default)]
struct Tally {
    sequences: usize,
    calls: usize,
    refused: usize,
    discarded: usize,
    steps_ok: usize,
    /// Calls refused because another was in progress on the same instance (from the second thread or this one).
    overlaps: usize,
    /// Raw FMI 3.0 calls.
    raw3: usize,
}

/// A component handed to a second thread, as a master that breaks the one-thread rule would.
#[derive(Clone, Copy)]
struct Shared(fmi_import::Component);
unsafe impl Send for Shared {}

const SENSOR: [&str; 8] = [
    "sensor.noise.position",
    "sensor.noise.attitude",
    "sensor.noise.velocity",
    "sensor.noise.rate",
    "sensor.bias.position",
    "sensor.bias.attitude",
    "sensor.bias.velocity",
    "sensor.bias.rate",
];

const OVERLAP: &str = "another call on this instance is in progress";

/// What the fuzzer is doing now, for the watchdog to report when a call does not return.
static LAST_CALL: Mutex<String> = Mutex::new(String::new());

fn note(what: String) {
    if let Ok(mut last) = LAST_CALL.lock() {
        *last = what;
    }
}

/// A raw FMI 3.0 call: Float64 values of 3.0 value references (arrays among them), or a function the FMU
/// refuses. Returns the status and whether it was a write.
fn raw_fmi3(fz: &mut Fuzzer, inst: &mut Instance, tally: &mut Tally) -> (i32, bool) {
    let vars = fz.fmi3.clone().expect("an FMI 3.0 fuzzer");
    let f = library3().fmi3();
    let c = inst.component;
    if fz.rng.gen_bool(0.5) {
        let mut known = true;
        let picks: Vec<(u32, usize)> = (0..fz.rng.gen_range(0..4))
            .map(|_| {
                if fz.rng.gen_bool(0.08) {
                    known = false;
                    (fz.rng.gen(), 1)
                } else {
                    let floats: Vec<_> = vars.iter().filter(|v| v.2 == VarType::Real).collect();
                    let v = floats[fz.rng.gen_range(0..floats.len())];
                    (v.0, v.1)
                }
            })
            .collect();
        let vrs: Vec<u32> = picks.iter().map(|p| p.0).collect();
        let expected: usize = picks.iter().map(|p| p.1).sum();
        let n = match fz.rng.gen_range(0..5) {
            0 => expected.saturating_sub(1),
            1 => expected + 1,
            _ => expected,
        };
        let write = fz.rng.gen_bool(0.4);
        note(format!(
            "raw fmi3{}Float64({vrs:?}, nValues {n} of {expected})",
            if write { "Set" } else { "Get" }
        ));
        let code = if write {
            let values: Vec<f64> = (0..n).map(|_| fz.number()).collect();
            unsafe { (f.fmi3SetFloat64)(c, vrs.as_ptr(), vrs.len(), values.as_ptr(), n) }
        } else {
            let mut out = vec![0.0; n];
            unsafe { (f.fmi3GetFloat64)(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), n) }
        };
        if known && n != expected {
            assert_eq!(
                code,
                status::ERROR,
                "nValues {n} for {expected} values accepted"
            );
        }
        tally.raw3 += 1;
        return (code, write);
    }
    let vr = vars[fz.rng.gen_range(0..vars.len())].0;
    let vr = if fz.rng.gen_bool(0.1) {
        fz.rng.gen()
    } else {
        vr
    };
    let which = fz.rng.gen_range(0..9);
    note(format!("raw fmi3 refused function {which} (vr {vr})"));
    let mut byte = [0u8; 4];
    let code = unsafe {
        match which {
            0 => (f.fmi3EnterEventMode)(c),
            1 => (f.fmi3EnterConfigurationMode)(c),
            2 => (f.fmi3ExitConfigurationMode)(c),
            3 => (f.fmi3GetFloat32)(c, &vr, 1, [0.0f32; 4].as_mut_ptr(), 1),
            4 => (f.fmi3GetClock)(c, &vr, 1, byte.as_mut_ptr()),
            5 => (f.fmi3GetOutputDerivatives)(c, &vr, 1, &1, [0.0; 4].as_mut_ptr(), 1),
            6 => (f.fmi3GetInt64)(c, &vr, 1, [0i64; 4].as_mut_ptr(), 1),
            7 => (f.fmi3EnterStepMode)(c),
            _ => {
                let mut n = 0usize;
                let code = (f.fmi3GetNumberOfVariableDependencies)(c, vr, &mut n);
                if code != status::OK {
                    return (code, false);
                }
                let m = if fz.rng.gen_bool(0.2) { n + 1 } else { n };
                let (mut de, mut ind, mut ie, mut kinds) = (
                    vec![0usize; m],
                    vec![0u32; m],
                    vec![0usize; m],
                    vec![0i32; m],
                );
                let code = (f.fmi3GetVariableDependencies)(
                    c,
                    vr,
                    de.as_mut_ptr(),
                    ind.as_mut_ptr(),
                    ie.as_mut_ptr(),
                    kinds.as_mut_ptr(),
                    m,
                );
                if m != n {
                    assert_eq!(code, status::ERROR, "{m} dependencies asked of {n}");
                }
                return (code, false);
            }
        }
    };
    // What the model description declares unsupported is refused in every state (step mode is entered
    // directly, so fmi3EnterStepMode is refused too).
    assert_eq!(
        code,
        status::ERROR,
        "refused function {which} answered {code}"
    );
    tally.raw3 += 1;
    (code, false)
}

fn run_sequence(fz: &mut Fuzzer, tally: &mut Tally) {
    let v3 = fz.fmi3.is_some();
    let mut inst = if v3 {
        instance3("fuzz")
    } else {
        instance("fuzz")
    };
    let mut t = 0.0;
    let mut saved: Vec<FmuState> = Vec::new();
    let mut serialized: Vec<Vec<u8>> = Vec::new();
    let length = fz.rng.gen_range(1..80);
    // Most sequences start like a real master (set-up, a few parameters, initialization), so that the random
    // calls reach stepping; a refusal is often followed by a reset and a new initialization.
    let mut recover = fz.rng.gen_bool(0.8);
    // Errors are logged unless the sequence turned their category (and logAll) off.
    let (mut error_category, mut all_category) = (true, false);
    for _ in 0..length {
        if recover {
            recover = false;
            inst.reset();
            inst.setup_experiment(0.0, None);
            inst.enter_initialization_mode();
            for _ in 0..fz.rng.gen_range(0..4) {
                let vr = fz.vr(None);
                let value = if fz.rng.gen_bool(0.7) {
                    fz.rng.gen_range(-2.0..2.0)
                } else {
                    fz.number()
                };
                inst.set_real(&[vr], &[value]);
            }
            if fz.rng.gen_bool(0.3) {
                let text = fz.text();
                inst.set_string(&[vr("waypoints")], &[&text]);
            }
            if fz.rng.gen_bool(0.3) {
                let text = fz.text();
                inst.set_string(&[vr("obstacles")], &[&text]);
                let level = fz.rng.gen_range(-1..5);
                inst.set_integer(&[vr("obstacle.level"), vr("path_generator")], &[level, 2]);
                inst.set_boolean(&[vr("avoidance.enabled")], &[fz.rng.gen()]);
            }
            if fz.rng.gen_bool(0.3) {
                let k = fz.rng.gen_range(0..SENSOR.len());
                let value = fz.magnitude();
                inst.set_real(&[vr(SENSOR[k])], &[value]);
            }
            if matches!(
                inst.exit_initialization_mode(),
                status::OK | status::WARNING
            ) {
                // Accepted: the sensor error is finite (the measurement of a moderate state is), and 1e6 means
                // no obstacle.
                let mut out = [0.0; 25];
                let mut names: Vec<String> =
                    STATE.iter().map(|n| format!("measured.{n}")).collect();
                names.extend(STATE.iter().map(|n| n.to_string()));
                names.push("collision.clearance".into());
                let refs: Vec<&str> = names.iter().map(String::as_str).collect();
                if inst.get_real(&vrs(&refs), &mut out) == status::OK {
                    if out[12..24].iter().all(|v| v.abs() < 1e100) {
                        assert!(out[..12].iter().all(|v| v.is_finite()), "{out:?}");
                    }
                    let (_, in_use) = inst.get_string(&[vr("obstacles_in_use")]);
                    assert_eq!(
                        out[24] == 1e6,
                        in_use[0].is_empty(),
                        "{in_use:?}: {}",
                        out[24]
                    );
                }
            } else {
                inst.reset();
                inst.initialize(0.0, None, |_| status::OK);
            }
            t = 0.0;
            inst.take_log();
        }
        let op = fz.rng.gen_range(0..if v3 { 24 } else { 21 });
        note(format!("op {op}"));
        let before = contents(&mut inst);
        inst.take_log();
        let started = Instant::now();
        let mut is_write = false;
        let code = match op {
            0 => {
                let start = if fz.rng.gen_bool(0.8) {
                    0.0
                } else {
                    fz.number()
                };
                let stop = fz.rng.gen_bool(0.3).then(|| fz.number());
                let c = inst.setup_experiment(start, stop);
                if c == status::OK {
                    t = start;
                }
                c
            }
            1 => inst.enter_initialization_mode(),
            2 | 3 => inst.exit_initialization_mode(),
            4 | 5 => {
                is_write = true;
                let vrs = fz.vrs(VarType::Real);
                let values: Vec<f64> = vrs.iter().map(|_| fz.number()).collect();
                note(format!("fmi2SetReal({vrs:?}, {values:?})"));
                inst.set_real(&vrs, &values)
            }
            6 => {
                is_write = true;
                let vrs = fz.vrs(VarType::Integer);
                let values: Vec<i32> = vrs.iter().map(|_| fz.rng.gen_range(-3..20)).collect();
                inst.set_integer(&vrs, &values)
            }
            7 => {
                is_write = true;
                let vrs = fz.vrs(VarType::Boolean);
                let values: Vec<bool> = vrs.iter().map(|_| fz.rng.gen()).collect();
                inst.set_boolean(&vrs, &values)
            }
            8 => {
                is_write = true;
                let vrs = fz.vrs(VarType::String);
                let texts: Vec<String> = vrs.iter().map(|_| fz.text()).collect();
                let refs: Vec<&str> = texts.iter().map(String::as_str).collect();
                inst.set_string(&vrs, &refs)
            }
            9 => {
                let vrs = fz.vrs(VarType::Real);
                inst.get_real(&vrs, &mut vec![0.0; vrs.len()])
            }
            10 => {
                let vrs = fz.vrs(VarType::String);
                inst.get_string(&vrs).0
            }
            20 => {
                // A second thread reads the instance while this one steps it: some of the two's calls are refused
                // as overlapping (logged as such), the others run whole.
                let shared = Shared(inst.component);
                let x = [vr("x")];
                let h = fz.rng.gen_range(0.05..1.0);
                let reads = fz.rng.gen_range(1..200);
                let at = t;
                note(format!(
                    "fmi2DoStep(t = {at}, h = {h}) beside {reads} fmi2GetReal"
                ));
                let (c, read_codes) = std::thread::scope(|scope| {
                    let reader = scope.spawn(move || {
                        let shared = shared;
                        let mut v = [0.0];
                        (0..reads)
                            .map(|_| unsafe {
                                if v3 {
                                    let f = library3().fmi3();
                                    (f.fmi3GetFloat64)(shared.0, x.as_ptr(), 1, v.as_mut_ptr(), 1)
                                } else {
                                    let f = library().fmi2();
                                    (f.fmi2GetReal)(shared.0, x.as_ptr(), 1, v.as_mut_ptr())
                                }
                            })
                            .collect::<Vec<i32>>()
                    });
                    let c = inst.do_step(at, h);
                    (c, reader.join().expect("the reader thread"))
                });
                assert!(
                    read_codes
                        .iter()
                        .all(|c| *c == status::OK || *c == status::ERROR),
                    "{read_codes:?}"
                );
                if c == status::OK {
                    t = at + h;
                    tally.steps_ok += 1;
                }
                // A read that ran may legitimately have brought stale outputs up to date (in initialization mode it
                // builds the model from the values set): the refused step alone is known to change nothing only
                // when every read was refused too.
                is_write = read_codes.iter().all(|c| *c != status::OK);
                c
            }
            11..=14 => {
                is_write = true;
                let h = match fz.rng.gen_range(0..10) {
                    0 => fz.number(),
                    1 => 1e9,
                    2 => fz.rng.gen_range(0.0..50.0),
                    _ => fz.rng.gen_range(0.001..0.5),
                };
                let at = if fz.rng.gen_bool(0.9) { t } else { fz.number() };
                note(format!("fmi2DoStep(t = {at}, h = {h}) after t = {t}"));
                let c = inst.do_step(at, h);
                if c == status::OK {
                    t = at + h;
                    tally.steps_ok += 1;
                }
                c
            }
            15 => {
                let c = inst.reset();
                t = 0.0;
                c
            }
            16 => inst.terminate(),
            17 => {
                let mut s: FmuState = std::ptr::null_mut();
                let c = inst.get_fmu_state(&mut s);
                if !s.is_null() {
                    let (_, bytes) = unsafe { inst.serialize_fmu_state(s) };
                    serialized.push(bytes);
                    saved.push(s);
                }
                c
            }
            18 => match saved.len() {
                0 => {
                    let on: bool = fz.rng.gen();
                    let categories = &["logAll", "logEvents", "nonsense"][..fz.rng.gen_range(0..3)];
                    let c = inst.set_debug_logging(on, categories);
                    if c == status::OK || c == status::WARNING {
                        if categories.is_empty() {
                            (error_category, all_category) = (on, on);
                        } else if categories.contains(&"logAll") {
                            all_category = on;
                        }
                    }
                    c
                }
                n => {
                    let c = unsafe { inst.set_fmu_state(saved[fz.rng.gen_range(0..n)]) };
                    // The time of a restored state is the last communication point it carries.
                    let (s, last) =
                        inst.get_real_status(fmi_import::status_kind::LAST_SUCCESSFUL_TIME);
                    if s == status::OK {
                        t = last;
                    }
                    c
                }
            },
            21..=23 => {
                let (c, write) = raw_fmi3(fz, &mut inst, tally);
                is_write = write;
                c
            }
            _ => match serialized.len() {
                0 => inst.deserialize_fmu_state(b"AUVFMUST", &mut std::ptr::null_mut()),
                n => {
                    let mut bytes = serialized[fz.rng.gen_range(0..n)].clone();
                    match fz.rng.gen_range(0..3) {
                        0 if !bytes.is_empty() => {
                            let i = fz.rng.gen_range(0..bytes.len());
                            bytes[i] ^= 1 << fz.rng.gen_range(0..8);
                        }
                        1 => bytes.truncate(fz.rng.gen_range(0..=bytes.len())),
                        _ => {}
                    }
                    let mut s: FmuState = std::ptr::null_mut();
                    let c = inst.deserialize_fmu_state(&bytes, &mut s);
                    if !s.is_null() {
                        saved.push(s);
                    }
                    c
                }
            },
        };
        tally.calls += 1;
        assert!(
            started.elapsed() < Duration::from_secs(5),
            "op {op} took {:?}",
            started.elapsed()
        );
        assert!(
            (status::OK..=status::FATAL).contains(&code),
            "op {op}: status {code}"
        );
        assert_ne!(code, status::FATAL, "op {op}");
        let log = inst.take_log();
        assert!(
            !log.iter().any(|r| r.message.contains("panic")),
            "op {op} panicked inside the FMU: {log:?}"
        );
        tally.overlaps += log.iter().filter(|r| r.message.contains(OVERLAP)).count();
        if op != 20 {
            assert!(
                !log.iter().any(|r| r.message.contains(OVERLAP)),
                "op {op}: {log:?}"
            );
        }
        if code == status::ERROR {
            tally.refused += 1;
            recover = fz.rng.gen_bool(0.6);
            assert!(
                !log.is_empty() || !(error_category || all_category),
                "op {op}: an error without a log line"
            );
            if is_write {
                assert_eq!(
                    contents(&mut inst),
                    before,
                    "op {op}: a refused call changed the instance"
                );
            }
        }
        if code == status::DISCARD {
            tally.discarded += 1;
        }
    }
    for mut s in saved {
        inst.free_fmu_state(&mut s);
    }
    // Whatever happened, reset recovers to a working instance.
    assert_eq!(inst.reset(), status::OK);
    assert_eq!(inst.initialize(0.0, None, |_| status::OK), status::OK);
    assert_eq!(inst.do_step(0.0, 0.1), status::OK);
    tally.sequences += 1;
}

#[test]
fn random_call_sequences_never_panic_hang_or_corrupt() {
    fuzz(false);
}

#[test]
fn random_fmi3_call_sequences_never_panic_hang_or_corrupt() {
    fuzz(true);
}

fn fuzz(v3: bool) {
    let seconds: f64 = std::env::var("AUV_FUZZ_SECONDS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(6.0);
    let seed: u64 = std::env::var("AUV_FUZZ_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(2026);
    let md = model_description();
    let mut fz = Fuzzer {
        rng: Xoshiro256PlusPlus::seed_from_u64(seed),
        variables: md
            .variables
            .iter()
            .map(|v| (v.value_reference, v.var_type))
            .collect(),
        fmi3: v3.then(|| {
            description3()
                .variables
                .iter()
                .filter(|v| v.causality != model_description::Causality::Independent)
                .map(|v| (v.value_reference, v.len(), v.var_type))
                .collect()
        }),
    };
    let mut tally = Tally::default();
    let start = Instant::now();
    let (done_tx, done_rx) = std::sync::mpsc::channel();
    let worker = std::thread::spawn(move || {
        while start.elapsed().as_secs_f64() < seconds {
            run_sequence(&mut fz, &mut tally);
            let _ = done_tx.send(());
        }
        tally
    });
    // The watchdog: every sequence must finish within 20 s.
    loop {
        match done_rx.recv_timeout(Duration::from_secs(20)) {
            Ok(()) => continue,
            Err(std::sync::mpsc::RecvTimeoutError::Disconnected) => break,
            Err(std::sync::mpsc::RecvTimeoutError::Timeout) => {
                panic!(
                    "a call hung: {}",
                    LAST_CALL.lock().map(|s| s.clone()).unwrap_or_default()
                )
            }
        }
    }
    let tally = worker
        .join()
        .expect("the fuzzer found a failure (see above)");
    eprintln!(
        "fuzz over FMI {} (seed {seed}, {:.1} s): {} sequences, {} calls ({} raw fmi3), {} refused, {} discarded, {} steps taken, {} overlapping calls refused",
        if v3 { "3.0" } else { "2.0" },
        start.elapsed().as_secs_f64(),
        tally.sequences,
        tally.calls,
        tally.raw3,
        tally.refused,
        tally.discarded,
        tally.steps_ok,
        tally.overlaps
    );
    assert!(tally.sequences > 10);
}

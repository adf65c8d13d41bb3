//! The batch against the packaged FMU (`make fmu`): the same results on 1 and 2 threads, the environments' episode
//! ends, and refusals that name the call and leave the instance recoverable.

use auv_fmu_native::batch::{Action, Batch, Buffers, Episode, Io, Parameters};
use auv_fmu_native::reward::Reward;
use fmi_import::Fmu;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

fn packaged() -> PathBuf {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let fmu = std::env::var_os("AUV_FMU")
        .map(PathBuf::from)
        .map(|p| if p.is_absolute() { p } else { root.join(p) })
        .unwrap_or_else(|| root.join("target/fmu/auv_fmu.fmu"));
    assert!(
        fmu.exists(),
        "{} not found: run `make fmu` first",
        fmu.display()
    );
    fmu
}

/// The value references of `names`, read from the FMU's own model description (extracted once).
fn vrs(names: &[&str]) -> Vec<u32> {
    static FMU: OnceLock<Fmu> = OnceLock::new();
    let fmu = FMU.get_or_init(|| {
        let dir = Path::new(env!("CARGO_TARGET_TMPDIR"))
            .join(format!("native-env-md-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        Fmu::extract(&packaged(), &dir).unwrap()
    });
    names.iter().map(|n| fmu.vr(n).unwrap()).collect()
}

const N: usize = 4;

struct Run {
    obs: Vec<f32>,
    rewards: Vec<f64>,
    terminated: Vec<bool>,
    truncated: Vec<bool>,
}

fn batch(threads: usize, max_steps: u64) -> (Batch, usize) {
    let outputs: Vec<String> = (1..=11).map(|k| format!("obs_e2e[{k}]")).collect();
    let mut names: Vec<&str> = outputs.iter().map(String::as_str).collect();
    names.extend(["e", "h"]);
    let io = Io {
        inputs: vrs(&["n", "delta_r", "delta_s"]),
        outputs: vrs(&names),
        bools: vrs(&["path_complete"]),
        ints: vrs(&["segment"]),
    };
    let width = io.outputs.len();
    let mut b = Batch::new(&packaged(), N, io, threads).unwrap();
    b.configure(Episode {
        action: Action {
            scale: vec![
                0.5,
                std::f64::consts::FRAC_PI_6,
                std::f64::consts::FRAC_PI_6,
            ],
            offset: vec![0.5, 0.0, 0.0],
        },
        reward: Reward::EndToEnd {
            terms: vec![(0, -5e-3), (9, -5e-3), (10, -5e-3)],
            metres: None,
        },
        fin_rate_weight: None,
        dt: 0.1,
        max_steps,
        min_reward: -1e9,
        n_obs: 11,
        done_bool: 0,
        end_bool: None,
    })
    .unwrap();
    (b, width)
}

fn episode(seed: i32) -> Parameters {
    let switches = vrs(&["autopilot.surge", "autopilot.rudder", "autopilot.elevator"]);
    Parameters {
        ints: (vrs(&["path_seed"]), vec![seed]),
        bools: (switches, vec![false; 3]),
        order: vec![1, 2],
        names: [
            vec![],
            vec!["path_seed".into()],
            vec!["autopilot.*".into()],
            vec![],
        ],
        ..Parameters::default()
    }
}

/// 50 steps of N instances; `skipped` (instance, steps) is not stepped in those steps. The trace, and each
/// instance's time at the end.
fn fly(threads: usize, skipped: Option<(usize, std::ops::Range<usize>)>) -> (Run, Vec<f64>) {
    let (mut b, w) = batch(threads, 50);
    let (mut inputs, mut outputs) = (vec![0.0; N * 3], vec![0.0; N * w]);
    let (mut bools, mut ints) = (vec![0; N], vec![0; N]);
    for i in 0..N {
        let rows = (i * w..(i + 1) * w, i..i + 1);
        b.reset(
            i,
            &episode(i as i32 + 1),
            0.0,
            &mut outputs[rows.0],
            &mut bools[rows.1.clone()],
            &mut ints[rows.1],
        )
        .unwrap();
    }
    let mut run = Run {
        obs: vec![0.0; N * 11],
        rewards: vec![0.0; N],
        terminated: vec![false; N],
        truncated: vec![false; N],
    };
    let mut trace = Run {
        obs: vec![],
        rewards: vec![],
        terminated: vec![],
        truncated: vec![],
    };
    for t in 0..50 {
        let actions: Vec<f64> = (0..N * 3)
            .map(|k| ((t * 7 + k) % 5) as f64 * 0.3 - 0.5)
            .collect();
        let skip: Vec<bool> = match &skipped {
            Some((i, steps)) => (0..N).map(|k| k == *i && steps.contains(&t)).collect(),
            None => vec![],
        };
        b.step(Buffers {
            actions: &actions,
            inputs: &mut inputs,
            outputs: &mut outputs,
            bools: &mut bools,
            ints: &mut ints,
            obs: &mut run.obs,
            rewards: &mut run.rewards,
            terminated: &mut run.terminated,
            truncated: &mut run.truncated,
            skip: &skip,
        })
        .unwrap();
        trace.obs.extend(&run.obs);
        trace.rewards.extend(&run.rewards);
        trace.terminated.extend(&run.terminated);
        trace.truncated.extend(&run.truncated);
    }
    let times = (0..N).map(|i| b.time(i).unwrap()).collect();
    (trace, times)
}

#[test]
fn two_threads_give_the_same_numbers_and_the_step_cap_truncates() {
    let ((one, _), (two, _)) = (fly(1, None), fly(2, None));
    assert_eq!(one.obs, two.obs);
    assert_eq!(one.rewards, two.rewards);
    assert!(one.rewards.iter().all(|r| *r < 0.0 && r.is_finite()));
    // clamped actions, the thrust n = 0.5 a + 0.5: the observations stay normalized
    assert!(one
        .obs
        .iter()
        .all(|o| o.is_finite() && o.abs() <= 1.0 + 1e-6));
    // the cap of 50 steps truncates every episode at the last step, and no earlier
    let last = (49 * N)..(50 * N);
    assert!(one.truncated[last.clone()].iter().all(|t| *t));
    assert!(!one.truncated[..49 * N].iter().any(|t| *t));
    assert!(!one.terminated.iter().any(|t| *t));
}

#[test]
fn a_skipped_instance_is_not_stepped_and_its_rows_stay() {
    let ((all, t_all), (some, t_some)) = (fly(1, None), fly(2, Some((1, 10..20))));
    // instance 1 stood still for 10 of the 50 steps; the others did not notice
    assert!((t_all[1] - 5.0).abs() < 1e-9 && (t_some[1] - 4.0).abs() < 1e-9);
    for i in [0, 2, 3] {
        assert_eq!(t_all[i], t_some[i]);
        for t in 0..50 {
            let (row, rows) = (t * N + i, (t * N + i) * 11..(t * N + i + 1) * 11);
            assert_eq!(all.obs[rows.clone()], some.obs[rows]);
            assert_eq!(all.rewards[row], some.rewards[row]);
        }
    }
    // during the skipped steps its rows hold what its step before them wrote
    for t in 10..20 {
        let rows = |t: usize| (t * N + 1) * 11..(t * N + 2) * 11;
        assert_eq!(some.obs[rows(t)], some.obs[rows(9)]);
        assert_eq!(some.rewards[t * N + 1], some.rewards[9 * N + 1]);
    }
    assert_eq!(all.obs[..10 * N * 11], some.obs[..10 * N * 11]);
    assert_ne!(
        all.obs[(30 * N + 1) * 11..(30 * N + 2) * 11],
        some.obs[(30 * N + 1) * 11..(30 * N + 2) * 11]
    );
}

#[test]
fn a_refused_parameter_names_the_call_and_the_next_reset_recovers() {
    let (mut b, w) = batch(1, 10);
    let (mut outputs, mut bools, mut ints) = (vec![0.0; w], vec![0; 1], vec![0; 1]);
    let bad = Parameters {
        ints: (vrs(&["n_waypoints"]), vec![1]),
        order: vec![1],
        names: [vec![], vec!["n_waypoints".into()], vec![], vec![]],
        ..Parameters::default()
    };
    let err = b
        .reset(0, &bad, 0.0, &mut outputs, &mut bools, &mut ints)
        .unwrap_err();
    assert!(
        err.starts_with("fmi2SetInteger(n_waypoints) returned fmi2Error"),
        "{err}"
    );
    let err = b
        .advance(
            0,
            0.1,
            &[0.5, 0.0, 0.0],
            &mut outputs,
            &mut bools,
            &mut ints,
        )
        .unwrap_err();
    assert!(err.contains("call reset() first"), "{err}");
    b.reset(0, &episode(3), 0.0, &mut outputs, &mut bools, &mut ints)
        .unwrap();
    b.advance(
        0,
        0.1,
        &[0.5, 0.0, 0.0],
        &mut outputs,
        &mut bools,
        &mut ints,
    )
    .unwrap();
    assert!((b.time(0).unwrap() - 0.1).abs() < 1e-12);
    b.close(0);
    assert!(b.get_real(0, &[0]).unwrap_err().contains("closed"));
    assert!(Batch::new(Path::new("/nonexistent.fmu"), 1, Io::default(), 1).is_err());
}

//! A state serialized in one process restores in another and replays bitwise. The test binary runs itself
//! as the second process.

mod common;

use common::*;
use fmi_import::{status, FmuState, Instance};
use std::path::PathBuf;

const CHILD: &str = "AUV_STATE_CHILD_DIR";

fn continue_from(inst: &mut Instance, mut t: f64) -> Vec<u64> {
    let mut out = Vec::new();
    for _ in 0..100 {
        assert_eq!(inst.do_step(t, 0.1), status::OK);
        t += 0.1;
        out.extend(state(inst).iter().map(|v| v.to_bits()));
    }
    out
}

fn encode(bits: &[u64]) -> String {
    bits.iter()
        .map(|b| format!("{b:016x}"))
        .collect::<Vec<_>>()
        .join("\n")
}

/// The second process: deserialize, restore, continue, write the trajectory.
#[test]
fn child_restores_a_state_from_a_file() {
    let Ok(dir) = std::env::var(CHILD) else {
        return; // only meaningful when run by the parent test
    };
    let dir = PathBuf::from(dir);
    let bytes = std::fs::read(dir.join("state.bin")).unwrap();
    let t: f64 = std::fs::read_to_string(dir.join("time"))
        .unwrap()
        .parse()
        .unwrap();
    let mut inst = instance("child");
    let mut s: FmuState = std::ptr::null_mut();
    assert_eq!(inst.deserialize_fmu_state(&bytes, &mut s), status::OK);
    assert_eq!(unsafe { inst.set_fmu_state(s) }, status::OK);
    std::fs::write(dir.join("child.txt"), encode(&continue_from(&mut inst, t))).unwrap();
}

#[test]
fn a_state_serialized_here_replays_bitwise_in_another_process() {
    let dir = std::env::temp_dir().join(format!("auv-fmu-state-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut inst = instance("parent");
    let code = inst.initialize(0.0, None, |i| {
        i.set_integer(&vrs(&["current.model", "current.seed"]), &[2, 42])
            .max(i.set_string(&[vr("waypoints")], &[""]))
    });
    assert_eq!(code, status::OK);
    let mut t = 0.0;
    for _ in 0..123 {
        inst.do_step(t, 0.1);
        t += 0.1;
    }
    let mut s: FmuState = std::ptr::null_mut();
    assert_eq!(inst.get_fmu_state(&mut s), status::OK);
    let (code, bytes) = unsafe { inst.serialize_fmu_state(s) };
    assert_eq!(code, status::OK);
    std::fs::write(dir.join("state.bin"), &bytes).unwrap();
    std::fs::write(dir.join("time"), format!("{t:?}")).unwrap();
    let here = encode(&continue_from(&mut inst, t));
    let run = std::process::Command::new(std::env::current_exe().unwrap())
        .args([
            "--exact",
            "child_restores_a_state_from_a_file",
            "--test-threads=1",
        ])
        .env(CHILD, &dir)
        .output()
        .unwrap();
    assert!(
        run.status.success(),
        "child failed: {}",
        String::from_utf8_lossy(&run.stdout)
    );
    let there = std::fs::read_to_string(dir.join("child.txt")).unwrap();
    std::fs::remove_dir_all(&dir).ok();
    assert_eq!(here, there, "the other process continued differently");
}

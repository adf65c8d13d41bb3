//! The packaged FMU, `target/fmu/auv_fmu.fmu` as `make fmu` writes it (or `$AUV_FMU`): what ships, built
//! by zig against the old glibc baseline, as opposed to the cargo-built library the other tests load.

#![allow(dead_code)]

use fmi_import::Fmu;
use std::path::PathBuf;

pub fn fmu_path() -> PathBuf {
    let path = std::env::var_os("AUV_FMU")
        .filter(|p| !p.is_empty())
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/fmu/auv_fmu.fmu")
        });
    assert!(
        path.exists(),
        "{} does not exist: run `make fmu` first (or set AUV_FMU)",
        path.display()
    );
    path
}

/// The packaged FMU extracted into a folder of its own, removed when dropped.
pub struct Extracted(pub Fmu);

impl Drop for Extracted {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0.dir);
    }
}

/// Extracts the packaged FMU into a fresh folder under the system's temporary folder.
pub fn extract(purpose: &str) -> Extracted {
    let dir = std::env::temp_dir().join(format!("auv-fmu-{purpose}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    Extracted(Fmu::extract(&fmu_path(), &dir).unwrap_or_else(|e| panic!("{e}")))
}

/// An agent FMU of `make agents` (`target/agents/cross_track.fmu`, or the folder `$AUV_AGENTS`), extracted.
pub fn extract_agent(purpose: &str) -> Extracted {
    let folder = std::env::var_os("AUV_AGENTS")
        .filter(|p| !p.is_empty())
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/agents"));
    let path = folder.join("cross_track.fmu");
    assert!(
        path.exists(),
        "{} does not exist: run `make agents` first (or set AUV_AGENTS)",
        path.display()
    );
    let dir = std::env::temp_dir().join(format!("auv-agent-{purpose}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    Extracted(Fmu::extract(&path, &dir).unwrap_or_else(|e| panic!("{e}")))
}

/// Both shipped libraries: the vehicle's and the agents' (one library serves every agent FMU).
pub fn shipped(purpose: &str) -> [Extracted; 2] {
    [extract(purpose), extract_agent(purpose)]
}

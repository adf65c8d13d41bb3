//! The library the benchmarks measure: the one shipped inside the packaged FMU (`make fmu`), extracted into a
//! temporary folder, not a library cargo builds for the host on the side.

use fmi_import::{Fmu, Library};
use std::path::{Path, PathBuf};

/// The packaged FMU and its loaded linux64 binary; the extracted folder is removed when dropped.
pub struct Shipped {
    /// The `.fmu` archive the library came from.
    pub archive: PathBuf,
    pub fmu: Fmu,
    pub lib: Library,
}

impl Shipped {
    /// Extracts `$AUV_FMU` (default `target/fmu/auv_fmu.fmu`) and loads its library. `workspace` is the
    /// workspace root: cargo runs a bench in its package's folder, so a relative `AUV_FMU` is taken from there.
    pub fn extract(workspace: &Path, name: &str) -> Shipped {
        let archive = match std::env::var_os("AUV_FMU") {
            Some(p) if !p.is_empty() => workspace.join(p),
            _ => workspace.join("target/fmu/auv_fmu.fmu"),
        };
        let archive = std::fs::canonicalize(&archive).unwrap_or_else(|e| {
            panic!(
                "{}: {e} (build it with `make fmu`, or point AUV_FMU at the FMU)",
                archive.display()
            )
        });
        let dir = std::env::temp_dir().join(format!("auv-fmu-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir); // left over by a killed run with this process id
        let fmu = Fmu::extract(&archive, &dir).unwrap_or_else(|e| panic!("{e}"));
        let lib = Library::load(&fmu.library_path).unwrap_or_else(|e| panic!("{e}"));
        Shipped { archive, fmu, lib }
    }
}

impl Drop for Shipped {
    fn drop(&mut self) {
        // The library stays mapped until `lib` is dropped after this; unlinking its file first is harmless.
        std::fs::remove_dir_all(&self.fmu.dir).ok();
    }
}

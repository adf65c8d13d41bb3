//! Where the runtime finds its inputs when none is named: in a checkout (the current folder or a parent), else
//! in the bundle it was installed with. An installed wheel lays the bundle out as
//! `BUNDLE/bin/auv-policy-run`, `BUNDLE/configs/scenarios.toml` and `BUNDLE/fmu/auv_fmu.fmu`, so the binary finds
//! the suites and the FMU it shipped with wherever it is called from; in a checkout the executable sits in
//! `target/release/`, whose parent holds neither.

use std::path::{Path, PathBuf};

/// The environment variable that names the FMU (as for the Python package).
pub const FMU_ENV: &str = "AUV_FMU";

/// `relative` in the current folder or the nearest parent that has it.
pub fn in_checkout(relative: &Path) -> Option<PathBuf> {
    let here = std::env::current_dir().ok()?;
    here.ancestors()
        .map(|d| d.join(relative))
        .find(|p| p.is_file())
}

/// `relative` in the bundle beside the running executable (its folder's parent), if it is there.
pub fn in_bundle(relative: &Path) -> Option<PathBuf> {
    let exe = std::env::current_exe().ok()?;
    bundled(&exe, relative)
}

/// `relative` in the bundle of the executable at `exe` (split out so that tests need not move the binary).
pub fn bundled(exe: &Path, relative: &Path) -> Option<PathBuf> {
    let found = exe.parent()?.parent()?.join(relative);
    found.is_file().then_some(found)
}

/// The FMU: `explicit`, else `$AUV_FMU`, else `target/fmu/auv_fmu.fmu` of a checkout, else the bundled one.
pub fn fmu(explicit: Option<&Path>) -> Result<PathBuf, String> {
    if let Some(p) = explicit {
        return Ok(p.to_path_buf());
    }
    if let Some(p) = std::env::var_os(FMU_ENV).filter(|v| !v.is_empty()) {
        return Ok(PathBuf::from(p));
    }
    in_checkout(Path::new("target/fmu/auv_fmu.fmu"))
        .or_else(|| in_bundle(Path::new("fmu/auv_fmu.fmu")))
        .ok_or_else(|| {
            format!(
                "no FMU: pass --fmu FILE, set ${FMU_ENV}, or build target/fmu/auv_fmu.fmu with `make fmu`"
            )
        })
}

/// The suites file: `configs/scenarios.toml` of a checkout, else the bundled one.
pub fn suites() -> Option<PathBuf> {
    let relative = Path::new("configs/scenarios.toml");
    in_checkout(relative).or_else(|| in_bundle(relative))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_bundle_is_found_beside_the_executable_and_nowhere_else() {
        let root = std::env::temp_dir().join(format!("auv-locate-{}", std::process::id()));
        let bin = root.join("bin");
        std::fs::create_dir_all(root.join("configs")).unwrap();
        std::fs::create_dir_all(&bin).unwrap();
        let exe = bin.join("auv-policy-run");
        let rel = Path::new("configs/scenarios.toml");
        assert_eq!(bundled(&exe, rel), None, "no file, no bundle");
        std::fs::write(root.join(rel), "version = 2\n").unwrap();
        assert_eq!(bundled(&exe, rel), Some(root.join(rel)));
        // an executable one level deeper (a checkout's target/release/) does not see it
        assert_eq!(
            bundled(&bin.join("release").join("auv-policy-run"), rel),
            None
        );
        std::fs::remove_dir_all(&root).unwrap();
    }

    #[test]
    fn an_explicit_fmu_wins() {
        let p = Path::new("/some/where.fmu");
        assert_eq!(fmu(Some(p)).unwrap(), p);
    }
}

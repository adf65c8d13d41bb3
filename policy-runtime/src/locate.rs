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

/// What marks the top of a checkout (as for the Python package: `basics.files`).
const CHECKOUT_MARKERS: [&str; 2] = ["Cargo.toml", "python/pyproject.toml"];
/// An installed wheel's bundle folder and the package folder that holds it.
const BUNDLE: (&str, &str) = ("_bundled", "auv_fmu_gym");

/// `path` as a document records it (the evaluation's `suite.file`, `fmu.file`, the controllers' files), never
/// with the writer's machine in it; the Python package records paths by the same rule (`basics.files.recorded_path`).
pub fn recorded(path: &Path) -> String {
    match std::env::current_dir() {
        Ok(here) => recorded_from(path, &here),
        Err(_) => path.display().to_string(),
    }
}

/// `path` (relative to `cwd` when relative): relative to the nearest checkout above it, or, in an installed
/// wheel's bundle, as `auv_fmu_gym/_bundled/...`; else relative to `cwd` where it lies beneath it; else as given
/// (a user's own file).
pub fn recorded_from(path: &Path, cwd: &Path) -> String {
    let here = std::fs::canonicalize(cwd).unwrap_or_else(|_| normalized(cwd));
    let joined = here.join(path);
    // A file that exists is named by its real path, as the Python side's `Path.resolve` names it.
    let full = std::fs::canonicalize(&joined).unwrap_or_else(|_| normalized(&joined));
    let below = |root: &Path| {
        full.strip_prefix(root)
            .ok()
            .map(|p| p.to_string_lossy().into_owned())
    };
    for folder in full.ancestors().skip(1) {
        let in_bundle = folder.file_name().is_some_and(|n| n == BUNDLE.0)
            && folder
                .parent()
                .and_then(Path::file_name)
                .is_some_and(|n| n == BUNDLE.1);
        if in_bundle {
            if let Some(site) = folder.parent().and_then(Path::parent) {
                return below(site).unwrap_or_default();
            }
        }
        if CHECKOUT_MARKERS.iter().all(|m| folder.join(m).is_file()) {
            return below(folder).unwrap_or_default();
        }
    }
    match below(&here) {
        Some(p) if p.is_empty() => ".".into(),
        Some(p) => p,
        None => path.display().to_string(),
    }
}

/// `path` without `.` and with each `..` taken back (the path need not exist).
fn normalized(path: &Path) -> PathBuf {
    let mut out = PathBuf::new();
    for c in path.components() {
        match c {
            std::path::Component::CurDir => {}
            std::path::Component::ParentDir => {
                out.pop();
            }
            other => out.push(other),
        }
    }
    out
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
    fn a_recorded_path_holds_no_folder_of_the_machine() {
        let root = std::env::temp_dir().join(format!("auv-recorded-{}", std::process::id()));
        let checkout = root.join("checkout");
        std::fs::create_dir_all(checkout.join("python")).unwrap();
        std::fs::create_dir_all(checkout.join("configs")).unwrap();
        std::fs::write(checkout.join("Cargo.toml"), "").unwrap();
        std::fs::write(checkout.join("python/pyproject.toml"), "").unwrap();
        std::fs::write(checkout.join("configs/scenarios.toml"), "").unwrap();
        let bundled = root.join("site-packages/auv_fmu_gym/_bundled/fmu");
        std::fs::create_dir_all(&bundled).unwrap();
        std::fs::write(bundled.join("auv_fmu.fmu"), "").unwrap();
        let user = root.join("user");
        std::fs::create_dir_all(&user).unwrap();
        let suites = checkout.join("configs/scenarios.toml");

        // in a checkout: from the checkout, whatever the current folder, named absolute or relative
        assert_eq!(recorded_from(&suites, &user), "configs/scenarios.toml");
        let from_python = Path::new("../configs/scenarios.toml");
        assert_eq!(
            recorded_from(from_python, &checkout.join("python")),
            "configs/scenarios.toml"
        );
        assert_eq!(
            recorded_from(&checkout.join("target/fmu/auv_fmu.fmu"), &user),
            "target/fmu/auv_fmu.fmu",
            "a file not built yet"
        );
        // in a wheel's bundle: from the folder that holds the package
        assert_eq!(
            recorded_from(&bundled.join("auv_fmu.fmu"), &checkout),
            "auv_fmu_gym/_bundled/fmu/auv_fmu.fmu"
        );
        // a folder named _bundled elsewhere is no bundle
        let lookalike = root.join("_bundled/fmu/auv_fmu.fmu");
        assert_eq!(
            recorded_from(&lookalike, &user),
            lookalike.display().to_string()
        );
        // outside both: from the current folder where beneath it, else as given
        assert_eq!(recorded_from(&user.join("mine.json"), &user), "mine.json");
        assert_eq!(recorded_from(&user, &user), ".");
        let elsewhere = root.join("elsewhere/mine.json");
        assert_eq!(
            recorded_from(&elsewhere, &user),
            elsewhere.display().to_string()
        );
        assert_eq!(recorded_from(Path::new("mine.json"), &user), "mine.json");
        std::fs::remove_dir_all(&root).unwrap();
    }

    #[test]
    fn an_explicit_fmu_wins() {
        let p = Path::new("/some/where.fmu");
        assert_eq!(fmu(Some(p)).unwrap(), p);
    }
}

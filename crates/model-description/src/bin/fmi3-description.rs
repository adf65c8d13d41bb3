//! `fmi3-description`: writes the FMI 3.0 `modelDescription.xml` derived from an FMI 2.0 one
//! (`model_description::fmi3`), so that the 2.0 file stays the single source of the interface.
//!
//! `fmi3-description --from modelDescription/modelDescription.xml --out target/fmu3/modelDescription.xml
//! [--shape sonar.closeness=15x15]...`

use std::path::PathBuf;
use std::process::ExitCode;

const USAGE: &str =
    "usage: fmi3-description --from FMI2.xml --out FMI3.xml [--shape NAME=N[xM...]]...";

fn run() -> Result<PathBuf, String> {
    let mut from = None;
    let mut out = None;
    let mut shapes = Vec::new();
    let mut it = std::env::args().skip(1);
    while let Some(flag) = it.next() {
        let mut value = || {
            it.next()
                .ok_or_else(|| format!("{flag} needs a value; {USAGE}"))
        };
        match flag.as_str() {
            "--from" => from = Some(PathBuf::from(value()?)),
            "--out" => out = Some(PathBuf::from(value()?)),
            "--shape" => shapes.push(model_description::fmi3::parse_shape(&value()?)?),
            "-h" | "--help" => return Err(USAGE.into()),
            other => return Err(format!("unknown argument {other:?}; {USAGE}")),
        }
    }
    let from = from.ok_or_else(|| format!("--from is missing; {USAGE}"))?;
    let out = out.ok_or_else(|| format!("--out is missing; {USAGE}"))?;
    let md = model_description::read(&from)?;
    let xml = model_description::fmi3::write(&md, &shapes)
        .map_err(|e| format!("{}: {e}", from.display()))?;
    if let Some(dir) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir)
            .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    }
    let tmp = out.with_extension("xml.partial");
    std::fs::write(&tmp, xml).map_err(|e| format!("cannot write {}: {e}", tmp.display()))?;
    std::fs::rename(&tmp, &out).map_err(|e| format!("cannot write {}: {e}", out.display()))?;
    Ok(out)
}

fn main() -> ExitCode {
    match run() {
        Ok(out) => {
            eprintln!("fmi3-description: wrote {}", out.display());
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("fmi3-description: {e}");
            ExitCode::FAILURE
        }
    }
}

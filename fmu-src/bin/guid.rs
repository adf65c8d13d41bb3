//! `auv-fmu-guid [--write] [modelDescription.xml]`: prints the GUID derived from the model description and the
//! model's behaviour (see `auv_fmu::provenance`); with `--write`, puts it into the file (complete or unchanged).
//! Exit status 1 when the file carries another GUID and `--write` was not given.

use auv_fmu::provenance::{derived_guid, written_guid};
use std::process::ExitCode;

fn run() -> Result<bool, String> {
    let mut write = false;
    let mut path = String::from("modelDescription/modelDescription.xml");
    for a in std::env::args().skip(1) {
        match a.as_str() {
            "--write" => write = true,
            "-h" | "--help" => {
                return Err("usage: auv-fmu-guid [--write] [modelDescription.xml]".into())
            }
            p if !p.starts_with('-') => path = p.to_owned(),
            other => return Err(format!("unknown argument {other:?}")),
        }
    }
    let text = std::fs::read_to_string(&path).map_err(|e| format!("cannot read {path}: {e}"))?;
    let derived = derived_guid(&text).map_err(|e| format!("{path}: {e}"))?;
    let written = written_guid(&text).ok_or_else(|| format!("{path}: no guid attribute"))?;
    println!("{derived}");
    if written == derived {
        return Ok(true);
    }
    if !write {
        eprintln!(
            "auv-fmu-guid: {path} carries {written}, the interface and behaviour give {derived}"
        );
        return Ok(false);
    }
    let updated = text.replacen(
        &format!(" guid=\"{written}\""),
        &format!(" guid=\"{derived}\""),
        1,
    );
    let tmp = format!("{path}.partial");
    std::fs::write(&tmp, updated)
        .and_then(|()| std::fs::rename(&tmp, &path))
        .map_err(|e| {
            let _ = std::fs::remove_file(&tmp);
            format!("cannot write {path}: {e}")
        })?;
    eprintln!(
        "auv-fmu-guid: {path}: {written} -> {derived}; re-evaluate the committed policies and restamp them \
         (auv-fmu-gym restamp), or retrain those whose behaviour moved"
    );
    Ok(true)
}

fn main() -> ExitCode {
    match run() {
        Ok(true) => ExitCode::SUCCESS,
        Ok(false) => ExitCode::FAILURE,
        Err(e) => {
            eprintln!("auv-fmu-guid: {e}");
            ExitCode::from(2)
        }
    }
}

//! `fmu-pack`: writes an FMI 2.0 `.fmu` archive from a model description and a compiled shared library:
//! `modelDescription.xml`, `binaries/linux64/<modelIdentifier>.so` and `documentation/index.html` (generated
//! from the model description). The archive is written to a temporary file and renamed, so it is complete or
//! absent.

use model_description::{Causality, ModelDescription};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use zip::write::SimpleFileOptions;

struct Args {
    model_description: PathBuf,
    library: PathBuf,
    out: PathBuf,
}

const USAGE: &str = "usage: fmu-pack --model-description FILE --library FILE.so --out FILE.fmu";

fn parse_args() -> Result<Args, String> {
    let mut md = None;
    let mut lib = None;
    let mut out = None;
    let mut it = std::env::args().skip(1);
    while let Some(flag) = it.next() {
        let slot = match flag.as_str() {
            "--model-description" => &mut md,
            "--library" => &mut lib,
            "--out" => &mut out,
            "-h" | "--help" => return Err(USAGE.into()),
            other => return Err(format!("unknown argument {other:?}; {USAGE}")),
        };
        *slot = Some(PathBuf::from(
            it.next().ok_or_else(|| format!("{flag} needs a value"))?,
        ));
    }
    Ok(Args {
        model_description: md.ok_or_else(|| format!("--model-description is missing; {USAGE}"))?,
        library: lib.ok_or_else(|| format!("--library is missing; {USAGE}"))?,
        out: out.ok_or_else(|| format!("--out is missing; {USAGE}"))?,
    })
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The documentation page: the model, its capabilities and every variable.
fn documentation(md: &ModelDescription) -> String {
    let mut h = String::new();
    let title = escape(&md.model_name);
    h.push_str(&format!(
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{title}</title>\n<style>\
         body{{font-family:sans-serif;max-width:72em;margin:2em auto;line-height:1.4}}\
         table{{border-collapse:collapse;width:100%}}td,th{{border:1px solid #ccc;padding:2px 6px;text-align:left;vertical-align:top}}\
         th{{background:#eee}}code{{font-size:95%}}</style></head><body>\n<h1>{title}</h1>\n<p>{}</p>\n",
        escape(&md.description)
    ));
    h.push_str(&format!(
        "<p>FMI {} co-simulation, model identifier <code>{}</code>, version {}, GUID <code>{}</code>.</p>\n",
        escape(&md.fmi_version),
        escape(md.model_identifier().unwrap_or("")),
        escape(&md.version),
        escape(&md.guid)
    ));
    h.push_str("<h2>The model</h2>\n<p>The LAUV 6-DOF model (rigid body and added mass at the CO, Coriolis, linear and \
        quadratic damping, body and fin lift, restoring forces; thrust T = 14 n N and two fins with a first-order lag) \
        moves relative to an ocean current. Guidance follows straight segments between waypoints: the closest point \
        gives the arc length <code>s</code> and the Serret-Frenet cross-track and vertical-track errors <code>e</code>, \
        <code>h</code>; line-of-sight angles with look-ahead <code>lookahead</code> give the desired course and \
        elevation. PI/PID autopilots on a 0.1 s clock can drive any actuator (switches <code>autopilot.*</code>); \
        the outputs <code>obs_e2e</code>, <code>obs_ct</code> and <code>obs_vt</code> are the normalized observation \
        vectors of Havenstrom et al. (2021) for the end-to-end, cross-track and vertical-track agents.</p>\n");
    if let Some(cs) = &md.co_simulation {
        h.push_str("<h2>Capabilities</h2>\n<ul>\n");
        for (k, v) in &cs.flags {
            h.push_str(&format!(
                "<li><code>{}</code> = {}</li>\n",
                escape(k),
                escape(v)
            ));
        }
        h.push_str("</ul>\n");
    }
    let d = &md.default_experiment;
    h.push_str(&format!(
        "<h2>Default experiment</h2>\n<p>start {} s, stop {} s, step {} s: the test path flown on the autopilots.</p>\n",
        d.start_time.unwrap_or(0.0),
        d.stop_time.map_or("-".into(), |v| v.to_string()),
        d.step_size.map_or("-".into(), |v| v.to_string())
    ));
    for t in &md.simple_types {
        h.push_str(&format!(
            "<h3>Enumeration <code>{}</code></h3>\n<p>{}</p>\n<ul>\n",
            escape(&t.name),
            escape(&t.description)
        ));
        for i in &t.items {
            h.push_str(&format!(
                "<li>{} <code>{}</code>: {}</li>\n",
                i.value,
                escape(&i.name),
                escape(&i.description)
            ));
        }
        h.push_str("</ul>\n");
    }
    let sections = [
        ("Inputs", vec![Causality::Input]),
        ("Outputs", vec![Causality::Output]),
        (
            "Parameters",
            vec![Causality::Parameter, Causality::CalculatedParameter],
        ),
    ];
    for (title, causalities) in sections {
        h.push_str(&format!(
            "<h2>{title}</h2>\n<table><tr><th>name</th><th>value reference</th><th>type</th><th>causality</th>\
             <th>variability</th><th>unit</th><th>start</th><th>description</th></tr>\n"
        ));
        for v in md
            .variables
            .iter()
            .filter(|v| causalities.contains(&v.causality))
        {
            let ty = v
                .declared_type
                .clone()
                .unwrap_or_else(|| v.var_type.as_str().to_owned());
            h.push_str(&format!(
                "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
                escape(&v.name),
                v.value_reference,
                escape(&ty),
                v.causality.as_str(),
                v.variability.as_str(),
                escape(v.unit.as_deref().unwrap_or("")),
                escape(v.start.as_deref().unwrap_or("")),
                escape(&v.description)
            ));
        }
        h.push_str("</table>\n");
    }
    h.push_str("<h2>Log categories</h2>\n<ul>\n");
    for c in &md.log_categories {
        h.push_str(&format!(
            "<li><code>{}</code>: {}</li>\n",
            escape(&c.name),
            escape(&c.description)
        ));
    }
    h.push_str("</ul>\n</body></html>\n");
    h
}

fn write_archive(tmp: &Path, xml: &str, library: &[u8], id: &str, doc: &str) -> Result<(), String> {
    let file =
        std::fs::File::create(tmp).map_err(|e| format!("cannot create {}: {e}", tmp.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let options = SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    let entries: [(String, &[u8]); 3] = [
        ("modelDescription.xml".into(), xml.as_bytes()),
        (format!("binaries/linux64/{id}.so"), library),
        ("documentation/index.html".into(), doc.as_bytes()),
    ];
    for (name, data) in entries {
        zip.start_file(name.as_str(), options)
            .map_err(|e| format!("zip {name}: {e}"))?;
        zip.write_all(data)
            .map_err(|e| format!("zip {name}: {e}"))?;
    }
    let file = zip.finish().map_err(|e| format!("zip: {e}"))?;
    file.sync_all()
        .map_err(|e| format!("cannot write {}: {e}", tmp.display()))
}

fn run() -> Result<PathBuf, String> {
    let args = parse_args()?;
    let xml = std::fs::read_to_string(&args.model_description)
        .map_err(|e| format!("cannot read {}: {e}", args.model_description.display()))?;
    let md = model_description::parse(&xml)
        .map_err(|e| format!("{}: {e}", args.model_description.display()))?;
    let id = md
        .model_identifier()
        .ok_or_else(|| {
            format!(
                "{}: no <CoSimulation modelIdentifier>",
                args.model_description.display()
            )
        })?
        .to_owned();
    let library = std::fs::read(&args.library)
        .map_err(|e| format!("cannot read {}: {e}", args.library.display()))?;
    if !library.starts_with(b"\x7fELF") {
        return Err(format!(
            "{} is not an ELF shared library",
            args.library.display()
        ));
    }
    if let Some(dir) = args.out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir)
            .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    }
    let tmp = args.out.with_extension("fmu.partial");
    let written = write_archive(&tmp, &xml, &library, &id, &documentation(&md));
    if let Err(e) = written {
        let _ = std::fs::remove_file(&tmp);
        return Err(e);
    }
    std::fs::rename(&tmp, &args.out).map_err(|e| {
        format!(
            "cannot move {} to {}: {e}",
            tmp.display(),
            args.out.display()
        )
    })?;
    Ok(args.out)
}

fn main() -> ExitCode {
    match run() {
        Ok(out) => {
            eprintln!("fmu-pack: wrote {}", out.display());
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("fmu-pack: {e}");
            ExitCode::FAILURE
        }
    }
}

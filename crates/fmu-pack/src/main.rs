//! `fmu-pack`: writes an FMI 2.0 `.fmu` archive from a model description and a compiled shared library:
//! `modelDescription.xml` (stamped with `generationDateAndTime`), `binaries/linux64/<modelIdentifier>.so`,
//! `documentation/index.html` (generated from the model description) and the files of a licenses folder under
//! `documentation/licenses/`. The archive is written to a temporary file and renamed, so it is complete or absent;
//! every entry carries the generation time, so the same inputs give the same bytes.
//!
//! With `--fmi3 FILE` it writes the FMI 3.0 archive instead: FILE (the 3.0 model description that
//! `fmi3-description` derives from the 2.0 one given by `--model-description`) as `modelDescription.xml`, the
//! library as `binaries/x86_64-linux/<modelIdentifier>.so`, the same documentation and license texts.

use model_description::{Causality, ModelDescription};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use zip::write::SimpleFileOptions;

struct Args {
    model_description: PathBuf,
    library: PathBuf,
    out: PathBuf,
    /// `YYYY-MM-DDThh:mm:ssZ`: the source's commit time, not the build's, so that rebuilds are reproducible.
    generation_date: Option<String>,
    licenses: Option<PathBuf>,
    /// An HTML fragment that the documentation page shows after its header (what the model is and how to use it).
    notes: Option<PathBuf>,
    /// Files packed under `resources/` by their names.
    resources: Vec<PathBuf>,
    /// The FMI 3.0 model description: write the 3.0 archive.
    fmi3: Option<PathBuf>,
}

const USAGE: &str = "usage: fmu-pack --model-description FILE --library FILE.so --out FILE.fmu \
                     [--generation-date YYYY-MM-DDThh:mm:ssZ] [--licenses DIR] [--notes FILE.html] [--resource FILE]... \
                     [--fmi3 FMI3-MODEL-DESCRIPTION.xml]";

fn parse_args() -> Result<Args, String> {
    let mut md = None;
    let mut lib = None;
    let mut out = None;
    let mut date = None;
    let mut licenses = None;
    let mut notes = None;
    let mut fmi3 = None;
    let mut resources = Vec::new();
    let mut it = std::env::args().skip(1);
    while let Some(flag) = it.next() {
        if flag == "--resource" {
            resources.push(PathBuf::from(it.next().ok_or("--resource needs a value")?));
            continue;
        }
        let slot = match flag.as_str() {
            "--model-description" => &mut md,
            "--library" => &mut lib,
            "--out" => &mut out,
            "--generation-date" => &mut date,
            "--licenses" => &mut licenses,
            "--notes" => &mut notes,
            "--fmi3" => &mut fmi3,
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
        generation_date: date
            .map(|d| {
                let d = d.to_string_lossy().into_owned();
                parse_date(&d).map(|_| d)
            })
            .transpose()?,
        licenses,
        notes,
        resources,
        fmi3,
    })
}

/// `YYYY-MM-DDThh:mm:ssZ` (the xs:dateTime form FMI asks for, in UTC) as zip's date-time.
fn parse_date(d: &str) -> Result<zip::DateTime, String> {
    let bad = || format!("--generation-date {d:?} is not YYYY-MM-DDThh:mm:ssZ");
    let b = d.as_bytes();
    if b.len() != 20
        || b[4] != b'-'
        || b[7] != b'-'
        || b[10] != b'T'
        || b[13] != b':'
        || b[16] != b':'
        || b[19] != b'Z'
    {
        return Err(bad());
    }
    let field = |r: std::ops::Range<usize>| d[r].parse::<u16>().map_err(|_| bad());
    zip::DateTime::from_date_and_time(
        field(0..4)?,
        field(5..7)? as u8,
        field(8..10)? as u8,
        field(11..13)? as u8,
        field(14..16)? as u8,
        field(17..19)? as u8,
    )
    .map_err(|_| bad())
}

/// The model description with `generationDateAndTime` set on its root element.
fn stamp(xml: &str, date: &str) -> Result<String, String> {
    if xml.contains("generationDateAndTime=") {
        return Err(
            "the model description sets generationDateAndTime itself: fmu-pack stamps it".into(),
        );
    }
    let root = xml
        .find("<fmiModelDescription")
        .ok_or("no <fmiModelDescription> element")?
        + "<fmiModelDescription".len();
    Ok(format!(
        "{} generationDateAndTime=\"{date}\"{}",
        &xml[..root],
        &xml[root..]
    ))
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The documentation page: the model, its capabilities and every variable.
fn documentation(md: &ModelDescription, notes: &str, has_licenses: bool, fmi3: bool) -> String {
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
    if fmi3 {
        h.push_str(
            "<p>This is the FMI 3.0 co-simulation form of the FMU (the same library; instantiation token = the \
             GUID above). Its modelDescription.xml is derived from the FMI 2.0 one, whose variables this page \
             lists: each family of scalars <code>NAME[k]</code> that agree but for their descriptions is one \
             FMI 3.0 array <code>NAME</code> (row-major; its value reference is that of <code>NAME[1]</code>), and \
             the independent variable <code>time</code> has value reference 0.</p>\n",
        );
    }
    if has_licenses {
        h.push_str(
            "<p>The full license texts of the Rust crates linked into the binary are in \
             <a href=\"licenses/index.html\">licenses/</a>.</p>\n",
        );
    }
    h.push_str(notes);
    let choices: Vec<_> = md
        .variables
        .iter()
        .filter_map(|v| v.choices().and_then(Result::ok).map(|c| (v, c)))
        .collect();
    if !choices.is_empty() {
        h.push_str(
            "<h2>Choices</h2>\n<p>Integers (not Enumerations, which libcosim cannot set) whose description ends \
             with their items as <code>Items: 1=rk4; 2=euler</code>; set the number (FMPy and the project's own \
             tools also take the name).</p>\n<ul>\n",
        );
        for (v, items) in choices {
            let list: Vec<String> = items
                .iter()
                .map(|c| format!("{} <code>{}</code>", c.value, escape(&c.name)))
                .collect();
            h.push_str(&format!(
                "<li><code>{}</code> (default {}): {}</li>\n",
                escape(&v.name),
                escape(v.start.as_deref().unwrap_or("")),
                list.join(", ")
            ));
        }
        h.push_str("</ul>\n");
    }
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
        "<h2>Default experiment</h2>\n<p>start {} s, stop {} s, step {} s.</p>\n",
        d.start_time.unwrap_or(0.0),
        d.stop_time.map_or("-".into(), |v| v.to_string()),
        d.step_size.map_or("-".into(), |v| v.to_string())
    ));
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
                escape(&match (&v.unit, &v.display_unit) {
                    (Some(u), Some(d)) => format!("{u} (shown in {d})"),
                    (Some(u), None) => u.clone(),
                    _ => String::new(),
                }),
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

fn write_archive(
    tmp: &Path,
    entries: &[(String, Vec<u8>)],
    time: zip::DateTime,
) -> Result<(), String> {
    let file =
        std::fs::File::create(tmp).map_err(|e| format!("cannot create {}: {e}", tmp.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let options = SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .last_modified_time(time);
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
    let xml = match &args.fmi3 {
        Some(p) => {
            std::fs::read_to_string(p).map_err(|e| format!("cannot read {}: {e}", p.display()))?
        }
        None => xml,
    };
    if args.fmi3.is_some() && !xml.contains("fmiVersion=\"3.0\"") {
        return Err("--fmi3: the file is not an FMI 3.0 model description".into());
    }
    let (xml, time) = match &args.generation_date {
        Some(d) => (stamp(&xml, d)?, parse_date(d)?),
        None => (xml, zip::DateTime::default()),
    };
    let mut entries: Vec<(String, Vec<u8>)> = vec![
        ("modelDescription.xml".into(), xml.into_bytes()),
        (
            if args.fmi3.is_some() {
                format!("binaries/x86_64-linux/{id}.so")
            } else {
                format!("binaries/linux64/{id}.so")
            },
            library,
        ),
    ];
    let notes = match &args.notes {
        Some(p) => {
            std::fs::read_to_string(p).map_err(|e| format!("cannot read {}: {e}", p.display()))?
        }
        None => String::new(),
    };
    let doc = documentation(&md, &notes, args.licenses.is_some(), args.fmi3.is_some());
    entries.push(("documentation/index.html".into(), doc.into_bytes()));
    for r in &args.resources {
        let data = std::fs::read(r).map_err(|e| format!("cannot read {}: {e}", r.display()))?;
        let name = r.file_name().unwrap_or_default().to_string_lossy();
        entries.push((format!("resources/{name}"), data));
    }
    if let Some(dir) = &args.licenses {
        let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
            .map_err(|e| format!("cannot read {}: {e}", dir.display()))?
            .map(|e| e.map(|e| e.path()))
            .collect::<Result<_, _>>()
            .map_err(|e| format!("cannot read {}: {e}", dir.display()))?;
        files.retain(|p| p.is_file());
        files.sort();
        if files.is_empty() {
            return Err(format!("{}: no license files", dir.display()));
        }
        for f in files {
            let data =
                std::fs::read(&f).map_err(|e| format!("cannot read {}: {e}", f.display()))?;
            let name = f.file_name().unwrap_or_default().to_string_lossy();
            entries.push((format!("documentation/licenses/{name}"), data));
        }
    }
    let tmp = args.out.with_extension("fmu.partial");
    let written = write_archive(&tmp, &entries, time);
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

//! The importer on archives a user might hand it: crafted ones are refused before anything is written and leave
//! nothing behind; a good one unpacks whole; the resources location survives folder names that need encoding.

use fmi_import::{Fmu, Library};
use std::io::Write;
use std::path::{Path, PathBuf};
use zip::write::SimpleFileOptions;

fn scratch(name: &str) -> PathBuf {
    let dir =
        std::env::temp_dir().join(format!("fmi-import-archives-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// A zip at `path` with `entries` (name, contents), and a symbolic link `link` -> target if given.
fn archive(path: &Path, entries: &[(&str, &[u8])], link: Option<(&str, &str)>) {
    let mut w = zip::ZipWriter::new(std::fs::File::create(path).unwrap());
    let options = SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    w.start_file("modelDescription.xml", options).unwrap();
    w.write_all(b"<fmiModelDescription/>").unwrap();
    for (name, data) in entries {
        w.start_file(*name, options).unwrap();
        w.write_all(data).unwrap();
    }
    if let Some((name, target)) = link {
        w.add_symlink(name, target, options).unwrap();
    }
    w.finish().unwrap();
}

fn refused(
    name: &str,
    entries: &[(&str, &[u8])],
    link: Option<(&str, &str)>,
    limit: u64,
    why: &str,
) {
    let dir = scratch(name);
    let fmu = dir.join("crafted.fmu");
    archive(&fmu, entries, link);
    let target = dir.join("out");
    let err = Fmu::extract_with_limit(&fmu, &target, limit)
        .err()
        .expect("refused");
    assert!(err.contains(why), "{name}: {err}");
    assert!(err.contains("refused"), "{name}: {err}");
    // Nothing written: no target, no partial folder, nothing outside.
    let left: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(left, ["crafted.fmu"], "{name}: {left:?}");
    assert!(!dir.parent().unwrap().join("evil.txt").exists());
    println!("{name}: {err}");
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn links_escapes_and_bombs_are_refused_before_anything_is_written() {
    let docs: &[(&str, &[u8])] = &[("documentation/readme.txt", b"fine")];
    refused(
        "link-to-passwd",
        docs,
        Some(("documentation/index.html", "/etc/passwd")),
        1 << 20,
        "documentation/index.html\" is a symbolic link",
    );
    refused(
        "binary-link",
        docs,
        Some(("binaries/linux64/m.so", "../../../../usr/lib/libm.so")),
        1 << 20,
        "is a symbolic link",
    );
    refused(
        "dot-dot",
        &[("documentation/ok.txt", b"fine"), ("../evil.txt", b"x")],
        None,
        1 << 20,
        "\"../evil.txt\" leaves the archive's folder",
    );
    refused(
        "absolute",
        &[("/tmp/evil.txt", b"x")],
        None,
        1 << 20,
        "leaves the archive's folder",
    );
    let zeros = vec![0u8; 4 << 20]; // 4 MiB of zeros: a few kB compressed
    refused(
        "bomb",
        &[("resources/zeros.bin", &zeros)],
        None,
        1 << 20,
        "unpacks to more than 1048576 bytes",
    );
}

#[test]
fn a_good_archive_unpacks_whole_and_a_used_folder_is_refused() {
    let dir = scratch("good");
    let fmu = dir.join("good.fmu");
    archive(&fmu, &[("resources/a/b.txt", b"resource")], None);
    let target = dir.join("out");
    // extract reads the model description, which this stub lacks: the archive itself unpacked whole.
    let _ = Fmu::extract(&fmu, &target);
    assert_eq!(
        std::fs::read(target.join("resources/a/b.txt")).unwrap(),
        b"resource"
    );
    let names: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(names.len(), 2, "no partial folder left: {names:?}");
    let err = Fmu::extract(&fmu, &target).err().unwrap();
    assert!(err.contains("exists and is not empty"), "{err}");
    std::fs::remove_dir_all(dir).unwrap();
}

/// The packaged vehicle FMU (built by `make fmu`), if present.
fn vehicle() -> Option<PathBuf> {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..");
    let fmu = std::env::var_os("AUV_FMU")
        .map(PathBuf::from)
        .map(|p| if p.is_absolute() { p } else { root.join(p) })
        .unwrap_or_else(|| root.join("target/fmu/auv_fmu.fmu"));
    fmu.exists().then_some(fmu)
}

#[test]
fn the_resources_location_is_percent_encoded_and_not_resolved_through_links() {
    let Some(vehicle) = vehicle() else {
        panic!("target/fmu/auv_fmu.fmu not found: run `make fmu` first");
    };
    let dir = scratch("uri");
    let odd = dir.join("pct%41dir").join("with space");
    let fmu = Fmu::extract(&vehicle, &odd).unwrap();
    let lib = Library::load(&fmu.library_path).unwrap();
    let expected = format!(
        "file://{}/pct%2541dir/with%20space/resources/",
        std::path::absolute(&dir).unwrap().display()
    );
    assert_eq!(lib.resource_location(), expected);
    let inst = fmi_import::Instance::new(&lib, "uri", &fmu.model_description.guid, false).unwrap();
    drop(inst);
    drop(lib);
    // Through a symbolic link to the folder, the location is the link's, not its target's.
    let link = dir.join("linked");
    std::os::unix::fs::symlink(&odd, &link).unwrap();
    let lib = Library::load(&link.join("binaries/linux64/auv_fmu.so")).unwrap();
    assert!(
        lib.resource_location().ends_with("/linked/resources/"),
        "{}",
        lib.resource_location()
    );
    drop(lib);
    std::fs::remove_dir_all(dir).unwrap();
}

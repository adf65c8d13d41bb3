//! What the packaged FMU ships beside the library: its model description stamped with the commit's date, the
//! documentation a co-simulation user needs, and the license texts of every crate linked into the binary.

mod packaged;

fn read(dir: &std::path::Path, name: &str) -> String {
    std::fs::read_to_string(dir.join(name)).unwrap_or_else(|e| panic!("{name}: {e}"))
}

#[test]
fn the_archive_ships_documentation_licenses_and_a_stamped_model_description() {
    let fmu = packaged::extract("packaging");
    let dir = &fmu.0.dir;
    let source = std::fs::read_to_string(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("modelDescription/modelDescription.xml"),
    )
    .unwrap();
    let shipped = read(dir, "modelDescription.xml");
    // Only the generation time is added, in the xs:dateTime form, UTC.
    let at = shipped
        .find(" generationDateAndTime=\"")
        .expect("generationDateAndTime")
        + 24;
    let date = &shipped[at..at + 20];
    assert!(
        date.len() == 20 && date.ends_with('Z') && &date[10..11] == "T",
        "{date}"
    );
    assert_eq!(
        shipped.replace(&format!(" generationDateAndTime=\"{date}\""), ""),
        source
    );

    let doc = read(dir, "documentation/index.html");
    for needed in [
        "setpoint.course_external",
        "u_d_cmd",
        "start.align_to_path",
        "turns the vehicle to port",
        "pitches the nose down",
        "Havenstrom",
        "<code>gauss_markov</code>",
        "licenses/index.html",
    ] {
        assert!(
            doc.contains(needed),
            "documentation/index.html lacks {needed:?}"
        );
    }
    // It cites nothing the archive does not hold.
    assert!(!doc.contains("MODEL.md") && !shipped.contains("MODEL.md"));

    let crates = read(dir, "documentation/licenses/crates.txt");
    let licenses = read(dir, "documentation/licenses/index.html");
    for line in crates.lines() {
        let name = line.split_whitespace().next().unwrap();
        assert!(licenses.contains(name), "no license text for {name}");
    }
    assert!(crates.lines().any(|l| l.starts_with("nalgebra ")));
}

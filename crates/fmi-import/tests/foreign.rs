//! The importer against an FMU this project did not write: `tests/c/foreign.c`, compiled here with the system C
//! compiler and packaged on the spot. A Van der Pol oscillator checked against the same integration in Rust,
//! feedthrough of every variable type, a resource file read through the (percent-encoded) resources location
//! under folder names that need encoding, and log messages sent with a NULL component environment.

use fmi_import::{status, Fmu, Instance, Library};
use std::io::Write;
use std::path::{Path, PathBuf};
use zip::write::SimpleFileOptions;

const GUID: &str = "{f0e1d2c3-foreign-test-fmu}";

const MODEL_DESCRIPTION: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="foreign" guid="{f0e1d2c3-foreign-test-fmu}" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="foreign" canHandleVariableCommunicationStepSize="true"/>
  <ModelVariables>
    <ScalarVariable name="x0" valueReference="0" causality="output" variability="continuous" initial="exact"><Real start="2"/></ScalarVariable>
    <ScalarVariable name="x1" valueReference="1" causality="output" variability="continuous" initial="exact"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="mu" valueReference="2" causality="parameter" variability="fixed"><Real start="1"/></ScalarVariable>
    <ScalarVariable name="real_in" valueReference="3" causality="input" variability="continuous"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="real_out" valueReference="4" causality="output" variability="continuous"><Real/></ScalarVariable>
    <ScalarVariable name="resource_value" valueReference="5" causality="output" variability="constant" initial="exact"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="int_in" valueReference="10" causality="input" variability="discrete"><Integer start="0"/></ScalarVariable>
    <ScalarVariable name="int_out" valueReference="11" causality="output" variability="discrete"><Integer/></ScalarVariable>
    <ScalarVariable name="bool_in" valueReference="20" causality="input" variability="discrete"><Boolean start="false"/></ScalarVariable>
    <ScalarVariable name="bool_out" valueReference="21" causality="output" variability="discrete"><Boolean/></ScalarVariable>
    <ScalarVariable name="string_in" valueReference="30" causality="input" variability="discrete"><String start=""/></ScalarVariable>
    <ScalarVariable name="string_out" valueReference="31" causality="output" variability="discrete"><String/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1"/><Unknown index="2"/><Unknown index="5" dependencies="4"/><Unknown index="6" dependencies=""/>
      <Unknown index="8" dependencies="7"/><Unknown index="10" dependencies="9"/><Unknown index="12" dependencies="11"/>
    </Outputs>
  </ModelStructure>
</fmiModelDescription>
"#;

fn scratch(name: &str) -> PathBuf {
    let dir =
        std::env::temp_dir().join(format!("fmi-import-foreign-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Compiles tests/c/foreign.c and packages it with its model description and resources/data.txt.
fn build_foreign(dir: &Path) -> PathBuf {
    let source = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/c/foreign.c");
    let library = dir.join("foreign.so");
    let cc = std::env::var("CC").unwrap_or_else(|_| "cc".into());
    let out = std::process::Command::new(&cc)
        .args([
            "-shared",
            "-fPIC",
            "-O1",
            "-ffp-contract=off",
            "-fvisibility=hidden",
            "-Wall",
            "-Werror",
            "-o",
        ])
        .arg(&library)
        .arg(&source)
        .arg("-lm")
        .output()
        .unwrap_or_else(|e| panic!("cannot run the C compiler {cc}: {e}"));
    assert!(
        out.status.success(),
        "{cc} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let fmu = dir.join("foreign.fmu");
    let mut w = zip::ZipWriter::new(std::fs::File::create(&fmu).unwrap());
    let options = SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    for (name, data) in [
        (
            "modelDescription.xml",
            MODEL_DESCRIPTION.as_bytes().to_vec(),
        ),
        (
            "binaries/linux64/foreign.so",
            std::fs::read(&library).unwrap(),
        ),
        ("resources/data.txt", b"42.5\n".to_vec()),
    ] {
        w.start_file(name, options).unwrap();
        w.write_all(&data).unwrap();
    }
    w.finish().unwrap();
    fmu
}

/// The same explicit Euler as foreign.c: 1 ms internal steps.
fn van_der_pol(mu: f64, steps: usize) -> (f64, f64) {
    let (mut x0, mut x1) = (2.0_f64, 0.0_f64);
    for _ in 0..steps {
        let (a, b) = (x0, x1);
        x0 = a + 1e-3 * b;
        x1 = b + 1e-3 * (mu * (1.0 - a * a) * b - a);
    }
    (x0, x1)
}

#[test]
fn a_foreign_fmu_reads_its_resources_steps_and_passes_every_type_through() {
    let dir = scratch("fmu");
    let fmu_file = build_foreign(&dir);
    // Folder names that a raw `file://` + path would garble: a literal %41 and a space.
    let target = dir.join("pct%41dir").join("with space");
    let fmu = Fmu::extract(&fmu_file, &target).unwrap();
    let lib = Library::load(&fmu.library_path).unwrap();
    let mut inst = Instance::new(&lib, "foreign", GUID, true).unwrap();
    // Logged with a NULL environment while instantiating: routed to this instance's log, not dropped.
    let log = inst.take_log();
    assert!(
        log.iter().any(|r| r.message.starts_with("read 42.5 from")
            && r.message.contains("pct%41dir/with space")),
        "{log:?}"
    );
    let vr = |n: &str| fmu.vr(n).unwrap();
    let mut real = [0.0; 1];
    assert_eq!(
        inst.get_real(&[vr("resource_value")], &mut real),
        status::OK
    );
    assert_eq!(real[0], 42.5);

    let mu = 0.7;
    let code = inst.initialize(0.0, None, |i| i.set_real(&[vr("mu")], &[mu]));
    assert_eq!(code, status::OK);
    let mut t = 0.0;
    for _ in 0..500 {
        assert_eq!(inst.do_step(t, 0.01), status::OK);
        t += 0.01;
    }
    let mut x = [0.0; 2];
    assert_eq!(inst.get_real(&[vr("x0"), vr("x1")], &mut x), status::OK);
    let (x0, x1) = van_der_pol(mu, 5000);
    assert_eq!(
        (x[0], x[1]),
        (x0, x1),
        "the importer hands the values through unchanged"
    );

    assert_eq!(inst.set_real(&[vr("real_in")], &[-1.25e-300]), status::OK);
    assert_eq!(inst.set_integer(&[vr("int_in")], &[i32::MIN]), status::OK);
    assert_eq!(inst.set_boolean(&[vr("bool_in")], &[true]), status::OK);
    assert_eq!(
        inst.set_string(&[vr("string_in")], &["héllo; wörld %s %d"]),
        status::OK
    );
    assert_eq!(inst.get_real(&[vr("real_out")], &mut real), status::OK);
    let mut int = [0; 1];
    assert_eq!(inst.get_integer(&[vr("int_out")], &mut int), status::OK);
    let mut boolean = [false; 1];
    assert_eq!(
        inst.get_boolean(&[vr("bool_out")], &mut boolean),
        status::OK
    );
    let (code, strings) = inst.get_string(&[vr("string_out")]);
    assert_eq!(code, status::OK);
    assert_eq!((real[0], int[0], boolean[0]), (-1.25e-300, i32::MIN, true));
    assert_eq!(strings, ["héllo; wörld %s %d"]);
    assert_eq!(inst.terminate(), status::OK);
    drop(inst);
    drop(lib);
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn a_foreign_fmu_that_cannot_read_its_resources_fails_to_instantiate_with_its_reason() {
    let dir = scratch("missing");
    let fmu_file = build_foreign(&dir);
    let fmu = Fmu::extract(&fmu_file, &dir.join("x y")).unwrap();
    std::fs::remove_file(fmu.dir.join("resources/data.txt")).unwrap();
    let lib = Library::load(&fmu.library_path).unwrap();
    let err = Instance::new(&lib, "foreign", GUID, true)
        .err()
        .expect("NULL instance");
    assert!(
        err.contains("cannot read") && err.contains("x y/resources/data.txt"),
        "{err}"
    );
    drop(lib);
    std::fs::remove_dir_all(dir).unwrap();
}

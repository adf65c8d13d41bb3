//! The committed GUID is the one derived from the model description and the model's behaviour, so that it changes
//! exactly when the interface or the behaviour does (and a policy trained on another model is refused).

use auv_fmu::provenance::{derived_guid, written_guid};

#[test]
fn the_guid_is_derived_from_the_interface_and_the_behaviour() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/modelDescription/modelDescription.xml"
    );
    let text = std::fs::read_to_string(path).unwrap();
    let written = written_guid(&text).expect("a guid attribute");
    let derived = derived_guid(&text).unwrap();
    assert_eq!(
        written, derived,
        "the interface or the behaviour changed: run `make guid`, re-evaluate the committed policies on the new FMU \
         (auv-policy-run suite, compare the rows) and restamp them (auv-fmu-gym restamp), or retrain those whose \
         behaviour moved, in the same commit"
    );
    // Any change of the interface moves it.
    let renamed = text.replacen("name=\"lookahead\"", "name=\"look_ahead\"", 1);
    assert_ne!(derived_guid(&renamed).unwrap(), derived);
}

//! Where the FMU's GUID comes from: the model description without its GUID (and without the generation date that
//! fmu-pack stamps), followed by the behaviour fingerprint of [`crate::model::fingerprint`], as a name-based UUID.
//! The GUID therefore changes exactly when the interface or the behaviour changes; `tests/provenance.rs` fails
//! when the committed one is not the derived one, and `make guid` writes it.

/// `text` with the value of its root element's `guid` attribute emptied and any `generationDateAndTime` removed.
pub fn without_guid_and_date(text: &str) -> Result<String, String> {
    let root = text
        .find("<fmiModelDescription")
        .ok_or("no <fmiModelDescription> element")?;
    let end = root
        + text[root..]
            .find('>')
            .ok_or("unterminated <fmiModelDescription>")?;
    let mut head = text[root..end].to_owned();
    for attribute in [" guid=\"", " generationDateAndTime=\""] {
        if let Some(at) = head.find(attribute) {
            let value = at + attribute.len();
            let close = value + head[value..].find('"').ok_or("unterminated attribute")?;
            if attribute == " guid=\"" {
                head.replace_range(value..close, "");
            } else {
                head.replace_range(at..close + 1, "");
            }
        } else if attribute == " guid=\"" {
            return Err("the model description has no guid attribute".into());
        }
    }
    Ok(format!("{}{head}{}", &text[..root], &text[end..]))
}

/// The GUID the model description `text` must carry, given the model's behaviour.
pub fn derived_guid(text: &str) -> Result<String, String> {
    let mut bytes = without_guid_and_date(text)?.into_bytes();
    bytes.push(b'\n');
    bytes.extend_from_slice(crate::model::fingerprint::behaviour().as_bytes());
    Ok(fmi_slave::guid::name_based(&bytes))
}

/// The GUID written in `text`.
pub fn written_guid(text: &str) -> Option<&str> {
    let at = text.find(" guid=\"")? + 7;
    Some(&text[at..at + text[at..].find('"')?])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_guid_and_the_date_do_not_count() {
        let a = "<?xml?>\n<fmiModelDescription fmiVersion=\"2.0\" guid=\"{1}\" x=\"y\">\n<a/>";
        let b = "<?xml?>\n<fmiModelDescription generationDateAndTime=\"2026-01-01T00:00:00Z\" fmiVersion=\"2.0\" guid=\"{2}\" x=\"y\">\n<a/>";
        assert_eq!(without_guid_and_date(a), without_guid_and_date(b));
        assert_eq!(
            without_guid_and_date(a).unwrap(),
            "<?xml?>\n<fmiModelDescription fmiVersion=\"2.0\" guid=\"\" x=\"y\">\n<a/>"
        );
        assert_ne!(
            without_guid_and_date(a),
            without_guid_and_date(&a.replace("x=\"y\"", "x=\"z\""))
        );
        assert_eq!(written_guid(a), Some("{1}"));
        assert!(without_guid_and_date("<fmiModelDescription x=\"1\">").is_err());
    }
}

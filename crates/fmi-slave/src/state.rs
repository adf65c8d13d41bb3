//! Saved FMU states and their serialized form.
//!
//! Layout (little-endian): the table's 8-byte magic, format version (u32), GUID length (u32) and bytes, payload
//! length (u64) and payload (the snapshot as JSON, floats round-tripped exactly), then an FNV-1a 64 checksum of
//! all bytes before it. Every field is checked before anything is used, so a truncated, corrupted or foreign
//! buffer is refused without reading past its end.

use super::instance::{Machine, Model, Snapshot};
use super::table::Table;

pub const FORMAT_VERSION: u32 = 1;
/// A tag that marks a live saved state behind an `fmi2FMUstate` pointer.
pub const STATE_TAG: u64 = 0x4155_5653_5441_5445;

/// What an `fmi2FMUstate` points to.
pub struct SavedState<M: Model> {
    pub tag: u64,
    pub snapshot: Snapshot<M>,
}

fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, b| {
        (h ^ u64::from(*b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

pub fn serialize<M: Model>(snapshot: &Snapshot<M>, table: &Table) -> Result<Vec<u8>, String> {
    let guid = &table.guid;
    let payload =
        serde_json::to_vec(snapshot).map_err(|e| format!("cannot serialize the state: {e}"))?;
    let mut out = Vec::with_capacity(payload.len() + 64);
    out.extend_from_slice(&table.state_magic);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    out.extend_from_slice(&(guid.len() as u32).to_le_bytes());
    out.extend_from_slice(guid.as_bytes());
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(&payload);
    let sum = fnv1a(&out);
    out.extend_from_slice(&sum.to_le_bytes());
    Ok(out)
}

/// Reads fields off the front of a buffer, refusing to go past its end.
struct Cursor<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl<'a> Cursor<'a> {
    fn take(&mut self, n: usize, what: &str) -> Result<&'a [u8], String> {
        let end = self
            .at
            .checked_add(n)
            .filter(|end| *end <= self.bytes.len())
            .ok_or_else(|| format!("the buffer is truncated: it ends inside the {what}"))?;
        let slice = &self.bytes[self.at..end];
        self.at = end;
        Ok(slice)
    }

    fn u32(&mut self, what: &str) -> Result<u32, String> {
        Ok(u32::from_le_bytes(
            self.take(4, what)?.try_into().expect("4 bytes"),
        ))
    }

    fn u64(&mut self, what: &str) -> Result<u64, String> {
        Ok(u64::from_le_bytes(
            self.take(8, what)?.try_into().expect("8 bytes"),
        ))
    }
}

pub fn deserialize<M: Model>(bytes: &[u8], table: &Table) -> Result<Snapshot<M>, String> {
    let guid = &table.guid;
    let mut c = Cursor { bytes, at: 0 };
    if c.take(8, "header")? != table.state_magic {
        return Err(format!(
            "not a serialized {} state (bad magic)",
            table.model_name
        ));
    }
    let version = c.u32("format version")?;
    if version != FORMAT_VERSION {
        return Err(format!(
            "serialized state format version {version}; this FMU reads version {FORMAT_VERSION}"
        ));
    }
    let guid_len = c.u32("GUID length")? as usize;
    let theirs = c.take(guid_len, "GUID")?;
    if theirs != guid.as_bytes() {
        return Err(format!(
            "the state belongs to another model (GUID {}), not {guid}",
            String::from_utf8_lossy(theirs)
        ));
    }
    let payload_len =
        usize::try_from(c.u64("payload length")?).map_err(|_| "payload too long".to_string())?;
    let payload = c.take(payload_len, "payload")?;
    let body_end = c.at;
    let sum = c.u64("checksum")?;
    if c.at != bytes.len() {
        return Err(format!(
            "{} unexpected bytes after the state",
            bytes.len() - c.at
        ));
    }
    if fnv1a(&bytes[..body_end]) != sum {
        return Err("checksum mismatch: the state is corrupted".into());
    }
    let snapshot: Snapshot<M> = serde_json::from_slice(payload)
        .map_err(|e| format!("the state's payload is invalid: {e}"))?;
    if !table.fits(&snapshot.values) {
        return Err("the state's variables do not match this model".into());
    }
    if snapshot.model.is_none()
        && matches!(
            snapshot.machine,
            Machine::StepComplete | Machine::StepFailed
        )
    {
        return Err("the state claims a running model but holds none".into());
    }
    Ok(snapshot)
}

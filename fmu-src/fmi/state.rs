//! Saved FMU states and their serialized form.
//!
//! Layout (little-endian): magic `AUVFMUST`, format version (u32), GUID length (u32) and bytes, payload length
//! (u64) and payload (the snapshot as JSON, floats round-tripped exactly), then an FNV-1a 64 checksum of all
//! bytes before it. Every field is checked before anything is used, so a truncated, corrupted or foreign
//! buffer is refused without reading past its end.

use super::instance::{Machine, Snapshot};
use super::variables::GUID;

const MAGIC: &[u8; 8] = b"AUVFMUST";
pub const FORMAT_VERSION: u32 = 1;
/// A tag that marks a live saved state behind an `fmi2FMUstate` pointer.
pub const STATE_TAG: u64 = 0x4155_5653_5441_5445;

/// What an `fmi2FMUstate` points to.
pub struct SavedState {
    pub tag: u64,
    pub snapshot: Snapshot,
}

fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, b| {
        (h ^ u64::from(*b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

pub fn serialize(snapshot: &Snapshot) -> Result<Vec<u8>, String> {
    let payload =
        serde_json::to_vec(snapshot).map_err(|e| format!("cannot serialize the state: {e}"))?;
    let mut out = Vec::with_capacity(payload.len() + 64);
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    out.extend_from_slice(&(GUID.len() as u32).to_le_bytes());
    out.extend_from_slice(GUID.as_bytes());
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

pub fn deserialize(bytes: &[u8]) -> Result<Snapshot, String> {
    let mut c = Cursor { bytes, at: 0 };
    if c.take(8, "header")? != MAGIC {
        return Err("not a serialized auv_fmu state (bad magic)".into());
    }
    let version = c.u32("format version")?;
    if version != FORMAT_VERSION {
        return Err(format!(
            "serialized state format version {version}; this FMU reads version {FORMAT_VERSION}"
        ));
    }
    let guid_len = c.u32("GUID length")? as usize;
    let guid = c.take(guid_len, "GUID")?;
    if guid != GUID.as_bytes() {
        return Err(format!(
            "the state belongs to another model (GUID {}), not {GUID}",
            String::from_utf8_lossy(guid)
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
    let snapshot: Snapshot = serde_json::from_slice(payload)
        .map_err(|e| format!("the state's payload is invalid: {e}"))?;
    if !snapshot.values.has_table_shape() {
        return Err("the state's variables do not match this model".into());
    }
    if snapshot.sim.is_none()
        && matches!(
            snapshot.machine,
            Machine::StepComplete | Machine::StepFailed
        )
    {
        return Err("the state claims a running model but holds none".into());
    }
    Ok(snapshot)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::variables::Values;
    use crate::model::simulator::{Config, Inputs, Simulator};

    fn snapshot() -> Snapshot {
        let mut sim = Simulator::new(Config::default(), 0.0, &Inputs::default()).unwrap();
        for _ in 0..30 {
            sim.step(0.1, &Inputs::default());
        }
        Snapshot {
            machine: Machine::StepComplete,
            values: Values::default(),
            sim: Some(sim),
            start_time: 0.0,
            stop_time: Some(100.0),
            time: 3.0,
            terminated: false,
        }
    }

    #[test]
    fn round_trip_is_exact() {
        let s = snapshot();
        let bytes = serialize(&s).unwrap();
        assert_eq!(deserialize(&bytes).unwrap(), s);
    }

    #[test]
    fn truncated_corrupted_and_foreign_buffers_are_refused() {
        let bytes = serialize(&snapshot()).unwrap();
        for n in [0, 3, 8, 12, 20, bytes.len() / 2, bytes.len() - 1] {
            assert!(deserialize(&bytes[..n]).is_err(), "truncated to {n}");
        }
        for i in (0..bytes.len()).step_by(97) {
            let mut b = bytes.clone();
            b[i] ^= 0x20;
            assert!(deserialize(&b).is_err(), "flipped byte {i}");
        }
        let mut long = bytes.clone();
        long.push(0);
        assert!(deserialize(&long).unwrap_err().contains("unexpected bytes"));
        let mut foreign = bytes.clone();
        let at = 16;
        foreign[at] = b'X';
        assert!(deserialize(&foreign).unwrap_err().contains("another model"));
        let mut huge = bytes.clone();
        let len_at = 16 + GUID.len();
        huge[len_at..len_at + 8].copy_from_slice(&u64::MAX.to_le_bytes());
        assert!(deserialize(&huge).unwrap_err().contains("truncated"));
    }
}

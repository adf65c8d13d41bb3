//! Name-based GUIDs: an FMU's GUID made from what it is (its interface and its behaviour, or its policy), so that it
//! changes exactly when they change and two different FMUs never share one.

/// FNV-1a 64 from `seed`.
fn fnv1a(bytes: &[u8], seed: u64) -> u64 {
    bytes.iter().fold(seed, |h, b| {
        (h ^ u64::from(*b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// A name-based UUID (version 8, RFC 9562) of `bytes`, braced as FMI GUIDs are: 128 bits from two FNV-1a 64
/// passes (the second seeded by the first). A change detector, not a cryptographic hash.
pub fn name_based(bytes: &[u8]) -> String {
    let a = fnv1a(bytes, 0xcbf2_9ce4_8422_2325);
    let b = fnv1a(bytes, a ^ 0x9e37_79b9_7f4a_7c15);
    let b = (b & 0x3fff_ffff_ffff_ffff) | 0x8000_0000_0000_0000; // RFC 9562 variant
    let a = (a & 0xffff_ffff_ffff_0fff) | 0x0000_0000_0000_8000; // version 8
    format!(
        "{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}",
        a >> 32,
        (a >> 16) & 0xffff,
        a & 0xffff,
        b >> 48,
        b & 0xffff_ffff_ffff
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_braced_version_8_uuid_of_the_bytes() {
        let g = name_based(b"{}");
        assert_eq!(g.len(), 38);
        assert_eq!(&g[15..16], "8", "version 8: {g}");
        assert!("89ab".contains(&g[20..21]), "RFC 9562 variant: {g}");
        assert_eq!(name_based(b"{}"), g);
        assert_ne!(name_based(b"{} "), g);
    }
}

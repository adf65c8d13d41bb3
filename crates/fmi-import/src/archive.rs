//! Unpacking an FMU a user hands us, safely: every entry is checked before anything is written, the archive is
//! unpacked into a temporary folder beside the target and renamed onto it at the end, so that the target is
//! complete or absent.
//!
//! Refused, with the entry named: symbolic links (the standard forbids links in an FMU; a link would let a
//! `documentation/index.html -> /etc/passwd` or a binary pointing at a library outside the archive through),
//! entries that leave the folder (`..`, absolute paths), and archives that unpack past a size limit (their declared
//! sizes, and the bytes actually written, which a crafted archive may understate).

use std::io::{Read, Write};
use std::path::{Component, Path, PathBuf};

/// The default limit on the unpacked size (the vehicle FMU unpacks to about 4 MB).
pub const MAX_UNPACKED_BYTES: u64 = 1 << 30;

const S_IFMT: u32 = 0o170_000;
const S_IFLNK: u32 = 0o120_000;

/// Unpacks `fmu` into `dir`, which must not exist or be an empty folder.
pub fn unpack(fmu: &Path, dir: &Path, limit: u64) -> Result<(), String> {
    let file =
        std::fs::File::open(fmu).map_err(|e| format!("cannot open {}: {e}", fmu.display()))?;
    let mut archive = zip::ZipArchive::new(file)
        .map_err(|e| format!("{} is not an FMU archive: {e}", fmu.display()))?;
    let refuse = |why: String| format!("{}: refused: {why}", fmu.display());

    // Every entry checked before anything is written.
    let mut plan: Vec<(usize, PathBuf, bool)> = Vec::with_capacity(archive.len());
    let mut declared: u64 = 0;
    for i in 0..archive.len() {
        let entry = archive
            .by_index_raw(i)
            .map_err(|e| refuse(format!("entry {i} cannot be read: {e}")))?;
        let name = entry.name().to_owned();
        if entry.unix_mode().is_some_and(|m| m & S_IFMT == S_IFLNK) {
            return Err(refuse(format!(
                "entry {name:?} is a symbolic link (the standard forbids links in an FMU)"
            )));
        }
        let relative = safe_relative(&name)
            .ok_or_else(|| refuse(format!("entry {name:?} leaves the archive's folder")))?;
        declared = declared.saturating_add(entry.size());
        if declared > limit {
            return Err(refuse(format!(
                "it unpacks to more than {limit} bytes (by its declared sizes, at entry {name:?})"
            )));
        }
        plan.push((i, relative, entry.is_dir()));
    }

    match std::fs::read_dir(dir) {
        Ok(mut entries) => {
            if entries.next().is_some() {
                return Err(format!(
                    "{} exists and is not empty: unpack into a new folder",
                    dir.display()
                ));
            }
        }
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {}
        Err(e) => return Err(format!("{}: {e}", dir.display())),
    }
    let parent = dir
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    std::fs::create_dir_all(parent)
        .map_err(|e| format!("cannot create {}: {e}", parent.display()))?;
    let leaf = dir
        .file_name()
        .ok_or_else(|| format!("{}: not a folder name", dir.display()))?;
    let partial = parent.join(format!(
        ".{}.partial-{}",
        leaf.to_string_lossy(),
        std::process::id()
    ));
    let _ = std::fs::remove_dir_all(&partial);

    let written = (|| {
        std::fs::create_dir(&partial)
            .map_err(|e| format!("cannot create {}: {e}", partial.display()))?;
        let mut total: u64 = 0;
        for (i, relative, is_dir) in &plan {
            let target = partial.join(relative);
            if *is_dir {
                std::fs::create_dir_all(&target)
                    .map_err(|e| format!("cannot create {}: {e}", target.display()))?;
                continue;
            }
            if let Some(p) = target.parent() {
                std::fs::create_dir_all(p)
                    .map_err(|e| format!("cannot create {}: {e}", p.display()))?;
            }
            let mut entry = archive
                .by_index(*i)
                .map_err(|e| refuse(format!("entry {} cannot be read: {e}", relative.display())))?;
            let mut out = std::fs::File::create(&target)
                .map_err(|e| format!("cannot write {}: {e}", target.display()))?;
            // At most what is left of the limit, plus one byte to notice an archive that lied about its sizes.
            let mut reader = (&mut entry).take(limit - total + 1);
            let n = std::io::copy(&mut reader, &mut out).map_err(|e| {
                refuse(format!(
                    "entry {} cannot be unpacked: {e}",
                    relative.display()
                ))
            })?;
            total += n;
            if total > limit {
                return Err(refuse(format!(
                    "it unpacks to more than {limit} bytes (entry {} is larger than it declares)",
                    relative.display()
                )));
            }
            out.flush()
                .map_err(|e| format!("cannot write {}: {e}", target.display()))?;
        }
        if dir.exists() {
            std::fs::remove_dir(dir)
                .map_err(|e| format!("cannot replace {}: {e}", dir.display()))?;
        }
        std::fs::rename(&partial, dir).map_err(|e| {
            format!(
                "cannot move {} to {}: {e}",
                partial.display(),
                dir.display()
            )
        })
    })();
    if written.is_err() {
        let _ = std::fs::remove_dir_all(&partial);
    }
    written
}

/// `name` as a relative path inside the archive's folder, or None if it is absolute or climbs out with `..`.
fn safe_relative(name: &str) -> Option<PathBuf> {
    if name.starts_with('/') || name.starts_with('\\') || name.contains('\0') {
        return None;
    }
    let mut out = PathBuf::new();
    for part in Path::new(&name.replace('\\', "/")).components() {
        match part {
            Component::Normal(p) => out.push(p),
            Component::CurDir => {}
            Component::ParentDir | Component::RootDir | Component::Prefix(_) => return None,
        }
    }
    (!out.as_os_str().is_empty()).then_some(out)
}

/// An absolute path as an RFC 3986 `file://` URI: every byte but the unreserved characters and `/`
/// percent-encoded (a folder called `pct%41dir` must not reach the FMU as `pctAdir`).
pub fn file_uri(path: &Path) -> String {
    let mut uri = String::from("file://");
    for &b in path.as_os_str().as_encoded_bytes() {
        if b.is_ascii_alphanumeric() || matches!(b, b'-' | b'.' | b'_' | b'~' | b'/') {
            uri.push(b as char);
        } else {
            uri.push_str(&format!("%{b:02X}"));
        }
    }
    uri
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn entry_names_stay_inside() {
        assert_eq!(safe_relative("a/b.txt"), Some(PathBuf::from("a/b.txt")));
        assert_eq!(safe_relative("./a//b"), Some(PathBuf::from("a/b")));
        for bad in ["../x", "a/../../x", "/etc/passwd", "\\x", "a/..", "", "."] {
            assert_eq!(safe_relative(bad), None, "{bad}");
        }
    }

    #[test]
    fn file_uris_are_percent_encoded() {
        assert_eq!(
            file_uri(Path::new("/tmp/pct%41dir/with space/resources/")),
            "file:///tmp/pct%2541dir/with%20space/resources/"
        );
        assert_eq!(file_uri(Path::new("/a-b_c.d~e/f")), "file:///a-b_c.d~e/f");
        assert_eq!(file_uri(Path::new("/ü")), "file:///%C3%BC");
    }
}

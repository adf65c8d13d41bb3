//! The committed license texts (`modelDescription/documentation/licenses/`, shipped in the FMU as
//! `documentation/licenses/`) cover exactly the crates linked into the library.
//!
//! `make licenses` generates them with cargo-about, which takes minutes to build; this test does not need it. It
//! compares the folder's `crates.txt` (one `name version` a line) with the crates `cargo tree` finds in `Cargo.lock`
//! for the auv-fmu library (normal dependencies, the shipped target), and checks that `index.html` carries a license
//! text for each of them.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::process::Command;

const TARGET: &str = "x86_64-unknown-linux-gnu";
const STALE: &str = "the license texts are stale: run `make licenses` and commit modelDescription/documentation/licenses/";

fn licenses_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("modelDescription/documentation/licenses")
}

fn read(name: &str) -> String {
    let path = licenses_dir().join(name);
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}; {STALE}", path.display()))
}

/// `name version` of every crate the auv-fmu library links for the shipped target, from the lock file, without
/// the workspace's own crates (auv-fmu, fmi-slave: `cargo tree` shows their path), which are this project's code.
fn linked_crates() -> BTreeSet<String> {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let out = Command::new(cargo)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .args(["tree", "-p", "auv-fmu", "-e", "normal", "--target", TARGET])
        .args(["--prefix", "none", "--locked", "--offline"])
        .output()
        .expect("cargo tree runs");
    assert!(
        out.status.success(),
        "cargo tree failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let crates: BTreeSet<String> = String::from_utf8(out.stdout)
        .expect("cargo tree prints UTF-8")
        .lines()
        .filter_map(|line| {
            let mut words = line.split_whitespace();
            let name = words.next()?;
            let version = words.next()?.strip_prefix('v')?;
            let local = words.next().is_some_and(|w| w.starts_with("(/"));
            (!local).then(|| format!("{name} {version}"))
        })
        .collect();
    assert!(crates.len() > 10, "cargo tree found only {crates:?}");
    crates
}

/// The lines of `crates.txt`, checked to be sorted and unique (as cargo-about writes them).
fn listed_crates() -> Vec<String> {
    let lines: Vec<String> = read("crates.txt").lines().map(str::to_owned).collect();
    assert!(
        lines.windows(2).all(|w| w[0] < w[1]),
        "crates.txt is not sorted and unique; {STALE}"
    );
    lines
}

#[test]
fn crate_list_matches_the_lock_file() {
    let expected = linked_crates();
    let listed: BTreeSet<String> = listed_crates().into_iter().collect();
    let missing: Vec<_> = expected.difference(&listed).collect();
    let extra: Vec<_> = listed.difference(&expected).collect();
    assert!(
        missing.is_empty() && extra.is_empty(),
        "{STALE}\n  linked but not in crates.txt: {missing:?}\n  in crates.txt but not linked: {extra:?}\n\
         (if `make licenses` does not fix it, cargo-about and `cargo tree -p auv-fmu -e normal --target {TARGET}` \
         disagree on the graph: check about.toml)"
    );
}

/// Every crate of `crates.txt` has a row in the table of `index.html` and at least one license text, and every
/// license text names only listed crates.
#[test]
fn every_listed_crate_has_its_license_text() {
    let listed = listed_crates();
    let html = read("index.html");
    let mut covered = BTreeSet::new();
    // Each license text: `<h3 id="..">{license}: used by a 1.0, b 2.0</h3>\n<pre>{text}</pre>`.
    for section in html.split("<h3 ").skip(1) {
        let heading = &section[..section.find("</h3>").expect("an <h3> is closed")];
        let users = heading
            .split_once(": used by ")
            .unwrap_or_else(|| panic!("license heading without its crates: {heading}"))
            .1;
        let text = section
            .split_once("<pre>")
            .and_then(|(_, rest)| rest.split_once("</pre>"))
            .unwrap_or_else(|| panic!("no license text under {heading}"))
            .0;
        assert!(
            text.trim().len() > 200,
            "license text under {heading} is too short: {text:?}"
        );
        let users: Vec<&str> = users.split(", ").collect();
        assert!(
            users.iter().all(|u| !u.is_empty()),
            "license heading with an empty crate: {heading}; {STALE}"
        );
        for user in users {
            assert!(
                listed.iter().any(|c| c == user),
                "index.html has a license for {user}, which crates.txt does not list; {STALE}"
            );
            covered.insert(user.to_owned());
        }
    }
    for krate in &listed {
        let (name, version) = krate.split_once(' ').expect("`name version`");
        assert!(
            html.contains(&format!(">{name}</a></td><td>{version}</td>")),
            "index.html has no table row for {krate}; {STALE}"
        );
        assert!(
            covered.contains(krate),
            "index.html has no license text for {krate}; {STALE}"
        );
    }
}

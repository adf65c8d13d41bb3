//! The committed suites file, and bad files refused with a located reason.

use super::*;
use crate::uncertainty::Uncertainty;

fn standard_text() -> String {
    std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../configs/scenarios.toml"
    ))
    .unwrap()
}

#[test]
fn the_committed_suites_file_parses() {
    let s = Suites::parse(&standard_text(), Path::new("scenarios.toml")).unwrap();
    let standard = s.get("standard").unwrap();
    let names: Vec<&str> = standard
        .conditions
        .iter()
        .map(|c| c.name.as_str())
        .collect();
    assert_eq!(
        names,
        [
            "test-path-calm",
            "test-path-current",
            "random-calm",
            "random-gauss-markov",
            "random-calm-on-path",
            "random-gauss-markov-on-path",
            "random-constant-0.5",
            "random-constant-1.0"
        ]
    );
    assert_eq!(
        standard
            .count(standard.condition("random-calm").unwrap(), "test")
            .unwrap(),
        100
    );
    assert_eq!(
        standard
            .count(standard.condition("test-path-calm").unwrap(), "test")
            .unwrap(),
        1
    );
    // The train split: seeds 1,000,000 + 2 i up to 2^31 - 1, never the test path.
    assert_eq!(
        standard
            .count(standard.condition("random-calm").unwrap(), "train")
            .unwrap(),
        (2_147_483_647 - 1_000_000) / 2 + 1
    );
    assert_eq!(
        standard
            .count(standard.condition("test-path-calm").unwrap(), "train")
            .unwrap(),
        0
    );
    let validation = standard.count(standard.condition("test-path-calm").unwrap(), "validation");
    assert_eq!(
        validation.unwrap(),
        0,
        "the test path is reported on, never selected on"
    );
    // Version 4: the colav validation split holds 50 scenarios a level (10 in version 3), its test split 100, and
    // the fixed scenes none of validation.
    let colav = s.get("colav").unwrap();
    let count =
        |name: &str, split: &str| colav.count(colav.condition(name).unwrap(), split).unwrap();
    assert_eq!(s.version, 4);
    assert_eq!(
        (count("expert", "validation"), count("expert", "test")),
        (50, 100)
    );
    assert_eq!(
        (
            count("deadend-closed", "validation"),
            count("deadend-closed", "test")
        ),
        (0, 1)
    );
}

#[test]
fn the_robust_suite_resolves_its_includes() {
    let s = Suites::parse(&standard_text(), Path::new("scenarios.toml")).unwrap();
    let robust = s.get("robust").unwrap();
    let all = &robust.condition("all").unwrap().uncertainty;
    let parts: Vec<&Uncertainty> = ["mismatch-30", "sensor-noise", "actuators"]
        .iter()
        .map(|n| &robust.condition(n).unwrap().uncertainty)
        .collect();
    assert_eq!(all.vehicle, parts[0].vehicle);
    assert_eq!(all.sensor, parts[1].sensor);
    assert_eq!(all.actuator, parts[2].actuator);
    assert_eq!(all, &robust.condition("all-on-path").unwrap().uncertainty);
    assert!(robust.condition("nominal").unwrap().uncertainty.is_empty());
    assert!(s
        .get("standard")
        .unwrap()
        .conditions
        .iter()
        .all(|c| c.uncertainty.is_empty()));
    // A version 1 file without the new keys still reads.
    let v1 = standard_text();
    let v1 = &v1[..v1.find("\n[robust]").unwrap()].replace("version = 4", "version = 1");
    assert_eq!(Suites::parse(v1, Path::new("v1.toml")).unwrap().version, 1);
}

#[test]
fn bad_files_are_refused_with_a_located_reason() {
    let file = Path::new("s.toml");
    let cases = [
        ("version = 5\n[a]\n", "version 5"),
        (
            &standard_text().replace("version = 4", "version = 1"),
            "need version 2 of the suites file",
        ),
        (
            &standard_text().replace("version = 4", "version = 2"),
            "condition \"payload-moderate\": a vehicle factor needs version 3 of the suites file",
        ),
        (
            &standard_text().replace("factor = 1.25 }", "factor = -1.25 }"),
            "condition \"fouling-moderate\": vehicle: factor Value(-1.25) must be a positive number",
        ),
        (
            &standard_text().replace("factor = 1.25 }", "factor = 1.25, p = 0.1 }"),
            "give p or factor, not both",
        ),
        (
            &standard_text().replace(
                "\"lift\", \"thrust\"], p = 0.1",
                "\"lift\", \"thrusters\"], p = 0.1",
            ),
            "no group \"thrusters\"",
        ),
        (
            &standard_text().replace("p = 0.3 }]", "p = -0.3 }]"),
            "p = -0.3 must be >= 0",
        ),
        (
            &standard_text().replace(
                "include = [\"mismatch-30\", \"sensor-noise\", \"actuators\"]\n\n",
                "include = [\"mismatch-30\", \"mismatch-10\"]\n\n",
            ),
            "is perturbed twice",
        ),
        (
            &standard_text().replacen(
                "include = [\"mismatch-30\", \"sensor-noise\", \"actuators\"]",
                "include = [\"all-on-path\"]",
                1,
            ),
            "include \"all-on-path\" is no earlier condition",
        ),
        (
            &standard_text().replace("fin_rate_limit = [0.5, 1.5]", "fin_rate_limit = [1.5, 0.5]"),
            "actuator.fin_rate_limit: finite, and a range's low at most its high",
        ),
        (
            &standard_text().replace("delay = 1 }", "delay = \"one\" }"),
            "actuator.delay: a number or a range",
        ),
        (
            &standard_text().replace(
                "current = \"gauss-markov\"\ninclude",
                "current = \"gauss-markov\"\nactuator = { delay = 2 }\ninclude",
            ),
            "actuator.delay is set here and by the included \"actuators\"",
        ),
        (
            &standard_text().replace(
                "thrust = [\"thrust_max\"]",
                "thrust = [\"vehicle.thrust_max\"]",
            ),
            "group \"thrust\": a list of vehicle coefficient names",
        ),
        ("[a]\n", "no version"),
        ("version = 1\n[a\n", "line 2"),
        (
            &standard_text().replace("cap_factor = 2.0", "cap_factr = 2.0"),
            "unknown field `cap_factr`",
        ),
        (
            &standard_text().replace("first = 100_000", "first = 50_000"),
            "overlap",
        ),
        (
            &standard_text().replace("current = \"calm\"", "current = \"storm\""),
            "condition \"beginner\": current \"storm\", expected one of calm, test",
        ),
        (
            &standard_text().replace("path = \"colav\"", "path = \"spiral\""),
            "condition \"beginner\": path \"spiral\", expected one of test, random, colav, given",
        ),
        (
            &standard_text().replace("start = \"colav\"", "start = \"sphere\""),
            "condition \"beginner\": start \"sphere\", expected one of ball, colav",
        ),
        (
            &standard_text().replace(
                "obstacle_level = \"intermediate\"",
                "obstacle_level = \"none\"",
            ),
            "condition \"intermediate\": obstacle_level \"none\" draws nothing",
        ),
        (
            &standard_text().replace("count = 100 }", "count = 60_000 }"),
            "need 120000 seeds",
        ),
    ];
    for (text, expected) in cases {
        let err = Suites::parse(text, file).unwrap_err();
        assert!(err.contains(expected), "{err:?} lacks {expected:?}");
        assert!(!err.contains('\n'), "one line: {err:?}");
    }
}

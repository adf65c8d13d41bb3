//! The expressions' golden values, node counts and refusals.

use super::*;

fn vars() -> Vec<String> {
    ["a", "b", "c", "obs_ct[1]", "obs_ct[13]"]
        .iter()
        .map(|s| s.to_string())
        .collect()
}

const OBS: [f64; 5] = [0.75, -1.5, 2.25, 0.125, -0.3];

fn value(text: &str) -> f64 {
    Law::parse(text, &vars())
        .unwrap_or_else(|e| panic!("{text}: {e}"))
        .value(&OBS)
}

fn nodes(text: &str) -> usize {
    Law::parse(text, &vars()).unwrap().nodes()
}

fn refusal(text: &str) -> LawError {
    match Law::parse(text, &vars()) {
        Ok(_) => panic!("{text:?} was accepted"),
        Err(e) => e,
    }
}

#[test]
fn golden_evaluations() {
    let (a, b, c) = (OBS[0], OBS[1], OBS[2]);
    let cases: &[(&str, f64)] = &[
        ("1", 1.0),
        ("2.5e-1", 0.25),
        ("1E+2", 100.0),
        ("a + b * c", a + b * c),
        ("(a + b) * c", (a + b) * c),
        ("a - b - c", (a - b) - c),
        ("a / b / c", (a / b) / c),
        ("a - b + c", (a - b) + c),
        ("-a * b", (-a) * b),
        ("-a", -a),
        ("--a", a),
        ("a * -b", a * -b),
        ("-0.5*obs_ct[1]", -0.5 * OBS[3]),
        ("2 * -(a + b)", 2.0 * -(a + b)),
        ("tanh(a)", a.tanh()),
        ("abs(b)", b.abs()),
        ("square(b)", b * b),
        ("exp(a)", a.exp()),
        ("sin(c)", c.sin()),
        ("cos(c)", c.cos()),
        ("min(a, b)", b),
        ("max(a, b)", a),
        ("clip(c, -1, 1)", 1.0),
        ("clip(b, -1, 1)", -1.0),
        ("clip(a, -1, 1)", a),
        (
            "tanh(2.1*obs_ct[13] - 4.0*a) - 0.3*c",
            (2.1 * OBS[4] - 4.0 * a).tanh() - 0.3 * c,
        ),
        (" ( ( a ) ) ", a),
        ("a*b+c*a-b/c", a * b + c * a - b / c),
    ];
    for (text, want) in cases {
        let got = value(text);
        assert_eq!(got.to_bits(), want.to_bits(), "{text}: {got} vs {want}");
    }
    // Not finite: written as it is (a division by zero), and not hidden by min, max or clip.
    assert_eq!(value("a / 0"), f64::INFINITY);
    assert!(value("clip(0 / 0, -1, 1)").is_nan());
    assert!(value("min(1, 0/0)").is_nan() && value("max(0/0, 1)").is_nan());
    // A literal past the doubles is infinite, as Python's float() reads it (and the FMU refuses it).
    assert_eq!(value("1e999"), f64::INFINITY);
    // The first of equals: min(0, -0) is +0, min(-0, 0) is -0.
    assert!(value("min(0, -0)").is_sign_positive());
    assert!(value("min(-0, 0)").is_sign_negative());
}

#[test]
fn node_counts() {
    let cases = [
        ("1", 1),
        ("-1", 1),
        ("-0.5*obs_ct[1]", 3),
        ("0.5*obs_ct[1]", 3),
        ("-a", 2),
        ("-(0.5)", 2),
        ("((a))", 1),
        ("a - b - c", 5),
        ("tanh(a)", 2),
        ("clip(a, -1, 1)", 4),
        ("min(a, b) + max(a, b)", 7),
        ("tanh(2.1*obs_ct[13] - 4.0*obs_ct[1]) - 0.3*c", 12),
    ];
    for (text, want) in cases {
        assert_eq!(nodes(text), want, "{text}");
    }
}

#[test]
fn refusals_say_where_and_why() {
    // The messages and columns of Python's reader (python/tests/test_laws.py has its own cases).
    let cases = [
        (
            "0.3 * tahn(a)",
            7,
            "unknown function \"tahn\" (one of tanh, abs, square, exp, sin, cos, min, max, clip)",
        ),
        (
            "a + obs_ct[17]",
            5,
            "unknown variable \"obs_ct[17]\" (not among the file's observation.variables)",
        ),
        ("tanh + 1", 1, "unknown variable \"tanh\""),
        ("obs_ct [1]", 1, "unknown variable \"obs_ct\""),
        ("tanh(a, b)", 1, "tanh takes 1 argument, not 2"),
        ("a + clip(a, 1)", 5, "clip takes 3 arguments, not 2"),
        ("min(a)", 1, "min takes 2 arguments, not 1"),
        ("1.", 1, "a number that does not parse: \"1.\""),
        ("a + 1.2.3", 5, "a number that does not parse: \"1.2.3\""),
        ("2e", 1, "a number that does not parse: \"2e\""),
        ("2e+x", 1, "a number that does not parse: \"2e+x\""),
        ("2a * b", 1, "a number that does not parse: \"2a\""),
        ("-1.5.3", 2, "a number that does not parse: \"1.5.3\""),
        (
            ".5",
            1,
            "unexpected \".\" where a number, a variable or a function was expected",
        ),
        ("(a + b", 1, "a parenthesis opened here is not closed"),
        ("  (1 + 2", 3, "a parenthesis opened here is not closed"),
        ("(a b)", 1, "a parenthesis opened here is not closed"),
        (
            "min(a, (b)",
            11,
            "the call of min opened at column 1 is not closed",
        ),
        (
            "tanh(1",
            7,
            "the call of tanh opened at column 1 is not closed",
        ),
        (
            "min(a b)",
            7,
            "the call of min opened at column 1 is not closed",
        ),
        ("a + b)", 6, "unexpected \")\" after the expression"),
        ("a b", 3, "unexpected \"b\" after the expression"),
        ("a[x]", 2, "unexpected \"[\" after the expression"),
        ("a # b", 3, "unexpected \"#\" after the expression"),
        ("", 1, "an empty expression"),
        ("   ", 1, "an empty expression"),
        (
            "a +",
            4,
            "the expression ends where a number, a variable or a function was expected",
        ),
        ("a + * b", 5, "unexpected \"*\" where a number"),
        ("()", 2, "unexpected \")\" where a number"),
        ("é + a", 1, "unexpected \"é\" where a number"),
        // The first error in reading order: the unclosed parenthesis before the character after it.
        ("(a + b #", 1, "a parenthesis opened here is not closed"),
        // Columns are characters, not bytes.
        ("clip(a,-1,1)+é", 14, "unexpected \"é\" where"),
    ];
    for (text, column, reason) in cases {
        let e = refusal(text);
        assert!(e.reason.starts_with(reason), "{text:?}: {e}");
        assert_eq!(e.column, column, "{text:?}: {e}");
    }
    let deep = format!("{}a{}", "(".repeat(200), ")".repeat(200));
    assert!(refusal(&deep).reason.contains("nested deeper"));
    assert!(refusal(&"-".repeat(10_000))
        .reason
        .contains("nested deeper"));
    assert_eq!(
        refusal("tahn(a)").to_string(),
        "column 1: unknown function \"tahn\" (one of tanh, abs, square, exp, sin, cos, min, max, clip)"
    );
}

/// A small deterministic generator (xorshift), so that the test needs no dependency.
struct Rng(u64);

impl Rng {
    fn below(&mut self, n: usize) -> usize {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 % n as u64) as usize
    }
}

#[test]
fn arbitrary_text_never_panics() {
    let pieces = [
        "a",
        "b",
        "obs_ct[13]",
        "obs_ct[",
        "]",
        "1",
        "0.5",
        "2e-3",
        "1e",
        ".",
        "-",
        "+",
        "*",
        "/",
        "(",
        ")",
        ",",
        " ",
        "tanh",
        "clip",
        "min",
        "max",
        "square",
        "tahn",
        "é",
        "#",
        "e",
        "E",
        "0/0",
        "1e308*1e308",
        "\t",
    ];
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let (mut accepted, mut stack) = (0, vec![0.0; 64]);
    for _ in 0..5_000 {
        let n = 1 + rng.below(24);
        let text: String = (0..n).map(|_| pieces[rng.below(pieces.len())]).collect();
        if let Ok(law) = Law::parse(&text, &vars()) {
            accepted += 1;
            assert!(law.nodes() >= 1 && law.depth() >= 1, "{text}");
            if law.depth() <= stack.len() {
                law.eval(&OBS, &mut stack);
            }
        }
        // Garbled bytes too: any character, anywhere.
        let mut chars: Vec<char> = text.chars().collect();
        if !chars.is_empty() {
            let k = rng.below(chars.len());
            chars[k] = char::from_u32(rng.below(0x3000) as u32).unwrap_or('?');
            let _ = Law::parse(&chars.iter().collect::<String>(), &vars());
        }
    }
    assert!(
        accepted > 50,
        "the generator builds valid laws too: {accepted}"
    );
}

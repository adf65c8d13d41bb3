//! The expressions of a control law (`auv-fmu-control-law`, docs/CONTROL-LAWS.md): one formula per action of
//! the agent's own observation, parsed once into a postfix program over a stack whose depth is known at parse
//! time, so that evaluating a law allocates nothing and looks nothing up by name.
//!
//! ```text
//! expression := term (("+" | "-") term)*
//! term       := unary (("*" | "/") unary)*
//! unary      := "-" unary | atom
//! atom       := number | variable | function "(" expression ("," expression)* ")" | "(" expression ")"
//! number     := digits ["." digits] [("e" | "E") ["+" | "-"] digits]
//! ```
//!
//! The program holds the tree's nodes in post-order (each operand before its operator, the left one first), so
//! it computes every operation on the same operands as a walk of the tree does, and Python's evaluator of the
//! same tree (export/law.py) agrees with it to the last bit on `+ - * /`, `abs`, `square`, `min`, `max` and `clip`. A minus
//! written before a number is part of the number (one node): `-0.5*x` has 3 nodes, as `0.5*x` has. The messages
//! that refuse an expression, and their columns, are those of the Python reader.

use std::fmt;

/// The functions, in the order the messages list them, with their argument counts.
pub const FUNCTIONS: [(&str, usize); 9] = [
    ("tanh", 1),
    ("abs", 1),
    ("square", 1),
    ("exp", 1),
    ("sin", 1),
    ("cos", 1),
    ("min", 2),
    ("max", 2),
    ("clip", 3),
];

/// How deep parentheses, function calls and unary minuses may nest: far beyond any distilled law, and a bound on
/// the parser's recursion, so that no text can exhaust its stack.
pub const MAX_NESTING: usize = 100;

/// One node of the tree, in post-order.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Op {
    Const(f64),
    /// The observation at this index (its position in `observation.variables`).
    Var(usize),
    Neg,
    Add,
    Sub,
    Mul,
    Div,
    Tanh,
    Abs,
    Square,
    Exp,
    Sin,
    Cos,
    Min,
    Max,
    Clip,
}

impl Op {
    /// The stack's change when this node runs.
    fn effect(self) -> isize {
        match self {
            Op::Const(_) | Op::Var(_) => 1,
            Op::Add | Op::Sub | Op::Mul | Op::Div | Op::Min | Op::Max => -1,
            Op::Clip => -2,
            _ => 0,
        }
    }

    fn function(name: &str) -> Op {
        match name {
            "tanh" => Op::Tanh,
            "abs" => Op::Abs,
            "square" => Op::Square,
            "exp" => Op::Exp,
            "sin" => Op::Sin,
            "cos" => Op::Cos,
            "min" => Op::Min,
            "max" => Op::Max,
            _ => Op::Clip,
        }
    }
}

/// `min(x, y)`: `y` when `y < x`, else `x` (the first of equals, so `min(0.0, -0.0)` is `0.0`, as numpy's
/// `minimum` and Python's `min` give); a NaN on either side gives NaN (as numpy), so that a non-finite value
/// reaches the FMU as it is and is not hidden by a `clip`.
pub fn min(x: f64, y: f64) -> f64 {
    if x.is_nan() || y.is_nan() {
        f64::NAN
    } else if y < x {
        y
    } else {
        x
    }
}

/// `max(x, y)`: `y` when `y > x`, else `x`; NaN on either side gives NaN (see [`min`]).
pub fn max(x: f64, y: f64) -> f64 {
    if x.is_nan() || y.is_nan() {
        f64::NAN
    } else if y > x {
        y
    } else {
        x
    }
}

/// Why an expression was refused, and where: the 1-based character column.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct LawError {
    pub column: usize,
    pub reason: String,
}

impl fmt::Display for LawError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "column {}: {}", self.column, self.reason)
    }
}

impl std::error::Error for LawError {}

/// One parsed law: its text, and its tree as a post-order program.
#[derive(Clone, Debug)]
pub struct Law {
    text: String,
    program: Vec<Op>,
    depth: usize,
}

impl Law {
    /// Parses `text`, its variables resolved to their indices in `variables` (the observation's).
    pub fn parse(text: &str, variables: &[String]) -> Result<Law, LawError> {
        let tokens = tokenize(text);
        let mut p = Parser {
            tokens: &tokens,
            at: 0,
            variables,
            program: Vec::new(),
            nesting: 0,
        };
        if tokens.len() == 1 {
            return Err(LawError {
                column: 1,
                reason: "an empty expression".into(),
            });
        }
        p.expression()?;
        let t = &tokens[p.at];
        if t.kind != Kind::End {
            return Err(t.error(format!("unexpected \"{}\" after the expression", t.first)));
        }
        let (mut depth, mut sp) = (0, 0isize);
        for op in &p.program {
            sp += op.effect();
            depth = depth.max(sp as usize);
        }
        debug_assert_eq!(sp, 1, "a well-formed program leaves one value");
        Ok(Law {
            text: text.to_owned(),
            program: p.program,
            depth,
        })
    }

    /// The text as written in the file.
    pub fn text(&self) -> &str {
        &self.text
    }

    /// The complexity: the number of nodes of the tree (each number, variable, operator and function 1,
    /// parentheses 0, a minus written before a number part of the number).
    pub fn nodes(&self) -> usize {
        self.program.len()
    }

    /// The stack [`Law::eval`] needs.
    pub fn depth(&self) -> usize {
        self.depth
    }

    /// The law's value for `obs` (indexed as `observation.variables`), on `stack` (at least [`Law::depth`]
    /// long). Nothing is allocated. `tanh`, `exp`, `sin` and `cos` are std's (libm's), not the crate's fast
    /// `tanh` of the networks: Python's evaluator of the same tree uses numpy's, and the two agree within their
    /// libraries' rounding (below 1e-14), where the fast one differs by up to 1e-15 more.
    pub fn eval(&self, obs: &[f64], stack: &mut [f64]) -> f64 {
        let s = &mut stack[..self.depth];
        let mut sp = 0;
        for op in &self.program {
            match *op {
                Op::Const(c) => {
                    s[sp] = c;
                    sp += 1;
                }
                Op::Var(i) => {
                    s[sp] = obs[i];
                    sp += 1;
                }
                Op::Neg => s[sp - 1] = -s[sp - 1],
                Op::Tanh => s[sp - 1] = s[sp - 1].tanh(),
                Op::Abs => s[sp - 1] = s[sp - 1].abs(),
                Op::Square => s[sp - 1] *= s[sp - 1],
                Op::Exp => s[sp - 1] = s[sp - 1].exp(),
                Op::Sin => s[sp - 1] = s[sp - 1].sin(),
                Op::Cos => s[sp - 1] = s[sp - 1].cos(),
                Op::Add | Op::Sub | Op::Mul | Op::Div | Op::Min | Op::Max => {
                    sp -= 1;
                    let (x, y) = (s[sp - 1], s[sp]);
                    s[sp - 1] = match *op {
                        Op::Add => x + y,
                        Op::Sub => x - y,
                        Op::Mul => x * y,
                        Op::Div => x / y,
                        Op::Min => min(x, y),
                        _ => max(x, y),
                    };
                }
                Op::Clip => {
                    sp -= 2;
                    s[sp - 1] = min(max(s[sp - 1], s[sp]), s[sp + 1]);
                }
            }
        }
        s[0]
    }

    /// [`Law::eval`] on a stack of its own (allocated for a law deeper than 32).
    pub fn value(&self, obs: &[f64]) -> f64 {
        if self.depth <= 32 {
            self.eval(obs, &mut [0.0; 32])
        } else {
            self.eval(obs, &mut vec![0.0; self.depth])
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
enum Kind {
    Number(f64),
    /// A number that does not parse, as far as it runs on (`1.5.3`, `2x`, `1e`): refused where it is read.
    BadNumber(String),
    Name(String),
    Plus,
    Minus,
    Star,
    Slash,
    Open,
    Close,
    Comma,
    /// A character of no token: refused where it is read.
    Bad,
    End,
}

#[derive(Clone, Debug)]
struct Token {
    kind: Kind,
    /// 1-based, in characters.
    column: usize,
    /// Its first character (none at the end).
    first: char,
}

impl Token {
    fn error(&self, reason: String) -> LawError {
        LawError {
            column: self.column,
            reason,
        }
    }
}

/// The text split into tokens. Nothing is refused here: a character or a number that is no token becomes one the
/// parser refuses when it reaches it, so that the first error in reading order is the one reported, at the column
/// Python's reader (export/law.py, which reads on demand) reports it.
fn tokenize(text: &str) -> Vec<Token> {
    let chars: Vec<char> = text.chars().collect();
    let mut tokens = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        let column = i + 1;
        let single = match c {
            '+' => Some(Kind::Plus),
            '-' => Some(Kind::Minus),
            '*' => Some(Kind::Star),
            '/' => Some(Kind::Slash),
            '(' => Some(Kind::Open),
            ')' => Some(Kind::Close),
            ',' => Some(Kind::Comma),
            _ => None,
        };
        let (kind, next) = if let Some(kind) = single {
            (kind, i + 1)
        } else if c.is_whitespace() {
            i += 1;
            continue;
        } else if c.is_ascii_digit() {
            number(&chars, i)
        } else if c.is_ascii_alphabetic() || c == '_' {
            let stop = name_end(&chars, i);
            (Kind::Name(chars[i..stop].iter().collect()), stop)
        } else {
            (Kind::Bad, i + 1)
        };
        tokens.push(Token {
            kind,
            column,
            first: c,
        });
        i = next;
    }
    tokens.push(Token {
        kind: Kind::End,
        column: chars.len() + 1,
        first: ' ',
    });
    tokens
}

/// The end of a name: `[A-Za-z_][A-Za-z0-9_.]*`, then one index `[digits]` if there is a whole one (`obs_ct[13]`,
/// `delta_r_autopilot`).
fn name_end(chars: &[char], start: usize) -> usize {
    let mut i = start + 1;
    while i < chars.len() && (chars[i].is_ascii_alphanumeric() || matches!(chars[i], '_' | '.')) {
        i += 1;
    }
    if chars.get(i) == Some(&'[') {
        let mut j = i + 1;
        while j < chars.len() && chars[j].is_ascii_digit() {
            j += 1;
        }
        if j > i + 1 && chars.get(j) == Some(&']') {
            i = j + 1;
        }
    }
    i
}

/// The number at `start`: the longest `digits ["." digits] [("e" | "E") ["+" | "-"] digits]`, refused when a
/// letter, a digit, a point or an underscore follows it (`1.5.3`, `1.`, `2x`, `1e`), as the word it starts.
fn number(chars: &[char], start: usize) -> (Kind, usize) {
    let digits = |mut i: usize| {
        while i < chars.len() && chars[i].is_ascii_digit() {
            i += 1;
        }
        i
    };
    let mut end = digits(start);
    if chars.get(end) == Some(&'.') && chars.get(end + 1).is_some_and(char::is_ascii_digit) {
        end = digits(end + 1);
    }
    if matches!(chars.get(end), Some('e' | 'E')) {
        let sign = usize::from(matches!(chars.get(end + 1), Some('+' | '-')));
        if chars.get(end + 1 + sign).is_some_and(char::is_ascii_digit) {
            end = digits(end + 1 + sign);
        }
    }
    let runs_on = |c: &char| c.is_alphanumeric() || matches!(c, '.' | '_');
    if chars.get(end).is_some_and(runs_on) {
        // The word: letters, digits, points, underscores, and a sign after an exponent's e.
        let mut stop = start;
        while stop < chars.len()
            && (runs_on(&chars[stop])
                || (matches!(chars[stop], '+' | '-') && matches!(chars[stop - 1], 'e' | 'E')))
        {
            stop += 1;
        }
        return (Kind::BadNumber(chars[start..stop].iter().collect()), stop);
    }
    let lexeme: String = chars[start..end].iter().collect();
    // Always a double (an overflow is infinite, as Python's float() gives, and the FMU refuses it).
    let x = lexeme.parse::<f64>().unwrap_or(f64::NAN);
    (Kind::Number(x), end)
}

const ATOM: &str = "a number, a variable or a function";

struct Parser<'a> {
    tokens: &'a [Token],
    at: usize,
    variables: &'a [String],
    program: Vec<Op>,
    nesting: usize,
}

impl Parser<'_> {
    fn peek(&self) -> &Token {
        &self.tokens[self.at]
    }

    fn next(&mut self) -> Token {
        let t = self.tokens[self.at].clone();
        if t.kind != Kind::End {
            self.at += 1;
        }
        t
    }

    fn expression(&mut self) -> Result<(), LawError> {
        self.term()?;
        loop {
            let op = match self.peek().kind {
                Kind::Plus => Op::Add,
                Kind::Minus => Op::Sub,
                _ => return Ok(()),
            };
            self.next();
            self.term()?;
            self.program.push(op);
        }
    }

    fn term(&mut self) -> Result<(), LawError> {
        self.unary()?;
        loop {
            let op = match self.peek().kind {
                Kind::Star => Op::Mul,
                Kind::Slash => Op::Div,
                _ => return Ok(()),
            };
            self.next();
            self.unary()?;
            self.program.push(op);
        }
    }

    fn unary(&mut self) -> Result<(), LawError> {
        self.nesting += 1;
        if self.nesting > MAX_NESTING {
            return Err(self
                .peek()
                .error(format!("nested deeper than {MAX_NESTING} levels")));
        }
        let done = if self.peek().kind == Kind::Minus {
            self.next();
            if let Kind::Number(x) = self.peek().kind {
                // Part of the number: one node.
                self.next();
                self.program.push(Op::Const(-x));
                Ok(())
            } else {
                self.unary().map(|()| self.program.push(Op::Neg))
            }
        } else {
            self.atom()
        };
        self.nesting -= 1;
        done
    }

    fn atom(&mut self) -> Result<(), LawError> {
        let t = self.next();
        match &t.kind {
            Kind::Number(x) => {
                self.program.push(Op::Const(*x));
                Ok(())
            }
            Kind::BadNumber(word) => {
                Err(t.error(format!("a number that does not parse: \"{word}\"")))
            }
            Kind::Name(name) if self.peek().kind == Kind::Open => self.call(&t, name),
            Kind::Name(name) => match self.variables.iter().position(|v| v == name) {
                Some(i) => {
                    self.program.push(Op::Var(i));
                    Ok(())
                }
                None => Err(t.error(format!(
                    "unknown variable \"{name}\" (not among the file's observation.variables)"
                ))),
            },
            Kind::Open => {
                self.expression()?;
                if self.next().kind != Kind::Close {
                    return Err(t.error("a parenthesis opened here is not closed".into()));
                }
                Ok(())
            }
            Kind::End => Err(t.error(format!("the expression ends where {ATOM} was expected"))),
            _ => Err(t.error(format!(
                "unexpected \"{}\" where {ATOM} was expected",
                t.first
            ))),
        }
    }

    /// `name(` ... `)`: the arguments, then the function.
    fn call(&mut self, t: &Token, name: &str) -> Result<(), LawError> {
        let Some(&(_, arity)) = FUNCTIONS.iter().find(|(f, _)| *f == name) else {
            let known: Vec<&str> = FUNCTIONS.iter().map(|(f, _)| *f).collect();
            return Err(t.error(format!(
                "unknown function \"{name}\" (one of {})",
                known.join(", ")
            )));
        };
        self.next();
        let mut count = 1;
        self.expression()?;
        while self.peek().kind == Kind::Comma {
            self.next();
            self.expression()?;
            count += 1;
        }
        if self.peek().kind != Kind::Close {
            return Err(self.peek().error(format!(
                "the call of {name} opened at column {} is not closed",
                t.column
            )));
        }
        self.next();
        if count != arity {
            let s = if arity == 1 { "" } else { "s" };
            return Err(t.error(format!("{name} takes {arity} argument{s}, not {count}")));
        }
        self.program.push(Op::function(name));
        Ok(())
    }
}

#[cfg(test)]
mod tests {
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
            (".5", 1, "unexpected \".\" where a number, a variable or a function was expected"),
            ("(a + b", 1, "a parenthesis opened here is not closed"),
            ("  (1 + 2", 3, "a parenthesis opened here is not closed"),
            ("(a b)", 1, "a parenthesis opened here is not closed"),
            ("min(a, (b)", 11, "the call of min opened at column 1 is not closed"),
            ("tanh(1", 7, "the call of tanh opened at column 1 is not closed"),
            ("min(a b)", 7, "the call of min opened at column 1 is not closed"),
            ("a + b)", 6, "unexpected \")\" after the expression"),
            ("a b", 3, "unexpected \"b\" after the expression"),
            ("a[x]", 2, "unexpected \"[\" after the expression"),
            ("a # b", 3, "unexpected \"#\" after the expression"),
            ("", 1, "an empty expression"),
            ("   ", 1, "an empty expression"),
            ("a +", 4, "the expression ends where a number, a variable or a function was expected"),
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
}

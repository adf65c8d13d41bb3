//! Reading an expression: the text split into tokens, then parsed by recursive descent into the post-order
//! program of [`Law`](super::Law), refusing with the column and the reason.

use super::{LawError, Op, FUNCTIONS, MAX_NESTING};

/// The post-order program of `text`, its variables resolved to their indices in `variables`.
pub(super) fn program(text: &str, variables: &[String]) -> Result<Vec<Op>, LawError> {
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
    Ok(p.program)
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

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

mod file;
mod read;
#[cfg(test)]
mod tests;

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
        let program = read::program(text, variables)?;
        let (mut depth, mut sp) = (0, 0isize);
        for op in &program {
            sp += op.effect();
            depth = depth.max(sp as usize);
        }
        debug_assert_eq!(sp, 1, "a well-formed program leaves one value");
        Ok(Law {
            text: text.to_owned(),
            program,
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

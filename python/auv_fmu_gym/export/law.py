"""Control laws (`auv-fmu-control-law`, docs/CONTROL-LAWS.md): one expression per action of the agent's own
observation, parsed into a tree, evaluated on a batch of observations in float64 numpy, counted in nodes and
printed back as text or as LaTeX.

This is the Python twin of the Rust runtime's reader (crates/auv-policy), written apart from it so that the two
check each other: the same tree is evaluated in the same order, so the arithmetic agrees to the last bit, and the
messages that refuse a malformed expression are the same.
"""

from __future__ import annotations

import json
import math
import re
from dataclasses import dataclass
from typing import Any

import numpy as np

from auv_fmu_gym.basics.files import save_text

FORMAT = "auv-fmu-control-law"
VERSION = 1

# name -> (number of arguments, numpy function): the grammar's functions, in the order the messages list them.
FUNCTIONS: dict[str, tuple[int, Any]] = {
    "tanh": (1, np.tanh),
    "abs": (1, np.abs),
    "square": (1, lambda x: x * x),
    "exp": (1, np.exp),
    "sin": (1, np.sin),
    "cos": (1, np.cos),
    "min": (2, np.minimum),
    "max": (2, np.maximum),
    # min(max(x, lo), hi), as the spec defines it (np.clip's order of the two comparisons is its own)
    "clip": (3, lambda x, lo, hi: np.minimum(np.maximum(x, lo), hi)),
}
OPERATORS = {"+": np.add, "-": np.subtract, "*": np.multiply, "/": np.divide}


class LawError(ValueError):
    """An expression that does not parse, with the law and the column it fails at."""


@dataclass(frozen=True)
class Num:
    value: float


@dataclass(frozen=True)
class Var:
    index: int
    name: str


@dataclass(frozen=True)
class Neg:
    arg: Node


@dataclass(frozen=True)
class Binary:
    op: str
    left: Node
    right: Node


@dataclass(frozen=True)
class Call:
    name: str
    args: tuple[Node, ...]


Node = Num | Var | Neg | Binary | Call

_NUMBER = re.compile(r"[0-9]+(\.[0-9]+)?([eE][+-]?[0-9]+)?")
_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_.]*(\[[0-9]+\])?")


class _Parser:
    def __init__(self, text: str, variables: list[str], where: str):
        self.text, self.where = text, where
        self.index = {v: i for i, v in enumerate(variables)}
        self.pos = 0

    def fail(self, reason: str, pos: int | None = None):
        column = (self.pos if pos is None else pos) + 1
        raise LawError(f"{self.where}, column {column}: {reason}")

    def skip(self) -> None:
        while self.pos < len(self.text) and self.text[self.pos].isspace():
            self.pos += 1

    def peek(self) -> str:
        self.skip()
        return self.text[self.pos] if self.pos < len(self.text) else ""

    def parse(self) -> Node:
        if not self.text.strip():
            self.fail("an empty expression", 0)
        node = self.expression()
        if self.peek():
            self.fail(f'unexpected "{self.text[self.pos]}" after the expression')
        return node

    def expression(self) -> Node:
        node = self.term()
        while self.peek() in ("+", "-"):
            op = self.text[self.pos]
            self.pos += 1
            node = Binary(op, node, self.term())
        return node

    def term(self) -> Node:
        node = self.unary()
        while self.peek() in ("*", "/"):
            op = self.text[self.pos]
            self.pos += 1
            node = Binary(op, node, self.unary())
        return node

    def unary(self) -> Node:
        if self.peek() == "-":
            self.pos += 1
            if self.peek().isdigit():  # a minus before a number literal is its sign: `-0.5` is one constant
                return Num(-self.atom().value)
            return Neg(self.unary())
        return self.atom()

    def atom(self) -> Node:
        c = self.peek()
        start = self.pos
        if not c:
            self.fail("the expression ends where a number, a variable or a function was expected")
        if c.isdigit():
            m = _NUMBER.match(self.text, self.pos)
            end = m.end()
            if end < len(self.text) and (self.text[end].isalnum() or self.text[end] in "._"):
                self.fail(f'a number that does not parse: "{self._word(start)}"', start)
            self.pos = end
            return Num(float(m.group()))
        if c == "(":
            self.pos += 1
            node = self.expression()
            if self.peek() != ")":
                self.fail("a parenthesis opened here is not closed", start)
            self.pos += 1
            return node
        m = _NAME.match(self.text, self.pos)
        if m is None:
            self.fail(f'unexpected "{c}" where a number, a variable or a function was expected')
        name = m.group()
        self.pos = m.end()
        if self.peek() == "(":
            if name not in FUNCTIONS:
                self.fail(f'unknown function "{name}" (one of {", ".join(FUNCTIONS)})', start)
            self.pos += 1
            args = [self.expression()]
            while self.peek() == ",":
                self.pos += 1
                args.append(self.expression())
            if self.peek() != ")":
                self.fail(f"the call of {name} opened at column {start + 1} is not closed")
            self.pos += 1
            arity = FUNCTIONS[name][0]
            if len(args) != arity:
                self.fail(f"{name} takes {arity} argument{'s' if arity > 1 else ''}, not {len(args)}", start)
            return Call(name, tuple(args))
        if name not in self.index:
            self.fail(f'unknown variable "{name}" (not among the file\'s observation.variables)', start)
        return Var(self.index[name], name)

    def _word(self, start: int) -> str:
        end = start
        while end < len(self.text) and (self.text[end].isalnum() or self.text[end] in "._+-"):
            if self.text[end] in "+-" and self.text[end - 1] not in "eE":
                break
            end += 1
        return self.text[start:end]


def parse(text: str, variables: list[str], where: str = "law") -> Node:
    """The tree of expression `text` over `variables` (a LawError names `where` and the column on refusal)."""
    return _Parser(text, variables, where).parse()


def evaluate(node: Node, x: np.ndarray) -> np.ndarray:
    """The expression's value for observations `x` (one, or a batch in rows), in float64."""
    x = np.asarray(x, np.float64)
    with np.errstate(all="ignore"):  # a division by zero is the FMU's to refuse (docs/CONTROL-LAWS.md)
        return np.broadcast_to(_eval(node, x), x.shape[:-1]).astype(np.float64)


def _eval(node: Node, x: np.ndarray):
    if isinstance(node, Num):
        return np.float64(node.value)
    if isinstance(node, Var):
        return x[..., node.index]
    if isinstance(node, Neg):
        return np.negative(_eval(node.arg, x))
    if isinstance(node, Binary):
        return OPERATORS[node.op](_eval(node.left, x), _eval(node.right, x))
    return FUNCTIONS[node.name][1](*(_eval(a, x) for a in node.args))


def nodes(node: Node) -> int:
    """The complexity: every number, variable, operator and function is one node."""
    if isinstance(node, Num | Var):
        return 1
    if isinstance(node, Neg):
        return 1 + nodes(node.arg)
    if isinstance(node, Binary):
        return 1 + nodes(node.left) + nodes(node.right)
    return 1 + sum(nodes(a) for a in node.args)


_PRECEDENCE = {"+": 1, "-": 1, "*": 2, "/": 2}


def _number(value: float) -> str:
    return repr(float(value)) if math.isfinite(value) else "nan"


def text(node: Node, parent: int = 0, right: bool = False) -> str:
    """The expression written back in the grammar, with the parentheses it needs and no more; it parses again
    to the same tree (numbers in Python's shortest round-tripping form)."""
    if isinstance(node, Num):
        s = _number(node.value)
        return f"({s})" if node.value < 0 and right else s
    if isinstance(node, Var):
        return node.name
    if isinstance(node, Neg):  # never needs parentheses: a unary minus binds tighter than every operator
        return f"-({text(node.arg)})" if isinstance(node.arg, Num) else f"-{text(node.arg, 3)}"
    if isinstance(node, Binary):
        p = _PRECEDENCE[node.op]
        s = f"{text(node.left, p)} {node.op} {text(node.right, p, True)}"
        return f"({s})" if p < parent or (p == parent and right) else s
    return f"{node.name}({', '.join(text(a) for a in node.args)})"


def latex(node: Node, symbols: dict[str, str], digits: int = 3, parent: int = 0, right: bool = False) -> str:
    """The expression as LaTeX, each variable by its symbol (`symbols`; the name where it has none) and each
    number to `digits` significant digits."""

    def sub(n, p=0, r=False):
        return latex(n, symbols, digits, p, r)

    if isinstance(node, Num):
        s = f"{node.value:.{digits}g}"
        if "e" in s:
            mantissa, exponent = s.split("e")
            s = rf"{mantissa} \cdot 10^{{{int(exponent)}}}"
        return f"({s})" if node.value < 0 and right else s
    if isinstance(node, Var):
        return symbols.get(node.name, rf"\mathrm{{{node.name}}}")
    if isinstance(node, Neg):
        return f"-{sub(node.arg, 3)}"
    if isinstance(node, Binary):
        p = _PRECEDENCE[node.op]
        op = {"*": r"\,", "/": "/"}.get(node.op, f" {node.op} ")
        s = f"{sub(node.left, p)}{op}{sub(node.right, p, True)}"
        return rf"\left({s}\right)" if p < parent or (p == parent and right) else s
    if node.name == "square":
        return rf"\left({sub(node.args[0])}\right)^2"
    if node.name == "abs":
        return rf"\left|{sub(node.args[0])}\right|"
    name = node.name if node.name in ("tanh", "exp", "sin", "cos", "min", "max") else rf"operatorname{{{node.name}}}"
    return rf"\{name}\left({', '.join(sub(a) for a in node.args)}\right)"


def read(document: dict[str, Any]) -> list[Node]:
    """The trees of a control-law document's `laws`, one per action variable, with the document checked as the
    runtime checks it."""
    if document.get("format") != FORMAT:
        raise LawError(f"not an {FORMAT} file (format {document.get('format')!r})")
    if document.get("version") != VERSION:
        raise LawError(f"{FORMAT} version {document.get('version')!r}, this reader reads version {VERSION}")
    laws = document.get("laws")
    action = document["action"]
    actions = action["variables"]
    if not document["observation"]["variables"]:
        raise LawError("the law reads no observation")
    if not all(len(action[k]) == len(actions) for k in ("low", "high", "scale", "offset")):
        raise LawError("action low, high, scale and offset must have one entry per action variable")
    if not all(lo <= hi for lo, hi in zip(action["low"], action["high"], strict=True)):
        raise LawError("an action's low bound exceeds its high bound")
    if not isinstance(laws, list) or not all(isinstance(s, str) for s in laws):
        raise LawError("laws must be a list of expressions (strings), one per action variable")
    if len(laws) != len(actions):
        raise LawError(f"{len(laws)} laws for {len(actions)} action variables")
    for key, where in (("layers", ""), ("normalization", "observation."), ("history", "observation.")):
        if key in (document if not where else document["observation"]):
            raise LawError(f"a control law has no {where}{key} (a policy file's)")
    variables = document["observation"]["variables"]
    return [parse(s, variables, f"laws[{i + 1}] ({a})") for i, (s, a) in enumerate(zip(laws, actions, strict=True))]


def document(policy: dict[str, Any], laws: list[str], metadata: dict[str, Any]) -> dict[str, Any]:
    """The control-law document of `laws` (texts, one per action) for the agent of policy document `policy`:
    its agent, FMU, observation variables, action and autopilots, checked by reading it back."""
    out = {
        "format": FORMAT,
        "version": VERSION,
        "agent": policy["agent"],
        "fmu": policy["fmu"],
        "observation": {"variables": list(policy["observation"]["variables"])},
        "laws": list(laws),
        # the policy's action block, its formula said of the law (a policy file's names the network)
        "action": {**policy["action"], "formula": "input = clip(law(obs), low, high) * scale + offset"},
        "autopilots": policy.get("autopilots", {}),
        "metadata": metadata,
    }
    read(out)
    return out


def save(document: dict[str, Any], path) -> None:
    """Write control-law `document` to `path`, complete or not at all, one law per line."""
    read(document)
    laws = ",\n  ".join(json.dumps(s) for s in document["laws"])
    body = {k: v for k, v in document.items() if k != "laws"}
    text = json.dumps(body, separators=(",", ":"))
    save_text(path, text[:-1] + f',\n"laws":[\n  {laws}\n]}}\n')

"""Symbolic regression of one action from observations: a Pareto front of formulas, complexity against error.

Two libraries answer the same call: Operon (`pyoperon`, C++; the default) returns its whole front of
length against fit in one run, and gplearn (pure Python) one program per run, its size held down by a
parsimony pressure. Both use the same function set, + - * and tanh, and no division, so that every law is finite
wherever its inputs are. Every formula comes back as a tree of `export.law`, its constants rounded to
`DIGITS` significant digits, and its error is measured on that tree by the law evaluator, so that the figures
belong to the formula a reader sees and the runtime flies.
"""

from __future__ import annotations

import re
import time
from dataclasses import dataclass

import numpy as np

from auv_fmu_gym.export import law

DIGITS = 4
OPTIMIZER_ITERATIONS = 10
# An intercept below this is dropped from a formula (it moves no fin by a measurable angle: 1e-6 of 30 degrees).
NEGLIGIBLE = 1e-6
ONE = law.Num(1.0)
LIBRARIES = ("operon", "gplearn")


@dataclass(frozen=True)
class Candidate:
    text: str
    nodes: int
    mse: float  # on the data it was fitted on

    def tree(self, variables: list[str]) -> law.Node:
        return law.parse(self.text, variables)


def _round(value: float, digits: int) -> float:
    return float(f"{value:.{digits}g}")


def _scaled(node: law.Node) -> tuple[float, law.Node] | None:
    """(c, x) where `node` is c * x with a constant c, else None."""
    if isinstance(node, law.Binary) and node.op == "*" and isinstance(node.left, law.Num):
        return node.left.value, node.right
    return None


def rounded(node: law.Node, digits: int = DIGITS) -> law.Node:
    """`node` written as a reader would: every constant rounded to `digits` significant digits, constant subtrees
    folded, `a * (b * x)` as `(a b) * x`, `u + (-c) * x` as `u - c * x` (and `u - (-c) * x` as `u + c * x`),
    `1 * x` as `x`, and an added constant below NEGLIGIBLE left out.
    The rewritten tree is the formula; its error is measured on it, not on the library's."""
    if isinstance(node, law.Num):
        return law.Num(_round(node.value, digits))
    if isinstance(node, law.Var):
        return node
    if isinstance(node, law.Neg):
        arg = rounded(node.arg, digits)
        return law.Num(-arg.value) if isinstance(arg, law.Num) else law.Neg(arg)
    if isinstance(node, law.Binary):
        left, right = rounded(node.left, digits), rounded(node.right, digits)
        if isinstance(left, law.Num) and isinstance(right, law.Num):
            return law.Num(_round(float(law.evaluate(law.Binary(node.op, left, right), np.zeros(1))), digits))
        if node.op == "*" and (left == ONE or right == ONE):  # the libraries' scale term at 1: exact
            return right if left == ONE else left
        if node.op in "+-" and isinstance(right, law.Num) and abs(right.value) < NEGLIGIBLE:
            return left
        if node.op == "+" and isinstance(left, law.Num) and abs(left.value) < NEGLIGIBLE:
            return right
        inner = _scaled(right)
        if node.op == "*" and isinstance(left, law.Num) and inner is not None:
            return law.Binary("*", law.Num(_round(left.value * inner[0], digits)), inner[1])
        if node.op in "+-" and inner is not None and inner[0] < 0:
            flipped = law.Binary("*", law.Num(-inner[0]), inner[1])
            return law.Binary("-" if node.op == "+" else "+", left, flipped)
        return law.Binary(node.op, left, right)
    return law.Call(node.name, tuple(rounded(a, digits) for a in node.args))


def candidate(tree: law.Node, X: np.ndarray, y: np.ndarray) -> Candidate:
    tree = rounded(tree)
    error = law.evaluate(tree, X) - y
    return Candidate(law.text(tree), law.nodes(tree), float(np.mean(error * error)))


def front(candidates: list[Candidate]) -> list[Candidate]:
    """The non-dominated candidates (fewer nodes or lower error), fewest nodes first."""
    out: list[Candidate] = []
    for c in sorted(candidates, key=lambda c: (c.nodes, c.mse)):
        if not out or c.mse < out[-1].mse:
            out.append(c)
    return out


def fit(
    X: np.ndarray,
    y: np.ndarray,
    variables: list[str],
    max_nodes: int,
    seed: int = 0,
    library: str = "operon",
    effort: float = 1.0,
) -> tuple[list[Candidate], float]:
    """The front of formulas of at most `max_nodes` nodes fitting `y` from `X` (columns `variables`), and the
    fit's wall time in seconds. `effort` scales the search (its generations and evaluations; the experiment's is
    1)."""
    if library not in LIBRARIES:
        raise ValueError(f"library {library!r}: one of {', '.join(LIBRARIES)}")
    started = time.perf_counter()
    found = (_operon if library == "operon" else _gplearn)(X, y, variables, max_nodes, seed, effort)
    seconds = time.perf_counter() - started
    return front([c for c in (candidate(t, X, y) for t in found) if c.nodes <= max_nodes]), seconds


def _operon(X, y, variables, max_nodes, seed, effort) -> list[law.Node]:
    from pyoperon.sklearn import SymbolicRegressor

    # Operon's length counts a weighted variable (w x) as one node, so a tree of length L has at least L nodes in
    # the law's count: a length of max_nodes bounds the search from above, and the count filters after.
    reg = SymbolicRegressor(
        allowed_symbols="add,sub,mul,tanh,constant,variable",
        objectives=["r2", "length"],
        max_length=max_nodes,
        # Levenberg-Marquardt on every offspring's constants (pyoperon's default is none: the constants then move
        # only by mutation, and a formula the set writes exactly is found with coefficients 10% off)
        optimizer_iterations=OPTIMIZER_ITERATIONS,
        population_size=500,
        generations=max(1, round(100 * effort)),
        max_evaluations=max(1000, round(200_000 * effort)),
        n_threads=1,
        random_state=seed,
    )
    reg.fit(X, y)
    names = [f"x{i}" for i in range(len(variables))]  # plain names for Operon's printer, mapped back below
    trees = []
    for member in reg.pareto_front_:
        text = reg.get_model_string(member["tree"], precision=12, names=names)
        trees.append(law.parse(_rename(text, variables), variables, "Operon's model"))
    return trees


def _rename(text: str, variables: list[str]) -> str:
    return re.sub(r"\bx(\d+)\b", lambda m: variables[int(m.group(1))], text)


def _gplearn(X, y, variables, max_nodes, seed, effort) -> list[law.Node]:
    from gplearn.functions import make_function
    from gplearn.genetic import SymbolicRegressor

    tanh = make_function(function=np.tanh, name="tanh", arity=1)
    trees = []
    for parsimony in (0.01, 0.003, 0.001, 0.0003):  # one program per run: the pressure on size sweeps the front
        reg = SymbolicRegressor(
            population_size=1000,
            generations=max(1, round(20 * effort)),
            function_set=("add", "sub", "mul", tanh),
            parsimony_coefficient=parsimony,
            init_depth=(2, 4),
            const_range=(-5.0, 5.0),
            random_state=seed,
            n_jobs=1,
        )
        reg.fit(X, y)
        trees.append(_from_prefix(str(reg._program), variables))
    return trees


def _from_prefix(program: str, variables: list[str]) -> law.Node:
    """gplearn's prefix program (`add(mul(X3, 0.5), tanh(X12))`) as a law tree."""
    tokens = re.findall(r"[A-Za-z_][A-Za-z0-9_]*|-?[0-9.]+(?:e-?[0-9]+)?|[(),]", program)
    pos = 0
    ops = {"add": "+", "sub": "-", "mul": "*"}

    def node() -> law.Node:
        nonlocal pos
        t = tokens[pos]
        pos += 1
        if t in ops or t == "tanh":
            assert tokens[pos] == "("
            pos += 1
            args = [node()]
            while tokens[pos] == ",":
                pos += 1
                args.append(node())
            pos += 1  # ")"
            return law.Binary(ops[t], *args) if t in ops else law.Call("tanh", (args[0],))
        if t[0] == "X":
            i = int(t[1:])
            return law.Var(i, variables[i])
        return law.Num(float(t))

    return node()

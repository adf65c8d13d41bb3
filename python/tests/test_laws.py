"""Control laws (docs/CONTROL-LAWS.md, export/law.py) and their distillation (distill/): the grammar evaluates as
written, refuses what it cannot read with the column, prints back to the same tree; a law file flies as a policy
does; Operon recovers a known formula; the DAgger loop gathers the states its formulas visit."""

import itertools
import json
from pathlib import Path

import numpy as np
import pytest

from auv_fmu_gym.distill import dagger, regress
from auv_fmu_gym.evaluation.controllers import Controller
from auv_fmu_gym.export import law
from auv_fmu_gym.export.policy import NumpyPolicy

ROOT = Path(__file__).resolve().parents[2]
CT = ROOT / "policies" / "cross_track.json"
OBS = [f"obs_ct[{i}]" for i in range(1, 17)]
X = np.linspace(-0.9, 0.8, 16)  # obs_ct[i] = X[i - 1]


def value(text: str, x=X) -> float:
    return float(law.evaluate(law.parse(text, OBS), x))


def test_the_grammar_evaluates_as_written():
    a, b, c = X[0], X[1], X[2]
    cases = {
        "obs_ct[1] - obs_ct[2] - obs_ct[3]": (a - b) - c,  # left to right
        "obs_ct[1] / obs_ct[2] / obs_ct[3]": (a / b) / c,
        "obs_ct[1] + obs_ct[2] * obs_ct[3]": a + b * c,  # * before +
        "(obs_ct[1] + obs_ct[2]) * obs_ct[3]": (a + b) * c,
        "-obs_ct[1] * obs_ct[2]": (-a) * b,
        "--obs_ct[1]": a,
        "2 - -3": 5.0,
        "1.5e-1 * 4E1": 0.15 * 40.0,
        "tanh(obs_ct[1]) + abs(obs_ct[1]) + square(obs_ct[2])": np.tanh(a) + abs(a) + b * b,
        "exp(obs_ct[3]) * sin(obs_ct[2]) - cos(obs_ct[1])": np.exp(c) * np.sin(b) - np.cos(a),
        "min(obs_ct[1], obs_ct[2]) + max(obs_ct[1], obs_ct[2])": min(a, b) + max(a, b),
        "clip(10 * obs_ct[16], -1, 1) + clip(obs_ct[3], -1, 1)": 1.0 + c,
    }
    for text, expected in cases.items():
        assert value(text) == pytest.approx(expected, abs=1e-15), text
    batch = np.stack([X, -X, X * 0.5])
    assert law.evaluate(law.parse("obs_ct[1] * 2 + 1", OBS), batch).tolist() == [a * 2 + 1, -a * 2 + 1, a + 1]
    assert law.evaluate(law.parse("0.25", OBS), batch).tolist() == [0.25] * 3, "a constant law is one per row"


def test_the_complexity_counts_nodes():
    for text, nodes in {
        "obs_ct[1]": 1,
        "-0.5 * obs_ct[1]": 3,  # the sign is the number's
        "0.5 * obs_ct[1]": 3,
        "-obs_ct[1]": 2,
        "-(0.5)": 2,  # a minus before a parenthesis is an operator
        "(((obs_ct[1])))": 1,
        "tanh(2.1 * obs_ct[11] - 4 * obs_ct[13]) - 0.3 * obs_ct[9]": 12,
        "clip(obs_ct[1], -1, 1)": 4,
    }.items():
        assert law.nodes(law.parse(text, OBS)) == nodes, text


def test_malformed_laws_are_refused_with_the_column():
    for text, column, reason in (
        ("tahn(obs_ct[1])", 1, 'unknown function "tahn" (one of tanh, abs, square, exp, sin, cos, min, max, clip)'),
        ("2 * obs_ct[17]", 5, 'unknown variable "obs_ct[17]"'),
        ("1 + obs", 5, 'unknown variable "obs"'),
        ("min(obs_ct[1])", 1, "min takes 2 arguments, not 1"),
        ("tanh(1, 2)", 1, "tanh takes 1 argument, not 2"),
        ("1.5.3", 1, 'a number that does not parse: "1.5.3"'),
        ("  (1 + 2", 3, "a parenthesis opened here is not closed"),
        ("tanh(1", 7, "the call of tanh opened at column 1 is not closed"),
        ("1 +", 4, "the expression ends where"),
        ("obs_ct[1] obs_ct[2]", 11, 'unexpected "o" after the expression'),
        ("1 + * 2", 5, 'unexpected "*" where a number'),
        ("   ", 1, "an empty expression"),
    ):
        with pytest.raises(law.LawError) as err:
            law.parse(text, OBS, "laws[1] (delta_r)")
        assert str(err.value).startswith(f"laws[1] (delta_r), column {column}: {reason}"), (text, str(err.value))


def random_tree(rng, depth: int) -> law.Node:
    if depth == 0 or rng.random() < 0.25:
        if rng.random() < 0.5:
            return law.Num(float(rng.choice([-2.5, -1.0, 0.3183, 1e-5, 7.0, 123.456])))
        i = int(rng.integers(16))
        return law.Var(i, OBS[i])
    kind = rng.random()
    if kind < 0.1:
        arg = random_tree(rng, depth - 1)
        return law.Neg(arg)
    if kind < 0.7:
        op = str(rng.choice(["+", "-", "*", "/"]))
        return law.Binary(op, random_tree(rng, depth - 1), random_tree(rng, depth - 1))
    name = str(rng.choice(list(law.FUNCTIONS)))
    arity = law.FUNCTIONS[name][0]
    return law.Call(name, tuple(random_tree(rng, depth - 1) for _ in range(arity)))


def test_a_law_written_back_parses_to_the_same_tree():
    rng = np.random.default_rng(7)
    for _ in range(500):
        tree = random_tree(rng, 5)
        if isinstance(tree, law.Neg) and isinstance(tree.arg, law.Num):
            pass  # kept: `-(c)` is how the writer spells it
        text = law.text(tree)
        again = law.parse(text, OBS)
        assert again == tree, text
        assert law.nodes(again) == law.nodes(tree)
        assert np.array_equal(law.evaluate(again, X), law.evaluate(tree, X), equal_nan=True), text
        law.latex(tree, {"obs_ct[11]": r"\tilde\chi/\pi"})  # prints every tree


def test_the_reader_rewrites_a_formula_without_changing_it_much():
    tree = law.parse("-0.01525 + 0.871234567 * (3.0 * (2.0 * obs_ct[11]) - -0.5 * obs_ct[2]) + -0.25 * obs_ct[3]", OBS)
    simple = regress.rounded(tree)
    assert law.text(simple) == "-0.01525 + 0.8712 * (6.0 * obs_ct[11] + 0.5 * obs_ct[2]) - 0.25 * obs_ct[3]"
    assert law.nodes(simple) < law.nodes(tree)
    batch = np.random.default_rng(0).uniform(-1, 1, (100, 16))
    assert np.allclose(law.evaluate(simple, batch), law.evaluate(tree, batch), rtol=1e-4, atol=1e-4), "4 digits"


def law_document(text: str) -> dict:
    return law.document(json.loads(CT.read_text()), [text], {"test": True})


def test_a_law_file_flies_as_a_policy(tmp_path):
    document = law_document("tanh(-5 * obs_ct[11] + obs_ct[2])")
    path = tmp_path / "law.json"
    law.save(document, path)
    p = NumpyPolicy.load(path)
    assert p.laws is not None and p.agent == "CrossTrack" and p.action_variables == ["delta_r"]
    assert p.action(X).tolist() == [np.tanh(-5 * X[10] + X[1])]
    assert p.inputs(X)[0] == pytest.approx(np.tanh(-5 * X[10] + X[1]) * p.scale[0])
    assert NumpyPolicy.load(tmp_path / "law.json").document == document, "save writes what load reads"
    clipped = NumpyPolicy(law_document("10 * obs_ct[1]"))
    assert clipped.action(X).tolist() == [-1.0], "clipped to the action's bounds as a network's output is"
    vt = str(ROOT / "policies" / "vertical_track.json")
    c = Controller.parse(f"mixed={path}+{vt}")
    assert c.description == "CrossTrack law + VerticalTrack agent + PI surge"
    for broken, message in (
        ({"laws": ["1", "2"]}, "2 laws for 1 action variables"),
        ({"laws": ["tahn(1)"]}, 'laws[1] (delta_r), column 1: unknown function "tahn"'),
        ({"layers": []}, "a control law has no layers"),
        ({"version": 2}, "auv-fmu-control-law version 2"),
    ):
        with pytest.raises(law.LawError, match=message.replace("(", r"\(").replace(")", r"\)").replace("[", r"\[")):
            NumpyPolicy({**document, **broken})


def test_operon_recovers_a_known_law():
    """A formula the function set can write exactly, with noise-free data: Operon finds it (or one as good) within
    its node budget, and the front runs from few nodes and a large error to more nodes and a small one."""
    rng = np.random.default_rng(0)
    x = rng.uniform(-1, 1, (2000, 16))
    y = np.tanh(2.0 * x[:, 10] - 3.0 * x[:, 12]) - 0.3 * x[:, 8]
    front, seconds = regress.fit(x, y, OBS, 20, seed=1, effort=0.3)
    best = min(front, key=lambda c: c.mse)
    assert best.nodes <= 20 and best.mse < 1e-4, best
    assert [c.nodes for c in front] == sorted(c.nodes for c in front)
    assert all(a.mse > b.mse for a, b in itertools.pairwise(front)), "a front improves as it grows"
    assert seconds > 0


def test_gplearn_programs_are_read_as_laws():
    tree = regress._from_prefix("add(mul(X3, -0.5), tanh(sub(X12, 0.25)))", OBS)
    assert law.text(tree) == "obs_ct[4] * (-0.5) + tanh(obs_ct[13] - 0.25)"


def test_the_loop_gathers_the_states_its_laws_visit(fmu_path):
    """One iteration of DAgger on one scenario per condition, at a small effort: the formulas fly, their flights'
    states are added to the agents' own, and the choice keeps within the budget."""
    agents = [NumpyPolicy.load(CT), NumpyPolicy.load(ROOT / "policies" / "vertical_track.json")]
    out = dagger.run(agents, ["random-calm"], 8, iterations=1, per_iteration=1, rows=3000, effort=0.05,
                     fmu=fmu_path, log=lambda s: None)  # fmt: skip
    first, second = out["iterations"]
    assert first["flown_by"] == "agents" and second["flown_by"] == "laws-0"
    assert all(b > a for a, b in zip(first["states"], second["states"], strict=True)), "the laws' states added"
    assert all(c["nodes"] <= 8 for c in out["chosen"]) and len(out["fronts"]) == 2
    for front, agent in zip(out["fronts"], agents, strict=True):
        for c in front:
            law.parse(c["text"], agent.observation_variables)


def test_a_law_pair_flies_the_same_on_both_backends(fmu_path, tmp_path):
    """The runtime's reader (crates/auv-policy/src/law.rs) and this one, flown: the same rows on scenarios with and
    without a current, for laws with every kind of node the distillation writes."""
    from auv_fmu_gym.evaluation.metrics import METRICS
    from auv_fmu_gym.evaluation.suite_eval import evaluate_suite

    vt = json.loads((ROOT / "policies" / "vertical_track.json").read_text())
    files = []
    for name, policy, text in (
        (
            "ct",
            json.loads(CT.read_text()),
            "-0.01 + 1.02 * tanh(-4.4 * obs_ct[11] - 1.6 * obs_ct[2]) - 0.84 * obs_ct[9]",
        ),
        ("vt", vt, "0.3183 * obs_vt[3] + tanh(1.6 * obs_vt[1] * (-4.8 * obs_vt[12] - 0.47 * obs_vt[5]))"),
    ):
        files.append(tmp_path / f"{name}.json")
        law.save(law.document(policy, [text], {}), files[-1])
    spec = [f"laws={files[0]}+{files[1]}"]
    kw = {"split": "validation", "conditions": ["random-calm", "random-gauss-markov"], "limit": 1, "fmu": fmu_path}
    py = evaluate_suite(spec, backend="python", **kw)
    rt = evaluate_suite(spec, backend="runtime", threads=2, **kw)
    assert (
        py["controllers"][0]["description"]
        == rt["controllers"][0]["description"]
        == ("CrossTrack law + VerticalTrack law + PI surge")
    )
    assert len(py["rows"]) == len(rt["rows"]) == 2
    for a, b in zip(py["rows"], rt["rows"], strict=True):
        assert (a["steps"], a["completed"], a["error"]) == (b["steps"], b["completed"], b["error"]), a["scenario"]
        assert a["completed"] and a["steps"] > 1000
        for m in METRICS:
            assert a[m] == pytest.approx(b[m], rel=1e-6, abs=1e-9, nan_ok=True), f"{a['scenario']}: {m}"


def test_the_distill_command_writes_a_law_per_agent(fmu_path, tmp_path, capsys):
    from auv_fmu_gym.cli import main

    vt = str(ROOT / "policies" / "vertical_track.json")
    base = ["--fmu", fmu_path, "distill", str(CT), vt, "--out", str(tmp_path / "laws"), "--budget", "6"]
    fast = ["--iterations", "0", "--per-iteration", "1", "--condition", "random-calm", "--effort", "0.05"]
    assert main(base + fast) == 0
    printed = capsys.readouterr().out
    for name in ("law_cross_track", "law_vertical_track"):
        p = NumpyPolicy.load(tmp_path / "laws" / f"{name}.json")
        assert p.laws is not None and law.nodes(p.laws[0]) <= 6 and f"{name}.json" in printed
    record = json.loads((tmp_path / "laws" / "distill.json").read_text())
    assert record["budget"] == 6 and len(record["iterations"]) == 1
    assert main(base + fast + ["--gains", str(CT)]) == 2
    assert "is not an auv-fmu-pid-gains file" in capsys.readouterr().err


def test_a_restamped_law_is_the_same_controller_to_the_seal(tmp_path):
    """The sealed test split's digest leaves out a law's FMU stamp, as a policy's: a restamp is no new method, and a
    changed formula is."""
    from auv_fmu_gym.evaluation import sealed

    document = law_document("tanh(-5 * obs_ct[11])")
    paths = [tmp_path / f"{name}.json" for name in ("a", "restamped", "other")]
    law.save(document, paths[0])
    restamped = json.loads(json.dumps(document))
    restamped["fmu"]["guid"] = "{00000000-0000-0000-0000-000000000000}"
    restamped["metadata"]["restamped"] = [{"from": document["fmu"]["guid"], "to": restamped["fmu"]["guid"]}]
    law.save(restamped, paths[1])
    law.save(law_document("tanh(-6 * obs_ct[11])"), paths[2])
    a, b, c = (sealed.digest(p) for p in paths)
    assert a == b != c

"""Suite evaluation: the runtime's expansion is what both backends fly, the Python backend (FMPy + numpy policies)
and the runtime backend (`auv-policy-run suite`) give the same rows, and the eval/plot CLI's outputs and errors."""

import json
import math
import tomllib
from pathlib import Path

import pytest

from auv_fmu_gym import suite
from auv_fmu_gym.cli import main
from auv_fmu_gym.evaluation.controllers import Controller, SpecError, parse_spec
from auv_fmu_gym.evaluation.metrics import METRICS, SCENARIO_FIELDS
from auv_fmu_gym.evaluation.suite_eval import BACKENDS, evaluate_suite
from auv_fmu_gym.export.gains import read_gains

ROOT = Path(__file__).resolve().parents[2]
CT, VT, E2E = (str(ROOT / "policies" / f) for f in ("cross_track.json", "vertical_track.json", "path_following.json"))
TUNED = str(ROOT / "policies" / "pid_tuned.json")
# With the tuned-PID gains alone and beside an agent: both backends must set the gains file's parameters.
SPECS = ["pid", f"pair={CT}+{VT}", f"e2e={E2E}", f"tuned={TUNED}", f"ct-tuned={CT}+{TUNED}"]
CONDITIONS = [
    "test-path-calm",
    "test-path-current",
    "random-calm",
    "random-gauss-markov",
    "random-calm-on-path",
    "random-gauss-markov-on-path",
    "random-constant-0.5",
    "random-constant-1.0",
]
REL, ABS = 1e-6, 1e-9


@pytest.fixture(scope="module")
def documents(fmu_path):
    """The first scenario of every condition of the test split, flown by both backends."""
    py = evaluate_suite(SPECS, limit=1, fmu=fmu_path, backend="python")
    rt = evaluate_suite(SPECS, limit=1, fmu=fmu_path, backend="runtime", threads=2)
    return py, rt


def _undefined(x) -> bool:
    """null in a document, NaN in memory: a figure not defined for the run (the steady part of one that never
    settled, the transient of one that started on the path)."""
    return x is None or (isinstance(x, float) and math.isnan(x))


def _close(a, b) -> bool:
    if _undefined(a) or _undefined(b):
        return _undefined(a) and _undefined(b)
    return abs(a - b) <= max(REL * abs(b), ABS)


def test_the_backends_agree_on_every_row(documents):
    py, rt = documents
    assert len(py["rows"]) == len(rt["rows"]) == len(SPECS) * len(CONDITIONS)
    worst = 0.0
    for a, b in zip(py["rows"], rt["rows"], strict=True):
        where = f"{a['controller']} on {a['scenario']}"
        assert (a["controller"], a["scenario"]) == (b["controller"], b["scenario"])
        assert a["error"] is None and b["error"] is None, where
        assert (a["steps"], a["completed"]) == (b["steps"], b["completed"]), where
        assert a["completed"] and a["steps"] > 100, where
        assert set(a) == set(b), where
        for m in METRICS:
            assert _close(a[m], b[m]), f"{where}: {m} {a[m]} (python) vs {b[m]} (runtime)"
            if not _undefined(b[m]):
                worst = max(worst, abs(a[m] - b[m]) / max(abs(b[m]), ABS))
        # Every run here settles; the test path starts on the path (no transient), the random paths 5 m off it,
        # and there the two parts make up the whole.
        assert not _undefined(b["settle_time"]), where
        if "test-path" in b["condition"] or b["condition"].endswith("-on-path"):
            assert b["settle_time"] == b["step"] and _undefined(b["rms_e_transient"]), where
        else:
            n_t = round(b["settle_time"] / b["step"]) - 1
            whole = (b["rms_e_transient"] ** 2 * n_t + b["rms_e_steady"] ** 2 * (b["steps"] - n_t)) / b["steps"]
            assert n_t > 0 and whole == pytest.approx(b["rms_e"] ** 2, rel=1e-9), where
    print(f"largest relative difference between the backends: {worst:.1e}")
    # The statistics come from the runtime in both cases: the same numbers to rounding.
    for g, h in zip(py["statistics"], rt["statistics"], strict=True):
        assert (g["controller"], g["condition"], g["scenarios"]) == (h["controller"], h["condition"], h["scenarios"])
        assert _close(g["metrics"]["rms_e"]["mean"], h["metrics"]["rms_e"]["mean"])
        if g["paired"] is not None:
            assert _close(g["paired"]["metrics"]["rms_h"]["mean_diff"], h["paired"]["metrics"]["rms_h"]["mean_diff"])
    assert py["controllers"] == rt["controllers"]
    assert py["baseline"] == rt["baseline"] == "pid"


def test_rows_carry_the_expansion(documents, fmu_path):
    scenarios = suite.expand("standard", "test", None, 1, fmu_path)
    assert [s["condition"] for s in scenarios] == CONDITIONS
    controllers = {c["label"]: c for c in documents[0]["controllers"]}
    assert controllers["pair"]["autopilots"] == {
        "autopilot.elevator": False,
        "autopilot.rudder": False,
        "autopilot.surge": True,
    }
    for doc in documents:
        rows = doc["rows"]
        assert [r["scenario"] for r in rows] == [s["scenario"] for s in scenarios] * len(SPECS)
        for r, s in zip(rows, scenarios * len(SPECS), strict=True):
            assert {k: r[k] for k in SCENARIO_FIELDS if k != "parameters"} == {
                k: s[k] for k in SCENARIO_FIELDS if k != "parameters"
            }
            gains = read_gains(TUNED) if r["controller"].endswith("tuned") else {}
            assert r["parameters"] == {**s["parameters"], **controllers[r["controller"]]["autopilots"], **gains}


def test_splits_are_disjoint_and_training_draws_from_its_own(fmu_path):
    spec = tomllib.loads(suite.default_suites_file().read_text())["standard"]["splits"]
    first, last = suite.train_range()
    assert (first, last) == (spec["train"]["first"], spec["train"]["last"])
    for split in ("test", "validation"):
        scenarios = suite.expand("standard", split, ["random-calm"], 3, fmu_path)
        lo, hi = spec[split]["first"], spec[split]["last"]
        for s in scenarios:
            assert lo <= s["seed"] < s["current_seed"] <= hi
            assert not first <= s["seed"] <= last
    test = suite.expand("standard", "test", ["random-calm"], 2, fmu_path)
    validation = suite.expand("standard", "validation", ["random-calm"], 2, fmu_path)
    assert {s["parameters"]["waypoints"] for s in test}.isdisjoint(s["parameters"]["waypoints"] for s in validation)


def test_controller_specs_combine_as_the_runtime_does(documents):
    assert parse_spec("pid") == ("pid", [])
    assert parse_spec(" pair = a.json + b.json ") == ("pair", ["a.json", "b.json"])
    for bad in ["", "agents", "=a.json", "pid=a.json", "x=a.json+", "a+b=c.json", 'q"=a.json']:
        with pytest.raises(SpecError, match="controller"):
            parse_spec(bad)
    runtime = {c["label"]: c for c in documents[1]["controllers"]}
    for spec in SPECS:
        c = Controller.parse(spec)
        info = c.info()
        assert info == {**runtime[c.label], "files": info["files"]}, spec
    alone = Controller.parse(f"vt={VT}")
    assert alone.description == "VerticalTrack agent + PI surge + PID rudder"
    assert alone.autopilots == {"autopilot.surge": True, "autopilot.rudder": True, "autopilot.elevator": False}
    for spec, reason in [
        (f"x={CT}+{CT}", "delta_r is driven by both"),
        (f"x={E2E}+{VT}", "driven by both the PathFollowing and the VerticalTrack agent"),
    ]:
        with pytest.raises(SpecError, match=reason):
            Controller.parse(spec)


def test_runtime_refusals_are_python_exceptions(fmu_path, monkeypatch, tmp_path):
    with pytest.raises(suite.SuiteError, match='no condition "storm"') as err:
        suite.expand("standard", "test", ["storm"], 1, fmu_path)
    assert "\n" not in str(err.value)
    with pytest.raises(suite.SuiteError, match="train split"):
        suite.expand("standard", "train", None, None, fmu_path)  # only its first scenarios, with a limit
    monkeypatch.setenv(suite.RUNTIME_ENV, str(tmp_path / "nothing"))
    with pytest.raises(FileNotFoundError, match="AUV_POLICY_RUN"):
        suite.find_runtime()
    monkeypatch.delenv(suite.RUNTIME_ENV)
    # neither a checkout's build nor a wheel's bundled binary
    monkeypatch.setattr(suite, "data_file", lambda relative: tmp_path / relative)
    with pytest.raises(FileNotFoundError, match="make runtime"):
        suite.find_runtime()


def test_train_range_checks_the_file(tmp_path):
    bad = tmp_path / "s.toml"
    bad.write_text("version = 5\n[standard.splits]\ntrain = { first = 1, last = 2 }\n")
    with pytest.raises(suite.SuiteError, match="version 5, this tool reads version 1, 2, 3 or 4"):
        suite.train_range(suites_file=bad)
    bad.write_text("version = 1\n[standard.splits]\ntrain = { first = 5, last = 2 }\n")
    with pytest.raises(suite.SuiteError, match="first <= last"):
        suite.train_range(suites_file=bad)
    with pytest.raises(suite.SuiteError, match="no suite 'other'"):
        suite.train_range("other", suites_file=bad)


def test_eval_cli_writes_json_and_markdown_and_plot_draws_them(fmu_path, tmp_path, capsys):
    doc, md = tmp_path / "eval.json", tmp_path / "eval.md"
    args = ["--fmu", fmu_path, "eval", "--controller", "pid", "--controller", f"ct={CT}"]
    args += ["--condition", "test-path-calm", "--condition", "random-calm", "--limit", "2", "--threads", "2"]
    assert main([*args, "--json", str(doc), "--markdown", str(md)]) == 0
    document = json.loads(doc.read_text())
    assert document["format"] == "auv-fmu-eval" and document["backend"] == "runtime"
    assert [(r["controller"], r["condition"]) for r in document["rows"]] == [
        (c, cond) for c in ("pid", "ct") for cond in ("test-path-calm", "random-calm", "random-calm")
    ]
    assert len(document["statistics"]) == 4 and document["statistics"][2]["paired"]["n"] == 1
    text = md.read_text()
    assert "| pid | test-path-calm | 1 | 100% |" in text and "| ct | random-calm | 2 | 100% |" in text
    assert "\\|mean h\\|" in text and "CrossTrack agent + PI surge + PID elevator" in text
    assert "ct" in capsys.readouterr().out

    out = tmp_path / "fig"
    assert main(["--fmu", fmu_path, "plot", "--eval", str(doc), "--out", str(out)]) == 0
    assert sorted(p.name for p in out.glob("*.png")) == ["eval_random-calm.png", "eval_test-path-calm.png"]
    assert all(p.stat().st_size > 10_000 for p in out.glob("*.png"))


def _one_line_error(capsys, argv, code=2, expected=""):
    assert main(argv) == code
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("auv-fmu-gym "), err
    assert expected in err, err


def test_bad_input_is_one_line_and_exit_2(fmu_path, tmp_path, capsys):
    base = ["--fmu", fmu_path, "eval", "--limit", "1"]
    policy = tmp_path / "bad.json"
    policy.write_text('{"format": "something else"}')
    cases = [
        (["--controller", "agents"], "expected `pid` or `LABEL=A.json[+B.json]`"),
        (["--controller", "pid=a.json"], "the label must be"),
        (["--controller", f"x={tmp_path / 'missing.json'}"], "no such policy file"),
        (["--controller", f"x={policy}"], "not an auv-fmu-policy or auv-fmu-control-law file"),
        (["--controller", f"x={E2E}+{CT}"], "driven by both"),
        (["--controller", "pid", "--controller", "pid"], "two controllers are labelled 'pid'"),
        (["--controller", "pid", "--condition", "storm"], 'no condition "storm"'),
        (["--controller", "pid", "--suite", "nope"], 'no suite "nope"'),
        (["--controller", "pid", "--baseline", "other"], "baseline 'other' is none of the controllers"),
    ]
    for extra, expected in cases:
        _one_line_error(capsys, base + extra, expected=expected)
    _one_line_error(capsys, ["--fmu", str(tmp_path / "x.fmu"), "eval", "--controller", "pid"], expected="FMU not found")
    _one_line_error(capsys, ["--fmu", fmu_path, "plot", "--eval", str(policy)], expected="not an auv-fmu-eval")
    _one_line_error(capsys, ["--fmu", fmu_path, "plot", "--eval", str(tmp_path / "no.json")], expected="no such")
    _one_line_error(capsys, ["--fmu", fmu_path, "plot"], expected="nothing to plot")
    for argv, expected in [
        (["eval", "--controller", "pid", "--split", "train"], "the train split is what training draws from"),
        (["eval", "--controller", "pid", "--limit", "0"], "not a positive integer"),
        (["eval"], "--controller"),
        (["eval", "--controller", "pid", "--pid"], "unrecognized arguments: --pid"),
    ]:
        with pytest.raises(SystemExit) as exit_info:
            main(argv)
        assert exit_info.value.code == 2
        err = capsys.readouterr().err
        assert err.count("\n") == 1 and expected in err, err


def test_nan_metrics_are_written_as_null():
    text = suite.strict_json({"rows": [{"rms_e": math.nan, "steps": 0, "x": [math.inf, 1.0]}]})
    assert json.loads(text) == {"rows": [{"rms_e": None, "steps": 0, "x": [None, 1.0]}]}


def test_controllers_held_in_memory_fly_on_either_backend(fmu_path):
    from auv_fmu_gym.export.policy import NumpyPolicy

    held = Controller("ct", [NumpyPolicy.load(CT)])
    docs = [evaluate_suite([held], conditions=["test-path-calm"], fmu=fmu_path, backend=b) for b in BACKENDS]
    (a,), (b,) = (d["rows"] for d in docs)
    assert a["controller"] == b["controller"] == "ct" and a["steps"] == b["steps"]
    assert _close(a["rms_e"], b["rms_e"]) and docs[0]["baseline"] is None
    with pytest.raises(SpecError, match="without agents is `pid`"):
        evaluate_suite([Controller("PID")], fmu=fmu_path)


def test_a_robust_row_replays_from_its_parameters(fmu_path):
    """The robust suite's drawn vehicles, sensors and actuators are parameters of the rows: FMPy (the Python
    backend) flying each row's parameters gives the runtime's rows, for every condition of the suite."""
    specs = ["pid", f"pair={CT}+{VT}", f"tuned={TUNED}"]
    kw = {"suite": "robust", "split": "validation", "limit": 1, "fmu": fmu_path}
    py = evaluate_suite(specs, backend="python", **kw)
    rt = evaluate_suite(specs, backend="runtime", threads=2, **kw)
    assert len(py["rows"]) == len(rt["rows"]) == 3 * 19
    drawn = 0
    for a, b in zip(py["rows"], rt["rows"], strict=True):
        where = f"{a['controller']} on {a['scenario']}"
        assert a["parameters"] == b["parameters"] and a.get("factors") == b.get("factors"), where
        assert (a["steps"], a["completed"], a["error"]) == (b["steps"], b["completed"], b["error"]), where
        for m in METRICS:
            assert _close(a[m], b[m]), f"{where}: {m} {a[m]} (python) vs {b[m]} (runtime)"
        drawn += any(k.startswith(("vehicle.", "sensor.", "actuator.")) for k in b["parameters"])
    assert drawn == 3 * 16  # every condition but the two nominal ones and current-only draws something
    assert rt["version"] == suite.DOCUMENT_VERSION == 3 and rt["suite"]["version"] == 4


def test_a_controller_failing_everywhere_is_a_document_not_a_refusal(fmu_path, tmp_path):
    """The runtime exits 1 when a controller failed on every flight but writes its rows: fly_suite returns them (a
    search prunes such a trial, an evaluation shows it at 0%), while a refusal (bad input, exit 2) still raises."""
    # weights that overflow to inf, and inf - inf to NaN, in the first layer: every command is NaN, which the FMU
    # refuses at the first step
    document = json.loads(Path(CT).read_text())
    first = document["layers"][0]
    first["weights"] = [[1e308 * (-1) ** k for k in range(len(row))] for row in first["weights"]]
    nan = tmp_path / "nan.json"
    nan.write_text(json.dumps(document))
    flown = suite.fly_suite(["pid", f"nan={nan}+{VT}"], conditions=["random-calm"], limit=2, fmu=fmu_path, threads=2)
    failed = [r for r in flown["rows"] if r["controller"] == "nan"]
    assert len(failed) == 2 and all("NaN" in (r["error"] or "") for r in failed), [r["error"] for r in failed]
    assert all(not r["error"] for r in flown["rows"] if r["controller"] == "pid")
    with pytest.raises(suite.SuiteError, match="threads"):
        suite.run(["suite", "--threads", "0", "--controller", "pid"])


def test_the_adaptive_pid_flies_the_same_on_both_backends(fmu_path, tmp_path):
    """The adaptive PID (policy-runtime/src/adaptive.rs, its Python twin evaluation/adaptive.py) on robust scenarios
    where it rescales the gains (a damaged fin, the combined severe case) and beneath residual agents: the same rows
    and the same final estimates and multipliers on both backends."""
    base = read_gains(str(ROOT / "policies" / "pid_tuned.json"))
    settings = {"u_ref": 1.5, "forgetting": 0.999, "covariance": 1.0, "excitation": 0.002, "u_min": 0.5}
    settings |= {"spread": 4.0, "bias": 0.02}
    document = {
        "format": "auv-fmu-adaptive-pid",
        "version": 1,
        "gains": base,
        "adaptation": {
            "rudder": {**settings, "reference": [-0.46, -0.26, 0.0], "multiplier": [0.5, 4.0]},
            "elevator": {**settings, "reference": [-0.55, -0.27, -0.004, -0.05], "multiplier": [0.5, 4.0]},
        },
    }
    adaptive = tmp_path / "adaptive.json"
    adaptive.write_text(json.dumps(document))
    residual = [str(ROOT / "policies" / f) for f in ("residual_rudder.json", "residual_elevator.json")]
    specs = [f"adaptive={adaptive}", f"adaptive-residual={adaptive}+{'+'.join(residual)}"]
    kw = {"suite": "robust", "split": "validation", "limit": 1, "fmu": fmu_path}
    kw["conditions"] = ["nominal", "fin-damage-severe", "combined-severe"]
    py = evaluate_suite(specs, backend="python", **kw)
    rt = evaluate_suite(specs, backend="runtime", threads=2, **kw)
    assert len(py["rows"]) == len(rt["rows"]) == 6
    for a, b in zip(py["rows"], rt["rows"], strict=True):
        where = f"{a['controller']} on {a['scenario']}"
        assert (a["steps"], a["completed"], a["error"]) == (b["steps"], b["completed"], b["error"]), where
        for m in METRICS:
            assert _close(a[m], b[m]), f"{where}: {m} {a[m]} (python) vs {b[m]} (runtime)"
        for loop in ("rudder", "elevator"):
            x, y = a["adaptation"][loop], b["adaptation"][loop]
            assert x["updates"] == y["updates"] > 100, where
            for k in ("multiplier_mean", "multiplier_last"):
                assert _close(x[k], y[k]), f"{where}: {loop} {k} {x[k]} vs {y[k]}"
            assert all(_close(p, q) for p, q in zip(x["estimate"], y["estimate"], strict=True)), where
    by = {(r["controller"], r["condition"]): r for r in rt["rows"]}
    # The estimator sees the damaged fin (its factor 0.5) and rescales the gains up; the nominal vehicle not much.
    damaged = by["adaptive", "fin-damage-severe"]["adaptation"]["rudder"]
    nominal = by["adaptive", "nominal"]["adaptation"]["rudder"]
    assert damaged["estimate"][1] / nominal["estimate"][1] < 0.6, (damaged, nominal)
    assert damaged["multiplier_mean"] > 1.5 > nominal["multiplier_mean"] > 0.7, (damaged, nominal)
    assert rt["controllers"][0]["description"].endswith("(adaptive gains)")
    with pytest.raises(SpecError, match="beside an adaptive PID"):
        Controller.parse(f"x={adaptive}+{TUNED}", fmu_path)

"""The classical avoidance rule tuned: Optuna on the colav suite's train split, selection on validation, a rule
file the runtime flies; and the rule against the PID path follower where a sphere blocks the path."""

import csv
import json

import pytest

from auv_fmu_gym import suite
from auv_fmu_gym.cli import main
from auv_fmu_gym.evaluation.avoidance_search import FIELD_FIRST, FIELD_SEARCH, SEARCH, default_parameters, score
from auv_fmu_gym.export import field as field_file
from auv_fmu_gym.export.avoidance import PARAMETERS, read_avoidance


def row(success: bool, rms: float = 1.0, **extra):
    return {"rms_e": rms, "rms_h": 0.0, "colav": {"success": success}, "error": None, **extra}


def test_the_score_is_the_failure_rate_with_the_track_error_to_break_ties():
    assert score([row(True), row(False)]) == (pytest.approx(0.5 + 0.002), 0.5, True)
    assert score([row(True, 10.0)])[0] == pytest.approx(0.02)
    assert score([row(True, error="refused")])[2] is False
    assert score([{"rms_e": 1.0, "rms_h": 0.0, "error": None}])[2] is False, "a row without obstacles"


def test_the_search_writes_a_rule_file_that_the_runtime_flies(tmp_path, fmu_path, capsys):
    out = tmp_path / "colav_classical.json"
    args = ["--fmu", fmu_path, "tune-avoidance", str(out), "--trials", "3", "--scenarios", "2", "--top", "2"]
    assert main([*args, "--condition", "proficient", "--no-progress", "--threads", "1"]) == 0
    assert "on validation" in capsys.readouterr().out
    document = json.loads(out.read_text())
    d = document["description"]
    assert read_avoidance(out) == document["parameters"] and set(document["parameters"]) == set(PARAMETERS)
    assert d["provisional"] == default_parameters(fmu_path)
    assert {name for name, _, _ in SEARCH} == set(PARAMETERS)
    trials = list(csv.DictReader(open(out.with_suffix(".trials.csv"))))
    assert len(trials) == 3
    assert float(trials[0]["avoidance.distance"]) == pytest.approx(d["provisional"]["avoidance.distance"], rel=1e-5)
    rows = suite.fly_suite(
        [f"classical={out}"], suite="colav", split="validation", conditions=["proficient"], fmu=fmu_path
    )["rows"]
    assert score(rows)[:2] == (pytest.approx(d["validation_score"], abs=1e-12), d["validation_success"])
    assert all(r["parameters"]["avoidance.enabled"] is True for r in rows)
    assert all(r["parameters"]["avoidance.gain"] == document["parameters"]["avoidance.gain"] for r in rows)


def test_the_committed_rule_is_the_fmus_default(fmu_path):
    """policies/colav_classical.json (experiments/colav-classical) holds the values the FMU starts with."""
    from auv_fmu_gym.basics.files import repository_root

    assert read_avoidance(repository_root() / "policies" / "colav_classical.json") == default_parameters(fmu_path)


def test_a_rule_file_of_another_format_or_with_bad_values_is_refused(tmp_path):
    other = tmp_path / "gains.json"
    other.write_text(json.dumps({"format": "auv-fmu-pid-gains", "version": 1, "gains": {}}))
    assert read_avoidance(other) is None
    bad = tmp_path / "bad.json"
    values = {"avoidance.distance": 20.0, "avoidance.margin": 0.5, "avoidance.gain": 1.5}
    bad.write_text(json.dumps({"format": "auv-fmu-avoidance", "version": 1, "parameters": values}))
    with pytest.raises(ValueError, match=r"avoidance\.gain = 1\.5: the gain is a finite number from 0 to 1"):
        read_avoidance(bad)
    # each parameter's own rule, in the runtime's words (policy-runtime/src/avoidance.rs)
    for name, value, rule in [
        ("avoidance.distance", -3, r"the blocking distance is a finite number >= 0 \(m\)"),
        ("avoidance.margin", float("inf"), r"the blocking margin is a finite number >= 0 \(rad\)"),
    ]:
        bad.write_text(json.dumps({"format": "auv-fmu-avoidance", "version": 1, "parameters": {**values, name: value}}))
        with pytest.raises(ValueError, match=rf"{name} = {value!r}: {rule}$"):
            read_avoidance(bad)


def test_both_backends_fly_the_rule_among_obstacles_alike(fmu_path):
    """`auv-fmu-gym eval --suite colav`: the Python backend (FMPy and the numpy loop) and the runtime give the same
    rows, the colav part and the spheres in use included."""
    from auv_fmu_gym.basics.files import repository_root
    from auv_fmu_gym.evaluation.metrics import METRICS
    from auv_fmu_gym.evaluation.suite_eval import evaluate_suite

    rule = repository_root() / "policies" / "colav_classical.json"
    specs = ["pid", f"classical={rule}"]
    kw = {"suite": "colav", "split": "validation", "conditions": ["beginner", "advanced"], "limit": 2, "fmu": fmu_path}
    rt = evaluate_suite(specs, backend="runtime", threads=2, **kw)
    py = evaluate_suite(specs, backend="python", **kw)
    assert py["controllers"] == rt["controllers"]
    assert rt["controllers"][1]["description"].endswith("+ avoidance rule")
    for a, b in zip(py["rows"], rt["rows"], strict=True):
        where = (b["controller"], b["scenario"])
        assert (a["controller"], a["scenario"], a["steps"], a["completed"]) == (*where, b["steps"], b["completed"])
        assert set(a) == set(b), where
        assert a.get("obstacles_in_use") == b.get("obstacles_in_use"), where
        assert ("colav" in b) == (b["condition"] == "advanced"), where
        if "colav" in b:
            got, want = a["colav"], b["colav"]
            assert {k: got[k] for k in ("success", "collided", "collisions")} == {
                k: want[k] for k in ("success", "collided", "collisions")
            }, where
            assert got["clearance_min"] == pytest.approx(want["clearance_min"], abs=1e-9), where
            assert got["end_distance"] == pytest.approx(want["end_distance"], abs=1e-9), where
            assert got["clear_steps"] == want["clear_steps"], where
            for k in ("rms_e_clear", "rms_h_clear"):
                assert got[k] == pytest.approx(want[k], rel=1e-9, abs=1e-12), (where, k)
            assert a["goal"] == b["goal"] and b["goal"]["radius"] == 5.0, where
        for m in METRICS:
            if b[m] is not None:
                assert a[m] == pytest.approx(b[m], rel=1e-6, abs=1e-9), (where, m)
    from auv_fmu_gym.evaluation.tables import markdown

    report = markdown(rt)
    assert "Among obstacles" in report and "| classical | advanced | 2 |" in report
    advanced = [r for r in rt["rows"] if r["condition"] == "advanced"]
    assert {r["controller"]: r["colav"]["collided"] for r in advanced if r["seed"] == advanced[0]["seed"]} == {
        "pid": True,
        "classical": False,
    }


def test_the_field_search_writes_a_field_file_that_the_runtime_flies(tmp_path, fmu_path):
    out = tmp_path / "colav_field.json"
    args = ["--fmu", fmu_path, "tune-avoidance", str(out), "--method", "field", "--trials", "2", "--scenarios", "2"]
    assert main([*args, "--top", "1", "--condition", "advanced", "--no-progress", "--threads", "1"]) == 0
    document = json.loads(out.read_text())
    d = document["description"]
    assert document["format"] == field_file.FORMAT and d["tool"].endswith("--method field")
    assert field_file.read_field(out) == document["parameters"]
    assert set(document["parameters"]) == set(field_file.PARAMETERS) == {name for name, _, _ in FIELD_SEARCH}
    assert d["provisional"] == FIELD_FIRST
    rows = suite.fly_suite([f"field={out}"], suite="colav", split="validation", conditions=["advanced"], fmu=fmu_path)
    assert score(rows["rows"])[:2] == (pytest.approx(d["validation_score"], abs=1e-12), d["validation_success"])
    assert all(r["parameters"]["setpoint.course_external"] is True for r in rows["rows"])


def test_a_field_file_with_bad_values_or_beside_the_rule_is_refused(tmp_path, fmu_path):
    from auv_fmu_gym.basics.files import repository_root
    from auv_fmu_gym.evaluation.controllers import Controller, SpecError

    bad = tmp_path / "bad.json"
    for name, value, rule in [
        ("field.distance", 0.0, r"the influence distance is a finite number > 0 \(m\)"),
        ("field.memory", 1.0, r"the memory is a finite number from 0 up to, not including, 1"),
        ("field.circulation", float("nan"), r"the circulation is a finite number >= 0"),
    ]:
        bad.write_text(json.dumps(field_file.field_document({**FIELD_FIRST, name: value}, {})))
        with pytest.raises(ValueError, match=rf"{name} = {value!r}: {rule}$"):
            field_file.read_field(bad)
    good = tmp_path / "field.json"
    good.write_text(json.dumps(field_file.field_document(FIELD_FIRST, {})))
    rule = repository_root() / "policies" / "colav_classical.json"
    with pytest.raises(SpecError, match="beside the avoidance rule"):
        Controller.parse(f"x={good}+{rule}", fmu_path)
    with pytest.raises(SpecError, match="steers through the rudder autopilot, which an agent drives"):
        Controller.parse(f"x={good}+{repository_root() / 'policies' / 'cross_track.json'}", fmu_path)


@pytest.mark.parametrize("method", ["field", "detour"])
def test_both_backends_fly_the_setpoint_avoidances_alike(tmp_path, fmu_path, method):
    """The potential field and the rule with a memory (policy-runtime/src/field.rs, detour.rs; their twins
    evaluation/field.py, detour.py) among obstacles, on the test sphere and at the walls: the same rows on both
    backends, the PID's own where nothing is near (beginner)."""
    from auv_fmu_gym.evaluation.metrics import METRICS
    from auv_fmu_gym.evaluation.suite_eval import evaluate_suite
    from auv_fmu_gym.export import detour as detour_file

    path = tmp_path / f"{method}.json"
    document = {
        "field": lambda: field_file.field_document(FIELD_FIRST, {}),
        "detour": lambda: detour_file.detour_document(
            {"detour.distance": 10.4, "detour.margin": 1.24, "detour.gain": 0.7, "detour.hold": 3.0}, {}
        ),
    }[method]()
    path.write_text(json.dumps(document))
    specs = ["pid", f"{method}={path}"]
    for kw in (
        {"split": "validation", "conditions": ["beginner", "expert"], "limit": 2},
        {"split": "test", "conditions": ["test-sphere", "vertical", "horizontal"]},
    ):
        kw |= {"suite": "colav", "fmu": fmu_path}
        rt = evaluate_suite(specs, backend="runtime", threads=2, **kw)
        py = evaluate_suite(specs, backend="python", **kw)
        assert py["controllers"] == rt["controllers"]
        assert rt["controllers"][1]["description"].endswith(
            {"field": "+ potential field", "detour": "+ detour rule"}[method]
        )
        for a, b in zip(py["rows"], rt["rows"], strict=True):
            where = (b["controller"], b["scenario"])
            # the same flight to the bit: the colav figures (clearance, the tracking on the clear stretches) equal;
            # the whole-run metrics differ only by the order numpy sums in
            assert (a["steps"], a["completed"], a.get("colav")) == (b["steps"], b["completed"], b.get("colav")), where
            for m in METRICS:
                if b[m] is not None:
                    assert a[m] == pytest.approx(b[m], rel=1e-9, abs=1e-12), (where, m)
        by = {(r["controller"], r["condition"], r["index"]): r for r in rt["rows"]}
        for (controller, condition, index), r in by.items():
            if controller == method and condition == "beginner":
                assert r["rms_e"] == by["pid", condition, index]["rms_e"], "nothing near: the PID to the bit"
            if controller == method and condition != "beginner":
                assert r["colav"]["clear_steps"] < r["steps"], "it saw the obstacles"
        if kw["split"] == "test":
            assert by["pid", "test-sphere", 0]["colav"]["collided"]
            assert by[method, "test-sphere", 0]["colav"]["success"]


def test_the_detour_search_starts_from_the_tuned_rule_and_draws_whole_holds(tmp_path, fmu_path):
    from auv_fmu_gym.evaluation.avoidance_search import DETOUR_SEARCH
    from auv_fmu_gym.export import detour as detour_file

    out = tmp_path / "colav_detour.json"
    args = ["--fmu", fmu_path, "tune-avoidance", str(out), "--method", "detour", "--trials", "3", "--scenarios", "1"]
    assert main([*args, "--top", "2", "--condition", "proficient", "--no-progress", "--threads", "1"]) == 0
    document = json.loads(out.read_text())
    assert detour_file.read_detour(out) == document["parameters"]
    assert {name for name, _, _ in DETOUR_SEARCH} == set(detour_file.PARAMETERS)
    rule = default_parameters(fmu_path)
    assert document["description"]["provisional"] == {
        **{f"detour.{k.removeprefix('avoidance.')}": v for k, v in rule.items()},
        "detour.hold": 3.0,
    }
    holds = [float(t["detour.hold"]) for t in csv.DictReader(open(out.with_suffix(".trials.csv")))]
    assert len(holds) == 3 and all(h.is_integer() and 0 <= h <= 30 for h in holds), holds

"""The tuned-PID baseline: Optuna on the train split, selection on validation, a gains file the runtime flies."""

import csv
import json

import pytest

from auv_fmu_gym import suite
from auv_fmu_gym.cli import main
from auv_fmu_gym.evaluation.pid_search import SEARCH, paper_gains, score


def test_score_is_the_mean_track_error_and_flags_incomplete_scenarios():
    rows = [{"rms_e": 0.5, "rms_h": 0.25, "completed": True}, {"rms_e": 1.0, "rms_h": 0.25, "completed": True}]
    assert score(rows) == (1.0, True)
    assert score([*rows, {"rms_e": 9.0, "rms_h": 0.0, "completed": False}])[1] is False
    assert score([{"rms_e": None, "rms_h": None, "completed": False, "error": "refused"}])[1] is False


def test_the_pid_search_writes_gains_that_the_runtime_flies(tmp_path, fmu_path, capsys):
    out = tmp_path / "pid_tuned.json"
    args = ["--fmu", fmu_path, "tune-pid", str(out), "--trials", "3", "--scenarios", "2", "--top", "2"]
    assert main([*args, "--no-progress", "--threads", "1"]) == 0
    assert "on validation" in capsys.readouterr().out
    document = json.loads(out.read_text())
    d = document["description"]
    assert document["format"] == "auv-fmu-pid-gains" and set(document["gains"]) == {n for n, _, _ in SEARCH}
    assert (
        d["paper_gains"]
        == paper_gains(fmu_path)
        == {
            "autopilot.rudder_kp": 1.8,
            "autopilot.rudder_ki": 0.01,
            "autopilot.rudder_kd": 0.035,
            "autopilot.elevator_kp": 3.5,
            "autopilot.elevator_ki": 0.05,
            "autopilot.elevator_kd": 0.03,
        }
    )
    trials = list(csv.DictReader(open(out.with_suffix(".trials.csv"))))
    assert len(trials) == 3 and float(trials[0]["autopilot.rudder_kp"]) == 1.8, "the paper's gains come first"
    # The chosen trial is among the best on train, and its validation figure is what the runtime measures.
    assert d["train_score"] <= max(float(t["train_score"]) for t in trials if t["train_score"])
    rows = suite.fly_suite([f"tuned={out}"], split="validation", conditions=list(d["conditions"]), fmu=fmu_path)["rows"]
    assert score(rows) == (pytest.approx(d["validation_score"], abs=1e-12), True)
    assert all(r["parameters"]["autopilot.rudder_kp"] == document["gains"]["autopilot.rudder_kp"] for r in rows)


def test_the_train_split_flies_only_its_first_scenarios(fmu_path):
    with pytest.raises(suite.SuiteError, match="what training draws from"):
        suite.fly_suite(["pid"], split="train", conditions=["random-calm"], fmu=fmu_path)
    rows = suite.fly_suite(["pid"], split="train", conditions=["random-calm"], limit=1, fmu=fmu_path)["rows"]
    assert [r["seed"] for r in rows] == [1_000_000]

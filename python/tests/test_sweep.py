"""Ray Tune sweeps (`auv-fmu-gym sweep`): the sweep file's checks, a two-trial grid on SB3, Optuna with ASHA on
RLlib trials, a trial killed in the middle that restarts from its last checkpoint through `--resume`, and a sweep
whose driver died, resumed."""

import csv
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from test_rllib import TINY, kill_once

from auv_fmu_gym.cli import main
from auv_fmu_gym.training.sweep import apply, load_sweep, run_sweep

# Ray Tune sweeps of real trials, a local Ray per module (170 s in all, measured): make test's, not make check's
pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def folder(tmp_path_factory):
    d = tmp_path_factory.mktemp("sweep")
    (d / "tiny.toml").write_text(TINY)
    return d


def sweep_file(folder: Path, name: str, sweep: str, space: str, extra: str = "") -> Path:
    path = folder / f"{name}.toml"
    path.write_text(f'version = 1\n[sweep]\nagent = "ct"\npreset = "tiny"\nconfig = "tiny.toml"\n{sweep}\n'
                    f"[space]\n{space}\n{extra}")  # fmt: skip
    return path


def rows_of(path: Path) -> list[dict]:
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def test_the_sweep_file_is_checked(folder):
    cases = [
        ('backend = "tf"', "seed = [0]", "backend 'tf'"),
        ('search = "bayes"', "seed = [0]", "search 'bayes'"),
        ("timestep = 10", "seed = [0]", "unknown key 'timestep' in [sweep]"),
        ("", "", "an empty [space]"),
        ("", '"ppo.learning_rat" = [1e-4]', "unknown key 'learning_rat' in [tiny.ppo]; did you mean 'learning_rate'"),
        ("", '"ppo.learning_rate" = { normal = [0, 1] }', "must be a list or one of"),
        ("", '"ppo.learning_rate" = { loguniform = [0.0, 1e-3] }', "loguniform needs low > 0"),
        ("", '"optim.lr" = [1]', "'optim' is not a preset section"),
    ]
    for i, (sweep, space, message) in enumerate(cases):
        with pytest.raises(ValueError, match=message.replace("[", r"\[").replace("(", r"\(")):
            load_sweep(sweep_file(folder, f"bad{i}", sweep, space))
    sweep = load_sweep(sweep_file(folder, "good", "", '"env.reward" = ["metres", "paper"]\nseed = [0, 1]'))
    assert sweep["agent"] == "CrossTrack" and sweep["backend"] == "sb3" and sweep["asha"] is None
    from auv_fmu_gym.training.presets import load_preset

    preset = load_preset("tiny", folder / "tiny.toml")
    changed = apply(preset, {"env.reward": "paper", "ppo.n_epochs": 3})
    assert changed["env"]["reward"] == "paper" and changed["ppo"]["n_epochs"] == 3
    assert preset["env"]["reward"] == "metres"  # a copy


def test_a_two_trial_grid_on_sb3(local_ray, folder, fmu_path, capsys):
    path = sweep_file(folder, "grid", 'backend = "sb3"\ntimesteps = 2048', "seed = [0, 1]")
    out = folder / "grid-out"
    assert main(["--fmu", fmu_path, "sweep", str(path), "--out", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "2 trials" in printed and "seed=0" in printed and "seed=1" in printed
    summary = json.loads((out / "summary.json").read_text())
    assert [r["status"] for r in summary] == ["completed", "completed"]
    assert sorted(r["params"]["seed"] for r in summary) == [0, 1]
    assert summary[0]["best_score"] >= summary[1]["best_score"]  # best first
    for r in summary:
        run = json.loads((Path(r["folder"]) / "run.json").read_text())
        assert run["seed"] == r["params"]["seed"] and run["timesteps"] == r["timesteps"] == 2048
        scores = [float(v["score"]) for v in rows_of(Path(r["folder"]) / "validation.csv")]
        assert len(scores) == 2 and r["best_score"] == max(scores) == run["validation_score"]
    assert len(rows_of(out / "summary.csv")) == 2
    # the same folder again: refused, then replaced with --overwrite
    assert main(["--fmu", fmu_path, "sweep", str(path), "--out", str(out)]) == 2
    assert "not empty" in capsys.readouterr().err


def test_optuna_and_asha_on_rllib_trials(local_ray, folder, fmu_path):
    path = sweep_file(
        folder,
        "optuna",
        'backend = "rllib"\nsearch = "optuna"\nsamples = 2\ntimesteps = 2048\nenv_runners = 2',
        '"ppo.learning_rate" = { loguniform = [1e-4, 1e-3] }\nseed = [0, 1]',
        "[asha]\ngrace_period = 1\nreduction_factor = 2\n",
    )
    rows = run_sweep(path, folder / "optuna-out", fmu_path)
    assert len(rows) == 2
    for r in rows:
        assert r["status"] in ("completed", "stopped early (ASHA)"), r["status"]
        assert 1e-4 <= r["params"]["ppo.learning_rate"] <= 1e-3 and r["params"]["seed"] in (0, 1)
        assert r["best_score"] is not None
        run = Path(r["folder"])
        assert (run / "best_checkpoint" / "rllib_checkpoint.json").is_file()
        if r["status"] == "completed":
            assert json.loads((run / "run.json").read_text())["backend"] == "rllib"
    # each trial's preset value reached the learner: RLlib logged the trial's learning rate
    for r in rows:
        logged = {float(p["train/learning_rate"]) for p in rows_of(Path(r["folder"]) / "progress.csv")}
        assert len(logged) == 1 and logged.pop() == pytest.approx(r["params"]["ppo.learning_rate"], rel=1e-6)


def test_a_killed_trial_restarts_from_its_checkpoint(local_ray, folder, fmu_path):
    path = sweep_file(folder, "killed", 'backend = "sb3"\ntimesteps = 3072\nmax_failures = 2', "seed = [3]")
    out = folder / "killed-out"

    def after_the_first_report() -> bool:
        # The trial writes its checkpoint, then reports it: Tune's driver knows of the first checkpoint once the
        # trial has written the second (killed on the first, the trial can die before its report reaches the
        # driver, and Tune then restarts it from nothing: seen once in a fresh clone's `make test`).
        states = list(out.glob("trials/*/checkpoint/state.json"))
        return bool(states) and json.loads(states[0].read_text())["num_timesteps"] >= 2048

    with kill_once(b"ray::ImplicitFunc", after_the_first_report) as killed:  # Tune's function trainables
        (row,) = run_sweep(path, out, fmu_path)
    assert killed, "no trial process was found to kill"
    assert row["status"] == "completed" and row["restarts"] == 1 and row["timesteps"] == 3072
    run_folder = Path(row["folder"])
    run = json.loads((run_folder / "run.json").read_text())
    assert run["resumed_from"] is not None and run["resumed_from"] >= 1024 and run["timesteps"] == 3072
    # nothing logged twice or lost: one validation row per pass, in order
    assert [int(v["timesteps"]) for v in rows_of(run_folder / "validation.csv")] == [1024, 2048, 3072]
    assert (run_folder / "best_model.zip").is_file() and (run_folder / "final_model.zip").is_file()


def test_a_sweep_whose_driver_died_resumes(local_ray, folder, fmu_path, capsys):
    """The sweep's driver (its own process and local Ray) killed once Tune has recorded a trial's checkpoint;
    `sweep --resume` finishes every trial, the recorded one from its checkpoint."""
    path = sweep_file(folder, "driver", 'backend = "sb3"\ntimesteps = 3072', "seed = [0, 1]")
    out = folder / "driver-out"
    argv = [sys.executable, "-m", "auv_fmu_gym.cli", "--fmu", fmu_path, "sweep", str(path), "--out", str(out)]
    driver = subprocess.Popen(argv, start_new_session=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        deadline = time.monotonic() + 240
        while time.monotonic() < deadline and driver.poll() is None:
            states = list((out / "tune").glob("experiment_state-*.json"))
            if states and "checkpoint_0000" in states[0].read_text():
                break
            time.sleep(0.05)
        assert driver.poll() is None, "the sweep ended before a checkpoint was recorded"
    finally:
        os.killpg(driver.pid, signal.SIGKILL)  # the driver, its Ray and the trials
        driver.wait()
    assert not (out / "summary.json").exists()
    with pytest.raises(ValueError, match="is not the sweep"):
        run_sweep(sweep_file(folder, "other", 'backend = "sb3"\ntimesteps = 4096', "seed = [0, 1]"), out, fmu_path,
                  resume=True)  # fmt: skip
    rows = run_sweep(path, out, fmu_path, resume=True)
    assert sorted(r["params"]["seed"] for r in rows) == [0, 1]
    assert [r["status"] for r in rows] == ["completed", "completed"] and sum(r["restarts"] for r in rows) >= 1
    for r in rows:
        assert [int(v["timesteps"]) for v in rows_of(Path(r["folder"]) / "validation.csv")] == [1024, 2048, 3072]

"""Residual agents end to end: a short PPO run of the rudder's residual on the robust-tuned PID under a randomized
vehicle, its export (the residual input, the preset's scale, the autopilot's command in the observation, every
autopilot on), and the runtime flying it as `LABEL=GAINS.json+RESIDUAL.json` with the rows of FMPy and numpy."""

import json
from pathlib import Path

import numpy as np
import pytest

from auv_fmu_gym.cli import main
from auv_fmu_gym.evaluation.controllers import SpecError
from auv_fmu_gym.evaluation.metrics import METRICS
from auv_fmu_gym.evaluation.suite_eval import evaluate_suite
from auv_fmu_gym.export.policy import NumpyPolicy
from auv_fmu_gym.training.sb3 import load_run

ROOT = Path(__file__).resolve().parents[2]
GAINS = str(ROOT / "policies" / "pid_robust.json")
CT = str(ROOT / "policies" / "cross_track.json")
SCALE = 0.12

PRESET = f"""
version = 2
[tiny-residual]
description = "smoke test of a residual agent under uncertainty"
n_envs = 2
[tiny-residual.validation]
conditions = ["mismatch-30"]
freq = 256
limit = 2
[tiny-residual.timesteps]
ResidualRudder = 512
[tiny-residual.ppo]
learning_rate = 3e-4
n_steps = 128
batch_size = 64
n_epochs = 2
gamma = 0.99
[tiny-residual.policy]
pi = [16, 16]
vf = [16, 16]
activation = "tanh"
log_std_init = -0.5
[tiny-residual.normalize]
obs = true
reward = true
[tiny-residual.env]
path = "random"
current = "none"
n_waypoints = 3
max_steps = 200
seed_suite = "robust"
gains = "{GAINS}"
residual_scale = {SCALE}
reward = "metres"
randomize = {{ suite = "robust", conditions = ["mismatch-30", "all"] }}
"""


@pytest.fixture(scope="module")
def exported(tmp_path_factory, fmu_path):
    folder = tmp_path_factory.mktemp("residual")
    config = folder / "tiny.toml"
    config.write_text(PRESET)
    args = ["--fmu", fmu_path, "train", "rr", "--preset", "tiny-residual", "--config", str(config)]
    assert main([*args, "--out", str(folder / "rr"), "--no-progress"]) == 0
    out = folder / "rr.json"
    assert main(["--fmu", fmu_path, "export", str(folder / "rr"), str(out)]) == 0
    return folder / "rr", out


def test_the_export_knows_a_residual_policy(exported, model):
    run, out = exported
    document = json.loads(out.read_text())
    assert document["agent"] == "ResidualRudder"
    assert document["action"]["variables"] == ["delta_r_residual"]
    assert document["action"]["scale"] == [SCALE]
    assert document["observation"]["variables"] == [*model.names("obs_ct"), "delta_r_autopilot"]
    assert document["autopilots"] == {"autopilot.surge": True, "autopilot.rudder": True, "autopilot.elevator": True}
    # the numpy policy is SB3's deterministic action, scaled to the residual input
    sb3, vec_normalize = load_run(run, "best")
    policy = NumpyPolicy.load(out)
    rng = np.random.default_rng(0)
    obs = rng.uniform(-0.5, 0.5, (64, 17)).astype(np.float32)
    want, _ = sb3.predict(vec_normalize.normalize_obs(obs), deterministic=True)
    got = np.array([policy.inputs(o) for o in obs.astype(np.float64)])
    assert got == pytest.approx(np.clip(want, -1, 1) * SCALE, abs=1e-5)
    run_json = json.loads((run / "run.json").read_text())
    assert run_json["validation"]["conditions"] == ["mismatch-30"]


def test_the_runtime_and_fmpy_fly_the_residual_on_its_pid(exported, fmu_path):
    _, out = exported
    specs = ["pid", f"robust={GAINS}", f"residual={GAINS}+{out}"]
    kw = {"suite": "robust", "split": "validation", "conditions": ["nominal", "all"], "limit": 1, "fmu": fmu_path}
    rt = evaluate_suite(specs, backend="runtime", threads=2, **kw)
    py = evaluate_suite(specs, backend="python", **kw)
    info = {c["label"]: c for c in rt["controllers"]}
    assert info["residual"]["autopilots"]["autopilot.rudder"] is True
    assert info["residual"]["description"].startswith("ResidualRudder residual agent + PI surge + PID rudder")
    assert {c["label"]: c["description"] for c in py["controllers"]} == {
        c["label"]: c["description"] for c in rt["controllers"]
    }
    rows = {(r["controller"], r["condition"]): r for r in rt["rows"]}
    for a, b in zip(py["rows"], rt["rows"], strict=True):
        assert (a["controller"], a["scenario"], a["steps"]) == (b["controller"], b["scenario"], b["steps"])
        for m in METRICS:
            if b[m] is None:
                assert a[m] is None or a[m] != a[m], m
            else:
                assert a[m] == pytest.approx(b[m], rel=1e-6, abs=1e-9), (b["controller"], b["condition"], m)
    # the residual acts: its rows differ from the PID it corrects
    for condition in ("nominal", "all"):
        assert rows[("residual", condition)]["rms_e"] != rows[("robust", condition)]["rms_e"]
        assert rows[("residual", condition)]["parameters"]["autopilot.rudder_kp"] == pytest.approx(4.61878267991125)


def test_a_fin_cannot_be_both_driven_and_corrected(exported, fmu_path):
    _, out = exported
    with pytest.raises(SpecError, match="delta_r is driven by the CrossTrack agent and corrected by the"):
        evaluate_suite([f"both={CT}+{out}"], suite="robust", split="validation", limit=1, fmu=fmu_path)
    from auv_fmu_gym import suite

    with pytest.raises(suite.SuiteError, match="delta_r is driven by the CrossTrack agent and corrected by the"):
        suite.fly_suite([f"both={CT}+{out}"], suite="robust", split="validation", limit=1, fmu=fmu_path)

"""Cross-check of two independent closed loops: the Rust policy runtime (fmi-import + its own MLP) against
FMPy + the numpy evaluation of the same exported policy. They must agree to rounding."""

import json
import math
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

from auv_fmu_gym.basics.agents import FIN_MAX, autopilots
from auv_fmu_gym.basics.registry import STEP
from auv_fmu_gym.envs import rewards
from auv_fmu_gym.export.policy import NumpyPolicy

ROOT = Path(__file__).resolve().parents[2]
RUNTIME = ROOT / "target" / "release" / "auv-policy-run"
RUNTIME_POLICY_SOURCE = ROOT / "crates" / "auv-policy" / "src" / "lib.rs"
# The PID-assisted agents and the end-to-end one: each return the runtime reports, checked on its own agent's flight
POLICIES = [*sorted((ROOT / "policies").glob("*_track.json")), ROOT / "policies" / "path_following.json"]


def python_closed_loop(fmu_path: str, policies: list[NumpyPolicy], max_steps: int = 3000) -> dict:
    md = read_model_description(fmu_path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    unzip = extract(fmu_path)
    try:
        fmu = FMU2Slave(
            guid=md.guid,
            unzipDirectory=unzip,
            modelIdentifier=md.coSimulation.modelIdentifier,
            instanceName="cross-check",
        )
        fmu.instantiate()
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        switches = autopilots({a for p in policies for a in p.action_variables})
        fmu.setBoolean([vr[name] for name in switches], list(switches.values()))
        fmu.exitInitializationMode()
        t, e2, h2, steps, complete = 0.0, 0.0, 0.0, 0, False
        # The runtime's metrics on the fins and its three returns (metrics.rs), here from the Python homes of the fin
        # limit and the rewards: the fin commands in units of FIN_MAX, the observations after the step.
        ct = [vr[f"obs_ct[{i}]"] for i in range(1, 17)]
        vt = [vr[f"obs_vt[{i}]"] for i in range(1, 17)]
        e2e = [vr[f"obs_e2e[{i}]"] for i in range(1, 12)]
        fin2, ct_return, vt_return, e2e_return = 0.0, 0.0, 0.0, 0.0
        while steps < max_steps:
            for p in policies:
                obs = np.array(fmu.getReal([vr[n] for n in p.observation_variables]))
                fmu.setReal([vr[n] for n in p.action_variables], list(p.inputs(obs)))
            fmu.doStep(t, STEP)
            t += STEP
            steps += 1
            e, h, delta_r, delta_s = fmu.getReal([vr["e"], vr["h"], vr["delta_r_cmd"], vr["delta_s_cmd"]])
            e2, h2 = e2 + e * e, h2 + h * h
            rudder, elevator = delta_r / FIN_MAX, delta_s / FIN_MAX
            fin2 += rudder * rudder + elevator * elevator
            ct_return += rewards.cross_track(fmu.getReal(ct), rudder)
            vt_return += rewards.vertical_track(fmu.getReal(vt), elevator)
            e2e_return += rewards.end_to_end(fmu.getReal(e2e))
            if fmu.getBoolean([vr["path_complete"]])[0]:
                complete = True
                break
        fmu.terminate()
        fmu.freeInstance()
    finally:
        shutil.rmtree(unzip, ignore_errors=True)
    return {
        "steps": steps,
        "complete": complete,
        "rms_e": math.sqrt(e2 / steps),
        "rms_h": math.sqrt(h2 / steps),
        "fin_rms": math.sqrt(fin2 / (2 * steps)),
        "ct_return": ct_return,
        "vt_return": vt_return,
        "e2e_return": e2e_return,
    }


@pytest.mark.parametrize("policy", POLICIES, ids=lambda p: p.stem)
def test_rust_runtime_matches_the_python_closed_loop(fmu_path, policy, tmp_path):
    assert RUNTIME.exists(), f"{RUNTIME} not built: run `make runtime`"
    out = tmp_path / "rows.json"
    fly = ["fly", "--fmu", fmu_path, "--controller", f"x={policy}", "--condition", "test-path-calm"]
    subprocess.run(
        [str(RUNTIME), *fly, "--json", str(out)],
        check=True,
        capture_output=True,
        cwd=ROOT,
    )
    document = json.loads(out.read_text())
    assert document["format"] == "auv-fmu-eval"
    rust = document["rows"][0]
    assert rust["scenario"] == "standard/test-path-calm/test/0" and rust["error"] is None
    py = python_closed_loop(fmu_path, [NumpyPolicy.load(policy)])
    assert rust["steps"] == py["steps"] and rust["completed"] == py["complete"]
    assert rust["rms_e"] == pytest.approx(py["rms_e"], rel=1e-9, abs=1e-12)
    assert rust["rms_h"] == pytest.approx(py["rms_h"], rel=1e-9, abs=1e-12)
    for figure in ("fin_rms", "ct_return", "vt_return", "e2e_return"):
        assert rust[figure] == pytest.approx(py[figure], rel=1e-9, abs=1e-12), figure


def test_runtime_cli_refuses_bad_input_with_one_line(fmu_path, tmp_path):
    assert RUNTIME.exists()
    bad = tmp_path / "bad.json"
    bad.write_text('{"format": "auv-fmu-policy", "version": 9}')
    for argv, expected in [
        (["fly", "--fmu", fmu_path, "--controller", f"x={bad}"], "bad.json"),
        (["fly", "--fmu", fmu_path, "--controller", "pid", "--condition", "storm"], "storm"),
        (["suite", "--fmu", fmu_path, "--controller", "pid", "--split", "train"], "train split"),
        (["fly", "--fmu", fmu_path, "--policy", str(bad)], "--policy"),
    ]:
        r = subprocess.run([str(RUNTIME), *argv], capture_output=True, text=True, cwd=ROOT)
        assert r.returncode == 2, (argv, r.stderr)
        assert r.stderr.count("\n") == 1 and r.stderr.startswith("auv-policy-run:"), r.stderr
        assert expected in r.stderr, r.stderr


@pytest.mark.parametrize("policy", sorted((ROOT / "policies").glob("*.json")), ids=lambda p: p.name)
def test_committed_policies_fit_the_current_fmu_and_runtime(fmu_path, policy):
    """`make demo` flies these files: one exported for another FMU, or in a format the runtime cannot read, must
    fail here rather than there."""
    import re

    document = json.loads(policy.read_text())
    if document.get("format") != "auv-fmu-policy":
        pytest.skip(f"{policy.name} is not a policy file")
    runtime_version = int(re.search(r"pub const VERSION: u32 = (\d+);", RUNTIME_POLICY_SOURCE.read_text())[1])
    assert document["version"] <= runtime_version, "a policy format the runtime does not read"
    assert document["fmu"]["guid"] == read_model_description(fmu_path).guid, "exported for another FMU"


def test_restamp_moves_a_policy_to_a_new_guid_only_with_its_variables_and_evidence(fmu_path, tmp_path):
    from auv_fmu_gym.cli import main
    from auv_fmu_gym.export.policy import restamp

    md = read_model_description(fmu_path)
    document = json.loads((ROOT / "policies" / "cross_track.json").read_text())
    old = dict(document, fmu=dict(document["fmu"], guid="{old}"))
    stamped = restamp(old, md, "rows compared")
    assert stamped["fmu"]["guid"] == md.guid and old["fmu"]["guid"] == "{old}"
    assert stamped["metadata"]["restamped"][-1] == {"from": "{old}", "to": md.guid, "evidence": "rows compared"}
    assert restamp(stamped, md, "again") is stamped  # already there: unchanged
    with pytest.raises(ValueError, match="evidence"):
        restamp(old, md, " ")
    renamed = dict(old, observation=dict(old["observation"], variables=["obs_ct[1]", "obs_gone[1]"]))
    with pytest.raises(ValueError, match="obs_gone"):
        restamp(renamed, md, "rows compared")
    with pytest.raises(ValueError, match="model"):
        restamp(dict(old, fmu=dict(old["fmu"], modelName="other")), md, "rows compared")
    # The command line checks every file before it writes any.
    good, bad = tmp_path / "good.json", tmp_path / "bad.json"
    good.write_text(json.dumps(old))
    bad.write_text(json.dumps(renamed))
    assert main(["--fmu", str(fmu_path), "restamp", str(good), str(bad), "--evidence", "x"]) == 2
    assert json.loads(good.read_text())["fmu"]["guid"] == "{old}"
    assert main(["--fmu", str(fmu_path), "restamp", str(good), "--evidence", "x"]) == 0
    assert json.loads(good.read_text())["fmu"]["guid"] == md.guid


def test_restamp_moves_the_potential_field_whose_values_are_not_fmu_parameters(fmu_path, tmp_path):
    """The field's values are the master's (field.*), not the FMU's: a restamp checks that the FMU still has the
    setpoint inputs and switches it flies through, as the gains' and the rule's check their parameters."""
    from auv_fmu_gym.cli import main
    from auv_fmu_gym.export.gains import restamp_gains

    md = read_model_description(fmu_path)
    document = json.loads((ROOT / "policies" / "colav_field.json").read_text())
    document["description"]["fmu_guid"] = "{old}"
    path = tmp_path / "field.json"
    path.write_text(json.dumps(document))
    assert main(["--fmu", str(fmu_path), "restamp", str(path), "--evidence", "rows compared"]) == 0
    moved = json.loads(path.read_text())
    assert moved["description"]["fmu_guid"] == md.guid and moved["parameters"] == document["parameters"]
    with pytest.raises(ValueError, match="lacks the parameters chi_d_gone"):
        restamp_gains(document, md, "rows compared", "parameters", ["chi_d_gone"])

"""The packaged FMU in FMPy: validation, the default experiment, and the test path on the autopilots."""

import zipfile

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu


def test_fmpy_validate_finds_no_problem(fmu_path):
    assert validate_fmu(fmu_path) == []


def test_archive_layout(fmu_path):
    md = read_model_description(fmu_path)
    names = set(zipfile.ZipFile(fmu_path).namelist())
    ident = md.coSimulation.modelIdentifier
    assert {"modelDescription.xml", f"binaries/linux64/{ident}.so", "documentation/index.html"} <= names
    html = zipfile.ZipFile(fmu_path).read("documentation/index.html").decode()
    for v in md.modelVariables:
        assert f"<code>{v.name}</code>" in html


def test_default_experiment_runs_the_test_path(fmu_path):
    r = simulate_fmu(fmu_path, output=["e", "h", "path_complete", "s"])
    md = read_model_description(fmu_path)
    assert r["time"][-1] == pytest.approx(float(md.defaultExperiment.stopTime))
    assert r["path_complete"][-1]


@pytest.mark.parametrize("current", [False, True])
def test_autopilots_fly_the_test_path_to_its_end(fmu_path, current):
    params = {"stop_at_path_end": True}
    if current:
        params["current.model"] = 3
    r = simulate_fmu(
        fmu_path,
        stop_time=300,
        step_size=0.1,
        output_interval=0.1,
        start_values=params,
        output=["e", "h", "path_complete", "segment"],
    )
    assert r["path_complete"][-1], "the early stop ends the run at the path's end"
    assert r["segment"][-1] == 4
    assert r["time"][-1] < 300
    rms_e, rms_h = np.sqrt(np.mean(r["e"] ** 2)), np.sqrt(np.mean(r["h"] ** 2))
    if current:
        assert rms_e < 1.5 and rms_h < 1.0, (rms_e, rms_h)
    else:
        assert rms_e < 0.5 and rms_h < 0.5, (rms_e, rms_h)
        assert 1000 <= len(r) - 1 <= 1150


def test_variable_step_sizes_give_the_same_trajectory(fmu_path):
    coarse = simulate_fmu(fmu_path, stop_time=20, step_size=0.2, output_interval=0.2, output=["x", "y", "z"])
    fine = simulate_fmu(fmu_path, stop_time=20, step_size=0.05, output_interval=0.2, output=["x", "y", "z"])
    for k in "xyz":
        assert np.allclose(coarse[k], fine[k], atol=1e-9), k


def test_bad_waypoints_fail_with_a_message(fmu_path):
    messages = []

    def logger(component_environment, instance_name, status, category, message):
        messages.append(message.decode())

    with pytest.raises(Exception, match="fmi2ExitInitializationMode"):
        simulate_fmu(fmu_path, start_values={"waypoints": "0,0,0; 1,1"}, logger=logger, stop_time=1)
    assert any("has 2 coordinates" in m for m in messages), messages

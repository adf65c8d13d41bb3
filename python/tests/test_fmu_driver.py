"""The FMPy driver: names from the model description, reset without a new instance, errors with context, and the
FMU's Euler step against the golden trajectory of the authors' model."""

import ctypes
import json
import math
from pathlib import Path

import numpy as np
import pytest

from auv_fmu_gym.fmu import FmuError, FmuInstance, parse_choices
from auv_fmu_gym.fmu.reference_model import LauvEuler

# The golden files of ../shared/spec/golden, copied into the repository so that a clone is self-contained.
GOLDEN = Path(__file__).resolve().parents[2] / "tests" / "golden"


def test_observation_names_in_index_order(model):
    assert model.names("obs_e2e") == [f"obs_e2e[{i}]" for i in range(1, 12)]
    assert model.names("obs_ct") == [f"obs_ct[{i}]" for i in range(1, 17)]


def test_choices_are_integers_whose_description_lists_the_items(model):
    # One grammar, read here and by the Rust reader (tests/model_description.rs checks the same items).
    assert model.choices("integrator") == {"rk4": 1, "euler": 2}
    assert model.choices("current.model") == {"input_only": 1, "gauss_markov": 2, "constant": 3}
    for name in ("integrator", "current.model"):
        var = model.variable(name)
        assert var.type == "Integer" and int(var.min) == 1 and int(var.max) == len(model.choices(name))
    assert model.choice_value("current.model", "gauss_markov") == 2 and model.choice_value("integrator", 2) == 2
    with pytest.raises(ValueError, match="items: rk4, euler"):
        model.choice_value("integrator", "heun")
    with pytest.raises(ValueError, match="not a choice"):
        model.choice_value("path_seed", "one")
    assert parse_choices("no list") is None
    for bad in ("Items: 1=rk4;", "Items: 1=rk4; 1=euler", "Items: x=rk4", "Items: 1=RK4", "Items: 1 rk4"):
        with pytest.raises(ValueError):
            parse_choices(bad)
    # Item names and numbers set the same thing.
    inst = FmuInstance(model, [], ["x"])
    for item in ("euler", 2):
        inst.reset({"integrator": item, "current.model": "gauss_markov"})
        assert inst.get(["integrator", "current.model"]) == [2, 2]
    inst.close()


def test_reset_reuses_the_instance_and_recovers_from_a_bad_path(model):
    inst = FmuInstance(model, ["n"], ["x", "e"], ["path_complete"])
    inst.reset({"waypoints": "", "path_seed": 1})
    handle = inst._c
    first = inst.get(["path"])[0]
    with pytest.raises(FmuError, match="fmi2ExitInitializationMode"):
        inst.reset({"waypoints": "0,0,0; 0,0,0"})
    inst.reset({"waypoints": "", "path_seed": 1})
    assert inst._c == handle
    assert inst.get(["path"])[0] == first
    inst.close()


# The authors' stepping in open loop: Euler at 0.1 s, the autopilots off, from 1 m/s along x (what the numpy
# reference model steps).
OPEN_LOOP_EULER = {
    "integrator": "euler",
    "internal_step": 0.1,
    "autopilot.surge": False,
    "autopilot.rudder": False,
    "autopilot.elevator": False,
    "start.u_r": 1.0,
    "start.align_to_path": False,
}


def test_fmu_euler_matches_the_golden_fin_lag_trajectory(model):
    golden = json.loads((GOLDEN / "fin_lag_trajectory.json").read_text())
    state = ["x", "y", "z", "phi", "theta", "psi", "u_r", "v_r", "w_r", "p", "q", "r"]
    inst = FmuInstance(model, ["n", "delta_r", "delta_s"], state, [])
    inst.reset(OPEN_LOOP_EULER)
    reference = LauvEuler()
    reference.state[6] = 1.0
    for step in golden["steps"]:
        n, rudder, elevator = step["command"]
        inst.inputs[:] = (n, rudder * math.pi / 6, elevator * math.pi / 6)
        inst.step(0.1)
        np.testing.assert_allclose(inst.outputs, step["state"], rtol=0, atol=1e-9)
        np.testing.assert_allclose(reference.step(n, rudder, elevator), step["state"], rtol=0, atol=1e-12)
    inst.close()


def test_reference_model_reproduces_golden_dynamics():
    from auv_fmu_gym.fmu import reference_model as rm

    golden = json.loads((GOLDEN / "dynamics.json").read_text())
    np.testing.assert_allclose(np.linalg.inv(rm.mass_matrix()), golden["M_inv"], atol=1e-12)
    for case in golden["cases"]:
        f = rm.state_dot(np.array(case["state"]), np.array(case["tau_in"]), np.array(case["nu_c"]))
        np.testing.assert_allclose(f, case["state_dot"], rtol=0, atol=1e-12)


def test_observations_follow_model_md_section_8(fmu_path):
    """The FMU's observation vectors, recomputed from its raw outputs along a PID run in the test current."""
    from auv_fmu_gym.evaluation.controllers import Controller
    from auv_fmu_gym.evaluation.flight import fly

    tr = fly(Controller("PID"), "current", fmu_path, max_steps=400)

    def ssa(a):
        return (a + np.pi) % (2 * np.pi) - np.pi

    u_err = tr.u_d - tr["u_r"]
    chi_err = ssa(tr["chi_d"] - tr["chi"])
    ups_err = ssa(tr["upsilon_d"] - tr["upsilon"])
    e2e = [
        tr["phi"] / np.pi,
        tr["theta"] / np.pi,
        tr["psi"] / np.pi,
        tr["p"] / 1.2,
        tr["q"] / 0.4,
        tr["r"] / 0.4,
        u_err / 2,
        chi_err / np.pi,
        ups_err / np.pi,
        tr["e"] / 25,
        tr["h"] / 25,
    ]
    ct = [tr["u_r"] / 2, tr["v_r"] / 0.3, tr["w_r"] / 0.3, *e2e[:6], *e2e[6:], tr["n_cmd"]]
    for i, expected in enumerate(e2e, start=1):
        np.testing.assert_allclose(tr[f"obs_e2e[{i}]"][1:], np.clip(expected, -1, 1)[1:], atol=1e-12, err_msg=str(i))
    for i, expected in enumerate(ct, start=1):
        np.testing.assert_allclose(tr[f"obs_ct[{i}]"][1:], np.clip(expected, -1, 1)[1:], atol=1e-12, err_msg=str(i))
        np.testing.assert_allclose(tr[f"obs_vt[{i}]"][1:], tr[f"obs_ct[{i}]"][1:], atol=0)
    np.testing.assert_allclose(tr["obs_ct[16]"], tr["elevator"] / (math.pi / 6), atol=1e-12)
    np.testing.assert_allclose(tr["obs_vt[16]"], tr["rudder"] / (math.pi / 6), atol=1e-12)


def test_lean_step_path_is_bitwise_fmpys_path(model):
    """FmuInstance.step (own function objects without argtypes, prebuilt ctypes arguments) against the same calls
    through FMPy's function objects (argtypes set, Python arguments), as the driver made them before: identical
    trajectories bit for bit, with random inputs, varying step sizes and the autopilots on and off."""
    outputs = model.names("obs_e2e") + model.names("obs_ct") + ["x", "y", "z", "e", "h", "s", "rudder", "elevator"]
    inputs = ["n", "delta_r", "delta_s"]
    rng = np.random.default_rng(11)
    for parameters in (
        {"autopilot.surge": False, "autopilot.rudder": False, "autopilot.elevator": False, "current.model": "constant"},
        {"waypoints": "", "path_seed": 77, "current.model": "gauss_markov", "current.randomize": True},
    ):
        lean = FmuInstance(model, inputs, outputs, ["path_complete"], int_outputs=["segment"])
        other = FmuInstance(model, inputs, outputs, ["path_complete"], int_outputs=["segment"])
        lean.reset(parameters)
        other.reset(parameters)
        f, c = other._slave._functions, other._c  # FMPy's own objects: their argtypes are untouched
        assert f["fmi2DoStep"].argtypes is not None and f["fmi2GetReal"].argtypes is not None
        n_in, n_out = len(inputs), len(outputs)
        values, flags, ints = (ctypes.c_double * n_in)(), (ctypes.c_int * 1)(), (ctypes.c_int * 1)()
        reals = (ctypes.c_double * n_out)()
        vr_in = (ctypes.c_uint * n_in)(*(model.vr(v) for v in inputs))
        vr_out = (ctypes.c_uint * n_out)(*(model.vr(v) for v in outputs))
        vr_done, vr_segment = (ctypes.c_uint * 1)(model.vr("path_complete")), (ctypes.c_uint * 1)(model.vr("segment"))
        t = 0.0
        for k in range(3000):
            u = (rng.uniform(0, 1), rng.uniform(-0.6, 0.6), rng.uniform(-0.6, 0.6))
            h = 0.1 if k % 5 else 0.05
            lean.inputs[:] = u
            lean.step(h)
            values[:] = u
            assert f["fmi2SetReal"](c, vr_in, n_in, values) == 0
            # With the autopilots on the inputs are ignored: the first step warns (once), as the lean path's did.
            assert f["fmi2DoStep"](c, t, h, 1) == (1 if k == 0 and "autopilot.surge" not in parameters else 0)
            t += h
            assert f["fmi2GetReal"](c, vr_out, n_out, reals) == 0
            assert f["fmi2GetBoolean"](c, vr_done, 1, flags) == 0
            assert f["fmi2GetInteger"](c, vr_segment, 1, ints) == 0
            assert lean.outputs.tobytes() == bytes(reals), k
            assert (lean.bool_outputs[0], lean.int_outputs[0]) == (flags[0], ints[0])
        assert lean.time == t
        lean.close()
        other.close()


def test_failed_steps_report_the_fmu_log(model):
    inst = FmuInstance(model, ["n"], ["x"], ["path_complete"])
    inst.reset({"autopilot.surge": False})
    inst.inputs[0] = math.inf  # the FMU refuses non-finite inputs
    with pytest.raises(FmuError, match=r"fmi2SetReal\(inputs\) returned fmi2Error: .*n = inf refused"):
        inst.step(0.1)
    inst.reset({"autopilot.surge": False})
    inst.inputs[0] = 0.5
    with pytest.raises(FmuError, match=r"fmi2DoStep\(t=0.0, h=-0.1\) returned fmi2Error"):
        inst.step(-0.1)
    inst.close()

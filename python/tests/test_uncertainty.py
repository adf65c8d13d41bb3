"""The FMU's uncertain parts through FMPy (docs/INTERFACE.md, "Uncertainty"): the vehicle's parameters against the
numpy reference model on a perturbed vehicle, the derived terms, the warnings for settings another overrides,
residuals, the measurement on the controller side, and the Monte Carlo example."""

import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from test_fmu_driver import OPEN_LOOP_EULER

from auv_fmu_gym.fmu import FmuError, FmuInstance
from auv_fmu_gym.fmu.reference_model import PAPER, LauvEuler, Vehicle

ROOT = Path(__file__).resolve().parents[2]
STATE = ["x", "y", "z", "phi", "theta", "psi", "u_r", "v_r", "w_r", "p", "q", "r"]
# Every mass and hydrodynamic coefficient moved, by up to 30%, signs kept (the robust suite's mismatch-30 kind).
PERTURBED = {name: value * (1 + 0.3 * math.sin(3.7 * k + 1)) for k, (name, value) in enumerate(PAPER.items())}


def test_the_reference_models_paper_values_are_the_fmus_starts(model):
    starts = {
        v.name.removeprefix("vehicle."): float(v.start)
        for v in model.description.modelVariables
        if v.name.startswith("vehicle.") and v.causality == "parameter"
    }
    assert starts == PAPER


def test_a_perturbed_vehicle_agrees_step_for_step_with_the_numpy_reference_model(model):
    """Euler at the authors' step, the autopilots off, the same commands: two independent implementations of the
    same perturbed physics (Rust through FMI, numpy as the authors write it)."""
    inst = FmuInstance(model, ["n", "delta_r", "delta_s"], STATE, [])
    inst.reset({**OPEN_LOOP_EULER, **{f"vehicle.{k}": v for k, v in PERTURBED.items()}})
    reference = LauvEuler(vehicle=Vehicle(**PERTURBED))
    nominal = LauvEuler()
    reference.state[6] = nominal.state[6] = 1.0
    rng = np.random.default_rng(4)
    apart = 0.0
    for _ in range(300):
        n, rudder, elevator = rng.uniform(0.3, 1.0), rng.uniform(-1, 1), rng.uniform(-1, 1)
        inst.inputs[:] = (n, rudder * math.pi / 6, elevator * math.pi / 6)
        inst.step(0.1)
        expected = reference.step(n, rudder, elevator)
        np.testing.assert_allclose(inst.outputs, expected, rtol=0, atol=1e-9)
        apart = max(apart, float(np.abs(nominal.step(n, rudder, elevator) - expected).max()))
    # And the perturbation matters: the nominal vehicle ends up elsewhere.
    assert apart > 1.0
    inst.close()


def test_the_derived_terms_are_the_reference_models(model):
    inst = FmuInstance(model, [], [], [])
    inst.reset({f"vehicle.{k}": v for k, v in PERTURBED.items()})
    v = Vehicle(**PERTURBED)
    names = ["vehicle.weight", "vehicle.buoyancy", *model.names("vehicle.inertia"), *model.names("vehicle.added_mass")]
    got = inst.get(names)
    expected = [v.W, v.B_buoy, v.I_x, v.I_y, v.I_z, v.X_udot, v.Y_vdot, v.Z_wdot, v.K_pdot, v.M_qdot, v.N_rdot]
    np.testing.assert_allclose(got, expected, rtol=1e-14, atol=0)
    lift = inst.get([*model.names("vehicle.fin_control")])
    np.testing.assert_allclose(lift, [v.Y_uudr, v.N_uudr, v.Z_uuds, v.M_uuds], rtol=1e-14)
    inst.close()


def test_a_vehicle_against_the_rules_is_refused_at_initialization_with_the_rule(model):
    inst = FmuInstance(model, [], [], [])
    with pytest.raises(FmuError, match=r"vehicle.diameter \(1.2\) must be below vehicle.length \(1.08\)"):
        inst.reset({"vehicle.diameter": 1.2})
    with pytest.raises(FmuError, match=r"vehicle\.m must be positive and finite, got 0"):
        inst.reset({"vehicle.m": 0.0})
    with pytest.raises(FmuError, match=r"vehicle\.y_v"):
        inst.reset({"vehicle.y_v": 4.0})  # dissipative terms are <= 0: refused when set
    inst.reset({"vehicle.m": 20.0})  # and the instance recovers
    inst.close()


def test_a_randomized_start_heading_that_align_to_path_overrides_is_warned(model):
    """What a new user randomizing start.psi from an RL tool met: no effect and no message. Now a warning naming
    both settings, once, at fmi2ExitInitializationMode, and none when the override is off."""
    inst = FmuInstance(model, [], ["psi"], [])
    inst.reset({"start.psi": 1.0})
    warned = [m for m in inst.messages if "start.psi = 1 has no effect" in m]
    assert len(warned) == 1 and "start.align_to_path" in warned[0] and warned[0].startswith("[Warning]"), inst.messages
    assert inst.outputs[0] != 1.0  # the first segment's azimuth
    inst.reset({"start.psi": 1.0, "start.align_to_path": False})
    assert not [m for m in inst.messages if "has no effect" in m], inst.messages
    assert inst.outputs[0] == 1.0
    inst.close()


def test_a_residual_moves_the_autopilots_fin_and_is_reported_apart(model):
    outputs = ["delta_r_autopilot", "delta_r_cmd", "delta_s_autopilot", "delta_s_cmd"]
    inst = FmuInstance(model, ["delta_r_residual", "delta_s_residual"], outputs, [])
    inst.reset({})
    inst.inputs[:] = (0.05, -0.02)
    inst.step(0.1)
    ap_r, cmd_r, ap_s, cmd_s = inst.outputs
    assert cmd_r == pytest.approx(np.clip(ap_r + 0.05, -math.pi / 6, math.pi / 6), abs=1e-15)
    assert cmd_s == pytest.approx(np.clip(ap_s - 0.02, -math.pi / 6, math.pi / 6), abs=1e-15)
    inst.close()


def test_the_measurement_carries_the_noise_and_the_scoring_outputs_the_truth(model):
    """Position noise of 0.5 m: measured.x - x has that standard deviation over many ticks, constant within a tick
    (drawn per 0.1 s, whatever the master's step); e and h stay the truth's (they do not jump with the noise)."""
    inst = FmuInstance(model, [], ["x", "measured.x", "y", "measured.y", "e"], [])
    inst.reset({"sensor.noise.position": 0.5, "sensor.seed": 3})
    errors, e_steps = [], []
    last_e = None
    for k in range(4000):
        inst.step(0.05)
        x, mx, y, my, e = inst.outputs
        if k % 2 == 1:
            errors.append((mx - x, my - y))
        if last_e is not None:
            e_steps.append(abs(e - last_e))
        last_e = e
    errors = np.array(errors)
    assert np.std(errors[:, 0]) == pytest.approx(0.5, rel=0.05)
    assert abs(np.mean(errors[:, 0])) < 0.05
    assert abs(np.corrcoef(errors[:, 0], errors[:, 1])[0, 1]) < 0.06
    assert max(e_steps) < 0.1, "the cross-track error moves with the vehicle, not with the noise"
    inst.close()


def test_the_monte_carlo_example_runs(fmu_path):
    done = subprocess.run(
        [sys.executable, str(ROOT / "examples" / "monte_carlo.py"), fmu_path, "--runs", "6", "--seed", "1"],
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert done.returncode == 0, done.stderr
    lines = done.stdout.strip().splitlines()
    assert lines[0].startswith("run") and len(lines) >= 8, done.stdout
    assert "RMS e" in done.stdout

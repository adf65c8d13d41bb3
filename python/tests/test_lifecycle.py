"""Life cycle of FmuInstance and the environments: calls after close, steps before reset, recovery from refusals.

A call after fmi2FreeInstance used to reach freed memory (a segfault that kills the interpreter), so those checks
run in a subprocess: a regression fails the test instead of killing pytest.
"""

import math
import subprocess
import sys
import textwrap

import numpy as np
import pytest
from gymnasium.error import ResetNeeded

from auv_fmu_gym.envs import ENVS, CrossTrackEnv, PathColavEnv, PathFollowingEnv
from auv_fmu_gym.fmu import FmuError, FmuInstance

INPUTS, OUTPUTS = ["n", "delta_r", "delta_s"], ["x", "e", "h"]
OFF = {"autopilot.surge": False, "autopilot.rudder": False, "autopilot.elevator": False}


def _run_python(fmu_path, code: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-c", textwrap.dedent(code)],
        capture_output=True,
        text=True,
        timeout=120,
        env={"AUV_FMU": fmu_path, "PATH": "/usr/bin:/bin"},
    )


def test_calls_after_close_raise_instead_of_crashing(fmu_path):
    """Every call after close, on the instance and on the environment, raises RuntimeError: the process
    survives (a negative return code would be the signal that killed it) and prints each refusal."""
    result = _run_python(
        fmu_path,
        """
        import numpy as np
        from auv_fmu_gym.envs import CrossTrackEnv
        from auv_fmu_gym.fmu import FmuInstance, load_model

        def refused(what, call):
            try:
                call()
            except RuntimeError as err:
                print(what, "refused:", err)
            else:
                print(what, "NOT REFUSED")

        model = load_model()
        inst = FmuInstance(model, ["n"], ["x"], ["path_complete"], int_outputs=["segment"])
        inst.reset()
        inst.step(0.1)
        inst.close()
        inst.close()
        for what, call in [
            ("instance step", lambda: inst.step(0.1)),
            ("instance reset", lambda: inst.reset()),
            ("instance get", lambda: inst.get(["x"])),
            ("instance set", lambda: inst.set({"n": 0.5})),
            ("instance read", lambda: inst.read()),
        ]:
            refused(what, call)

        env = CrossTrackEnv(n_waypoints=3, render_mode="rgb_array")
        env.reset(seed=0)
        env.step(np.zeros(1, np.float32))
        env.close()
        env.close()
        for what, call in [
            ("env reset", lambda: env.reset()),
            ("env step", lambda: env.step(np.zeros(1, np.float32))),
            ("env render", lambda: env.render()),
            ("env path", lambda: env.path),
        ]:
            refused(what, call)
        print("alive")
        """,
    )
    assert result.returncode == 0, (result.returncode, result.stdout, result.stderr)
    lines = result.stdout.splitlines()
    assert lines[-1] == "alive"
    assert "NOT REFUSED" not in result.stdout
    assert len([line for line in lines if " refused: " in line]) == 9
    assert "instance step refused: FMU instance 'auv_fmu' is closed: cannot step" in lines
    assert "env reset refused: CrossTrackEnv is closed: cannot call reset()" in lines


def test_step_before_reset_is_refused_without_touching_the_fmu(model):
    inst = FmuInstance(model, INPUTS, OUTPUTS, ["path_complete"])
    with pytest.raises(RuntimeError, match=r"before reset\(\)"):
        inst.step(0.1)
    assert inst._log == []  # the FMU was not called: it logged nothing, it is not in its error state
    assert inst._fresh
    inst.reset(OFF)
    inst.inputs[:] = (0.5, 0.0, 0.0)
    inst.step(0.1)
    other = FmuInstance(model, INPUTS, OUTPUTS, ["path_complete"])
    other.reset(OFF)
    other.inputs[:] = (0.5, 0.0, 0.0)
    other.step(0.1)
    np.testing.assert_array_equal(inst.outputs, other.outputs)
    inst.close()
    other.close()


def test_a_refused_call_is_recovered_by_the_next_reset(model):
    inst = FmuInstance(model, INPUTS, OUTPUTS, ["path_complete"])
    inst.reset(OFF)
    inst.step(0.1)
    with pytest.raises(FmuError, match=r"fmi2SetInteger\(path_seed\)"):
        inst.set({"path_seed": 3})  # a fixed parameter after initialization: the FMU enters its error state
    with pytest.raises(FmuError, match=r"refused an earlier call \(fmi2SetInteger\(path_seed\)"):
        inst.step(0.1)  # refused here, without calling the FMU, naming the refusal that caused it
    inst.reset(OFF)  # fmi2Reset first
    inst.step(0.1)
    with pytest.raises(FmuError, match="fmi2DoStep"):
        inst.step(math.nan)
    inst.reset(OFF)
    inst.step(0.1)
    assert inst.time == pytest.approx(0.1)
    inst.close()


def test_an_instance_that_errs_before_its_first_reset_recovers(model):
    inst = FmuInstance(model, INPUTS, OUTPUTS, ["path_complete"])
    with pytest.raises(FmuError, match="fmi2GetReal"):
        inst.get(["x"])  # not allowed before initialization: the fresh instance is in its error state now
    inst.reset(OFF)  # would fail without the fmi2Reset
    inst.step(0.1)
    inst.close()


@pytest.mark.parametrize(
    ("cls", "path"),
    # the colav environments fly the colav paths their level draws (None: no path argument)
    [(cls, p) for cls in ENVS.values() for p in ("random", "test") if not issubclass(cls, PathColavEnv)]
    + [(cls, None) for cls in ENVS.values() if issubclass(cls, PathColavEnv)],
)
def test_env_step_before_reset_raises_reset_needed(fmu_path, cls, path):
    """Also for the test path, whose construction already initializes the FMU once (to read the path)."""
    path_kwargs = {} if path is None else {"path": path}
    env = cls(fmu=fmu_path, n_waypoints=3, **path_kwargs)
    action = env.action_space.sample()
    with pytest.raises(ResetNeeded, match=r"before calling env.reset\(\)"):
        env.step(action)
    obs, _ = env.reset(seed=4)
    fresh = cls(fmu=fmu_path, n_waypoints=3, **path_kwargs)
    obs_fresh, _ = fresh.reset(seed=4)
    np.testing.assert_array_equal(obs, obs_fresh)
    np.testing.assert_array_equal(env.step(action)[0], fresh.step(action)[0])
    env.close()
    fresh.close()


def test_env_recovers_from_a_refused_reset_and_a_refused_step(fmu_path):
    env = CrossTrackEnv(fmu=fmu_path, n_waypoints=3)
    reference = CrossTrackEnv(fmu=fmu_path, n_waypoints=3)
    with pytest.raises(FmuError, match="fmi2ExitInitializationMode"):
        env.reset(seed=1, options={"parameters": {"waypoints": "0,0,0; 0,0,0"}})
    with pytest.raises(ResetNeeded):
        env.step(np.zeros(1, np.float32))  # the failed reset left no episode to step
    env.reset(seed=1)
    env.step(np.zeros(1, np.float32))
    with pytest.raises(FmuError):
        env.fmu.set({"path_seed": 3})  # puts the FMU in its error state
    with pytest.raises(FmuError, match="refused an earlier call"):
        env.step(np.zeros(1, np.float32))
    obs, _ = env.reset(seed=2)
    obs_ref, _ = reference.reset(seed=2)
    np.testing.assert_array_equal(obs, obs_ref)
    for _ in range(20):
        np.testing.assert_array_equal(env.step(np.ones(1, np.float32))[0], reference.step(np.ones(1, np.float32))[0])
    env.close()
    reference.close()


def test_close_is_idempotent_and_survives_a_failed_construction(fmu_path):
    env = PathFollowingEnv(fmu=fmu_path)
    env.close()
    env.close()
    with pytest.raises(FmuError):
        PathFollowingEnv(fmu=fmu_path, path="0,0,0; 0,0,0")  # the FMU refuses the path during construction

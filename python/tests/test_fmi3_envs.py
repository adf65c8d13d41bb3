"""The Gymnasium environments on the FMI 3.0 FMU (target/fmu3/auv_fmu.fmu, `make fmu3`) against the FMI 2.0 one.

The driver reads a 3.0 model description into the 2.0 view (`fmu.driver.view3`: the arrays as numbered scalars,
at the 2.0 value references) and drives the instance through the fmi3 functions (`Fmu3Instance`); the native
vector environment loads either version through crates/fmi-import. The same seeds and actions give bitwise the
same observations, rewards, ends and infos on both FMUs, episode ends and resets included."""

from __future__ import annotations

import os
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest
from test_native import same

from auv_fmu_gym.envs import ENVS
from auv_fmu_gym.fmu import DEFAULT_FMU3, FMU3_ENV, Fmu3Instance, FmuError, FmuInstance, find_fmu, load_model


@pytest.fixture(scope="module")
def fmu3(fmu_path) -> str:
    path = Path(os.environ.get(FMU3_ENV) or Path(fmu_path).parent.parent / "fmu3" / "auv_fmu.fmu")
    assert path.exists(), f"{path} does not exist: run `make fmu3` first (or set {FMU3_ENV})"
    return str(path)


def test_the_3_0_view_equals_the_2_0_description(fmu_path, fmu3, monkeypatch):
    two, three = load_model(fmu_path), load_model(fmu3)
    assert not two.fmi3 and three.fmi3
    assert list(three.variables) == list(two.variables)
    for name, v in two.variables.items():
        w = three.variables[name]
        assert (w.valueReference, w.type, w.causality, w.variability, str(w.start), w.unit) == (
            v.valueReference,
            v.type,
            v.causality,
            v.variability,
            str(v.start),
            v.unit,
        ), name
    assert three.names("sonar.closeness") == two.names("sonar.closeness") and len(three.names("sonar.closeness")) == 225
    # element k of an array lies in the array's 3.0 variable, at index k - 1
    first = three.slots[three.vr("obs_ct[1]")]
    assert three.slots[three.vr("obs_ct[16]")] == type(first)(first.vr, 15, 16)
    # find_fmu(version=3): $AUV_FMU3, else target/fmu3/auv_fmu.fmu; the default stays the 2.0 FMU
    monkeypatch.setenv(FMU3_ENV, fmu3)
    assert find_fmu(version=3) == Path(fmu3).resolve()
    monkeypatch.delenv(FMU3_ENV)
    monkeypatch.delenv("AUV_FMU", raising=False)
    monkeypatch.chdir(Path(__file__).parent)
    assert find_fmu(version=3).as_posix().endswith(DEFAULT_FMU3)
    assert find_fmu().as_posix().endswith("target/fmu/auv_fmu.fmu")
    with pytest.raises(ValueError, match="FMI version"):
        find_fmu(version=1)


def run(env_id: str, fmu: str, steps: int, seed: int, **kwargs) -> list:
    env = gym.make(env_id, fmu=fmu, **kwargs)
    assert isinstance(env.unwrapped.fmu, Fmu3Instance) == load_model(fmu).fmi3
    env.action_space.seed(seed)
    rng = np.random.default_rng(seed)
    record = [env.reset(seed=seed)]
    ends = 0
    for _ in range(steps):
        action = rng.uniform(-1.0, 1.0, env.action_space.shape).astype(env.action_space.dtype)
        obs, reward, terminated, truncated, info = env.step(action)
        record.append((obs, reward, terminated, truncated, info))
        if terminated or truncated:
            ends += 1
            record.append(env.reset())
    env.close()
    return record, ends


@pytest.mark.parametrize(
    ("env_id", "kwargs"),
    [
        ("auv_fmu/CrossTrack-v0", {"current": "training", "max_steps": 250}),
        ("auv_fmu/CrossTrack-v0", {"randomize": {"suite": "robust", "conditions": ["sensor-noise", "all"]}}),
        ("auv_fmu/PathFollowing-v0", {"current": "training", "max_steps": 300, "min_reward": -3.0}),
    ],
)
def test_an_environment_on_the_3_0_fmu_equals_it_on_the_2_0_fmu(fmu_path, fmu3, env_id, kwargs):
    """A few hundred steps with the same seed and actions: observations, rewards, ends and infos bitwise equal
    (the observations' bytes; the rewards' and infos' floats by their bits), resets after the ends included."""
    want, ends = run(env_id, fmu_path, 600, 7, **kwargs)
    got, ends3 = run(env_id, fmu3, 600, 7, **kwargs)
    assert ends3 == ends
    assert len(got) == len(want)
    for t, (g, w) in enumerate(zip(got, want, strict=True)):
        assert g[0].tobytes() == w[0].tobytes(), f"{env_id} step {t}"
        assert same(list(g), list(w)), f"{env_id} step {t}"
    if "max_steps" in kwargs and env_id.endswith("CrossTrack-v0"):
        assert ends >= 2  # the step cap ends episodes: resets are compared too


def test_the_native_vector_environment_on_the_3_0_fmu_equals_it_on_the_2_0_fmu(fmu_path, fmu3):
    """crates/native-env loads the 3.0 FMU through crates/fmi-import at the view's value references."""
    record = {}
    for fmu in (fmu_path, fmu3):
        kwargs = {"fmu": fmu, "n_waypoints": 3, "max_steps": 200, "current": "training"}
        vec = gym.make_vec("auv_fmu/CrossTrack-v0", 3, vectorization_mode="vector_entry_point", **kwargs)
        rng = np.random.default_rng(2)
        steps = [vec.reset(seed=3)]
        for _ in range(500):
            steps.append(vec.step(rng.uniform(-1.0, 1.0, (3, 1)).astype(np.float32)))
        vec.close()
        record[fmu] = steps
    ends = sum(int(np.sum(s[2] | s[3])) for s in record[fmu_path][1:])
    assert ends > 3
    for t, (g, w) in enumerate(zip(record[fmu3], record[fmu_path], strict=True)):
        assert same(list(g), list(w)), f"step {t}"
    # and Gymnasium's SyncVectorEnv of the FMPy environments on the 3.0 FMU: the same rows
    sync = gym.vector.SyncVectorEnv(
        [lambda: ENVS["CrossTrack"](fmu=fmu3, n_waypoints=3, max_steps=200, current="training") for _ in range(3)],
        autoreset_mode=gym.vector.AutoresetMode.SAME_STEP,  # the native vector environment's default
    )
    rng = np.random.default_rng(2)
    assert same(list(sync.reset(seed=3)), list(record[fmu_path][0]))
    for t in range(1, 501):
        assert same(list(sync.step(rng.uniform(-1.0, 1.0, (3, 1)).astype(np.float32))), list(record[fmu_path][t]))
    sync.close()


def test_the_3_0_instance_refuses_and_recovers_as_the_2_0_one(fmu3):
    """Reads by name, a refused set (fmi3 in the message), the reset that recovers, a closed instance."""
    model = load_model(fmu3)
    fmu = FmuInstance(model, ["delta_r"], ["e", "obs_ct[3]"], ["path_complete"], int_outputs=["segment"])
    assert isinstance(fmu, Fmu3Instance)
    with pytest.raises(RuntimeError, match="before reset"):
        fmu.step(0.1)
    fmu.reset({"path_seed": 5})
    assert fmu.get(["obs_ct[3]"])[0] == fmu.outputs[1]
    fmu.step(0.1)
    name = next(
        n for n, v in model.variables.items() if (v.causality, v.variability, v.type) == ("parameter", "fixed", "Real")
    )
    with pytest.raises(FmuError, match="fmi3SetFloat64"):
        fmu.set({name: 1.0})  # a parameter after initialization
    with pytest.raises(FmuError, match="refused an earlier call"):
        fmu.step(0.1)
    fmu.reset()
    fmu.step(0.1)
    fmu.close()
    fmu.close()
    with pytest.raises(RuntimeError, match="closed"):
        fmu.step(0.1)

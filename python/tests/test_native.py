"""The native vector environment (crates/native-env, `make native`) against the FMPy environments: the same seeds
and actions give bitwise the same observations, rewards, dones and infos, episode ends and resets included.

The FMPy side is the reference: `LeanVecEnv` over the environments for SB3's VecEnv, Gymnasium's own
`SyncVectorEnv` (autoreset in the same step and in the next) for the Gymnasium adapter."""

from __future__ import annotations

import math

import numpy as np
import pytest

from auv_fmu_gym.envs import ENVS, rewards
from auv_fmu_gym.envs.native import NativeEnvs, NativeVectorEnv
from auv_fmu_gym.fmu import FmuError
from auv_fmu_gym.fmu.native import native_module

native_module()  # the extension, built by `make native` (part of make venv): a clear error, not a skip

ROBUST = {"suite": "robust", "conditions": ["mismatch-30", "sensor-noise", "actuators", "all"]}
# Per agent, two configurations of 5 environments x 6,000 steps: 60,000 steps per agent, short episodes (3
# waypoints, low step caps and reward floors) so that at least two kinds of end and 65 to 390 resets per agent occur
# (measured; 100,000 steps proved nothing more, 30,000 left two agents under the 50 ends asserted below). Between
# them they cover currents, the uncertain vehicles, sensors and actuators, partners, tuned gains and two threads.
N_ENVS, STEPS = 5, 6_000
CASES = {
    "PathFollowing": [
        {"reward": "paper", "current": "training", "max_steps": 300, "min_reward": -3.0},
        {"reward": "metres", "randomize": ROBUST, "max_steps": 400, "min_reward": -40.0, "threads": 2},
    ],
    "CrossTrack": [
        {"reward": "paper", "current": "test", "max_steps": 600, "min_reward": -8.0},
        {"reward": "metres-smooth", "partner": "policies/vertical_track.json", "randomize": ROBUST, "max_steps": 500},
    ],
    "VerticalTrack": [
        {"reward": "metres-gaussian-wide", "current": "training", "max_steps": 500, "min_reward": -10.0},
        {
            "reward": "metres-gauss-smooth",
            "partner": "policies/cross_track.json",
            "max_steps": 300,
            "min_reward": -1e9,
            "threads": 2,
        },
    ],
    "ResidualRudder": [
        {"reward": "metres", "gains": "policies/pid_robust.json", "current": "training", "max_steps": 900},
        {"reward": "metres-smooth", "randomize": ROBUST, "max_steps": 700, "min_reward": -12.0},
    ],
    "ResidualElevator": [
        {"reward": "metres-gaussian", "gains": "policies/pid_tuned.json", "max_steps": 900},
        {"reward": "paper", "randomize": ROBUST, "current": "training", "max_steps": 800, "threads": 2},
    ],
    # colav paths of 5 waypoints (200 m: 8 spheres need the room) and 3 among drawn spheres; collisions end the
    # second configuration's episodes
    "PathColav": [
        {"level": "advanced", "n_waypoints": 5, "max_steps": 400, "min_reward": -1e9},
        {"level": ["beginner", "intermediate", "expert"], "n_waypoints": 7, "collision_ends": True, "threads": 2},
    ],
    # the colav agent that sees its track errors, on the reward with the distance from the path
    "PathColavTrack": [
        {"level": "advanced", "n_waypoints": 5, "max_steps": 400, "min_reward": -1e9, "reward": "track"},
        {"level": ["beginner", "expert"], "n_waypoints": 7, "collision_ends": True, "reward": "track", "threads": 2},
        {"level": "expert", "n_waypoints": 5, "max_steps": 400, "min_reward": -1e9, "reward": "track-heavy"},
    ],
    # corrections on the classical rule, the tuned rule's file and the FMU's own values, one with its own scale
    "ResidualColav": [
        {"level": "advanced", "n_waypoints": 5, "max_steps": 400, "min_reward": -1e9, "residual_scale": 0.1},
        {
            "level": ["intermediate", "expert"],
            "n_waypoints": 7,
            "avoidance": "policies/colav_classical.json",
            "collision_ends": True,
            "threads": 2,
        },
    ],
}


def same(x, y) -> bool:
    """Bitwise equality of nested infos: floats by their bits and type, arrays by dtype, shape and bytes."""
    if isinstance(x, dict):
        return isinstance(y, dict) and x.keys() == y.keys() and all(same(x[k], y[k]) for k in x)
    if isinstance(x, (list, tuple)):
        return type(x) is type(y) and len(x) == len(y) and all(same(a, b) for a, b in zip(x, y, strict=True))
    if isinstance(x, np.ndarray):
        if not isinstance(y, np.ndarray) or x.dtype != y.dtype or x.shape != y.shape:
            return False
        if x.dtype == object:
            return all(same(a, b) for a, b in zip(x.tolist(), y.tolist(), strict=True))
        return x.tobytes() == y.tobytes()
    if isinstance(x, float):
        return type(x) is type(y) and (x.hex() == y.hex() or (math.isnan(x) and math.isnan(y)))
    return type(x) is type(y) and x == y


def actions(rng: np.random.Generator, n: int, width: int, steps: int, residual: bool) -> np.ndarray:
    """Smooth random actions (AR(1)), some beyond [-1, 1] (the clipping path); residuals small, so that the PIDs
    complete paths."""
    scale = 0.15 if residual else 0.6
    out = np.empty((steps, n, width), np.float32)
    a = np.zeros((n, width))
    for t in range(steps):
        a = 0.9 * a + scale * rng.normal(size=(n, width))
        out[t] = a * 1.3
    return out


def make_pair(agent: str, case: dict, fmu_path: str, seed: int):
    from auv_fmu_gym.training.lean_ppo import LeanVecEnv
    from auv_fmu_gym.training.native_vec import NativeVecEnv
    from auv_fmu_gym.training.sb3 import env_seeds

    kwargs = {k: v for k, v in case.items() if k != "threads"}
    kwargs = {"n_waypoints": 3, **kwargs, "fmu": fmu_path}
    native = NativeVecEnv(agent, N_ENVS, kwargs, threads=case.get("threads", 1))
    fmpy = LeanVecEnv([lambda: ENVS[agent](**kwargs) for _ in range(N_ENVS)])
    for venv in (native, fmpy):
        venv._seeds = env_seeds(seed, N_ENVS)
    return native, fmpy


@pytest.mark.slow  # 360,000 steps on both sides (about 80 s): make test's, not make check's
@pytest.mark.parametrize("agent", list(CASES))
def test_native_vec_env_equals_lean_vec_env_over_fmpy_bitwise(fmu_path, agent):
    """60,000 steps per agent, resets included: observations, rewards, dones, infos (terminal observations,
    successes, truncation flags) and the reset infos (parameters, seeds, uncertainty) bitwise equal; the episode
    generators end in the same states."""
    ends = {"path complete": 0, "reward floor": 0, "step cap": 0}
    for k, case in enumerate(CASES[agent]):
        native, fmpy = make_pair(agent, case, fmu_path, seed=11 + k)
        try:
            first = native.reset(), fmpy.reset()
            assert same(first[0], first[1])
            assert same(native.reset_infos, fmpy.reset_infos)
            width = native.action_space.shape[0]
            plan = actions(np.random.default_rng(k), N_ENVS, width, STEPS, agent.startswith("Residual"))
            for t in range(STEPS):
                got, want = native.step(plan[t]), fmpy.step(plan[t])
                if not same(list(got), list(want)):
                    pytest.fail(f"{agent} case {k}, step {t}: native {got} differs from FMPy {want}")
                if got[2].any():
                    assert same(native.reset_infos, fmpy.reset_infos), f"{agent} case {k}, step {t}: reset infos"
                    for info in got[3]:
                        if "terminal_observation" in info:
                            cap = "step cap" if info["TimeLimit.truncated"] else "reward floor"
                            ends["path complete" if info["is_success"] else cap] += 1
            states = [e.np_random.bit_generator.state for e in native.envs]
            assert states == [e.np_random.bit_generator.state for e in fmpy.envs]
        finally:
            native.close()
            fmpy.close()
    print(f"\n{agent}: {len(CASES[agent]) * N_ENVS * STEPS} steps bitwise equal; episode ends {ends}")
    assert sum(ends.values()) > 50 and sum(v > 0 for v in ends.values()) >= 2, ends


def test_every_reward_variant_is_bitwise_the_pythons(fmu_path):
    """Every (environment, reward variant) pair, 2,000 steps each: the batch's rewards are the Python functions'."""
    from auv_fmu_gym.training.lean_ppo import LeanVecEnv
    from auv_fmu_gym.training.native_vec import NativeVecEnv

    for agent, cls in ENVS.items():
        variants = [v for v in rewards.VARIANTS if v.removesuffix("-smooth") in cls.reward_functions]
        if not cls.one_fin:
            variants = [v for v in variants if not v.endswith("-smooth")]
        assert variants, agent
        for variant in variants:
            kwargs = {"fmu": fmu_path, "reward": variant, "n_waypoints": 3, "max_steps": 250}
            native = NativeVecEnv(agent, 2, kwargs)
            fmpy = LeanVecEnv([lambda kw=kwargs, cls=cls: cls(**kw) for _ in range(2)])
            native.seed(5)
            fmpy.seed(5)
            native.reset()
            fmpy.reset()
            plan = actions(np.random.default_rng(1), 2, native.action_space.shape[0], 1000, False)
            for t in range(1000):
                got, want = native.step(plan[t]), fmpy.step(plan[t])
                assert got[1].tobytes() == want[1].tobytes(), f"{agent} {variant} step {t}"
                assert same(list(got), list(want)), f"{agent} {variant} step {t}"
            native.close()
            fmpy.close()


@pytest.mark.parametrize("mode", ["SameStep", "NextStep"])
def test_gymnasium_vector_env_equals_gymnasium_sync_vector_env(fmu_path, mode):
    """The Gymnasium adapter against Gymnasium's SyncVectorEnv of the FMPy environments, in both autoreset modes:
    the same observations, rewards, ends and infos (final observations and infos in the same step; in the next
    step, the reset's observation and info, reward 0, the action ignored)."""
    import gymnasium as gym

    kwargs = {"fmu": fmu_path, "n_waypoints": 3, "max_steps": 200, "current": "training"}
    native = gym.make_vec(
        "auv_fmu/CrossTrack-v0", 3, vectorization_mode="vector_entry_point", autoreset_mode=mode, **kwargs
    )
    assert isinstance(native, NativeVectorEnv)
    assert native.metadata["autoreset_mode"] == gym.vector.AutoresetMode(mode)
    sync = gym.vector.SyncVectorEnv(
        [lambda: ENVS["CrossTrack"](**kwargs) for _ in range(3)], autoreset_mode=gym.vector.AutoresetMode(mode)
    )
    assert native.single_observation_space == sync.single_observation_space
    assert native.action_space == sync.action_space
    got, want = native.reset(seed=3), sync.reset(seed=3)
    assert same(list(got), list(want))
    plan = actions(np.random.default_rng(2), 3, 1, 1500, False)
    ends = 0
    for t in range(1500):
        if mode == "NextStep" and t % 7 == 0:
            plan[t][0] = np.nan  # an action the reset step ignores, unless environment 0 is stepped
            if not native._autoreset[0]:
                with pytest.raises(ValueError, match="nan"):
                    native.step(plan[t])
                plan[t][0] = 0.25
        got, want = native.step(plan[t]), sync.step(plan[t])
        assert same(list(got), list(want)), f"step {t}"
        ends += int(np.sum(got[2] | got[3]))
    assert ends > 3
    native.close()
    sync.close()


def test_results_do_not_depend_on_threads(fmu_path):
    from auv_fmu_gym.training.native_vec import NativeVecEnv

    kwargs = {"fmu": fmu_path, "n_waypoints": 3, "max_steps": 300}
    runs = []
    for threads in (1, 2):
        venv = NativeVecEnv("PathFollowing", 4, kwargs, threads=threads)
        assert venv.native.instances.batch.threads == threads
        venv.seed(9)
        trace = [venv.reset()]
        plan = actions(np.random.default_rng(3), 4, 3, 800, False)
        trace += [venv.step(a)[:3] for a in plan]
        runs.append(trace)
        venv.close()
    assert same(runs[0], runs[1])


def test_first_lean_ppo_update_is_the_same_on_both(fmu_path):
    """LeanPPO's first rollout and update on the native VecEnv and on LeanVecEnv over FMPy: equal parameters."""
    import torch

    from auv_fmu_gym.training.sb3 import build_model, make_vec_env

    preset = {
        "ppo": {"n_steps": 128, "batch_size": 64, "n_epochs": 2},
        "policy": {"pi": [16, 16], "vf": [16, 16], "activation": "tanh", "log_std_init": 0.0},
    }
    params = []
    for vector in ("fmpy", "native"):
        torch.manual_seed(0)
        venv = make_vec_env("CrossTrack", 3, 0, {"fmu": fmu_path, "max_steps": 100}, vector=vector)
        model = build_model("CrossTrack", preset, venv, 0)
        model.learn(3 * 128)
        params.append([p.detach().clone() for p in model.policy.parameters()])
        venv.close()
    for a, b in zip(*params, strict=True):
        assert torch.equal(a, b)


def test_train_with_the_preset_key_records_the_vector_environment(fmu_path, tmp_path):
    """`vector = "native"` in a preset trains on the batch, and run.json says so (with its threads)."""
    from auv_fmu_gym.training.presets import load_preset
    from auv_fmu_gym.training.sb3 import train

    preset = dict(load_preset("fast"), vector="native", vector_threads=2, n_envs=2)
    preset["ppo"] = dict(preset["ppo"], n_steps=256, batch_size=256, n_epochs=1)
    preset["validation"] = dict(preset["validation"], limit=1)
    summary = train("CrossTrack", preset, tmp_path / "run", fmu=fmu_path, timesteps=512, progress=False)
    assert summary["vector"] == "NativeVecEnv" and summary["vector_threads"] == 2
    assert summary["timesteps"] >= 512


def test_refusals(fmu_path):
    from auv_fmu_gym.training.native_vec import NativeVecEnv, resolve_vector, vector_threads

    kwargs = {"fmu": fmu_path, "max_steps": 100}
    venv = NativeVecEnv("CrossTrack", 2, kwargs)
    venv.reset()
    native = venv.native
    time_before = [inst.time for inst in native.instances.instances]
    with pytest.raises(ValueError, match="shape"):
        venv.step(np.zeros((3, 1), np.float32))
    with pytest.raises(ValueError, match="finite"):
        venv.step(np.array([[0.1], [np.nan]], np.float32))
    # nothing reached an FMU
    assert [inst.time for inst in native.instances.instances] == time_before
    venv.step(np.zeros((2, 1), np.float32))
    # set_attr that makes the environments differ is refused; one for all of them is taken
    venv.set_attr("min_reward", -1e-9)
    _, _, dones, _ = venv.step(np.ones((2, 1), np.float32))
    assert dones.all()  # the new floor ends both episodes at once
    with pytest.raises(ValueError, match="min_reward differ"):
        venv.set_attr("min_reward", -5.0, indices=[0])
    # a parameter the FMU refuses at reset: FmuError with its message, and the instance recovers at the next reset
    env = native.envs[0]
    with pytest.raises(FmuError, match=r"fmi2SetInteger\(.*n_waypoints.*\) returned fmi2Error: .*below its minimum"):
        env.reset(options={"parameters": {"n_waypoints": 1}})
    with pytest.raises(FmuError, match="reset"):
        env.fmu.step(0.1)
    env.reset()
    env.fmu.step(0.1)
    venv.close()
    with pytest.raises(ValueError, match="name the agent"):
        NativeVectorEnv(2, fmu=fmu_path)
    with pytest.raises(ValueError, match="render"):
        NativeEnvs("CrossTrack", 1, dict(kwargs, render_mode="rgb_array")).env_fns[0]()
    with pytest.raises(ValueError, match="vector must be one of"):
        resolve_vector("gpu")
    with pytest.raises(ValueError, match="at least 1"):
        vector_threads(0)

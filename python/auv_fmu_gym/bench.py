"""Python side of `make bench`: what one environment step costs, against the bare FMI loop and a numpy model.

Printed side by side (all on one core of this machine, 0.1 s of simulated time per step):
- the Gymnasium environment's `step` (FMU rk4, h = 0.01, plus observation and reward),
- the bare set/step/get loop on the same FMU, with FMPy's list API and with our preallocated raw ctypes calls,
- `fmi2Reset` + initialization (a new random episode), against a new instance,
- a straightforward numpy implementation of the same LAUV model (`fmu.reference_model.LauvEuler`: matrices built
  each step, one explicit Euler step of h = 0.1 s). It is not the authors' environment, which is not run here.
- the vector environments' step as a rollout calls it (10 environments, the paper preset's episodes, resets
  included): `LeanVecEnv` over the FMPy environments against the native batch (crates/native-env) with 1 and 2
  threads, with the ratios.
- the vector environments' step as a rollout calls it for PathColav at the advanced level (4 environments, the
  colav-paper preset's episodes: spheres in the path, the sonar).
- optionally PPO training, rollouts and updates together (`--ppo`; 1 torch thread): the paper preset
  for the cross-track and the end-to-end agent, colav-paper at the advanced level for PathColav; stock SB3 PPO on a
  DummyVecEnv, `training.lean_ppo.LeanPPO` on a `LeanVecEnv` (the reference of the ratios) and on the native
  vector environment, and `training.jax_ppo.JaxPPO` (the update compiled) on both; with the time of the update
  per environment step, so that what is left (the rollout) can be read off.
- evaluation on the same suite scenarios (the validation split's random-calm paths, the committed cross-track agent
  with the PID elevator): the Rust runtime with 1 and 2 threads (the whole command, process start included)
  against the Python loop a user would write (Gymnasium env + SB3 `predict(deterministic=True)`).
- one sonar update inside the closed dead end (every one of its 82 spheres in range and in the fan): the FMU's exact
  sonar, measured through `fmi2DoStep` (a step that updates the sonar less the same step that does not), beside a
  numpy port of the authors' 1 m march (`fmu.reference_sonar.march`) and the numpy exact intersection.
- optionally training throughput on the `fast` preset: SB3 as `train` runs it beside Ray RLlib's PPO with 0, 1 and
  2 env runners (`--rllib`, with the [ray] extra installed).

`--smoke` (or AUV_BENCH_SMOKE=1, `make bench-smoke`) runs every row once with a few hundred steps, and PPO, if
asked for, as one short rollout of 2 environments: it checks that the bench runs, its figures are not
measurements.
"""

from __future__ import annotations

import argparse
import itertools
import math
import os
import shutil
import tempfile
import time
from pathlib import Path

import numpy as np

from auv_fmu_gym.basics.files import repository_root
from auv_fmu_gym.basics.registry import STEP
from auv_fmu_gym.envs import CrossTrackEnv, PathFollowingEnv
from auv_fmu_gym.fmu import FmuInstance, find_fmu, load_model
from auv_fmu_gym.fmu.reference_model import LauvEuler

STEPS = 20_000
SMOKE_STEPS = 200


def _rate(fn, n: int, repeat: int = 3) -> float:
    """Best of `repeat` runs of fn(n), in calls per second."""
    best = float("inf")
    for _ in range(repeat):
        t = time.perf_counter()
        fn(n)
        best = min(best, time.perf_counter() - t)
    return n / best


def env_rates(cls, n: int, fmu, repeat: int = 3) -> tuple[float, float]:
    """Steps per second of `env.step` (its info included) and of the same FMU work without the environment.

    One environment on a random 12-waypoint path, a constant action; an episode ends only at the path's end
    (no reward floor, no step cap), where both loops call `env.reset()`. Every round starts from
    `reset(seed=1)`, so both loops fly the same episodes: the second calls the environment's own
    `FmuInstance.step` (set the action, fmi2DoStep, get the observation with e and h, path_complete and segment:
    everything env.step reads) with the action written once. Best of `repeat` rounds each."""
    env = cls(fmu=fmu, path="random", n_waypoints=12, max_steps=10**9, min_reward=-math.inf)
    action = env.action_space.sample() * 0 + np.float32(0.1)
    if cls is PathFollowingEnv:
        action[0] = 0.2  # thrust n = (a + 1) / 2 = 0.6
    inst, dt = env.fmu, env.dt

    def run_env(k):
        step = env.step
        for _ in range(k):
            _, _, terminated, truncated, _ = step(action)
            if terminated or truncated:
                env.reset()

    def run_bare(k):
        step, done = inst.step, inst.bool_outputs
        for _ in range(k):
            step(dt)
            if done[0]:
                env.reset()

    best_env = best_bare = float("inf")
    for _ in range(repeat):
        env.reset(seed=1)
        t = time.perf_counter()
        run_env(n)
        best_env = min(best_env, time.perf_counter() - t)
        env.reset(seed=1)
        env.step(action)  # writes the action into the inputs, which the bare loop then keeps
        env.reset(seed=1)
        t = time.perf_counter()
        run_bare(n)
        best_bare = min(best_bare, time.perf_counter() - t)
    env.close()
    return n / best_env, n / best_bare


def env_rate(cls, n: int, fmu, repeat: int = 3) -> float:
    """Steps per second of `env.step` (see env_rates)."""
    return env_rates(cls, n, fmu, repeat)[0]


def raw_loop_rate(n: int, fmu, repeat: int = 3) -> float:
    model = load_model(fmu)
    inst = FmuInstance(model, ["n", "delta_r", "delta_s"], model.names("obs_e2e"), ["path_complete"])
    inst.reset({"autopilot.surge": False, "autopilot.rudder": False, "autopilot.elevator": False})
    inst.inputs[:] = (0.6, 0.01, 0.0)

    def run(k):
        for _ in range(k):
            inst.step(STEP)

    rate = _rate(run, n, repeat)
    inst.close()
    return rate


def fmpy_list_rate(n: int, fmu, repeat: int = 3) -> float:
    from fmpy.fmi2 import FMU2Slave

    model = load_model(fmu)
    md = model.description
    slave = FMU2Slave(
        guid=md.guid,
        unzipDirectory=model.unzipdir,
        modelIdentifier=md.coSimulation.modelIdentifier,
        instanceName="bench",
    )
    slave.instantiate()
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    slave.setBoolean([model.vr(f"autopilot.{a}") for a in ("surge", "rudder", "elevator")], [False] * 3)
    slave.exitInitializationMode()
    vin = [model.vr(v) for v in ("n", "delta_r", "delta_s")]
    vout = [model.vr(v) for v in model.names("obs_e2e")]
    vbool = [model.vr("path_complete")]
    state = {"t": 0.0}

    def run(k):
        t = state["t"]
        for _ in range(k):
            slave.setReal(vin, [0.6, 0.01, 0.0])
            slave.doStep(t, STEP)
            t += STEP
            slave.getReal(vout)
            slave.getBoolean(vbool)
        state["t"] = t

    rate = _rate(run, n, repeat)
    slave.terminate()
    slave.freeInstance()
    return rate


def reset_costs(n: int, fmu, repeat: int = 3) -> tuple[float, float]:
    """Seconds per new random episode (fmi2Reset + initialization) and per new instance."""
    model = load_model(fmu)
    inst = FmuInstance(model, ["n", "delta_r", "delta_s"], model.names("obs_e2e"), ["path_complete"])
    rng = np.random.default_rng(0)
    seeds = rng.integers(0, 2**31 - 1, size=n)
    starts = rng.uniform(-3, 3, size=(n, 3))

    def run(k):
        for i in range(k):
            inst.reset(
                {
                    "waypoints": "",
                    "path_seed": int(seeds[i]),
                    "start.x": starts[i, 0],
                    "start.y": starts[i, 1],
                    "start.z": starts[i, 2],
                    "autopilot.surge": False,
                }
            )

    reset = 1.0 / _rate(run, n, repeat)
    inst.close()

    def new_instances(k):
        for _ in range(k):
            FmuInstance(model, [], model.names("obs_e2e"), ["path_complete"]).close()

    instance = 1.0 / _rate(new_instances, max(n // 50, 20), repeat)
    return reset, instance


def numpy_rate(n: int, repeat: int = 3) -> float:
    lauv = LauvEuler()
    lauv.state[6] = 1.0

    def run(k):
        for _ in range(k):
            lauv.step(0.6, 0.1, -0.05)

    return _rate(run, n, repeat)


# (agent, preset, level): the rows of the vector-environment and PPO tables; PathColav on its paper preset's
# environments at the advanced level (spheres in the path; no curriculum), the others on the paper preset's.
PPO_ROWS = (("CrossTrack", "paper", None), ("PathFollowing", "paper", None), ("PathColav", "colav-paper", "advanced"))
# (PPO implementation, vector environment, its threads): the columns of the PPO table; LeanPPO on LeanVecEnv over
# FMPy is the reference of the ratios (the path before the compiled update).
PPO_IMPLS = (
    (("sb3", "fmpy", 1), "SB3 PPO, DummyVecEnv"),
    (("lean", "fmpy", 1), "LeanPPO, LeanVecEnv"),
    (("lean", "native", 1), "LeanPPO, native"),
    (("jax", "fmpy", 1), "JaxPPO, LeanVecEnv"),
    (("jax", "native", 1), "JaxPPO, native"),
)
PPO_REFERENCE = ("lean", "fmpy", 1)
VECTORS = (("fmpy", 1, "LeanVecEnv over FMPy environments"), ("native", 1, "native, 1 thread"))
VECTORS += (("native", 2, "native, 2 threads"),)


def _row_preset(preset_name: str, level: str | None) -> dict:
    """The preset of a row, its curriculum replaced by one level."""
    from auv_fmu_gym.training.presets import load_preset

    preset = load_preset(preset_name)
    if level is not None:
        preset = {k: v for k, v in preset.items() if k != "curriculum"}
        preset["env"] = dict(preset["env"], level=level)
    return preset


def vector_rate(
    fmu, agent: str, vector: str, threads: int, n: int, preset: str = "paper", level=None, repeat: int = 3
) -> float:
    """Environment steps per second of a vector environment's `step` as a rollout calls it (the preset's episodes,
    its number of environments; resets where episodes end, infos built), with a constant action. `vector` "fmpy"
    is LeanVecEnv over the FMPy environments, "native" the native batch. Best of `repeat` rounds of n // n_envs
    vector steps, each from the same seeds."""
    from auv_fmu_gym.training.sb3 import make_vec_env

    chosen = _row_preset(preset, level)
    n_envs = int(chosen["n_envs"])
    env = dict(chosen["env"], fmu=fmu)
    venv = make_vec_env(agent, n_envs, 0, env, impl="lean", vector=vector, threads=threads)
    action = np.full((n_envs, venv.action_space.shape[0]), 0.1, np.float32)
    if agent in ("PathFollowing", "PathColav"):
        action[:, 0] = 0.2  # thrust n = (a + 1) / 2 = 0.6
    rounds = max(n // n_envs, 1)
    best = float("inf")
    for _ in range(repeat):
        venv.seed(1)
        venv.reset()
        t = time.perf_counter()
        for _ in range(rounds):
            venv.step(action)
        best = min(best, time.perf_counter() - t)
    venv.close()
    return rounds * n_envs / best


def ppo_rate(
    fmu,
    agent: str = "CrossTrack",
    impl: str = "lean",
    rollouts: int = 2,
    smoke: bool = False,
    vector: str = "fmpy",
    threads: int = 1,
    preset: str = "paper",
    level: str | None = None,
) -> tuple[float, float, float, float]:
    """(environment steps per second absorbed by `learn()`, the share of its time in the updates, the update's
    floating-point operations per environment step (`update_flops`), the update's CPU time over its wall time:
    the cores it kept busy) with `preset`
    (and `level`), as `train` builds it (make_vec_env + VecMonitor, build_model) with PPO implementation `impl`
    ("sb3", "lean" or "jax") on the vector environment `vector` ("fmpy" or "native", with `threads`): `rollouts`
    rollouts and as many updates, timed after one rollout and update that are not (the compiled update compiles
    there, once per process and shape). With `smoke`, one timed rollout of 2 environments x 64 steps, batch 64,
    one epoch."""
    import torch
    from stable_baselines3.common.vec_env import VecMonitor

    from auv_fmu_gym.training.sb3 import build_model, make_vec_env

    torch.set_num_threads(1)
    chosen = dict(_row_preset(preset, level), ppo_impl=impl)
    if smoke:
        rollouts = 1
        chosen = dict(chosen, n_envs=2, ppo=dict(chosen["ppo"], n_steps=64, batch_size=64, n_epochs=1))
    env = dict(chosen["env"], fmu=fmu)
    venv = VecMonitor(make_vec_env(agent, chosen["n_envs"], 0, env, impl=impl, vector=vector, threads=threads))
    model = build_model(agent, chosen, venv, 0)
    per_rollout = chosen["n_envs"] * chosen["ppo"]["n_steps"]
    model.learn(total_timesteps=per_rollout)
    updating = [0.0, 0.0]  # wall and CPU seconds in the updates
    train = model.train

    def timed_train():
        t, cpu = time.perf_counter(), time.process_time()
        train()
        updating[0] += time.perf_counter() - t
        updating[1] += time.process_time() - cpu

    model.train = timed_train
    t = time.perf_counter()
    model.learn(total_timesteps=rollouts * per_rollout, reset_num_timesteps=False)
    wall = time.perf_counter() - t
    flops = update_flops(venv.observation_space.shape[0], venv.action_space.shape[0], chosen)
    venv.close()
    return rollouts * per_rollout / wall, updating[0] / wall, flops, updating[1] / max(updating[0], 1e-9)


def update_flops(n_obs: int, n_act: int, preset: dict) -> float:
    """Floating-point operations of one PPO update per environment step with the preset's networks: n_epochs
    passes, each the forward (2 x in x out per dense layer of the actor and the critic) and the backward (twice
    the forward) of every sample."""
    forward = 0
    for widths, out in ((preset["policy"]["pi"], n_act), (preset["policy"]["vf"], 1)):
        sizes = [n_obs, *widths, out]
        forward += sum(2 * a * b for a, b in itertools.pairwise(sizes))
    return 3.0 * forward * int(preset["ppo"]["n_epochs"])


def matmul_peak(smoke: bool = False) -> float:
    """FLOP/s per core of a float32 1024 x 1024 matrix product compiled by XLA: what the update's arithmetic could
    reach on one core here at best. Per core, from the process's CPU time: XLA splits a product this large over
    the machine's cores whatever its flags say, while the update's small products run on one (`ppo_rate` measures
    the update's CPU time against its wall time)."""
    # JAX as jax_ppo starts it
    from auv_fmu_gym.training.jax_ppo import jax, jnp

    n = 256 if smoke else 1024
    a = jnp.ones((n, n), jnp.float32)
    product = jax.jit(lambda x: x @ x)
    product(a).block_until_ready()
    rounds = 1 if smoke else 20
    cpu = time.process_time()
    for _ in range(rounds):
        product(a).block_until_ready()
    return rounds * 2.0 * n**3 / max(time.process_time() - cpu, 1e-9)


def ppo_rates(fmu, smoke: bool = False) -> dict[tuple[str, tuple[str, str, int]], tuple[float, float, float, float]]:
    """ppo_rate for every (row, column) of PPO_ROWS x PPO_IMPLS (the columns whose packages are installed):
    paper rows 2 timed rollouts of 61,440 steps, PathColav 8 of 4,096."""
    from auv_fmu_gym.training.lean_ppo import jax_available

    return {
        (agent, column): ppo_rate(
            fmu,
            agent,
            column[0],
            rollouts=2 if preset == "paper" else 8,
            smoke=smoke,
            vector=column[1],
            threads=column[2],
            preset=preset,
            level=level,
        )
        for agent, preset, level in PPO_ROWS
        for column, _ in PPO_IMPLS
        if column[0] != "jax" or jax_available()
    }


RLLIB_RUNNERS = (0, 1, 2)


def training_rates(fmu, smoke: bool = False) -> list[tuple[str, float, str]]:
    """Training throughput on the `fast` preset (10 envs x 512 steps per update, 10 epochs of 512-step
    minibatches), cross-track agent, measured side by side: SB3 as `train` runs it (LeanPPO, one process, one torch
    thread) and RLlib's PPO with 0 (the driver samples), 1 and 2 env runners (local Ray, the learner in the
    driver), each on the FMPy environments and on the native vector environment. (label, env steps/s over the
    timed updates, detail) rows; RLlib's set-up (Ray, actors) is not timed. With `smoke`: 2 envs x 64 steps, one
    update each, native only in the driver."""
    import ray
    import torch
    from stable_baselines3.common.vec_env import VecMonitor

    from auv_fmu_gym.training.presets import load_preset
    from auv_fmu_gym.training.rllib import build_algo, init_ray, ppo_config, register
    from auv_fmu_gym.training.sb3 import build_model, make_vec_env

    preset = load_preset("fast")
    updates = 1 if smoke else 3
    if smoke:
        preset = dict(preset, n_envs=2, ppo=dict(preset["ppo"], n_steps=64, batch_size=64, n_epochs=1))
    batch = preset["n_envs"] * preset["ppo"]["n_steps"]
    rows = []

    torch.set_num_threads(1)
    venv = VecMonitor(make_vec_env("CrossTrack", preset["n_envs"], 0, dict(preset["env"], fmu=fmu)))
    model = build_model("CrossTrack", preset, venv, 0)
    t = time.perf_counter()
    model.learn(total_timesteps=updates * batch)
    rows.append(("SB3 (LeanPPO), one process", model.num_timesteps / (time.perf_counter() - t), "1 torch thread"))
    venv.close()
    torch.set_num_threads(os.cpu_count() or 1)

    started = init_ray(None)  # a local Ray on this machine's cores, as `train --backend rllib` starts it
    scratch = tempfile.mkdtemp(prefix="auv-fmu-bench-")  # the algorithms' Trainable log folders (empty)
    try:
        register()
        # each runner count on the FMPy environments and on the native batch (the smoke run: the driver only)
        layouts = [(r, v) for r in RLLIB_RUNNERS for v in ("fmpy", "native") if not (smoke and v == "native" and r)]
        for runners, vector in layouts:
            config = ppo_config("CrossTrack", dict(preset, vector=vector), fmu, 0, runners, cpus_per_env_runner=0.5)
            algo = build_algo(config, Path(scratch) / "trainable")
            try:
                algo.train()  # the first update pays for lazy set-up: not timed
                steps, sampling, learning = 0, 0.0, 0.0
                t = time.perf_counter()
                for _ in range(updates):
                    result = algo.train()
                    steps += int(result["env_runners"]["num_env_steps_sampled"])
                    timers = result.get("timers", {})
                    sampling += float(timers.get("env_runner_sampling_timer", 0.0))
                    learning += float(timers.get("learner_update_timer", 0.0))
                rate = steps / (time.perf_counter() - t)
            finally:
                algo.stop()
            where = "the driver samples" if runners == 0 else f"{runners} env runner{'s' * (runners > 1)}"
            detail = f"sampling {sampling / updates:.2f} s + learning {learning / updates:.2f} s per update"
            rows.append((f"RLlib PPO, {where}, {vector}", rate, detail))
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
        if started:
            ray.shutdown()
    return rows


def sb3_model(document: dict, env):
    """An SB3 PPO whose actor carries the weights of an exported policy (the reverse of training.sb3.export_policy)."""
    import torch
    from stable_baselines3 import PPO

    widths = [len(layer["weights"]) for layer in document["layers"][:-1]]
    model = PPO(
        "MlpPolicy",
        env,
        device="cpu",
        policy_kwargs={"net_arch": {"pi": widths, "vf": widths}, "activation_fn": torch.nn.Tanh},
    )
    linears = [m for m in model.policy.mlp_extractor.policy_net if isinstance(m, torch.nn.Linear)]
    with torch.no_grad():
        for linear, layer in zip([*linears, model.policy.action_net], document["layers"], strict=True):
            linear.weight.copy_(torch.tensor(layer["weights"]))
            linear.bias.copy_(torch.tensor(layer["bias"]))
    return model


def eval_rates(fmu, smoke: bool = False) -> list[tuple[str, float]]:
    """Closed-loop steps per second on the same scenarios: the runtime (1 and 2 threads) and the Python loop."""
    import json

    import torch

    from auv_fmu_gym import suite
    from auv_fmu_gym.fmu import find_fmu

    torch.set_num_threads(1)
    fmu = str(find_fmu(fmu))
    policy = repository_root() / "policies" / "cross_track.json"
    document = json.loads(policy.read_text())
    limit = 1 if smoke else 3
    where = {"split": "validation", "conditions": ["random-calm"], "limit": limit, "fmu": fmu}
    rows = []
    for threads in (1, 2):
        t = time.perf_counter()
        done = suite.fly_suite([f"ct={policy}"], threads=threads, **where)
        steps = sum(r["steps"] for r in done["rows"])
        rows.append((f"runtime suite, CT agent, {threads} thread(s)", steps / (time.perf_counter() - t)))

    env = CrossTrackEnv(fmu=fmu, current="none", max_steps=10**9)
    model = sb3_model(document, env)
    norm = document["observation"]["normalization"]
    mean, var = np.array(norm["mean"]), np.array(norm["var"])
    scale, clip = 1.0 / np.sqrt(var + norm["epsilon"]), norm["clip"]
    steps, t = 0, time.perf_counter()
    for scenario in suite.expand(**where):
        obs, _ = env.reset(seed=0, options={"parameters": scenario["parameters"]})
        cap = 300 if smoke else scenario["max_steps"]
        for _ in range(cap):
            action, _ = model.predict(np.clip((obs - mean) * scale, -clip, clip), deterministic=True)
            obs, _, terminated, truncated, _ = env.step(action)
            steps += 1
            if terminated or truncated:
                break
    rows.append(("Python loop: env.step + SB3 predict(deterministic)", steps / (time.perf_counter() - t)))
    env.close()
    return rows


def sonar_costs(fmu, smoke: bool = False) -> tuple[float, float, float]:
    """(the FMU's sonar update through fmi2DoStep, the numpy 1 m march, the numpy exact intersection), seconds per
    update, at a pose inside the closed dead end facing its back (the vehicle held still: autopilots off, no thrust).
    The FMU's figure is a step with `sonar.period = 1` (an update every 0.1 s tick) less the same step with the
    sonar updated once; both check collisions against all 82 spheres."""
    import tomllib

    from auv_fmu_gym.fmu.reference_sonar import exact, march

    suites = tomllib.loads((repository_root() / "configs" / "scenarios.toml").read_text())
    closed = next(c for c in suites["colav"]["conditions"] if c["name"] == "deadend-closed")["obstacles"]
    spheres = np.array([[float(v) for v in s.split(",")] for s in closed.split(";")])
    p = np.array([25.0, 0.0, 0.0])
    n, repeat = (20, 1) if smoke else (2000, 3)
    model = load_model(fmu)
    inst = FmuInstance(model, [], [])
    try:

        def step_cost(period: int) -> float:
            best = math.inf
            for _ in range(repeat):
                inst.reset(
                    {
                        "obstacles": closed,
                        "waypoints": "0,0,0; 50,0,0; 100,0,0",
                        "start.x": p[0],
                        "sonar.period": period,
                        "autopilot.surge": False,
                        "autopilot.rudder": False,
                        "autopilot.elevator": False,
                    }
                )
                t = time.perf_counter()
                for _ in range(n):
                    inst.step(STEP)
                best = min(best, (time.perf_counter() - t) / n)
            return best

        with_updates, without = step_cost(1), step_cost(1_000_000_000)
    finally:
        inst.close()

    def numpy_cost(f) -> float:
        k = max(n // 100, 2)
        best = math.inf
        for _ in range(repeat):
            t = time.perf_counter()
            for _ in range(k):
                f(p, 0.0, 0.0, spheres)
            best = min(best, (time.perf_counter() - t) / k)
        return best

    return (
        max(with_updates - without, 0.0),
        numpy_cost(lambda *a: march(*a, step=1.0)),
        numpy_cost(exact),
    )


def _row_label(agent: str, preset: str, level: str | None) -> str:
    return f"{agent} ({preset}{', ' + level if level else ''})"


def main(argv: list[str] | None = None) -> None:
    p = argparse.ArgumentParser(
        prog="python -m auv_fmu_gym.bench", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    p.add_argument("--fmu", help="the FMU (default: $AUV_FMU or target/fmu/auv_fmu.fmu)")
    p.add_argument("--steps", type=int, help=f"steps per measurement (default {STEPS}, {SMOKE_STEPS} with --smoke)")
    p.add_argument(
        "--ppo",
        action="store_true",
        help="also measure PPO training throughput: stock SB3, LeanPPO and the compiled update (a few minutes)",
    )
    p.add_argument(
        "--rllib",
        action="store_true",
        help="also measure training on Ray RLlib with 0, 1 and 2 env runners beside SB3 (needs the [ray] extra)",
    )
    p.add_argument("--no-eval", action="store_true", help="skip the evaluation-loop comparison")
    p.add_argument(
        "--smoke",
        action="store_true",
        default=os.environ.get("AUV_BENCH_SMOKE", "") not in ("", "0"),
        help="one short round of every row, in seconds (default: set when AUV_BENCH_SMOKE is)",
    )
    args = p.parse_args(argv)
    n = args.steps or (SMOKE_STEPS if args.smoke else STEPS)
    repeat = 1 if args.smoke else 3

    small = max(n // 10, 50 if args.smoke else 500)
    raw = raw_loop_rate(n, args.fmu, repeat)
    fmpy_list = fmpy_list_rate(n, args.fmu, repeat)
    e2e, e2e_bare = env_rates(PathFollowingEnv, n, args.fmu, repeat)
    ct, ct_bare = env_rates(CrossTrackEnv, n, args.fmu, repeat)
    reference = numpy_rate(small, repeat)
    reset, instance = reset_costs(small, args.fmu, repeat)

    rows = [
        ("bare FMI loop, raw ctypes, preallocated (ours)", raw),
        ("bare FMI loop, FMPy list API", fmpy_list),
        ("PathFollowing-v0 env.step (with info)", e2e),
        ("  the same FMU work, bare FmuInstance.step", e2e_bare),
        ("CrossTrack-v0 env.step (with info)", ct),
        ("  the same FMU work, bare FmuInstance.step", ct_bare),
        ("straightforward numpy LAUV model, one Euler step h=0.1", reference),
    ]
    how = "--smoke: one round, figures not representative" if args.smoke else f"best of {repeat}"
    print(f"\nPython side, {n} steps of 0.1 s simulated time each ({how})")
    print(f"{'':56s} {'steps/s':>10s} {'us/step':>9s} {'vs numpy Euler':>15s} {'vs raw loop':>12s}")
    for name, rate in rows:
        print(f"{name:56s} {rate:10.0f} {1e6 / rate:9.2f} {rate / reference:14.1f}x {rate / raw:11.2f}x")
    print(
        f"env.step against the same FMU work without the environment: PathFollowing {e2e_bare / e2e:.2f}x, "
        f"CrossTrack {ct_bare / ct:.2f}x"
    )
    print(f"{'new episode: fmi2Reset + initialization':56s} {'':10s} {reset * 1e6:9.2f}")
    print(
        f"{'new episode: new instance (instantiate + free)':56s} {'':10s} {instance * 1e6:9.2f}"
        f"   ({instance / reset:.0f}x the reset)"
    )
    fmu_sonar, numpy_march, numpy_exact = sonar_costs(args.fmu, args.smoke)
    print(f"\nOne sonar update inside the closed dead end (15 x 15 rays, 82 spheres in range; {how})")
    print(f"{'':56s} {'us/update':>10s} {'vs the FMU':>11s}")
    for name, cost in [
        ("the FMU's exact sonar (through fmi2DoStep, culled)", fmu_sonar),
        ("numpy, the authors' 1 m march", numpy_march),
        ("numpy, exact intersection (every ray and sphere)", numpy_exact),
    ]:
        print(f"{name:56s} {cost * 1e6:10.1f} {cost / fmu_sonar if fmu_sonar > 0 else math.nan:10.1f}x")
    vectors = {
        (agent, v, k): vector_rate(args.fmu, agent, v, k, n, preset, level, repeat=repeat)
        for agent, preset, level in PPO_ROWS
        for v, k, _ in VECTORS
    }
    print(f"\nVector environments as a rollout steps them ({how}; rk4): env steps/s of venv.step")
    print(f"{'':34s}" + "".join(f" {label:>34s}" for *_, label in VECTORS))
    for agent, preset, level in PPO_ROWS:
        base = vectors[agent, "fmpy", 1]
        cells = "".join(
            f" {vectors[agent, v, k]:10.0f} {1e6 / vectors[agent, v, k]:6.2f} us {vectors[agent, v, k] / base:6.2f}x"
            + " " * 6
            for v, k, _ in VECTORS
        )
        print(f"{_row_label(agent, preset, level):34s}{cells}")
    print("  (us: per env step; x: against LeanVecEnv over FMPy in this run; paper: 10 envs, colav-paper: 4)")
    if args.ppo:
        rates = ppo_rates(args.fmu, args.smoke)
        what = (
            "smoke: 1 rollout of 2 envs x 64 steps"
            if args.smoke
            else "after one untimed rollout and update: paper 2 rollouts of 10 envs x 6144, colav-paper 8 of 4 x 1024"
        )
        print(f"\nPPO training ({what}; 1 torch thread): env steps/s of learn(), rollouts and updates")
        columns = [(c, label) for c, label in PPO_IMPLS if any(key[1] == c for key in rates)]
        print(f"{'':34s}" + "".join(f" {label:>20s}" for _, label in columns) + "   x LeanPPO, LeanVecEnv")
        for agent, preset, level in PPO_ROWS:
            reference = rates[agent, PPO_REFERENCE][0]
            cells = "".join(f" {rates[agent, c][0]:20.0f}" for c, _ in columns)
            ratios = " ".join(f"{rates[agent, c][0] / reference:.2f}x" for c, _ in columns)
            print(f"{_row_label(agent, preset, level):34s}{cells}   {ratios}")
            shares = "".join(f" {1e6 * rates[agent, c][1] / rates[agent, c][0]:13.1f} us upd" for c, _ in columns)
            print(f"{'  of which the update, per step':34s}{shares}")
        if any(c[0] == "jax" for c, _ in columns):
            peak = matmul_peak(args.smoke)
            print(
                "The compiled update's arithmetic (XLA's float32 1024^2 matmul here: "
                f"{peak / 1e9:.0f} GFLOP/s per core):"
            )
            for agent, preset, level in PPO_ROWS:
                rate, share, flops, cores = rates[agent, ("jax", "native", 1)]
                seconds = share / rate
                print(
                    f"  {_row_label(agent, preset, level):32s} {flops / 1e3:6.0f} kFLOP per env step in "
                    f"{seconds * 1e6:5.1f} us on {cores:.2f} cores: {flops / seconds / 1e9:5.1f} GFLOP/s, "
                    f"{flops / seconds / cores / peak:4.0%} of the matmul's per core; at its rate "
                    f"{flops / peak * 1e6:.1f} us"
                )
    if args.rllib:
        try:
            import ray  # noqa: F401
        except ModuleNotFoundError:
            print("\nTraining on Ray RLlib: skipped (Ray is not installed: pip install -e './python[ray]')")
        else:
            rates = training_rates(str(find_fmu(args.fmu)), args.smoke)
            sb3 = rates[0][1]
            what = "smoke: 2 envs x 64 steps, 1 update" if args.smoke else "3 timed updates of 10 envs x 512 steps"
            print(f"\nPPO training, fast preset, CrossTrack ({what}; {os.cpu_count()} CPUs): env steps/s")
            print(f"{'':48s} {'steps/s':>10s} {'vs SB3':>8s}")
            for name, rate, detail in rates:
                print(f"{name:48s} {rate:10.0f} {rate / sb3:7.2f}x   {detail}")
    if not args.no_eval:
        evaluation = eval_rates(args.fmu, args.smoke)
        python_loop = evaluation[-1][1]
        print("\nEvaluation on the same scenarios (validation split, random-calm), closed-loop steps per second")
        print(f"{'':56s} {'steps/s':>10s} {'us/step':>9s} {'vs Python':>15s}")
        for name, rate in evaluation:
            print(f"{name:56s} {rate:10.0f} {1e6 / rate:9.2f} {rate / python_loop:14.1f}x")


if __name__ == "__main__":
    main()

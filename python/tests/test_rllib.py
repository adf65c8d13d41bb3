"""RLlib's PPO on the FMU environments: a short run on a local 2-CPU Ray with two env runners (fractional CPUs), the
run folder, the export against RLlib's own deterministic action, the exported policy in closed loop, resuming,
an env runner killed in the middle of training, and an FMU that refuses its set-up."""

import contextlib
import csv
import json
import os
import re
import shutil
import signal
import threading
import time
from pathlib import Path

import numpy as np
import pytest

from auv_fmu_gym import suite
from auv_fmu_gym.cli import main
from auv_fmu_gym.export.policy import NumpyPolicy
from auv_fmu_gym.fmu import load_model
from auv_fmu_gym.training.presets import load_preset
from auv_fmu_gym.training.rllib import (
    CHECKPOINT,
    export_module,
    load_checkpoint,
    load_filter,
    ray_node,
    runner_layout,
    train_rllib,
)
from auv_fmu_gym.training.run import validation_spec

# RLlib training on a local Ray (100 s in all, measured): make test's, not make check's
pytestmark = pytest.mark.slow


def deterministic_action(module, obs_filter, obs: np.ndarray) -> np.ndarray:
    """RLlib's deterministic action for raw observations: RLlib's filter (`load_filter`, or None), the module's
    inference pass, the action distribution's deterministic sample (the mean), clipped to the action box as the
    env runner clips (`clip_actions=True`)."""
    import torch

    x = np.asarray(obs)
    if obs_filter is not None:
        x = np.stack([obs_filter(row, update=False) for row in x])
    with torch.no_grad():
        out = module.forward_inference({"obs": torch.as_tensor(x, dtype=torch.float32)})
        dist = module.get_inference_action_dist_cls().from_logits(out["action_dist_inputs"])
        action = dist.to_deterministic().sample().numpy().astype(np.float64)
    return np.clip(action, module.action_space.low, module.action_space.high)


# 4 envs on 2 runners, 128 steps each: 512-step updates; a validation pass every 1024 steps on 2 scenarios.
TINY = """
version = 2
[tiny]
description = "RLlib smoke test"
n_envs = 4
[tiny.validation]
conditions = ["random-calm"]
freq = 1024
limit = 2
score = "tracking"
[tiny.timesteps]
PathFollowing = 2048
CrossTrack = 2048
VerticalTrack = 2048
[tiny.ppo]
learning_rate = 3e-4
n_steps = 128
batch_size = 256
n_epochs = 2
gamma = 0.99
[tiny.policy]
pi = [16, 16]
vf = [16, 16]
activation = "tanh"
log_std_init = -0.5
[tiny.normalize]
obs = true
reward = true
[tiny.env]
path = "random"
current = "training"
n_waypoints = 3
max_steps = 200
reward = "metres"
"""


@pytest.fixture(scope="module")
def preset(tmp_path_factory):
    path = tmp_path_factory.mktemp("config") / "ppo.toml"
    path.write_text(TINY)
    return load_preset("tiny", path)


@pytest.fixture(scope="module")
def run(local_ray, preset, fmu_path, tmp_path_factory):
    out = tmp_path_factory.mktemp("rllib") / "CrossTrack-tiny-rllib-seed0"
    reports = []
    summary = train_rllib(
        "CrossTrack", preset, out, fmu_path, env_runners=2, progress=False, report=lambda f, c: reports.append(f)
    )
    return out, summary, reports


def read_csv(path: Path) -> list[dict]:
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def test_the_layout_spreads_n_envs_over_the_runners():
    assert runner_layout(10, 2) == (5, 10)
    assert runner_layout(10, 3) == (4, 12)  # rounded up: every runner steps as many envs
    assert runner_layout(10, 0) == (10, 10)  # the driver samples
    with pytest.raises(ValueError, match="env-runners"):
        runner_layout(10, -1)


def test_the_run_folder_is_the_sb3_one(run):
    out, summary, reports = run
    document = json.loads((out / "run.json").read_text())
    assert document == summary
    assert document["backend"] == "rllib" and document["env_runners"] == 2 and document["n_envs"] == 4
    assert document["timesteps"] >= 2048
    progress = read_csv(out / "progress.csv")
    steps = [int(r["time/total_timesteps"]) for r in progress]
    assert steps == sorted(steps) and steps[0] == 512 and steps[-1] == document["timesteps"]
    scored = [r for r in progress if r["validation/score"]]
    assert [int(r["time/total_timesteps"]) for r in scored] == [1024, 2048]
    validation = read_csv(out / "validation.csv")
    assert [int(r["timesteps"]) for r in validation] == [1024, 2048]
    assert [float(r["score"]) for r in validation] == [float(r["validation/score"]) for r in scored]
    assert document["validation_score"] == max(float(r["score"]) for r in validation)
    assert [r["timesteps"] for r in reports] == [1024, 2048]
    assert all(r["rms_e"] > 0 for r in reports)
    # episodes of 200 steps finished: the env runners' monitor files and the episode return RLlib logged
    monitors = list((out / "monitor").glob("*.monitor.csv"))
    assert len(monitors) == 4
    # each env runner built its own two environments, in its own process (the driver's probe env writes none)
    owners = {
        re.fullmatch(r"runner(\d+)-node([0-9a-f]{8})-pid(\d+)-env\d+\.monitor\.csv", p.name).groups() for p in monitors
    }
    assert {w for w, _, _ in owners} == {"1", "2"} and len({pid for _, _, pid in owners}) == 2
    assert str(os.getpid()) not in {pid for _, _, pid in owners}
    assert {node for _, node, _ in owners} == {ray_node()}  # one local node
    assert sum(len(p.read_text().splitlines()) - 2 for p in monitors) >= 4
    assert any(r["rollout/ep_rew_mean"] for r in progress)
    assert int(progress[-1]["fault_tolerance/healthy_env_runners"]) == 2
    assert list(out.glob("RLlib_0/events.out.tfevents.*"))
    for folder in ("best_checkpoint", "final_checkpoint", f"{CHECKPOINT}/algorithm"):
        assert (out / folder / "rllib_checkpoint.json").is_file()
    assert json.loads((out / CHECKPOINT / "state.json").read_text())["num_timesteps"] == document["timesteps"]
    assert not list(out.glob("*.new")) and not list(out.glob("*.old")) and not (out / "candidate_checkpoint").exists()


def test_export_matches_rllibs_deterministic_action(run, fmu_path, tmp_path):
    out, _, _ = run
    assert main(["--fmu", fmu_path, "export", str(out), str(tmp_path / "ct"), "--format", "both"]) == 0
    policy = NumpyPolicy.load(tmp_path / "ct.json")
    assert policy.document["metadata"]["backend"] == "rllib"
    assert policy.document["observation"]["normalization"] is not None
    module, normalization = load_checkpoint(out / "best_checkpoint")
    obs_filter = load_filter(out / "best_checkpoint", module.observation_space)
    rng = np.random.default_rng(1)
    mean, std = np.array(normalization["mean"]), np.sqrt(normalization["var"])
    # around the observations the runs saw, out to 4 standard deviations (some beyond the filter's clip)
    obs = (mean + std * rng.normal(0.0, 1.5, (4000, len(mean)))).astype(np.float32)
    expected = deterministic_action(module, obs_filter, obs)
    np.testing.assert_allclose(policy.action(obs), expected, rtol=0, atol=1e-6)
    assert np.ptp(expected) > 1e-2  # a policy that answers, not a constant
    import onnxruntime

    session = onnxruntime.InferenceSession(str(tmp_path / "ct.onnx"))
    (name,) = [i.name for i in session.get_inputs()]
    onnx_inputs = session.run(None, {name: obs})[0]  # float32 in: the default precision of `export`
    np.testing.assert_allclose(onnx_inputs, policy.inputs(obs), rtol=0, atol=1e-6)


def test_the_exported_policy_flies_as_it_was_scored(run, fmu_path, preset, tmp_path):
    """The runtime flies the exported best checkpoint on the validation scenarios: the score the run recorded."""
    from auv_fmu_gym.export.policy import save
    from auv_fmu_gym.training.run import validation_score

    out, summary, _ = run
    module, normalization = load_checkpoint(out / "best_checkpoint")
    save(export_module(module, normalization, "CrossTrack", load_model(fmu_path).description), tmp_path / "p.json")
    rows = suite.fly_suite(
        [validation_spec("CrossTrack", tmp_path / "p.json")],
        split="validation",
        conditions=["random-calm"],
        limit=2,
        fmu=fmu_path,
        threads=2,
    )["rows"]
    assert all(r["error"] is None and r["steps"] > 100 for r in rows)
    assert validation_score("CrossTrack", rows, "tracking") == summary["validation_score"]


def test_resume_continues_the_checkpoint(run, preset, fmu_path, tmp_path):
    out, summary, _ = run
    copy = tmp_path / "resumed"
    shutil.copytree(out, copy)
    resumed = train_rllib(
        "CrossTrack", preset, copy, fmu_path, timesteps=3072, env_runners=2, progress=False, folder="resume"
    )
    assert resumed["resumed_from"] == summary["timesteps"] and resumed["timesteps"] >= 3072
    steps = [int(r["time/total_timesteps"]) for r in read_csv(copy / "progress.csv")]
    assert steps[0] == summary["timesteps"] + 512
    assert (copy / f"progress.before-{summary['timesteps']}.csv").is_file()
    assert [int(r["timesteps"]) for r in read_csv(copy / "validation.csv")] == [1024, 2048, 3072]
    with pytest.raises(ValueError, match="nothing to resume"):
        train_rllib("CrossTrack", preset, copy, fmu_path, timesteps=3072, progress=False, folder="resume")


def test_a_linear_learning_rate_resumes_where_it_stopped(local_ray, preset, fmu_path, tmp_path):
    """RLlib's schedule counts its own lifetime steps: they must come back with the checkpoint, or a resumed run
    would start its learning rate again from the top. A run stopped at 1024 steps and resumed to 2048 updates with
    the learning rates of a run that went to 2048 at once (as SB3's schedule does: progress over the whole budget)."""
    linear = dict(preset, lr_schedule="linear")
    straight, cut = tmp_path / "straight", tmp_path / "cut"
    train_rllib("CrossTrack", linear, straight, fmu_path, timesteps=2048, env_runners=2, progress=False)
    train_rllib("CrossTrack", linear, cut, fmu_path, timesteps=1024, env_runners=2, progress=False)
    train_rllib("CrossTrack", linear, cut, fmu_path, timesteps=2048, env_runners=2, progress=False, folder="resume")

    def rates(folder: Path) -> dict[int, float]:
        rows = read_csv(folder / "progress.csv")
        return {int(r["time/total_timesteps"]): float(r["train/learning_rate"]) for r in rows}

    expected = rates(straight)
    assert sorted(expected) == [512, 1024, 1536, 2048]
    assert expected[512] > expected[1024] > expected[1536] > expected[2048] >= 0.0  # it does decay
    assert rates(cut) == pytest.approx({k: expected[k] for k in (1536, 2048)}, rel=1e-9)


def ray_processes(title: bytes) -> list[int]:
    """This test process's descendants whose title starts with `title` (Ray titles its actor processes
    ray::CLASS; a local Ray's workers are children of its raylet, a child of the process that started it), so
    that another Ray on the machine is left alone."""

    def parent(pid: int) -> int:
        return int(Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[1])

    pids = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            if not Path(f"/proc/{entry}/cmdline").read_bytes().startswith(title):
                continue
            pid = int(entry)
            while pid > 1 and pid != os.getpid():
                pid = parent(pid)
        except (OSError, ValueError, IndexError):
            continue
        if pid == os.getpid():
            pids.append(int(entry))
    return pids


@contextlib.contextmanager
def kill_once(title: bytes, when, timeout: float = 240.0):
    """Runs the block while a thread SIGKILLs the first process titled `title` (`ray_processes`) once `when()`
    holds; yields the list of the killed process ids (empty if nothing was killed)."""
    killed: list[int] = []
    stop = threading.Event()

    def watch():
        deadline = time.monotonic() + timeout
        while not stop.is_set() and not killed and time.monotonic() < deadline:
            if when():
                pids = ray_processes(title)
                if pids:
                    os.kill(pids[0], signal.SIGKILL)
                    killed.append(pids[0])
            time.sleep(0.05)

    thread = threading.Thread(target=watch)
    thread.start()
    try:
        yield killed
    finally:
        stop.set()
        thread.join()


def test_a_killed_env_runner_is_replaced_and_training_goes_on(local_ray, preset, fmu_path, tmp_path):
    out = tmp_path / "killed"

    def after_the_first_update() -> bool:
        progress = out / "progress.csv"
        return progress.is_file() and len(progress.read_text().splitlines()) >= 2

    with kill_once(b"ray::SingleAgentEnvRunner", after_the_first_update) as killed:
        summary = train_rllib("CrossTrack", preset, out, fmu_path, timesteps=4096, env_runners=2, progress=False)
    assert killed, "no env runner was found to kill"
    assert summary["timesteps"] >= 4096
    progress = read_csv(out / "progress.csv")
    assert max(int(r["fault_tolerance/env_runner_restarts"] or 0) for r in progress) >= 1
    assert int(progress[-1]["fault_tolerance/healthy_env_runners"]) == 2
    assert "out of service" in (out / "env_runners.log").read_text()  # RLlib's word on the lost runner, kept
    # everything written is whole: the run, the logs and both checkpoints export
    assert json.loads((out / "run.json").read_text())["timesteps"] == summary["timesteps"]
    assert [int(r["timesteps"]) for r in read_csv(out / "validation.csv")] == [1024, 2048, 3072, 4096]
    description = load_model(fmu_path).description
    for folder in ("best_checkpoint", "final_checkpoint"):
        NumpyPolicy(export_module(*load_checkpoint(out / folder), "CrossTrack", description))


def test_an_fmu_that_refuses_its_set_up_says_why(local_ray, preset, fmu_path, tmp_path, capsys):
    bad = dict(preset, env=dict(preset["env"], parameters={"internal_step": 5.0}))
    with pytest.raises(RuntimeError, match=r"internal_step = 5 refused: above its maximum 0\.1"):
        train_rllib("CrossTrack", bad, tmp_path / "bad", fmu_path, timesteps=512, progress=False)
    config = tmp_path / "bad.toml"
    config.write_text(TINY.replace('reward = "metres"', 'reward = "metres"\nparameters = { internal_step = 5.0 }'))
    capsys.readouterr()
    argv = ["train", "ct", "--backend", "rllib", "--preset", "tiny", "--config", str(config), "--no-progress"]
    assert main(["--fmu", fmu_path, *argv, "--out", str(tmp_path / "cli")]) == 1
    (line,) = capsys.readouterr().err.strip().splitlines()
    assert "internal_step = 5 refused" in line


def test_the_cli_refuses_what_rllib_runs_do_not_take(fmu_path, capsys):
    cases = [
        (["train", "ct", "--env-runners", "2"], "--env-runners is for --backend rllib"),
        (["train", "ct", "--backend", "rllib", "--seeds", "0-1"], "one agent and seed per command"),
        (["train", "ct", "--backend", "rllib", "--jobs", "2"], "--jobs is for several SB3 trainings"),
    ]
    for argv, message in cases:
        assert main(["--fmu", fmu_path, *argv]) == 2
        assert message in capsys.readouterr().err


def test_the_learning_curve_of_an_rllib_run(run, tmp_path):
    """`plot --run` reads the env runners' monitor files of an RLlib run (merged in time order)."""
    from stable_baselines3.common.monitor import load_results

    from auv_fmu_gym.evaluation.plot import reward_figure

    out, _, _ = run
    episodes = load_results(str(out / "monitor"))
    assert len(episodes) >= 4 and (episodes["l"] <= 200).all()
    figure = reward_figure(out, tmp_path)
    assert figure.is_file() and figure.stat().st_size > 10_000


def test_what_the_env_runners_receive_is_paths_and_numbers(preset, fmu_path):
    """The algorithm config shipped to the env runners pickles (nothing FMI-related in it: ctypes handles do
    not pickle) and carries the FMU as an absolute path."""
    import cloudpickle

    from auv_fmu_gym.training.rllib import ppo_config

    config = ppo_config("CrossTrack", preset, fmu_path, 0, 2)
    assert len(cloudpickle.dumps(config)) < 200_000
    env = config.env_config["env"]
    assert Path(env["fmu"]).is_absolute() and Path(env["fmu"]).is_file()
    assert config.env_config["agent"] == "CrossTrack" and config.num_envs_per_env_runner == 2
    assert config.train_batch_size_per_learner == 512 and config.minibatch_size == 256 and config.num_epochs == 2


def test_an_env_runner_whose_fmu_fails_reports_the_fmus_message(local_ray, preset, fmu_path, tmp_path):
    """The env runners alone fail (their FMU path does not exist; the driver's is fine): the build fails with the
    runner's own message, and RLlib's log lines about it are kept beside the run."""
    from auv_fmu_gym.training.rllib import EnvRunnerErrors, build_algo, ppo_config, register

    register()
    config = ppo_config("CrossTrack", preset, fmu_path, 0, 1)
    config.env_config["env"]["fmu"] = str(tmp_path / "gone.fmu")
    log = tmp_path / "env_runners.log"
    with pytest.raises(RuntimeError, match=r"an env runner failed: FileNotFoundError: FMU not found: .*gone\.fmu"):
        with EnvRunnerErrors(log):
            build_algo(config, tmp_path / "trainable")
    assert "gone.fmu" in log.read_text()


def test_native_env_runners_train_as_the_fmpy_ones(local_ray, preset, fmu_path, tmp_path):
    """vector = "native": an env runner's environments are one native batch (autoreset in the next step, as RLlib
    expects; each environment with its own Monitor, NormalizeReward and ClipReward). Sampling in the driver from
    one seed, the run is the FMPy run: the same episodes in the monitor files, the same validation scores and the
    same module weights, bitwise."""
    import torch

    runs = {}
    for vector in ("fmpy", "native"):
        out = tmp_path / vector
        train_rllib(
            "CrossTrack", dict(preset, vector=vector), out, fmu_path, timesteps=1024, env_runners=0, progress=False
        )
        runs[vector] = out

    def episodes(out: Path) -> list[list[str]]:
        rows = []
        for path in sorted((out / "monitor").glob("*.monitor.csv"), key=lambda p: int(p.name.split("-env")[1][:-12])):
            rows += [[r["r"], r["l"], r["is_success"]] for r in csv.DictReader(path.read_text().splitlines()[1:])]
        return rows

    fmpy, native = episodes(runs["fmpy"]), episodes(runs["native"])
    assert len(fmpy) >= 4 and fmpy == native  # one 200-step episode per env in 256 steps each
    scores = [[r["timesteps"], r["score"]] for r in read_csv(runs["fmpy"] / "validation.csv")]
    assert scores == [[r["timesteps"], r["score"]] for r in read_csv(runs["native"] / "validation.csv")]
    weights = [load_checkpoint(runs[v] / "final_checkpoint")[0].state_dict() for v in ("fmpy", "native")]
    assert weights[0].keys() == weights[1].keys()
    assert all(torch.equal(torch.as_tensor(weights[0][k]), torch.as_tensor(weights[1][k])) for k in weights[0])


def test_the_collision_avoidance_agent_trains_on_rllib(local_ray, fmu_path, tmp_path):
    """PathColav on RLlib (native env runners, a mix of levels): its validation flies the colav suite and scores
    success, the export observes obs_colav and drives both fins, and the runtime flies it as it was scored; a
    curriculum is the sb3 backend's and is refused here in one line."""
    text = TINY.replace('conditions = ["random-calm"]', 'conditions = ["advanced"]').replace(
        'score = "tracking"', 'score = "success"'
    )
    text = text.replace("CrossTrack = 2048", "CrossTrack = 2048\nPathColav = 2048")
    text = text[: text.index("[tiny.env]")] + '[tiny.env]\nlevel = ["intermediate", "advanced"]\nmax_steps = 300\n'
    path = tmp_path / "ppo.toml"
    path.write_text(text)
    preset = dict(load_preset("tiny", path), vector="native")
    out = tmp_path / "colav"
    summary = train_rllib("PathColav", preset, out, fmu_path, timesteps=1024, env_runners=0, progress=False)
    assert summary["validation"]["suite"] == "colav" and "success rate" in summary["validation"]["score"]
    assert main(["--fmu", fmu_path, "export", str(out), str(tmp_path / "colav.json")]) == 0
    policy = NumpyPolicy.load(tmp_path / "colav.json")
    assert policy.observation_variables == [f"obs_colav[{k}]" for k in range(1, 79)]
    assert policy.action_variables == ["delta_r", "delta_s"]
    rows = suite.fly_suite(
        [validation_spec("PathColav", tmp_path / "colav.json")],
        suite="colav",
        split="validation",
        conditions=["advanced"],
        limit=2,
        fmu=fmu_path,
        threads=2,
    )["rows"]
    from auv_fmu_gym.training.run import validation_score

    assert validation_score("PathColav", rows, "success") == summary["validation_score"]
    staged = dict(preset, curriculum={"levels": ["beginner"], "timesteps": [1024]})
    with pytest.raises(ValueError, match="curriculum, which the sb3 backend runs"):
        train_rllib("PathColav", staged, tmp_path / "staged", fmu_path, env_runners=0, progress=False)

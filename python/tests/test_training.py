"""A short PPO run through the CLI, the export round trip (numpy == SB3 predict), evaluation and the CLI's errors."""

import csv
import json

import numpy as np
import pytest
from stable_baselines3.common.vec_env import VecNormalize

from auv_fmu_gym.cli import main
from auv_fmu_gym.export.policy import NumpyPolicy
from auv_fmu_gym.training.sb3 import export_policy, load_run, make_vec_env

TINY = """
version = 2
[tiny]
description = "smoke test"
n_envs = 2
[tiny.validation]
conditions = ["random-gauss-markov"]
freq = 256
limit = 2
[tiny.timesteps]
PathFollowing = 512
CrossTrack = 512
VerticalTrack = 512
[tiny.ppo]
learning_rate = 3e-4
n_steps = 128
batch_size = 64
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
"""


@pytest.fixture(scope="module")
def trained(tmp_path_factory, fmu_path):
    """A short PPO run of the cross-track agent through `auv-fmu-gym train`."""
    folder = tmp_path_factory.mktemp("run")
    config = folder / "tiny.toml"
    config.write_text(TINY)
    code = main(
        [
            "--fmu",
            fmu_path,
            "train",
            "ct",
            "--preset",
            "tiny",
            "--config",
            str(config),
            "--out",
            str(folder / "ct"),
            "--no-progress",
        ]
    )
    assert code == 0
    return folder / "ct"


def test_train_writes_models_logs_and_statistics(trained):
    for name in (
        "best_model.zip",
        "best_vecnormalize.pkl",
        "final_model.zip",
        "final_vecnormalize.pkl",
        "monitor.csv",
        "progress.csv",
        "validation.csv",
        "run.json",
    ):
        assert (trained / name).is_file(), name
    assert list(trained.glob("events.out.tfevents.*"))
    run = json.loads((trained / "run.json").read_text())
    assert run["timesteps"] >= 512 and run["agent"] == "CrossTrack" and run["fps"] > 0
    # Selection on the validation split: every 256 steps and at the end; the best pass is the kept model.
    v = run["validation"]
    assert v["split"] == "validation" and v["conditions"] == ["random-gauss-markov"] and v["passes"] == 2
    with open(trained / "validation.csv") as f:
        passes = list(csv.DictReader(f))
    assert [int(p["timesteps"]) for p in passes] == [256, 512]
    scores = [float(p["score"]) for p in passes]
    assert run["validation_score"] == max(scores) < 0
    assert v["best_timesteps"] == int(passes[scores.index(max(scores))]["timesteps"])
    with open(trained / "progress.csv") as f:
        progress = list(csv.DictReader(f))
    logged = [float(r["validation/score"]) for r in progress if r.get("validation/score")]
    assert logged and all(x in scores for x in logged)


def _random_observations(n, dim, rng):
    # in the observation box, plus some outside it to exercise the normalization's clipping
    return np.concatenate([rng.uniform(-1, 1, (n, dim)), rng.normal(0, 5, (n // 4, dim))]).astype(np.float32)


def test_export_round_trip_matches_sb3_predict(trained, tmp_path, fmu_path, model):
    out = tmp_path / "ct.json"
    assert main(["--fmu", fmu_path, "export", str(trained), str(out)]) == 0
    policy = NumpyPolicy.load(out)
    document = json.loads(out.read_text())
    assert document["observation"]["variables"] == model.names("obs_ct")
    assert document["action"]["variables"] == ["delta_r"]
    assert document["observation"]["normalization"] is not None
    # The run's provenance travels with the policy: the commit, the FMU it trained on, the libraries.
    run = json.loads((trained / "run.json").read_text())
    assert document["metadata"]["provenance"] == run["provenance"]
    assert document["metadata"]["provenance"]["fmu"]["guid"] == document["fmu"]["guid"]
    assert document["metadata"]["seed"] == run["seed"] and document["metadata"]["timesteps"] == run["timesteps"]
    sb3, vec_normalize = load_run(trained, "best")
    obs = _random_observations(2000, 16, np.random.default_rng(0))
    expected, _ = sb3.predict(vec_normalize.normalize_obs(obs), deterministic=True)
    np.testing.assert_allclose(policy.action(obs), expected, rtol=0, atol=1e-6)
    assert np.abs(expected).max() > 0  # not a degenerate all-zero policy


def test_export_round_trip_end_to_end_without_normalization(tiny_e2e_model, model):
    sb3 = tiny_e2e_model
    policy = NumpyPolicy(export_policy(sb3, "PathFollowing", model.description))
    obs = _random_observations(2000, 11, np.random.default_rng(1))
    expected, _ = sb3.predict(obs, deterministic=True)
    got = policy.action(obs)
    np.testing.assert_allclose(got, expected, rtol=0, atol=1e-6)
    assert got.min() >= -1.0 and got.max() <= 1.0
    inputs = policy.inputs(obs[:1])[0]
    assert inputs[0] == pytest.approx((got[0, 0] + 1) / 2), "thrust n = (a + 1) / 2"
    assert inputs[1] == pytest.approx(got[0, 1] * np.pi / 6)
    assert policy.document["version"] == 2 and policy.document["action"]["offset"] == [0.5, 0.0, 0.0]


def test_vec_normalize_of_export_is_float64_with_clip(trained):
    _, vec_normalize = load_run(trained, "best")
    assert isinstance(vec_normalize, VecNormalize)
    assert vec_normalize.clip_obs == 10.0 and vec_normalize.epsilon == 1e-8


def test_eval_and_plot_through_the_cli(trained, tmp_path, fmu_path):
    """A training folder as an agent: exported in memory (python backend) or to a temporary file (runtime)."""
    docs = {}
    for backend in ("python", "runtime"):
        docs[backend] = tmp_path / f"eval-{backend}.json"
        code = main(
            [
                "--fmu",
                fmu_path,
                "eval",
                "--controller",
                "pid",
                "--controller",
                f"ct={trained}",
                "--condition",
                "test-path-calm",
                "--backend",
                backend,
                "--json",
                str(docs[backend]),
                "--markdown",
                str(tmp_path / "eval.md"),
            ]
        )
        assert code == 0
    document = json.loads(docs["python"].read_text())
    rows = document["rows"]
    assert [r["controller"] for r in rows] == ["pid", "ct"]
    assert document["controllers"][1]["files"] == [str(trained)]
    assert document["controllers"][1]["description"] == "CrossTrack agent + PI surge + PID elevator"
    pid = rows[0]
    assert pid["completed"] and pid["rms_e"] < 1.0 and pid["rms_h"] < 1.0
    runtime = json.loads(docs["runtime"].read_text())
    assert runtime["controllers"] == document["controllers"]
    for a, b in zip(rows, runtime["rows"], strict=True):
        assert a["steps"] == b["steps"] and a["rms_e"] == pytest.approx(b["rms_e"], rel=1e-6)
    assert "| pid | test-path-calm | 1 | 100% |" in (tmp_path / "eval.md").read_text()
    code = main(
        [
            "--fmu",
            fmu_path,
            "plot",
            "--controller",
            "pid",
            "--condition",
            "test-path-calm",
            "--run",
            str(trained),
            "--eval",
            str(docs["python"]),
            "--out",
            str(tmp_path / "fig"),
        ]
    )
    assert code == 0
    names = sorted(p.name for p in (tmp_path / "fig").glob("*.png"))
    assert names == [
        "ct_reward.png",
        "eval_test-path-calm.png",
        "test-path-calm_3d.png",
        "test-path-calm_controls.png",
        "test-path-calm_errors.png",
        "test-path-calm_velocities.png",
    ]


def test_cli_errors_are_one_line_and_nonzero(capsys, fmu_path, tmp_path):
    assert main(["--fmu", fmu_path, "train", "ct", "--preset", "nope"]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("auv-fmu-gym train: error:") and "no preset 'nope'" in err and "\n" not in err
    for steps in ("0", "-5"):
        assert main(["--fmu", fmu_path, "train", "ct", "--timesteps", steps, "--out", str(tmp_path / "t")]) == 2
        assert f"--timesteps {steps}: give at least 1" in capsys.readouterr().err
    unevaluated = tmp_path / "unevaluated"
    unevaluated.mkdir()
    assert main(["--fmu", fmu_path, "export", str(unevaluated), str(tmp_path / "x.json"), "--agent", "ct"]) == 2
    assert "export --which final" in capsys.readouterr().err
    assert main(["--fmu", str(tmp_path / "missing.fmu"), "eval", "--controller", "pid"]) == 2
    assert "FMU not found" in capsys.readouterr().err
    with pytest.raises(SystemExit) as exit_info:
        main(["train", "nosuchagent"])
    assert exit_info.value.code == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "unknown agent 'nosuchagent'" in err
    with pytest.raises(SystemExit) as exit_info:
        main(["eval"])
    assert exit_info.value.code == 2
    assert "--controller" in capsys.readouterr().err
    bad = tmp_path / "bad.json"
    bad.write_text('{"format": "something else"}')
    assert main(["--fmu", fmu_path, "eval", "--controller", f"ct={bad}"]) == 2
    assert "not an auv-fmu-policy or auv-fmu-control-law file" in capsys.readouterr().err
    folder = tmp_path / "run"
    folder.mkdir()
    assert main(["--fmu", fmu_path, "eval", "--controller", f"ct={folder}"]) == 2
    assert "without run.json" in capsys.readouterr().err


def test_presets_of_the_versioned_config():
    from auv_fmu_gym.training.presets import load_preset

    paper = load_preset("paper")
    fast = load_preset("fast")
    assert fast["n_envs"] == 10 and fast["env"]["current"] == "training"
    assert fast["validation"]["conditions"] == ["random-gauss-markov"]
    assert paper["validation"]["conditions"] == ["random-calm"], "the paper trained in calm water"
    # Stable Baselines 2's PPO2, which the paper used, clipped the value function with the policy's clip range
    # (cliprange_vf=None) and halved its squared error inside the loss.
    assert paper["ppo"]["clip_range_vf"] == paper["ppo"]["clip_range"] == 0.2
    assert paper["ppo"]["vf_coef"] == 0.25
    assert paper["n_envs"] == 10 and paper["env"]["current"] == "none" and paper["env"]["min_reward"] == -500
    assert {
        k: paper["ppo"][k] for k in ("n_steps", "n_epochs", "batch_size", "learning_rate", "gamma", "gae_lambda")
    } == {"n_steps": 6144, "n_epochs": 4, "batch_size": 1024, "learning_rate": 5e-5, "gamma": 0.999, "gae_lambda": 0.95}
    assert paper["timesteps"]["PathFollowing"] == 30_000_000
    fast = load_preset("fast")
    assert fast["env"]["current"] == "training" and fast["normalize"] == {"obs": True, "reward": True}
    metres = load_preset("metres")
    assert metres["env"]["reward"] == "metres" and metres["validation"]["score"] == "tracking"
    assert {k: v for k, v in metres["ppo"].items()} == fast["ppo"], "metres is fast with another reward"
    assert "reward" not in paper["env"] and "score" not in paper["validation"], "the paper's reward and selection"


def test_validation_scores():
    from auv_fmu_gym.training.run import validation_score

    rows = [
        {"rms_e": 0.5, "rms_h": 0.25, "ct_return": -2.0, "error": None},
        {"rms_e": 1.5, "rms_h": 0.75, "ct_return": -4.0, "error": None},
    ]
    assert validation_score("CrossTrack", rows) == -3.0
    assert validation_score("CrossTrack", rows, "tracking") == -1.0
    assert validation_score("VerticalTrack", rows, "tracking") == -0.5
    assert validation_score("PathFollowing", rows, "tracking") == -1.5
    refused = [*rows, {"rms_e": None, "rms_h": None, "ct_return": None, "error": "fmi2DoStep failed"}]
    assert validation_score("CrossTrack", refused, "tracking") == -np.inf
    with pytest.raises(ValueError, match="return, tracking"):
        validation_score("CrossTrack", rows, "rms")


def test_validation_spec_flies_a_co_training_partner_in_the_pair():
    from pathlib import Path

    from auv_fmu_gym.training.run import validation_spec

    policy = Path("runs/x/validation_policy.json")
    assert validation_spec("VerticalTrack", policy) == "agent=runs/x/validation_policy.json"
    assert validation_spec("VerticalTrack", policy, "ct.json") == "pair=ct.json+runs/x/validation_policy.json"
    assert validation_spec("CrossTrack", policy, "vt.json") == "pair=runs/x/validation_policy.json+vt.json"
    # a residual on the avoidance rule flies with the rule's file, and without one is refused at the start
    assert validation_spec("ResidualColav", policy, avoidance="rule.json") == "agent=rule.json+" + str(policy)
    with pytest.raises(ValueError, match="corrects the avoidance rule"):
        validation_spec("ResidualColav", policy)


@pytest.mark.slow  # four training processes (40 s): make test's, not make check's
def test_several_trainings_run_as_separate_processes(tmp_path, fmu_path, monkeypatch, capsys):
    """`train ct vt --seeds 0-1 --jobs 2`: four processes, two at a time, each writing its own run folder."""
    config = tmp_path / "tiny.toml"
    config.write_text(TINY)
    monkeypatch.chdir(tmp_path)
    argv = ["--fmu", fmu_path, "train", "ct", "vt", "--preset", "tiny", "--config", str(config)]
    code = main([*argv, "--seeds", "0-1", "--jobs", "2", "--timesteps", "256", "--no-progress"])
    out = capsys.readouterr().out
    assert code == 0, out
    for agent in ("CrossTrack", "VerticalTrack"):
        for seed in (0, 1):
            run = json.loads((tmp_path / "runs" / f"{agent}-tiny-seed{seed}" / "run.json").read_text())
            assert run["agent"] == agent and run["seed"] == seed and run["timesteps"] == 256
    assert "4 trainings" in out and out.count("done in") == 4
    # Several runs cannot share one --out folder; bad seed ranges are one-line errors.
    assert main([*argv, "--seeds", "0-1", "--out", "x"]) == 2
    assert "--out names one run's folder" in capsys.readouterr().err
    assert main([*argv, "--seeds", "3-1"]) == 2
    assert "expected seeds such as" in capsys.readouterr().err


def test_a_used_run_folder_is_refused_overwritten_or_resumed(tmp_path, fmu_path, capsys):
    """No stale weights: a second run into a used folder is refused; --overwrite empties it; --resume continues
    from the last checkpoint (model, optimizer, normalization, step count, validation state, random states)."""
    config = tmp_path / "tiny.toml"
    config.write_text(TINY)
    out = tmp_path / "run"
    base = ["--fmu", fmu_path, "train", "ct", "--preset", "tiny", "--config", str(config), "--out", str(out)]
    assert main([*base, "--timesteps", "256", "--no-progress"]) == 0
    first = json.loads((out / "run.json").read_text())
    state = json.loads((out / "checkpoint" / "state.json").read_text())
    assert state["num_timesteps"] == 256 and state["validation"]["passes"] == 1
    capsys.readouterr()

    assert main([*base, "--seed", "5", "--timesteps", "256", "--no-progress"]) == 2
    assert "is not empty: pass --overwrite" in capsys.readouterr().err

    assert main([*base, "--resume", "--timesteps", "512", "--no-progress"]) == 0
    resumed = json.loads((out / "run.json").read_text())
    assert resumed["timesteps"] == 512 and resumed["resumed_from"] == 256 and resumed["seed"] == first["seed"]
    assert resumed["validation"]["passes"] == 2, "the pass at 256 is kept, one more at 512"
    with open(out / "validation.csv") as f:
        assert [int(r["timesteps"]) for r in csv.DictReader(f)] == [256, 512]
    assert (out / "progress.before-256.csv").is_file() and (out / "monitor.before-256.csv").is_file()
    assert json.loads((out / "checkpoint" / "state.json").read_text())["num_timesteps"] == 512
    assert main([*base, "--resume", "--timesteps", "512", "--no-progress"]) == 2
    assert "nothing to resume" in capsys.readouterr().err
    # Stopped after its last checkpoint but before it finished (a sweep trial killed there): the resume trains
    # nothing and finishes the run, so the run is complete, not in error.
    (out / "run.json").unlink()
    (out / "final_model.zip").unlink()
    assert main([*base, "--resume", "--timesteps", "512", "--no-progress"]) == 0
    finished = json.loads((out / "run.json").read_text())
    assert finished["timesteps"] == 512 and finished["resumed_from"] == 512 and (out / "final_model.zip").is_file()
    assert finished["validation"]["passes"] == 2 and finished["validation_score"] == resumed["validation_score"]
    with open(out / "validation.csv") as f:
        assert [int(r["timesteps"]) for r in csv.DictReader(f)] == [256, 512], "no pass twice"
    assert main([*base, "--resume", "--timesteps", "256", "--no-progress"]) == 2
    assert "nothing to resume" in capsys.readouterr().err, "a checkpoint past the budget is refused"

    assert main([*base, "--overwrite", "--seed", "5", "--timesteps", "256", "--no-progress"]) == 0
    again = json.loads((out / "run.json").read_text())
    assert again["seed"] == 5 and again["timesteps"] == 256 and again["resumed_from"] is None
    assert not (out / "progress.before-256.csv").exists(), "nothing of the earlier run survives"
    assert again["provenance"]["fmu"]["guid"] and len(again["provenance"]["fmu"]["sha256"]) == 64
    assert again["provenance"]["versions"]["stable-baselines3"] and again["provenance"]["command"]

    other = tmp_path / "notes"
    other.mkdir()
    (other / "thesis.tex").write_text("keep me")
    assert main([*base[:-1], str(other), "--overwrite", "--timesteps", "256", "--no-progress"]) == 2
    assert "holds no training run" in capsys.readouterr().err and (other / "thesis.tex").is_file()


def test_unknown_preset_keys_are_refused_with_a_suggestion(tmp_path):
    from auv_fmu_gym.training.presets import load_preset

    for text, expected in (
        (TINY.replace('description = "smoke test"', 'description = "x"\nlr_schedul = "linear"'), "'lr_schedule'"),
        (TINY.replace("n_epochs = 2", "n_epoch = 2"), "'n_epochs'"),
        (TINY.replace("max_steps = 200", "max_step = 200"), "'max_steps'"),
        (TINY.replace("freq = 256", "frequency = 256"), "'freq'"),
    ):
        path = tmp_path / "c.toml"
        path.write_text(text)
        with pytest.raises(ValueError, match="unknown key") as err:
            load_preset("tiny", path)
        assert expected in str(err.value), err.value


def test_runs_with_neighbouring_seeds_share_no_training_episode(fmu_path):
    """SB3's `seed + i` would give seeds 0 and 1 nine common streams of ten; SeedSequence gives none."""
    from auv_fmu_gym.suite import train_range

    first, last = train_range()
    paths = {}
    for seed in (0, 1):
        venv = make_vec_env("CrossTrack", 10, seed, {"fmu": fmu_path, "n_waypoints": 3})
        venv.reset()
        paths[seed] = {env.episode_seeds["path_seed"] for env in venv.envs}
        assert len(paths[seed]) == 10 and all(first <= p <= last for p in paths[seed])
        venv.close()
    assert not paths[0] & paths[1]


def test_jobs_start_longest_budget_first(tmp_path):
    import sys

    from auv_fmu_gym.training.jobs import Job, run_all

    order = tmp_path / "order.txt"
    jobs = [Job("CrossTrack", 0, tmp_path / "a", 10), Job("PathFollowing", 0, tmp_path / "b", 30)]
    jobs.append(Job("VerticalTrack", 0, tmp_path / "c", 5))
    argv = lambda j: [sys.executable, "-c", f"open({str(order)!r}, 'a').write('{j.agent}\\n')"]  # noqa: E731
    done = run_all(jobs, argv, parallel=1, progress=False, poll=0.01)
    assert [j.agent for j in done] == ["CrossTrack", "PathFollowing", "VerticalTrack"], "reported as given"
    assert order.read_text().split() == ["PathFollowing", "CrossTrack", "VerticalTrack"], "started longest first"
    assert all(j.code == 0 for j in done)


def test_validation_flies_the_suite_the_preset_trains_on(trained, tmp_path, fmu_path):
    """A preset whose environments draw from another suite (`env.seed_suite` in `env.suites_file`) validates on that
    suite's validation split, and run.json says which: here a copy of `standard` named `other` whose validation
    seeds are elsewhere, so that its scores differ from standard's and equal a flight of `other` itself."""
    from auv_fmu_gym import suite
    from auv_fmu_gym.training.run import Validator, validation_score, validation_spec

    text = suite.default_suites_file().read_text().replace("[standard", "[other")
    text = text.replace("first = 100_000, last = 199_999", "first = 300_000, last = 399_999")
    suites = tmp_path / "suites.toml"
    suites.write_text(text)
    policy = tmp_path / "ct.json"
    assert main(["--fmu", fmu_path, "export", str(trained), str(policy)]) == 0
    document = json.loads(policy.read_text())
    preset = {"env": {}, "validation": {"conditions": ["random-gauss-markov"], "freq": 256, "limit": 2}}
    scores = {}
    for name, env in (("standard", {}), ("other", {"seed_suite": "other", "suites_file": str(suites)})):
        out = tmp_path / name
        out.mkdir()
        validator = Validator("CrossTrack", out, fmu_path, dict(preset, env=env))
        figures, _ = validator.validate(256, document)
        scores[name] = figures["score"]
        summary = validator.summary()
        assert summary["suite"] == name and summary.get("suites_file") == env.get("suites_file")
    assert scores["other"] != scores["standard"]
    flown = suite.fly_suite(
        [validation_spec("CrossTrack", policy)], suite="other", suites_file=suites, split="validation",
        conditions=["random-gauss-markov"], limit=2, fmu=fmu_path,
    )  # fmt: skip
    assert validation_score("CrossTrack", flown["rows"]) == scores["other"]
    assert {r["suite"] for r in flown["rows"]} == {"other"}
    assert all(300_000 <= r["seed"] <= 399_999 for r in flown["rows"])

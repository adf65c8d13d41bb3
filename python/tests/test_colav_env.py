"""The collision-avoidance environment (PathColav-v0) and the training stages of a curriculum.

The reward is checked against an independent plain-Python double loop over the sonar's angles (MODEL.md section
11 as written), through the FMU with a sphere dead ahead; the levels against the spheres the FMU drew; the episode
ends (path complete, collision, reward floor, step cap) and `is_success` (complete, no collision, at the goal) on
given scenes; the stages of a curriculum on a tiny run (the environments' level at each boundary, the model kept
at each stage's end, the validation passes on the stage's level and the hardest, a resume in the middle of a
stage)."""

from __future__ import annotations

import csv
import json
import math
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env
from stable_baselines3.common.env_checker import check_env as sb3_check_env

import auv_fmu_gym
from auv_fmu_gym.cli import main
from auv_fmu_gym.envs import PathColavEnv, parse_waypoints, rewards
from auv_fmu_gym.envs.colav_levels import colav_levels, level_table
from auv_fmu_gym.envs.path_colav import COLAV_START_BEHIND
from auv_fmu_gym.training.presets import Curriculum
from auv_fmu_gym.training.run import row_success, validation_score

ROOT = Path(__file__).resolve().parents[2]


def _reference_reward(chi, ups, phi, p, closeness, rudder, elevator) -> float:
    """MODEL.md section 11 literally: angles over [-70, 70] degrees, rows j from the lowest ray, columns i from
    port; w_ij = (1 - |h_i|/70)(1 - |v_j|/70) + 0.05; r_colav = -sum (w / (12.5 max(1 - c, 0.05)^2))^2 / sum w."""
    angles = [-70.0 + 10.0 * k for k in range(15)]
    num = den = 0.0
    for j, v in enumerate(angles):
        for i, h in enumerate(angles):
            w = (1 - abs(h) / 70) * (1 - abs(v) / 70) + 0.05
            c = closeness[15 * j + i]
            num += (w / (12.5 * max(1 - c, 0.05) ** 2)) ** 2
            den += w
    r_path = -(chi**2) - ups**2
    return 0.6 * r_path + 0.4 * (-num / den) - phi**2 - p**2 - 0.1 * rudder**2 - 0.1 * elevator**2


def test_the_reward_is_the_documented_one():
    assert rewards.RAY_WEIGHTS.shape == (225,)
    assert rewards.RAY_WEIGHTS[112] == pytest.approx(1.05) and rewards.RAY_WEIGHTS[0] == pytest.approx(0.05)
    grid = rewards.RAY_WEIGHTS.reshape(15, 15)
    assert np.array_equal(grid, grid.T) and np.array_equal(grid, grid[::-1, ::-1])
    rng = np.random.default_rng(0)
    for _ in range(50):
        c = np.where(rng.uniform(size=225) < 0.3, rng.uniform(size=225), 0.0)
        args = (*rng.uniform(-1, 1, 4), c, *rng.uniform(-1, 1, 2))
        assert rewards.path_colav(*args) == pytest.approx(_reference_reward(*args), rel=1e-12, abs=1e-15)
    # a return in the centre costs more than the same at the edge; contact saturates
    edge, centre = np.zeros(225), np.zeros(225)
    edge[15 * 7] = centre[112] = 0.8
    assert rewards.colav_closeness(centre) < rewards.colav_closeness(edge) < rewards.colav_closeness(np.zeros(225))
    full = np.ones(225)
    assert rewards.colav_closeness(full) == rewards.colav_closeness(np.full(225, 0.96))


@pytest.fixture
def env(fmu_path):
    e = PathColavEnv(fmu=fmu_path)
    yield e
    e.close()


# A straight path north and a sphere on it 30 m ahead; the vehicle starts at the first waypoint.
AHEAD = {
    "waypoints": "0,0,0; 80,0,0",
    "start.x": 0.0,
    "start.y": 0.0,
    "start.z": 0.0,
    "obstacle.level": "none",
    "obstacles": "30,0,0,5",
}


def test_the_reward_through_the_fmu_is_the_reference_on_the_readings(env):
    _, info = env.reset(seed=0, options={"parameters": AHEAD})
    assert info["parameters"]["obstacles"] == "30,0,0,5"
    readings = [f"sonar.closeness[{k}]" for k in range(1, 226)]
    seen = 0
    for _ in range(60):
        _obs, r, *_ = env.step(np.array([0.125, -0.0625], np.float32))
        values = env.fmu.get(["obs_colav[13]", "obs_colav[14]", "phi", "p", *readings])
        c = np.array(values[4:])
        assert r == pytest.approx(_reference_reward(*values[:4], c, 0.125, -0.0625), rel=1e-12)
        seen = max(seen, c[112])
    assert 0.05 < seen < 1.0, "the sphere is seen in the centre ray"


def test_levels_draw_their_spheres_and_current(fmu_path):
    counts = {}
    for level in ("beginner", "intermediate", "proficient", "advanced", "expert"):
        env = PathColavEnv(fmu=fmu_path, level=level)
        for seed in range(3):
            _, info = env.reset(seed=seed)
            spheres = [s for s in env.fmu.get(["obstacles_in_use"])[0].split(";") if s.strip()]
            counts.setdefault(level, set()).add(len(spheres))
            assert info["level"] == level and (info["parameters"]["current.model"] == "gauss_markov") == (
                level == "expert"
            )
            first, last = env.seed_range
            assert first <= info["parameters"]["path_seed"] <= last and first == 1_000_000
            assert len(parse_waypoints(env.path)) == 7
        env.close()
    assert counts["beginner"] == {0} and counts["intermediate"] <= {1, 2} and counts["proficient"] == {3}
    assert counts["advanced"] == counts["expert"] == {8}
    mix = PathColavEnv(fmu=fmu_path, level="beginner,advanced")
    seen = {mix.reset(seed=s)[1]["level"] for s in range(12)}
    assert seen == {"beginner", "advanced"}
    mix.set_level("proficient")
    assert mix.reset()[1]["level"] == "proficient"
    mix.close()
    for bad in ("novice", [], "beginner,"):
        with pytest.raises(ValueError, match="one or more of"):
            colav_levels(bad)
    with pytest.raises(ValueError, match="draws its path"):
        PathColavEnv(fmu=fmu_path, path="test")


def test_the_levels_and_the_start_are_the_suites(env, fmu_path):
    """The levels are the colav suite's drawn conditions (its obstacle level and current, read from the runtime's
    expansion); the start an episode draws from np_random has the distribution of the runtime's `start = "colav"`,
    which draws it from the seed's stream (the two samplers compared over the test and validation splits)."""
    from scipy import stats

    from auv_fmu_gym import suite

    assert level_table("colav", fmu=fmu_path) == {
        "beginner": (None, "none"),
        "intermediate": ("intermediate", "none"),
        "proficient": ("proficient", "none"),
        "advanced": ("advanced", "none"),
        "expert": ("advanced", "training"),
    }
    runtime = [
        [s["parameters"][f"start.{c}"] for c in "xyz"]
        for split in ("test", "validation")
        for s in suite.expand("colav", split, ["beginner"], None, fmu_path)
    ]
    assert all(s["parameters"]["start.align_to_path"] for s in suite.expand("colav", "validation", ["expert"]))
    rng = np.random.default_rng(0)
    drawn = [[env._draw_episode(rng)[f"start.{c}"] for c in "xyz"] for _ in range(5000)]
    assert all(env._draw_episode(rng)["start.align_to_path"] for _ in range(3))
    for axis, (a, b) in enumerate(zip(np.array(runtime).T, np.array(drawn).T, strict=True)):
        assert stats.ks_2samp(a, b).pvalue > 1e-3, "xyz"[axis]
    assert -COLAV_START_BEHIND <= min(r[0] for r in runtime) and max(r[0] for r in runtime) <= 0.0


def test_a_collision_ends_the_episode_only_when_asked(fmu_path):
    for ends in (False, True):
        env = PathColavEnv(fmu=fmu_path, collision_ends=ends, min_reward=-1e12)
        env.reset(seed=0, options={"parameters": AHEAD})
        steps = 0
        while steps < 400:
            _, _, terminated, truncated, info = env.step(np.zeros(2, np.float32))
            steps += 1
            if info["collisions"] or terminated or truncated:
                break
        assert info["collisions"] == 1
        assert terminated == ends and (info.get("is_success") is False if ends else "is_success" not in info)
        # 30 m - 5 m - the 1 m safety radius at about 1.5 m/s
        assert 120 < steps < 220, steps
        env.close()


def test_success_needs_the_end_of_the_path_and_no_collision(fmu_path):
    env = PathColavEnv(fmu=fmu_path)
    assert env.goal_radius == 5.0
    clear = dict(AHEAD, obstacles="30,20,0,5")  # beside the path: seen, not hit
    far = dict(clear, **{"start.y": 12.0, "waypoints": "0,0,0; 40,0,0"})  # flown 12 m beside the path
    outcomes = []
    for parameters, fins in ((clear, 0.0), (far, 0.0), (AHEAD, 0.0)):
        env.reset(seed=0, options={"parameters": parameters})
        while True:
            _, _, terminated, truncated, info = env.step(np.array([fins, 0.0], np.float32))
            if terminated or truncated:
                break
        outcomes.append((terminated, info["is_success"], info["collisions"]))
    assert outcomes[0] == (True, True, 0), "complete, clear, at the end"
    assert outcomes[1] == (True, False, 0), "complete 12 m from the end: path_complete alone is not success"
    assert outcomes[2][1] is False and outcomes[2][2] == 1
    env.close()


def test_the_checkers_and_the_registry(fmu_path):
    env = gym.make("auv_fmu/PathColav-v0", fmu=fmu_path, level="intermediate")
    assert env.spec.max_episode_steps == 4000 and env.action_space.shape == (2,)
    assert env.observation_space.shape == (78,)
    check_env(env.unwrapped, skip_render_check=True)
    sb3_check_env(env.unwrapped, warn=True)
    env.close()
    vec = gym.make_vec("auv_fmu/PathColav-v0", 2, vectorization_mode="vector_entry_point", fmu=fmu_path)
    obs, _ = vec.reset(seed=3)
    obs, r, _term, _trunc, info = vec.step(np.zeros((2, 2), np.float32))
    assert obs.shape == (2, 78) and r.shape == (2,) and list(info["collisions"]) == [0, 0]
    vec.close()
    assert auv_fmu_gym.ENV_IDS["PathColav"] == "auv_fmu/PathColav-v0"


def test_curriculum_stages():
    c = Curriculum({"levels": ["beginner", "expert"], "timesteps": [300, 700]})
    assert c.total == 1000 and c.stage_at(0) == (0, "beginner") and c.stage_at(299) == (0, "beginner")
    assert c.stage_at(300) == (1, "expert") and c.stage_at(5000) == (1, "expert")
    assert [s["start"] for s in c.summary()] == [0, 300]
    for bad in ({"levels": ["beginner"], "timesteps": [1, 2]}, {"levels": [], "timesteps": []}, {"stages": 1}):
        with pytest.raises(ValueError, match="curriculum"):
            Curriculum(bad)


def test_the_success_score():
    def row(success, e, h, colav=True):
        r = {"error": None, "rms_e": e, "rms_h": h, "completed": True}
        if colav:
            r["colav"] = {"success": success}
        return r

    assert row_success(row(False, 1, 1)) is False and row_success(row(None, 1, 1, colav=False)) is True
    score = validation_score("PathColav", [row(True, 1.0, 1.0), row(False, 3.0, 1.0)], "success")
    assert score == pytest.approx(0.5 - 0.002 * 3.0)


TINY_COLAV = """
version = 2
[tc]
description = "curriculum smoke test"
n_envs = 2
[tc.curriculum]
levels = ["beginner", "intermediate", "expert"]
timesteps = [256, 256, 512]
[tc.validation]
conditions = ["expert"]
freq = 256
limit = 1
[tc.timesteps]
PathColav = 1024
[tc.ppo]
learning_rate = 3e-4
n_steps = 64
batch_size = 64
n_epochs = 1
[tc.policy]
pi = [16, 16]
vf = [16, 16]
[tc.normalize]
obs = false
reward = false
[tc.env]
max_steps = 300
"""


def test_a_curriculum_run_switches_levels_keeps_each_stage_and_resumes_mid_stage(tmp_path, fmu_path):
    config = tmp_path / "c.toml"
    config.write_text(TINY_COLAV)
    out = tmp_path / "run"
    base = ["--fmu", fmu_path, "train", "colav", "--preset", "tc", "--config", str(config), "--out", str(out)]
    assert main([*base, "--timesteps", "1024", "--no-progress"]) == 0
    run = json.loads((out / "run.json").read_text())
    assert [s["level"] for s in run["curriculum"]] == ["beginner", "intermediate", "expert"]
    assert sorted(p.name for p in (out / "stages").iterdir()) == [
        "0-beginner.zip",
        "1-intermediate.zip",
        "2-expert.zip",
    ]
    with open(out / "validation.csv") as f:
        rows = list(csv.DictReader(f))
    assert [(int(r["timesteps"]), r["level"]) for r in rows] == [
        (256, "intermediate"),
        (512, "expert"),
        (768, "expert"),
        (1024, "expert"),
    ]
    with open(out / "monitor.csv") as f:
        next(f)
        episodes = list(csv.DictReader(f))
    assert episodes, "episodes ended"

    # a run stopped in the middle of the second stage, resumed: it continues that stage, then the third
    short = tmp_path / "short"
    assert main([*base[:-1], str(short), "--timesteps", "384", "--no-progress"]) == 0
    assert sorted(p.name for p in (short / "stages").iterdir()) == ["0-beginner.zip", "1-intermediate.zip"]
    assert main([*base[:-1], str(short), "--resume", "--timesteps", "1024", "--no-progress"]) == 0
    resumed = json.loads((short / "run.json").read_text())
    assert resumed["resumed_from"] == 384 and resumed["timesteps"] == 1024
    with open(short / "validation.csv") as f:
        levels = [(int(r["timesteps"]), r["stage"]) for r in csv.DictReader(f)]
    assert levels == [(256, "1"), (384, "1"), (512, "2"), (768, "2"), (1024, "2")]
    assert math.isfinite(resumed["validation"]["best_score"])


def test_stock_sb3_and_lean_ppo_train_the_agent_alike(tmp_path, fmu_path):
    """The same tiny curriculum run with stock SB3's PPO, with LeanPPO (its lean rollout path and fused Adam) and
    with JaxPPO (the update compiled; chosen on the command line): the same validation passes and success rates,
    the scores equal but for float32 rounding (measured 2e-9 for LeanPPO, 1.0e-6 for JaxPPO: XLA's float32
    sums are not torch's)."""
    from auv_fmu_gym.training.lean_ppo import jax_available

    scores = {}
    impls = ("sb3", "lean", "jax") if jax_available() else ("sb3", "lean")
    for impl in impls:
        config = tmp_path / f"{impl}.toml"
        in_preset = f'n_envs = 2\nppo_impl = "{impl}"' if impl != "jax" else "n_envs = 2"
        config.write_text(TINY_COLAV.replace("n_envs = 2", in_preset))
        out = tmp_path / impl
        argv = ["--fmu", fmu_path, "train", "colav", "--preset", "tc", "--config", str(config), "--out", str(out)]
        flags = ["--ppo-impl", "jax"] if impl == "jax" else []
        assert main([*argv, "--timesteps", "512", "--no-progress", *flags]) == 0
        run = json.loads((out / "run.json").read_text())
        assert run["ppo_impl"] == {"sb3": "PPO", "lean": "LeanPPO", "jax": "JaxPPO"}[impl]
        with open(out / "validation.csv") as f:
            scores[impl] = [(r["timesteps"], float(r["score"]), r["success_rate"]) for r in csv.DictReader(f)]
    assert len(scores["sb3"]) == 2
    for impl in impls[1:]:
        for (t, score, rate), (t2, score2, rate2) in zip(scores["sb3"], scores[impl], strict=True):
            tolerance = 1e-6 if impl == "lean" else 1e-5
            assert (t, rate) == (t2, rate2) and score == pytest.approx(score2, rel=tolerance), impl


def test_a_zero_residual_on_the_rule_flies_as_the_rule_on_both_backends(fmu_path, tmp_path):
    """A ResidualColav controller whose residuals are zero (a control law, 0 x obs) flies exactly as the classical
    rule, on the runtime and on the Python backend; without the rule's file beside it, both refuse it."""
    from auv_fmu_gym.evaluation.controllers import Controller, SpecError
    from auv_fmu_gym.evaluation.suite_eval import evaluate_suite
    from auv_fmu_gym.export import law

    learned = json.loads((ROOT / "policies" / "colav.json").read_text())
    residual = {
        **learned,
        "agent": "ResidualColav",
        "observation": {"variables": [*learned["observation"]["variables"], "delta_r_autopilot", "delta_s_autopilot"]},
        "action": {**learned["action"], "variables": ["delta_r_residual", "delta_s_residual"], "scale": [0.17, 0.17]},
        "autopilots": {"autopilot.surge": True, "autopilot.rudder": True, "autopilot.elevator": True},
    }
    path = tmp_path / "rcolav.json"
    law.save(law.document(residual, ["0 * delta_r_autopilot", "0 * obs_colav[1]"], {}), path)
    rule = ROOT / "policies" / "colav_classical.json"
    with pytest.raises(SpecError, match="corrects the avoidance rule"):
        Controller.parse(f"r={path}", fmu_path)
    specs = [f"classical={rule}", f"r={rule}+{path}"]
    kw = {"suite": "colav", "split": "validation", "conditions": ["expert"], "limit": 2, "fmu": fmu_path}
    for backend in ("python", "runtime"):
        rows = evaluate_suite(specs, backend=backend, **kw)["rows"]
        by = {(r["controller"], r["index"]): r for r in rows}
        for i in range(2):
            a, b = by[("classical", i)], by[("r", i)]
            assert (a["steps"], a["rms_e"], a["rms_h"], a["colav"]) == (b["steps"], b["rms_e"], b["rms_h"], b["colav"])
    with pytest.raises(ValueError, match="corrects the avoidance rule"):
        evaluate_suite([f"r={path}"], backend="runtime", **kw)


def test_the_track_reward_adds_the_distance_from_the_path_to_the_authors():
    """`track`: the authors' reward plus -0.05 (1 - exp(-0.04 (e^2 + h^2))), nothing on the path, the weight far off."""
    closeness = np.zeros(225)
    args = (0.1, -0.05, 0.02, 0.01, closeness, 0.3, -0.2)
    authors = rewards.path_colav(*args)
    assert rewards.path_colav_track(*args, 0.0, 0.0) == authors
    assert rewards.path_colav_track(*args, 3.0, -4.0) == pytest.approx(authors - 0.05 * (1 - math.exp(-1.0)), abs=1e-15)
    assert rewards.path_colav_track(*args, 300.0, 400.0) == pytest.approx(authors - 0.05, abs=1e-15)
    heavy = rewards.path_colav_track(*args, 3.0, -4.0, *rewards.COLAV_TRACK["track-heavy"])
    assert heavy == pytest.approx(authors - 0.5 * (1 - math.exp(-1.0)), abs=1e-15), "track-heavy: 10 times the weight"
    assert set(PathColavEnv.reward_functions) == {"paper", *rewards.COLAV_TRACK}

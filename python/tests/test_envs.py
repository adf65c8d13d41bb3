"""The environments: Gymnasium's checker, registration, seeding, episode ends, options and vectorization."""

import itertools
import math
import tomllib

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env
from stable_baselines3.common.vec_env import DummyVecEnv

import auv_fmu_gym
from auv_fmu_gym import suite
from auv_fmu_gym.envs import ENVS, CrossTrackEnv, PathFollowingEnv, VerticalTrackEnv, parse_waypoints


@pytest.mark.parametrize("agent", list(ENVS))
def test_check_env(fmu_path, agent):
    env = gym.make(auv_fmu_gym.ENV_IDS[agent], fmu=fmu_path, n_waypoints=4, max_steps=500)
    check_env(env.unwrapped, skip_render_check=True)
    env.close()


@pytest.mark.parametrize("agent", list(ENVS))
def test_registered_ids_make_the_right_env(fmu_path, agent):
    env = gym.make(f"auv_fmu/{agent}-v0", fmu=fmu_path)
    assert isinstance(env.unwrapped, ENVS[agent])
    assert env.observation_space.shape == ({"PathFollowing": 11}.get(agent, 16),)
    env.close()


def _rollout(env, seed, steps=200):
    obs, _ = env.reset(seed=seed)
    trace, rewards = [obs], []
    for k in range(steps):
        action = np.full(env.action_space.shape, 0.3 * math.sin(0.05 * k), np.float32)
        if isinstance(env, PathFollowingEnv):
            action[0] = 0.6
        obs, r, *_ = env.step(action)
        trace.append(obs)
        rewards.append(r)
    return np.array(trace), np.array(rewards), env.path


@pytest.mark.parametrize("cls", [PathFollowingEnv, CrossTrackEnv, VerticalTrackEnv])
def test_same_seed_same_episode(fmu_path, cls):
    a = cls(fmu=fmu_path, current="training")
    b = cls(fmu=fmu_path, current="training")
    obs_a, r_a, path_a = _rollout(a, 123)
    _rollout(a, 7)  # another episode in between must not matter
    obs_b, _, path_b = _rollout(b, 123)
    obs_c, r_c, path_c = _rollout(a, 123)
    assert path_a == path_b == path_c
    np.testing.assert_array_equal(obs_a, obs_b)
    np.testing.assert_array_equal(obs_a, obs_c)
    np.testing.assert_array_equal(r_a, r_c)
    _, _, path_d = _rollout(b, 124)
    assert path_d != path_a
    a.close()
    b.close()


def test_random_paths_come_from_the_fmu_generator(fmu_path):
    env = CrossTrackEnv(fmu=fmu_path, n_waypoints=6)
    env.reset(seed=5)
    points = [tuple(map(float, p.split(","))) for p in env.path.split(";") if p.strip()]
    assert len(points) == 6
    assert points[0] == (0.0, 0.0, 0.0)
    lengths = [math.dist(p, q) for p, q in itertools.pairwise(points)]
    assert all(50 - 1e-9 <= d <= 99 + 1e-9 for d in lengths)
    env.close()


def test_start_within_5_m_of_first_waypoint_aligned_at_rest(fmu_path):
    env = CrossTrackEnv(fmu=fmu_path)
    distances = []
    for seed in range(40):
        env.reset(seed=seed)
        x, y, z, u, v, w = env.fmu.get(["x", "y", "z", "u_r", "v_r", "w_r"])
        distances.append(math.dist((x, y, z), (0, 0, 0)))
        assert (u, v, w) == (0.0, 0.0, 0.0)
    assert max(distances) <= 5.0
    assert max(distances) > 2.0  # spread over the ball, not all at the waypoint
    env.close()


def test_test_path_starts_at_its_first_waypoint(fmu_path):
    env = CrossTrackEnv(fmu=fmu_path, path="test", start="waypoint")
    env.reset(seed=0)
    assert env.fmu.get(["x", "y", "z"]) == [0.0, 0.0, 0.0]
    assert parse_waypoints(env.path)[:2] == [(0, 0, 0), (50, 15, 5)]
    env.close()


def test_currents(fmu_path):
    names = ["current_total_north", "current_total_east", "current_total_down"]
    calm = CrossTrackEnv(fmu=fmu_path, current="none")
    calm.reset(seed=0)
    calm.step(np.zeros(1, np.float32))
    assert calm.fmu.get(names) == [0.0, 0.0, 0.0]
    test = CrossTrackEnv(fmu=fmu_path, current="test")
    test.reset(seed=0)
    test.step(np.zeros(1, np.float32))
    # V = 0.75, alpha = pi/4, beta = pi/6: [c(a)c(b), s(b), s(a)c(b)] V
    expected = [
        0.75 * math.cos(math.pi / 4) * math.cos(math.pi / 6),
        0.75 * 0.5,
        0.75 * math.sin(math.pi / 4) * math.cos(math.pi / 6),
    ]
    np.testing.assert_allclose(test.fmu.get(names), expected, atol=1e-12)
    training = CrossTrackEnv(fmu=fmu_path, current="training")
    speeds = set()
    for seed in range(3):
        training.reset(seed=seed)
        training.step(np.zeros(1, np.float32))
        speed = float(np.linalg.norm(training.fmu.get(names)))
        assert 0.45 <= speed <= 1.05
        speeds.add(round(speed, 9))
    assert len(speeds) == 3
    for env in (calm, test, training):
        env.close()


def test_step_cap_truncates(fmu_path):
    env = VerticalTrackEnv(fmu=fmu_path, max_steps=5)
    env.reset(seed=0)
    ends = [env.step(np.zeros(1, np.float32))[2:4] for _ in range(5)]
    assert ends == [(False, False)] * 4 + [(False, True)]
    env.close()


def test_minimum_cumulative_reward_terminates(fmu_path):
    env = CrossTrackEnv(fmu=fmu_path, min_reward=-0.05)
    env.reset(seed=0)
    total, steps = 0.0, 0
    while True:
        _, r, terminated, truncated, info = env.step(np.ones(1, np.float32))
        total += r
        steps += 1
        if terminated or truncated:
            break
    assert terminated and not truncated and not info["is_success"]
    assert total < -0.05 <= total - r
    env.close()


def test_path_end_terminates_with_success(fmu_path):
    env = PathFollowingEnv(fmu=fmu_path, path="0,0,0; 6,0,0", start="waypoint")
    env.reset(seed=0)
    for _ in range(300):
        _, _, terminated, truncated, info = env.step(np.array([1.0, 0.0, 0.0], np.float32))
        if terminated or truncated:
            break
    assert terminated and info["is_success"]
    assert env.fmu.get(["x"])[0] >= 5.0
    env.close()


def test_actions_reach_the_fmu_as_angles(fmu_path):
    env = PathFollowingEnv(fmu=fmu_path, path="test", start="waypoint")
    env.reset(seed=0)
    env.step(np.array([0.5, -0.5, 2.0], np.float32))
    n, dr, ds = env.fmu.get(["n_cmd", "delta_r_cmd", "delta_s_cmd"])
    assert (n, dr, ds) == pytest.approx((0.5, -math.pi / 12, math.pi / 6), abs=1e-7)
    env.close()


def test_vectorized_envs_are_separate_fmu_instances(fmu_path):
    venv = DummyVecEnv([lambda: CrossTrackEnv(fmu=fmu_path, n_waypoints=4) for _ in range(3)])
    venv.seed(11)
    obs = venv.reset()
    assert obs.shape == (3, 16)
    paths = {e.path for e in venv.envs}
    assert len(paths) == 3
    for _ in range(50):
        obs, *_ = venv.step(np.zeros((3, 1), np.float32))
    assert obs.shape == (3, 16)
    assert len({e.fmu._c for e in venv.envs}) == 3
    venv.close()


def test_bad_options_are_reported(fmu_path):
    with pytest.raises(ValueError, match="current must be"):
        CrossTrackEnv(fmu=fmu_path, current="storm")
    with pytest.raises(ValueError, match="3 coordinates"):
        CrossTrackEnv(fmu=fmu_path, path="0,0; 1,2,3")


@pytest.mark.parametrize("cls", [PathFollowingEnv, CrossTrackEnv, VerticalTrackEnv])
def test_training_seeds_come_from_the_train_split_only(fmu_path, cls):
    first, last = suite.train_range()
    splits = tomllib.loads(suite.default_suites_file().read_text())["standard"]["splits"]
    for name in ("test", "validation"):  # no evaluation seed lies in the range the environments draw from
        assert splits[name]["last"] < first or splits[name]["first"] > last
    env = cls(fmu=fmu_path, current="training", n_waypoints=3)
    env.reset(seed=0)
    for k in range(60):
        env.reset(seed=k if k % 2 else None)
        path_seed, current_seed = env.fmu.get(["path_seed", "current.seed"])  # read back from the FMU
        assert {"path_seed": path_seed, "current.seed": current_seed} == env.episode_seeds
        assert first <= path_seed <= last and first <= current_seed <= last
    env.close()


def test_a_narrow_train_range_is_drawn_whole_and_nothing_else(fmu_path, tmp_path):
    text = suite.default_suites_file().read_text()
    narrow = tmp_path / "scenarios.toml"
    train = "train = { first = 1_000_000, last = 2_147_483_647 }"
    narrow.write_text(text.replace(train, "train = { first = 7, last = 9 }"))
    assert suite.train_range(suites_file=narrow) == (7, 9)
    env = CrossTrackEnv(fmu=fmu_path, current="training", n_waypoints=3, suites_file=str(narrow))
    drawn = set()
    for k in range(40):
        env.reset(seed=k)
        drawn |= set(env.episode_seeds.values())
    assert drawn == {7, 8, 9}
    env.close()

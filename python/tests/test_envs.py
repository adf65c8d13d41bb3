"""The environments: Gymnasium's checker, registration, seeding, episode ends, options and vectorization."""

import itertools
import math
import tomllib
import warnings

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env
from stable_baselines3.common.vec_env import DummyVecEnv

import auv_fmu_gym
from auv_fmu_gym import suite
from auv_fmu_gym.basics.agents import AGENTS
from auv_fmu_gym.envs import ENVS, CrossTrackEnv, PathFollowingEnv, VerticalTrackEnv, parse_waypoints


@pytest.mark.parametrize("agent", list(ENVS))
@pytest.mark.parametrize("render_mode", [None, "rgb_array"])
def test_check_env(fmu_path, agent, render_mode):
    """Gymnasium's checker, render and close checks included (it builds further environments from the spec),
    with every warning it gives turned into a failure."""
    env = gym.make(auv_fmu_gym.ENV_IDS[agent], fmu=fmu_path, n_waypoints=4, max_steps=500, render_mode=render_mode)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        check_env(env.unwrapped)
    env.close()


@pytest.mark.parametrize("agent", list(ENVS))
def test_registered_ids_make_the_right_env(fmu_path, agent):
    env = gym.make(f"auv_fmu/{agent}-v0", fmu=fmu_path)
    assert isinstance(env.unwrapped, ENVS[agent])
    # the residual agents read the one-fin observation and their autopilot's command
    assert env.observation_space.shape == (
        {
            "PathFollowing": 11,
            "ResidualRudder": 17,
            "ResidualElevator": 17,
            "PathColav": 78,
            "ResidualColav": 80,
            "PathColavTrack": 80,
        }.get(agent, 16),
    )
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
    assert (n, dr, ds) == pytest.approx((0.75, -math.pi / 12, math.pi / 6), abs=1e-7)
    # Every action box is [-1, 1]; the thrust maps to n = (a + 1) / 2, so -1 stops the propeller, 0 is half.
    assert env.action_space.low.tolist() == [-1.0] * 3 and env.action_space.high.tolist() == [1.0] * 3
    for a, want in ((-1.0, 0.0), (0.0, 0.5), (1.0, 1.0), (-3.0, 0.0)):
        env.step(np.array([a, 0.0, 0.0], np.float32))
        assert env.fmu.get(["n_cmd"])[0] == pytest.approx(want, abs=1e-12)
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


@pytest.mark.parametrize("cls", [PathFollowingEnv, CrossTrackEnv])
def test_render_rgb_array_draws_the_path_and_the_trajectory(fmu_path, cls):
    assert cls.metadata["render_modes"] == ["rgb_array"]
    assert cls.metadata["render_fps"] == 10  # 1 / dt
    env = cls(fmu=fmu_path, n_waypoints=4, render_mode="rgb_array")
    with pytest.raises(gym.error.ResetNeeded):
        env.render()
    env.reset(seed=0)
    first = env.render()
    assert first.shape == (480, 640, 3) and first.dtype == np.uint8
    action = np.full(env.action_space.shape, 0.2, np.float32)
    for _ in range(100):
        env.step(action)
    assert len(env._track) == 101  # the start and every step's position
    later = env.render()
    assert later.shape == first.shape and later.dtype == np.uint8
    assert np.count_nonzero(np.any(later != first, axis=2)) > 500  # the trajectory has grown on the frame
    assert len(np.unique(later.reshape(-1, 3), axis=0)) > 10  # not a blank frame
    env.close()


def test_render_modes_are_checked(fmu_path):
    with pytest.raises(ValueError, match="render_mode must be None or one of rgb_array"):
        CrossTrackEnv(fmu=fmu_path, render_mode="human")
    env = CrossTrackEnv(fmu=fmu_path, dt=0.2)
    assert env.metadata["render_fps"] == 5 and CrossTrackEnv.metadata["render_fps"] == 10
    env.reset(seed=0)
    with pytest.warns(UserWarning, match="without a render_mode"):
        assert env.render() is None
    assert "x" not in env.fmu.output_names  # positions are read only when rendering
    env.close()


@pytest.mark.parametrize("agent", list(ENVS))
def test_registry_time_limit_agrees_with_the_env_cap(fmu_path, agent):
    env = gym.make(auv_fmu_gym.ENV_IDS[agent], fmu=fmu_path)
    cap = auv_fmu_gym.basics.registry.EPISODE_CAPS.get(agent, auv_fmu_gym.MAX_EPISODE_STEPS)
    assert env.spec.max_episode_steps == env.unwrapped.max_steps == cap == (4000 if AGENTS[agent]["colav"] else 10_000)
    assert any(isinstance(w, gym.wrappers.TimeLimit) for w in _wrappers(env))
    action = np.zeros(env.action_space.shape, np.float32)
    action[0] = 0.5 if agent == "PathFollowing" else 0.0
    env.close()
    for kwargs in ({"max_steps": 5, "max_episode_steps": 5}, {"max_steps": 5}, {"max_episode_steps": 5}):
        env = gym.make(auv_fmu_gym.ENV_IDS[agent], fmu=fmu_path, n_waypoints=3, **kwargs)
        env.reset(seed=0)
        ends = [env.step(action)[2:4] for _ in range(5)]
        assert ends == [(False, False)] * 4 + [(False, True)], kwargs  # whichever cap is lower truncates
        env.close()


def _wrappers(env):
    while isinstance(env, gym.Wrapper):
        yield env
        env = env.env


@pytest.mark.parametrize("cls", [PathFollowingEnv, CrossTrackEnv, VerticalTrackEnv])
def test_bad_actions_are_refused_before_the_fmu(fmu_path, cls):
    env = cls(fmu=fmu_path, n_waypoints=3)
    reference = cls(fmu=fmu_path, n_waypoints=3)
    env.reset(seed=2)
    reference.reset(seed=2)
    n = env.action_space.shape[0]
    good = np.full(n, 0.25, np.float32)
    np.testing.assert_array_equal(env.step(good)[0], reference.step(good)[0])
    inputs = env.fmu.inputs.copy()
    wrong_shapes = [np.zeros(n + 1, np.float32), np.zeros((1, n), np.float32), np.float32(0.1), [0.1] * (n + 1), []]
    not_finite = [np.full(n, np.nan, np.float32), np.full(n, np.inf), [math.nan] * n, [-math.inf] * n]
    not_finite.append(np.array([0.5] * (n - 1) + [np.nan], np.float32))
    for action in wrong_shapes:
        with pytest.raises(ValueError, match=r"action of shape .* refused: the action space is"):
            env.step(action)
    for action in not_finite:
        with pytest.raises(ValueError, match="must be a finite number"):
            env.step(action)
    for action in (np.array(["a"] * n), {"rudder": 0.1}, None):
        with pytest.raises(ValueError, match="action"):
            env.step(action)
    np.testing.assert_array_equal(env.fmu.inputs, inputs)  # nothing written
    assert env.steps == 1
    # Array-likes of the right shape are accepted, as floats: the same episode as float32 arrays.
    for action in (good.astype(np.float64), good.tolist(), tuple(good.tolist()), np.full(n, 1, np.int64)):
        expected = reference.step(np.asarray(action, np.float32))
        got = env.step(action)
        np.testing.assert_array_equal(got[0], expected[0])
        assert got[1] == expected[1]
    env.close()
    reference.close()


@pytest.mark.parametrize("cls", [PathFollowingEnv, CrossTrackEnv, VerticalTrackEnv])
def test_info_carries_e_h_segment_parameters_and_seeds(fmu_path, cls):
    env = cls(fmu=fmu_path, n_waypoints=3, current="training")
    obs, info = env.reset(seed=9)
    assert set(info) == {"e", "h", "segment", "parameters", "seeds"}
    assert info["seeds"] == env.episode_seeds and set(info["seeds"]) == {"path_seed", "current.seed"}
    parameters = info["parameters"]
    names = ["path_seed", "current.seed", "start.x", "start.y", "start.z", "n_waypoints", "autopilot.rudder"]
    assert env.fmu.get(names) == [parameters[k] for k in names]  # the values the FMU was initialized with
    assert parameters["current.model"] == "gauss_markov" and parameters["waypoints"] == ""
    assert [info["e"], info["h"], info["segment"]] == env.fmu.get(["e", "h", "segment"])
    segments = set()
    for _ in range(900):
        # CrossTrack steers on its course error (obs_ct[11]), VerticalTrack leaves the course to the PID
        action = np.full(env.action_space.shape, 0.0 if cls is VerticalTrackEnv else -3.0 * obs[10], np.float32)
        if cls is PathFollowingEnv:
            action[0] = 0.6
        obs, _, terminated, truncated, info = env.step(action)
        assert set(info) == ({"e", "h", "segment", "is_success"} if terminated or truncated else {"e", "h", "segment"})
        assert [info["e"], info["h"], info["segment"]] == env.fmu.get(["e", "h", "segment"])
        assert type(info["e"]) is float and type(info["segment"]) is int
        segments.add(info["segment"])
        if terminated or truncated:
            break
    if cls is not PathFollowingEnv:  # these two fly along the path, past its first waypoint
        assert len(segments) > 1
    _, info = env.reset(options={"parameters": {"u_d": 1.2}})
    assert info["parameters"]["u_d"] == 1.2 == env.fmu.get(["u_d"])[0]
    env.close()


def test_a_partner_policy_flies_the_other_fin(fmu_path):
    """Co-training: the committed cross-track agent on the rudder of the vertical-track environment, its input
    computed from its observation before each step (as auv-policy-run flies the pair), the rudder PID off."""
    from pathlib import Path

    from auv_fmu_gym.export.policy import NumpyPolicy

    root = Path(auv_fmu_gym.__file__).resolve().parents[2]
    ct = root / "policies/cross_track.json"
    policy = NumpyPolicy.load(ct)
    env = VerticalTrackEnv(fmu=fmu_path, path="test", start="waypoint", current="training", partner=str(ct))
    alone = VerticalTrackEnv(fmu=fmu_path, path="test", start="waypoint", current="training")
    assert env.fmu.input_names == ["delta_s", "delta_r"] and env._fixed["autopilot.rudder"] is False
    assert env.observation_space.shape == (16,)
    env.reset(seed=0)
    alone.reset(seed=0)
    moved = False
    for _ in range(50):
        obs_ct = np.array(env.fmu.get(policy.observation_variables))
        obs, *_ = env.step(np.array([0.1], np.float32))
        assert env.fmu.inputs[1] == pytest.approx(policy.inputs(obs_ct)[0], abs=1e-12)
        assert env.fmu.inputs[0] == pytest.approx(0.1 * math.pi / 6, rel=1e-6)
        other, *_ = alone.step(np.array([0.1], np.float32))
        moved |= not np.allclose(obs, other)
    assert moved, "the partner flies the rudder, not the PID"
    env.close()
    alone.close()
    with pytest.raises(ValueError, match=r"drives \['delta_s'\], but VerticalTrackEnv's other fin is 'delta_r'"):
        VerticalTrackEnv(fmu=fmu_path, partner=str(root / "policies/vertical_track.json"))
    with pytest.raises(ValueError, match="partner is for the PID-assisted agents"):
        PathFollowingEnv(fmu=fmu_path, partner=str(ct))

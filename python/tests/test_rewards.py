"""The reward functions against hand-computed values, and the environments' rewards against the functions."""

import math

import numpy as np
import pytest

from auv_fmu_gym import rewards
from auv_fmu_gym.envs import CrossTrackEnv, PathFollowingEnv, VerticalTrackEnv


def test_end_to_end_reward_by_hand():
    obs = [0.1, -0.2, 0.3, 0.5, -0.25, 0.4, 0.2, -0.1, 0.05, 0.04, -0.08]
    # -5e-3*0.1 - 5e-3*0.5 - 5e-4*0.25 - 5e-4*0.4 - 5e-3*0.2 - 2.5e-3*0.1 - 2.5e-3*0.05 - 5e-3*0.04 - 5e-3*0.08
    assert rewards.end_to_end(obs) == pytest.approx(-0.0053, abs=1e-15)


def test_end_to_end_reward_ignores_pitch_and_yaw():
    assert rewards.end_to_end([0, 1, -1, 0, 0, 0, 0, 0, 0, 0, 0]) == 0.0
    assert rewards.end_to_end([-1] * 11) == pytest.approx(-0.031, abs=1e-15)


def test_cross_track_reward_by_hand():
    # chi~ = 0.2, e = 0.1, rudder = 0.5:
    # -0.02 (1 - e^-0.2) - 0.05 (1 - e^-0.05) - 0.01 (1 - e^-1.25)
    expected = -0.02 * 0.18126924692201818 - 0.05 * 0.048770575499285984 - 0.01 * 0.7134952031398099
    obs = np.zeros(16)
    obs[10], obs[12], obs[11], obs[13] = 0.2, 0.1, 0.9, -0.9  # elevation and h must not count
    assert rewards.cross_track(obs, 0.5) == pytest.approx(expected, abs=1e-15)
    assert expected == pytest.approx(-0.0131988657, abs=1e-10)
    assert rewards.cross_track(np.zeros(16), 0.0) == 0.0


def test_vertical_track_reward_by_hand():
    obs = np.zeros(16)
    obs[11], obs[13], obs[10], obs[12] = 0.1, -0.2, 0.7, 0.7  # course and e must not count
    # -0.02 * 0.01 - 0.05 * 0.04 - 0.01 * 0.25
    assert rewards.vertical_track(obs, -0.5) == pytest.approx(-0.0047, abs=1e-15)
    assert rewards.vertical_track(np.ones(16), 1.0) == pytest.approx(-0.08, abs=1e-15)


@pytest.mark.parametrize(
    ("cls", "reward"),
    [
        (PathFollowingEnv, lambda o, a: rewards.end_to_end(o)),
        (CrossTrackEnv, lambda o, a: rewards.cross_track(o, min(max(a[0], -1), 1))),
        (VerticalTrackEnv, lambda o, a: rewards.vertical_track(o, min(max(a[0], -1), 1))),
    ],
)
def test_env_reward_is_the_function_of_the_fmu_observation(fmu_path, cls, reward):
    env = cls(fmu=fmu_path, path="test", start="waypoint")
    env.reset(seed=0)
    rng = np.random.default_rng(3)
    seen_penalty = False
    for k in range(300):
        action = rng.uniform(-1.5, 1.5, size=env.action_space.shape).astype(np.float32)
        if cls is PathFollowingEnv:
            action[0] = 0.7
        obs, r, terminated, truncated, _ = env.step(action)
        assert obs.shape == env.observation_space.shape
        assert r == pytest.approx(reward(obs.astype(np.float64), action.astype(np.float64)), abs=1e-7)
        assert r <= 0.0
        seen_penalty |= r < -1e-4
        assert not (terminated or truncated), k
    assert seen_penalty
    env.close()


def test_cross_track_reward_uses_clamped_action(fmu_path):
    env = CrossTrackEnv(fmu=fmu_path, path="test", start="waypoint")
    env.reset(seed=0)
    obs, r, *_ = env.step(np.array([7.0], np.float32))
    assert r == pytest.approx(rewards.cross_track(obs.astype(float), 1.0), abs=1e-7)
    assert env.fmu.get(["delta_r_cmd"])[0] == pytest.approx(math.pi / 6, abs=1e-12)
    env.close()

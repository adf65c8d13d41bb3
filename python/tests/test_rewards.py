"""The reward functions against hand-computed values, and the environments' rewards against the functions."""

import math

import numpy as np
import pytest

from auv_fmu_gym.envs import CrossTrackEnv, PathFollowingEnv, VerticalTrackEnv, rewards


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


def test_metres_variants_scale_the_track_errors_only():
    obs = np.zeros(16)
    obs[10], obs[11], obs[12], obs[13] = 0.2, 0.1, 0.01, -0.02  # e = 0.25 m, h = -0.5 m
    metric = obs.copy()
    metric[12], metric[13] = 0.25, -0.5
    assert rewards.cross_track_metres(obs, 0.3) == pytest.approx(rewards.cross_track(metric, 0.3), abs=1e-15)
    assert rewards.vertical_track_metres(obs, 0.3) == pytest.approx(rewards.vertical_track(metric, 0.3), abs=1e-15)
    # By hand: -0.02 * 0.01 - 0.05 * 0.25 - 0.01 * 0.09 (h in metres: 0.5 m squared)
    assert rewards.vertical_track_metres(obs, 0.3) == pytest.approx(-0.0136, abs=1e-15)
    e2e = [0.1, -0.2, 0.3, 0.5, -0.25, 0.4, 0.2, -0.1, 0.05, 0.04, -0.08]
    metric = [*e2e[:9], 1.0, -2.0]
    assert rewards.end_to_end_metres(e2e) == pytest.approx(rewards.end_to_end(metric), abs=1e-15)
    # Without track errors the variants are the paper's rewards.
    obs[12] = obs[13] = 0.0
    assert rewards.cross_track_metres(obs, 0.3) == rewards.cross_track(obs, 0.3)


def test_gauss_variant_adds_a_gaussian_term_on_h_in_metres():
    obs = np.zeros(16)
    obs[11], obs[13] = 0.1, -0.02  # h = -0.5 m
    # By hand: the metres reward (-0.0136 at elevator 0.3) minus 0.05 (1 - exp(-5 * 0.25))
    expected = -0.0136 - 0.05 * (1.0 - math.exp(-1.25))
    assert rewards.vertical_track_metres_gauss(obs, 0.3) == pytest.approx(expected, abs=1e-15)
    obs[13] = 0.0  # on the path the Gaussian term costs nothing
    assert rewards.vertical_track_metres_gauss(obs, 0.3) == rewards.vertical_track_metres(obs, 0.3)
    obs[13] = 0.2  # 5 m off: the Gaussian term has saturated at its weight, the quadratic one keeps growing
    gauss = rewards.vertical_track_metres_gauss(obs, 0.0) - rewards.vertical_track_metres(obs, 0.0)
    assert gauss == pytest.approx(rewards.VT_GAUSS_WEIGHT, rel=1e-9)


def test_gaussian_variant_is_the_cross_track_reward_on_the_vertical_plane():
    obs = np.zeros(16)
    obs[11], obs[13] = 0.1, -0.02  # upsilon~ = 0.1 (normalized), h = -0.5 m
    ct = np.zeros(16)
    ct[10], ct[12] = 0.1, -0.5  # the same errors in the cross-track reward's slots, e in metres
    assert rewards.vertical_track_gaussian_metres(obs, 0.3) == pytest.approx(rewards.cross_track(ct, 0.3), abs=1e-15)
    # By hand: -0.02 (1 - e^-0.05) - 0.05 (1 - e^-1.25) - 0.01 (1 - e^-0.45)
    by_hand = -0.02 * (1 - math.exp(-0.05)) - 0.05 * (1 - math.exp(-1.25)) - 0.01 * (1 - math.exp(-0.45))
    assert rewards.vertical_track_gaussian_metres(obs, 0.3) == pytest.approx(by_hand, abs=1e-15)
    obs[:] = 0.0
    obs[11], obs[13] = 1.0, 1.0
    assert rewards.vertical_track_gaussian_metres(obs, 1.0) > -0.0801, "bounded"


def test_wide_variant_prices_the_metres_the_narrow_gaussian_does_not():
    obs = np.zeros(16)
    obs[11] = 0.1
    for h, wide in ((0.0, 0.0), (1.0, -0.05 * (1 - math.exp(-0.5))), (2.0, -0.05 * (1 - math.exp(-2.0)))):
        obs[13] = h / 25.0
        extra = rewards.vertical_track_gaussian_wide_metres(obs, 0.3) - rewards.vertical_track_gaussian_metres(obs, 0.3)
        assert extra == pytest.approx(wide, abs=1e-15)
    obs[13] = 1.0 / 25.0
    one = rewards.vertical_track_gaussian_wide_metres(obs, 0.0)
    obs[13] = 2.0 / 25.0
    assert rewards.vertical_track_gaussian_wide_metres(obs, 0.0) < one - 0.02, "2 m costs more than 1 m"


def test_env_refuses_an_unknown_reward_variant(fmu_path):
    with pytest.raises(
        ValueError,
        match="reward must be one of paper, metres, metres-smooth, metres-gauss, metres-gauss-smooth, "
        "metres-gaussian, metres-gaussian-wide, track, track-heavy, not 'meters'",
    ):
        CrossTrackEnv(fmu=fmu_path, reward="meters")
    with pytest.raises(ValueError, match="'track' is not defined for CrossTrackEnv"):
        CrossTrackEnv(fmu=fmu_path, reward="track")
    with pytest.raises(ValueError, match="not end to end"):
        PathFollowingEnv(fmu=fmu_path, reward="metres-smooth")
    with pytest.raises(ValueError, match="'metres-gauss-smooth' is not defined for CrossTrackEnv"):
        CrossTrackEnv(fmu=fmu_path, reward="metres-gauss-smooth")


def test_smooth_variant_charges_the_fin_change(fmu_path):
    env = VerticalTrackEnv(fmu=fmu_path, path="test", start="waypoint", reward="metres-smooth")
    env.reset(seed=0)
    previous = 0.0
    for a in (0.5, -0.3, -0.3, 2.0):
        obs, r, *_ = env.step(np.array([a], np.float32))
        fin = min(max(a, -1.0), 1.0)
        expected = rewards.vertical_track_metres(obs.astype(np.float64), fin) - 0.05 * (fin - previous) ** 2
        assert r == pytest.approx(expected, rel=1e-6, abs=1e-7)
        previous = fin
    env.reset(seed=1)  # a new episode starts from a fin of 0
    obs, r, *_ = env.step(np.array([0.5], np.float32))
    assert r == pytest.approx(rewards.vertical_track_metres(obs.astype(np.float64), 0.5) - 0.05 * 0.25, rel=1e-6)
    env.close()


def test_fin_rate_weight_sets_the_smooth_cost(fmu_path):
    env = VerticalTrackEnv(fmu=fmu_path, path="test", start="waypoint", reward="metres-smooth", fin_rate_weight=-1.5)
    env.reset(seed=0)
    obs, r, *_ = env.step(np.array([0.4], np.float32))
    assert r == pytest.approx(rewards.vertical_track_metres(obs.astype(np.float64), 0.4) - 1.5 * 0.16, rel=1e-6)
    env.close()
    with pytest.raises(
        ValueError, match="fin_rate_weight is the weight of the -smooth variants' cost, not of 'metres'"
    ):
        VerticalTrackEnv(fmu=fmu_path, reward="metres", fin_rate_weight=-1.0)


@pytest.mark.parametrize(
    ("cls", "reward"),
    [
        (PathFollowingEnv, lambda o, a: rewards.end_to_end(o)),
        ((VerticalTrackEnv, "metres"), lambda o, a: rewards.vertical_track_metres(o, min(max(a[0], -1), 1))),
        ((CrossTrackEnv, "metres"), lambda o, a: rewards.cross_track_metres(o, min(max(a[0], -1), 1))),
        (
            (VerticalTrackEnv, "metres-gaussian"),
            lambda o, a: rewards.vertical_track_gaussian_metres(o, min(max(a[0], -1), 1)),
        ),
        (
            (VerticalTrackEnv, "metres-gaussian-wide"),
            lambda o, a: rewards.vertical_track_gaussian_wide_metres(o, min(max(a[0], -1), 1)),
        ),
        (
            (VerticalTrackEnv, "metres-gauss"),
            lambda o, a: rewards.vertical_track_metres_gauss(o, min(max(a[0], -1), 1)),
        ),
        (CrossTrackEnv, lambda o, a: rewards.cross_track(o, min(max(a[0], -1), 1))),
        (VerticalTrackEnv, lambda o, a: rewards.vertical_track(o, min(max(a[0], -1), 1))),
    ],
)
def test_env_reward_is_the_function_of_the_fmu_observation(fmu_path, cls, reward):
    cls, variant = cls if isinstance(cls, tuple) else (cls, "paper")
    env = cls(fmu=fmu_path, path="test", start="waypoint", reward=variant)
    env.reset(seed=0)
    rng = np.random.default_rng(3)
    seen_penalty = False
    for k in range(300):
        action = rng.uniform(-1.5, 1.5, size=env.action_space.shape).astype(np.float32)
        if cls is PathFollowingEnv:
            action[0] = 0.7
        obs, r, terminated, truncated, _ = env.step(action)
        assert obs.shape == env.observation_space.shape
        # abs for the paper's rewards, rel for the metres variants (the float32 observation times 25 m, squared)
        assert r == pytest.approx(reward(obs.astype(np.float64), action.astype(np.float64)), rel=1e-6, abs=1e-7)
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

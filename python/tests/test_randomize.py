"""Training under uncertainty (envs/randomize.py) draws from the runtime's definitions: the marginals of the
training sampler (numpy) and of the runtime's scenario expansion (SplitMix64) agree over thousands of draws, for
the robust suite's conditions and for the forms it does not use (a common factor, an Integer range); and an
environment hands each episode's draw to the FMU and reports it."""

from __future__ import annotations

import math
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest
from scipy import stats

import auv_fmu_gym  # noqa: F401  (registers the environments)
from auv_fmu_gym import suite
from auv_fmu_gym.envs.randomize import Randomizer
from auv_fmu_gym.fmu import load_model

N = 4000
ROOT = Path(__file__).resolve().parents[2]


def runtime_draws(condition: str, suites_file=None, suite_name: str = "robust") -> list[dict]:
    """The runtime's expansion of the first N train scenarios of `condition`: their parameters and factors."""
    doc = suite.expansion(suite_name, "train", [condition], limit=N, suites_file=suites_file)
    return doc["scenarios"]


def python_draws(condition: str, suites_file=None, suite_name: str = "robust") -> list[dict]:
    r = Randomizer(load_model(), suite_name, [condition], suites_file)
    rng = np.random.default_rng(0)
    return [r.draw(rng) for _ in range(N)]


def same_distribution(a, b, what: str) -> None:
    """Two-sample Kolmogorov-Smirnov at 4000 draws a side: a wrong spread of 10% or a uniform factor instead of a
    log-uniform one is rejected (p well below 1e-4); two samplers of one distribution pass."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    assert stats.ks_2samp(a, b).pvalue > 1e-3, what


@pytest.mark.parametrize("condition", ["mismatch-30", "actuators", "all", "payload-severe", "combined-severe"])
def test_the_two_samplers_have_the_same_marginals(condition):
    rust, py = runtime_draws(condition), python_draws(condition)
    names = sorted(rust[0]["parameters"].keys() & set(py[0]["parameters"]))
    drawn = [n for n in names if n.startswith(("vehicle.", "sensor.", "actuator."))]
    assert drawn, condition
    assert {n for n in rust[0]["parameters"] if n.startswith(("vehicle.", "sensor.", "actuator."))} == set(drawn)
    for n in drawn:
        r = [s["parameters"][n] for s in rust]
        p = [d["parameters"][n] for d in py]
        if np.ptp(r) == 0:  # a fixed value: the same one
            assert set(p) == {r[0]}, n
        else:
            same_distribution(r, p, f"{condition}: {n}")
    if condition in ("mismatch-30", "all"):
        spread = math.log1p(0.3)
        for n in ("vehicle.m", "vehicle.x_u", "vehicle.thrust_max"):
            logs = np.log([s["factors"][n] for s in rust])
            # log-uniform on [-ln 1.3, ln 1.3]: bounded, mean 0, variance spread^2 / 3
            assert logs.min() >= -spread and logs.max() <= spread, n
            assert abs(logs.mean()) < 4 * spread / math.sqrt(3 * N), n
            assert logs.var() == pytest.approx(spread**2 / 3, rel=0.06), n
            # the value is the nominal times the factor, so the sign and the rule are kept
            nominal = float(load_model().variable(n).start)
            assert all(s["parameters"][n] == nominal * s["factors"][n] for s in rust[:50]), n


def test_a_common_factor_and_an_integer_range(tmp_path):
    text = (ROOT / "configs" / "scenarios.toml").read_text()
    text = text.replace(
        'name = "actuators"\npath = "random"\nn_waypoints = 12\ncurrent = "calm"\n'
        "actuator = { thrust_time_constant = [0.2, 1.0], fin_rate_limit = [0.5, 1.5], delay = 1 }",
        'name = "actuators"\npath = "random"\nn_waypoints = 12\ncurrent = "calm"\n'
        'vehicle = [{ groups = ["damping"], p = 0.2, common = true }]\n'
        "actuator = { delay = [0, 3] }",
    )
    assert "common = true" in text
    text = text[: text.index('[[robust.conditions]]\nname = "all"')]  # they include the damping again
    file = tmp_path / "scenarios.toml"
    file.write_text(text)
    rust, py = runtime_draws("actuators", file), python_draws("actuators", file)
    for draws in (rust, py):
        # one factor for the whole group, per scenario
        assert all(len({round(f, 15) for f in d["factors"].values()}) == 1 for d in draws)
        assert {d["parameters"]["actuator.delay"] for d in draws} == {0, 1, 2, 3}
        assert all(isinstance(d["parameters"]["actuator.delay"], int) for d in draws)
    same_distribution(
        [d["factors"]["vehicle.x_u"] for d in rust], [d["factors"]["vehicle.x_u"] for d in py], "common factor"
    )
    counts = [np.bincount([d["parameters"]["actuator.delay"] for d in draws], minlength=4) for draws in (rust, py)]
    assert stats.chisquare(counts[0], counts[1] * (N / counts[1].sum())).pvalue > 1e-3
    assert all(abs(c - N / 4) < 5 * math.sqrt(N / 4) for c in counts[1])


def test_given_and_ranged_factors(tmp_path):
    """Version 3: a given factor moves every coefficient of its groups by exactly it, in both samplers (the
    operational conditions); a factor range draws log-uniformly within it, one factor per coefficient."""
    for draws in (runtime_draws("combined-severe")[:50], python_draws("combined-severe")[:50]):
        for d in draws:
            f = d["factors"]
            assert f["vehicle.m"] == f["vehicle.inertia_scale"] == 1.3 and f["vehicle.z_g"] == 1.92
            assert f["vehicle.x_uu"] == f["vehicle.n_r"] == 1.6 and f["vehicle.c_lf"] == 0.5
            assert f["vehicle.thrust_max"] == 0.6 and "vehicle.added_mass_scale" not in f
            assert d["parameters"]["vehicle.thrust_max"] == pytest.approx(14.0 * 0.6, rel=1e-15)
    text = (ROOT / "configs" / "scenarios.toml").read_text()
    given = 'vehicle = [{ groups = ["damping"], factor = 1.25 }]'
    assert given in text
    file = tmp_path / "scenarios.toml"
    file.write_text(text.replace(given, 'vehicle = [{ groups = ["damping"], factor = [1.1, 1.4] }]'))
    rust, py = runtime_draws("fouling-moderate", file), python_draws("fouling-moderate", file)
    for draws in (rust, py):
        logs = np.log([d["factors"]["vehicle.x_u"] for d in draws])
        assert logs.min() >= math.log(1.1) and logs.max() <= math.log(1.4)
        # one factor per coefficient: two coefficients of a scenario differ
        assert all(d["factors"]["vehicle.x_u"] != d["factors"]["vehicle.z_w"] for d in draws[:50])
    same_distribution(
        [d["factors"]["vehicle.x_u"] for d in rust], [d["factors"]["vehicle.x_u"] for d in py], "factor range"
    )
    # log-uniform, not uniform: the mean of the logs is the middle of the log range
    logs = np.log([d["factors"]["vehicle.x_u"] for d in rust])
    middle, width = (math.log(1.1) + math.log(1.4)) / 2, math.log(1.4) - math.log(1.1)
    assert abs(logs.mean() - middle) < 4 * width / math.sqrt(12 * N)


def test_the_streams_are_the_scenarios_own():
    """Neighbouring scenarios draw different vehicles (a stream is keyed by the scenario's seed and a tag), and
    adding sensors and actuators to a condition leaves its vehicle draws as they were."""
    mismatch, everything = runtime_draws("mismatch-30")[:50], runtime_draws("all")[:50]
    factors = [s["factors"]["vehicle.m"] for s in mismatch]
    assert len(set(factors)) == len(factors)
    assert [s["factors"] for s in mismatch] == [s["factors"] for s in everything]
    seeds = [s["parameters"]["sensor.seed"] for s in everything]
    assert len(set(seeds)) == len(seeds)


def test_an_environment_hands_each_episode_its_draw():
    env = gym.make("auv_fmu/CrossTrack-v0", randomize={"suite": "robust", "conditions": ["all"]}).unwrapped
    try:
        _, info = env.reset(seed=11)
        drawn = info["uncertainty"]
        assert drawn["condition"] == "all" and len(drawn["factors"]) == 28
        names = ["vehicle.m", "vehicle.x_u", "actuator.delay", "actuator.fin_rate_limit", "sensor.noise.position"]
        got = env.fmu.get(names)
        assert got == pytest.approx([drawn["parameters"][n] for n in names], rel=0, abs=0)
        assert info["parameters"]["vehicle.m"] == drawn["parameters"]["vehicle.m"]
        first = drawn["parameters"]["vehicle.m"]
        _, info = env.reset()
        assert info["uncertainty"]["parameters"]["vehicle.m"] != first
        _, info = env.reset(seed=11)
        assert info["uncertainty"]["parameters"]["vehicle.m"] == first
        for _ in range(20):
            env.step(env.action_space.sample())
    finally:
        env.close()
    with pytest.raises(ValueError, match="randomize takes"):
        gym.make("auv_fmu/CrossTrack-v0", randomize={"suite": "robust", "condition": ["all"]})
    with pytest.raises(suite.SuiteError, match="no condition"):
        gym.make("auv_fmu/CrossTrack-v0", randomize={"suite": "robust", "conditions": ["storm"]})

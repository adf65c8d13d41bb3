"""Results across seeds: the paired matrix, rliable's interquartile mean and interval, curves and thresholds."""

import numpy as np
import pytest

from auv_fmu_gym.evaluation import seeds
from auv_fmu_gym.evaluation.seeds import band, iqm, paired_matrix, steps_to_reach


def test_paired_matrix_pairs_each_seed_with_the_baseline_on_the_same_scenario():
    rows = [
        {"controller": c, "condition": k, "index": i, "rms_e": v}
        for c, k, i, v in [
            ("pid", "calm", 0, 1.0),
            ("pid", "calm", 1, 2.0),
            ("pid", "calm", 2, 3.0),
            ("s0", "calm", 0, 0.5),
            ("s0", "calm", 1, 2.5),
            ("s0", "calm", 2, None),  # a missing metric drops scenario 2 for every seed
            ("s1", "calm", 0, 1.5),
            ("s1", "calm", 1, 1.0),
            ("s1", "calm", 2, 3.0),
            ("s0", "current", 0, 9.0),
        ]
    ]
    m = paired_matrix(rows, ["s0", "s1"], "pid", "calm", "rms_e")
    np.testing.assert_array_equal(m, [[-0.5, 0.5], [0.5, -1.0]])


def test_iqm_is_the_mean_of_the_middle_half_with_an_interval_around_it():
    rng = np.random.default_rng(0)
    m = rng.normal(1.0, 0.1, size=(5, 100))
    m[0, :] = 50.0  # one wild seed: the IQM barely moves, the mean would
    flat = np.sort(m.ravel())
    r = iqm(m, reps=500)
    assert r["iqm"] == pytest.approx(flat[125:375].mean(), rel=1e-12)
    assert r["ci_low"] < r["iqm"] < r["ci_high"] and r["ci_high"] < 1.2
    assert (r["runs"], r["tasks"]) == (5, 100)
    assert iqm(-m, reps=500)["ci_high"] < 0
    # Reproducible for a seed (rliable's own bootstrap ignores its random_state), and the global stream left alone.
    state = np.random.get_state()[1].copy()  # noqa: NPY002
    assert iqm(m, reps=300, seed=4) == iqm(m, reps=300, seed=4)
    assert iqm(m, reps=300, seed=4) != iqm(m, reps=300, seed=5)
    np.testing.assert_array_equal(np.random.get_state()[1], state)  # noqa: NPY002


def test_band_and_steps_to_reach():
    x = np.array([0.0, 10.0, 20.0])
    curves = [(x, np.array([0.0, 1.0, 2.0])), (x, np.array([0.0, 2.0, 4.0])), (x + 5, np.array([1.0, 1.0, 1.0]))]
    b = band(curves, points=3)
    np.testing.assert_allclose(b["x"], [5.0, 12.5, 20.0])
    np.testing.assert_allclose(b["median"], [1.0, 1.25, 2.0])
    assert steps_to_reach(x, np.array([-3.0, -1.0, -2.0]), -1.5) == 10.0
    assert steps_to_reach(x, np.array([-3.0, -2.0, -2.0]), -1.5) is None


def test_write_report_writes_markdown_and_figures(tmp_path):
    import json

    from auv_fmu_gym.evaluation.seeds import write_report

    text = write_report(tmp_path, ["| a |", "|---|"], {"x": 1.5}, "seeds.json")
    assert text == "| a |\n|---|\n" == (tmp_path / "results.md").read_text()
    assert json.loads((tmp_path / "seeds.json").read_text()) == {"x": 1.5}


def test_the_two_level_interval_holds_the_spread_between_seeds():
    """Five seeds whose means differ by far more than their scenarios spread: rliable's stratified interval stays
    about as narrow as one seed's, the two-level one covers the seeds' spread; the IQM point is rliable's."""
    rng = np.random.default_rng(1)
    offsets = np.array([-0.02, -0.01, 0.0, 0.01, 0.02])
    matrix = offsets[:, None] + rng.normal(0.0, 0.002, (5, 100))
    stratified = seeds.iqm(matrix, reps=2000)
    two = seeds.two_level(matrix, reps=2000)
    assert two["iqm"] == pytest.approx(stratified["iqm"], abs=1e-12)
    assert two["seeds"] == 5 and len(two["per_seed"]) == 5
    narrow = stratified["ci_high"] - stratified["ci_low"]
    wide = two["ci_high"] - two["ci_low"]
    assert wide > 5 * narrow, (narrow, wide)
    assert two["ci_low"] < -0.005 and two["ci_high"] > 0.005
    # Identical seeds: the two intervals agree to the scenarios' own spread.
    same = np.tile(rng.normal(0.0, 0.01, 100), (5, 1))
    assert seeds.two_level(same, reps=2000)["ci_high"] - seeds.two_level(same, reps=2000)["ci_low"] < 0.01
    # Deterministic for a seed.
    assert seeds.two_level(matrix, reps=500, seed=3) == seeds.two_level(matrix, reps=500, seed=3)


def test_fewer_than_five_seeds_give_the_per_seed_values_and_no_interval():
    matrix = np.array([[0.1, 0.2, 0.3, 0.4], [1.0, 1.0, 1.0, 1.0], [-0.5, -0.5, 0.5, 0.5]])
    out = seeds.two_level(matrix, statistic="mean")
    assert out["ci_low"] is None and out["ci_high"] is None and "fewer than 5" in out["method"]
    assert out["per_seed"] == pytest.approx([0.25, 1.0, 0.0])
    assert seeds.fmt({**out, "iqm": out["mean"]}) == "+0.417 (seeds: +0.250, +1.000, +0.000)"
    with pytest.raises(ValueError, match="iqm or mean"):
        seeds.two_level(matrix, statistic="median")


def test_method_table_pairs_every_method_with_every_baseline_and_levels_table_reads_the_means():
    # five seeds, each 0.1 m worse in rms_e than baseline "b" and 0.2 m better than "c", on 20 scenarios
    rows = []
    for i in range(20):
        rows += [
            {"controller": "b", "condition": "x", "index": i, "rms_e": 1.0 + 0.01 * i},
            {"controller": "c", "condition": "x", "index": i, "rms_e": 1.3 + 0.01 * i},
        ]
        rows += [{"controller": f"m-s{k}", "condition": "x", "index": i, "rms_e": 1.1 + 0.01 * i} for k in range(5)]
    lines, figures = seeds.method_table(rows, {"m": [f"m-s{k}" for k in range(5)]}, ["b", "c"], ["x"], ("rms_e",))
    assert len(lines) == 2 + 2
    assert figures["m"]["x/b"]["rms_e"]["iqm"] == pytest.approx(0.1)
    assert figures["m"]["x/c"]["rms_e"]["ci_high"] == pytest.approx(-0.2)
    assert "| m | x | c | -0.200 [-0.200, -0.200] |" in lines
    statistics = [{"controller": "b", "condition": "x", "metrics": {"rms_e": {"mean": 1.095}, "rms_h": {"mean": 2.0}}}]
    assert seeds.levels_table(statistics, ["b"], ["x"], ("rms_e", "rms_h"))[-1] == "| b | 1.095, 2.000 |"

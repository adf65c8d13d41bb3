"""Results across training seeds: interquartile means with stratified bootstrap intervals (rliable), learning
curves as the median with an interquartile band, and the steps each seed needs to reach a baseline's score.

A claim about an agent is a figure over several seeds on scenarios it was neither trained nor selected on. Here
the unit of the statistics is (seed, scenario): for each seed's controller and each test scenario, the paired
difference of a metric against the baseline flown on the same scenario. `iqm` reports the interquartile mean of
those differences over every seed and scenario. Two intervals: rliable's stratified bootstrap (`iqm`: runs
resampled within each scenario), which the experiments so far published, and the two-level bootstrap
(`two_level`: seeds, then scenarios within each seed), which a claim about a method needs: it holds the spread
between training seeds, and it refuses to give an interval for fewer than five seeds.
"""

from __future__ import annotations

import csv
import gzip
import json
from pathlib import Path
from typing import Any

import numpy as np

BOOTSTRAP_REPS = 5000
# Fewer seeds than this give no interval about a method: 3 seeds have only 10 distinct resamples of seeds.
MIN_SEEDS = 5


def paired_matrix(
    rows: list[dict[str, Any]], controllers: list[str], baseline: str, condition: str, metric: str
) -> np.ndarray:
    """(seeds, scenarios) array of `metric`(controller) - `metric`(baseline) on the same scenarios of
    `condition`, one row per controller (seed) in `controllers`' order; a scenario is dropped for all if any of
    them (or the baseline) lacks the metric there."""
    table: dict[tuple[str, int], float | None] = {}
    for r in rows:
        if r["condition"] == condition:
            table[(r["controller"], r["index"])] = r.get(metric)
    indices = sorted({i for (c, i) in table if c == baseline})
    keep = [i for i in indices if all(table.get((c, i)) is not None for c in [baseline, *controllers])]
    return np.array([[table[(c, i)] - table[(baseline, i)] for i in keep] for c in controllers], float)


def iqm(matrix: np.ndarray, reps: int = BOOTSTRAP_REPS, seed: int = 0) -> dict[str, float]:
    """The interquartile mean of a (runs, tasks) matrix with rliable's stratified-bootstrap 95% interval."""
    from rliable import library as rly
    from rliable import metrics

    # rliable 1.2's StratifiedBootstrap draws its indices from numpy's global generator (`np.random.choice` in
    # `update_indices`), whatever `random_state` says: seed that for the call, and give its state back after.
    saved = np.random.get_state()  # noqa: NPY002 (the legacy global stream is what rliable draws from)
    np.random.seed(seed)  # noqa: NPY002
    try:
        point, interval = rly.get_interval_estimates(
            {"x": matrix},
            lambda x: np.array([metrics.aggregate_iqm(x)]),
            reps=reps,
            random_state=np.random.RandomState(seed),  # the arch bootstrap rliable wraps takes a RandomState
        )
    finally:
        np.random.set_state(saved)  # noqa: NPY002
    return {
        "iqm": float(point["x"][0]),
        "ci_low": float(interval["x"][0][0]),
        "ci_high": float(interval["x"][1][0]),
        "runs": int(matrix.shape[0]),
        "tasks": int(matrix.shape[1]),
    }


def _iqm(values: np.ndarray) -> float:
    """The mean of the middle half (rliable's `aggregate_iqm`: the 25% trimmed mean of every value)."""
    v = np.sort(np.ravel(values))
    n = v.size
    cut = int(np.floor(0.25 * n))
    return float(v[cut : n - cut].mean()) if n - 2 * cut > 0 else float(v.mean())


def two_level(
    matrix: np.ndarray, statistic: str = "iqm", reps: int = BOOTSTRAP_REPS, seed: int = 0, min_seeds: int = MIN_SEEDS
) -> dict[str, Any]:
    """A (seeds, scenarios) matrix's IQM (or mean) with a two-level bootstrap 95% interval: each resample draws
    the seeds with replacement, then, within each seed drawn, its scenarios with replacement, so the interval holds
    the spread between training seeds as well as between scenarios (rliable's default resamples runs within fixed
    scenarios and, with few seeds, is about as narrow as one seed's). With fewer than `min_seeds` seeds there is no
    interval: the per-seed values are reported instead."""
    if statistic not in ("iqm", "mean"):
        raise ValueError(f"statistic {statistic!r}: iqm or mean")
    f = _iqm if statistic == "iqm" else (lambda x: float(np.mean(x)))
    matrix = np.asarray(matrix, float)
    seeds, scenarios = matrix.shape
    out: dict[str, Any] = {
        statistic: f(matrix),
        "per_seed": [f(row) for row in matrix],
        "seeds": seeds,
        "scenarios": scenarios,
        "method": f"two-level bootstrap ({reps} resamples: seeds, then scenarios within each seed)",
    }
    if seeds < min_seeds:
        out.update(ci_low=None, ci_high=None, method=f"no interval: {seeds} seeds, fewer than {min_seeds}")
        return out
    rng = np.random.default_rng(seed)
    values = np.empty(reps)
    for k in range(reps):
        chosen = rng.integers(0, seeds, seeds)
        picks = rng.integers(0, scenarios, (seeds, scenarios))
        values[k] = f(matrix[chosen[:, None], picks])
    out["ci_low"], out["ci_high"] = (float(q) for q in np.percentile(values, [2.5, 97.5]))
    return out


def read_validation(run: str | Path) -> tuple[np.ndarray, np.ndarray]:
    """(timesteps, score) of a run's validation.csv."""
    with open(Path(run) / "validation.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    return np.array([float(r["timesteps"]) for r in rows]), np.array([float(r["score"]) for r in rows])


def read_progress(run: str | Path, column: str = "rollout/ep_rew_mean") -> tuple[np.ndarray, np.ndarray]:
    """(timesteps, column) of a run's progress.csv, the rows where the column is logged; a committed training log
    (progress.csv.gz beside run.json, as the experiments keep them) is read the same way."""
    plain = Path(run) / "progress.csv"
    opener = (lambda: open(plain, newline="")) if plain.is_file() else (lambda: gzip.open(f"{plain}.gz", "rt"))
    with opener() as f:
        rows = [r for r in csv.DictReader(f) if r.get(column) not in (None, "")]
    return np.array([float(r["time/total_timesteps"]) for r in rows]), np.array([float(r[column]) for r in rows])


def band(curves: list[tuple[np.ndarray, np.ndarray]], points: int = 200) -> dict[str, np.ndarray]:
    """Median and interquartile band of several (x, y) curves on a common grid over the x-range they all cover
    (linear interpolation between logged points)."""
    start = max(float(x[0]) for x, _ in curves)
    stop = min(float(x[-1]) for x, _ in curves)
    grid = np.linspace(start, stop, points)
    ys = np.array([np.interp(grid, x, y) for x, y in curves])
    q25, median, q75 = np.percentile(ys, [25, 50, 75], axis=0)
    return {"x": grid, "median": median, "q25": q25, "q75": q75}


def steps_to_reach(timesteps: np.ndarray, scores: np.ndarray, target: float) -> float | None:
    """The first logged step at which the score is at least `target`, or None if it never is."""
    hit = np.nonzero(scores >= target)[0]
    return float(timesteps[hit[0]]) if hit.size else None


def method_table(
    rows: list[dict[str, Any]],
    methods: dict[str, list[str]],
    baselines: list[str],
    conditions: list[str],
    metrics: tuple[str, ...],
) -> tuple[list[str], dict[str, dict[str, dict[str, Any]]]]:
    """Methods over seeds against baselines, the table of an experiment's test stage: for each method (its seeds'
    controller labels in `methods`), condition and baseline, every metric's IQM over (seed, scenario) of
    (controller - baseline) with the two-level interval. Returns the markdown lines and
    {method: {"CONDITION/BASELINE": {metric: two_level figures}}}."""
    lines = [
        "| method | condition | baseline | " + " | ".join(f"d {m}" for m in metrics) + " |",
        "|---" * (3 + len(metrics)) + "|",
    ]
    figures: dict[str, dict[str, dict[str, Any]]] = {}
    for method, labels in methods.items():
        figures[method] = {}
        for condition in conditions:
            for baseline in baselines:
                cell = {m: two_level(paired_matrix(rows, labels, baseline, condition, m)) for m in metrics}
                figures[method][f"{condition}/{baseline}"] = cell
                lines.append(
                    f"| {method} | {condition} | {baseline} | " + " | ".join(fmt(cell[m]) for m in metrics) + " |"
                )
    return lines, figures


def levels_table(
    statistics: list[dict[str, Any]], labels: list[str], conditions: list[str], metrics: tuple[str, ...]
) -> list[str]:
    """A suite document's `statistics` as one markdown row per controller: per condition the means of `metrics`."""
    levels = {(g["controller"], g["condition"]): g["metrics"] for g in statistics}
    lines = ["| controller | " + " | ".join(conditions) + " |", "|---" * (1 + len(conditions)) + "|"]
    for label in labels:
        cells = [", ".join(f"{levels[(label, c)][m]['mean']:.3f}" for m in metrics) for c in conditions]
        lines.append(f"| {label} | " + " | ".join(cells) + " |")
    return lines


def fmt(x: dict[str, Any], digits: int = 3) -> str:
    """`iqm [low, high]`; without an interval (too few seeds), the per-seed values."""
    point = x["iqm"] if "iqm" in x else x["mean"]
    if x.get("ci_low") is None:
        return f"{point:+.{digits}f} (seeds: {', '.join(f'{v:+.{digits}f}' for v in x['per_seed'])})"
    return f"{point:+.{digits}f} [{x['ci_low']:+.{digits}f}, {x['ci_high']:+.{digits}f}]"


def write_report(out: str | Path, lines: list[str], summary: dict[str, Any], summary_name: str = "summary.json") -> str:
    """Writes an experiment's markdown (`results.md`) and its figures as JSON beside it; returns the markdown."""
    out = Path(out)
    (out / summary_name).write_text(json.dumps(summary, indent=1) + "\n")
    text = "\n".join(lines) + "\n"
    (out / "results.md").write_text(text)
    return text

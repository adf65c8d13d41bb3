"""Results across training seeds: interquartile means with stratified bootstrap intervals (rliable), learning
curves as the median with an interquartile band, and the steps each seed needs to reach a baseline's score.

A claim about an agent is a figure over several seeds on scenarios it was neither trained nor selected on. Here
the unit of the statistics is (seed, scenario): for each seed's controller and each test scenario, the paired
difference of a metric against the baseline flown on the same scenario. `iqm` reports the interquartile mean of
those differences over every seed and scenario, and rliable's stratified bootstrap (runs resampled within each
scenario) gives its 95% interval: the spread of the seeds is in the interval, not hidden behind one seed.
"""

from __future__ import annotations

import csv
import json
from pathlib import Path
from typing import Any

import numpy as np

BOOTSTRAP_REPS = 5000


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

    point, interval = rly.get_interval_estimates(
        {"x": matrix},
        lambda x: np.array([metrics.aggregate_iqm(x)]),
        reps=reps,
        random_state=np.random.RandomState(seed),  # the arch bootstrap rliable wraps takes a RandomState
    )
    return {
        "iqm": float(point["x"][0]),
        "ci_low": float(interval["x"][0][0]),
        "ci_high": float(interval["x"][1][0]),
        "runs": int(matrix.shape[0]),
        "tasks": int(matrix.shape[1]),
    }


def read_validation(run: str | Path) -> tuple[np.ndarray, np.ndarray]:
    """(timesteps, score) of a run's validation.csv."""
    with open(Path(run) / "validation.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    return np.array([float(r["timesteps"]) for r in rows]), np.array([float(r["score"]) for r in rows])


def read_progress(run: str | Path, column: str = "rollout/ep_rew_mean") -> tuple[np.ndarray, np.ndarray]:
    """(timesteps, column) of a run's progress.csv, the rows where the column is logged."""
    with open(Path(run) / "progress.csv", newline="") as f:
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


def fmt(x: dict[str, float], digits: int = 3) -> str:
    return f"{x['iqm']:+.{digits}f} [{x['ci_low']:+.{digits}f}, {x['ci_high']:+.{digits}f}]"


def write_report(out: str | Path, lines: list[str], summary: dict[str, Any], summary_name: str = "summary.json") -> str:
    """Writes an experiment's markdown (`results.md`) and its figures as JSON beside it; returns the markdown."""
    out = Path(out)
    (out / summary_name).write_text(json.dumps(summary, indent=1) + "\n")
    text = "\n".join(lines) + "\n"
    (out / "results.md").write_text(text)
    return text

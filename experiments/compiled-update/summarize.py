"""The compiled update against LeanPPO's over seeds: each run's best validation score (the score its checkpoint was
selected on, the validation split only), the difference of the means (jax - lean) with a seed-level 95% bootstrap
interval (the seeds of each arm resampled, 20,000 times) and Welch's t interval beside it; the wall times.

`python experiments/compiled-update/summarize.py` (after run.sh jax and run.sh lean) writes results.md beside it and
copies each run's run.json, progress.csv and validation.csv into training/.
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import numpy as np
from scipy import stats

HERE = Path(__file__).resolve().parent
RUNS = HERE.parents[1] / "runs" / "compiled-update"
ARMS = ("lean", "jax")
CASES = (
    ("CrossTrack", "fast", "mean paper return"),
    ("PathColav", "colav-paper", "success rate, expert level"),
)


def seeds_of(agent: str, preset: str) -> list[int]:
    """The seeds both arms finished."""
    done = [
        {int(p.parent.name.rsplit("seed", 1)[1]) for p in RUNS.glob(f"{agent}-{preset}-{impl}-seed*/run.json")}
        for impl in ARMS
    ]
    return sorted(done[0] & done[1])


def load(agent: str, preset: str, impl: str, seeds: list[int]) -> list[dict]:
    runs = []
    for seed in seeds:
        folder = RUNS / f"{agent}-{preset}-{impl}-seed{seed}"
        run = json.loads((folder / "run.json").read_text())
        runs.append(run)
        target = HERE / "training" / folder.name
        target.mkdir(parents=True, exist_ok=True)
        for name in ("run.json", "progress.csv", "validation.csv"):
            if (folder / name).is_file():
                shutil.copy2(folder / name, target / name)
    return runs


def interval(a: np.ndarray, b: np.ndarray, n: int = 20_000) -> tuple[float, float]:
    """The 2.5% and 97.5% quantiles of mean(b*) - mean(a*), each arm's seeds resampled with replacement."""
    rng = np.random.default_rng(2026)
    da = a[rng.integers(0, len(a), (n, len(a)))].mean(axis=1)
    db = b[rng.integers(0, len(b), (n, len(b)))].mean(axis=1)
    return tuple(float(q) for q in np.quantile(db - da, [0.025, 0.975]))


def main() -> None:
    lines = [
        "# The compiled update against SB3's (LeanPPO's) over seeds",
        "",
        "Written by `summarize.py` from the runs of `run.sh jax` and `run.sh lean` (both on the native vector",
        "environment, one thread, two trainings at a time on the 2-core machine beside other work: the wall times",
        "are contended and only roughly comparable; the speed figures are `make bench`'s). Each score is the run's",
        "best validation score, the one its checkpoint was selected on (validation split only; no test split flown).",
        "",
    ]
    summary = {}
    for agent, preset, score in CASES:
        seeds = seeds_of(agent, preset)
        runs = {impl: load(agent, preset, impl, seeds) for impl in ARMS}
        scores = {impl: np.array([r["validation_score"] for r in runs[impl]], float) for impl in ARMS}
        walls = {impl: [r["wall_seconds"] for r in runs[impl]] for impl in ARMS}
        lo, hi = interval(scores["lean"], scores["jax"])
        diff = float(scores["jax"].mean() - scores["lean"].mean())
        welch = stats.ttest_ind(scores["jax"], scores["lean"], equal_var=False)
        ci = welch.confidence_interval(0.95)
        lines += [
            f"## {agent}, `{preset}` ({runs['jax'][0]['timesteps']:,} steps, {len(seeds)} seeds; score: {score})",
            "",
            "| seed | lean | jax | wall lean (s) | wall jax (s) |",
            "|---|---|---|---|---|",
        ]
        for k, seed in enumerate(seeds):
            lines.append(
                f"| {seed} | {scores['lean'][k]:.4f} | {scores['jax'][k]:.4f} | {walls['lean'][k]:.0f} | "
                f"{walls['jax'][k]:.0f} |"
            )
        lines += [
            (
                f"| mean | {scores['lean'].mean():.4f} | {scores['jax'].mean():.4f} | {np.mean(walls['lean']):.0f} | "
                f"{np.mean(walls['jax']):.0f} |"
            ),
            "",
            (
                f"Difference of the means, jax - lean: **{diff:+.4f}**, seed-level 95% bootstrap interval "
                f"[{lo:+.4f}, {hi:+.4f}] (Welch's t: [{ci.low:+.4f}, {ci.high:+.4f}], p = {welch.pvalue:.2f}); "
                f"{'contains 0' if lo <= 0 <= hi else 'excludes 0'}."
            ),
            "",
        ]
        summary[f"{agent}-{preset}"] = {
            "seeds": seeds,
            "scores": {k: v.tolist() for k, v in scores.items()},
            "walls": walls,
            "difference": diff,
            "bootstrap_95": [lo, hi],
            "welch_95": [float(ci.low), float(ci.high)],
        }
    (HERE / "results.md").write_text("\n".join(lines))
    (HERE / "summary.json").write_text(json.dumps(summary, indent=1) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()

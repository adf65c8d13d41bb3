"""Learning across seeds: validation-score curves as the median with an interquartile band, and the steps each seed
needs to reach the PID's validation score, for every (preset, agent) with several seeds in runs/.

Usage: python experiments/seeds-curves/analyze.py [OUT_DIR]

The PID's validation score is the same figure the runs select on (run.validation_score), computed from the PID
flown by the runtime on the same validation scenarios: the agent's own paper return (the `fast` preset) or minus
its driven axis' RMS track error (`metres`, `metres-calm`).
"""

from __future__ import annotations

import sys
from pathlib import Path

from auv_fmu_gym import suite
from auv_fmu_gym.evaluation.plot import seed_band_panel
from auv_fmu_gym.evaluation.seeds import read_validation, steps_to_reach, write_report
from auv_fmu_gym.training.presets import load_preset
from auv_fmu_gym.training.run import validation_score

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
GROUPS = [
    ("fast", "CrossTrack"),
    ("fast", "VerticalTrack"),
    ("fast", "PathFollowing"),
    ("metres", "CrossTrack"),
    ("metres", "VerticalTrack"),
    ("metres-smooth", "VerticalTrack"),
    ("metres-calm", "CrossTrack"),
    ("metres-calm", "VerticalTrack"),
]


def runs_of(preset: str, agent: str) -> list[Path]:
    return sorted(p for p in (ROOT / "runs").glob(f"{agent}-{preset}-seed*") if (p / "run.json").is_file())


def main(out: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out.mkdir(parents=True, exist_ok=True)
    groups = [(p, a, runs_of(p, a)) for p, a in GROUPS]
    groups = [g for g in groups if len(g[2]) >= 2]
    fig, axes = plt.subplots(1, len(groups), figsize=(4.2 * len(groups), 3.6), squeeze=False)
    lines = [
        "| preset | agent | seeds | PID's validation score | seeds reaching it | steps to reach it (each seed) "
        "| best validation score (median [min, max]) |",
        "|---|---|---|---|---|---|---|",
    ]
    summary = {}
    for ax, (preset_name, agent, runs) in zip(axes[0], groups, strict=True):
        preset = load_preset(preset_name)
        validation = preset["validation"]
        kind = validation.get("score", "return")
        pid_rows = suite.fly_suite(["pid"], split="validation", conditions=list(validation["conditions"]))["rows"]
        pid = validation_score(agent, pid_rows, kind)
        curves = [read_validation(r) for r in runs]
        reach = [steps_to_reach(x, y, pid) for x, y in curves]
        best = sorted(max(y) for _, y in curves)
        seed_band_panel(ax, curves, pid, "PID", f"{agent}, {preset_name}", f"validation score ({kind})")
        steps = ", ".join("-" if s is None else f"{s / 1e6:.2f}M" for s in reach)
        n_reach = sum(s is not None for s in reach)
        median = best[len(best) // 2] if len(best) % 2 else (best[len(best) // 2 - 1] + best[len(best) // 2]) / 2
        lines.append(
            f"| {preset_name} | {agent} | {len(runs)} | {pid:.4g} | {n_reach}/{len(runs)} | {steps} "
            f"| {median:.4g} [{best[0]:.4g}, {best[-1]:.4g}] |"
        )
        summary[f"{preset_name}/{agent}"] = {
            "runs": [r.name for r in runs],
            "score": kind,
            "pid_validation_score": pid,
            "steps_to_reach_pid": reach,
            "best_validation_scores": best,
        }
    fig.tight_layout()
    fig.savefig(out / "validation_curves.png", dpi=110)
    text = write_report(out, lines, summary)
    print(text)


if __name__ == "__main__":
    main(Path(sys.argv[1]) if len(sys.argv) > 1 else HERE)

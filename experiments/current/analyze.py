"""What the training current buys: pairs trained in calm water (`metres-calm`) against pairs trained in the
Gauss-Markov training current (`metres`), under currents neither saw in training.

Usage: python experiments/current/analyze.py [OUT_DIR] (after training `ct vt --preset metres-calm --seeds 0-2`
and experiments/metres-pairs/run.sh, which exports the metres agents).

The steady vertical offset of a flight is |mean h| (the runtime's `abs_mean_h`); per method it is averaged over
(seed, scenario) as an interquartile mean with rliable's stratified-bootstrap 95% interval, on the test path in the
test current (one scenario per seed) and 100 random paths in constant currents of 0.5 and 1.0 m/s (random
directions). Seeds 0-2 of each method, pair k = the cross-track and vertical-track agents of seed k.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

from auv_fmu_gym import suite
from auv_fmu_gym.evaluation import sealed
from auv_fmu_gym.evaluation.seeds import fmt, iqm, write_report

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
SEEDS = (0, 1, 2)
CONDITIONS = ["test-path-current", "random-constant-0.5", "random-constant-1.0", "random-calm"]
METRICS = ("abs_mean_h", "rms_h", "rms_e")


def value(row: dict, metric: str) -> float:
    """A row's metric; `abs_mean_h` is |mean h| (rows carry the signed mean, the statistics its absolute value)."""
    return abs(row["mean_h"]) if metric == "abs_mean_h" else row[metric]


def export(preset: str, agent: str, seed: int) -> Path:
    out = HERE / "policies" / f"{preset}-{agent}-seed{seed}.json"
    if not out.is_file():
        from auv_fmu_gym.cli import main as cli

        code = cli(["export", str(ROOT / f"runs/{agent}-{preset}-seed{seed}"), str(out)])
        if code != 0:
            raise SystemExit(f"export of {agent}-{preset}-seed{seed} failed")
    return out


def main(out: Path) -> None:
    out.mkdir(parents=True, exist_ok=True)
    controllers = ["pid"]
    labels = {}
    for preset, method in (("metres-calm", "calm-trained"), ("metres", "current-trained")):
        labels[method] = []
        for k in SEEDS:
            ct, vt = export(preset, "CrossTrack", k), export(preset, "VerticalTrack", k)
            controllers.append(f"{method}{k}={ct}+{vt}")
            labels[method].append(f"{method}{k}")
    sealed.meet(HERE, "calm-trained and current-trained pairs", controllers[1:], sealed.CHECKPOINTS)
    document = suite.fly_suite(controllers, split="test", conditions=CONDITIONS, threads=2, baseline="pid")
    (out / "statistics.json").write_text(suite.strict_json({k: v for k, v in document.items() if k != "rows"}))
    rows = document["rows"]

    lines = [
        "| method | condition | seeds x scenarios | \\|mean h\\| m (IQM [95%]) | RMS h m | RMS e m |",
        "|---|---|---|---|---|---|",
    ]
    summary = {}
    for cond in CONDITIONS:
        pid = [r for r in rows if r["controller"] == "pid" and r["condition"] == cond]
        pid_offset = float(np.mean([value(r, "abs_mean_h") for r in pid]))
        for method, names in labels.items():
            figures = {}
            for m in METRICS:
                matrix = np.array(
                    [[value(r, m) for r in rows if r["controller"] == c and r["condition"] == cond] for c in names],
                    float,
                )
                figures[m] = iqm(matrix)
            summary[f"{method}/{cond}"] = figures
            n = f"{figures['rms_h']['runs']} x {figures['rms_h']['tasks']}"
            lines.append(
                f"| {method} | {cond} | {n} | {fmt(figures['abs_mean_h'])} | {fmt(figures['rms_h'])} "
                f"| {fmt(figures['rms_e'])} |"
            )
        lines.append(f"| pid | {cond} | 1 x {len(pid)} | {pid_offset:.3f} (mean) | | |")
        calm, current = summary[f"calm-trained/{cond}"], summary[f"current-trained/{cond}"]
        ratio = current["abs_mean_h"]["iqm"] / calm["abs_mean_h"]["iqm"]
        summary[f"ratio/{cond}"] = ratio
        lines.append(f"| current / calm offset | {cond} | | {ratio:.2f} | | |")
    text = write_report(out, lines, summary)
    print(text)


if __name__ == "__main__":
    main(Path(sys.argv[1]) if len(sys.argv) > 1 else HERE)

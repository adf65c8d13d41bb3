"""The figures of issue 43's learned adaptation, from what the two experiments' analyze.py committed (nothing is
chosen here): the residual agents (experiments/operational-adaptation) and the pairs (experiments/adaptive-pair),
with and without a history, beside the classical controllers, all flown on the same test scenarios.

Usage: python experiments/adaptive-pair/figures.py [OUT_DIR]

- tracking.png: per condition (nominal and the five severe ones), each controller's RMS e and RMS h minus the
  robust-tuned PID's on the same test scenarios: for the classical controllers (this experiment's rows) the mean
  with a 95% bootstrap interval over the scenarios (they are deterministic), for each learned method the IQM over
  (seed, scenario) with the two-level interval of its experiment's summary.json;
- flight.png: the first test scenario of `combined-severe` flown again by the robust-tuned PID, the adaptive PID
  with its fin use counted and each method's controller chosen on validation: the rudder and elevator commands,
  and e and h, over time (the same files that met the test split; a picture, not a new measurement).
"""

from __future__ import annotations

import gzip
import json
import sys
from pathlib import Path

import numpy as np

from auv_fmu_gym import suite
from auv_fmu_gym.evaluation.controllers import Controller
from auv_fmu_gym.evaluation.flight import fly

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
EXPERIMENTS = {"residual": ROOT / "experiments" / "operational-adaptation", "": HERE}
CONDITIONS = ["nominal", "payload-severe", "fouling-severe", "fin-damage-severe", "thruster-loss-severe"]
CONDITIONS.append("combined-severe")
CLASSICAL = ["pid-operational", "pid-adaptive", "pid-adaptive-fin"]


def _paired(rows, label: str, condition: str, metric: str, reps: int = 5000):
    x = {r["index"]: r[metric] for r in rows if r["controller"] == label and r["condition"] == condition}
    y = {r["index"]: r[metric] for r in rows if r["controller"] == "pid-robust" and r["condition"] == condition}
    d = np.array([x[i] - y[i] for i in sorted(x)])
    means = d[np.random.default_rng(0).integers(0, len(d), (reps, len(d)))].mean(axis=1)
    return d.mean(), *np.quantile(means, [0.025, 0.975])


def learned() -> dict[str, dict]:
    """'residual feed-forward', ..., 'pair-history' -> that method's figures against the robust PID."""
    out = {}
    for prefix, folder in EXPERIMENTS.items():
        summary = json.loads((folder / "summary.json").read_text())
        for method, figures in summary["methods"].items():
            out[f"{prefix} {method}".strip()] = figures
    return out


def tracking(out: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    with gzip.open(HERE / "rows.json.gz", "rt") as f:
        rows = json.load(f)["rows"]
    methods = learned()
    shown = [*CLASSICAL, *methods]
    fig, axes = plt.subplots(2, 1, figsize=(13, 8))
    width = 0.8 / len(shown)
    for ax, metric in zip(axes, ("rms_e", "rms_h"), strict=True):
        for j, label in enumerate(shown):
            points, lows, highs = [], [], []
            for c in CONDITIONS:
                if label in CLASSICAL:
                    m, lo, hi = _paired(rows, label, c, metric)
                else:
                    f = methods[label][f"{c}/pid-robust"][metric]
                    m, lo, hi = f["iqm"], f["ci_low"], f["ci_high"]
                points.append(m)
                lows.append(m - lo)
                highs.append(hi - m)
            x = np.arange(len(CONDITIONS)) + (j - (len(shown) - 1) / 2) * width
            ax.bar(x, points, width, yerr=[lows, highs], capsize=2, label=label)
        ax.axhline(0, color="k", lw=0.8)
        # linear within +-2 cm, where the classical and residual controllers differ, logarithmic beyond (the pairs)
        ax.set_yscale("symlog", linthresh=0.02)
        ax.set_xticks(np.arange(len(CONDITIONS)), [c.replace("-severe", "\nsevere") for c in CONDITIONS], fontsize=8)
        ax.set_ylabel(f"{metric.replace('rms_', 'RMS ')} minus the robust PID's (m, symlog)")
        ax.set_title(f"{metric.replace('rms_', 'RMS ')}: test split, 100 scenarios per condition")
    axes[0].legend(fontsize=7, ncol=4)
    fig.tight_layout()
    fig.savefig(out / "tracking.png", dpi=110)


def flight(out: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    specs = {
        "pid-robust": f"pid-robust={ROOT / 'policies' / 'pid_robust.json'}",
        "pid-adaptive-fin": f"pid-adaptive-fin={ROOT / 'policies' / 'pid_adaptive_fin.json'}",
    }
    for prefix, folder in EXPERIMENTS.items():
        for method, c in json.loads((folder / "chosen.json").read_text())["chosen"].items():
            specs[f"{prefix} {method} ({c['pair']})".strip()] = f"x={'+'.join(str(ROOT / f) for f in c['files'])}"
    scenario = suite.expand("robust", "test", ["combined-severe"], 1)[0]
    fig, axes = plt.subplots(4, 1, figsize=(11, 9), sharex=True)
    for label, spec in specs.items():
        tr = fly(Controller.parse(spec), scenario)
        for ax, name in zip(axes, ("rudder", "elevator", "e", "h"), strict=True):
            ax.plot(tr.time, tr[name] * (180 / np.pi if name in ("rudder", "elevator") else 1), lw=0.8, label=label)
    for ax, unit in zip(axes, ("rudder (deg)", "elevator (deg)", "e (m)", "h (m)"), strict=True):
        ax.set_ylabel(unit)
    axes[0].legend(fontsize=7, ncol=2)
    axes[0].set_title("combined-severe, test scenario 0: the fins after the mismatch")
    axes[-1].set_xlabel("time (s)")
    fig.tight_layout()
    fig.savefig(out / "flight.png", dpi=110)


if __name__ == "__main__":
    target = Path(sys.argv[1]) if len(sys.argv) > 1 else HERE / "figures"
    target.mkdir(parents=True, exist_ok=True)
    tracking(target)
    flight(target)

"""The figures of docs/RESULTS.md section 8, from what analyze.py and run.sh committed (nothing is chosen here).

Usage: python experiments/robust-control/figures.py [OUT_DIR]

- validation_curves.png: each learned agent's validation score over its 5 seeds (median and interquartile band),
  beside the robust-tuned PID's score on the same validation scenarios (experiments/robust-validation's rows);
- test_CONDITION.png for mismatch-30, all and nominal: the distributions of RMS e and RMS h per controller on the
  robust test split, and each chosen controller's per-scenario difference against the robust-tuned PID (the rows
  of the one test flight, rows.json.gz);
- all_3d.png (and the time series beside it): the first test scenario of `all` flown again by the robust-tuned PID
  and the chosen residual controller (the same files that met the test split; a picture, not a new measurement).
"""

from __future__ import annotations

import gzip
import json
import sys
from pathlib import Path

from auv_fmu_gym import suite
from auv_fmu_gym.evaluation.controllers import Controller
from auv_fmu_gym.evaluation.flight import fly
from auv_fmu_gym.evaluation.plot import eval_figures, seed_band_panel, trajectory_figures
from auv_fmu_gym.evaluation.seeds import read_validation
from auv_fmu_gym.training.presets import load_preset
from auv_fmu_gym.training.run import validation_score

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
AGENTS = [
    ("ResidualRudder", "residual-robust"),
    ("ResidualElevator", "residual-robust"),
    ("CrossTrack", "metres-robust"),
    ("VerticalTrack", "metres-gaussian-robust"),
    ("PathFollowing", "e2e-robust"),
]
BASELINES = ["pid-robust", "pid-tuned", "pid"]


def shown() -> list[str]:
    """The baselines and each method's controller chosen on validation (chosen.json)."""
    chosen = json.loads((HERE / "chosen.json").read_text())["chosen"]
    return BASELINES + [c["pair"] for c in chosen.values()]


def curves(out: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    pid_rows = json.loads((ROOT / "experiments" / "robust-validation" / "eval.json").read_text())["rows"]
    fig, axes = plt.subplots(1, len(AGENTS), figsize=(4.2 * len(AGENTS), 3.6), squeeze=False)
    for ax, (agent, preset) in zip(axes[0], AGENTS, strict=True):
        runs = sorted((HERE / "training").glob(f"{agent}-{preset}-seed*"))
        conditions = load_preset(preset)["validation"]["conditions"]
        rows = [r for r in pid_rows if r["controller"] == "pid-robust" and r["condition"] in conditions]
        pid = validation_score(agent, rows, "tracking")
        curves = [read_validation(r) for r in runs]
        ylabel = "validation score (minus RMS track error, m)"
        seed_band_panel(ax, curves, pid, "robust-tuned PID", f"{agent}, {preset}", ylabel)
    fig.tight_layout()
    fig.savefig(out / "validation_curves.png", dpi=110)
    plt.close(fig)


def distributions(out: Path) -> list[Path]:
    with gzip.open(HERE / "rows.json.gz", "rt") as f:
        document = json.load(f)
    rows = [
        r
        for r in document["rows"]
        if r["controller"] in shown() and r["condition"] in ("mismatch-30", "all", "nominal")
    ]
    return eval_figures({**document, "rows": rows, "baseline": "pid-robust"}, out, stem="test")


def trajectory(out: Path) -> list[Path]:
    (scenario,) = suite.expand("robust", "test", ["all"], limit=1)
    gains = ROOT / "policies" / "pid_robust.json"
    policies = HERE / "policies"
    residual = (
        f"residual-s0={gains}+{policies / 'ResidualRudder-residual-robust-seed0.json'}"
        f"+{policies / 'ResidualElevator-residual-robust-seed0.json'}"
    )
    trs = [fly(Controller.parse(spec), scenario) for spec in (f"pid-robust={gains}", residual)]
    return trajectory_figures(trs, out, "all")


def main(out: Path) -> None:
    out.mkdir(parents=True, exist_ok=True)
    curves(out)
    written = [out / "validation_curves.png", *distributions(out), *trajectory(out)]
    print("\n".join(str(p) for p in written))


if __name__ == "__main__":
    main(Path(sys.argv[1]) if len(sys.argv) > 1 else HERE / "figures")

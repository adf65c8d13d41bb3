"""How much each condition of the robust suite moves the committed controllers (issue 43: a condition that does not
move the robust PID is not a test of robustness).

`python experiments/operational-mismatch/analyze.py [--limit N] [--threads K]` flies the committed controllers
(the paper's PID, the nominal-tuned and the robust-tuned PID, the PID-assisted pair, the residual agents over the
robust PID) on the first N scenarios of the robust suite's TRAIN split in every condition (train: no choice of any
method is made here, and neither the validation nor the sealed test split is flown), then writes results.md and
summary.json beside it: per controller and condition, the mean RMS e and RMS h (whole run and steady part),
completion and fin RMS, and the paired change against the nominal condition on the same paths (the conditions
share each index's path and start) with a 95% bootstrap interval over the scenarios. The committed policies are
one seed each, so the intervals are over scenarios only: they say how much the condition moves these controllers,
not how a method would fare over seeds.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import tempfile
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
CONTROLLERS = {
    "pid": "pid",
    "pid-tuned": "pid-tuned=policies/pid_tuned.json",
    "pid-robust": "pid-robust=policies/pid_robust.json",
    "pair": "pair=policies/cross_track.json+policies/vertical_track.json",
    "residual": "residual=policies/pid_robust.json+policies/residual_rudder.json+policies/residual_elevator.json",
}
CONDITIONS = [
    "nominal",
    "mismatch-30",
    "current-only",
    "all",
    "payload-moderate",
    "payload-severe",
    "fouling-moderate",
    "fouling-severe",
    "fin-damage-moderate",
    "fin-damage-severe",
    "thruster-loss-moderate",
    "thruster-loss-severe",
    "combined-moderate",
    "combined-severe",
]
METRICS = ("rms_e", "rms_h", "rms_e_steady", "rms_h_steady")


def fly(limit: int, threads: int) -> dict:
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "rows.json"
        cmd = [str(ROOT / "target/release/auv-policy-run"), "suite", "--suite", "robust", "--split", "train"]
        cmd += ["--limit", str(limit), "--threads", str(threads), "--json", str(out), "--quiet"]
        for c in CONDITIONS:
            cmd += ["--condition", c]
        for spec in CONTROLLERS.values():
            cmd += ["--controller", spec]
        subprocess.run(cmd, check=True, cwd=ROOT)
        return json.loads(out.read_text())


def paired(nominal: np.ndarray, other: np.ndarray, n: int = 10_000) -> tuple[float, float, float]:
    """Mean of other - nominal over the scenarios, and its 95% bootstrap interval (scenarios resampled)."""
    d = other - nominal
    rng = np.random.default_rng(43)
    means = d[rng.integers(0, len(d), (n, len(d)))].mean(axis=1)
    lo, hi = np.quantile(means, [0.025, 0.975])
    return float(d.mean()), float(lo), float(hi)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--limit", type=int, default=40, help="train scenarios per condition (default 40)")
    p.add_argument("--threads", type=int, default=2)
    args = p.parse_args()
    doc = fly(args.limit, args.threads)
    rows = doc["rows"]
    table: dict[str, dict[str, dict]] = {}
    for label in CONTROLLERS:
        by_condition = {
            c: sorted((r for r in rows if r["controller"] == label and r["condition"] == c), key=lambda r: r["index"])
            for c in CONDITIONS
        }
        table[label] = {}
        for c, rs in by_condition.items():
            entry = {
                "completed": sum(r["completed"] for r in rs) / len(rs),
                "fin_rms": float(np.mean([r["fin_rms"] for r in rs])),
                "errors": sum(r["error"] is not None for r in rs),
            }
            for m in METRICS:
                x = np.array([r[m] for r in rs], float)
                base = np.array([r[m] for r in by_condition["nominal"]], float)
                entry[m] = float(x.mean())
                entry[f"{m}_vs_nominal"] = paired(base, x) if c != "nominal" else None
            table[label][c] = entry
    lines = [
        "# How much each robust condition moves the committed controllers",
        "",
        f"Written by `analyze.py --limit {args.limit}`: the first {args.limit} scenarios of the robust suite's train",
        "split per condition (12 random waypoints, the same paths and starts in every condition), the committed",
        "controllers as they are. Per cell: the mean, and in brackets the paired change against the nominal",
        "condition on the same paths with its 95% bootstrap interval over the scenarios (one committed policy per",
        "learned controller: no seed interval). Completion below 100% is noted.",
        "",
    ]
    for m, what in (("rms_e", "RMS e (m)"), ("rms_h", "RMS h (m)")):
        lines += [
            f"## {what}",
            "",
            "| condition | " + " | ".join(CONTROLLERS) + " |",
            "|---|" + "---|" * len(CONTROLLERS),
        ]
        for c in CONDITIONS:
            cells = []
            for label in CONTROLLERS:
                e = table[label][c]
                cell = f"{e[m]:.3f}"
                if e[f"{m}_vs_nominal"] is not None:
                    d, lo, hi = e[f"{m}_vs_nominal"]
                    cell += f" ({d:+.3f} [{lo:+.3f}, {hi:+.3f}])"
                if e["completed"] < 1:
                    cell += f", {e['completed']:.0%} completed"
                cells.append(cell)
            lines.append(f"| {c} | " + " | ".join(cells) + " |")
        lines.append("")
    (HERE / "results.md").write_text("\n".join(lines))
    (HERE / "summary.json").write_text(json.dumps({"limit": args.limit, "table": table}, indent=1) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()

"""What a Jacobi master's one-step delay costs the committed agents (issue 24: examples/systems/README.md's figures
were measured on the earlier pair).

Usage: python experiments/delay-cost/run.py [OUT_DIR]

A co-simulation master that steps every FMU from the same time (libcosim's fixed-step algorithm, Ecos, FMPy's
Jacobi mode) hands the agents' commands to the vehicle one step late: `auv-policy-run --transfer delayed` flies
that order, bit for bit as those masters do (examples/systems/README.md). This flies the committed pair and the
committed end-to-end agent both ways on the same scenarios and reports delayed - ordered, paired per scenario. It
is a measurement of the committed controllers, not a selection: nothing here is chosen, so it flies the standard
suite's test split like `make demo` (the test split's seal covers choices, docs/EVALUATION.md).
"""

from __future__ import annotations

import gzip
import sys
import time
from pathlib import Path

from auv_fmu_gym import suite
from auv_fmu_gym.evaluation.seeds import write_report
from auv_fmu_gym.training import provenance

ROOT = Path(__file__).resolve().parents[2]
HERE = Path(__file__).resolve().parent
CONTROLLERS = {
    "pair": f"{ROOT}/policies/cross_track.json+{ROOT}/policies/vertical_track.json",
    "e2e": f"{ROOT}/policies/path_following.json",
}
CONDITIONS = ["test-path-calm", "random-calm", "random-gauss-markov"]
METRICS = ("rms_e", "rms_h", "rms_e_steady", "rms_h_steady", "fin_rms", "fin_variation")


def main(out: Path) -> None:
    out.mkdir(parents=True, exist_ok=True)
    commit = provenance.source()["commit"]
    specs = [f"{label}={spec}" for label, spec in CONTROLLERS.items()]
    documents, seconds = {}, {}
    for transfer in ("ordered", "delayed"):
        started = time.time()
        documents[transfer] = suite.fly_suite(specs, split="test", conditions=CONDITIONS, threads=2, transfer=transfer)
        seconds[transfer] = time.time() - started
    ordered, delayed = documents["ordered"], documents["delayed"]
    rows = ordered["rows"] + [dict(r, controller=f"{r['controller']}-delayed") for r in delayed["rows"]]
    combined = dict(ordered, rows=rows, statistics=[])
    with gzip.open(out / "rows.json.gz", "wt") as f:
        f.write(suite.strict_json(combined))
    stats = {label: suite.statistics(combined, baseline=label) for label in CONTROLLERS}

    def entry(label: str, condition: str) -> dict:
        return next(
            s
            for s in stats[label]["statistics"]
            if s["controller"] == f"{label}-delayed" and s["condition"] == condition
        )

    def level(label: str, condition: str, metric: str) -> float:
        return next(s for s in stats[label]["statistics"] if s["controller"] == label and s["condition"] == condition)[
            "metrics"
        ][metric]["mean"]

    lines = [
        "# The cost of a Jacobi master's one-step delay, on the committed agents",
        "",
        f"`python experiments/delay-cost/run.py` at commit {commit}, the vehicle FMU {ordered['fmu']['guid']}; the",
        f"standard suite's test split, flown ordered ({seconds['ordered']:.0f} s) and delayed "
        f"({seconds['delayed']:.0f} s) on 2 threads; rows in rows.json.gz. Each cell: the ordered loop's mean, then",
        "delayed - ordered paired per scenario (mean [95% bootstrap interval over the scenarios]) and the share of",
        "scenarios on which the delayed loop did better. Fin variation is the summed |fin command change| (rad);",
        "its column is the ratio of means, delayed / ordered.",
        "",
        "| controller | condition | completed (delayed) | RMS e m | RMS h m | RMS e steady m | RMS h steady m "
        "| fin RMS | fin variation delayed / ordered |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    summary = {"commit": commit, "fmu": ordered["fmu"], "seconds": seconds, "cells": []}
    for label in CONTROLLERS:
        for condition in CONDITIONS:
            e = entry(label, condition)
            paired = e["paired"]["metrics"]
            cells = []
            for metric in METRICS[:-1]:
                d = paired[metric]
                cells.append(
                    f"{level(label, condition, metric):.3f} {d['mean_diff']:+.4f} [{d['ci_low']:+.4f}, "
                    f"{d['ci_high']:+.4f}] ({100 * (d['win_rate'] or 0):.0f}%)"
                )
            ratio = paired["fin_variation"]["ratio_of_means"]
            base = next(
                s for s in stats[label]["statistics"] if s["controller"] == label and s["condition"] == condition
            )
            lines.append(
                f"| {label} | {condition} | {base['completed']}/{base['scenarios']} ({e['completed']}) | "
                + " | ".join(cells)
                + f" | {ratio:.2f} |"
            )
            summary["cells"].append(
                {
                    "controller": label,
                    "condition": condition,
                    "completed": [base["completed"], e["completed"]],
                    "ordered": {m: level(label, condition, m) for m in METRICS},
                    "delayed_minus_ordered": {m: paired[m] for m in METRICS},
                }
            )
    print(write_report(out, lines, summary))


if __name__ == "__main__":
    main(Path(sys.argv[1]) if len(sys.argv) > 1 else HERE)

"""Issue 44, "a method a reviewer accepts": how much the colav validation split's growth from 10 to 50 scenarios a
level (suites file version 4) changes what it can tell.

Usage: python experiments/colav-validation/run.py (from the repository root; the validation split only).

The PID path follower, the classical rule (policies/colav_classical.json) and every seed of issue 29's two methods
(experiments/colav-learned/policies: colav-paper and colav-mix, 5 seeds each) fly the whole validation split of
version 4 (the five levels, 50 scenarios each). Per controller and level, the success rate on the first 10
scenarios (version 3's split, the one every colav choice so far was made on) and on the 40 that no choice has seen,
with Clopper-Pearson 95% intervals; per method, the mean success over seeds with the two-level bootstrap interval on
all 50; and the seed each rule of colav-learned/analyze.py (the highest mean success over intermediate to expert,
ties by the success score) picks on the first 10 and on all 50. It chooses nothing: the committed agent stays
what issue 29 chose, and the test split is not flown.
"""

from __future__ import annotations

import gzip
import json
import time
from pathlib import Path

import numpy as np

from auv_fmu_gym import suite
from auv_fmu_gym.evaluation.seeds import two_level, write_report
from auv_fmu_gym.training.run import row_success

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
LEARNED = ROOT / "experiments" / "colav-learned" / "policies"
LEVELS = ("beginner", "intermediate", "proficient", "advanced", "expert")
CHOOSE_ON = ("intermediate", "proficient", "advanced", "expert")
METHODS = {"colav-paper": "paper", "colav-mix": "mix"}
OLD = 10  # version 3's validation scenarios a level: indices 0-9 of version 4's


def controllers() -> tuple[list[str], dict[str, list[str]]]:
    specs = ["pid", f"classical={ROOT / 'policies' / 'colav_classical.json'}"]
    methods: dict[str, list[str]] = {}
    for method, short in METHODS.items():
        for k in range(5):
            path = LEARNED / f"{method}-seed{k}.json"
            if path.is_file():
                specs.append(f"{short}-s{k}={path}")
                methods.setdefault(method, []).append(f"{short}-s{k}")
    return specs, methods


def clopper_pearson(k: int, n: int) -> tuple[float, float]:
    from scipy.stats import beta

    low = 0.0 if k == 0 else float(beta.ppf(0.025, k, n - k + 1))
    high = 1.0 if k == n else float(beta.ppf(0.975, k + 1, n - k))
    return low, high


def rate(values: list[float]) -> str:
    k, n = int(sum(values)), len(values)
    low, high = clopper_pearson(k, n)
    return f"{k}/{n} [{100 * low:.0f}, {100 * high:.0f}]"


def pick(table: dict, labels: list[str], indices: range) -> str:
    """colav-learned's rule: the highest mean success over CHOOSE_ON, ties to the higher success score."""

    def key(label: str) -> tuple[float, float]:
        cells = [table[(label, c, i)] for c in CHOOSE_ON for i in indices]
        return float(np.mean([s for s, _ in cells])), float(np.mean([v for _, v in cells]))

    return max(labels, key=key)


def per_level(labels: list[str], cell) -> list[str]:
    """One markdown row per controller: `cell(label, level)` for each level."""
    return [f"| {label} | " + " | ".join(cell(label, c) for c in LEVELS) + " |" for label in labels]


def flights(specs: list[str]) -> dict:
    """The rows, flown once and kept in rows.json.gz (with the seconds they took): a second run re-renders."""
    path = HERE / "rows.json.gz"
    if path.is_file():
        with gzip.open(path, "rt") as f:
            return json.load(f)
    started = time.time()
    document = suite.fly_suite(specs, suite="colav", split="validation", conditions=list(LEVELS), threads=2)
    kept = {k: document[k] for k in ("suite", "split", "fmu", "controllers")} | {"seconds": time.time() - started}
    kept["rows"] = [{k: v for k, v in r.items() if k != "parameters"} for r in document["rows"]]
    with gzip.open(path, "wt") as f:
        f.write(suite.strict_json(kept))
    return kept


def main() -> None:
    specs, methods = controllers()
    document = flights(specs)
    rows, seconds = document["rows"], document["seconds"]
    table = {}
    for r in rows:
        ok = r.get("error") is None
        success = float(ok and row_success(r))
        score = success - 0.002 * (r["rms_e"] + r["rms_h"]) if ok else 0.0
        table[(r["controller"], r["condition"], r["index"])] = (success, score)
    n = 1 + max(i for _, _, i in table)
    labels = [s.split("=")[0] for s in specs]
    lines = [
        "# The colav validation split at 50 scenarios a level (run.py)",
        "",
        f"Suites file version {document['suite']['version']}; {len(rows)} flights in {seconds:.0f} s on 2 threads.",
        "Success: the path completed within the goal radius, no collision. Clopper-Pearson 95% intervals over",
        f"the scenarios. First {OLD}: version 3's validation split, on which every colav choice so far was made; the",
        f"other {n - OLD}: seen by no choice.",
        "",
        "## Success per controller and level: first 10 | other 40 | all 50",
        "",
        "| controller | " + " | ".join(LEVELS) + " |",
        "|---" * (1 + len(LEVELS)) + "|",
    ]

    def success(label: str, c: str) -> str:
        s = [table[(label, c, i)][0] for i in range(n)]
        return f"{rate(s[:OLD])} ; {rate(s[OLD:])} ; {rate(s)}"

    lines += per_level(labels, success)
    lines += [
        "",
        "## Per method over its 5 seeds, all 50: mean success with the two-level bootstrap 95% interval (seeds, then",
        "scenarios), and minus the classical rule's on the same scenarios",
        "",
        "| method | " + " | ".join(LEVELS) + " |",
        "|---" * (1 + len(LEVELS)) + "|",
    ]
    summary: dict = {"seconds": seconds, "scenarios_per_level": n, "methods": {}, "picks": {}}
    for method, seeds in methods.items():
        cells = []
        summary["methods"][method] = {}
        for c in LEVELS:
            m = np.array([[table[(s, c, i)][0] for i in range(n)] for s in seeds])
            base = np.array([table[("classical", c, i)][0] for i in range(n)])
            level, diff = two_level(m, "mean"), two_level(m - base, "mean")
            summary["methods"][method][c] = {"success": level, "minus_classical": diff}
            cells.append(
                f"{100 * level['mean']:.1f} [{100 * level['ci_low']:.1f}, {100 * level['ci_high']:.1f}]; "
                f"{100 * diff['mean']:+.1f} [{100 * diff['ci_low']:+.1f}, {100 * diff['ci_high']:+.1f}]"
            )
        lines.append(f"| {method} | " + " | ".join(cells) + " |")
    lines += [
        "",
        "## Tracking: mean RMS e and RMS h (m) per controller and level over the 50 scenarios (every flight)",
        "",
        "| controller | " + " | ".join(LEVELS) + " |",
        "|---" * (1 + len(LEVELS)) + "|",
    ]

    def tracking(label: str, c: str) -> str:
        mine = [r for r in rows if r["controller"] == label and r["condition"] == c and r.get("error") is None]
        return f"{np.mean([r['rms_e'] for r in mine]):.2f}, {np.mean([r['rms_h'] for r in mine]):.2f}"

    lines += per_level(labels, tracking)
    lines += ["", "## The seed colav-learned's rule picks, on the first 10 and on all 50", ""]
    lines += ["| method | first 10 | all 50 |", "|---|---|---|"]
    for method, seeds in methods.items():
        first, every = pick(table, seeds, range(OLD)), pick(table, seeds, range(n))
        summary["picks"][method] = {"first_10": first, "all_50": every}
        lines.append(f"| {method} | {first} | {every} |")

    # colav-learned's method rule: the higher mean success over CHOOSE_ON over the method's seeds, then its pick
    def method_pick(indices: range) -> str:
        best = max(
            methods,
            key=lambda m: np.mean([table[(s, c, i)][0] for s in methods[m] for c in CHOOSE_ON for i in indices]),
        )
        return f"{best}: {pick(table, methods[best], indices)}"

    picked = summary["picks"]["method"] = {"first_10": method_pick(range(OLD)), "all_50": method_pick(range(n))}
    lines.append(f"| the method, then its seed | {picked['first_10']} | {picked['all_50']} |")
    print(write_report(HERE, lines, summary, "summary.json"))


if __name__ == "__main__":
    main()

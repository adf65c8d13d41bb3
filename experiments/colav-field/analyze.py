"""Issue 44, the second classical avoidance: the potential field (policies/colav_field.json, tuned by run.sh) against
the rule, and every learned method's tracking where nothing is near.

Usage: python experiments/colav-field/analyze.py --stage validation|test (after run.sh).

1. `--stage validation`: the PID, the rule, the field and every seed of the five learned methods (colav-paper,
   colav-mix, colav-residual, colav-track, colav-track-obs) fly the validation split's five levels (50 scenarios
   a level), so that every method's RMS e and RMS h over the clear stretches (no obstacle surface within the
   sonar's range of the safety sphere, a metric the earlier experiments did not record) stand side by side. The
   best classical method is chosen by colav-learned's rule (the highest mean success over intermediate to expert,
   ties: the success score) over all 50 scenarios, which the field's own selection among its 5 best trials saw too
   (the rule's was made on the first 10, suites version 3).
2. `--stage test`: the field's one meeting with the test split recorded, then the test split flown by the PID, the
   rule and the field (deterministic: intervals over the scenarios); the two classical methods per level and fixed
   scene; and, when the field is the best classical method, issue 44's target for every learned method judged
   again against it, on the learned methods' own kept test rows (the same scenarios: the test split is unchanged
   since suites version 3), nothing learned flown on test again.
"""

from __future__ import annotations

import gzip
import json
import time
from pathlib import Path
from typing import Any

import numpy as np

from auv_fmu_gym import suite
from auv_fmu_gym.evaluation import sealed
from auv_fmu_gym.evaluation.colav_report import (
    CHOOSE_ON,
    LEVELS,
    cell,
    choice_table,
    targets_against,
    test_rows,
    test_tables,
)
from auv_fmu_gym.evaluation.colav_rows import flatten, matrix
from auv_fmu_gym.evaluation.seeds import two_level, write_report

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
EXPERIMENTS = ROOT / "experiments"
RULE = ROOT / "policies" / "colav_classical.json"
FIELD = ROOT / "policies" / "colav_field.json"
CLASSICAL = {"pid": "pid", "classical": f"classical={RULE}", "field": f"field={FIELD}"}
# learned method -> (where its seeds' policies are, the file name of seed k, its rows' label of seed k, the test rows
# it met the test split with)
LEARNED = {
    "colav-paper": ("colav-learned", "colav-paper-seed{k}.json", "paper-s{k}", "colav-learned"),
    "colav-mix": ("colav-learned", "colav-mix-seed{k}.json", "mix-s{k}", "colav-learned"),
    "colav-residual": ("colav-residual", "ResidualColav-colav-residual-seed{k}.json", "rc-s{k}", "colav-residual"),
    "colav-track": ("colav-track", "PathColav-colav-track-seed{k}.json", "track-s{k}", "colav-track"),
    "colav-track-obs": (
        "colav-track-obs",
        "PathColavTrack-colav-track-obs-seed{k}.json",
        "tobs-s{k}",
        "colav-track-obs",
    ),
}
SEEDS = range(5)


def labels(method: str) -> list[str]:
    return [LEARNED[method][2].format(k=k) for k in SEEDS]


def learned_specs() -> list[str]:
    specs = []
    for method, (folder, name, label, _) in LEARNED.items():
        for k in SEEDS:
            policy = EXPERIMENTS / folder / "policies" / name.format(k=k)
            rule = f"{RULE}+" if method == "colav-residual" else ""  # the residual corrects the rule
            specs.append(f"{label.format(k=k)}={rule}{policy}")
    return specs


def clear_lines(rows: list[dict[str, Any]], groups: list[tuple[str, list[str]]], levels) -> list[str]:
    """Per group and level: RMS e and RMS h over the whole run and over the clear stretches, means over (seed,
    scenario) with the two-level bootstrap (a deterministic controller: over the scenarios), and the clear share."""
    lines = [
        "| controller | level | RMS e m | RMS h m | RMS e clear m | RMS h clear m | clear steps of all |",
        "|---|---|---|---|---|---|---|",
    ]
    for name, group in groups:
        for level in levels:
            figures = {
                m: two_level(matrix(rows, group, level, m), statistic="mean", min_seeds=1)
                for m in ("rms_e", "rms_h", "rms_e_clear", "rms_h_clear")
            }
            mine = [r for r in rows if r["controller"] in group and r["condition"] == level]
            share = sum(r["colav"]["clear_steps"] for r in mine) / sum(r["steps"] for r in mine)
            cells = " | ".join(cell(figures[m]) for m in ("rms_e", "rms_h", "rms_e_clear", "rms_h_clear"))
            lines.append(f"| {name} | {level} | {cells} | {share:.0%} |")
    return lines


def choose(out: Path) -> None:
    """Stage 1: every method on the validation split, the clear-stretch tracking, the best classical method."""
    started = time.time()
    document = suite.fly_suite(
        [*CLASSICAL.values(), *learned_specs()], suite="colav", split="validation", conditions=list(LEVELS)
    )
    seconds = time.time() - started
    rows = flatten(document["rows"])
    with gzip.open(out / "validation-rows.json.gz", "wt") as f:
        f.write(suite.strict_json({"rows": [{k: v for k, v in r.items() if k != "parameters"} for r in rows]}))
    methods = {"rule": (["classical"], rows), "field": (["field"], rows)}
    table, per_method, best, _ = choice_table(methods, ("pid",), rows)
    groups = [("classical", ["classical"]), ("field", ["field"])] + [(m, labels(m)) for m in LEARNED]
    choice = {
        "best": best,
        "agent": {"rule": "classical", "field": "field"}[best],
        "methods": per_method,
        "seconds": seconds,
        "chosen_on": "validation split of colav, suites version 4, all 50 scenarios of intermediate, proficient, "
        "advanced and expert: the classical method of the highest mean success (ties: the success score)",
        "date": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
    }
    lines = [
        f"Validation split, suites version 4, 50 scenarios a level; {len(rows)} flights in {seconds:.0f} s on 2 "
        "threads (the classical methods and the five learned methods' 25 seeds).",
        "",
        "## The best classical method",
        "",
        *table,
        "",
        "## Tracking where nothing is near (RMS over the steps with no obstacle surface within the sonar's 25 m)",
        "",
        "Means over (seed, scenario), two-level bootstrap 95% (seeds, then scenarios); the classical methods over the "
        "scenarios. The learned methods' choices were all made before this was measured.",
        "",
        *clear_lines(rows, groups, CHOOSE_ON),
    ]
    (out / sealed.CHOICE).write_text(json.dumps(choice, indent=1) + "\n")
    (out / "validation.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


def kept_test_rows(name: str) -> list[dict[str, Any]]:
    with gzip.open(EXPERIMENTS / name / "rows.json.gz", "rt") as f:
        rows = json.load(f)["rows"]
    return rows if rows and "success" in rows[0] else flatten(rows)


def main(out: Path) -> None:
    """Stage 2: the field's one meeting with the test split, the classical table, the learned targets again."""
    choice, selection = sealed.chosen(out)
    rows, seconds = test_rows(
        out,
        "colav-field",
        [CLASSICAL["pid"], CLASSICAL["classical"]],
        [CLASSICAL["field"]],
        f"validation split, chosen.json: best {choice['best']}",
    )
    groups = [(name, [name]) for name in CLASSICAL]
    table, methods, _ = test_tables(rows, groups, ("pid", "classical"), min_seeds=1)
    best = choice["agent"]
    lines = [
        "# The potential field against the rule, among obstacles (analyze.py)",
        "",
        "## Choice (validation split only)",
        "",
        selection,
        "",
        f"## Test split of the colav suite ({len(rows)} rows, {seconds:.0f} s on 2 threads), met once by the field",
        "",
        "Means over the scenarios; 95% bootstrap intervals over the scenarios (each controller is deterministic); "
        "d columns: field - rule, paired per scenario.",
        "",
        *table,
        "",
        "## Tracking where nothing is near, test split",
        "",
        *clear_lines(rows, groups[1:], CHOOSE_ON),
        "",
        f"## Issue 44's target for every learned method against the best classical method ({best})",
        "",
    ]
    reference = [r for r in rows if r["controller"] == best]
    # the learned rows' own rule rows are the rule's here too: the same scenarios, flown deterministically
    learned = {method: (labels(method), kept_test_rows(kept)) for method, (_, _, _, kept) in LEARNED.items()}
    sections, targets = targets_against(reference, best, learned)
    lines += sections
    summary: dict[str, Any] = {"seconds": seconds, "choice": choice, "methods": methods, "targets": targets}
    summary["same_rule_rows"] = same_rule_rows(rows)
    print(write_report(out, lines, summary, "summary.json"))


def same_rule_rows(rows: list[dict[str, Any]]) -> bool:
    """Whether the rule's test rows here are the ones the learned experiments kept (a check that the scenarios and
    the FMU are the same)."""
    here = {(r["condition"], r["index"]): (r["steps"], r["rms_h"]) for r in rows if r["controller"] == "classical"}
    there = {
        (r["condition"], r["index"]): (r["steps"], r["rms_h"])
        for r in kept_test_rows("colav-track-obs")
        if r["controller"] == "classical"
    }
    return bool(here) and here == there and bool(np.isfinite([v[1] for v in here.values()]).all())


if __name__ == "__main__":
    sealed.stages(__doc__.splitlines()[0], HERE, choose, main)

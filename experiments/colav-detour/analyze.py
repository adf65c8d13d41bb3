"""Issue 44, the stronger classical rule: the rule with a memory (policies/colav_detour.json, tuned by run.sh) against
the rule and the potential field.

Usage: python experiments/colav-detour/analyze.py --stage validation|test (after run.sh).

1. `--stage validation`: the PID, the rule, the field and the detour rule fly the validation split's five levels
   (50 scenarios a level); the best classical method is chosen by colav-learned's rule (the highest mean success
   over intermediate to expert, ties: the success score) over all 50 scenarios, which the detour rule's and the
   field's own selections among their 5 best trials saw too.
2. `--stage test`: the detour rule's one meeting with the test split recorded, then the test split flown by the PID,
   the rule and the detour rule (the field's rows are the ones it met the test split with, experiments/colav-field);
   the classical methods per level and fixed scene, intervals over the scenarios; and, when the detour rule is the
   best classical method, issue 44's target for every learned method judged again against it on their kept test
   rows (nothing learned is flown on test again).
"""

from __future__ import annotations

import gzip
import json
import time
from pathlib import Path
from typing import Any

from auv_fmu_gym import suite
from auv_fmu_gym.evaluation import sealed
from auv_fmu_gym.evaluation.colav_report import LEVELS, choice_table, targets_against, test_rows, test_tables
from auv_fmu_gym.evaluation.colav_rows import flatten
from auv_fmu_gym.evaluation.seeds import write_report

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
EXPERIMENTS = ROOT / "experiments"
POLICIES = ROOT / "policies"
CLASSICAL = {
    "pid": "pid",
    "classical": f"classical={POLICIES / 'colav_classical.json'}",
    "field": f"field={POLICIES / 'colav_field.json'}",
    "detour": f"detour={POLICIES / 'colav_detour.json'}",
}
METHODS = {"rule": "classical", "field": "field", "detour": "detour"}
NAMES = {"classical": "rule", "field": "field", "detour": "detour rule"}  # a label as the criteria name it
# learned method -> (its rows' label of seed k, the experiment whose kept test rows hold it)
LEARNED = {
    "colav-paper": ("paper-s{k}", "colav-learned"),
    "colav-mix": ("mix-s{k}", "colav-learned"),
    "colav-residual": ("rc-s{k}", "colav-residual"),
    "colav-track": ("track-s{k}", "colav-track"),
    "colav-track-obs": ("tobs-s{k}", "colav-track-obs"),
    "colav-track-heavy": ("heavy-s{k}", "colav-track-heavy"),
}


def kept(name: str) -> list[dict[str, Any]]:
    with gzip.open(EXPERIMENTS / name / "rows.json.gz", "rt") as f:
        rows = json.load(f)["rows"]
    return rows if rows and "success" in rows[0] else flatten(rows)


def choose(out: Path) -> None:
    """Stage 1: the classical methods on the validation split, the best of them."""
    started = time.time()
    document = suite.fly_suite(list(CLASSICAL.values()), suite="colav", split="validation", conditions=list(LEVELS))
    seconds = time.time() - started
    rows = flatten(document["rows"])
    with gzip.open(out / "validation-rows.json.gz", "wt") as f:
        f.write(suite.strict_json({"rows": [{k: v for k, v in r.items() if k != "parameters"} for r in rows]}))
    table, per_method, best, _ = choice_table({m: ([label], rows) for m, label in METHODS.items()}, ("pid",), rows)
    choice = {
        "best": best,
        "agent": METHODS[best],
        "methods": per_method,
        "seconds": seconds,
        "chosen_on": "validation split of colav, suites version 4, all 50 scenarios of intermediate, proficient, "
        "advanced and expert: the classical method of the highest mean success (ties: the success score)",
        "date": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
    }
    header = f"Validation split, 50 scenarios a level; {len(rows)} flights in {seconds:.0f} s on 2 threads."
    lines = [header, "", *table]
    (out / sealed.CHOICE).write_text(json.dumps(choice, indent=1) + "\n")
    (out / "validation.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


def main(out: Path) -> None:
    """Stage 2: the detour rule's one meeting with the test split, the classical table, the learned targets."""
    choice, selection = sealed.chosen(out)
    flown, seconds = test_rows(
        out,
        "colav-detour",
        [CLASSICAL["pid"], CLASSICAL["classical"]],
        [CLASSICAL["detour"]],
        f"validation split, chosen.json: best {choice['best']}",
    )
    rows = flown + [r for r in kept("colav-field") if r["controller"] == "field"]
    groups = [(name, [name]) for name in CLASSICAL]
    table, methods, _ = test_tables(rows, groups, ("pid", "classical"), min_seeds=1)
    best = choice["agent"]
    lines = [
        "# The rule with a memory against the rule and the potential field, among obstacles (analyze.py)",
        "",
        "## Choice (validation split only)",
        "",
        selection,
        "",
        f"## Test split of the colav suite ({len(flown)} rows flown, {seconds:.0f} s on 2 threads), met once by the "
        "detour rule; the field's rows from experiments/colav-field",
        "",
        "Means over the scenarios; 95% bootstrap intervals over the scenarios (each controller is deterministic); "
        "d columns: method - rule, paired per scenario.",
        "",
        *table,
        "",
        f"## Issue 44's target for every learned method against the best classical method ({best})",
        "",
    ]
    reference = [r for r in rows if r["controller"] == best]
    learned = {
        method: ([label.format(k=k) for k in range(5)], kept(source)) for method, (label, source) in LEARNED.items()
    }
    sections, targets = targets_against(reference, best, learned, NAMES[best])
    lines += sections
    summary: dict[str, Any] = {"seconds": seconds, "choice": choice, "methods": methods, "targets": targets}
    print(write_report(out, lines, summary, "summary.json"))


if __name__ == "__main__":
    sealed.stages(__doc__.splitlines()[0], HERE, choose, main)

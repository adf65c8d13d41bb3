"""Issue 44, learned avoidance that keeps its path: residuals on the tuned classical rule (`colav-residual`, 5 seeds)
against the PID path follower, the rule itself and issue 29's learned methods, on the colav suite.

Usage: python experiments/colav-residual/analyze.py --stage validation|test (after train.sh).

1. `--stage validation` (the 50-scenario validation split of suites version 4 only): the PID, the rule and every
   colav-residual seed fly the five levels; issue 29's ten seeds are read from experiments/colav-validation, which
   flew them on the same scenarios with the same FMU. One rule chooses for every method (colav-learned's): a
   method's figure is the mean success over intermediate, proficient, advanced and expert over its seeds; the
   method with the highest is the best, and its seed of the highest mean success (ties: the success score,
   success - 0.002 x RMS e + h) the agent to commit. The tracking beside it (mean RMS h per level) is reported, not
   chosen on.
2. `--stage test` (once the choice is fixed): colav-residual's meeting with the test split recorded
   (test-flights.json), then the test split (500 drawn scenarios and the six fixed ones) flown by the PID, the rule
   and every colav-residual seed. Per level and fixed scene: success, collided, least clearance, RMS e and h, time
   to finish and fin use as means over (seed, scenario) with the two-level bootstrap, (residual - rule) success and
   RMS h paired per scenario; issue 44's target against the rule (the best classical method here).
"""

from __future__ import annotations

import gzip
import json
import time
from pathlib import Path

from auv_fmu_gym import suite
from auv_fmu_gym.evaluation import sealed
from auv_fmu_gym.evaluation.colav_report import LEVELS, choice_table, target, target_lines, test_rows, test_tables
from auv_fmu_gym.evaluation.colav_rows import flatten
from auv_fmu_gym.evaluation.seeds import write_report

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
RULE = ROOT / "policies" / "colav_classical.json"
BASELINES = {"pid": "pid", "classical": f"classical={RULE}"}
METHOD = "colav-residual"
# issue 29's methods, flown on the same validation scenarios by experiments/colav-validation
EARLIER = {"colav-paper": "paper", "colav-mix": "mix"}


def candidates() -> list[tuple[str, str]]:
    found = []
    for k in range(5):
        policy = HERE / "policies" / f"ResidualColav-{METHOD}-seed{k}.json"
        if policy.is_file():
            found.append((f"rc-s{k}", f"rc-s{k}={RULE}+{policy}"))
    return found


def choose(out: Path) -> None:
    """Stage 1: the best method and its seed, on the 50-scenario validation split only."""
    seeds = candidates()
    started = time.time()
    document = suite.fly_suite(
        [*BASELINES.values(), *(s for _, s in seeds)], suite="colav", split="validation", conditions=list(LEVELS)
    )
    seconds = time.time() - started
    if document["suite"]["version"] < 4:
        raise sealed.SealError("the choice of issue 44 is made on the suites file's version 4 (50 scenarios a level)")
    rows = flatten(document["rows"])
    with gzip.open(HERE / "validation-rows.json.gz", "wt") as f:
        f.write(suite.strict_json({"rows": [{k: v for k, v in r.items() if k != "parameters"} for r in rows]}))
    with gzip.open(ROOT / "experiments" / "colav-validation" / "rows.json.gz", "rt") as f:
        earlier = flatten(json.load(f)["rows"])
    methods = {METHOD: ([label for label, _ in seeds], rows)}
    for method, short in EARLIER.items():
        methods[method] = ([f"{short}-s{k}" for k in range(5)], earlier)
    table, per_method, best, pick = choice_table(methods, tuple(BASELINES), rows)
    lines = [
        f"Validation split, suites version {document['suite']['version']} (50 scenarios a level); colav-residual "
        f"flown here ({len(rows)} flights, {seconds:.0f} s on 2 threads), issue 29's methods read from "
        "experiments/colav-validation.",
        "",
        *table,
    ]
    choice = {
        "best": best,
        "agent": pick,
        "methods": per_method,
        "seconds": seconds,
        "chosen_on": "validation split of colav, suites version 4 (intermediate, proficient, advanced, expert; 50 "
        "scenarios each): the highest mean success over the method's seeds, then its seed of the highest mean "
        "success (ties: the success score)",
        "date": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
    }
    (out / sealed.CHOICE).write_text(json.dumps(choice, indent=1) + "\n")
    (out / "validation.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


def main(out: Path) -> None:
    """Stage 2: the colav test split, once."""
    choice, selection = sealed.chosen(out)
    seeds = candidates()
    labels = [label for label, _ in seeds]
    rows, seconds = test_rows(
        out,
        METHOD,
        list(BASELINES.values()),
        [s for _, s in seeds],
        f"validation split, chosen.json: best {choice['best']}",
    )
    table, methods, per_seed = test_tables(
        rows, [(label, [label]) for label in BASELINES] + [(METHOD, labels)], tuple(BASELINES)
    )
    lines = [
        "# Residuals on the classical rule among obstacles (analyze.py)",
        "",
        "## Choice (validation split only, 50 scenarios a level)",
        "",
        selection,
        "",
        f"## Test split of the colav suite ({len(rows)} rows, {seconds:.0f} s on 2 threads), met once",
        "",
        "Means over (seed, scenario); 95% two-level bootstrap intervals (seeds, then scenarios within each seed); "
        "the baselines are deterministic (scenarios resampled only). Clearance: the least distance from the safety "
        "sphere to a surface (m, negative inside); time to finish over the runs that completed.",
        "",
        *table,
    ]
    criteria = target(methods[METHOD], methods["classical"], "residual")
    summary: dict = {"seconds": seconds, "choice": choice, "methods": methods, "per_seed": per_seed}
    summary["target"] = {what: {"met": bool(ok), "figure": figure} for what, ok, figure in criteria}
    summary["target_met"] = all(ok for _, ok, _ in criteria)
    lines += ["", "## Issue 44's target against the rule", "", *target_lines(criteria)]
    print(write_report(out, lines, summary, "summary.json"))


if __name__ == "__main__":
    sealed.stages(__doc__.splitlines()[0], HERE, choose, main)

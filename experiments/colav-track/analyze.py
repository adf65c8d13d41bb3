"""Issue 44, learned avoidance that keeps its path: `colav-track` (colav-mix with the distance from the path in the
reward, 5 seeds) against the rule and the other learned methods, on the colav suite.

Usage: python experiments/colav-track/analyze.py --stage validation|test (after train.sh).

1. `--stage validation` (the validation split only): the PID, the rule and every colav-track seed fly the five
   levels' 50 scenarios; the other methods' rows on the same scenarios are read from experiments/colav-validation
   (colav-paper, colav-mix) and experiments/colav-residual (colav-residual). Methods are compared on the 40
   scenarios a level (indices 10-49) that none of colav-paper's, colav-mix's or colav-track's checkpoints saw (their
   in-run choice used the first 10; colav-residual's used all 50, so its figure there is flattering, and said so).
   One rule for every method, colav-learned's: the highest mean success over intermediate to expert over its seeds,
   then its seed of the highest mean success (ties: the success score). If colav-track is the best method, its
   chosen seed replaces the committed agent; otherwise the committed agent stays colav-paper seed 0.
2. `--stage test` (once the choice is fixed): colav-track's meeting with the test split recorded
   (test-flights.json), then the test split flown by the PID, the rule and every colav-track seed: the tables and
   issue 44's target (`evaluation.colav_report`).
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
METHOD = "colav-track"
UNSEEN = set(range(10, 50))  # the validation scenarios no in-run checkpoint choice of these methods saw
# the other methods, their seeds' labels and the experiment whose validation rows hold them
EARLIER = {
    "colav-paper": ([f"paper-s{k}" for k in range(5)], "colav-validation/rows.json.gz"),
    "colav-mix": ([f"mix-s{k}" for k in range(5)], "colav-validation/rows.json.gz"),
    "colav-residual": ([f"rc-s{k}" for k in range(5)], "colav-residual/validation-rows.json.gz"),
}


def candidates() -> list[tuple[str, str]]:
    found = []
    for k in range(5):
        policy = HERE / "policies" / f"PathColav-{METHOD}-seed{k}.json"
        if policy.is_file():
            found.append((f"track-s{k}", f"track-s{k}={policy}"))
    return found


def read_rows(name: str) -> list[dict]:
    with gzip.open(ROOT / "experiments" / name, "rt") as f:
        return flatten(json.load(f)["rows"])


def choose(out: Path) -> None:
    """Stage 1: the best method and its seed, on the validation scenarios no checkpoint choice saw."""
    seeds = candidates()
    started = time.time()
    document = suite.fly_suite(
        [*BASELINES.values(), *(s for _, s in seeds)], suite="colav", split="validation", conditions=list(LEVELS)
    )
    seconds = time.time() - started
    rows = flatten(document["rows"])
    with gzip.open(HERE / "validation-rows.json.gz", "wt") as f:
        f.write(suite.strict_json({"rows": [{k: v for k, v in r.items() if k != "parameters"} for r in rows]}))
    methods = {METHOD: ([label for label, _ in seeds], rows)}
    for method, (labels, source) in EARLIER.items():
        methods[method] = (labels, read_rows(source))
    table, per_method, best, pick = choice_table(methods, tuple(BASELINES), rows, UNSEEN)
    lines = [
        f"Validation split, suites version {document['suite']['version']}, scenarios 10-49 of each level (none of "
        "the in-run checkpoint choices of colav-paper, colav-mix and colav-track saw them; colav-residual's saw all "
        f"50); colav-track flown here ({len(rows)} flights, {seconds:.0f} s on 2 threads).",
        "",
        *table,
    ]
    choice = {
        "best": best,
        "agent": pick,
        "methods": per_method,
        "seconds": seconds,
        "chosen_on": "validation split of colav, suites version 4, scenarios 10-49 of intermediate, proficient, "
        "advanced and expert: the highest mean success over the method's seeds, then its seed of the highest mean "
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
    criteria = target(methods[METHOD], methods["classical"], "track")
    lines = [
        "# colav-mix with the distance from the path in the reward, among obstacles (analyze.py)",
        "",
        "## Choice (validation split only, the 40 scenarios a level no checkpoint choice saw)",
        "",
        selection,
        "",
        f"## Test split of the colav suite ({len(rows)} rows, {seconds:.0f} s on 2 threads), met once",
        "",
        "Means over (seed, scenario); 95% two-level bootstrap intervals (seeds, then scenarios within each seed); "
        "the baselines are deterministic (scenarios resampled only).",
        "",
        *table,
        "",
        "## Issue 44's target against the rule",
        "",
        *target_lines(criteria),
    ]
    summary: dict = {"seconds": seconds, "choice": choice, "methods": methods, "per_seed": per_seed}
    summary["target"] = {what: {"met": bool(ok), "figure": figure} for what, ok, figure in criteria}
    summary["target_met"] = all(ok for _, ok, _ in criteria)
    print(write_report(out, lines, summary, "summary.json"))


if __name__ == "__main__":
    sealed.stages(__doc__.splitlines()[0], HERE, choose, main)

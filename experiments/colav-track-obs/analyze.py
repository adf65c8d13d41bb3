"""Issue 44, learned avoidance that keeps its path: `colav-track-obs` (colav-track whose agent sees its track errors,
5 seeds) against the rule and the other learned methods, on the colav suite.

Usage: python experiments/colav-track-obs/analyze.py --stage validation|test (after train.sh).

1. `--stage validation`: as experiments/colav-track's: the PID, the rule and every colav-track-obs seed fly the
   validation split's five levels; the other methods' rows on the same scenarios are read from the experiments that
   flew them; methods are compared on the 40 scenarios a level (indices 10-49) that no in-run checkpoint choice of
   colav-paper, colav-mix, colav-track or colav-track-obs saw (colav-residual's saw all 50: flattered), by one rule
   for every method (colav-learned's). If colav-track-obs is the best method, its chosen seed replaces the committed
   agent; otherwise the committed agent stays colav-paper seed 0.
2. `--stage test`: colav-track-obs's meeting with the test split recorded, the test split flown by the PID, the rule
   and every seed; the tables and issue 44's target (`evaluation.colav_report`).
"""

from __future__ import annotations

import gzip
import json
from pathlib import Path

from auv_fmu_gym.evaluation import sealed
from auv_fmu_gym.evaluation.colav_report import test_stage, validation_stage
from auv_fmu_gym.evaluation.colav_rows import flatten

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
RULE = ROOT / "policies" / "colav_classical.json"
BASELINES = {"pid": "pid", "classical": f"classical={RULE}"}
METHOD = "colav-track-obs"
UNSEEN = set(range(10, 50))
EARLIER = {
    "colav-paper": ([f"paper-s{k}" for k in range(5)], "colav-validation/rows.json.gz"),
    "colav-mix": ([f"mix-s{k}" for k in range(5)], "colav-validation/rows.json.gz"),
    "colav-residual": ([f"rc-s{k}" for k in range(5)], "colav-residual/validation-rows.json.gz"),
    "colav-track": ([f"track-s{k}" for k in range(5)], "colav-track/validation-rows.json.gz"),
}


def candidates() -> list[tuple[str, str]]:
    found = []
    for k in range(5):
        policy = HERE / "policies" / f"PathColavTrack-{METHOD}-seed{k}.json"
        if policy.is_file():
            found.append((f"tobs-s{k}", f"tobs-s{k}={policy}"))
    return found


def choose(out: Path) -> None:
    """Stage 1: the best method and its seed, on the validation scenarios no checkpoint choice saw."""
    earlier = {}
    for method, (labels, source) in EARLIER.items():
        with gzip.open(ROOT / "experiments" / source, "rt") as f:
            earlier[method] = (labels, flatten(json.load(f)["rows"]))
    header = (
        "Validation split, suites version 4, scenarios 10-49 of each level (none of the in-run checkpoint choices "
        "of colav-paper, colav-mix, colav-track and colav-track-obs saw them; colav-residual's saw all 50); "
        "colav-track-obs flown here ({flights} flights, {seconds} s on 2 threads)."
    )
    validation_stage(out, METHOD, candidates(), BASELINES, earlier, UNSEEN, header)


def main(out: Path) -> None:
    """Stage 2: the colav test split, once."""
    title = "colav-track seeing its track errors, among obstacles"
    print(test_stage(out, METHOD, candidates(), BASELINES, title, "track-obs"))


if __name__ == "__main__":
    sealed.stages(__doc__.splitlines()[0], HERE, choose, main)

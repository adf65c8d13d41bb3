"""Issue 44, learned avoidance that keeps its path: `colav-track-heavy` (colav-track-obs with the track term 10 times
heavier, 5 seeds) against the rule and the other learned methods, on the colav suite.

Usage: python experiments/colav-track-heavy/analyze.py --stage validation|test (after train.sh).

1. `--stage validation`: as experiments/colav-track-obs's: the PID, the rule and every colav-track-heavy seed fly the
   validation split's five levels; the other methods' rows on the same scenarios are read from the experiments that
   flew them; methods are compared on the 40 scenarios a level (indices 10-49) that no in-run checkpoint choice of
   colav-paper, colav-mix, colav-track, colav-track-obs or colav-track-heavy saw (colav-residual's saw all 50:
   flattered), by one rule for every method (colav-learned's). If colav-track-heavy is the best method, its chosen
   seed replaces the committed agent; otherwise the committed agent stays colav-paper seed 0.
2. `--stage test`: colav-track-heavy's meeting with the test split recorded, the test split flown by the PID, the
   rule and every seed; the tables and issue 44's target (`evaluation.colav_report`).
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
METHOD = "colav-track-heavy"
UNSEEN = set(range(10, 50))
EARLIER = {
    "colav-paper": ([f"paper-s{k}" for k in range(5)], "colav-validation/rows.json.gz"),
    "colav-mix": ([f"mix-s{k}" for k in range(5)], "colav-validation/rows.json.gz"),
    "colav-residual": ([f"rc-s{k}" for k in range(5)], "colav-residual/validation-rows.json.gz"),
    "colav-track": ([f"track-s{k}" for k in range(5)], "colav-track/validation-rows.json.gz"),
    "colav-track-obs": ([f"tobs-s{k}" for k in range(5)], "colav-track-obs/validation-rows.json.gz"),
}


def candidates() -> list[tuple[str, str]]:
    found = []
    for k in range(5):
        policy = HERE / "policies" / f"PathColavTrack-{METHOD}-seed{k}.json"
        if policy.is_file():
            found.append((f"heavy-s{k}", f"heavy-s{k}={policy}"))
    return found


def choose(out: Path) -> None:
    """Stage 1: the best method and its seed, on the validation scenarios no checkpoint choice saw."""
    earlier = {}
    for method, (labels, source) in EARLIER.items():
        with gzip.open(ROOT / "experiments" / source, "rt") as f:
            earlier[method] = (labels, flatten(json.load(f)["rows"]))
    header = (
        "Validation split, suites version 4, scenarios 10-49 of each level (none of the in-run checkpoint choices "
        "of colav-paper, colav-mix and the colav-track methods saw them; colav-residual's saw all 50); "
        "colav-track-heavy flown here ({flights} flights, {seconds} s on 2 threads)."
    )
    validation_stage(out, METHOD, candidates(), BASELINES, earlier, UNSEEN, header)


def main(out: Path) -> None:
    """Stage 2: the colav test split, once."""
    title = "colav-track-obs with the track term 10 times heavier, among obstacles"
    print(test_stage(out, METHOD, candidates(), BASELINES, title, "track-heavy"))


if __name__ == "__main__":
    sealed.stages(__doc__.splitlines()[0], HERE, choose, main)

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
from pathlib import Path

from auv_fmu_gym.evaluation import sealed
from auv_fmu_gym.evaluation.colav_report import test_stage, validation_stage
from auv_fmu_gym.evaluation.colav_rows import flatten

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
    earlier = {method: (labels, read_rows(source)) for method, (labels, source) in EARLIER.items()}
    header = (
        "Validation split, suites version 4, scenarios 10-49 of each level (none of the in-run checkpoint choices "
        "of colav-paper, colav-mix and colav-track saw them; colav-residual's saw all 50); colav-track flown here "
        "({flights} flights, {seconds} s on 2 threads)."
    )
    validation_stage(out, METHOD, candidates(), BASELINES, earlier, UNSEEN, header)


def main(out: Path) -> None:
    """Stage 2: the colav test split, once."""
    title = "colav-mix with the distance from the path in the reward, among obstacles"
    print(test_stage(out, METHOD, candidates(), BASELINES, title, "track"))


if __name__ == "__main__":
    sealed.stages(__doc__.splitlines()[0], HERE, choose, main)

"""A tuned PID baseline: Optuna over the rudder and elevator autopilot gains, on the train split.

The paper's PID gains (MODEL.md section 9) are untuned, so an agent that beats them may only beat a weak
baseline. `search_gains` searches the six gains of the rudder and elevator PIDs (the surge PI holds the speed, which
the track errors do not score) with Optuna's TPE sampler:

- each trial flies, with the runtime, the first `scenarios` scenarios of the suite's **train** split in each of
  `conditions` (calm water and the Gauss-Markov current by default) and scores the mean over them of
  RMS e + RMS h (m); a trial with a scenario not completed or refused is pruned;
- the paper's gains are the first trial, so the search starts from them;
- the `top` best trials are then flown on the **validation** split, and the one with the lowest validation
  figure (the same mean) is written as an `auv-fmu-pid-gains` file (policy-runtime/src/gains.rs), with the
  paper's gains' figures beside it in its description. The test split is never flown here.

The file is a controller like any other: `auv-policy-run suite --controller pid-tuned=policies/pid_tuned.json`.
"""

from __future__ import annotations

import json
import math
import tempfile
from pathlib import Path
from typing import Any

from auv_fmu_gym import suite
from auv_fmu_gym.basics.files import save_text
from auv_fmu_gym.evaluation.tuning import tune, write_trials
from auv_fmu_gym.export.gains import gains_document

# (name, low, high): log-uniform ranges about a decade either side of the paper's gains.
SEARCH = (
    ("autopilot.rudder_kp", 0.2, 20.0),
    ("autopilot.rudder_ki", 1e-4, 0.5),
    ("autopilot.rudder_kd", 1e-3, 2.0),
    ("autopilot.elevator_kp", 0.3, 30.0),
    ("autopilot.elevator_ki", 1e-4, 0.5),
    ("autopilot.elevator_kd", 1e-3, 2.0),
)
CONDITIONS = ("random-calm", "random-gauss-markov")


def paper_gains(fmu: str | None = None) -> dict[str, float]:
    """The FMU's default gains (the paper's), from its model description."""
    from auv_fmu_gym.fmu import load_model

    model = load_model(fmu)
    return {name: float(model.variable(name).start) for name, _, _ in SEARCH}


def score(rows: list[dict[str, Any]]) -> tuple[float, bool]:
    """(mean RMS e + RMS h over the rows in m, whether every scenario completed without a refusal)."""
    ok = all(r.get("error") is None and r.get("completed") for r in rows)
    values = [r["rms_e"] + r["rms_h"] for r in rows if r.get("rms_e") is not None and r.get("rms_h") is not None]
    return (sum(values) / len(values) if values else math.inf), ok and len(values) == len(rows)


def fly_gains(
    gains: dict[str, float],
    split: str,
    conditions,
    limit: int | None,
    fmu: str | None,
    threads: int,
    tmp: Path,
    suite_name: str = "standard",
) -> tuple[float, bool]:
    path = tmp / "gains.json"
    path.write_text(json.dumps(gains_document(gains, {"trial": True})))
    document = suite.fly_suite(
        [f"tuned={path}"],
        suite=suite_name,
        split=split,
        conditions=list(conditions),
        limit=limit,
        fmu=fmu,
        threads=threads,
    )
    return score(document["rows"])


def search_gains(
    out: str | Path,
    trials: int = 150,
    scenarios: int = 20,
    top: int = 5,
    conditions=CONDITIONS,
    seed: int = 0,
    fmu: str | None = None,
    threads: int = 2,
    progress: bool = True,
    suite_name: str = "standard",
) -> dict[str, Any]:
    """Searches, selects on validation and writes the gains file `out` (and `out` with .trials.csv: every trial);
    returns the file's document. `suite_name` and `conditions` name the scenarios: the `robust` suite's
    conditions draw a vehicle, sensors and actuators per scenario, so a search over them tunes for the model's
    uncertainty (the robust-tuned PID)."""
    import optuna

    from auv_fmu_gym.fmu import find_fmu, load_model

    fmu = str(find_fmu(fmu))
    paper = paper_gains(fmu)
    with tempfile.TemporaryDirectory(prefix="auv-fmu-tune-") as tmp:

        def fly(gains: dict[str, float], split: str, limit: int | None):
            return (*fly_gains(gains, split, conditions, limit, fmu, threads, Path(tmp), suite_name), {})

        tuned = tune(
            lambda trial: {name: trial.suggest_float(name, low, high, log=True) for name, low, high in SEARCH},
            fly,
            paper,
            trials,
            scenarios,
            top,
            seed,
            progress,
            refused="a train scenario was not completed",
        )
    paper_validation, paper_ok, _ = tuned.first_validation
    description = {
        "tool": "auv-fmu-gym tune-pid",
        "created": tuned.started.isoformat(timespec="seconds"),
        "fmu_guid": load_model(fmu).description.guid,
        "objective": "mean RMS e + RMS h (m) over the scenarios; a trial with a scenario not completed is pruned",
        "suite": suite_name,
        "conditions": list(conditions),
        "train_scenarios_per_condition": scenarios,
        "trials": trials,
        "completed_trials": tuned.completed,
        "sampler": f"optuna {optuna.__version__} TPESampler(seed={seed}), the paper's gains as trial 0",
        "search": {name: [low, high, "log"] for name, low, high in SEARCH},
        "selection": f"the best of the {min(top, tuned.completed)} best train trials on the validation split",
        "wall_seconds": tuned.wall_seconds,
        "chosen_trial": tuned.chosen.number,
        "train_score": tuned.chosen.value,
        "validation_score": tuned.validation_score,
        "paper_gains": paper,
        "paper_train_score": tuned.study.trials[0].value,
        "paper_validation_score": paper_validation if paper_ok else None,
    }
    document = gains_document({k: float(v) for k, v in tuned.chosen.params.items()}, description)
    out = Path(out)
    write_trials(out.with_suffix(".trials.csv"), tuned, [name for name, _, _ in SEARCH])
    save_text(out, json.dumps(document, indent=1) + "\n")
    return document

"""The classical avoidances tuned: Optuna over the FMU's `avoidance.*` parameters (the rule), or over the
potential field's `field.*` (`method="field"`, policy-runtime/src/field.rs), on the `colav` suite's train split.

The rule (docs/COLAV.md) blocks the sonar's rays that see an obstacle nearer than `avoidance.distance`, widens every
blocked ray by `avoidance.margin`, and, when the path's line-of-sight direction is blocked, turns the autopilots'
targets by the fraction `avoidance.gain` of the way toward the nearest free ray. `search_avoidance`:

- each trial flies, with the runtime, the PID path follower with the rule on the first `scenarios` scenarios of
  the train split in each of `conditions` (the four levels with obstacles by default) and scores the failure rate
  (a run fails unless it completes the path within the step cap without a collision) plus `RMS_WEIGHT` times the
  mean RMS e + RMS h in m, which only breaks near-ties (10 m of RMS error weighs as much as 2% of failures);
- the FMU's defaults are the first trial (before the first tuning they were the rule's provisional values);
- the `top` best trials are then flown on the validation split and the lowest validation score is written as an
  `auv-fmu-avoidance` file (policy-runtime/src/avoidance.rs). The test split is never flown here.

The field is tuned the same way, on the same score and splits; its first trial is `FIELD_FIRST`, the values it was
written and tried with before any search (on 20 train scenarios a level).

The file is a controller like any other: `auv-policy-run suite --suite colav --controller
classical=policies/colav_classical.json` (or `field=policies/colav_field.json`).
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
from auv_fmu_gym.export import detour as detour_file
from auv_fmu_gym.export import field as field_file
from auv_fmu_gym.export.avoidance import PARAMETERS, avoidance_document

# (name, low, high): linear ranges; the distance up to the sonar's range.
SEARCH = (
    ("avoidance.distance", 5.0, 25.0),
    ("avoidance.margin", 0.05, 1.4),
    ("avoidance.gain", 0.2, 1.0),
)
# The field's: the influence distance up to the sonar's range, the gains from none to strong.
FIELD_SEARCH = (
    ("field.distance", 3.0, 25.0),
    ("field.repulsion", 0.0, 30.0),
    ("field.circulation", 0.0, 30.0),
    ("field.memory", 0.0, 0.95),
)
FIELD_FIRST = {"field.distance": 12.0, "field.repulsion": 4.0, "field.circulation": 1.0, "field.memory": 0.5}
# The detour rule's: the rule's ranges and a hold of up to 30 sonar updates (30 s); its first trial is the tuned
# rule's values with a hold of 3 (policies/colav_classical.json, the FMU's defaults).
DETOUR_SEARCH = (
    ("detour.distance", 5.0, 25.0),
    ("detour.margin", 0.05, 1.4),
    ("detour.gain", 0.2, 1.0),
    ("detour.hold", 0, 30),
)
# method -> (its search, its parameters, its document, its controller's label)
METHODS = {
    "rule": (SEARCH, PARAMETERS, avoidance_document, "classical"),
    "field": (FIELD_SEARCH, field_file.PARAMETERS, field_file.field_document, "field"),
    "detour": (DETOUR_SEARCH, detour_file.PARAMETERS, detour_file.detour_document, "detour"),
}
METHOD_NAMES = {"rule": "rule", "field": "potential field", "detour": "detour rule"}
CONDITIONS = ("intermediate", "proficient", "advanced", "expert")
RMS_WEIGHT = 0.002


def default_parameters(fmu: str | None = None) -> dict[str, float]:
    """The FMU's start values of the rule's parameters."""
    from auv_fmu_gym.fmu import load_model

    model = load_model(fmu)
    return {name: float(model.variable(name).start) for name in PARAMETERS}


def score(rows: list[dict[str, Any]]) -> tuple[float, float, bool]:
    """(the score, the success rate, whether every row flew without a refusal) of `rows` among obstacles."""
    ok = bool(rows) and all(r.get("error") is None and r.get("colav") is not None for r in rows)
    if not ok:
        return math.inf, 0.0, False
    success = sum(r["colav"]["success"] for r in rows) / len(rows)
    errors = [r["rms_e"] + r["rms_h"] for r in rows]
    return (1.0 - success) + RMS_WEIGHT * sum(errors) / len(errors), success, True


def fly_rule(
    parameters: dict[str, float],
    split: str,
    conditions,
    limit: int | None,
    fmu: str | None,
    threads: int,
    tmp: Path,
    gains: str | None = None,
    method: str = "rule",
) -> tuple[float, float, bool]:
    _, _, write, label = METHODS[method]
    path = tmp / f"{method}.json"
    path.write_text(json.dumps(write(parameters, {"trial": True})))
    files = f"{path}+{gains}" if gains else str(path)
    document = suite.fly_suite(
        [f"{label}={files}"],
        suite="colav",
        split=split,
        conditions=list(conditions),
        limit=limit,
        fmu=fmu,
        threads=threads,
    )
    return score(document["rows"])


def search_avoidance(
    out: str | Path,
    trials: int = 150,
    scenarios: int = 40,
    top: int = 5,
    conditions=CONDITIONS,
    seed: int = 0,
    fmu: str | None = None,
    threads: int = 2,
    progress: bool = True,
    method: str = "rule",
) -> dict[str, Any]:
    """Searches, selects on validation and writes the rule's (or the field's) file `out` (and `out` with
    .trials.csv: every trial); returns the file's document."""
    import optuna

    from auv_fmu_gym.fmu import find_fmu, load_model

    search, parameters_of, write, _ = METHODS[method]
    fmu = str(find_fmu(fmu))
    first = {
        "rule": lambda: default_parameters(fmu),
        "field": lambda: dict(FIELD_FIRST),
        "detour": lambda: {
            **{f"detour.{k.removeprefix('avoidance.')}": v for k, v in default_parameters(fmu).items()},
            "detour.hold": 3.0,
        },
    }[method]()
    with tempfile.TemporaryDirectory(prefix="auv-fmu-tune-") as tmp:

        def fly(parameters: dict[str, float], split: str, limit: int | None):
            value, success, ok = fly_rule(parameters, split, conditions, limit, fmu, threads, Path(tmp), method=method)
            return value, ok, {"success": success}

        tuned = tune(
            lambda trial: {
                name: float(trial.suggest_int(name, low, high))
                if isinstance(low, int)
                else trial.suggest_float(name, low, high)
                for name, low, high in search
            },
            fly,
            first,
            trials,
            scenarios,
            top,
            seed,
            progress,
            refused="a train scenario was refused",
        )
    first_value, first_ok, first_figures = tuned.first_validation
    description = {
        "tool": "auv-fmu-gym tune-avoidance" + (f" --method {method}" if method != "rule" else ""),
        "created": tuned.started.isoformat(timespec="seconds"),
        "fmu_guid": load_model(fmu).description.guid,
        "objective": f"failure rate (not completed within the cap, or a collision) + {RMS_WEIGHT} x mean RMS e + RMS h "
        f"(m), the PID path follower with the {METHOD_NAMES[method]}",
        "suite": "colav",
        "conditions": list(conditions),
        "train_scenarios_per_condition": scenarios,
        "trials": trials,
        "completed_trials": tuned.completed,
        "sampler": f"optuna {optuna.__version__} TPESampler(seed={seed}), "
        + {"rule": "the FMU's defaults", "field": "the field's first values (FIELD_FIRST)"}.get(
            method, "the tuned rule's values with a hold of 3"
        )
        + " as trial 0",
        "search": {name: [low, high, "integer" if isinstance(low, int) else "uniform"] for name, low, high in search},
        "selection": f"the best of the {min(top, tuned.completed)} best train trials on the validation split",
        "wall_seconds": tuned.wall_seconds,
        "chosen_trial": tuned.chosen.number,
        "train_score": tuned.chosen.value,
        "train_success": tuned.chosen.user_attrs.get("success"),
        "validation_score": tuned.validation_score,
        "validation_success": tuned.validation_figures["success"],
        "provisional": first,
        "provisional_train_score": tuned.study.trials[0].value,
        "provisional_validation_score": first_value if first_ok else None,
        "provisional_validation_success": first_figures["success"],
    }
    document = write({k: float(tuned.chosen.params[k]) for k in parameters_of}, description)
    out = Path(out)
    write_trials(out.with_suffix(".trials.csv"), tuned, [name for name, _, _ in search], ("success",))
    save_text(out, json.dumps(document, indent=1) + "\n")
    return document

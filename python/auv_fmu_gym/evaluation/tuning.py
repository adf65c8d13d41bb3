"""The search behind the tuned baselines (`tune-pid`, `tune-avoidance`): Optuna's TPE sampler over named
parameters on the train split, the given starting values as trial 0, then the `top` best trials flown on the
validation split and the best there chosen. The test split is never flown here."""

from __future__ import annotations

import datetime
import math
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from auv_fmu_gym.basics.files import save_text

# fly(parameters, split, limit) -> (score, every scenario flown as required, figures to record beside the score)
Fly = Callable[[dict[str, float], str, int | None], tuple[float, bool, dict[str, float]]]


@dataclass
class Tuned:
    study: Any
    completed: int
    chosen: Any
    validation_score: float
    validation_figures: dict[str, float]
    first_validation: tuple[float, bool, dict[str, float]]
    started: datetime.datetime
    wall_seconds: float


def tune(
    suggest: Callable[[Any], dict[str, float]],
    fly: Fly,
    first: dict[str, float],
    trials: int,
    scenarios: int,
    top: int,
    seed: int,
    progress: bool,
    refused: str,
) -> Tuned:
    """Minimizes `fly(parameters, "train", scenarios)` over `suggest(trial)`; a trial whose flights are not all as
    required is pruned with the reason `refused`. Raises RuntimeError when no trial, or none of the best on
    validation, flew as required."""
    import optuna

    if trials < 1 or scenarios < 1 or top < 1:
        raise ValueError("--trials, --scenarios and --top must each be at least 1")
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    study = optuna.create_study(direction="minimize", sampler=optuna.samplers.TPESampler(seed=seed))
    study.enqueue_trial(first)
    started = datetime.datetime.now(datetime.UTC)

    def objective(trial) -> float:
        value, ok, figures = fly(suggest(trial), "train", scenarios)
        if not ok:
            raise optuna.TrialPruned(refused)
        for name, x in figures.items():
            trial.set_user_attr(name, x)
        return value

    study.optimize(objective, n_trials=trials, show_progress_bar=progress)
    done = [t for t in study.trials if t.state == optuna.trial.TrialState.COMPLETE]
    if not done:
        raise RuntimeError(f"no trial completed: {refused}")
    best = sorted(done, key=lambda t: t.value)[:top]
    validated = []
    for t in best:
        value, ok, figures = fly(dict(t.params), "validation", None)
        validated.append((value if ok else math.inf, figures, t))
    first_validation = fly(first, "validation", None)
    value, figures, chosen = min(validated, key=lambda v: v[0])
    if not math.isfinite(value):
        raise RuntimeError(f"none of the {len(best)} best trials flew every validation scenario")
    return Tuned(
        study=study,
        completed=len(done),
        chosen=chosen,
        validation_score=value,
        validation_figures=figures,
        first_validation=first_validation,
        started=started,
        wall_seconds=round((datetime.datetime.now(datetime.UTC) - started).total_seconds(), 1),
    )


def write_trials(path: Path, tuned: Tuned, names: list[str], figures: tuple[str, ...] = ()) -> None:
    """Every trial as CSV: number, state, train score, the recorded `figures`, then the parameters `names`."""
    lines = [",".join(["trial", "state", "train_score", *(f"train_{f}" for f in figures), *names])]
    for t in tuned.study.trials:
        score = "" if t.value is None else f"{t.value:.6f}"
        recorded = [f"{t.user_attrs[f]:.4f}" if f in t.user_attrs else "" for f in figures]
        values = [f"{t.params[name]:.6g}" if name in t.params else "" for name in names]
        lines.append(",".join([str(t.number), t.state.name, score, *recorded, *values]))
    save_text(path, "\n".join(lines) + "\n")

"""The data of a distillation: flights of a controller on training scenarios, and the observations they visit
labelled with what the agents would command there."""

from __future__ import annotations

import os
from typing import Any

import numpy as np

from auv_fmu_gym import suite as suites
from auv_fmu_gym.evaluation.controllers import Controller
from auv_fmu_gym.evaluation.flight import Trajectory, fly_each
from auv_fmu_gym.export.policy import NumpyPolicy


def train_scenarios(
    conditions: list[str], count: int, start: int = 0, suite: str = "standard", fmu: str | os.PathLike | None = None
) -> list[dict[str, Any]]:
    """Scenarios `start .. start + count - 1` of each condition of the suite's train split (never validation or
    test: the distillation is chosen on validation and judged on test)."""
    every = suites.expand(suite, "train", conditions, start + count, fmu)
    out = []
    for c in conditions:
        out += [s for s in every if s["condition"] == c][start : start + count]
    return out


def flights(
    controller: Controller, scenarios: list[dict[str, Any]], fmu: str | os.PathLike | None = None
) -> list[Trajectory]:
    """`controller` flown on every scenario (one FMU instance for all)."""
    return list(fly_each(controller, scenarios, fmu))


def label(agent: NumpyPolicy, trajectories: list[Trajectory]) -> tuple[np.ndarray, np.ndarray]:
    """(X, y): every state the flights visited (the initial one and after each step) as `agent`'s observation, and
    the agent's action there (clipped, before scaling; one column per action variable)."""
    X = np.concatenate([np.column_stack([t[v] for v in agent.observation_variables]) for t in trajectories])
    X = X[np.all(np.isfinite(X), axis=1)]
    return X, agent.network(X)

"""The distillation loop (DAgger, Ross et al. 2011): fit formulas to the agents' actions on the agents' own
flights, fly the formulas, label the states they visit with what the agents would command there, fit again on
everything gathered, and repeat. The agents fly together (the pair: one formula per fin, on each agent's own
observation), so the formulas meet the states they lead each other into.
"""

from __future__ import annotations

import os
from collections.abc import Callable
from typing import Any

import numpy as np

from auv_fmu_gym.distill import data, regress
from auv_fmu_gym.evaluation.controllers import Controller
from auv_fmu_gym.export import law
from auv_fmu_gym.export.policy import NumpyPolicy


def law_policy(agent: NumpyPolicy, laws: list[str], metadata: dict[str, Any]) -> NumpyPolicy:
    """The control law `laws` flown as `agent` flies: its variables, action and autopilots."""
    return NumpyPolicy(law.document(agent.document, laws, metadata))


def choose(fronts: list[list[regress.Candidate]], budget: int) -> list[regress.Candidate]:
    """Per action, the front's lowest error within `budget` nodes."""
    out = []
    for f in fronts:
        within = [c for c in f if c.nodes <= budget]
        if not within:
            raise ValueError(f"no formula of at most {budget} nodes on the front")
        out.append(min(within, key=lambda c: c.mse))
    return out


def run(
    agents: list[NumpyPolicy],
    conditions: list[str],
    budget: int,
    iterations: int = 3,
    per_iteration: int = 3,
    seed: int = 0,
    rows: int = 20_000,
    library: str = "operon",
    effort: float = 1.0,
    gains: dict[str, float] | None = None,
    suite: str = "standard",
    fmu: str | os.PathLike | None = None,
    log: Callable[[str], None] = print,
) -> dict[str, Any]:
    """Distil `agents` (each with one action and no history) into formulas of at most `budget` nodes.

    Iteration 0 labels the agents' own flights on `per_iteration` train scenarios of each condition (of `suite`'s
    train split); each of the `iterations` after it flies the formulas chosen so far on as many new train scenarios
    and adds what they visited. Each fit sees at most `rows` states drawn uniformly from all gathered. `gains` (an
    auv-fmu-pid-gains file's values) fly the autopilots beneath the agents and the formulas, as residual agents
    need. Returns the final fronts per agent, the chosen formulas, and the record of every iteration (data, fit
    time, what the flights did)."""
    for a in agents:
        if a.history > 1 or len(a.action_variables) != 1 or a.laws is not None:
            raise ValueError(f"{a.agent}: distillation takes a network of one action without a history")
    rng = np.random.default_rng(seed)
    gathered: list[list[tuple[np.ndarray, np.ndarray]]] = [[] for _ in agents]
    gains = dict(gains or {})
    controller = Controller("agents", list(agents), gains=gains)
    record = []
    fronts: list[list[regress.Candidate]] = []
    for it in range(iterations + 1):
        scenarios = data.train_scenarios(conditions, per_iteration, it * per_iteration, suite, fmu)
        flown = data.flights(controller, scenarios, fmu)
        for g, a in zip(gathered, agents, strict=True):
            g.append(data.label(a, flown))
        fronts, seconds = [], []
        for g, a in zip(gathered, agents, strict=True):
            X = np.concatenate([x for x, _ in g])
            y = np.concatenate([y for _, y in g])[:, 0]
            pick = rng.choice(len(X), min(rows, len(X)), replace=False)
            f, s = regress.fit(X[pick], y[pick], a.observation_variables, budget, seed + it, library, effort)
            fronts.append(f)
            seconds.append(round(s, 2))
        chosen = choose(fronts, budget)
        record.append(
            {
                "iteration": it,
                "flown_by": controller.label,
                "flights": len(flown),
                "completed": sum(t.completed for t in flown),
                "errors": sum(t.error is not None for t in flown),
                "states": [int(sum(len(x) for x, _ in g)) for g in gathered],
                "fit_seconds": seconds,
                "chosen": [{"text": c.text, "nodes": c.nodes, "mse": c.mse} for c in chosen],
            }
        )
        log(
            f"iteration {it}: {len(flown)} flights by {controller.label} ({record[-1]['completed']} completed), "
            f"states {record[-1]['states']}, fits {seconds} s; "
            + "; ".join(f"{a.agent} {c.nodes} nodes mse {c.mse:.5f}" for a, c in zip(agents, chosen, strict=True))
        )
        meta = {"distilled_from": [a.agent for a in agents], "iteration": it}
        controller = Controller(
            f"laws-{it}", [law_policy(a, [c.text], meta) for a, c in zip(agents, chosen, strict=True)], gains=gains
        )
    return {
        "budget": budget,
        "seed": seed,
        "library": library,
        "effort": effort,
        "gains": gains,
        "suite": suite,
        "conditions": conditions,
        "fronts": [[vars(c) for c in f] for f in fronts],
        "chosen": [vars(c) for c in choose(fronts, budget)],
        "iterations": record,
    }

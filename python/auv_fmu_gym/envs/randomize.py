"""Training under uncertainty: per episode, the vehicle, sensors and actuators of a suite's conditions drawn with
numpy and handed to the FMU at reset.

The definitions are the runtime's: the suite's conditions as `auv-policy-run suite --expand` resolves them from
configs/scenarios.toml (each condition's perturbations with its `include`s, the coefficient groups), and the
nominal values are the FMU's start values. Only the random numbers differ: the runtime draws an evaluation
scenario from SplitMix64 streams of its seed (reproducible rows), an episode draws from the environment's
`np_random` (Gymnasium's seeding). The distributions are the same (`python/tests/test_randomize.py` compares the
marginals of both samplers over thousands of draws):
- a perturbation of groups with `p`: each coefficient times exp(U(-ln(1+p), ln(1+p))), or one factor per group;
  with a given `factor` (suites file version 3): each coefficient times it; with a `factor` range [low, high]:
  times exp(U(ln low, ln high)), per coefficient or per group;
- a sensor or actuator setting: its value, or uniform in [low, high] (an Integer parameter: an integer in
  low..=high); any sensor setting also draws `sensor.seed` uniform in 0..2^31.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from auv_fmu_gym.suite import expansion

SEED_SPAN = 2**31


@dataclass(frozen=True)
class Condition:
    """One condition's uncertainty, resolved: (how its factor is drawn, common, coefficient names per group) and the
    settings. How: ("p", p) a spread, ("factor", f) a given factor, ("range", (low, high)) a log-uniform one."""

    name: str
    vehicle: tuple[tuple[tuple[str, Any], bool, tuple[str, ...]], ...]
    settings: tuple[tuple[str, float | tuple[float, float]], ...]  # sensor.* then actuator.*, in name order
    sensor: bool


class Randomizer:
    """Draws, per episode, one of `conditions` of `suite` (uniformly) and its uncertain parameters."""

    def __init__(self, model, suite: str, conditions: list[str], suites_file: str | None = None):
        if not conditions:
            raise ValueError("randomize: name at least one condition")
        doc = expansion(suite, "validation", conditions, limit=1, suites_file=suites_file)["suite"]
        groups = doc["groups"]
        by_name = {c["name"]: c for c in doc["conditions"]}
        self.conditions: list[Condition] = []
        for name in conditions:
            u = by_name[name].get("uncertainty") or {}
            vehicle = tuple(
                (_how(p), bool(p["common"]), tuple(f"vehicle.{n}" for n in groups[g]))
                for p in u.get("vehicle", [])
                for g in p["groups"]
            )
            settings = [
                (k, tuple(v) if isinstance(v, list) else float(v))
                for part in ("sensor", "actuator")
                for k, v in sorted(u.get(part, {}).items())
            ]
            self.conditions.append(Condition(name, vehicle, tuple(settings), bool(u.get("sensor"))))
        names = {n for c in self.conditions for _, _, ns in c.vehicle for n in ns} | {
            k for c in self.conditions for k, _ in c.settings
        }
        self.nominal: dict[str, float] = {}
        self.integer: set[str] = set()
        for name in sorted(names):
            v = model.variable(name)
            if v.type == "Integer":
                self.integer.add(name)
            elif name.startswith("vehicle."):
                self.nominal[name] = float(v.start)
        self.suite = suite

    def draw(self, rng: np.random.Generator) -> dict[str, Any]:
        """{condition, parameters, factors}: the FMU parameter values of one episode."""
        c = self.conditions[int(rng.integers(len(self.conditions)))]
        values: dict[str, float | int] = {}
        factors: dict[str, float] = {}
        for how, common, names in c.vehicle:
            shared = _factor(how, rng) if common or how[0] == "factor" else None
            for n in names:
                f = shared if shared is not None else _factor(how, rng)
                values[n] = self.nominal[n] * f
                factors[n] = f
        if c.sensor:
            values["sensor.seed"] = int(rng.integers(SEED_SPAN))
        for name, setting in c.settings:
            if name in self.integer:
                lo, hi = setting if isinstance(setting, tuple) else (setting, setting)
                values[name] = int(rng.integers(int(lo), int(hi), endpoint=True))
            elif isinstance(setting, tuple):
                values[name] = float(rng.uniform(*setting))
            else:
                values[name] = setting
        return {"suite": self.suite, "condition": c.name, "parameters": values, "factors": factors}


def _how(perturbation: dict[str, Any]) -> tuple[str, Any]:
    """A perturbation of the runtime's expansion as ("p", p), ("factor", f) or ("range", (low, high))."""
    if "factor" in perturbation:
        f = perturbation["factor"]
        return ("range", (float(f[0]), float(f[1]))) if isinstance(f, list) else ("factor", float(f))
    return ("p", float(perturbation["p"]))


def _factor(how: tuple[str, Any], rng: np.random.Generator) -> float:
    kind, value = how
    if kind == "p":
        return math.exp(math.log1p(value) * rng.uniform(-1.0, 1.0))
    if kind == "range":
        return math.exp(rng.uniform(math.log(value[0]), math.log(value[1])))
    return value  # a given factor draws nothing


def randomizer(
    model, randomize: dict[str, Any] | None, seed_suite: str, suites_file: str | None = None
) -> Randomizer | None:
    """An environment's `randomize` option, {"suite": S, "conditions": [..]} (the preset's [PRESET.env.randomize];
    the suite defaults to the environment's `seed_suite`), as its Randomizer; None without it."""
    if randomize is None:
        return None
    unknown = set(randomize) - {"suite", "conditions"}
    if unknown or "conditions" not in randomize:
        raise ValueError(f"randomize takes suite (default: seed_suite) and conditions, not {sorted(unknown)}")
    return Randomizer(model, randomize.get("suite", seed_suite), list(randomize["conditions"]), suites_file)

"""The avoidance-rule file (`auv-fmu-avoidance`, read by policy-runtime/src/avoidance.rs): the parameters of the
FMU's classical avoidance rule that a controller flies with, the rule switched on. Written by `auv-fmu-gym
tune-avoidance` (evaluation/avoidance_search.py); `policies/colav_classical.json` is the committed one."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from auv_fmu_gym.export.gains import read_parameters

FORMAT, VERSION = "auv-fmu-avoidance", 1
# Each parameter's rule (the FMU's min and max) as a refusal states it, and whether a value keeps it: avoidance.rs's
# RULES.
RULES = {
    "avoidance.distance": ("the blocking distance is a finite number >= 0 (m)", lambda v: v >= 0),
    "avoidance.margin": ("the blocking margin is a finite number >= 0 (rad)", lambda v: v >= 0),
    "avoidance.gain": ("the gain is a finite number from 0 to 1", lambda v: 0 <= v <= 1),
}
PARAMETERS = tuple(RULES)
SWITCH = "avoidance.enabled"


def read_avoidance(path: str | Path) -> dict[str, float] | None:
    """The parameters of an `auv-fmu-avoidance` file, checked as the runtime checks them (every one of
    `PARAMETERS`, each by its rule in `RULES`, which a refusal states); None if the file is another format."""
    return read_parameters(path, FORMAT, VERSION, RULES)


def avoidance_document(parameters: dict[str, float], description: dict[str, Any]) -> dict[str, Any]:
    return {"format": FORMAT, "version": VERSION, "description": description, "parameters": parameters}

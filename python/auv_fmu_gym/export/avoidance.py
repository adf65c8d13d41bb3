"""The avoidance-rule file (`auv-fmu-avoidance`, read by policy-runtime/src/avoidance.rs): the parameters of the
FMU's classical avoidance rule that a controller flies with, the rule switched on. Written by `auv-fmu-gym
tune-avoidance` (evaluation/avoidance_search.py); `policies/colav_classical.json` is the committed one."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

from auv_fmu_gym.export.gains import read_document

FORMAT, VERSION = "auv-fmu-avoidance", 1
PARAMETERS = ("avoidance.distance", "avoidance.margin", "avoidance.gain")
# Each parameter's rule (the FMU's min and max) as a refusal states it, and its largest value: avoidance.rs's RULES.
RULES = {
    "avoidance.distance": ("the blocking distance is a finite number >= 0 (m)", math.inf),
    "avoidance.margin": ("the blocking margin is a finite number >= 0 (rad)", math.inf),
    "avoidance.gain": ("the gain is a finite number from 0 to 1", 1.0),
}
SWITCH = "avoidance.enabled"


def read_avoidance(path: str | Path) -> dict[str, float] | None:
    """The parameters of an `auv-fmu-avoidance` file, checked as the runtime checks them (every one of
    `PARAMETERS`, each by its rule in `RULES`, which a refusal states); None if the file is another format."""
    document = read_document(path, FORMAT, VERSION)
    if document is None:
        return None
    parameters = document.get("parameters")
    if not isinstance(parameters, dict) or set(parameters) != set(PARAMETERS):
        raise ValueError(f"{path}: the parameters must be exactly {', '.join(PARAMETERS)}")
    for name, (rule, largest) in RULES.items():
        value = parameters[name]
        finite = isinstance(value, int | float) and not isinstance(value, bool) and math.isfinite(value)
        if not finite or not 0 <= value <= largest:
            raise ValueError(f"{path}: {name} = {value!r}: {rule}")
    return {k: float(v) for k, v in parameters.items()}


def avoidance_document(parameters: dict[str, float], description: dict[str, Any]) -> dict[str, Any]:
    return {"format": FORMAT, "version": VERSION, "description": description, "parameters": parameters}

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
SWITCH = "avoidance.enabled"


def read_avoidance(path: str | Path) -> dict[str, float] | None:
    """The parameters of an `auv-fmu-avoidance` file, checked as the runtime checks them (every one of
    `PARAMETERS`, finite, >= 0, the gain at most 1); None if the file is another format."""
    document = read_document(path, FORMAT, VERSION)
    if document is None:
        return None
    parameters = document.get("parameters")
    if not isinstance(parameters, dict) or set(parameters) != set(PARAMETERS):
        raise ValueError(f"{path}: the parameters must be exactly {', '.join(PARAMETERS)}")
    for name, value in parameters.items():
        bounded = name != "avoidance.gain" or value <= 1
        if not isinstance(value, int | float) or not math.isfinite(value) or value < 0 or not bounded:
            raise ValueError(f"{path}: {name} = {value!r}: finite and >= 0 (the gain at most 1)")
    return {k: float(v) for k, v in parameters.items()}


def avoidance_document(parameters: dict[str, float], description: dict[str, Any]) -> dict[str, Any]:
    return {"format": FORMAT, "version": VERSION, "description": description, "parameters": parameters}

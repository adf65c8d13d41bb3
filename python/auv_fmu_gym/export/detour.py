"""The detour-rule file (`auv-fmu-detour`, read by policy-runtime/src/detour.rs, which documents the rule): the
parameters of the rule with a memory, flown by the master through the autopilots' course and elevation setpoints.
Written by `auv-fmu-gym tune-avoidance --method detour` (evaluation/avoidance_search.py); `policies/colav_detour.json`
is the committed one."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from auv_fmu_gym.export.gains import read_parameters

FORMAT, VERSION = "auv-fmu-detour", 1
# Each parameter's rule as a refusal states it, and whether a value keeps it: detour.rs's RULES.
RULES = {
    "detour.distance": ("the blocking distance is a finite number >= 0 (m)", lambda v: v >= 0),
    "detour.margin": ("the blocking margin is a finite number >= 0 (rad)", lambda v: v >= 0),
    "detour.gain": ("the gain is a finite number from 0 to 1", lambda v: 0 <= v <= 1),
    "detour.hold": (
        "the hold is a whole number of sonar updates from 0 to 1000",
        lambda v: 0 <= v <= 1000 and float(v).is_integer(),
    ),
}
PARAMETERS = tuple(RULES)


def read_detour(path: str | Path) -> dict[str, float] | None:
    """The parameters of an `auv-fmu-detour` file, checked as the runtime checks them; None if the file is another
    format."""
    return read_parameters(path, FORMAT, VERSION, RULES)


def detour_document(parameters: dict[str, float], description: dict[str, Any]) -> dict[str, Any]:
    return {"format": FORMAT, "version": VERSION, "description": description, "parameters": parameters}

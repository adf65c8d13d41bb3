"""The potential-field file (`auv-fmu-potential-field`, read by policy-runtime/src/field.rs, which documents the
field): the parameters of the second classical avoidance, flown by the master through the autopilots' course and
elevation setpoints. Written by `auv-fmu-gym tune-avoidance --method field` (evaluation/avoidance_search.py);
`policies/colav_field.json` is the committed one."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from auv_fmu_gym.export.gains import read_parameters

FORMAT, VERSION = "auv-fmu-potential-field", 1
# Each parameter's rule as a refusal states it, and whether a value is inside: field.rs's RULES.
RULES = {
    "field.distance": ("the influence distance is a finite number > 0 (m)", lambda v: v > 0),
    "field.repulsion": ("the repulsion is a finite number >= 0", lambda v: v >= 0),
    "field.circulation": ("the circulation is a finite number >= 0", lambda v: v >= 0),
    "field.memory": ("the memory is a finite number from 0 up to, not including, 1", lambda v: 0 <= v < 1),
}
PARAMETERS = tuple(RULES)
# What the master sets on the FMU while a field flies: the autopilots follow its setpoints.
SWITCHES = ("setpoint.course_external", "setpoint.elevation_external")


def read_field(path: str | Path) -> dict[str, float] | None:
    """The parameters of an `auv-fmu-potential-field` file, checked as the runtime checks them; None if the file
    is another format."""
    return read_parameters(path, FORMAT, VERSION, RULES)


def field_document(parameters: dict[str, float], description: dict[str, Any]) -> dict[str, Any]:
    return {"format": FORMAT, "version": VERSION, "description": description, "parameters": parameters}

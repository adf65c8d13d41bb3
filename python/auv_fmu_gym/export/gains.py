"""The autopilot gains file (`auv-fmu-pid-gains`, read by policy-runtime/src/gains.rs): the six PID gains a tuned
baseline flies with, or that a residual agent corrects. Written by `auv-fmu-gym tune-pid`
(evaluation/pid_search.py); read by the evaluation, the restamp command and the environments (`gains=`)."""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

FORMAT, VERSION = "auv-fmu-pid-gains", 1


LOOPS, TERMS = ("surge", "rudder", "elevator"), ("kp", "ki", "kd")


def read_gains(path: str | Path) -> dict[str, float] | None:
    """The gains of an `auv-fmu-pid-gains` file, checked as the runtime checks them (policy-runtime/src/gains.rs:
    `autopilot.LOOP_TERM` names only, finite values >= 0, at least one); None if the file is another format."""
    try:
        document = json.loads(Path(path).read_text())
    except (OSError, ValueError):
        return None
    if not isinstance(document, dict) or document.get("format") != FORMAT:
        return None
    if document.get("version") != VERSION:
        raise ValueError(f"{path}: {FORMAT} version {document.get('version')!r}, this tool reads version {VERSION}")
    gains = document.get("gains")
    if not isinstance(gains, dict) or not gains:
        raise ValueError(f"{path}: no gains")
    for name, value in gains.items():
        loop, _, term = name.removeprefix("autopilot.").partition("_")
        if not name.startswith("autopilot.") or loop not in LOOPS or term not in TERMS:
            raise ValueError(f"{path}: {name!r} is no autopilot gain (autopilot.LOOP_TERM)")
        if not isinstance(value, int | float) or not math.isfinite(value) or value < 0:
            raise ValueError(f"{path}: {name} = {value!r}: a gain is a finite number >= 0")
    return {k: float(v) for k, v in gains.items()}


def gains_document(gains: dict[str, float], description: dict[str, Any]) -> dict[str, Any]:
    return {"format": FORMAT, "version": VERSION, "description": description, "gains": gains}


def restamp_gains(document: dict[str, Any], model_description, evidence: str) -> dict[str, Any]:
    """The gains `document` for the FMU of `model_description`, whose GUID has changed with the gains' behaviour
    shown unchanged (`evidence`, recorded in `description.restamped` with the old GUID); every gain must still be
    a parameter of that FMU. The runtime does not check a gains file's GUID: this keeps its record true."""
    if not evidence.strip():
        raise ValueError("restamp needs the evidence that the FMU's behaviour is unchanged")
    names = {v.name for v in model_description.modelVariables}
    missing = [n for n in document.get("gains", {}) if n not in names]
    if missing:
        raise ValueError(f"the FMU {model_description.guid} lacks the gains {', '.join(missing)}")
    old = document.get("description", {}).get("fmu_guid")
    if old == model_description.guid:
        return document
    out = json.loads(json.dumps(document))
    out["description"].setdefault("restamped", []).append(
        {"from": old, "to": model_description.guid, "evidence": evidence.strip()}
    )
    out["description"]["fmu_guid"] = model_description.guid
    return out

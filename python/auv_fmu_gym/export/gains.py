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


def read_document(path: str | Path, format_: str, version: int) -> dict[str, Any] | None:
    """The JSON document of `path` if it is of `format_` (a parameter file: gains, the avoidance rule), None if it
    is not JSON or of another format; another version is refused."""
    try:
        document = json.loads(Path(path).read_text())
    except (OSError, ValueError):
        return None
    if not isinstance(document, dict) or document.get("format") != format_:
        return None
    if document.get("version") != version:
        raise ValueError(f"{path}: {format_} version {document.get('version')!r}, this tool reads version {version}")
    return document


def read_parameters(
    path: str | Path, format_: str, version: int, rules: dict[str, tuple[str, Any]]
) -> dict[str, float] | None:
    """The `parameters` of a parameter file of `format_` (the avoidance rule, the potential field), checked as the
    runtime checks them: exactly the names of `rules` (name -> (the rule as a refusal states it, whether a finite
    value keeps it)), each finite and kept; None if the file is another format."""
    document = read_document(path, format_, version)
    if document is None:
        return None
    parameters = document.get("parameters")
    if not isinstance(parameters, dict) or set(parameters) != set(rules):
        raise ValueError(f"{path}: the parameters must be exactly {', '.join(rules)}")
    for name, (rule, keeps) in rules.items():
        value = parameters[name]
        finite = isinstance(value, int | float) and not isinstance(value, bool) and math.isfinite(value)
        if not finite or not keeps(value):
            raise ValueError(f"{path}: {name} = {value!r}: {rule}")
    return {k: float(v) for k, v in parameters.items()}


def read_gains(path: str | Path) -> dict[str, float] | None:
    """The gains of an `auv-fmu-pid-gains` file, checked as the runtime checks them (policy-runtime/src/gains.rs:
    `autopilot.LOOP_TERM` names only, finite values >= 0, at least one); None if the file is another format."""
    document = read_document(path, FORMAT, VERSION)
    if document is None:
        return None
    return check_gains(document.get("gains"), path)


def check_gains(gains: Any, path: str | Path) -> dict[str, float]:
    """`gains` (a file's `gains` field) checked as the runtime checks them, as floats."""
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


def restamp_gains(
    document: dict[str, Any],
    model_description,
    evidence: str,
    values: str = "gains",
    needs: list[str] | None = None,
) -> dict[str, Any]:
    """The parameter file `document` (gains; with `values="parameters"`, the avoidance rule or the potential field)
    for the FMU of `model_description`, whose GUID has changed with the file's behaviour shown unchanged (`evidence`,
    recorded in `description.restamped` with the old GUID); the FMU must still have what the file sets or writes
    (`needs`; by default the names of its values, the FMU parameters they are). The runtime refuses a parameter file
    stamped for another FMU (`description.fmu_guid`), so a new GUID needs this restamp."""
    if not evidence.strip():
        raise ValueError("restamp needs the evidence that the FMU's behaviour is unchanged")
    names = {v.name for v in model_description.modelVariables}
    missing = [n for n in (needs if needs is not None else document.get(values, {})) if n not in names]
    if missing:
        raise ValueError(f"the FMU {model_description.guid} lacks the parameters {', '.join(missing)}")
    old = document.get("description", {}).get("fmu_guid")
    if old == model_description.guid:
        return document
    out = json.loads(json.dumps(document))
    out["description"].setdefault("restamped", []).append(
        {"from": old, "to": model_description.guid, "evidence": evidence.strip()}
    )
    out["description"]["fmu_guid"] = model_description.guid
    return out

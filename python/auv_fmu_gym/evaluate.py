"""Fly the test path with a controller combination and measure how well it tracks.

Controllers: the FMU's PID autopilots (`pid`), the end-to-end agent (`e2e`), and the PID-assisted agents
(`ct` drives the rudder, `vt` the elevator, the FMU's PI the thrust, and its PID any fin without an agent).
Each run starts at rest at the first waypoint of the FMU's test path, in calm water or in the test current.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from . import rewards
from .envs import parse_waypoints
from .export import NumpyPolicy
from .fmu import FmuInstance, load_model

DT = 0.1
FIN_MAX = math.pi / 6
STATE = ["x", "y", "z", "phi", "theta", "psi", "u_r", "v_r", "w_r", "p", "q", "r"]
GUIDANCE = ["e", "h", "s", "chi", "upsilon", "chi_d", "upsilon_d"]
SIGNALS = [*STATE, "rudder", "elevator", "n_cmd", "delta_r_cmd", "delta_s_cmd", *GUIDANCE]
CURRENT_MODELS = {"calm": "input_only", "current": "constant"}


@dataclass
class Controller:
    """Which agents drive which actuator; the FMU's autopilots drive the rest."""

    label: str
    e2e: NumpyPolicy | None = None
    ct: NumpyPolicy | None = None
    vt: NumpyPolicy | None = None

    def __post_init__(self):
        if self.e2e is not None and (self.ct is not None or self.vt is not None):
            raise ValueError("the end-to-end agent drives every actuator: combine it with no other agent")
        for policy, agent in ((self.e2e, "PathFollowing"), (self.ct, "CrossTrack"), (self.vt, "VerticalTrack")):
            if policy is not None and policy.agent != agent:
                raise ValueError(f"{self.label}: a {policy.agent} policy given where a {agent} policy belongs")

    @property
    def autopilots(self) -> dict[str, bool]:
        return {
            "autopilot.surge": self.e2e is None,
            "autopilot.rudder": self.e2e is None and self.ct is None,
            "autopilot.elevator": self.e2e is None and self.vt is None,
        }


@dataclass
class Trajectory:
    label: str
    condition: str
    names: list[str]
    data: np.ndarray  # (steps + 1, len(names)): the initial values, then after each step
    path: list[tuple[float, float, float]]
    complete: bool
    u_d: float
    rewards: dict[str, np.ndarray] = field(default_factory=dict)

    def __getitem__(self, name: str) -> np.ndarray:
        return self.data[:, self.names.index(name)]

    @property
    def time(self) -> np.ndarray:
        return np.arange(self.data.shape[0]) * DT


def fly(
    controller: Controller,
    condition: str = "calm",
    fmu: str | None = None,
    max_steps: int = 3000,
    parameters: dict[str, Any] | None = None,
) -> Trajectory:
    """One run on the test path from rest at its first waypoint; `condition` is "calm" or "current"."""
    if condition not in CURRENT_MODELS:
        raise ValueError(f"condition must be one of {', '.join(CURRENT_MODELS)}, not {condition!r}")
    model = load_model(fmu)
    obs = {p: model.names(p) for p in ("obs_e2e", "obs_ct", "obs_vt")}
    names = SIGNALS + obs["obs_e2e"] + obs["obs_ct"] + obs["obs_vt"]
    inst = FmuInstance(model, ["n", "delta_r", "delta_s"], names, ["path_complete"], instance_name=controller.label)
    try:
        params: dict[str, Any] = dict(controller.autopilots)
        params["current.model"] = CURRENT_MODELS[condition]
        params.update(parameters or {})
        inst.reset(params)
        path_text, u_d = inst.get(["path", "u_d"])
        path = parse_waypoints(path_text)
        params["start.x"], params["start.y"], params["start.z"] = path[0]
        inst.reset(params)

        index = {n: i for i, n in enumerate(names)}
        e2e = [index[n] for n in obs["obs_e2e"]]
        ct = [index[n] for n in obs["obs_ct"]]
        vt = [index[n] for n in obs["obs_vt"]]
        rows = [inst.outputs.copy()]
        for _ in range(max_steps):
            out = inst.outputs
            if controller.e2e is not None:
                inst.inputs[:] = controller.e2e.inputs(out[e2e])
            if controller.ct is not None:
                inst.inputs[1] = controller.ct.inputs(out[ct])[0]
            if controller.vt is not None:
                inst.inputs[2] = controller.vt.inputs(out[vt])[0]
            inst.step(DT)
            rows.append(inst.outputs.copy())
            if inst.bool_outputs[0]:
                break
        complete = bool(inst.bool_outputs[0])
    finally:
        inst.close()
    return Trajectory(controller.label, condition, names, np.array(rows), path, complete, float(u_d))


def metrics(tr: Trajectory) -> dict[str, float | int | bool]:
    """Tracking and effort figures of a run (the initial sample excluded from the step-wise sums)."""
    e, h = np.abs(tr["e"][1:]), np.abs(tr["h"][1:])
    surge_error = tr.u_d - tr["u_r"][1:]
    fins = np.stack([tr["delta_r_cmd"][1:], tr["delta_s_cmd"][1:]]) / FIN_MAX
    e2e = tr.data[1:, [tr.names.index(n) for n in tr.names if n.startswith("obs_e2e[")]]
    ct = tr.data[1:, [tr.names.index(n) for n in tr.names if n.startswith("obs_ct[")]]
    vt = tr.data[1:, [tr.names.index(n) for n in tr.names if n.startswith("obs_vt[")]]
    return {
        "rms_e": float(np.sqrt(np.mean(e**2))),
        "max_e": float(e.max()),
        "iae_e": float(e.sum() * DT),
        "rms_h": float(np.sqrt(np.mean(h**2))),
        "max_h": float(h.max()),
        "iae_h": float(h.sum() * DT),
        "mean_e": float(np.mean(tr["e"][1:])),
        "mean_h": float(np.mean(tr["h"][1:])),
        "rms_surge_error": float(np.sqrt(np.mean(surge_error**2))),
        "mean_thrust": float(np.mean(tr["n_cmd"][1:])),
        "fin_rms": float(np.sqrt(np.mean(fins**2))),
        "fin_variation": float(np.abs(np.diff(fins, axis=1)).sum()),
        "e2e_return": float(sum(rewards.end_to_end(o) for o in e2e)),
        "ct_return": float(sum(rewards.cross_track(o, d) for o, d in zip(ct, fins[0], strict=True))),
        "vt_return": float(sum(rewards.vertical_track(o, d) for o, d in zip(vt, fins[1], strict=True))),
        "steps": len(e),
        "complete": tr.complete,
    }


COLUMNS = [
    ("rms_e", "RMS e m", "{:.3f}"),
    ("max_e", "max e m", "{:.2f}"),
    ("iae_e", "int|e| m s", "{:.1f}"),
    ("rms_h", "RMS h m", "{:.3f}"),
    ("max_h", "max h m", "{:.2f}"),
    ("iae_h", "int|h| m s", "{:.1f}"),
    ("rms_surge_error", "RMS u~ m/s", "{:.3f}"),
    ("fin_rms", "fin RMS", "{:.3f}"),
    ("fin_variation", "fin TV", "{:.2f}"),
    ("e2e_return", "E2E reward", "{:.3f}"),
    ("ct_return", "CT reward", "{:.3f}"),
    ("vt_return", "VT reward", "{:.3f}"),
    ("steps", "steps", "{}"),
    ("complete", "end", "{}"),
]


def evaluate(
    controllers: list[Controller], conditions=("calm", "current"), fmu: str | None = None, max_steps: int = 3000
) -> list[dict[str, Any]]:
    rows = []
    for controller in controllers:
        for condition in conditions:
            tr = fly(controller, condition, fmu, max_steps)
            rows.append({"controller": controller.label, "condition": condition, **metrics(tr)})
    return rows


def markdown_table(rows: list[dict[str, Any]]) -> str:
    header = ["controller", "condition"] + [title for _, title, _ in COLUMNS]
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for row in rows:
        cells = [row["controller"], row["condition"]]
        cells += [("yes" if row[k] else "no") if k == "complete" else fmt.format(row[k]) for k, _, fmt in COLUMNS]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def print_table(rows: list[dict[str, Any]]) -> None:
    from rich.console import Console
    from rich.table import Table

    table = Table(title="Test path (157.85 m, from rest at the first waypoint)")
    table.add_column("controller")
    table.add_column("condition")
    for _, title, _ in COLUMNS:
        table.add_column(title, justify="right")
    for row in rows:
        cells = [("yes" if row[k] else "no") if k == "complete" else fmt.format(row[k]) for k, _, fmt in COLUMNS]
        table.add_row(row["controller"], row["condition"], *cells)
    Console(width=200).print(table)


def write(
    rows: list[dict[str, Any]], json_path: str | Path | None, markdown_path: str | Path | None, about: dict[str, Any]
) -> None:
    if json_path:
        Path(json_path).parent.mkdir(parents=True, exist_ok=True)
        Path(json_path).write_text(json.dumps({"about": about, "results": rows}, indent=1) + "\n")
    if markdown_path:
        Path(markdown_path).parent.mkdir(parents=True, exist_ok=True)
        Path(markdown_path).write_text(markdown_table(rows))

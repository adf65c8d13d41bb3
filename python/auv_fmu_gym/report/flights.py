"""What the report flies, and how: the committed controllers, the samples of the suites' test splits, the
trajectories on the test path and at the walls and dead ends (`auv-policy-run fly --csv`), and one avoidance with its
sonar readings, flown through FMPy on the FMU's own autopilots and avoidance rule.

Every scenario comes from the runtime's expansion of configs/scenarios.toml (`auv_fmu_gym.suite`); nothing here
draws one."""

from __future__ import annotations

import csv
import io
import json
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from auv_fmu_gym import suite
from auv_fmu_gym.basics.files import data_file
from auv_fmu_gym.export.avoidance import SWITCH, read_avoidance


@dataclass(frozen=True)
class Controller:
    """A committed controller: its label in every table, what it is, and its files under policies/ (none: the
    paper's PID, the FMU's own autopilots with their default gains)."""

    label: str
    what: str
    files: tuple[str, ...] = ()

    def spec(self) -> str:
        """The runtime's controller grammar: `pid` or `LABEL=A.json[+B.json]`."""
        if not self.files:
            return "pid"
        return f"{self.label}=" + "+".join(str(data_file(f"policies/{f}")) for f in self.files)


CONTROLLERS = {
    c.label: c
    for c in (
        Controller("pid", "the paper's PID autopilots"),
        Controller("pid-tuned", "PID, gains tuned on the train split", ("pid_tuned.json",)),
        Controller("pid-robust", "PID, gains tuned under uncertainty", ("pid_robust.json",)),
        Controller("pair", "PID-assisted: one agent per fin", ("cross_track.json", "vertical_track.json")),
        Controller("e2e", "end-to-end agent", ("path_following.json",)),
        Controller(
            "laws", "the pair distilled into two 16-node formulas", ("law_cross_track.json", "law_vertical_track.json")
        ),
        Controller(
            "residual",
            "agents correcting the robust PID",
            ("pid_robust.json", "residual_rudder.json", "residual_elevator.json"),
        ),
        Controller("classical", "PID + the FMU's avoidance rule", ("colav_classical.json",)),
        Controller("detour", "PID + the rule with a memory, the best classical avoidance", ("colav_detour.json",)),
        Controller("learned", "learned avoidance agent", ("colav.json",)),
    )
}


@dataclass(frozen=True)
class Sample:
    """A representative part of one suite's test split: the first `limit` scenarios of each condition (each
    condition's scenarios are independent draws, so the first ones are as typical as any; no conditions: every one
    of the suite's), for some controllers."""

    key: str
    title: str
    suite: str
    conditions: tuple[str, ...]
    limit: int
    controllers: tuple[str, ...]
    metrics: tuple[str, ...]
    baseline: str


SAMPLES = (
    Sample(
        "path",
        "Path following",
        "standard",
        (),  # every condition of the standard suite
        6,
        ("pid", "pid-tuned", "pid-robust", "pair", "laws", "e2e"),
        ("rms_e", "rms_h"),
        "pid",
    ),
    Sample(
        "mismatch",
        "Where the model is wrong",
        "robust",
        ("mismatch-30", "all"),
        12,
        ("pid-tuned", "pid-robust", "pair", "laws", "residual"),
        ("rms_e", "rms_h"),
        "pid-robust",
    ),
    Sample(
        "colav",
        "Among obstacles",
        "colav",
        ("intermediate", "proficient", "advanced", "expert"),
        8,
        ("pid", "classical", "detour", "learned"),
        ("success", "rms_h", "clearance_min"),
        "classical",
    ),
)

TEST_PATH = ("test-path-calm", "test-path-current")
TEST_PATH_CONTROLLERS = ("pid", "pid-tuned", "pair", "e2e")
SCENES = ("horizontal", "vertical", "deadend", "deadend-closed")
SCENE_CONTROLLERS = ("pid", "classical", "detour", "learned")
# The avoidance whose sonar the report shows: the classical rule at the vertical wall of the colav test split.
SONAR_SCENE = "vertical"


def fly_sample(sample: Sample, fmu: Path, threads: int) -> dict[str, Any]:
    """The sample flown by the runtime: its `auv-fmu-eval` document, rows and per-condition statistics."""
    return suite.fly_suite(
        [CONTROLLERS[c].spec() for c in sample.controllers],
        suite=sample.suite,
        split="test",
        conditions=list(sample.conditions) or None,
        limit=sample.limit,
        fmu=fmu,
        threads=threads,
        baseline=sample.baseline,
    )


@dataclass
class Flight:
    """One flight's trajectory (time, x, y, z, e, h; NED metres) and its scenario's row."""

    controller: str
    condition: str
    track: dict[str, np.ndarray]
    row: dict[str, Any]

    @property
    def waypoints(self) -> np.ndarray:
        return _points(self.row["parameters"]["waypoints"], 3)

    @property
    def spheres(self) -> np.ndarray:
        """The obstacles in use (north, east, down, radius), none on a path without obstacles."""
        return _points(self.row.get("obstacles_in_use") or "", 4)


def _points(text: str, width: int) -> np.ndarray:
    points = [[float(v) for v in p.split(",")] for p in text.split(";") if p.strip()]
    return np.array(points, dtype=float).reshape(-1, width)


def fly_scenes(suite_name: str, conditions: tuple[str, ...], controllers: tuple[str, ...], fmu: Path) -> list[Flight]:
    """`auv-policy-run fly`: each controller on the first test scenario of each condition, with its trajectory."""
    args = ["fly", "--fmu", str(fmu), "--suites", str(suite.default_suites_file()), "--suite", suite_name]
    args += ["--split", "test"]
    for c in conditions:
        args += ["--condition", c]
    for c in controllers:
        args += ["--controller", CONTROLLERS[c].spec()]
    with tempfile.TemporaryDirectory(prefix="auv-fmu-report-") as tmp:
        trajectories, rows = Path(tmp) / "fly.csv", Path(tmp) / "fly.json"
        suite.run([*args, "--csv", str(trajectories), "--json", str(rows)])
        samples = csv.DictReader(io.StringIO(trajectories.read_text()))
        document = json.loads(rows.read_text())
    by_flight: dict[tuple[str, str], list[dict[str, str]]] = {}
    for s in samples:
        by_flight.setdefault((s["controller"], s["condition"]), []).append(s)
    flights = []
    for row in document["rows"]:
        mine = by_flight.get((row["controller"], row["condition"]), [])
        track = {k: np.array([float(s[k]) for s in mine]) for k in ("time", "x", "y", "z", "e", "h")}
        flights.append(Flight(row["controller"], row["condition"], track, row))
    return flights


@dataclass
class SonarFlight:
    """The classical rule's flight at one scene: the track, the clearance and the 15 x 15 sonar grid per step (rows
    from the lowest ray up, columns from port), with the scene's spheres and path."""

    condition: str
    track: np.ndarray  # (steps, 3): north, east, down
    clearance: np.ndarray
    grids: np.ndarray  # (steps, 15, 15)
    spheres: np.ndarray
    waypoints: np.ndarray
    step: float


SONAR_RAYS = 15


def fly_sonar(fmu: Path, condition: str = SONAR_SCENE) -> SonarFlight:
    """The FMU's avoidance rule (policies/colav_classical.json) on the PID autopilots, flown through FMPy (the
    package's lean driver over FMPy's FMU2Slave) on the colav test split's first `condition` scenario."""
    from auv_fmu_gym.fmu import FmuInstance, load_model

    (scenario,) = suite.expand("colav", "test", conditions=[condition], limit=1, fmu=fmu)
    rule = read_avoidance(data_file("policies/colav_classical.json"))
    parameters = {**scenario["parameters"], **rule, SWITCH: True}
    sonar = [f"sonar.closeness[{k}]" for k in range(1, SONAR_RAYS**2 + 1)]
    model = load_model(str(fmu))
    inst = FmuInstance(model, [], ["x", "y", "z", "collision.clearance", *sonar], ["path_complete"])
    track, clearance, grids = [], [], []
    try:
        inst.reset(parameters)
        for _ in range(int(scenario["max_steps"])):
            inst.step(float(scenario["step"]))
            out = np.array(inst.outputs)
            track.append(out[:3])
            clearance.append(out[3])
            grids.append(out[4:].reshape(SONAR_RAYS, SONAR_RAYS))
            if inst.bool_outputs[0]:
                break
    finally:
        inst.close()
    return SonarFlight(
        condition,
        np.array(track),
        np.array(clearance),
        np.array(grids),
        _points(scenario.get("obstacles_in_use") or "", 4),
        _points(scenario["parameters"]["waypoints"], 3),
        float(scenario["step"]),
    )

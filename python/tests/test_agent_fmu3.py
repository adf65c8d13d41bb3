"""The agent FMUs in FMI 3.0 (`make agents3`, target/agents3/*.fmu) against their FMI 2.0 forms, through FMPy.

The same library serves both versions; the 3.0 description is derived from the 2.0 one by `fmi3-description`
(the observation families `obs_ct[k]` become the array `obs_ct`), and the library derives the same arrays again at
instantiation from its policy. So: both descriptions validate and agree on every variable, the commands of the 3.0
agent are bitwise the 2.0 agent's for the same observations (in initialization mode and stepping, and after a saved
state is restored), and the 3.0 vehicle flown by 3.0 agents follows the test path to its end bitwise as the 2.0
vehicle flown by 2.0 agents does.
"""

import math
import os
import shutil
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave
from fmpy.validation import validate_fmu

ROOT = Path(__file__).resolve().parents[2]
AGENTS = ("cross_track", "vertical_track", "path_following", "residual_rudder", "colav", "law_cross_track")
H = 0.1
STATE = ("x", "y", "z", "psi", "theta", "e", "h")


def _folder(variable: str, default: Path) -> Path:
    return Path(os.environ.get(variable) or default)


@pytest.fixture(scope="module")
def agent_fmus() -> dict[str, tuple[Path, Path]]:
    """Each agent's 2.0 and 3.0 FMU."""
    two = _folder("AUV_AGENTS", ROOT / "target" / "agents")
    three = _folder("AUV_AGENTS3", ROOT / "target" / "agents3")
    found = {}
    for name in AGENTS:
        pair = (two / f"{name}.fmu", three / f"{name}.fmu")
        for p in pair:
            if not p.is_file():
                pytest.fail(f"{p} is missing: run `make agents agents3`")
        found[name] = pair
    return found


@pytest.fixture(scope="module")
def vehicle3(fmu_path) -> Path:
    path = _folder("AUV_FMU3", Path(fmu_path).parent.parent / "fmu3" / "auv_fmu.fmu")
    assert path.exists(), f"{path} does not exist: run `make fmu3`"
    return path


class Unit:
    """One instance of an FMU of either version, with reads and writes by 2.0 scalar names, so that the two
    versions are driven by the same code: a 3.0 array is read and written whole, by its one value reference."""

    def __init__(self, path: Path, name: str):
        self.md = read_model_description(str(path))
        self.v3 = self.md.fmiVersion.startswith("3.0")
        self.dir = extract(str(path))
        self.messages: list[str] = []
        kwargs = dict(
            guid=self.md.guid,
            unzipDirectory=self.dir,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=name,
        )
        self.vars = {v.name: v for v in self.md.modelVariables}
        if self.v3:
            self.slave = FMU3Slave(**kwargs)
            self.slave.instantiate(logMessage=lambda env, status, cat, msg: self.messages.append(msg.decode()))
        else:
            self.slave = FMU2Slave(**kwargs)
            self.slave.instantiate()
        self.time = 0.0

    def size(self, name: str) -> int:
        v = self.vars[name]
        return math.prod(d.start for d in v.dimensions) if v.dimensions else 1

    def refs(self, names: list[str]) -> tuple[list[int], int]:
        """The value references that carry the 2.0 scalars `names` (an array's, once), and their value count."""
        vrs: list[int] = []
        for n in names:
            base = n.split("[")[0] if self.v3 and n not in self.vars else n
            vr = self.vars[base].valueReference
            if vr not in vrs:
                vrs.append(vr)
        return vrs, sum(self.size(v.name) for v in self.md.modelVariables if v.valueReference in vrs)

    def get(self, names: list[str]) -> np.ndarray:
        vrs, n = self.refs(names)
        out = self.slave.getFloat64(vrs, n) if self.v3 else self.slave.getReal(vrs)
        assert len(out) == len(names) == n, (names, n)
        return np.array(out)

    def set(self, names: list[str], values) -> None:
        vrs, n = self.refs(names)
        assert n == len(values) == len(names)
        (self.slave.setFloat64 if self.v3 else self.slave.setReal)(vrs, [float(x) for x in values])

    def initialize(self, booleans: dict[str, bool] | None = None, done: bool = True) -> None:
        if self.v3:
            self.slave.enterInitializationMode(startTime=0.0)
        else:
            self.slave.setupExperiment(startTime=0.0)
            self.slave.enterInitializationMode()
        if booleans:
            self.slave.setBoolean([self.vars[k].valueReference for k in booleans], list(booleans.values()))
        if done:
            self.slave.exitInitializationMode()

    def step(self) -> None:
        if self.v3:
            event, terminate, early, _ = self.slave.doStep(self.time, H)
            assert (event, terminate, early) == (False, False, False)
        else:
            self.slave.doStep(self.time, H)
        self.time += H

    def close(self) -> None:
        self.slave.terminate()
        self.slave.freeInstance()
        shutil.rmtree(self.dir, ignore_errors=True)


def agent_annotation(fmu: Path) -> tuple[str, dict[str, bool]]:
    """The vehicle GUID and switches an agent FMU declares: 2.0's VendorAnnotations/Tool, 3.0's
    Annotations/Annotation."""
    with zipfile.ZipFile(fmu) as z:
        root = ET.fromstring(z.read("modelDescription.xml"))
    agent = root.find("VendorAnnotations/Tool[@name='auv-fmu']/Agent")
    if agent is None:
        agent = root.find("Annotations/Annotation[@type='auv-fmu']/Agent")
    switches = {p.get("name"): p.get("value") == "true" for p in agent.findall("VehicleParameter")}
    return agent.get("vehicleGuid"), switches


@pytest.mark.parametrize("name", AGENTS)
def test_the_3_0_agent_validates_and_declares_what_the_2_0_one_does(agent_fmus, name):
    two, three = agent_fmus[name]
    assert validate_fmu(str(three)) == []
    md2, md3 = read_model_description(str(two)), read_model_description(str(three), validate=True)
    assert md3.fmiVersion == "3.0" and md3.guid == md2.guid
    inputs2 = [v.name for v in md2.modelVariables if v.causality == "input"]
    family = inputs2[0].split("[")[0]
    arrays = {v.name: [d.start for d in v.dimensions] for v in md3.modelVariables if v.dimensions}
    assert arrays[family] == [sum(1 for n in inputs2 if n.startswith(f"{family}["))]
    # Every 2.0 input is an element of a 3.0 input, in order; the outputs are the same scalars.
    expanded = []
    for v in md3.modelVariables:
        if v.causality == "input":
            expanded += [f"{v.name}[{k}]" for k in range(1, arrays[v.name][0] + 1)] if v.dimensions else [v.name]
    assert expanded == inputs2
    outputs3 = [(u.variable.name, u.variable.valueReference) for u in md3.outputs]
    assert outputs3 == [(u.variable.name, u.variable.valueReference) for u in md2.outputs]
    for u in md3.outputs:  # direct feedthrough, declared on the arrays
        assert {d.name for d in u.dependencies} == {v.name for v in md3.modelVariables if v.causality == "input"}
    assert agent_annotation(three) == agent_annotation(two)
    with zipfile.ZipFile(two) as z2, zipfile.ZipFile(three) as z3:
        assert z3.read("resources/policy.json") == z2.read("resources/policy.json")
        assert z3.read("binaries/x86_64-linux/auv_agent.so") == z2.read("binaries/linux64/auv_agent.so")


@pytest.mark.parametrize("name", AGENTS)
def test_the_3_0_agent_commands_bitwise_as_the_2_0_one(agent_fmus, name):
    units = [Unit(p, f"{name}-{i}") for i, p in enumerate(agent_fmus[name])]
    inputs = [v.name for v in units[0].md.modelVariables if v.causality == "input"]
    outputs = [u.variable.name for u in units[0].md.outputs]
    rng = np.random.default_rng(11)
    try:
        for u in units:
            u.initialize(done=False)
        compared = 0
        for stage in ("initialization", "stepping"):
            for _ in range(40):
                obs = rng.uniform(-1.2, 1.2, len(inputs))
                commands = []
                for u in units:
                    u.set(inputs, obs)
                    commands.append(u.get(outputs))
                assert commands[0].tobytes() == commands[1].tobytes(), (stage, commands)
                compared += 1
            if stage == "initialization":
                for u in units:
                    u.slave.exitInitializationMode()
        saved_obs = rng.uniform(-1, 1, len(inputs))
        after = []
        for u in units:
            u.set(inputs, saved_obs)
            state = u.slave.getFMUState()
            u.step()
            u.set(inputs, -saved_obs)
            u.slave.setFMUState(state)
            u.slave.freeFMUState(state)
            after.append(u.get(outputs))
        assert after[0].tobytes() == after[1].tobytes()
        print(f"{name}: {compared} observations and a restored state, the 2.0 and 3.0 commands bitwise equal")
    finally:
        for u in units:
            u.close()


def fly(vehicle_fmu: Path, agent_fmus: list[Path], steps: int) -> np.ndarray:
    """The vehicle flown by agent FMUs to the end of the test path, ordered as the runtime orders them (the
    agents read the vehicle's observations and the vehicle their commands, then every FMU steps)."""
    vehicle = Unit(vehicle_fmu, "vehicle")
    agents = [Unit(p, p.stem) for p in agent_fmus]
    try:
        switches: dict[str, bool] = {}
        switch = {"n": "autopilot.surge", "delta_r": "autopilot.rudder", "delta_s": "autopilot.elevator"}
        for a in agents:
            for n in (u.variable.name for u in a.md.outputs):
                switches[switch[n]] = False
        vehicle.initialize(switches)
        for a in agents:
            a.initialize()
        rows = []
        for _ in range(steps):
            for a in agents:
                inputs = [v.name for v in a.md.modelVariables if v.causality == "input"]
                if a.v3:  # the 2.0 scalar names the arrays stand for
                    inputs = [
                        f"{v.name}[{k}]" if v.dimensions else v.name
                        for v in a.md.modelVariables
                        if v.causality == "input"
                        for k in range(1, a.size(v.name) + 1)
                    ]
                outputs = [u.variable.name for u in a.md.outputs]
                a.set(inputs, vehicle.get(inputs))
                vehicle.set(outputs, a.get(outputs))
            vehicle.step()
            for a in agents:
                a.step()
            rows.append(vehicle.get(list(STATE)))
        return np.array(rows)
    finally:
        for u in [vehicle, *agents]:
            u.close()


def test_3_0_agents_fly_the_3_0_vehicle_bitwise_as_in_2_0(agent_fmus, fmu_path, vehicle3):
    pair = ["cross_track", "vertical_track"]
    steps = 1100  # the test path, to its end
    two = fly(Path(fmu_path), [agent_fmus[n][0] for n in pair], steps)
    three = fly(vehicle3, [agent_fmus[n][1] for n in pair], steps)
    assert two.tobytes() == three.tobytes()
    assert np.abs(three[:, 5]).max() < 10  # it tracked the path (|e| stays small)
    worst = np.abs(three[:, 5]).max()
    print(f"the pair on the test path: {steps} steps, 3.0 bitwise equal to 2.0, max |e| {worst:.3f} m")

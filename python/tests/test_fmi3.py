"""The FMI 3.0 FMU (target/fmu3/auv_fmu.fmu, `make fmu3`) against the FMI 2.0 one, both through FMPy.

The same flights give bitwise the same outputs in both versions: every output of the 3.0 FMU, its arrays read as
one value reference each, against the 2.0 FMU's scalars of the same names (`NAME[k]` for element k of the array
NAME, row-major), so that a wrong mapping of an array onto the scalars' storage (an offset, an order, a type) shows.
The flights: the test path on its autopilots to the path's end (FMPy's simulate_fmu in both versions), a colav
suite scenario among the advanced level's spheres with the classical avoidance rule on, and a robust suite
scenario with sensor noise and a wrong vehicle model, each a few hundred steps with a state saved mid-flight,
restored and flown again, and serialized (the same bytes in both versions). The 3.0 model description passes
FMPy's validation, and the 3.0 entry points refuse what the model description says they do not support.
"""

import ctypes
import math
import os
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave
from fmpy.validation import validate_fmu

from auv_fmu_gym import suite

H = 0.1


@pytest.fixture(scope="module")
def fmu3(fmu_path) -> Path:
    path = Path(os.environ.get("AUV_FMU3") or Path(fmu_path).parent.parent / "fmu3" / "auv_fmu.fmu")
    assert path.exists(), f"{path} does not exist: run `make fmu3` first (or set AUV_FMU3)"
    return path


class Flight:
    """One instance of either version through FMPy, reading every output in the 3.0 description's order."""

    def __init__(self, path: Path, md3, folder: Path):
        self.md = read_model_description(str(path))
        self.v3 = self.md.fmiVersion.startswith("3.0")
        self.messages: list[str] = []
        unzipped = extract(str(path), unzipdir=str(folder))
        kwargs = dict(
            guid=self.md.guid,
            unzipDirectory=unzipped,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName="equality",
        )
        by_name = {v.name: v for v in self.md.modelVariables}
        self.types = {v.name: v.type for v in self.md.modelVariables}
        # The outputs as the 3.0 description lists them, by type: (value references, number of values).
        self.outputs: dict[str, tuple[list[int], int]] = {}
        for v in md3.modelVariables:
            if v.causality != "output":
                continue
            n = math.prod(d.start for d in v.dimensions) if v.dimensions else 1
            kind = {"Float64": "real", "Int32": "integer", "Boolean": "boolean", "String": "string"}[v.type]
            vrs, count = self.outputs.setdefault(kind, ([], 0))
            if self.v3:
                vrs.append(v.valueReference)
            else:
                names = [f"{v.name}[{k}]" for k in range(1, n + 1)] if v.dimensions else [v.name]
                vrs.extend(by_name[name].valueReference for name in names)
            self.outputs[kind] = (vrs, count + n)
        if self.v3:
            self.slave = FMU3Slave(**kwargs)
            self.slave.instantiate(logMessage=self._log3)
        else:
            self.slave = FMU2Slave(**kwargs)
            self.slave.instantiate()

    def _log3(self, env, status, category, message):
        self.messages.append(message.decode())

    def set(self, values: dict) -> None:
        s = self.slave
        for name, value in values.items():
            vr = [next(v.valueReference for v in self.md.modelVariables if v.name == name)]
            kind = self.types[name]
            if kind in ("Real", "Float64"):
                (s.setFloat64 if self.v3 else s.setReal)(vr, [float(value)])
            elif kind in ("Integer", "Int32"):
                (s.setInt32 if self.v3 else s.setInteger)(vr, [int(value)])
            elif kind == "Boolean":
                s.setBoolean(vr, [bool(value)])
            else:
                s.setString(vr, [str(value)])

    def initialize(self, parameters: dict) -> None:
        self.set(parameters)
        if self.v3:
            self.slave.enterInitializationMode(startTime=0.0)
        else:
            self.slave.setupExperiment(startTime=0.0)
            self.slave.enterInitializationMode()
        self.slave.exitInitializationMode()
        self.time = 0.0

    def read(self) -> bytes:
        """Every output, as bytes: floats bit for bit, then the integers, the booleans and the strings."""
        s, parts = self.slave, []
        for kind, (vrs, n) in self.outputs.items():
            if kind == "real":
                values = s.getFloat64(vrs, n) if self.v3 else s.getReal(vrs)
                parts.append(np.array(values, dtype=np.float64).tobytes())
            elif kind == "integer":
                values = s.getInt32(vrs, n) if self.v3 else s.getInteger(vrs)
                parts.append(np.array(values, dtype=np.int32).tobytes())
            elif kind == "boolean":
                values = s.getBoolean(vrs, n) if self.v3 else s.getBoolean(vrs)
                parts.append(bytes(bool(b) for b in values))
            else:
                values = s.getString(vrs, n) if self.v3 else s.getString(vrs)
                parts.append(b"\0".join(values))
            assert len(values) == n
        return b"|".join(parts)

    def real(self, names: list[str]) -> np.ndarray:
        """The named Float64 outputs of this version (an array's elements in order)."""
        vrs = [next(v.valueReference for v in self.md.modelVariables if v.name == n) for n in names]
        if self.v3:
            n = sum(
                math.prod(d.start for d in v.dimensions) if v.dimensions else 1
                for v in self.md.modelVariables
                if v.valueReference in vrs
            )
            return np.array(self.slave.getFloat64(vrs, n))
        return np.array(self.slave.getReal(vrs))

    def step(self) -> None:
        if self.v3:
            event, terminate, early, last = self.slave.doStep(self.time, H)
            assert (event, terminate, early) == (False, False, False)
            self.time += H
            assert last == self.time
        else:
            self.slave.doStep(self.time, H)
            self.time += H

    def close(self) -> None:
        self.slave.terminate()
        self.slave.freeInstance()


def fly(path: Path, md3, folder: Path, parameters: dict, steps: int, save_at: int):
    """Outputs after every step; the steps after `save_at` flown again from the state saved there; that state
    serialized; the most each sonar ray read over the flight."""
    f = Flight(path, md3, folder)
    f.initialize(parameters)
    sonar = ["sonar.closeness"] if f.v3 else [f"sonar.closeness[{k}]" for k in range(1, 226)]
    rows, state, seen = [f.read()], None, np.zeros(225)
    for i in range(steps):
        if i == save_at:
            state, saved_time = f.slave.getFMUState(), f.time
        f.step()
        rows.append(f.read())
        seen = np.maximum(seen, f.real(sonar))
    serialized = f.slave.serializeFMUState(state)
    f.slave.setFMUState(state)
    f.time = saved_time
    again = []
    for _ in range(save_at, steps):
        f.step()
        again.append(f.read())
    f.slave.freeFMUState(state)
    f.close()
    return rows, again, serialized, seen


def compare(fmu_path, fmu3, tmp_path, parameters: dict, steps: int = 300, save_at: int = 120):
    md3 = read_model_description(str(fmu3))
    two = fly(Path(fmu_path), md3, tmp_path / "fmi2", parameters, steps, save_at)
    three = fly(fmu3, md3, tmp_path / "fmi3", parameters, steps, save_at)
    rows2, again2, serialized2, sonar2 = two
    rows3, again3, serialized3, sonar3 = three
    assert len(rows2) == len(rows3) == steps + 1
    different = [i for i, (a, b) in enumerate(zip(rows2, rows3, strict=True)) if a != b]
    assert not different, f"the 2.0 and 3.0 outputs differ after steps {different[:5]}"
    assert again2 == rows2[save_at + 1 :] and again3 == rows3[save_at + 1 :], "a restored state flew differently"
    assert serialized2 == serialized3, "the serialized states differ"
    assert sonar2.tobytes() == sonar3.tobytes() and sonar3.shape == (225,)
    print(f"{steps} steps, state saved at step {save_at}: {len(rows3[0])} bytes of outputs per step, bitwise equal")
    return sonar3


def test_the_3_0_model_description_validates_and_lists_arrays(fmu_path, fmu3):
    assert validate_fmu(str(fmu3)) == []
    md3 = read_model_description(str(fmu3), validate=True)
    md2 = read_model_description(str(fmu_path))
    assert md3.guid == md2.guid  # the instantiation token is the GUID
    arrays = {v.name: [d.start for d in v.dimensions] for v in md3.modelVariables if v.dimensions}
    assert arrays["sonar.closeness"] == [15, 15]
    for name in ("obs_ct", "obs_vt", "obs_e2e", "obs_colav"):
        assert arrays[name] == [sum(1 for v in md2.modelVariables if v.name.startswith(f"{name}["))]
    by2 = {v.name: v for v in md2.modelVariables}
    for v in md3.modelVariables:
        first = by2.get(f"{v.name}[1]" if v.dimensions else v.name)
        if v.causality == "independent":
            assert (v.name, v.valueReference) == ("time", 0)
            continue
        assert first is not None, v.name
        assert v.valueReference == first.valueReference
        assert (v.causality, v.variability, v.unit, v.displayUnit) == (
            first.causality,
            first.variability,
            first.unit,
            first.displayUnit,
        )
        assert {"Real": "Float64", "Integer": "Int32"}.get(first.type, first.type) == v.type
    # mixed units: scalars named as in 2.0
    assert "vehicle.added_mass[4]" in {v.name for v in md3.modelVariables}


def test_the_packaged_binary_is_the_2_0_fmus(fmu_path, fmu3):
    import zipfile

    with zipfile.ZipFile(fmu_path) as z2, zipfile.ZipFile(fmu3) as z3:
        assert z3.read("binaries/x86_64-linux/auv_fmu.so") == z2.read("binaries/linux64/auv_fmu.so")
        assert sorted(n for n in z3.namelist() if n.startswith("documentation/")) == sorted(
            n for n in z2.namelist() if n.startswith("documentation/")
        )


def test_the_test_path_to_its_end_is_the_same_in_both_versions(fmu_path, fmu3):
    names = ["x", "y", "z", "u_r", "e", "h", "s", "path_complete", "delta_r_cmd", "delta_s_cmd"]
    runs = [
        simulate_fmu(
            str(p),
            stop_time=300.0,
            step_size=0.2,
            output_interval=0.2,
            output=names,
            start_values={"stop_at_path_end": True},
        )
        for p in (fmu_path, fmu3)
    ]
    two, three = runs
    assert len(two) == len(three) and two["path_complete"][-1] and three["path_complete"][-1]
    assert 60 < two["time"][-1] < 300
    for name in ["time", *names]:
        assert two[name].tobytes() == three[name].tobytes(), name
    print(f"test path: {len(two)} rows to t = {two['time'][-1]}, bitwise equal")


def test_the_test_path_on_its_autopilots_flies_the_same(fmu_path, fmu3, tmp_path):
    compare(fmu_path, fmu3, tmp_path, {}, steps=400, save_at=150)


def test_a_colav_scenario_with_the_rule_flies_the_same_sonar(fmu_path, fmu3, tmp_path):
    scenario = suite.expand("colav", "validation", ["advanced"], 1, fmu_path)[0]
    sonar = compare(fmu_path, fmu3, tmp_path, {**scenario["parameters"], "avoidance.enabled": True}, steps=700)
    assert sonar.max() > 0.05, "the flight must see spheres for the sonar's comparison to mean something"
    print(f"colav: {np.count_nonzero(sonar)} of 225 rays saw a sphere, the closest at {sonar.max():.3f}")


def test_a_robust_scenario_with_sensor_noise_flies_the_same(fmu_path, fmu3, tmp_path):
    scenario = suite.expand("robust", "test", ["all"], 1, fmu_path)[0]
    assert scenario["parameters"]["sensor.noise.position"] > 0
    compare(fmu_path, fmu3, tmp_path, scenario["parameters"])


def test_the_3_0_entry_points_refuse_what_is_not_supported(fmu3, tmp_path):
    md3 = read_model_description(str(fmu3))
    f = Flight(fmu3, md3, tmp_path / "refusals")
    sonar = next(v.valueReference for v in md3.modelVariables if v.name == "sonar.closeness")
    f.initialize({})
    lib = f.slave.dll
    with pytest.raises(FMICallException):
        f.slave.getFloat64([sonar], 1)
    assert "nValues is 1, but the 1 value references hold 225 values" in f.messages[-1]
    f.slave.fmi3Reset(f.slave.component)
    f.initialize({})
    with pytest.raises(FMICallException):
        f.slave.getFloat64([sonar + 1], 1)
    assert "unknown value reference 401" in f.messages[-1]
    f.slave.fmi3Reset(f.slave.component)
    f.initialize({})
    assert f.slave.getFloat64([0], 1) == [0.0]  # time
    n = ctypes.c_size_t(99)
    assert lib.fmi3GetNumberOfVariableDependencies(ctypes.c_void_p(f.slave.component), sonar, ctypes.byref(n)) == 0
    assert n.value == 0  # declared dependencies="" (no direct feedthrough)
    for function in ("fmi3EnterConfigurationMode", "fmi3EnterEventMode", "fmi3EnterStepMode"):
        assert getattr(lib, function)(ctypes.c_void_p(f.slave.component)) == 3  # fmi3Error
        assert f.messages[-1].startswith(f"{function}: "), f.messages[-1]
    f.slave.fmi3Reset(f.slave.component)
    f.slave.freeInstance()
    for flag in ("eventModeUsed", "earlyReturnAllowed"):
        g = FMU3Slave(
            guid=md3.guid,
            unzipDirectory=str(tmp_path / "refusals"),
            modelIdentifier="auv_fmu",
            instanceName="refused",
        )
        messages: list[str] = []

        def log(env, status, category, message, messages=messages):
            messages.append(message.decode())

        with pytest.raises(Exception, match="Failed to instantiate"):
            g.instantiate(logMessage=log, **{flag: True})
        assert f"{flag} = true refused" in messages[-1]

"""A lean driver of the auv_fmu FMU on FMPy.

Per process the archive is extracted and its model description read once (`load_model`). Per environment one
`FMU2Slave` is instantiated once (`FmuInstance`); each step then writes the inputs, steps and reads the outputs
through FMPy's raw ctypes functions with preallocated arrays. A new episode is `fmi2Reset` followed by a new
initialization with the episode's fixed parameters (path, start, current): no new instance, no new extraction.
"""

from __future__ import annotations

import atexit
import ctypes
import os
import shutil
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import (
    FMU2Slave,
    calloc,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
    free,
)
from fmpy.model_description import ModelDescription, ModelVariable

FMU_ENV = "AUV_FMU"
DEFAULT_FMU = "target/fmu/auv_fmu.fmu"
STATUS = ("OK", "Warning", "Discard", "Error", "Fatal", "Pending")


class FmuError(RuntimeError):
    """An FMI call that did not return fmi2OK or fmi2Warning, with the FMU's last log messages."""


def find_fmu(path: str | os.PathLike | None = None) -> Path:
    """The FMU to use: `path`, else $AUV_FMU, else target/fmu/auv_fmu.fmu here or in a parent folder."""
    if path is None:
        path = os.environ.get(FMU_ENV)
    if path is not None:
        found = Path(path).expanduser().resolve()
        if not found.is_file():
            raise FileNotFoundError(f"FMU not found: {found} (build it with `make fmu`)")
        return found
    here = Path.cwd().resolve()
    for folder in (here, *here.parents):
        if (folder / DEFAULT_FMU).is_file():
            return folder / DEFAULT_FMU
    raise FileNotFoundError(f"FMU not found: set ${FMU_ENV} or build {DEFAULT_FMU} with `make fmu`")


@dataclass(frozen=True)
class FmuModel:
    """An extracted FMU and its model description, shared by every instance in the process."""

    path: Path
    unzipdir: str
    description: ModelDescription
    variables: dict[str, ModelVariable]

    def variable(self, name: str) -> ModelVariable:
        try:
            return self.variables[name]
        except KeyError:
            raise KeyError(f"the FMU {self.path.name} has no variable {name!r}") from None

    def vr(self, name: str) -> int:
        return self.variable(name).valueReference

    def enum_value(self, name: str, item: str | int) -> int:
        """The integer of enumeration item `item` of variable `name` (an int passes through)."""
        if isinstance(item, (int, np.integer)):
            return int(item)
        declared = self.variable(name).declaredType
        items = [] if declared is None else declared.items
        for i, it in enumerate(items):
            if it.name == item:
                return int(it.value) if it.value is not None else i + 1
        raise ValueError(f"{name} has no item {item!r}; items: {', '.join(it.name for it in items)}")

    def names(self, prefix: str) -> list[str]:
        """The names `prefix[1]`, `prefix[2]`, ... in index order."""
        found = [v.name for v in self.description.modelVariables if v.name.startswith(prefix + "[")]
        return sorted(found, key=lambda n: int(n[len(prefix) + 1 : -1]))


_models: dict[Path, FmuModel] = {}


def load_model(path: str | os.PathLike | None = None) -> FmuModel:
    """Extract the FMU and read its model description, once per process and FMU file."""
    fmu = find_fmu(path)
    model = _models.get(fmu)
    if model is None:
        description = read_model_description(str(fmu))
        if description.coSimulation is None:
            raise ValueError(f"{fmu} does not support co-simulation")
        unzipdir = extract(str(fmu))
        atexit.register(shutil.rmtree, unzipdir, ignore_errors=True)
        variables = {v.name: v for v in description.modelVariables}
        model = FmuModel(fmu, unzipdir, description, variables)
        _models[fmu] = model
    return model


_SETTERS = {
    "Real": "fmi2SetReal",
    "Integer": "fmi2SetInteger",
    "Enumeration": "fmi2SetInteger",
    "Boolean": "fmi2SetBoolean",
    "String": "fmi2SetString",
}
_CTYPES = {
    "Real": ctypes.c_double,
    "Integer": ctypes.c_int,
    "Enumeration": ctypes.c_int,
    "Boolean": ctypes.c_int,
    "String": ctypes.c_char_p,
}


class FmuInstance:
    """One co-simulation instance with fixed lists of Real inputs, Real outputs and Boolean outputs.

    `inputs` and `outputs` are numpy views of the preallocated ctypes buffers: write `inputs`, call `step`,
    read `outputs` (and `bool_outputs`).
    """

    def __init__(
        self,
        model: FmuModel,
        inputs: list[str],
        outputs: list[str],
        bool_outputs: list[str] = (),
        instance_name: str = "auv_fmu",
    ):
        self.model = model
        md = model.description
        self._log: list[str] = []
        self._slave = FMU2Slave(
            guid=md.guid,
            unzipDirectory=model.unzipdir,
            modelIdentifier=md.coSimulation.modelIdentifier,
            instanceName=instance_name,
        )
        self._callbacks = fmi2CallbackFunctions()
        self._callbacks.logger = fmi2CallbackLoggerTYPE(self._logger)
        self._callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        self._callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        self._slave.instantiate(callbacks=self._callbacks)
        self._c = self._slave.component
        f = self._slave._functions
        self._fn = f
        self._set_real, self._get_real, self._get_bool = f["fmi2SetReal"], f["fmi2GetReal"], f["fmi2GetBoolean"]
        self._do_step = f["fmi2DoStep"]

        self.input_names, self.output_names, self.bool_output_names = list(inputs), list(outputs), list(bool_outputs)
        self._in_vr, self._in_val, self.inputs = _buffers(model, self.input_names, ctypes.c_double, np.float64)
        self._out_vr, self._out_val, self.outputs = _buffers(model, self.output_names, ctypes.c_double, np.float64)
        self._bool_vr, self._bool_val, self.bool_outputs = _buffers(
            model, self.bool_output_names, ctypes.c_int, np.int32
        )
        self._n_in, self._n_out, self._n_bool = len(self.input_names), len(self.output_names), len(self._bool_vr)
        self.time = 0.0
        self._fresh = True
        self._closed = False

    def _logger(self, env, instance_name, status, category, message):
        text = (message or b"").decode("utf-8", "replace").replace("%%", "%")
        self._log.append(f"[{STATUS[status] if 0 <= status < len(STATUS) else status}] {text}")
        del self._log[:-20]

    def _check(self, status: int, call: str) -> None:
        if status > 1:
            last = "; ".join(self._log[-3:]) or "no log message"
            raise FmuError(f"{call} returned fmi2{STATUS[status] if status < len(STATUS) else status}: {last}")

    def reset(self, parameters: dict[str, float | int | bool | str] | None = None, start_time: float = 0.0) -> None:
        """Start a new episode: fmi2Reset (not on a fresh instance), then initialize with `parameters`."""
        f, c = self._fn, self._c
        if not self._fresh:
            self._check(f["fmi2Reset"](c), "fmi2Reset")
        self._fresh = False
        self._log.clear()
        self._check(f["fmi2SetupExperiment"](c, 0, 0.0, start_time, 0, 0.0), "fmi2SetupExperiment")
        self._check(f["fmi2EnterInitializationMode"](c), "fmi2EnterInitializationMode")
        if parameters:
            self.set(parameters)
        self._check(f["fmi2ExitInitializationMode"](c), "fmi2ExitInitializationMode")
        self.time = start_time
        self.read()

    def set(self, values: dict[str, float | int | bool | str]) -> None:
        """Set variables by name (enumerations by item name or integer), grouped into one call per type."""
        groups: dict[str, tuple[list[int], list]] = {}
        for name, value in values.items():
            var = self.model.variable(name)
            kind = var.type
            if kind == "Enumeration":
                value = self.model.enum_value(name, value)
            elif kind == "String":
                value = str(value).encode("utf-8")
            elif kind == "Boolean":
                value = int(bool(value))
            elif kind == "Integer":
                value = int(value)
            else:
                value = float(value)
            vrs, vals = groups.setdefault(kind, ([], []))
            vrs.append(var.valueReference)
            vals.append(value)
        for kind, (vrs, vals) in groups.items():
            n = len(vrs)
            status = self._fn[_SETTERS[kind]](self._c, (ctypes.c_uint * n)(*vrs), n, (_CTYPES[kind] * n)(*vals))
            if status > 1:
                names = [k for k in values if self.model.variable(k).type == kind]
                self._check(status, f"{_SETTERS[kind]}({', '.join(names)})")

    def get(self, names: list[str]) -> list:
        """Get variables by name (any type); slow path, for parameters and occasional reads."""
        result = []
        for name in names:
            var = self.model.variable(name)
            kind = "Integer" if var.type == "Enumeration" else var.type
            vr = (ctypes.c_uint * 1)(var.valueReference)
            value = (_CTYPES[kind] * 1)()
            self._check(self._fn[f"fmi2Get{kind}"](self._c, vr, 1, value), f"fmi2Get{kind}({name})")
            v = value[0]
            result.append(v.decode("utf-8") if kind == "String" else bool(v) if kind == "Boolean" else v)
        return result

    def read(self) -> None:
        """Refresh `outputs` and `bool_outputs`."""
        if self._n_out:
            self._check(self._get_real(self._c, self._out_vr, self._n_out, self._out_val), "fmi2GetReal")
        if self._n_bool:
            self._check(self._get_bool(self._c, self._bool_vr, self._n_bool, self._bool_val), "fmi2GetBoolean")

    def step(self, h: float) -> None:
        """Write `inputs`, advance by h, refresh the outputs."""
        c = self._c
        if self._n_in:
            status = self._set_real(c, self._in_vr, self._n_in, self._in_val)
            if status > 1:
                self._check(status, "fmi2SetReal(inputs)")
        status = self._do_step(c, self.time, h, 1)
        if status > 1:
            self._check(status, f"fmi2DoStep(t={self.time}, h={h})")
        self.time += h
        status = self._get_real(c, self._out_vr, self._n_out, self._out_val)
        if status > 1:
            self._check(status, "fmi2GetReal(outputs)")
        if self._n_bool:
            status = self._get_bool(c, self._bool_vr, self._n_bool, self._bool_val)
            if status > 1:
                self._check(status, "fmi2GetBoolean(outputs)")

    def close(self) -> None:
        if not self._closed:
            self._closed = True
            self._fn["fmi2FreeInstance"](self._c)
            self._slave.freeLibrary()

    def __del__(self):
        try:
            self.close()
        except Exception:  # interpreter shutdown: ctypes or the library may be gone already
            pass


def _buffers(model: FmuModel, names: list[str], ctype, dtype):
    n = len(names)
    vr = (ctypes.c_uint * n)(*(model.vr(name) for name in names))
    values = (ctype * n)()
    view = np.frombuffer(values, dtype=dtype) if n else np.zeros(0, dtype=dtype)
    return vr, values, view

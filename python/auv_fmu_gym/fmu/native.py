"""The FMU instances of the native vector environment: N instances of the shipped FMU in one `auv_fmu_native.Batch`
(crates/native-env, a Rust extension built by `make native`), which loads the FMU through crates/fmi-import and
steps every instance per call.

`NativeInstances.open` hands out `NativeInstance`s, one per environment, each with the interface of
`driver.FmuInstance` that the environments use (`reset`, `set`-free parameters at reset, `get`, `step`, `close`,
`time`, `messages`, the buffers `_in_val`, `_out_val`, `_bool_val`, `_int_val` and `outputs`): the buffers are rows of
the batch's (n, k) arrays, as ctypes arrays over the numpy memory exactly like FmuInstance's own (so indexing gives
Python floats and ints, as there). An environment built on one resets and steps as it does on FMPy; a vector
environment steps all of them at once with `NativeInstances.batch.step`.

This module imports the extension only when a batch is made: the FMPy path never needs it.
"""

from __future__ import annotations

import ctypes
from typing import Any

import numpy as np

from auv_fmu_gym.fmu.driver import FmuError, FmuModel

KINDS = ("Real", "Integer", "Boolean", "String")
NATIVE_MISSING = (
    "the native vector environment needs the auv_fmu_native extension: build and install it with `make native` "
    "(crates/native-env)"
)


def native_module():
    """The compiled extension, or ImportError saying how to build it."""
    try:
        import auv_fmu_native
    except ImportError as err:
        raise ImportError(f"{NATIVE_MISSING} ({err})") from None
    return auv_fmu_native


class NativeInstances:
    """`n` instances of `model`'s FMU in one batch, handed out in order by `open` (the environments' factory)."""

    def __init__(self, model: FmuModel, n: int, threads: int = 1):
        if n < 1:
            raise ValueError(f"a batch needs at least one instance, not {n}")
        if threads < 1:
            raise ValueError(f"threads must be at least 1, not {threads}")
        self.model, self.n, self.threads = model, int(n), int(threads)
        self.batch = None
        self.io: tuple[list[str], list[str], list[str], list[str]] | None = None
        self.instances: list[NativeInstance] = []

    def open(
        self, inputs: list[str], outputs: list[str], bool_outputs: list[str] = (), int_outputs: list[str] = ()
    ) -> NativeInstance:
        """The next instance; the first call makes the batch with these variables, the others must ask for the
        same (every environment of a vector environment exchanges the same variables)."""
        io = (list(inputs), list(outputs), list(bool_outputs), list(int_outputs))
        if self.batch is None:
            self._make(io)
        elif io != self.io:
            raise ValueError(f"every instance of a batch exchanges the same variables: {io} differs from {self.io}")
        if len(self.instances) == self.n:
            raise ValueError(f"the batch's {self.n} instances are all in use")
        instance = NativeInstance(self, len(self.instances))
        self.instances.append(instance)
        return instance

    def _make(self, io) -> None:
        native = native_module()
        m = self.model
        vrs = [[m.vr(name) for name in names] for names in io]
        self.batch = native.Batch(str(m.path), self.n, *vrs, threads=self.threads)
        self.io = io
        n = self.n
        self.inputs = np.zeros((n, len(io[0])), np.float64)
        self.outputs = np.zeros((n, len(io[1])), np.float64)
        self.bools = np.zeros((n, len(io[2])), np.int32)
        self.ints = np.zeros((n, len(io[3])), np.int32)
        # The vector step's own results: the observation as float32 (its width is set by `bind_episode`), the
        # rewards, the ends.
        self.rewards = np.zeros(n, np.float64)
        self.terminated = np.zeros(n, bool)
        self.truncated = np.zeros(n, bool)
        self.obs = np.zeros((n, 0), np.float32)
        self._bind()

    def _bind(self) -> None:
        self.batch.bind(
            self.inputs,
            self.outputs,
            self.bools,
            self.ints,
            self.obs,
            self.rewards,
            self.terminated,
            self.truncated,
        )

    def observe(self, n_obs: int) -> None:
        """The float32 observation the vector step writes: the first `n_obs` outputs."""
        self.obs = np.zeros((self.n, n_obs), np.float32)
        self._bind()


def _row(array: np.ndarray, i: int, ctype):
    """Row i of a C-contiguous (n, k) array as a ctypes array over the same memory (an empty one for k = 0)."""
    k = array.shape[1]
    if k == 0:
        return (ctype * 0)()
    return (ctype * k).from_buffer(array[i])


class NativeInstance:
    """Instance `index` of a `NativeInstances` batch, with `FmuInstance`'s interface (see the module docstring)."""

    def __init__(self, owner: NativeInstances, index: int):
        self.owner, self.index = owner, index
        self.model = owner.model
        self.instance_name = f"auv_fmu_{index}"
        self.input_names, self.output_names, self.bool_output_names, self.int_output_names = owner.io
        self._in_val = _row(owner.inputs, index, ctypes.c_double)
        self._out_val = _row(owner.outputs, index, ctypes.c_double)
        self._bool_val = _row(owner.bools, index, ctypes.c_int)
        self._int_val = _row(owner.ints, index, ctypes.c_int)
        self.inputs, self.outputs = owner.inputs[index], owner.outputs[index]
        self.bool_outputs, self.int_outputs = owner.bools[index], owner.ints[index]
        self._closed = False
        self._native = native_module()

    def _call(self, fn, *args):
        if self._closed:
            raise RuntimeError(f"FMU instance {self.instance_name!r} is closed")
        try:
            return fn(*args)
        except self._native.FmuRefused as err:
            raise FmuError(str(err)) from None

    @property
    def time(self) -> float:
        return self.owner.batch.time(self.index)

    @property
    def messages(self) -> list[str]:
        return self.owner.batch.messages(self.index)

    @property
    def closed(self) -> bool:
        return self._closed

    def reset(self, parameters: dict[str, Any] | None = None, start_time: float = 0.0) -> None:
        """A new episode: fmi2Reset (unless fresh), the initialization with `parameters` (grouped by type as
        `FmuInstance.set` groups them), the outputs read."""
        if self._closed:
            raise RuntimeError(f"FMU instance {self.instance_name!r} is closed: cannot reset")
        groups = self.model.group(parameters or {})
        parts = {kind: groups.get(kind, ([], [], [])) for kind in KINDS}
        order = [KINDS.index(kind) for kind in groups]
        names = [parts[kind][2] for kind in KINDS]
        self._call(
            self.owner.batch.reset,
            self.index,
            *((parts[kind][0], parts[kind][1]) for kind in KINDS),
            order,
            names,
            start_time,
        )

    def step(self, h: float) -> None:
        """Write `inputs`, advance by h, refresh the outputs (one instance; the vector step does all at once)."""
        self._call(self.owner.batch.advance, self.index, h)

    def get(self, names: list[str]) -> list:
        """Variables by name (any type), one call each."""
        getters = {
            "Real": self.owner.batch.get_real,
            "Integer": self.owner.batch.get_integer,
            "Boolean": self.owner.batch.get_boolean,
            "String": self.owner.batch.get_string,
        }
        result = []
        for name in names:
            var = self.model.variable(name)
            (value,) = self._call(getters[var.type], self.index, [var.valueReference])
            result.append(value)
        return result

    def read(self) -> None:
        """The outputs are read by every reset and step already."""

    def close(self) -> None:
        """Refuse later calls (the instance is freed with its batch)."""
        if not self._closed:
            self._closed = True
            self.owner.batch.close(self.index)

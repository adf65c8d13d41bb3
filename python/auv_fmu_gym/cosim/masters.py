"""The masters this project flies systems in: FMPy (`fly_fmpy`, with the runtime's transfer order or the masters'
Jacobi one) and Ecos (`load_ecospy`, `ecos_simulation`). libcosim needs no help beyond its own API."""

from __future__ import annotations

import os
import shutil
import sys
from collections.abc import Sequence
from pathlib import Path

from auv_fmu_gym.cosim.agents import VEHICLE
from auv_fmu_gym.cosim.structure import (
    Connection,
    System,
)


def load_ecospy():
    """Import ecospy. Its native library (ecospy 0.7.2) links libtbb.so.12, which the `tbb` wheel of the dev extra
    puts in this environment's lib/, where the dynamic linker does not look: load it first, by path, so that the
    dependency resolves to it (or have it on LD_LIBRARY_PATH, or install Debian's libtbb12)."""
    import ctypes

    lib = Path(sys.prefix) / "lib" / "libtbb.so.12"
    if lib.is_file():
        ctypes.CDLL(str(lib), mode=ctypes.RTLD_GLOBAL)
    import ecospy

    return ecospy


def ecos_simulation(ssp: str | os.PathLike, step_size: float, tmpdir: str | os.PathLike):
    """An Ecos simulation of the archive `ssp`, which Ecos extracts into the temporary folder and leaves there
    (`ecos_ssp_*`): `tmpdir` is that folder, for this call only."""
    ecospy = load_ecospy()
    saved = os.environ.get("TMPDIR")
    os.environ["TMPDIR"] = str(tmpdir)
    try:
        return ecospy.EcosSimulation(ssp_path=str(ssp), step_size=step_size)
    finally:
        if saved is None:
            del os.environ["TMPDIR"]
        else:
            os.environ["TMPDIR"] = saved


FLOWN = ("x", "y", "z", "e", "h")


def fly_fmpy(
    system: System,
    steps: int | None = None,
    *,
    transfer: str = "ordered",
    record: Sequence[str] = FLOWN,
    stop_at_path_end: bool = True,
) -> list[list[float]]:
    """Fly an agent system (the vehicle is component `vehicle`) in FMPy, one row of the vehicle's `record` per
    step, until `steps` steps, the stop time or (with `stop_at_path_end`) the vehicle's `path_complete`.

    `transfer="ordered"` is the runtime's loop (`auv-policy-run fly`): at each communication point the agents get
    the vehicle's outputs and the vehicle gets their commands, then every FMU steps. An agent computes its
    commands when they are read, so the step from t_k applies the command computed from the observation at t_k.
    `transfer="jacobi"` is what libcosim and Ecos do: every FMU steps with the inputs it was given, then all
    outputs are read and moved to the inputs at once; the initial values are propagated in initialization mode by
    one round of transfers per component (as both masters do)."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    if transfer not in ("ordered", "jacobi"):
        raise ValueError(f"transfer {transfer!r}: expected ordered or jacobi")
    fmus, refs, dirs = {}, {}, []
    try:
        for c in system.components:
            md = read_model_description(str(c.fmu))
            refs[c.name] = {v.name: v.valueReference for v in md.modelVariables}
            dirs.append(extract(str(c.fmu)))
            fmu = FMU2Slave(
                guid=md.guid,
                unzipDirectory=dirs[-1],
                modelIdentifier=md.coSimulation.modelIdentifier,
                instanceName=c.name,
            )
            fmu.instantiate()
            fmus[c.name] = fmu
            fmu.setupExperiment(startTime=system.start_time)
            fmu.enterInitializationMode()
            for name, value in c.parameters.items():
                vr = [refs[c.name][name]]
                if value.type == "String":
                    fmu.setString(vr, [value.value])  # FMPy encodes it (UTF-8)
                else:
                    setter = {"Real": fmu.setReal, "Integer": fmu.setInteger, "Boolean": fmu.setBoolean}[value.type]
                    setter(vr, [value.value])
        # Connections grouped per agent: (agent, [(vehicle vr, agent vr)] in, [(agent vr, vehicle vr)] out).
        agents: dict[str, tuple[list, list]] = {}
        for conn in system.connections:
            (sc, sv), (ec, ev) = Connection.split(conn.start), Connection.split(conn.end)
            if sc == VEHICLE:
                agents.setdefault(ec, ([], []))[0].append((refs[sc][sv], refs[ec][ev]))
            else:
                agents.setdefault(sc, ([], []))[1].append((refs[sc][sv], refs[ec][ev]))
        vehicle = fmus[VEHICLE]

        def pass_values(source, target, pairs):
            if pairs:
                values = source.getReal([a for a, _ in pairs])
                target.setReal([b for _, b in pairs], values)

        def transfer_all():
            """Jacobi: every output read first, then every input set."""
            moves = []
            for name, (inputs, outputs) in agents.items():
                if inputs:
                    moves.append((fmus[name], [b for _, b in inputs], vehicle.getReal([a for a, _ in inputs])))
                if outputs:
                    moves.append((vehicle, [b for _, b in outputs], fmus[name].getReal([a for a, _ in outputs])))
            for target, vrs, values in moves:
                target.setReal(vrs, values)

        if transfer == "jacobi":
            for _ in system.components:
                transfer_all()
        for fmu in fmus.values():
            fmu.exitInitializationMode()
        if transfer == "jacobi":
            transfer_all()
        if steps is None:
            if system.stop_time is None:
                raise ValueError("give steps: the system has no stop time")
            steps = round((system.stop_time - system.start_time) / system.base_step)
        record_vrs = [refs[VEHICLE][v] for v in record]
        complete = refs[VEHICLE].get("path_complete")
        rows = []
        for k in range(steps):
            t = system.start_time + k * system.base_step
            if transfer == "ordered":
                for name, (inputs, outputs) in agents.items():
                    pass_values(vehicle, fmus[name], inputs)
                    pass_values(fmus[name], vehicle, outputs)
            for fmu in fmus.values():
                fmu.doStep(currentCommunicationPoint=t, communicationStepSize=system.base_step)
            rows.append(vehicle.getReal(record_vrs))
            if transfer == "jacobi":
                transfer_all()
            if stop_at_path_end and complete is not None and vehicle.getBoolean([complete])[0]:
                break
        for fmu in fmus.values():
            fmu.terminate()
        return rows
    finally:
        for fmu in fmus.values():
            fmu.freeInstance()
        for d in dirs:
            shutil.rmtree(d, ignore_errors=True)

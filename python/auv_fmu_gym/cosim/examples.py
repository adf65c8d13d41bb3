"""The committed example system (examples/systems): the vehicle steered to a fixed heading by a controller FMU
built from C (tests/systems/heading_controller) with the FMI headers that FMPy ships."""

from __future__ import annotations

import os
import subprocess
import tempfile
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

from auv_fmu_gym.basics.files import repository_root
from auv_fmu_gym.basics.registry import STEP
from auv_fmu_gym.cosim.structure import (
    Component,
    Connection,
    System,
    osp_xml,
    real,
    ssd_xml,
    write_osp,
    write_ssp,
    zip_info,
)

HEADING_CONTROLLER_SRC = repository_root() / "tests" / "systems" / "heading_controller"


def fmi2_headers() -> Path:
    """The FMI 2.0 headers that FMPy ships (fmi2Functions.h and the types)."""
    import fmpy

    return Path(fmpy.__file__).parent / "c-code"


def build_c_fmu(source: str | os.PathLike, out_dir: str | os.PathLike, *, cc: str = "cc") -> Path:
    """Compile the C files of `source` (a folder with them and `modelDescription.xml`) into
    `out_dir/<modelIdentifier>.fmu`: modelDescription.xml and binaries/linux64/<modelIdentifier>.so."""
    source, out_dir = Path(source), Path(out_dir)
    md_bytes = (source / "modelDescription.xml").read_bytes()
    cosim = ET.fromstring(md_bytes).find("CoSimulation")
    if cosim is None:
        raise ValueError(f"{source}/modelDescription.xml declares no CoSimulation")
    ident = cosim.get("modelIdentifier")
    sources = sorted(str(p) for p in source.glob("*.c"))
    out_dir.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        lib = Path(tmp) / f"{ident}.so"
        # Only the fmi2* functions are exported (FMI2_Export marks them visible); -lm for fmod and friends.
        cmd = [cc, "-shared", "-fPIC", "-O2", "-std=c99", "-Wall", "-Wextra", "-fvisibility=hidden"]
        cmd += ["-I", str(fmi2_headers()), *sources, "-o", str(lib), "-lm"]
        done = subprocess.run(cmd, capture_output=True, text=True)
        if done.returncode != 0:
            raise RuntimeError(f"{' '.join(cmd)} failed:\n{done.stderr}")
        fmu = out_dir / f"{ident}.fmu"
        with zipfile.ZipFile(fmu, "w") as z:
            z.writestr(zip_info("modelDescription.xml"), md_bytes)
            z.writestr(zip_info(f"binaries/linux64/{ident}.so"), lib.read_bytes())
    return fmu


EXAMPLE_FILES = ("OspSystemStructure.xml", "SystemStructure.ssd")


def heading_example(
    vehicle_fmu: str | os.PathLike = "auv_fmu.fmu",
    controller_fmu: str | os.PathLike = "heading_controller.fmu",
    *,
    psi_d: float = 0.5,
    kp: float = 1.0,
    kd: float = 2.0,
    stop_time: float = 60.0,
    base_step: float = STEP,
) -> System:
    """The vehicle with its rudder autopilot off, steered by the C heading controller; surge and elevator stay on
    the vehicle's autopilots (so depth follows the default path's vertical guidance)."""
    return System(
        name="auv_heading_control",
        description="auv_fmu steered to a fixed heading by the heading_controller FMU",
        components=(
            Component("vehicle", vehicle_fmu, {"autopilot.rudder": False}),
            Component("controller", controller_fmu, {"psi_d": real(psi_d), "kp": real(kp), "kd": real(kd)}),
        ),
        connections=(
            Connection("vehicle.psi", "controller.psi"),
            Connection("vehicle.r", "controller.r"),
            Connection("controller.delta_r", "vehicle.delta_r"),
        ),
        base_step=base_step,
        stop_time=stop_time,
    )


def example_files() -> dict[str, bytes]:
    """The committed files of examples/systems, as the writer produces them now."""
    system = heading_example()
    return {"OspSystemStructure.xml": osp_xml(system), "SystemStructure.ssd": ssd_xml(system)}


def write_example(folder: str | os.PathLike, vehicle_fmu: str | os.PathLike | None = None) -> list[Path]:
    """Write the example files to `folder`; with `vehicle_fmu`, also build the controller FMU and make the folder
    runnable: both FMUs beside the OSP file, and `auv_heading_control.ssp`."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    written = []
    for name, data in example_files().items():
        (folder / name).write_bytes(data)
        written.append(folder / name)
    if vehicle_fmu is not None:
        controller = build_c_fmu(HEADING_CONTROLLER_SRC, folder)
        system = heading_example(vehicle_fmu, controller)
        write_osp(system, folder)
        written += [folder / system.component("vehicle").file_name, controller]
        written.append(write_ssp(system, folder / f"{system.name}.ssp"))
    return written

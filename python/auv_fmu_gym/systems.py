"""Co-simulation systems of FMUs, written once for two formats: libcosim's `OspSystemStructure.xml` and SSP 1.0.

A `System` is a list of `Component`s (an FMU file and typed parameter values), `Connection`s
`component.variable -> component.variable`, a base step size and start/stop times. From it:

- `osp_xml(system)`: `OspSystemStructure.xml` (OSP system structure 0.1, libcosim), FMUs referred to by file name,
  beside the file (`write_osp` copies them there);
- `ssd_xml(system)`: `SystemStructure.ssd` (SSP 1.0), FMUs under `resources/`, the parameter values inline as one
  SSV parameter set per component, all of the same name (`System.parameter_set`), and the base step size in the
  OSP annotation that libcosim reads; `write_ssp` packs it with the FMUs into a `.ssp` archive.

libcosim (boost property tree) and Ecos (pugixml) match SSP elements by their prefixed names, `ssd:`, `ssc:`, `ssv:`
and `osp:`, not by namespace: the prefixes below are therefore fixed. Output is deterministic (same system, same
bytes; archive entries with a fixed timestamp and mode), so that committed examples can be checked for staleness.

The example of issue 8, the vehicle steered by a heading controller FMU built from C, is `heading_example`;
`python -m auv_fmu_gym.systems examples/systems` rewrites the committed example files, and with `--fmu` also
builds the controller FMU and writes a runnable folder (FMUs, OSP file, `.ssp`).

The closed loops of issue 13, the vehicle flown by the trained agents as FMUs (`make agents`), are `agent_system`
(the vehicle, agent FMUs, each agent's inputs from the vehicle's outputs of the same names and its commands back,
and the vehicle's autopilot switches that the agents' VendorAnnotations declare); `write_agent_systems` writes
`auv_agents` (cross-track + vertical-track) and `auv_end_to_end` as `.ssp` archives and OSP folders, refusing an
agent trained for another vehicle GUID: `python -m auv_fmu_gym.systems agents --vehicle target/fmu/auv_fmu.fmu
--agents target/agents --out target/ssp` (`make ssp`). `fly_fmpy` flies such a system in FMPy with the runtime's
transfer order (`python -m auv_fmu_gym.systems fly-fmpy target/ssp/auv_agents`).
"""

from __future__ import annotations

import argparse
import math
import os
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
import zipfile
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path

from .files import repository_root

OSP_NS = "http://opensimulationplatform.com/MSMI/OSPSystemStructure"
SSD_NS = "http://ssp-standard.org/SSP1/SystemStructureDescription"
SSC_NS = "http://ssp-standard.org/SSP1/SystemStructureCommon"
SSV_NS = "http://ssp-standard.org/SSP1/SystemStructureParameterValues"
OSP_ANNOTATIONS_NS = "http://opensimulationplatform.com/SSP/OSPAnnotations"
OSP_ANNOTATION_TYPE = "com.opensimulationplatform"
SSP_PREFIXES = {"ssd": SSD_NS, "ssc": SSC_NS, "ssv": SSV_NS, "osp": OSP_ANNOTATIONS_NS}

TYPES = ("Real", "Integer", "Boolean", "String")
GENERATION_TOOL = "auv_fmu_gym.systems"
# Fixed archive metadata: the earliest date a zip entry can carry, and rw-r--r-- from a Unix host.
ZIP_DATE = (1980, 1, 1, 0, 0, 0)
ZIP_MODE = 0o100644 << 16

HEADING_CONTROLLER_SRC = repository_root() / "tests" / "systems" / "heading_controller"


@dataclass(frozen=True)
class Value:
    """A typed value: `type` is one of Real, Integer, Boolean, String."""

    type: str
    value: float | int | bool | str

    def __post_init__(self):
        if self.type not in TYPES:
            raise ValueError(f"unknown type {self.type!r}, expected one of {TYPES}")
        v = self.value
        if self.type == "Real":
            if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v):
                raise ValueError(f"a Real value must be a finite number, not {v!r}")
        elif self.type == "Integer":
            if isinstance(v, bool) or not isinstance(v, int) or not -(2**31) <= v < 2**31:
                raise ValueError(f"an Integer value must be a 32-bit int, not {v!r}")
        elif self.type == "Boolean":
            if not isinstance(v, bool):
                raise ValueError(f"a Boolean value must be a bool, not {v!r}")
        elif not isinstance(v, str):
            raise ValueError(f"a String value must be a str, not {v!r}")

    def text(self) -> str:
        """The value as XML attribute text: repr of a float is the shortest text that reads back to it."""
        if self.type == "Real":
            return repr(float(self.value))
        if self.type == "Boolean":
            return "true" if self.value else "false"
        return str(self.value)


def real(x: float) -> Value:
    return Value("Real", float(x))


def integer(x: int) -> Value:
    return Value("Integer", x)


def boolean(x: bool) -> Value:
    return Value("Boolean", x)


def string(x: str) -> Value:
    return Value("String", x)


def typed(value: Value | float | int | bool | str) -> Value:
    """A `Value` as given, or inferred from the Python type (bool, int, float, str). Give `real(1)` for a Real 1."""
    if isinstance(value, Value):
        return value
    if isinstance(value, bool):
        return boolean(value)
    if isinstance(value, int):
        return integer(value)
    if isinstance(value, float):
        return real(value)
    if isinstance(value, str):
        return string(value)
    raise TypeError(f"cannot type {value!r}: give a Value, bool, int, float or str")


@dataclass(frozen=True)
class Component:
    """An FMU instance. `fmu` is the file (written systems refer to it by its file name); `parameters` are
    start values, set by the master before `fmi2ExitInitializationMode`, in the order given; `step_size` a multiple
    of the base step (OSP `stepSize`, SSP `osp:StepSizeHint`): libcosim and Ecos both honour it, but their
    multi-rate trajectories differ (examples/systems/README.md)."""

    name: str
    fmu: str | os.PathLike
    parameters: Mapping[str, Value | float | int | bool | str] = field(default_factory=dict)
    step_size: float | None = None

    def __post_init__(self):
        # Connections name variables `component.variable`, and variable names may hold dots: component names not.
        if not self.name or "." in self.name or ":" in self.name:
            raise ValueError(f"component name {self.name!r}: must be non-empty, without '.' or ':'")
        object.__setattr__(self, "parameters", {k: typed(v) for k, v in self.parameters.items()})

    @property
    def file_name(self) -> str:
        return Path(self.fmu).name


@dataclass(frozen=True)
class Connection:
    """`start` (an output, `component.variable`) feeds `end` (an input) at every communication point."""

    start: str
    end: str
    type: str = "Real"

    def __post_init__(self):
        if self.type not in TYPES:
            raise ValueError(f"connection {self.start} -> {self.end}: unknown type {self.type!r}")
        for endpoint in (self.start, self.end):
            if "." not in endpoint:
                raise ValueError(f"connection endpoint {endpoint!r}: expected 'component.variable'")

    @staticmethod
    def split(endpoint: str) -> tuple[str, str]:
        component, variable = endpoint.split(".", 1)
        return component, variable


@dataclass(frozen=True)
class System:
    """Components, connections and the experiment: a fixed-step master with `base_step` seconds."""

    name: str
    components: Sequence[Component]
    connections: Sequence[Connection] = ()
    base_step: float = 0.1
    start_time: float = 0.0
    stop_time: float | None = None
    # SSP parameter sets are named, and Ecos applies one only when asked for it by name at initialization.
    parameter_set: str = "initial"
    description: str = ""

    def __post_init__(self):
        object.__setattr__(self, "components", tuple(self.components))
        object.__setattr__(self, "connections", tuple(self.connections))
        names = [c.name for c in self.components]
        if len(set(names)) != len(names):
            raise ValueError(f"duplicate component names in {names}")
        files: dict[str, Path] = {}
        for c in self.components:
            # The same FMU may serve several components; two different files must not share a name.
            other = files.setdefault(c.file_name, Path(c.fmu))
            if os.path.abspath(other) != os.path.abspath(c.fmu):
                raise ValueError(f"two different FMUs named {c.file_name}: {other} and {c.fmu}")
        if not (self.base_step > 0 and math.isfinite(self.base_step)):
            raise ValueError(f"base step {self.base_step}: must be positive")
        if self.stop_time is not None and not self.stop_time > self.start_time:
            raise ValueError(f"stop time {self.stop_time} is not after the start time {self.start_time}")
        sinks = set()
        for conn in self.connections:
            for endpoint in (conn.start, conn.end):
                if Connection.split(endpoint)[0] not in names:
                    raise ValueError(f"connection {conn.start} -> {conn.end}: no component {endpoint.split('.')[0]!r}")
            if conn.end in sinks:
                raise ValueError(f"{conn.end} is fed by more than one connection")
            sinks.add(conn.end)
        for c in self.components:
            if c.step_size is not None:
                ratio = c.step_size / self.base_step
                if c.step_size <= 0 or abs(ratio - round(ratio)) > 1e-9 * ratio:
                    raise ValueError(f"{c.name}: step size {c.step_size} is not a multiple of {self.base_step}")

    def component(self, name: str) -> Component:
        for c in self.components:
            if c.name == name:
                return c
        raise KeyError(name)


# ---- OSP system structure ----


def osp_xml(system: System) -> bytes:
    """`OspSystemStructure.xml`; libcosim validates it against its schema, which fixes the element order."""
    # Unqualified names with the default namespace declared by hand: ElementTree's default_namespace option would
    # demand qualified attribute names too, which the schema does not have.
    q = str
    root = ET.Element("OspSystemStructure", xmlns=OSP_NS, version="0.1")
    ET.SubElement(root, q("StartTime")).text = repr(float(system.start_time))
    if system.stop_time is not None:
        # Schema-valid, but libcosimpy 0.0.6 neither stops there nor tells the FMUs: its caller decides.
        ET.SubElement(root, q("EndTime")).text = repr(float(system.stop_time))
    ET.SubElement(root, q("BaseStepSize")).text = repr(float(system.base_step))
    ET.SubElement(root, q("Algorithm")).text = "fixedStep"
    simulators = ET.SubElement(root, q("Simulators"))
    for c in system.components:
        sim = ET.SubElement(simulators, q("Simulator"), name=c.name, source=c.file_name)
        if c.step_size is not None:
            sim.set("stepSize", repr(float(c.step_size)))
        if c.parameters:
            values = ET.SubElement(sim, q("InitialValues"))
            for name, v in c.parameters.items():
                ET.SubElement(ET.SubElement(values, q("InitialValue"), variable=name), q(v.type), value=v.text())
    if system.connections:
        connections = ET.SubElement(root, q("Connections"))
        for conn in system.connections:
            vc = ET.SubElement(connections, q("VariableConnection"))
            for endpoint in (conn.start, conn.end):
                component, variable = Connection.split(endpoint)
                ET.SubElement(vc, q("Variable"), simulator=component, name=variable)
    return _serialize(root)


def write_osp(system: System, folder: str | os.PathLike, *, copy_fmus: bool = True) -> Path:
    """`folder/OspSystemStructure.xml`, and the FMUs copied beside it (where its `source`s point)."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    if copy_fmus:
        for c in system.components:
            if Path(c.fmu).resolve() != (folder / c.file_name).resolve():
                shutil.copyfile(c.fmu, folder / c.file_name)
    out = folder / "OspSystemStructure.xml"
    out.write_bytes(osp_xml(system))
    return out


# ---- SSP 1.0 ----


def ssd_xml(system: System) -> bytes:
    """`SystemStructure.ssd` of the `.ssp` archive, the FMUs under `resources/`."""
    for prefix, uri in SSP_PREFIXES.items():
        ET.register_namespace(prefix, uri)
    ssd, ssc, ssv, osp = (_qualifier(SSP_PREFIXES[p]) for p in ("ssd", "ssc", "ssv", "osp"))
    root = ET.Element(ssd("SystemStructureDescription"), version="1.0", name=system.name)
    root.set("generationTool", GENERATION_TOOL)
    sys_el = ET.SubElement(root, ssd("System"), name=system.name)
    if system.description:
        sys_el.set("description", system.description)
    elements = ET.SubElement(sys_el, ssd("Elements"))
    for c in system.components:
        comp = ET.SubElement(
            elements,
            ssd("Component"),
            name=c.name,
            type="application/x-fmu-sharedlibrary",
            source=f"resources/{c.file_name}",
        )
        connectors = _connectors(system, c)
        if connectors:
            conn_el = ET.SubElement(comp, ssd("Connectors"))
            for name, (kind, type_) in connectors.items():
                ET.SubElement(ET.SubElement(conn_el, ssd("Connector"), name=name, kind=kind), ssc(type_))
        if c.parameters:
            binding = ET.SubElement(ET.SubElement(comp, ssd("ParameterBindings")), ssd("ParameterBinding"))
            pset = ET.SubElement(ET.SubElement(binding, ssd("ParameterValues")), ssv("ParameterSet"), version="1.0")
            pset.set("name", system.parameter_set)
            params = ET.SubElement(pset, ssv("Parameters"))
            for name, v in c.parameters.items():
                ET.SubElement(ET.SubElement(params, ssv("Parameter"), name=name), ssv(v.type), value=v.text())
        if c.step_size is not None:
            ann = ET.SubElement(ET.SubElement(comp, ssd("Annotations")), ssc("Annotation"), type=OSP_ANNOTATION_TYPE)
            ET.SubElement(ann, osp("StepSizeHint"), value=repr(float(c.step_size)))
    if system.connections:
        connections = ET.SubElement(sys_el, ssd("Connections"))
        for conn in system.connections:
            (se, sc), (ee, ec) = Connection.split(conn.start), Connection.split(conn.end)
            ET.SubElement(
                connections, ssd("Connection"), startElement=se, startConnector=sc, endElement=ee, endConnector=ec
            )
    experiment = ET.SubElement(root, ssd("DefaultExperiment"), startTime=repr(float(system.start_time)))
    if system.stop_time is not None:
        experiment.set("stopTime", repr(float(system.stop_time)))
    ann = ET.SubElement(ET.SubElement(experiment, ssd("Annotations")), ssc("Annotation"), type=OSP_ANNOTATION_TYPE)
    ET.SubElement(ET.SubElement(ann, osp("Algorithm")), osp("FixedStepAlgorithm"), baseStepSize=repr(system.base_step))
    return _serialize(root)


def write_ssp(system: System, path: str | os.PathLike) -> Path:
    """The `.ssp` archive: `SystemStructure.ssd` and each distinct FMU once under `resources/`."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    entries = {"SystemStructure.ssd": ssd_xml(system)}
    for c in system.components:
        key = f"resources/{c.file_name}"
        if key not in entries:
            entries[key] = Path(c.fmu).read_bytes()
    with zipfile.ZipFile(path, "w") as z:
        for name, data in entries.items():
            z.writestr(_zip_info(name), data)
    return path


def _connectors(system: System, c: Component) -> dict[str, tuple[str, str]]:
    """Connectors of a component: the connected variables (kind from the direction), then the parameters."""
    out: dict[str, tuple[str, str]] = {}
    for conn in system.connections:
        for endpoint, kind in ((conn.end, "input"), (conn.start, "output")):
            comp, variable = Connection.split(endpoint)
            if comp == c.name:
                out.setdefault(variable, (kind, conn.type))
    for name, v in c.parameters.items():
        out.setdefault(name, ("parameter", v.type))
    return out


# ---- checks against the FMUs ----


def check_against_fmus(system: System) -> list[str]:
    """What in `system` the FMUs' model descriptions contradict: unknown variables, wrong types or causalities.
    Empty when all is well. The writers do not need the FMUs; this catches a misspelt name before a master does."""
    from fmpy import read_model_description

    problems = []
    variables = {}
    for c in system.components:
        md = read_model_description(str(c.fmu))
        variables[c.name] = {v.name: v for v in md.modelVariables}
        for name, value in c.parameters.items():
            v = variables[c.name].get(name)
            if v is None:
                problems.append(f"{c.name}: no variable {name!r}")
            elif v.type != value.type:
                problems.append(f"{c.name}.{name}: a {v.type}, given a {value.type}")
            elif v.causality not in ("parameter", "input"):
                problems.append(f"{c.name}.{name}: causality {v.causality}, not a parameter or input")
    for conn in system.connections:
        for endpoint, causalities in ((conn.start, ("output",)), (conn.end, ("input",))):
            comp, name = Connection.split(endpoint)
            v = variables[comp].get(name)
            if v is None:
                problems.append(f"{endpoint}: no such variable")
            elif v.type != conn.type:
                problems.append(f"{endpoint}: a {v.type}, the connection carries a {conn.type}")
            elif v.causality not in causalities:
                problems.append(f"{endpoint}: causality {v.causality}, expected {' or '.join(causalities)}")
    return problems


# ---- FMUs from C ----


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
            z.writestr(_zip_info("modelDescription.xml"), md_bytes)
            z.writestr(_zip_info(f"binaries/linux64/{ident}.so"), lib.read_bytes())
    return fmu


# ---- masters ----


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


# ---- the agents of issue 13 ----

AGENT_TOOL = "auv-fmu"
VEHICLE = "vehicle"
# The agent systems `make ssp` writes: system name -> the agent FMUs (by file stem) that fly the vehicle.
AGENT_SYSTEMS = {
    "auv_agents": ("cross_track", "vertical_track"),
    "auv_end_to_end": ("path_following",),
}
AGENT_SYSTEM_DESCRIPTIONS = {
    "auv_agents": "auv_fmu flown by the trained cross-track (rudder) and vertical-track (elevator) agent FMUs",
    "auv_end_to_end": "auv_fmu flown by the trained end-to-end agent FMU (propeller, rudder and elevator)",
}
# The vehicle's default experiment: the test path takes about 107 s at 1.5 m/s.
AGENT_STOP_TIME = 110.0


class GuidMismatch(ValueError):
    """An agent FMU trained for another vehicle than the one it is put beside."""


@dataclass(frozen=True)
class AgentInfo:
    """What an agent FMU's model description declares: its GUID, the vehicle it was trained with (GUID and the
    vehicle's switches, `VendorAnnotations/Tool[@name='auv-fmu']/Agent`), its inputs and its outputs."""

    fmu: Path
    guid: str
    vehicle_guid: str
    vehicle_parameters: dict[str, Value]
    inputs: tuple[str, ...]
    outputs: tuple[str, ...]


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


def _model_description(fmu: str | os.PathLike) -> ET.Element:
    with zipfile.ZipFile(fmu) as z:
        return ET.fromstring(z.read("modelDescription.xml"))


def fmu_guid(fmu: str | os.PathLike) -> str:
    return _model_description(fmu).get("guid", "")


def agent_info(fmu: str | os.PathLike) -> AgentInfo:
    """Reads an agent FMU's model description; a ValueError when it is no agent FMU of `make agents`."""
    root = _model_description(fmu)
    agent = root.find(f"VendorAnnotations/Tool[@name='{AGENT_TOOL}']/Agent")
    if agent is None or not agent.get("vehicleGuid"):
        raise ValueError(f"{fmu}: no VendorAnnotations/Tool[@name='{AGENT_TOOL}']/Agent with a vehicleGuid")
    parameters = {}
    for p in agent.findall("VehicleParameter"):
        name, text = p.get("name"), p.get("value")
        if text not in ("true", "false"):
            raise ValueError(f"{fmu}: vehicle parameter {name} = {text!r}, expected true or false")
        parameters[name] = boolean(text == "true")
    variables = root.findall("ModelVariables/ScalarVariable")
    return AgentInfo(
        fmu=Path(fmu),
        guid=root.get("guid", ""),
        vehicle_guid=agent.get("vehicleGuid"),
        vehicle_parameters=parameters,
        inputs=tuple(v.get("name") for v in variables if v.get("causality") == "input"),
        outputs=tuple(v.get("name") for v in variables if v.get("causality") == "output"),
    )


def agent_system(
    name: str,
    vehicle_fmu: str | os.PathLike,
    agent_fmus: Mapping[str, str | os.PathLike],
    *,
    stop_time: float | None = AGENT_STOP_TIME,
    base_step: float = 0.1,
    vehicle_parameters: Mapping[str, Value | float | int | bool | str] | None = None,
    description: str = "",
) -> System:
    """The vehicle (component `vehicle`) flown by the agent FMUs `{component name: file}`: each agent input from
    the vehicle output of the same name, each agent output to the vehicle input of the same name. The vehicle's
    parameters are the switches the agents declare, a switch off when any agent turns it off (the autopilots the
    agents drive), then `vehicle_parameters`. Refuses (GuidMismatch) an agent trained for another vehicle GUID."""
    vehicle_guid = fmu_guid(vehicle_fmu)
    switches: dict[str, Value] = {}
    connections = []
    components = []
    for component, fmu in agent_fmus.items():
        info = agent_info(fmu)
        if info.vehicle_guid != vehicle_guid:
            raise GuidMismatch(
                f"agent {component} ({fmu}) was trained for the vehicle GUID {info.vehicle_guid}, but the vehicle "
                f"FMU {vehicle_fmu} has the GUID {vehicle_guid}: rebuild the agents for this vehicle "
                "(`make agents` from policies exported for it) or use the vehicle they were trained with"
            )
        for switch, on in info.vehicle_parameters.items():
            switches[switch] = boolean(switches.get(switch, boolean(True)).value and on.value)
        connections += [Connection(f"{VEHICLE}.{v}", f"{component}.{v}") for v in info.inputs]
        connections += [Connection(f"{component}.{v}", f"{VEHICLE}.{v}") for v in info.outputs]
        components.append(Component(component, fmu))
    parameters = dict(sorted(switches.items()))
    parameters.update({k: typed(v) for k, v in (vehicle_parameters or {}).items()})
    return System(
        name=name,
        description=description,
        components=(Component(VEHICLE, vehicle_fmu, parameters), *components),
        connections=connections,
        base_step=base_step,
        stop_time=stop_time,
    )


def agent_systems(vehicle_fmu: str | os.PathLike, agents_dir: str | os.PathLike) -> dict[str, System]:
    """`auv_agents` and `auv_end_to_end` from the agent FMUs of `make agents` in `agents_dir`."""
    agents_dir = Path(agents_dir)
    out = {}
    for name, agents in AGENT_SYSTEMS.items():
        fmus = {}
        for agent in agents:
            fmu = agents_dir / f"{agent}.fmu"
            if not fmu.is_file():
                raise FileNotFoundError(f"{fmu} is missing: run `make agents`")
            fmus[agent] = fmu
        out[name] = agent_system(name, vehicle_fmu, fmus, description=AGENT_SYSTEM_DESCRIPTIONS[name])
    return out


def write_agent_systems(
    vehicle_fmu: str | os.PathLike, agents_dir: str | os.PathLike, out: str | os.PathLike
) -> list[Path]:
    """`out/NAME.ssp` and `out/NAME/OspSystemStructure.xml` (the FMUs beside it) for each of `agent_systems`,
    after checking each system against its FMUs' model descriptions."""
    out = Path(out)
    written = []
    for name, system in agent_systems(vehicle_fmu, agents_dir).items():
        problems = check_against_fmus(system)
        if problems:
            raise ValueError(f"{name}: " + "; ".join(problems))
        written.append(write_ssp(system, out / f"{name}.ssp"))
        written.append(write_osp(system, out / name))
    return written


def system_from_osp(path: str | os.PathLike) -> System:
    """A System read back from an `OspSystemStructure.xml` that `osp_xml` wrote (FMUs beside it)."""
    path = Path(path)
    if path.is_dir():
        path = path / "OspSystemStructure.xml"
    ns = {"o": OSP_NS}
    root = ET.parse(path).getroot()
    parse = {"Real": float, "Integer": int, "Boolean": lambda t: t == "true", "String": str}
    components = []
    for sim in root.findall("o:Simulators/o:Simulator", ns):
        parameters = {}
        for iv in sim.findall("o:InitialValues/o:InitialValue", ns):
            kind = iv[0].tag.split("}")[1]
            parameters[iv.get("variable")] = Value(kind, parse[kind](iv[0].get("value")))
        step = sim.get("stepSize")
        components.append(
            Component(
                sim.get("name"), path.parent / sim.get("source"), parameters, None if step is None else float(step)
            )
        )
    connections = []
    for vc in root.findall("o:Connections/o:VariableConnection", ns):
        a, b = vc.findall("o:Variable", ns)
        connections.append(Connection(f"{a.get('simulator')}.{a.get('name')}", f"{b.get('simulator')}.{b.get('name')}"))
    end = root.find("o:EndTime", ns)
    return System(
        name=path.parent.name,
        components=components,
        connections=connections,
        base_step=float(root.find("o:BaseStepSize", ns).text),
        start_time=float(root.find("o:StartTime", ns).text),
        stop_time=None if end is None else float(end.text),
    )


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
                    fmu.setString(vr, [value.value.encode()])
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


# ---- the example of issue 8 ----

EXAMPLE_FILES = ("OspSystemStructure.xml", "SystemStructure.ssd")


def heading_example(
    vehicle_fmu: str | os.PathLike = "auv_fmu.fmu",
    controller_fmu: str | os.PathLike = "heading_controller.fmu",
    *,
    psi_d: float = 0.5,
    kp: float = 1.0,
    kd: float = 2.0,
    stop_time: float = 60.0,
    base_step: float = 0.1,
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


def main_agents(argv: list[str]) -> None:
    parser = argparse.ArgumentParser(
        prog="python -m auv_fmu_gym.systems agents", description=write_agent_systems.__doc__
    )
    parser.add_argument("--vehicle", required=True, help="the vehicle FMU (target/fmu/auv_fmu.fmu)")
    parser.add_argument("--agents", required=True, help="the folder of the agent FMUs (target/agents)")
    parser.add_argument("--out", required=True, help="where to write (target/ssp)")
    args = parser.parse_args(argv)
    try:
        written = write_agent_systems(args.vehicle, args.agents, args.out)
    except (ValueError, FileNotFoundError) as e:
        raise SystemExit(f"auv_fmu_gym.systems agents: {e}") from None
    for path in written:
        print(path)


def main_fly_fmpy(argv: list[str]) -> None:
    parser = argparse.ArgumentParser(prog="python -m auv_fmu_gym.systems fly-fmpy", description=fly_fmpy.__doc__)
    parser.add_argument("system", help="an OSP folder or OspSystemStructure.xml of `make ssp` (target/ssp/auv_agents)")
    parser.add_argument("--steps", type=int, help="at most this many steps (default: to the stop time)")
    parser.add_argument("--transfer", choices=("ordered", "jacobi"), default="ordered")
    parser.add_argument("--csv", help="the trajectory (time, x, y, z, e, h) as CSV")
    args = parser.parse_args(argv)
    system = system_from_osp(args.system)
    rows = fly_fmpy(system, args.steps, transfer=args.transfer)
    e = [r[3] for r in rows]
    h = [r[4] for r in rows]
    rms = lambda v: math.sqrt(sum(x * x for x in v) / len(v))  # noqa: E731
    print(f"{system.name}: {len(rows)} steps, RMS e {rms(e):.3f} m, RMS h {rms(h):.3f} m ({args.transfer})")
    if args.csv:
        lines = ["time," + ",".join(FLOWN)]
        lines += [",".join(map(repr, [(k + 1) * system.base_step, *r])) for k, r in enumerate(rows)]
        Path(args.csv).write_text("\n".join(lines) + "\n")


def main(argv: Iterable[str] | None = None) -> None:
    argv = sys.argv[1:] if argv is None else list(argv)
    if argv[:1] == ["agents"]:
        return main_agents(argv[1:])
    if argv[:1] == ["fly-fmpy"]:
        return main_fly_fmpy(argv[1:])
    parser = argparse.ArgumentParser(
        prog="python -m auv_fmu_gym.systems",
        description=write_example.__doc__,
        epilog="Also: `agents --vehicle FMU --agents DIR --out DIR` (the agent systems of `make ssp`) and "
        "`fly-fmpy SYSTEM` (fly one in FMPy).",
    )
    parser.add_argument("folder", help="where to write (examples/systems for the committed files)")
    parser.add_argument("--fmu", help="the vehicle FMU (target/fmu/auv_fmu.fmu): also write a runnable system")
    args = parser.parse_args(argv)
    for path in write_example(args.folder, args.fmu):
        print(path)


# ---- XML and zip helpers ----


def _qualifier(ns: str):
    return lambda tag: f"{{{ns}}}{tag}"


def _serialize(root: ET.Element) -> bytes:
    ET.indent(root, space="  ")
    return ET.tostring(root, encoding="UTF-8", xml_declaration=True) + b"\n"


def _zip_info(name: str) -> zipfile.ZipInfo:
    info = zipfile.ZipInfo(name, date_time=ZIP_DATE)
    info.compress_type = zipfile.ZIP_DEFLATED
    info.create_system = 3
    info.external_attr = ZIP_MODE
    return info


if __name__ == "__main__":
    main()

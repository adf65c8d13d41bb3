"""The example co-simulation systems (examples/systems): the vehicle steered by a heading controller FMU built from C
(tests/systems/heading_controller), written by auv_fmu_gym.cosim for libcosim (OspSystemStructure.xml) and SSP.

The system runs in libcosim from the OSP file and from the .ssp, in Ecos from the .ssp, and in a plain FMPy loop
that does what both masters do (measured here, and read in their sources): every FMU steps from the same
communication point with the inputs set before the step (Jacobi), and the outputs are transferred after all steps
have ended. A value therefore reaches the other FMU one step later. The four trajectories agree to 1e-9.
"""

import math
import shutil
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave
from fmpy.validation import validate_fmu

from auv_fmu_gym.cosim import examples, masters, structure
from auv_fmu_gym.cosim.structure import Component, Connection, System, boolean, integer, real, string
from auv_fmu_gym.fmu import callbacks

REPO = Path(__file__).resolve().parents[2]
EXAMPLES = REPO / "examples" / "systems"
STEP = 0.1
N_STEPS = 600  # 60 s
RECORDED = (("vehicle", "psi"), ("vehicle", "x"), ("vehicle", "y"), ("controller", "delta_r"))


@pytest.fixture(scope="module")
def built(fmu_path, tmp_path_factory):
    """The FMUs in a folder of this session (the vehicle FMU may be rebuilt under us), the system written in both
    formats beside them."""
    folder = tmp_path_factory.mktemp("systems")
    vehicle = Path(shutil.copyfile(fmu_path, folder / "auv_fmu.fmu"))
    controller = examples.build_c_fmu(examples.HEADING_CONTROLLER_SRC, folder)
    system = examples.heading_example(vehicle, controller)
    osp = structure.write_osp(system, folder)
    ssp = structure.write_ssp(system, folder / "system.ssp")
    tmp = tmp_path_factory.mktemp("tmpdir")
    return {"system": system, "osp": osp, "ssp": ssp, "vehicle": vehicle, "controller": controller, "tmp": tmp}


# ---- the controller FMU ----


def test_controller_fmu_passes_fmpy_validation(built):
    assert validate_fmu(str(built["controller"])) == []


def test_controller_fmu_runs_its_default_experiment_in_fmpy(built):
    from fmpy import simulate_fmu

    result = simulate_fmu(str(built["controller"]), output=["delta_r"])
    assert result["time"][-1] == pytest.approx(60.0)
    # Inputs at their start values (psi = r = 0), psi_d = 0.5: a turn to starboard.
    assert result["delta_r"][-1] == pytest.approx(-0.5)


def test_controller_fmu_archive_layout(built):
    with zipfile.ZipFile(built["controller"]) as z:
        assert sorted(z.namelist()) == ["binaries/linux64/heading_controller.so", "modelDescription.xml"]


class Controller:
    """The controller alone in FMPy, with its log."""

    def __init__(self, fmu):
        self.md = read_model_description(str(fmu))
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.log = []
        self.fmu = FMU2Slave(
            guid=self.md.guid,
            unzipDirectory=extract(str(fmu)),
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName="c",
        )
        # The FMU passes its text as the format, '%' doubled: a plain callback reads it without a C shim.
        self.callbacks = callbacks(lambda env, name, status, cat, msg: self.log.append(msg.decode().replace("%%", "%")))
        self.fmu.instantiate(callbacks=self.callbacks)
        self.t = 0.0

    def start(self, **params):
        for name, value in params.items():
            self.fmu.setReal([self.vr[name]], [value])
        self.t = 0.0
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()

    def command(self, psi, r=0.0):
        """delta_r after one step with the inputs psi, r."""
        self.fmu.setReal([self.vr["psi"], self.vr["r"]], [psi, r])
        self.fmu.doStep(self.t, STEP)
        self.t += STEP
        return self.fmu.getReal([self.vr["delta_r"]])[0]


def test_controller_law_sign_clamp_and_sampling(built):
    c = Controller(built["controller"])
    c.start(psi_d=0.5, kp=1.0, kd=2.0)
    # Heading below the setpoint: turn to starboard (increase psi), i.e. a negative rudder.
    assert c.command(0.3) == pytest.approx(-0.2)
    # Yaw rate towards the setpoint is damped by a positive rudder.
    assert c.command(0.3, r=0.05) == pytest.approx(-0.2 + 0.1)
    # Far off: clamped to the rudder's range; the error wraps the short way round (ssa).
    assert c.command(-1.0) == pytest.approx(-math.pi / 6)
    assert c.command(0.5 + 0.1 - 2 * math.pi) == pytest.approx(0.1)
    assert c.command(2.0) == pytest.approx(math.pi / 6)
    # Sampled: a new input changes delta_r only with the next step.
    c.fmu.setReal([c.vr["psi"]], [0.4])
    assert c.fmu.getReal([c.vr["delta_r"]])[0] == pytest.approx(math.pi / 6)
    c.fmu.terminate()
    c.fmu.freeInstance()


def test_controller_refuses_wrong_calls_and_recovers_on_reset(built):
    c = Controller(built["controller"])
    c.start()
    for call in (
        lambda: c.fmu.setReal([c.vr["delta_r"]], [0.1]),  # an output
        lambda: c.fmu.setReal([99], [0.1]),  # no such value reference
        lambda: c.fmu.getReal([99]),
        lambda: c.fmu.setReal([c.vr["psi"]], [float("nan")]),
        lambda: c.fmu.setInteger([1], [1]),  # no Integer variables
        lambda: c.fmu.getFMUstate(),  # canGetAndSetFMUstate="false"
    ):
        with pytest.raises(FMICallException):
            call()
        c.fmu.reset()
        c.start()
    assert any("value reference 99" in m for m in c.log)
    assert any("canGetAndSetFMUstate" in m for m in c.log)
    with pytest.raises(FMICallException):
        c.fmu.doStep(1.0, STEP)  # not the last communication point
    assert "illegal" not in c.log[-1] and "last communication point" in c.log[-1]
    c.fmu.freeInstance()


# ---- the writer ----


def test_committed_examples_are_current():
    """examples/systems holds what `python -m auv_fmu_gym.cosim examples/systems` writes now."""
    for name, data in examples.example_files().items():
        committed = (EXAMPLES / name).read_bytes()
        assert committed == data, f"{EXAMPLES / name} is stale: run `python -m auv_fmu_gym.cosim examples/systems`"


def ssd_schema_errors(ssd: bytes) -> list[str]:
    """Problems against the SSP 1.0 schema that FMPy ships."""
    import fmpy
    from lxml import etree

    schema = etree.XMLSchema(etree.parse(str(Path(fmpy.__file__).parent / "ssp/schema/SystemStructureDescription.xsd")))
    schema.validate(etree.fromstring(ssd))
    return [str(e) for e in schema.error_log]


def test_example_ssd_is_valid_ssp_1_0():
    assert ssd_schema_errors(examples.example_files()["SystemStructure.ssd"]) == []


def test_example_matches_the_fmus(built):
    assert structure.check_against_fmus(built["system"]) == []


def test_check_against_fmus_finds_misspelt_names_and_wrong_types(built):
    bad = System(
        name="bad",
        components=(
            Component("vehicle", built["vehicle"], {"autopilot.ruder": False, "u_d": integer(1)}),
            Component("controller", built["controller"]),
        ),
        connections=(Connection("controller.delta_r", "vehicle.delta_s_typo"), Connection("vehicle.psi", "vehicle.x")),
    )
    problems = structure.check_against_fmus(bad)
    assert any("autopilot.ruder" in p for p in problems)
    assert any("u_d" in p and "Integer" in p for p in problems)
    assert any("delta_s_typo" in p for p in problems)
    assert any("vehicle.x" in p and "causality" in p for p in problems)


def test_ssp_archive_is_deterministic(built, tmp_path):
    a = structure.write_ssp(built["system"], tmp_path / "a.ssp").read_bytes()
    b = structure.write_ssp(built["system"], tmp_path / "b.ssp").read_bytes()
    assert a == b
    with zipfile.ZipFile(tmp_path / "a.ssp") as z:
        assert z.namelist() == ["SystemStructure.ssd", "resources/auv_fmu.fmu", "resources/heading_controller.fmu"]
        assert {i.date_time for i in z.infolist()} == {structure.ZIP_DATE}


def test_writer_is_general():
    """Any number of components, one FMU serving two of them, every parameter type: what issue 13 needs."""
    system = System(
        name="three",
        components=(
            Component("vehicle", "auv_fmu.fmu", {"waypoints": "0,0,0; 10,0,0", "path_seed": 3, "u_d": 1.2}),
            Component("agent_a", "agent.fmu", {"on": True, "gain": real(2), "mode": integer(1)}, step_size=0.2),
            Component("agent_b", "agent.fmu", {"name": string("b"), "on": boolean(False)}),
        ),
        connections=(
            Connection("vehicle.psi", "agent_a.psi"),
            Connection("agent_a.cmd", "vehicle.delta_r"),
            Connection("agent_b.done", "agent_a.stop", type="Boolean"),
        ),
        base_step=0.1,
        stop_time=20.0,
    )
    osp = ET.fromstring(structure.osp_xml(system))
    ns = {"o": structure.OSP_NS}
    sims = osp.findall("o:Simulators/o:Simulator", ns)
    assert [s.get("source") for s in sims] == ["auv_fmu.fmu", "agent.fmu", "agent.fmu"]
    assert sims[1].get("stepSize") == "0.2"
    values = {
        (s.get("name"), iv.get("variable")): (iv[0].tag.split("}")[1], iv[0].get("value"))
        for s in sims
        for iv in s.findall("o:InitialValues/o:InitialValue", ns)
    }
    assert values[("vehicle", "path_seed")] == ("Integer", "3")
    assert values[("vehicle", "u_d")] == ("Real", "1.2")
    assert values[("agent_a", "gain")] == ("Real", "2.0")
    assert values[("agent_b", "on")] == ("Boolean", "false")
    assert values[("vehicle", "waypoints")] == ("String", "0,0,0; 10,0,0")

    ssd_bytes = structure.ssd_xml(system)
    assert ssd_schema_errors(ssd_bytes) == []
    # libcosim and Ecos read the prefixes literally.
    for prefix in ("ssd:System", "ssc:Annotation", "ssv:ParameterSet", "osp:FixedStepAlgorithm", "osp:StepSizeHint"):
        assert f"<{prefix}".encode() in ssd_bytes
    ssd = ET.fromstring(ssd_bytes)
    ns = {k: v for k, v in structure.SSP_PREFIXES.items()}
    comps = ssd.findall("ssd:System/ssd:Elements/ssd:Component", ns)
    assert [c.get("source") for c in comps] == ["resources/auv_fmu.fmu", "resources/agent.fmu", "resources/agent.fmu"]
    kinds = {c.get("name"): {k.get("name"): k.get("kind") for k in c.findall("ssd:Connectors/*", ns)} for c in comps}
    assert kinds["agent_a"] == {"psi": "input", "cmd": "output", "stop": "input", "on": "parameter",
                                "gain": "parameter", "mode": "parameter"}  # fmt: skip
    sets = ssd.findall(".//ssv:ParameterSet", ns)
    assert {s.get("name") for s in sets} == {"initial"} and len(sets) == 3
    assert ssd.find("ssd:DefaultExperiment", ns).get("stopTime") == "20.0"

    with pytest.raises(ValueError, match="more than one"):
        System("x", system.components, (*system.connections, Connection("agent_b.cmd", "vehicle.delta_r")))
    with pytest.raises(ValueError, match="no component"):
        System("x", system.components, (Connection("nobody.y", "vehicle.delta_r"),))
    with pytest.raises(ValueError, match="finite"):
        real(float("nan"))
    with pytest.raises(ValueError, match="multiple"):
        System("x", (Component("a", "a.fmu", step_size=0.15),), base_step=0.1)


# ---- the masters ----


def run_libcosim(execution, n=N_STEPS):
    from libcosimpy.CosimObserver import CosimObserver

    observer = CosimObserver.create_last_value()
    assert execution.add_observer(observer)
    index = {name: execution.slave_index_from_instance_name(name) for name in ("vehicle", "controller")}
    refs = {name: {v.name.decode(): v.reference for v in execution.slave_variables(i)} for name, i in index.items()}
    rows = []
    for _ in range(n):
        assert execution.step()
        rows.append([observer.last_real_values(index[c], [refs[c][v]])[0] for c, v in RECORDED])
    return np.array(rows)


def libcosim_quiet():
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level

    # Its default output level is trace: every FMI call.
    log_output_level(CosimLogLevel.WARNING)


def run_ecos(ssp, tmp, parameter_set="initial", n=N_STEPS):
    """Ecos leaves the extracted archive (ecos_ssp_*) in the temporary folder: point TMPDIR at a pytest one."""
    sim = masters.ecos_simulation(ssp, STEP, tmp)
    assert sim.init(parameter_set=parameter_set)
    rows = []
    for _ in range(n):
        sim.step()
        rows.append([sim.get_real(f"{c}::{v}") for c, v in RECORDED])
    rudder_autopilot = sim.get_bool("vehicle::autopilot.rudder")
    sim.terminate()
    sim.free()
    return np.array(rows), rudder_autopilot


def run_fmpy(system: System, n=N_STEPS):
    """What libcosim and Ecos do, in FMPy: parameters before initialization, the initial values propagated by one
    pass of transfers per FMU, then per step: every FMU steps from t, and only then are outputs moved to inputs."""
    fmus, refs = {}, {}
    for c in system.components:
        md = read_model_description(str(c.fmu))
        refs[c.name] = {v.name: v.valueReference for v in md.modelVariables}
        fmu = FMU2Slave(
            guid=md.guid,
            unzipDirectory=extract(str(c.fmu)),
            modelIdentifier=md.coSimulation.modelIdentifier,
            instanceName=c.name,
        )
        fmu.instantiate()
        for name, value in c.parameters.items():
            setter = {"Real": fmu.setReal, "Integer": fmu.setInteger, "Boolean": fmu.setBoolean}[value.type]
            setter([refs[c.name][name]], [value.value])
        fmu.setupExperiment(startTime=system.start_time)
        fmu.enterInitializationMode()
        fmus[c.name] = fmu

    def transfer():
        values = []
        for conn in system.connections:
            (sc, sv), (ec, ev) = Connection.split(conn.start), Connection.split(conn.end)
            values.append((ec, refs[ec][ev], fmus[sc].getReal([refs[sc][sv]])[0]))
        for comp, ref, value in values:
            fmus[comp].setReal([ref], [value])

    for _ in system.components:
        transfer()
    for fmu in fmus.values():
        fmu.exitInitializationMode()
    transfer()
    rows = []
    for k in range(n):
        t = system.start_time + k * system.base_step
        for fmu in fmus.values():
            fmu.doStep(currentCommunicationPoint=t, communicationStepSize=system.base_step)
        rows.append([fmus[c].getReal([refs[c][v]])[0] for c, v in RECORDED])
        transfer()
    for fmu in fmus.values():
        fmu.terminate()
        fmu.freeInstance()
    return np.array(rows)


@pytest.fixture(scope="module")
def trajectories(built):
    from libcosimpy.CosimExecution import CosimExecution

    libcosim_quiet()
    osp = run_libcosim(CosimExecution.from_osp_config_file(str(built["osp"])))
    ssp = run_libcosim(CosimExecution.from_ssp_file(str(built["ssp"])))
    ecos, rudder_autopilot = run_ecos(built["ssp"], built["tmp"])
    assert rudder_autopilot is False
    return {"libcosim OSP": osp, "libcosim SSP": ssp, "Ecos SSP": ecos, "FMPy": run_fmpy(built["system"])}


def test_masters_give_the_same_trajectory(trajectories):
    reference = trajectories["FMPy"]
    assert reference.shape == (N_STEPS, len(RECORDED))
    for name, rows in trajectories.items():
        np.testing.assert_allclose(rows, reference, rtol=0, atol=1e-9, err_msg=name)


def test_heading_converges_to_the_setpoint(trajectories, built):
    psi_d = built["system"].component("controller").parameters["psi_d"].value
    rows = trajectories["libcosim OSP"]
    psi, delta_r = rows[:, 0], rows[:, 3]
    error = np.angle(np.exp(1j * (psi - psi_d)))
    settled = int(40.0 / STEP)
    assert np.abs(error[settled:]).max() < 0.01
    assert abs(error[0]) > 0.1  # it did have to turn
    assert np.abs(delta_r).max() <= math.pi / 6 + 1e-12
    # The vehicle moved on along the heading, not along the default path's first leg.
    x, y = rows[-1, 1], rows[-1, 2]
    assert math.hypot(x, y) > 50


def test_ecos_applies_parameters_only_from_a_named_set(built):
    """Ecos applies no parameter set unless init() names it: the vehicle then keeps its rudder autopilot."""
    _, rudder_autopilot = run_ecos(built["ssp"], built["tmp"], parameter_set=None, n=1)
    assert rudder_autopilot is True


def test_libcosim_sets_the_choices_integrator_and_current_model(built, tmp_path):
    """The choices are Integers, so libcosim sets them from an OSP file (it ignores Enumerations): Euler and the
    Gauss-Markov current each change the trajectory, and libcosim's run equals FMPy's with the same values."""
    from libcosimpy.CosimExecution import CosimExecution

    libcosim_quiet()
    n = 300
    runs = {}
    for label, choices in {
        "default": {},
        "euler": {"integrator": integer(2), "internal_step": real(0.1)},
        "gauss_markov": {"current.model": integer(2), "current.seed": integer(7)},
    }.items():
        folder = tmp_path / label
        folder.mkdir()
        vehicle = Path(shutil.copyfile(built["vehicle"], folder / "auv_fmu.fmu"))
        controller = Path(shutil.copyfile(built["controller"], folder / "heading_controller.fmu"))
        base = examples.heading_example(vehicle, controller)
        parameters = {**base.component("vehicle").parameters, **choices}
        system = System(
            base.name,
            (Component("vehicle", vehicle, parameters), base.component("controller")),
            base.connections,
            base_step=base.base_step,
            stop_time=base.stop_time,
        )
        assert structure.check_against_fmus(system) == []
        osp = structure.write_osp(system, folder, copy_fmus=False)
        runs[label] = run_libcosim(CosimExecution.from_osp_config_file(str(osp)), n=n)
        np.testing.assert_allclose(runs[label], run_fmpy(system, n=n), rtol=0, atol=1e-9, err_msg=label)
    for label in ("euler", "gauss_markov"):
        moved = np.abs(runs[label][:, 1:3] - runs["default"][:, 1:3]).max()
        assert moved > (1e-3 if label == "euler" else 0.5), f"{label}: positions moved by {moved} m only"

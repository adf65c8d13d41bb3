"""The agent FMUs of `make agents` (target/agents/*.fmu, crates/agent-fmu): valid FMI 2.0 co-simulation FMUs whose
commands are the exported policy's, computed when read, that close the loop with the vehicle FMU exactly as the
policy does in our own loops, and that refuse a missing, corrupt or foreign policy at fmi2Instantiate."""

import json
import os
import shutil
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.validation import validate_fmu
from test_fmutool import fmutool_check, problems

from auv_fmu_gym.export.policy import NumpyPolicy
from auv_fmu_gym.fmu import callbacks

ROOT = Path(__file__).resolve().parents[2]
AGENTS = ("cross_track", "vertical_track", "path_following", "colav", "law_cross_track", "law_vertical_track")
STATE = ("x", "y", "z", "psi", "theta", "e", "h")


@pytest.fixture(scope="module")
def agents(tmp_path_factory) -> dict[str, Path]:
    """The agent FMUs, copied into a folder of this session (`make agents` writes them)."""
    source = Path(os.environ.get("AUV_AGENTS", ROOT / "target" / "agents"))
    folder = tmp_path_factory.mktemp("agents")
    found = {}
    for name in AGENTS:
        fmu = source / f"{name}.fmu"
        if not fmu.is_file():
            pytest.fail(f"{fmu} is missing: run `make agents`")
        found[name] = Path(shutil.copyfile(fmu, folder / fmu.name))
    return found


class Loaded:
    """One FMU instance through FMPy, with its messages collected."""

    def __init__(self, fmu: Path, name: str, log: list[str] | None = None):
        self.md = read_model_description(str(fmu))
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.unzip = extract(str(fmu))
        self.log: list[str] = [] if log is None else log
        self.slave = FMU2Slave(
            guid=self.md.guid,
            unzipDirectory=self.unzip,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=name,
        )
        # kept alive while the instance lives
        self._callbacks = callbacks(lambda env, inst, status, cat, msg: self.log.append(msg.decode()))
        try:
            self.slave.instantiate(callbacks=self._callbacks)
        except BaseException:
            shutil.rmtree(self.unzip, ignore_errors=True)
            raise

    def initialize(self, booleans: dict[str, bool] = ()):
        self.slave.setupExperiment(startTime=0.0)
        self.slave.enterInitializationMode()
        if booleans:
            self.slave.setBoolean([self.vr[k] for k in booleans], list(booleans.values()))
        self.slave.exitInitializationMode()

    def get(self, names):
        return self.slave.getReal([self.vr[n] for n in names])

    def set(self, names, values):
        self.slave.setReal([self.vr[n] for n in names], list(values))

    def close(self):
        self.slave.terminate()
        self.slave.freeInstance()
        shutil.rmtree(self.unzip, ignore_errors=True)


def annotation(fmu: Path) -> tuple[str, dict[str, bool]]:
    """The vehicle GUID and the vehicle switches an agent FMU declares (its VendorAnnotations)."""
    import xml.etree.ElementTree as ET

    with zipfile.ZipFile(fmu) as z:
        root = ET.fromstring(z.read("modelDescription.xml"))
    agent = root.find("VendorAnnotations/Tool[@name='auv-fmu']/Agent")
    switches = {p.get("name"): p.get("value") == "true" for p in agent.findall("VehicleParameter")}
    return agent.get("vehicleGuid"), switches


@pytest.mark.parametrize("name", AGENTS)
def test_agent_fmus_pass_both_validators(agents, name):
    assert validate_fmu(str(agents[name])) == []
    run = fmutool_check(agents[name])
    output = run.stdout + run.stderr
    assert run.returncode == 0 and problems(output) == [], output
    assert "No semantic error against the FMI-2 standard." in output, output


@pytest.mark.parametrize("name", AGENTS)
def test_an_agent_fmu_declares_the_policy_it_carries(agents, name, fmu_path):
    fmu = agents[name]
    md = read_model_description(str(fmu))
    with zipfile.ZipFile(fmu) as z:
        document = json.loads(z.read("resources/policy.json"))
    assert [v.name for v in md.modelVariables if v.causality == "input"] == document["observation"]["variables"]
    assert [u.variable.name for u in md.outputs] == document["action"]["variables"]
    n_inputs = len(document["observation"]["variables"])
    for u in md.outputs:  # direct feedthrough, declared
        assert [d.name for d in u.dependencies] == document["observation"]["variables"]
    assert len(md.modelVariables) == n_inputs + len(document["action"]["variables"])
    guid, switches = annotation(fmu)
    assert guid == document["fmu"]["guid"] == read_model_description(fmu_path).guid
    assert switches == document["autopilots"]
    # Each agent has its own GUID (libcosim tells FMUs apart by it).
    assert len({read_model_description(str(f)).guid for f in agents.values()}) == len(agents)


@pytest.mark.parametrize("name", AGENTS)
def test_commands_are_the_policys_computed_when_read_and_saved_states_work(agents, name):
    fmu = Loaded(agents[name], "agent")
    policy = NumpyPolicy.load(Path(fmu.unzip) / "resources" / "policy.json")
    rng = np.random.default_rng(3)
    outputs = policy.action_variables
    try:
        fmu.slave.setupExperiment(startTime=0.0)
        fmu.slave.enterInitializationMode()
        for stage in ("initialization", "stepping"):
            for _ in range(50):
                obs = rng.uniform(-1, 1, len(policy.observation_variables))
                fmu.set(policy.observation_variables, obs)
                # No step between the set and the get: the command follows the inputs at once.
                np.testing.assert_allclose(fmu.get(outputs), policy.inputs(obs), rtol=0, atol=1e-12)
            if stage == "initialization":
                fmu.slave.exitInitializationMode()
        saved_obs = rng.uniform(-1, 1, len(policy.observation_variables))
        fmu.set(policy.observation_variables, saved_obs)
        state = fmu.slave.getFMUstate()
        fmu.slave.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.1)
        fmu.set(policy.observation_variables, -saved_obs)
        fmu.slave.setFMUstate(state)
        fmu.slave.freeFMUstate(state)
        np.testing.assert_allclose(fmu.get(outputs), policy.inputs(saved_obs), rtol=0, atol=1e-12)
        assert fmu.slave.getRealStatus(2) == 0.0  # fmi2LastSuccessfulTime: back before the step
    finally:
        fmu.close()


def fly(vehicle_fmu: str, agents: list, steps: int) -> np.ndarray:
    """The vehicle with its driven autopilots off and `agents` on the fins, in the order a master that orders
    its FMUs uses: at each communication point the agents read the vehicle's observations and their commands go to
    the vehicle before it steps. An agent is an FMU (`Loaded`) or a NumpyPolicy (the reference loop)."""
    vehicle = Loaded(Path(vehicle_fmu), "vehicle")
    rows = []
    try:
        switches = {}
        for a in agents:
            names = a.action_variables if isinstance(a, NumpyPolicy) else [u.variable.name for u in a.md.outputs]
            for n in names:
                switches[
                    {"n": "autopilot.surge", "delta_r": "autopilot.rudder", "delta_s": "autopilot.elevator"}[n]
                ] = False
        vehicle.initialize(switches)
        for k in range(steps):
            for a in agents:
                if isinstance(a, NumpyPolicy):
                    obs = np.array(vehicle.get(a.observation_variables))
                    vehicle.set(a.action_variables, a.inputs(obs))
                else:
                    inputs = [v.name for v in a.md.modelVariables if v.causality == "input"]
                    outputs = [u.variable.name for u in a.md.outputs]
                    a.set(inputs, vehicle.get(inputs))
                    vehicle.set(outputs, a.get(outputs))
            vehicle.slave.doStep(currentCommunicationPoint=k * 0.1, communicationStepSize=0.1)
            for a in agents:
                if not isinstance(a, NumpyPolicy):
                    a.slave.doStep(currentCommunicationPoint=k * 0.1, communicationStepSize=0.1)
            rows.append(vehicle.get(STATE))
    finally:
        vehicle.close()
    return np.array(rows)


@pytest.mark.parametrize(
    "pair",
    [("cross_track", "vertical_track"), ("path_following",), ("law_cross_track", "law_vertical_track")],
    ids=["pair", "e2e", "laws"],
)
def test_the_agent_fmus_close_the_loop_as_the_policies_do(agents, fmu_path, pair):
    steps = 1100  # the test path, to its end
    loaded = [Loaded(agents[n], n) for n in pair]
    try:
        for a in loaded:
            a.initialize()
        with_fmus = fly(fmu_path, loaded, steps)
    finally:
        for a in loaded:
            a.close()
    reference = fly(fmu_path, [NumpyPolicy.load(ROOT / "policies" / f"{n}.json") for n in pair], steps)
    np.testing.assert_allclose(with_fmus, reference, rtol=0, atol=1e-9)
    assert np.abs(with_fmus[:, 5]).max() < 10  # it tracked the path (|e| stays small)


@pytest.mark.parametrize(
    "damage, reason",
    [
        (None, "cannot read the policy"),
        (b"{not json", "not an auv-fmu-policy file"),
        (json.dumps({"format": "auv-fmu-gains", "version": 1}).encode(), 'format "auv-fmu-gains"'),
    ],
    ids=["missing", "corrupt", "other-format"],
)
def test_a_bad_policy_resource_fails_instantiation_with_the_reason(agents, tmp_path, damage, reason):
    broken = tmp_path / "broken.fmu"
    with zipfile.ZipFile(agents["cross_track"]) as src, zipfile.ZipFile(broken, "w") as dst:
        for item in src.infolist():
            if item.filename == "resources/policy.json":
                if damage is not None:
                    dst.writestr(item, damage)
            else:
                dst.writestr(item, src.read(item))
    log: list[str] = []
    with pytest.raises(Exception, match="Failed to instantiate"):  # FMPy's message for a NULL component
        Loaded(broken, "broken", log)
    assert any(m.startswith("fmi2Instantiate:") and reason in m for m in log), log

"""The closed loops as co-simulation systems (issue 13, `make ssp`): the vehicle FMU flown by the agent FMUs of
`make agents`, written by auv_fmu_gym.cosim as SSP archives and OSP folders, flown on the test path (the
vehicle's defaults) in libcosim from the OSP file and from the SSP, in Ecos from the SSP and in FMPy, and compared
with the Rust runtime's closed loop (`auv-policy-run fly --csv`).

What the masters do with a direct-feedthrough agent (measured here): libcosim and Ecos step every FMU from t_k with
the inputs set before the step, then move the outputs to the inputs. The agent's command, computed when read after
its step, is therefore the one from the observation at t_k, and it reaches the vehicle for its step from t_(k+1):
one communication step late (the first step uses the command from the initial observation, propagated in
initialization mode). That is the runtime's `--transfer delayed`, which both masters match to 1e-9; the FMPy loop
that moves values in the runtime's order matches its default `ordered` loop.
"""

import csv
import json
import os
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

import numpy as np
import pytest
from test_systems import libcosim_quiet, ssd_schema_errors

from auv_fmu_gym.cosim import agents as cosim_agents
from auv_fmu_gym.cosim import masters, structure
from auv_fmu_gym.export.policy import NumpyPolicy

ROOT = Path(__file__).resolve().parents[2]
RUNTIME = ROOT / "target" / "release" / "auv-policy-run"
AGENTS = ("cross_track", "vertical_track", "path_following", "residual_rudder", "residual_elevator", "colav")
GAINS = ROOT / "policies" / "pid_robust.json"
FLOWN = ("x", "y", "z", "e", "h")
STEP = 0.1
# system -> (the runtime's controller label, the agents); the residual system flies on the robust-tuned PID's gains
CASES = {
    "auv_agents": ("pair", ("cross_track", "vertical_track")),
    "auv_end_to_end": ("e2e", ("path_following",)),
    "auv_residual": ("residual", ("residual_rudder", "residual_elevator")),
}


@pytest.fixture(scope="module")
def built(fmu_path, tmp_path_factory):
    """The vehicle and agent FMUs copied into a folder of this session (they may be rebuilt under us), and the
    agent systems written from them as `make ssp` does."""
    folder = tmp_path_factory.mktemp("agent_systems")
    vehicle = Path(shutil.copyfile(fmu_path, folder / "auv_fmu.fmu"))
    source = Path(os.environ.get("AUV_AGENTS", ROOT / "target" / "agents"))
    agents = folder / "agents"
    agents.mkdir()
    for name in AGENTS:
        if not (source / f"{name}.fmu").is_file():
            pytest.fail(f"{source / name}.fmu is missing: run `make agents`")
        shutil.copyfile(source / f"{name}.fmu", agents / f"{name}.fmu")
    # The runtime flies the policies the agent FMUs carry (the same bytes as policies/ when both are current).
    policies = folder / "policies"
    policies.mkdir()
    for name in AGENTS:
        with zipfile.ZipFile(agents / f"{name}.fmu") as z:
            (policies / f"{name}.json").write_bytes(z.read("resources/policy.json"))
    out = folder / "ssp"
    written = cosim_agents.write_agent_systems(vehicle, agents, out)
    tmp = tmp_path_factory.mktemp("tmpdir")
    return {"vehicle": vehicle, "agents": agents, "policies": policies, "out": out, "written": written, "tmp": tmp}


# ---- the written systems ----


def test_make_ssp_writes_both_systems_in_both_formats(built):
    out = built["out"]
    assert sorted(p.relative_to(out).as_posix() for p in built["written"]) == [
        "auv_agents.ssp",
        "auv_agents/OspSystemStructure.xml",
        "auv_colav.ssp",
        "auv_colav/OspSystemStructure.xml",
        "auv_end_to_end.ssp",
        "auv_end_to_end/OspSystemStructure.xml",
        "auv_residual.ssp",
        "auv_residual/OspSystemStructure.xml",
    ]
    for name, (_, agents) in {**CASES, "auv_colav": ("learned", ("colav",))}.items():
        with zipfile.ZipFile(out / f"{name}.ssp") as z:
            assert z.namelist() == ["SystemStructure.ssd", "resources/auv_fmu.fmu"] + [
                f"resources/{a}.fmu" for a in agents
            ]
            ssd = z.read("SystemStructure.ssd")
            assert z.read("resources/auv_fmu.fmu") == built["vehicle"].read_bytes()
        assert ssd_schema_errors(ssd) == []
        assert sorted(p.name for p in (out / name).iterdir()) == sorted(
            ["OspSystemStructure.xml", "auv_fmu.fmu", *(f"{a}.fmu" for a in agents)]
        )
        # The OSP file reads back as the system written, which its FMUs agree with.
        system = structure.system_from_osp(out / name)
        expected = cosim_agents.agent_systems(built["vehicle"], built["agents"])[name]
        assert system.connections == expected.connections
        assert [(c.name, c.file_name, c.parameters) for c in system.components] == [
            (c.name, c.file_name, c.parameters) for c in expected.components
        ]
        assert structure.check_against_fmus(system) == []
        # The SSP carries the same connections and parameter values.
        ns = structure.SSP_PREFIXES
        root = ET.fromstring(ssd)
        ssp_connections = [
            (f"{c.get('startElement')}.{c.get('startConnector')}", f"{c.get('endElement')}.{c.get('endConnector')}")
            for c in root.findall("ssd:System/ssd:Connections/ssd:Connection", ns)
        ]
        assert ssp_connections == [(c.start, c.end) for c in expected.connections]
        ssp_parameters = {
            p.get("name"): p[0].get("value")
            for p in root.findall("ssd:System/ssd:Elements/ssd:Component[@name='vehicle']//ssv:Parameter", ns)
        }
        assert ssp_parameters == {k: v.text() for k, v in expected.component("vehicle").parameters.items()}


def test_connections_and_switches_come_from_the_agent_fmus(built):
    pair = structure.system_from_osp(built["out"] / "auv_agents")
    e2e = structure.system_from_osp(built["out"] / "auv_end_to_end")
    # Each agent drives its fins: those autopilots are off; the surge PI stays on beside the pair.
    assert {k: v.value for k, v in pair.component("vehicle").parameters.items()} == {
        "autopilot.elevator": False,
        "autopilot.rudder": False,
        "autopilot.surge": True,
    }
    assert {k: v.value for k, v in e2e.component("vehicle").parameters.items()} == {
        "autopilot.elevator": False,
        "autopilot.rudder": False,
        "autopilot.surge": False,
    }
    for system in (pair, e2e):
        for c in system.components[1:]:
            info = cosim_agents.agent_info(c.fmu)
            ins = [(x.start, x.end) for x in system.connections if x.end.startswith(f"{c.name}.")]
            assert ins == [(f"vehicle.{v}", f"{c.name}.{v}") for v in info.inputs]
            outs = [(x.start, x.end) for x in system.connections if x.start.startswith(f"{c.name}.")]
            assert outs == [(f"{c.name}.{v}", f"vehicle.{v}") for v in info.outputs]
    assert len(pair.connections) == 16 + 1 + 16 + 1
    assert [c.name for c in pair.components] == ["vehicle", "cross_track", "vertical_track"]
    # The residual agents correct the autopilots, which stay on with the robust-tuned PID's gains; each agent reads
    # the one-fin observation and its autopilot's command, and writes its residual input.
    residual = structure.system_from_osp(built["out"] / "auv_residual")
    vehicle = {k: v.value for k, v in residual.component("vehicle").parameters.items()}
    gains = json.loads(GAINS.read_text())["gains"]
    assert vehicle == {"autopilot.elevator": True, "autopilot.rudder": True, "autopilot.surge": True, **gains}
    outs = sorted(x.end for x in residual.connections if x.end.startswith("vehicle."))
    assert outs == ["vehicle.delta_r_residual", "vehicle.delta_s_residual"]
    ins = {x.start for x in residual.connections if x.start.startswith("vehicle.")}
    assert {"vehicle.delta_r_autopilot", "vehicle.delta_s_autopilot"} <= ins
    # The switch values are read from the annotations, not assumed: a changed annotation changes the system.
    info = cosim_agents.agent_info(built["agents"] / "cross_track.fmu")
    assert info.vehicle_parameters["autopilot.rudder"].value is False
    assert info.vehicle_guid == cosim_agents.fmu_guid(built["vehicle"])


def with_vehicle_guid(agent: Path, out: Path, guid: str) -> Path:
    """A copy of an agent FMU whose annotation says it was trained for the vehicle `guid`."""
    with zipfile.ZipFile(agent) as src, zipfile.ZipFile(out, "w") as dst:
        for item in src.infolist():
            data = src.read(item)
            if item.filename == "modelDescription.xml":
                root = ET.fromstring(data)
                root.find("VendorAnnotations/Tool/Agent").set("vehicleGuid", guid)
                data = ET.tostring(root, encoding="UTF-8", xml_declaration=True)
            dst.writestr(item, data)
    return out


def test_the_writer_refuses_an_agent_trained_for_another_vehicle(built, tmp_path):
    agents = tmp_path / "agents"
    shutil.copytree(built["agents"], agents)
    stale = "{00000000-1111-2222-3333-444444444444}"
    with_vehicle_guid(built["agents"] / "vertical_track.fmu", agents / "vertical_track.fmu", stale)
    vehicle_guid = cosim_agents.fmu_guid(built["vehicle"])
    with pytest.raises(cosim_agents.GuidMismatch) as refused:
        cosim_agents.write_agent_systems(built["vehicle"], agents, tmp_path / "ssp")
    message = str(refused.value)
    assert "agent vertical_track" in message and stale in message and vehicle_guid in message, message
    assert not (tmp_path / "ssp" / "auv_agents.ssp").exists()
    # The end-to-end system alone is fine.
    system = cosim_agents.agent_system("e2e", built["vehicle"], {"path_following": agents / "path_following.fmu"})
    assert [c.name for c in system.components] == ["vehicle", "path_following"]
    # The entry point of `make ssp` says the same on one line and fails.
    run = subprocess.run(
        [
            sys.executable,
            "-m",
            "auv_fmu_gym.cosim",
            "agents",
            "--vehicle",
            str(built["vehicle"]),
            "--agents",
            str(agents),
            "--out",
            str(tmp_path / "cli"),
        ],
        capture_output=True,
        text=True,
    )
    assert run.returncode != 0
    assert "agent vertical_track" in run.stderr and stale in run.stderr and vehicle_guid in run.stderr, run.stderr
    with pytest.raises(ValueError, match="no VendorAnnotations"):
        cosim_agents.agent_info(built["vehicle"])


def test_the_colav_system_flies_the_closed_dead_end_as_the_runtime(built):
    """auv_colav: the collision-avoidance agent FMU on the vehicle in the closed dead end (its path and spheres),
    the fins off their autopilots, stopped at the suite's cap; flown in FMPy (ordered transfer) it is the runtime's
    closed loop on the colav suite's deadend-closed scenario to 1e-9."""
    system = structure.system_from_osp(built["out"] / "auv_colav")
    vehicle = {k: v.value for k, v in system.component("vehicle").parameters.items()}
    scene = {k: v.value for k, v in cosim_agents.scene_values("deadend-closed").items()}
    assert vehicle == {"autopilot.elevator": False, "autopilot.rudder": False, "autopilot.surge": True, **scene}
    assert system.stop_time == pytest.approx(133.4)
    policy = built["policies"] / "colav.json"
    out = built["tmp"] / "runtime-colav.csv"
    args = [str(RUNTIME), "fly", "--fmu", str(built["vehicle"]), "--suite", "colav", "--condition", "deadend-closed"]
    args += ["--controller", f"learned={policy}", "--csv", str(out)]
    run = subprocess.run(args, capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    with open(out) as f:
        reference = np.array([[float(r[k]) for k in FLOWN] for r in csv.DictReader(f)])
    rows = np.array(masters.fly_fmpy(system, len(reference), stop_at_path_end=False))
    assert rows.shape == reference.shape and len(rows) > 300
    np.testing.assert_allclose(rows, reference, rtol=0, atol=1e-9)


# ---- the trajectories ----


def runtime(built, system: str, transfer: str) -> np.ndarray:
    """The runtime's closed loop on the test path (calm), until the path is complete: x, y, z, e, h per step."""
    label, agents = CASES[system]
    files = ([str(GAINS)] if system == "auv_residual" else []) + [str(built["policies"] / f"{a}.json") for a in agents]
    controller = f"{label}=" + "+".join(files)
    vehicle, out = built["vehicle"], built["tmp"] / f"runtime-{label}-{transfer}.csv"
    args = [str(RUNTIME), "fly", "--fmu", str(vehicle), "--controller", controller, "--condition", "test-path-calm"]
    run = subprocess.run([*args, "--transfer", transfer, "--csv", str(out)], capture_output=True, text=True, cwd=ROOT)
    assert run.returncode == 0, run.stderr
    with open(out) as f:
        return np.array([[float(r[k]) for k in FLOWN] for r in csv.DictReader(f)])


def run_libcosim(execution, n: int, extra=()) -> tuple[np.ndarray, np.ndarray]:
    """x, y, z, e, h per step, and the vehicle variables `extra` (an input reads as the value used in the step)."""
    from libcosimpy.CosimObserver import CosimObserver

    observer = CosimObserver.create_last_value()
    assert execution.add_observer(observer)
    vehicle = execution.slave_index_from_instance_name("vehicle")
    refs = {v.name.decode(): v.reference for v in execution.slave_variables(vehicle)}
    flown, more = [refs[v] for v in FLOWN], [refs[v] for v in extra]
    rows, extras = [], []
    for _ in range(n):
        assert execution.step()
        rows.append(observer.last_real_values(vehicle, flown))
        extras.append(observer.last_real_values(vehicle, more) if more else [])
    return np.array(rows), np.array(extras)


def run_ecos(ssp: Path, tmp: Path, n: int, extra=()) -> tuple[np.ndarray, np.ndarray]:
    """x, y, z, e, h per step, and `extra` (an input reads as the value just transferred, for the next step)."""
    sim = masters.ecos_simulation(ssp, STEP, tmp)
    assert sim.init(parameter_set="initial")
    rows, extras = [], []
    for _ in range(n):
        sim.step()
        rows.append([sim.get_real(f"vehicle::{v}") for v in FLOWN])
        extras.append([sim.get_real(f"vehicle::{v}") for v in extra])
    sim.terminate()
    sim.free()
    return np.array(rows), np.array(extras)


@pytest.fixture(scope="module", params=list(CASES), ids=["pair", "e2e", "residual"])
def flown(request, built):
    """Every route's trajectory of one system on the test path, as long as the runtime's of the same mode."""
    from libcosimpy.CosimExecution import CosimExecution

    name = request.param
    ref = {t: runtime(built, name, t) for t in ("ordered", "delayed")}
    n = len(ref["delayed"])
    osp, ssp = built["out"] / name / "OspSystemStructure.xml", built["out"] / f"{name}.ssp"
    libcosim_quiet()
    system = structure.system_from_osp(osp)
    routes = {
        "FMPy ordered": np.array(masters.fly_fmpy(system, len(ref["ordered"]), stop_at_path_end=False)),
        "FMPy jacobi": np.array(masters.fly_fmpy(system, n, transfer="jacobi", stop_at_path_end=False)),
        "libcosim OSP": run_libcosim(CosimExecution.from_osp_config_file(str(osp)), n)[0],
        "libcosim SSP": run_libcosim(CosimExecution.from_ssp_file(str(ssp)), n)[0],
        "Ecos SSP": run_ecos(ssp, built["tmp"], n)[0],
    }
    return {"name": name, "runtime": ref, "routes": routes}


# The transfer order of each route, measured: which of the runtime's modes it matches.
MODES = {
    "FMPy ordered": "ordered",
    "FMPy jacobi": "delayed",
    "libcosim OSP": "delayed",
    "libcosim SSP": "delayed",
    "Ecos SSP": "delayed",
}


def test_the_runtime_flies_the_test_path_in_both_modes(flown):
    for transfer, rows in flown["runtime"].items():
        assert 1000 < len(rows) < 1150, (transfer, len(rows))  # about 1075 steps of 0.1 s, to the path's end
        assert np.abs(rows[:, 3]).max() < 5 and np.abs(rows[:, 4]).max() < 5, transfer  # it tracked the path
        assert np.hypot(rows[-1, 0] - 150, rows[-1, 1]) < 10, transfer  # at the last waypoint (150, 0, 0)


@pytest.mark.parametrize("route", list(MODES))
def test_each_master_equals_the_runtime_in_its_transfer_mode(flown, route):
    """Equal to 1e-9 in the mode the master's transfer order gives, and measurably different from the other."""
    rows = flown["routes"][route]
    same, other = MODES[route], {"ordered": "delayed", "delayed": "ordered"}[MODES[route]]
    reference = flown["runtime"][same]
    assert rows.shape == reference.shape
    np.testing.assert_allclose(rows, reference, rtol=0, atol=1e-9, err_msg=f"{flown['name']}: {route} vs {same}")
    n = min(len(rows), len(flown["runtime"][other]))
    assert np.abs(rows[:n] - flown["runtime"][other][:n]).max() > 1e-3, f"{route} is also {other}"


def test_the_masters_apply_a_direct_feedthrough_command_one_step_late(built):
    """The command the vehicle applies over its step from t_k, read in libcosim (an observed input is the value
    used in the step) and in Ecos (the value just transferred, for the next step), against the cross-track
    policy evaluated on the observations: it is the one from the observation at t_(k-1), not at t_k."""
    from libcosimpy.CosimExecution import CosimExecution

    n = 200
    obs = [f"obs_ct[{i}]" for i in range(1, 17)]
    policy = NumpyPolicy.load(built["policies"] / "cross_track.json")
    libcosim_quiet()
    ssp = built["out"] / "auv_agents.ssp"
    _, lc = run_libcosim(CosimExecution.from_ssp_file(str(ssp)), n, ["delta_r", *obs])
    _, ec = run_ecos(ssp, built["tmp"], n, ["delta_r", *obs])
    # Row j is read after the step from t_j: observations at t_(j+1).
    command = {name: np.array([policy.inputs(o)[0] for o in rows[:, 1:]]) for name, rows in (("lc", lc), ("ec", ec))}
    np.testing.assert_allclose(lc[:, 1:], ec[:, 1:], rtol=0, atol=1e-9)
    # libcosim: applied over the step from t_j (j >= 2) = policy(obs(t_(j-1))) = command from row j-2.
    np.testing.assert_allclose(lc[2:, 0], command["lc"][:-2], rtol=0, atol=1e-12)
    assert np.abs(lc[2:, 0] - command["lc"][1:-1]).max() > 1e-3  # not the one from t_j
    # Ecos: the value for the step from t_(j+1) = policy(obs(t_j)) = command from row j-1.
    np.testing.assert_allclose(ec[1:, 0], command["ec"][:-1], rtol=0, atol=1e-12)
    # The first two steps both apply the command from the initial observation (propagated in initialization).
    assert lc[0, 0] == lc[1, 0] == ec[0, 0]


def test_fmpy_simulate_ssp_still_ignores_the_switches(built, capfd):
    """The README and examples/systems/README.md tell FMPy users that `fmpy.ssp.simulate_ssp` ignores the SSD's
    inline parameter bindings (the vehicle keeps its autopilots, the agents' commands are ignored, only the vehicle's
    warnings say so): if this fails, FMPy applies them now, and both documents must say so."""
    from fmpy.ssp.simulation import simulate_ssp

    result = simulate_ssp(str(built["out"] / "auv_agents.ssp"), stop_time=1.0, step_size=0.1)
    out = capfd.readouterr().out
    assert "is ignored: the course autopilot drives the rudder while autopilot.rudder is true" in out, out
    assert "is ignored: the elevation autopilot drives the elevator while autopilot.elevator is true" in out, out
    # the agents did command the fins: it is the vehicle that ignored them
    assert np.abs(result["cross_track.delta_r"][1:]).max() > 0


def test_a_monte_carlo_over_the_vehicle_in_fmpy_and_libcosim(built):
    """examples/systems/monte_carlo.py: robust-suite vehicles in the residual system, each parameter set flown by
    FMPy's loop and by libcosim from an OSP folder: the masters agree to 1e-9, and the drawn vehicles fly
    differently from the nominal one (the parameter sets reach the vehicle in both)."""
    run = subprocess.run(
        [
            sys.executable,
            str(ROOT / "examples" / "systems" / "monte_carlo.py"),
            str(built["out"] / "auv_residual"),
            "--runs",
            "2",
            "--steps",
            "300",
        ],
        capture_output=True,
        text=True,
        cwd=ROOT,
    )
    assert run.returncode == 0, run.stdout + run.stderr
    rows = [line.split() for line in run.stdout.splitlines()[1:-1]]
    figures = {(r[0], r[1]): (float(r[2]), float(r[3])) for r in rows}
    assert set(figures) == {(n, m) for n in ("nominal", "mismatch-30/0", "mismatch-30/1") for m in ("fmpy", "libcosim")}
    for n in ("mismatch-30/0", "mismatch-30/1"):
        assert figures[(n, "fmpy")] == figures[(n, "libcosim")]
        assert figures[(n, "fmpy")] != figures[("nominal", "fmpy")], n
    assert "largest difference between FMPy and libcosim over 3 runs" in run.stdout


def test_the_systems_accept_obstacles_and_fly_them(built, tmp_path):
    """`python -m auv_fmu_gym.cosim agents --scene deadend-closed --parameter ...`: the vehicle of every system
    carries the scene's path and spheres (and any parameter given), typed by its model description; the agents,
    which know no obstacle, fly the residual system into the closed dead end."""
    values = cosim_agents.scene_values("deadend-closed")
    values |= cosim_agents.vehicle_values(built["vehicle"], ["sonar.period=5", "collision.safety_radius=1.5"])
    written = cosim_agents.write_agent_systems(built["vehicle"], built["agents"], tmp_path, values)
    assert len(written) == 8
    system = structure.system_from_osp(tmp_path / "auv_residual")
    vehicle = system.component("vehicle").parameters
    assert vehicle["waypoints"].value == "0,0,0; 50,0,0; 100,0,0"
    assert len(vehicle["obstacles"].value.split(";")) == 82
    assert (vehicle["sonar.period"], vehicle["collision.safety_radius"]) == (
        structure.Value("Integer", 5),
        structure.Value("Real", 1.5),
    )
    assert vehicle["autopilot.rudder_kp"].type == "Real", "the system's own gains stay"
    rows = masters.fly_fmpy(system, 400, record=("x", "collision.clearance_min"))
    assert rows[-1][1] < 0, "the agents fly into the cup"
    for bad, why in [("nosuch=1", "NAME=VALUE"), ("obstacle.level=hard", "Integer expected"), ("x=1", "causality")]:
        with pytest.raises(ValueError, match=why):
            cosim_agents.vehicle_values(built["vehicle"], [bad])
    with pytest.raises(ValueError, match="no fixed colav scene"):
        cosim_agents.scene_values("beginner")

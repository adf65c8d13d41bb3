"""auv_fmu_gym.basics.agents, the one home of the agents' facts, against the parts that hold them on their own side: the
FMU's fin clamp, the runtime's autopilot switches (what it says flies), and the environments and policy files that
read the table."""

import json
import math

import pytest

from auv_fmu_gym.basics import agents
from auv_fmu_gym.basics.files import repository_root
from auv_fmu_gym.envs import ENVS
from auv_fmu_gym.fmu import FmuInstance
from auv_fmu_gym.suite import fly_suite


@pytest.mark.parametrize("command", [1.0, -1.0])
def test_the_fin_limit_is_the_fmus_clamp(model, command):
    inst = FmuInstance(model, ["delta_r", "delta_s"], ["delta_r_cmd", "delta_s_cmd"])
    inst.reset({"autopilot.rudder": False, "autopilot.elevator": False})
    inst.inputs[:] = (command, command)  # 1 rad, beyond the limit either way
    inst.step(0.1)
    assert list(inst.outputs) == [math.copysign(agents.FIN_MAX, command)] * 2
    inst.close()


def test_the_environments_read_the_table():
    for name, cls in ENVS.items():
        spec = agents.AGENTS[name]
        assert cls.obs_prefix == spec["observation"] and cls.action_inputs == spec["inputs"]
        assert cls.autopilots == agents.autopilots(spec["inputs"]) == spec["autopilots"]
    assert agents.AGENTS["CrossTrack"]["autopilots"] == {
        "autopilot.surge": True,
        "autopilot.rudder": False,
        "autopilot.elevator": True,
    }
    assert {agents.ALIASES[a] for a in ("e2e", "ct", "vt", "rr", "re", "colav", "rcolav", "tcolav")} == set(
        agents.AGENTS
    )
    # the residual on the avoidance rule: both fins corrected, every autopilot on, both autopilot commands read
    spec = agents.AGENTS[agents.AVOIDANCE_RESIDUAL]
    assert all(spec["autopilots"].values()) and spec["corrects"] == ("delta_r", "delta_s")
    assert spec["inputs"] == ("delta_r_residual", "delta_s_residual")
    assert ENVS[agents.AVOIDANCE_RESIDUAL].obs_extra == ("delta_r_autopilot", "delta_s_autopilot")
    # a residual agent keeps every autopilot on and reads its autopilot's command after the one-fin observation
    for name, fin in (("ResidualRudder", "delta_r"), ("ResidualElevator", "delta_s")):
        spec = agents.AGENTS[name]
        assert all(spec["autopilots"].values()) and spec["corrects"] == fin
        assert spec["inputs"] == (f"{fin}_residual",) and spec["extra"] == (f"{fin}_autopilot",)
        assert agents.RESIDUALS[f"{fin}_residual"] == fin
        assert ENVS[name].obs_extra == spec["extra"]


def test_the_runtime_switches_the_autopilots_the_table_says(tmp_path, fmu_path):
    """The runtime takes an actuator off its autopilot by its own table (controller.rs SWITCHES) and says what flies;
    for a policy file of each agent that is the agent and exactly the autopilots the table leaves on."""
    names = {"autopilot.surge": "PI surge", "autopilot.rudder": "PID rudder", "autopilot.elevator": "PID elevator"}
    for agent, policy in (("CrossTrack", "cross_track"), ("VerticalTrack", "vertical_track")):
        path = repository_root() / "policies" / f"{policy}.json"
        flown = fly_suite([f"a={path}"], split="validation", conditions=["random-calm"], limit=1, fmu=fmu_path)
        on = [names[s] for s, running in agents.AGENTS[agent]["autopilots"].items() if running]
        assert flown["controllers"][0]["description"] == " + ".join([f"{agent} agent", *on])
        assert json.loads(path.read_text())["autopilots"] == agents.AGENTS[agent]["autopilots"]

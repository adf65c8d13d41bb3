"""The three agents as every layer needs them, in one place: what each reads (its observation vector), what it drives
(its actions and their scaling to the FMU's inputs), and which autopilots stay on beside it; the fin limit; the
names the command line takes. It imports nothing of the package."""

from __future__ import annotations

import math
from typing import Any

# rad per unit of normalized fin command: the FMU's clamp of delta_r and delta_s (fmu-src/model/actuators.rs, checked
# against the FMU by python/tests/test_agents.py) and the runtime's (policy-runtime/src/metrics.rs)
FIN_MAX = math.pi / 6

# The autopilot switch of each actuator input (as policy-runtime/src/controller.rs's SWITCHES)
SWITCHES = {"n": "autopilot.surge", "delta_r": "autopilot.rudder", "delta_s": "autopilot.elevator"}


def autopilots(driven) -> dict[str, bool]:
    """The switches for a controller that drives the inputs `driven`: an actuator it drives is off its autopilot."""
    driven = set(driven)
    return {switch: input_ not in driven for input_, switch in SWITCHES.items()}


# What each agent reads and drives, and the autopilots it expects to be running.
AGENTS: dict[str, dict[str, Any]] = {
    "PathFollowing": {
        "observation": "obs_e2e",
        # (input, scale, offset, unit): input = clip(a, -1, 1) * scale + offset
        "actions": [("n", 0.5, 0.5, "1"), ("delta_r", FIN_MAX, 0.0, "rad"), ("delta_s", FIN_MAX, 0.0, "rad")],
    },
    "CrossTrack": {
        "observation": "obs_ct",
        "actions": [("delta_r", FIN_MAX, 0.0, "rad")],
    },
    "VerticalTrack": {
        "observation": "obs_vt",
        "actions": [("delta_s", FIN_MAX, 0.0, "rad")],
    },
}
for _spec in AGENTS.values():
    _spec["inputs"] = tuple(a[0] for a in _spec["actions"])
    _spec["autopilots"] = autopilots(_spec["inputs"])

# The agent names the command line and the sweep files take
ALIASES = {"e2e": "PathFollowing", "ct": "CrossTrack", "vt": "VerticalTrack", **{name: name for name in AGENTS}}

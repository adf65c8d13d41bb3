"""The agents as every layer needs them, in one place: what each reads (its observation vector), what it drives
(its actions and their scaling to the FMU's inputs), and which autopilots stay on beside it; the fin limit; the
names the command line takes. It imports nothing of the package.

The residual agents correct a fin's autopilot instead of replacing it: they act on `delta_r_residual` or
`delta_s_residual` (added to the autopilot's command, policy-runtime/src/controller.rs's RESIDUALS), keep every
autopilot on, and read the one-fin agent's observation plus the autopilot's own command."""

from __future__ import annotations

import math
from typing import Any

# rad per unit of normalized fin command: the FMU's clamp of delta_r and delta_s (fmu-src/model/actuators.rs, checked
# against the FMU by python/tests/test_agents.py) and the runtime's (policy-runtime/src/metrics.rs)
FIN_MAX = math.pi / 6

# rad per unit of residual action by default: a correction of up to 10 degrees on the autopilot's command
RESIDUAL_SCALE = math.radians(10.0)

# The autopilot switch of each actuator input (as policy-runtime/src/controller.rs's SWITCHES)
SWITCHES = {"n": "autopilot.surge", "delta_r": "autopilot.rudder", "delta_s": "autopilot.elevator"}


# The agent that corrects the FMU's avoidance rule, flown only with the rule on (controller.rs's AVOIDANCE_RESIDUAL)
AVOIDANCE_RESIDUAL = "ResidualColav"

# The residual inputs and the fin each corrects (as policy-runtime/src/controller.rs's RESIDUALS)
RESIDUALS = {"delta_r_residual": "delta_r", "delta_s_residual": "delta_s"}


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
    "ResidualRudder": {
        "observation": "obs_ct",
        "extra": ("delta_r_autopilot",),
        "actions": [("delta_r_residual", RESIDUAL_SCALE, 0.0, "rad")],
        "corrects": "delta_r",
    },
    "ResidualElevator": {
        "observation": "obs_vt",
        "extra": ("delta_s_autopilot",),
        "actions": [("delta_s_residual", RESIDUAL_SCALE, 0.0, "rad")],
        "corrects": "delta_s",
    },
    # Collision avoidance (MODEL.md section 11, the authors' PathColav3d): both fins learned from the navigation
    # state and the pooled sonar, the surge PI holding 1.5 m/s.
    "PathColav": {
        "observation": "obs_colav",
        "actions": [("delta_r", FIN_MAX, 0.0, "rad"), ("delta_s", FIN_MAX, 0.0, "rad")],
        "colav": True,
    },
    # PathColav seeing its distance from the path too (issue 44): obs_colav and the track errors e/25 m and h/25 m
    # of obs_ct (clipped to [-1, 1]), which obs_colav lacks.
    "PathColavTrack": {
        "observation": "obs_colav",
        "extra": ("obs_ct[13]", "obs_ct[14]"),
        "actions": [("delta_r", FIN_MAX, 0.0, "rad"), ("delta_s", FIN_MAX, 0.0, "rad")],
        "colav": True,
    },
    # A residual on the classical avoidance rule (issue 44): the FMU's rule bends the targets, every autopilot stays
    # on, and the agent corrects both fins' commands from obs_colav and the two autopilot commands.
    "ResidualColav": {
        "observation": "obs_colav",
        "extra": ("delta_r_autopilot", "delta_s_autopilot"),
        "actions": [("delta_r_residual", RESIDUAL_SCALE, 0.0, "rad"), ("delta_s_residual", RESIDUAL_SCALE, 0.0, "rad")],
        "corrects": ("delta_r", "delta_s"),
        "colav": True,
    },
}
for _spec in AGENTS.values():
    _spec.setdefault("extra", ())
    _spec.setdefault("colav", False)  # among obstacles: the colav suite's episodes, cap and success
    _spec["inputs"] = tuple(a[0] for a in _spec["actions"])
    _spec["autopilots"] = autopilots(_spec["inputs"])


def action_scales(agent: str, residual_scale: float | None = None) -> list[float]:
    """The rad (or thrust fraction) per unit of each action: the table's, or for a residual agent the preset's
    `residual_scale` when it gives one (the env's keyword of that name)."""
    spec = AGENTS[agent]
    if residual_scale is not None and "corrects" not in spec:
        raise ValueError(f"residual_scale is for the residual agents, not {agent}")
    return [residual_scale if residual_scale is not None else a[1] for a in spec["actions"]]


# The agent names the command line and the sweep files take
ALIASES = {
    "e2e": "PathFollowing",
    "ct": "CrossTrack",
    "vt": "VerticalTrack",
    "rr": "ResidualRudder",
    "re": "ResidualElevator",
    "colav": "PathColav",
    "rcolav": "ResidualColav",
    "tcolav": "PathColavTrack",
    **{name: name for name in AGENTS},
}

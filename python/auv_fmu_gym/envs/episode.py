"""What an episode hands the FMU: the choices of path, current and start, the waypoint grammar, and the parameters
that stay fixed over an environment's life (the autopilot switches, the current model, the path generator, a gains
file's gains, the caller's `parameters`). The per-episode draws are the environments' own (`_draw_episode`)."""

from __future__ import annotations

from typing import Any

from auv_fmu_gym.basics.files import in_tree
from auv_fmu_gym.export.gains import read_gains

PATHS = ("random", "test")
CURRENTS = ("none", "training", "test")
STARTS = ("random", "waypoint")
SEED_PARAMETERS = ("path_seed", "current.seed", "obstacle.seed")
CURRENT_MODELS = {"none": "input_only", "training": "gauss_markov", "test": "constant"}


def parse_waypoints(text: str) -> list[tuple[float, float, float]]:
    """`"x,y,z; x,y,z; ..."` as a list of points (the FMU's grammar; it reports malformed strings itself)."""
    points = []
    for item in text.split(";"):
        if item.strip():
            coords = [float(c) for c in item.split(",")]
            if len(coords) != 3:
                raise ValueError(f"waypoint {item.strip()!r} does not have 3 coordinates")
            points.append((coords[0], coords[1], coords[2]))
    return points


def check_choices(current: str, start: str) -> None:
    if current not in CURRENTS:
        raise ValueError(f"current must be one of {', '.join(CURRENTS)}, not {current!r}")
    if start not in STARTS:
        raise ValueError(f"start must be one of {', '.join(STARTS)}, not {start!r}")


def check_path(path: str) -> None:
    if path not in PATHS:
        parse_waypoints(path)


def fixed_parameters(
    autopilots: dict[str, bool],
    path: str,
    current: str,
    n_waypoints: int,
    integrator: str | None,
    internal_step: float | None,
    gains: str | None,
    parameters: dict[str, Any] | None,
) -> dict[str, Any]:
    """The FMU parameters of every episode, in the order the FMU receives them (the caller's `parameters` last, so
    that they override the rest)."""
    fixed: dict[str, Any] = dict(autopilots)
    fixed["current.model"] = CURRENT_MODELS[current]
    if current == "training":
        fixed["current.randomize"] = True
    if integrator is not None:
        fixed["integrator"] = integrator
    if internal_step is not None:
        fixed["internal_step"] = internal_step
    if path == "random":
        fixed["waypoints"] = ""
        fixed["n_waypoints"] = n_waypoints
    elif path != "test":
        fixed["waypoints"] = path
    if gains is not None:
        gains = str(in_tree(gains))
        tuned = read_gains(gains)
        if tuned is None:
            raise ValueError(f"gains {gains}: not an auv-fmu-pid-gains file")
        fixed.update(tuned)
    fixed.update(parameters or {})
    return fixed

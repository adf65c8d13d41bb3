"""One scenario flown through FMPy as the runtime flies it: each step every agent reads its observation and writes
its commands, then `fmi2DoStep`; stop at `path_complete` or the cap. Scenarios are entries of the runtime's
expansion (`suite.expand`): every FMU parameter value, the step and the step cap.
"""

from __future__ import annotations

import math
import os
from collections.abc import Iterator
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from auv_fmu_gym import suite as suites
from auv_fmu_gym.basics.registry import STEP
from auv_fmu_gym.envs import parse_waypoints
from auv_fmu_gym.evaluation import adaptive
from auv_fmu_gym.evaluation import detour as detour_rule
from auv_fmu_gym.evaluation import field as potential_field
from auv_fmu_gym.evaluation.controllers import Controller
from auv_fmu_gym.fmu import FmuError, FmuInstance, load_model

STATE = ["x", "y", "z", "phi", "theta", "psi", "u_r", "v_r", "w_r", "p", "q", "r"]
GUIDANCE = ["e", "h", "s", "chi", "upsilon", "chi_d", "upsilon_d"]
SIGNALS = [*STATE, "rudder", "elevator", "n_cmd", "delta_r_cmd", "delta_s_cmd", *GUIDANCE, "collision.clearance"]
TEST_PATH_CONDITIONS = ("test-path-calm", "test-path-current")
LEGACY_CONDITIONS = {"calm": "test-path-calm", "current": "test-path-current"}


@dataclass
class Trajectory:
    label: str
    condition: str
    names: list[str]
    data: np.ndarray  # (steps + 1, len(names)): the initial values, then after each step
    path: list[tuple[float, float, float]]
    completed: bool
    u_d: float
    step: float = STEP
    scenario: dict[str, Any] = field(default_factory=dict)
    error: str | None = None
    # Among obstacles: success, collided, collisions, clearance_min, time_to_finish (the runtime's `colav`).
    colav: dict[str, Any] | None = None
    # With an adaptive PID: each loop's final estimate, updates and multipliers (the runtime's `adaptation`).
    adaptation: dict[str, Any] | None = None

    def __getitem__(self, name: str) -> np.ndarray:
        return self.data[:, self.names.index(name)]

    @property
    def steps(self) -> int:
        return max(self.data.shape[0] - 1, 0)

    @property
    def time(self) -> np.ndarray:
        return np.arange(self.data.shape[0]) * self.step


def _signal_names(model, controller: Controller) -> list[str]:
    names = SIGNALS + model.names("obs_e2e") + model.names("obs_ct") + model.names("obs_vt")
    for p in controller.policies:
        names += [n for n in p.observation_variables if n not in names]
    if controller.adaptive is not None:
        names += [n for n in adaptive.SIGNALS if n not in names]
    if _steered(controller):
        names += [n for n in potential_field.readings() + potential_field.POSE if n not in names]
    return names


def _steered(controller: Controller) -> bool:
    """Whether the controller flies an avoidance through the autopilots' setpoints (the field or the detour rule)."""
    return controller.potential is not None or controller.detour is not None


def _written(controller: Controller) -> list[str]:
    """What a flight writes before every step: the agents' commands, an adaptive PID's gains and the setpoints of an
    avoidance the master flies (the potential field, the detour rule)."""
    written = [a for p in controller.policies for a in p.action_variables]
    if controller.adaptive is not None:
        written += adaptive.Adapter(controller.adaptive).names
    if _steered(controller):
        written += potential_field.INPUTS
    return written


def _clear_tracking(rows: list[np.ndarray], index: dict[str, int], sonar_range: float) -> dict[str, Any]:
    """RMS e and RMS h over the steps with no obstacle surface within the sonar's range of the safety sphere (the
    runtime's `rms_e_clear`, `rms_h_clear`, `clear_steps`): summed in step order, as the runtime sums."""
    e2 = h2 = 0.0
    n = 0
    clearance, e, h = index["collision.clearance"], index["e"], index["h"]
    for row in rows[1:]:
        if row[clearance] > sonar_range:
            e2 += float(row[e]) * float(row[e])
            h2 += float(row[h]) * float(row[h])
            n += 1
    rms = (lambda total: math.sqrt(total / n)) if n else (lambda total: math.nan)
    return {"rms_e_clear": rms(e2), "rms_h_clear": rms(h2), "clear_steps": n}


def open_instance(controller: Controller, fmu: str | os.PathLike | None = None) -> FmuInstance:
    """An FMU instance for `controller`'s flights: what its agents write (actuators, residuals) as inputs, every
    signal as output."""
    model = load_model(fmu)
    controller.check_fmu(model.description.guid)
    return FmuInstance(
        model, _written(controller), _signal_names(model, controller), ["path_complete"], instance_name=controller.label
    )


def fly_each(
    controller: Controller, scenarios: list[dict[str, Any]], fmu: str | os.PathLike | None = None
) -> Iterator[Trajectory]:
    """`controller` flown on each scenario in turn, on one FMU instance (closed when the last is flown or the
    caller stops)."""
    inst = open_instance(controller, fmu)
    try:
        for sc in scenarios:
            yield fly(controller, sc, fmu, instance=inst)
    finally:
        inst.close()


def scenario_of(
    condition: str, fmu: str | os.PathLike | None = None, split: str = "test", suite_name: str = "standard"
) -> dict[str, Any]:
    """The first scenario of `condition` in `split`, from the runtime's expansion ("calm" and "current" name the
    test path's two conditions)."""
    condition = LEGACY_CONDITIONS.get(condition, condition)
    return suites.expand(suite_name, split, [condition], 1, fmu)[0]


def fly(
    controller: Controller,
    scenario: dict[str, Any] | str,
    fmu: str | os.PathLike | None = None,
    max_steps: int | None = None,
    instance: FmuInstance | None = None,
) -> Trajectory:
    """One expanded scenario (its parameters, step and max_steps) flown by `controller`, as the runtime flies it.

    `scenario` is an entry of `suite.expand`, or a condition name (its first test scenario); `max_steps`, when
    given, caps the flight below the scenario's own cap. An FMU refusal (of the set-up or of a step) ends the
    flight; `error` holds the message and the trajectory the steps flown. `instance` (from `open_instance` for
    the same controller) is reused when given.
    """
    if isinstance(scenario, str):
        scenario = scenario_of(scenario, fmu)
    if max_steps is not None:
        scenario = {**scenario, "max_steps": min(int(max_steps), int(scenario["max_steps"]))}
    inst = instance if instance is not None else open_instance(controller, fmu)
    names = inst.output_names
    index = {n: i for i, n in enumerate(names)}
    inputs = {n: i for i, n in enumerate(inst.input_names)}
    acting = [
        (p, np.array([index[n] for n in p.observation_variables]), np.array([inputs[a] for a in p.action_variables]))
        for p in controller.policies
    ]
    adapter = adaptive.Adapter(controller.adaptive) if controller.adaptive is not None else None
    if adapter is not None:
        signals = np.array([index[n] for n in adaptive.SIGNALS])
        gains = np.array([inputs[n] for n in adapter.names])
    if _steered(controller):
        sensed = np.array([index[n] for n in potential_field.readings() + potential_field.POSE])
        setpoints = np.array([inputs[n] for n in potential_field.INPUTS])
    for policy in controller.policies:  # a history policy starts each flight with no past
        policy.reset()
    step, max_steps = float(scenario["step"]), int(scenario["max_steps"])
    parameters = {**scenario["parameters"], **controller.parameters}
    rows: list[np.ndarray] = []
    completed, error, colav = False, None, None
    try:
        try:
            inst.reset(parameters)
        except FmuError as err:
            error = str(err)
        else:
            out, u, done = inst.outputs, inst.inputs, inst.bool_outputs
            rows.append(out.copy())
            steering = None
            if _steered(controller):
                names_sonar = [*potential_field.SONAR, potential_field.PERIOD]
                sonar = dict(zip(names_sonar, inst.get(names_sonar), strict=True))
                if controller.potential is not None:
                    steering = potential_field.Field(controller.potential, sonar)
                else:
                    steering = detour_rule.Detour(controller.detour, sonar)
            k = 0
            while k < max_steps:
                for policy, obs, act in acting:
                    action = policy.action(out[obs])
                    policy.commit(out[obs], action)
                    u[act] = action * policy.scale + policy.offset
                if adapter is not None:
                    adapter.tick(out[signals])
                    u[gains] = adapter.values
                if steering is not None:
                    signals_now = out[sensed]
                    u[setpoints] = steering.targets(
                        k, signals_now[: potential_field.READINGS], signals_now[potential_field.READINGS :]
                    )
                inst.time = k * step  # the master's clock as a product, free of accumulated rounding
                try:
                    inst.step(step)
                except FmuError as err:
                    error = str(err)
                    break
                k += 1
                rows.append(out.copy())
                if done[0]:
                    completed = True
                    break
            if scenario.get("obstacles_in_use") is not None and error is None:
                occurred, count, least = inst.get(["collision.occurred", "collision.count", "collision.clearance_min"])
                goal, at_goal = scenario.get("goal"), True
                colav = {
                    "collided": occurred,
                    "collisions": count,
                    "clearance_min": least,
                    "time_to_finish": k * step if completed else math.nan,
                    **_clear_tracking(rows, index, inst.get(["sonar.range"])[0]),
                }
                if goal is not None:  # the runtime's: a success ends within the suite's goal_radius of the end
                    x, y, z = inst.get(["x", "y", "z"])
                    g = goal["point"]
                    colav["end_distance"] = math.sqrt((x - g[0]) ** 2 + (y - g[1]) ** 2 + (z - g[2]) ** 2)
                    at_goal = colav["end_distance"] <= goal["radius"]
                colav = {"success": completed and not occurred and at_goal, **colav}
    finally:
        if instance is None:
            inst.close()
    data = np.array(rows) if rows else np.full((1, len(names)), np.nan)
    waypoints = scenario["parameters"].get("waypoints")
    return Trajectory(
        label=controller.label,
        condition=scenario.get("condition", ""),
        names=list(names),
        data=data,
        path=parse_waypoints(waypoints) if waypoints else [],
        completed=completed,
        u_d=float(scenario.get("u_d", 1.5)),
        step=step,
        scenario={**scenario, "parameters": dict(sorted(parameters.items()))},
        error=error,
        colav=colav,
        adaptation=adapter.summary() if adapter is not None else None,
    )

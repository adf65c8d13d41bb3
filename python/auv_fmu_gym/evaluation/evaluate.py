"""Controllers, closed-loop flights of a suite's scenarios, their metrics, and evaluation documents.

A controller is named in the policy runtime's grammar: `pid` (the FMU's PI surge and PID fin autopilots) or
`LABEL=A.json[+B.json]` (exported agents, each on its own actuators; the autopilots hold the rest). Here A and B may
also be training folders, whose best model is exported in memory.

Scenarios come from the runtime's expansion (`suite.expand`): every FMU parameter value, the step and the step
cap. `fly` flies one through FMPy as the runtime does (each step: every agent reads its observation and writes
its commands, then `fmi2DoStep`; stop at `path_complete` or the cap), and `metrics` computes the runtime's
figures from the trajectory (policy-runtime/src/metrics.rs; a test holds the two to 1e-6). `evaluate_suite` builds
the `auv-fmu-eval` document with either backend; its statistics always come from `auv-policy-run stats`.
"""

from __future__ import annotations

import json
import math
import os
import tempfile
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from auv_fmu_gym import suite as suites
from auv_fmu_gym.basics.agents import FIN_MAX, RESIDUALS, SWITCHES, autopilots
from auv_fmu_gym.basics.files import in_tree, recorded_path
from auv_fmu_gym.envs import parse_waypoints, rewards
from auv_fmu_gym.export.policy import FORMAT as POLICY_FORMAT
from auv_fmu_gym.export.policy import NumpyPolicy
from auv_fmu_gym.fmu import FmuError, FmuInstance, find_fmu, load_model

PID = "pid"
AUTOPILOT_NAMES = {"n": "PI surge", "delta_r": "PID rudder", "delta_s": "PID elevator"}
STATE = ["x", "y", "z", "phi", "theta", "psi", "u_r", "v_r", "w_r", "p", "q", "r"]
GUIDANCE = ["e", "h", "s", "chi", "upsilon", "chi_d", "upsilon_d"]
SIGNALS = [*STATE, "rudder", "elevator", "n_cmd", "delta_r_cmd", "delta_s_cmd", *GUIDANCE]
# The figures of a run, named as the runtime names them (policy-runtime/src/metrics.rs).
METRICS = (
    "rms_e",
    "max_e",
    "iae_e",
    "mean_e",
    "rms_h",
    "max_h",
    "iae_h",
    "mean_h",
    "rms_surge_error",
    "mean_thrust",
    "fin_rms",
    "fin_variation",
    "e2e_return",
    "ct_return",
    "vt_return",
    "settle_time",
    "rms_e_transient",
    "rms_h_transient",
    "rms_e_steady",
    "rms_h_steady",
    "max_e_steady",
    "max_h_steady",
)
# The start transient ends at the first step within this distance of the path in both planes, m (metrics.rs).
SETTLE_BAND = 0.5
SCENARIO_FIELDS = (
    "suite",
    "condition",
    "split",
    "index",
    "scenario",
    "seed",
    "current_seed",
    "parameters",
    "step",
    "max_steps",
    "path_length",
    "u_d",
)
BACKENDS = ("python", "runtime")
TEST_PATH_CONDITIONS = ("test-path-calm", "test-path-current")
LEGACY_CONDITIONS = {"calm": "test-path-calm", "current": "test-path-current"}


class SpecError(ValueError):
    """A controller SPEC that does not parse, load or combine."""


# ---- controllers ---------------------------------------------------------------------------------------------


def _check_label(label: str, text: str) -> None:
    if not label or label == PID or any(c in label for c in '+,"'):
        raise SpecError(f"controller {text!r}: the label must be non-empty, not `pid`, without `+`, `,` or quotes")


def parse_spec(text: str) -> tuple[str, list[str]]:
    """(label, files) of `pid` or `LABEL=A.json[+B.json]`, with the runtime's rules for labels."""
    text = text.strip()
    if text == PID:
        return PID, []
    label, sep, files = text.partition("=")
    if not sep:
        raise SpecError(f"controller {text!r}: expected `pid` or `LABEL=A.json[+B.json]`")
    label = label.strip()
    _check_label(label, text)
    paths = [f.strip() for f in files.split("+")]
    if any(not f for f in paths):
        raise SpecError(f"controller {text!r}: an empty policy file name")
    # `policies/cross_track.json` outside the current folder: the checkout's, or an installed wheel's bundled file
    found = [in_tree(f) for f in paths]
    return label, [str(g) if g.exists() else f for f, g in zip(paths, found, strict=True)]


def load_policy(path: str | os.PathLike, fmu: str | os.PathLike | None = None) -> NumpyPolicy:
    """An exported policy (.json), or a training folder's best model (SB3 or RLlib) exported in memory."""
    p = Path(path)
    if p.is_dir():
        from auv_fmu_gym.training.backends import export_run

        run_json = p / "run.json"
        agent = json.loads(run_json.read_text()).get("agent") if run_json.is_file() else None
        if agent is None:
            raise SpecError(f"{p}: a training folder without run.json: export it and give the .json")
        return NumpyPolicy(export_run(p, "best", agent, load_model(fmu).description))
    if not p.is_file():
        raise FileNotFoundError(f"{p}: no such policy file or training folder")
    try:
        return NumpyPolicy.load(p)
    except (KeyError, TypeError, IndexError, AttributeError) as err:
        raise SpecError(f"{p}: not an {POLICY_FORMAT} file (missing or malformed {err})") from None
    except ValueError as err:
        reason = str(err)
        raise SpecError(reason if reason.startswith(str(p)) else f"{p}: {reason}") from None


@dataclass
class Controller:
    """Agents on their actuators; the FMU's autopilots on every actuator that no agent drives."""

    label: str
    policies: list[NumpyPolicy] = field(default_factory=list)
    files: list[str] = field(default_factory=list)
    # Autopilot gains from an auv-fmu-pid-gains file in the list (empty: the FMU's, the paper's).
    gains: dict[str, float] = field(default_factory=dict)
    gains_file: str | None = None
    # The FMU's avoidance rule from an auv-fmu-avoidance file in the list, flown switched on (empty: the rule off).
    avoidance: dict[str, float] = field(default_factory=dict)
    avoidance_file: str | None = None

    def __post_init__(self):
        # actuator -> (agent, whether it corrects the autopilot rather than drives the actuator), as the runtime's
        driver: dict[str, tuple[str, bool]] = {}
        for p in self.policies:
            for a in p.action_variables:
                residual = a in RESIDUALS
                if not residual and a not in SWITCHES:
                    raise SpecError(
                        f"controller {self.label!r}: the {p.agent} agent drives {a!r}, which is no actuator "
                        "(n, delta_r, delta_s) nor a residual (delta_r_residual, delta_s_residual)"
                    )
                actuator = RESIDUALS.get(a, a)
                if actuator in driver:
                    other, other_residual = driver[actuator]
                    if not (residual or other_residual):
                        raise SpecError(
                            f"controller {self.label!r}: {actuator} is driven by both the {other} and the {p.agent} "
                            "agent"
                        )
                    how = {True: "corrected", False: "driven"}
                    raise SpecError(
                        f"controller {self.label!r}: {actuator} is {how[other_residual]} by the {other} agent and "
                        f"{how[residual]} by the {p.agent} agent (a residual needs the fin's autopilot on)"
                    )
                driver[actuator] = (p.agent, residual)

    @classmethod
    def parse(cls, text: str, fmu: str | os.PathLike | None = None) -> Controller:
        from auv_fmu_gym.export.avoidance import read_avoidance
        from auv_fmu_gym.export.gains import read_gains

        label, files = parse_spec(text)
        # the parameter files a controller may fly with, at most one of each: name -> (values, file)
        readers = {"avoidance": read_avoidance, "gains": read_gains}
        found: dict[str, tuple[dict[str, float], str]] = {}
        policies = []
        for f in files:
            try:
                for name, read in readers.items():
                    values = read(f)
                    if values is not None:
                        if name in found:
                            raise SpecError(f"more than one {name} file")
                        found[name] = (values, f)
                        break
                else:
                    policies.append(load_policy(f, fmu))
            except (ValueError, OSError) as err:
                kind = type(err) if isinstance(err, FileNotFoundError) else SpecError
                raise kind(f"controller {label!r}: {err}") from None
        gains, gains_file = found.get("gains", ({}, None))
        rule, rule_file = found.get("avoidance", ({}, None))
        return cls(label, policies, files, gains, gains_file, rule, rule_file)

    @property
    def spec(self) -> str:
        return PID if not self.files else f"{self.label}={'+'.join(self.files)}"

    @property
    def driven(self) -> list[str]:
        """The actuator inputs the agents write, in the agents' order (a residual agent's fin stays on its
        autopilot)."""
        return [a for p in self.policies for a in p.action_variables if a not in RESIDUALS]

    @property
    def autopilots(self) -> dict[str, bool]:
        return autopilots(self.driven)

    @property
    def description(self) -> str:
        """What flies, as the runtime says it: "CrossTrack agent + VerticalTrack agent + PI surge"."""
        on = self.autopilots
        parts = [
            f"{p.agent} {'residual agent' if set(p.action_variables) & set(RESIDUALS) else 'agent'}"
            for p in self.policies
        ]
        parts += [AUTOPILOT_NAMES[i] for i, switch in SWITCHES.items() if on[switch]]
        return (
            " + ".join(parts)
            + (" (tuned gains)" if self.gains else "")
            + (" + avoidance rule" if self.avoidance else "")
        )

    def info(self) -> dict[str, Any]:
        """The document's description of the controller (as the runtime's `controllers` entries)."""
        return {
            "label": self.label,
            "files": [recorded_path(f) for f in self.files],
            "agents": [p.agent for p in self.policies],
            "description": self.description,
            "autopilots": dict(sorted(self.autopilots.items())),
            **({"avoidance": dict(sorted(self.avoidance.items()))} if self.avoidance else {}),
        }

    @property
    def parameters(self) -> dict[str, float | bool]:
        """What the controller sets on the FMU besides the scenario: the autopilot switches, the gains, and the
        avoidance rule switched on with its parameters."""
        rule = {**self.avoidance, "avoidance.enabled": True} if self.avoidance else {}
        return {**self.autopilots, **self.gains, **rule}

    def check_fmu(self, guid: str) -> None:
        for p in self.policies:
            exported = p.document.get("fmu", {}).get("guid")
            if exported != guid:
                raise SpecError(
                    f"controller {self.label!r}: its {p.agent} agent was exported for the FMU {exported}, not {guid}"
                )


def parse_controllers(specs: list[str | Controller], fmu: str | os.PathLike | None = None) -> list[Controller]:
    """Controllers from SPECs (or Controllers), with distinct labels."""
    out = [s if isinstance(s, Controller) else Controller.parse(s, fmu) for s in specs]
    for c in out:
        if not (c.policies or c.gains or c.avoidance) and c.label != PID:
            raise SpecError(f"controller {c.label!r}: a controller without agents is `pid`")
        if c.policies or c.gains or c.avoidance:
            _check_label(c.label, c.label)
    if not out:
        raise SpecError("give at least one controller (pid or LABEL=A.json[+B.json])")
    labels = [c.label for c in out]
    for i, label in enumerate(labels):
        if label in labels[:i]:
            raise SpecError(f"two controllers are labelled {label!r}")
    return out


# ---- flights -------------------------------------------------------------------------------------------------


@dataclass
class Trajectory:
    label: str
    condition: str
    names: list[str]
    data: np.ndarray  # (steps + 1, len(names)): the initial values, then after each step
    path: list[tuple[float, float, float]]
    completed: bool
    u_d: float
    step: float = 0.1
    scenario: dict[str, Any] = field(default_factory=dict)
    error: str | None = None
    # Among obstacles: success, collided, collisions, clearance_min, time_to_finish (the runtime's `colav`).
    colav: dict[str, Any] | None = None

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
    return names


def open_instance(controller: Controller, fmu: str | os.PathLike | None = None) -> FmuInstance:
    """An FMU instance for `controller`'s flights: what its agents write (actuators, residuals) as inputs, every
    signal as output."""
    model = load_model(fmu)
    controller.check_fmu(model.description.guid)
    written = [a for p in controller.policies for a in p.action_variables]
    return FmuInstance(
        model, written, _signal_names(model, controller), ["path_complete"], instance_name=controller.label
    )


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
            k = 0
            while k < max_steps:
                for policy, obs, act in acting:
                    u[act] = policy.inputs(out[obs])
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
    )


def metrics(tr: Trajectory) -> dict[str, Any]:
    """The runtime's figures of a run: sums over the steps flown (the initial state excluded); with no step
    flown every figure is NaN. The start transient lasts until the first step within `SETTLE_BAND` of the path in
    both planes (its figures NaN when the run starts there, the steady ones when it never gets there). Also
    `steps` and `completed`."""
    n = tr.steps
    if n == 0:
        return {**dict.fromkeys(METRICS, math.nan), "steps": 0, "completed": tr.completed}
    after = tr.data[1:]
    col = {name: i for i, name in enumerate(tr.names)}
    e, h = after[:, col["e"]], after[:, col["h"]]
    surge_error = tr.u_d - after[:, col["u_r"]]
    r, el = after[:, col["delta_r_cmd"]] / FIN_MAX, after[:, col["delta_s_cmd"]] / FIN_MAX
    inside = np.flatnonzero((np.abs(e) <= SETTLE_BAND) & (np.abs(h) <= SETTLE_BAND))
    settled = int(inside[0]) if len(inside) else n  # steps before settling: the transient

    def rms(x):
        return float(np.sqrt(np.mean(x**2))) if len(x) else math.nan

    e2e = after[:, [col[f"obs_e2e[{i}]"] for i in range(1, 12)]].tolist()
    ct = after[:, [col[f"obs_ct[{i}]"] for i in range(1, 17)]].tolist()
    vt = after[:, [col[f"obs_vt[{i}]"] for i in range(1, 17)]].tolist()
    return {
        "rms_e": float(np.sqrt(np.mean(e**2))),
        "max_e": float(np.abs(e).max()),
        "iae_e": float(np.abs(e).sum() * tr.step),
        "mean_e": float(np.mean(e)),
        "rms_h": float(np.sqrt(np.mean(h**2))),
        "max_h": float(np.abs(h).max()),
        "iae_h": float(np.abs(h).sum() * tr.step),
        "mean_h": float(np.mean(h)),
        "rms_surge_error": float(np.sqrt(np.mean(surge_error**2))),
        "mean_thrust": float(np.mean(after[:, col["n_cmd"]])),
        "fin_rms": float(np.sqrt(np.mean((r**2 + el**2) / 2))),
        "fin_variation": float(np.abs(np.diff(r)).sum() + np.abs(np.diff(el)).sum()),
        "e2e_return": float(sum(rewards.end_to_end(o) for o in e2e)),
        "ct_return": float(sum(rewards.cross_track(o, d) for o, d in zip(ct, r.tolist(), strict=True))),
        "vt_return": float(sum(rewards.vertical_track(o, d) for o, d in zip(vt, el.tolist(), strict=True))),
        "settle_time": (settled + 1) * tr.step if settled < n else math.nan,
        "rms_e_transient": rms(e[:settled]),
        "rms_h_transient": rms(h[:settled]),
        "rms_e_steady": rms(e[settled:]),
        "rms_h_steady": rms(h[settled:]),
        "max_e_steady": float(np.abs(e[settled:]).max()) if settled < n else math.nan,
        "max_h_steady": float(np.abs(h[settled:]).max()) if settled < n else math.nan,
        "steps": n,
        "completed": tr.completed,
    }


def row(tr: Trajectory) -> dict[str, Any]:
    """A result row of the `auv-fmu-eval` schema: the scenario (parameters with the autopilot switches), the
    controller, completed, steps, error and the metrics."""
    m = metrics(tr)
    out = {k: tr.scenario[k] for k in SCENARIO_FIELDS}
    if tr.scenario.get("factors"):  # a drawn vehicle (suites file version 2): as the runtime's rows carry it
        out["factors"] = tr.scenario["factors"]
    if tr.scenario.get("obstacles_in_use") is not None:  # among obstacles, as the runtime's rows carry them
        out["obstacles_in_use"] = tr.scenario["obstacles_in_use"]
    if tr.scenario.get("goal") is not None:
        out["goal"] = tr.scenario["goal"]
    out.update(controller=tr.label, completed=m.pop("completed"), steps=m.pop("steps"), error=tr.error)
    out.update(m)
    if tr.colav is not None:
        out["colav"] = tr.colav
    return out


# ---- suites --------------------------------------------------------------------------------------------------


def _fly_python(
    chosen: list[Controller],
    scenarios: list[dict[str, Any]],
    fmu: str,
    progress: Callable[[int, int], None] | None,
) -> list[dict[str, Any]]:
    rows, total = [], len(chosen) * len(scenarios)
    for c in chosen:
        inst = open_instance(c, fmu)
        try:
            for sc in scenarios:
                rows.append(row(fly(c, sc, fmu, instance=inst)))
                if progress is not None:
                    progress(len(rows), total)
        finally:
            inst.close()
    return rows


def evaluate_suite(
    controllers: list[str | Controller],
    suite: str = "standard",
    split: str = "test",
    conditions: list[str] | None = None,
    limit: int | None = None,
    fmu: str | os.PathLike | None = None,
    backend: str = "runtime",
    threads: int = 1,
    baseline: str | None = None,
    suites_file: str | os.PathLike | None = None,
    progress: Callable[[int, int], None] | None = None,
) -> dict[str, Any]:
    """Every controller on every scenario of `split` (the first `limit` of each condition): the `auv-fmu-eval`
    document `{format, version, suite, split, fmu, controllers, baseline, bootstrap, rows, statistics, backend}`.

    backend "python" flies the runtime's expansion through FMPy with the numpy policies (`threads` is not used);
    "runtime" hands the whole evaluation to `auv-policy-run suite` (on `threads` workers). Either way the
    statistics come from the runtime (per controller and condition, paired against `baseline`, default `pid`).
    """
    if backend not in BACKENDS:
        raise ValueError(f"backend {backend!r}: one of {', '.join(BACKENDS)}")
    fmu = str(find_fmu(fmu))
    chosen = parse_controllers(controllers, fmu)
    labels = [c.label for c in chosen]
    if baseline is not None and baseline not in labels:
        raise SpecError(f"the baseline {baseline!r} is none of the controllers ({', '.join(labels)})")
    if backend == "runtime":
        document = _runtime_suite(chosen, suite, split, conditions, limit, fmu, threads, baseline, suites_file)
    else:
        expansion = suites.expansion(suite, split, conditions, limit, fmu, suites_file)
        model = load_model(fmu)
        for c in chosen:
            c.check_fmu(model.description.guid)
        head = {k: expansion[k] for k in ("suite", "split", "fmu")}
        rows = _fly_python(chosen, expansion["scenarios"], fmu, progress)
        document = {
            "format": suites.EVAL_FORMAT,
            "version": suites.DOCUMENT_VERSION,
            **head,
            "controllers": [c.info() for c in chosen],
            "rows": rows,
        }
        document = suites.statistics(document, baseline)
    document["backend"] = backend
    return document


def _runtime_suite(chosen, suite_name, split, conditions, limit, fmu, threads, baseline, suites_file):
    """`auv-policy-run suite`; agents given as training folders go to it as temporary exported files."""
    with tempfile.TemporaryDirectory(prefix="auv-fmu-policies-") as tmp:
        specs = []
        for i, c in enumerate(chosen):
            if not (c.policies or c.gains or c.avoidance):
                specs.append(PID)
                continue
            parameter_files = [f for f in (c.gains_file, c.avoidance_file) if f]
            files = list(parameter_files)
            policy_files = [f for f in c.files if f not in parameter_files]
            for j, p in enumerate(c.policies):
                f = policy_files[j] if j < len(policy_files) else None
                if f is None or not Path(f).is_file():  # a training folder, or a policy held in memory only
                    f = str(Path(tmp) / f"{i}-{j}.json")
                    Path(f).write_text(json.dumps(p.document))
                files.append(f)
            specs.append(f"{c.label}={'+'.join(files)}")
        document = suites.fly_suite(specs, suite_name, split, conditions, limit, fmu, suites_file, threads, baseline)
    for info, c in zip(document.get("controllers", []), chosen, strict=False):
        info["files"] = [recorded_path(f) for f in c.files]
    return document


# ---- reports -------------------------------------------------------------------------------------------------


def _f(x, fmt: str = "{:.3f}") -> str:
    return "n/a" if x is None or (isinstance(x, float) and not math.isfinite(x)) else fmt.format(x)


def _interval(s: dict[str, Any] | None, signed: bool = False) -> str:
    if not s:
        return ""
    fmt = "{:+.3f}" if signed else "{:.3f}"
    centre = s.get("mean_diff", s.get("mean"))
    return f"{_f(centre, fmt)} [{_f(s.get('ci_low'), fmt)}, {_f(s.get('ci_high'), fmt)}]"


def _pct(x) -> str:
    return "" if x is None else f"{100 * x:.0f}%"


REPORT_HEADER = [
    "controller",
    "condition",
    "n",
    "success",
    "RMS e m, mean [95% CI]",
    "RMS h m, mean [95% CI]",
    "d RMS e vs baseline [95% CI]",
    "win e",
    "d RMS h vs baseline [95% CI]",
    "win h",
    "|mean h| m",
]
# In a markdown table a bare `|` ends the cell.
MARKDOWN_HEADER = [title.replace("|", "\\|") for title in REPORT_HEADER]


def report_rows(document: dict[str, Any]) -> list[list[str]]:
    """The cells of the report table, one line per controller and condition."""
    lines = []
    for g in document.get("statistics", []):
        m, p = g["metrics"], (g.get("paired") or {}).get("metrics", {})
        lines.append(
            [
                g["controller"],
                g["condition"],
                str(g["scenarios"]),
                f"{100 * g['success_rate']:.0f}%",
                _interval(m.get("rms_e")),
                _interval(m.get("rms_h")),
                _interval(p.get("rms_e"), signed=True),
                _pct(p.get("rms_e", {}).get("win_rate")),
                _interval(p.get("rms_h"), signed=True),
                _pct(p.get("rms_h", {}).get("win_rate")),
                _f(m.get("abs_mean_h", {}).get("mean")),
            ]
        )
    return lines


COLAV_HEADER = [
    "controller",
    "condition",
    "n",
    "success [95% CI]",
    "collided [95% CI]",
    "least clearance m, mean (worst)",
    "time to finish s",
    "d success vs baseline [95% CI]",
]


def colav_rows(document: dict[str, Any]) -> list[list[str]]:
    """The cells of the collision-avoidance table: the groups flown among obstacles (the runtime's `colav_table`)."""

    def rate(s: dict[str, Any] | None, signed: bool = False) -> str:
        if not s:
            return ""
        sign = "+" if signed else ""
        centre = s.get("mean_diff", s.get("mean"))
        return f"{100 * centre:{sign}.0f}% [{100 * s['ci_low']:{sign}.0f}, {100 * s['ci_high']:{sign}.0f}]"

    lines = []
    for g in document.get("statistics", []):
        m, p = g["metrics"], (g.get("paired") or {}).get("metrics", {})
        if "success" not in m:
            continue
        finish = m["time_to_finish"]
        lines.append(
            [
                g["controller"],
                g["condition"],
                str(g["scenarios"]),
                rate(m["success"]),
                rate(m["collided"]),
                f"{_f(m['clearance_min']['mean'], '{:.2f}')} ({_f(m['clearance_min']['worst'], '{:.2f}')})",
                _f(finish["mean"], "{:.1f}") if finish["n"] else "-",
                rate(p.get("success"), signed=True),
            ]
        )
    return lines


def markdown(document: dict[str, Any]) -> str:
    """The evaluation as markdown: what was flown, then the table per controller and condition."""
    s = document.get("suite", {})
    b = document.get("bootstrap", {})
    lines = [
        f"Suite `{s.get('name')}` (version {s.get('version')}), split `{document.get('split')}`; "
        f"FMU {document.get('fmu', {}).get('guid')}; backend {document.get('backend', 'runtime')}. "
        f"Means with {100 * b.get('confidence', 0.95):.0f}% percentile-bootstrap intervals "
        f"({b.get('resamples')} resamples, seed {b.get('seed')}); d = controller - baseline "
        f"(`{document.get('baseline')}`) on the same scenarios; win = share of scenarios with the smaller error.",
        "",
    ]
    for c in document.get("controllers", []):
        files = f" ({', '.join(f'`{f}`' for f in c['files'])})" if c.get("files") else ""
        lines.append(f"- `{c['label']}`: {c['description']}{files}")
    lines += ["", "| " + " | ".join(MARKDOWN_HEADER) + " |", "|" + "---|" * len(MARKDOWN_HEADER)]
    lines += ["| " + " | ".join(cells) + " |" for cells in report_rows(document)]
    colav = colav_rows(document)
    if colav:
        lines += [
            "",
            "Among obstacles: success = the path completed within the step cap without a collision; rates with their "
            "intervals.",
            "",
            "| " + " | ".join(COLAV_HEADER) + " |",
            "|" + "---|" * len(COLAV_HEADER),
        ]
        lines += ["| " + " | ".join(cells) + " |" for cells in colav]
    errors = [r for r in document.get("rows", []) if r.get("error")]
    if errors:
        lines += ["", f"{len(errors)} flights ended in an FMU error:", ""]
        lines += [f"- {r['controller']} on {r['scenario']}: {r['error']}" for r in errors]
    return "\n".join(lines) + "\n"


def print_table(document: dict[str, Any]) -> None:
    """The report as a table on the console: rich's (the train extra has it), else plain aligned columns (the bare
    install: the environments, FMPy and the runtime)."""
    try:
        from rich.console import Console
        from rich.table import Table
    except ModuleNotFoundError:
        rows = [list(REPORT_HEADER), *report_rows(document)]
        widths = [max(len(r[i]) for r in rows) for i in range(len(REPORT_HEADER))]
        for r in rows:
            cells = zip(r, widths, strict=True)
            print("  ".join(c.ljust(w) if i < 2 else c.rjust(w) for i, (c, w) in enumerate(cells)))
        return
    s = document.get("suite", {})
    table = Table(title=f"suite {s.get('name')}, split {document.get('split')}, baseline {document.get('baseline')}")
    for i, title in enumerate(REPORT_HEADER):
        table.add_column(title, justify="left" if i < 2 else "right")
    for cells in report_rows(document):
        table.add_row(*cells)
    Console(width=220).print(table)


def write(document: dict[str, Any], json_path: str | Path | None, markdown_path: str | Path | None) -> None:
    """The document as JSON (NaN as null) and/or its markdown report, each written whole or not at all."""
    from auv_fmu_gym.basics.files import save_text

    for path, text in ((json_path, lambda: suites.strict_json(document)), (markdown_path, lambda: markdown(document))):
        if path:
            save_text(path, text())

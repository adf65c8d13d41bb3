"""Controllers in the policy runtime's grammar: `pid` (the FMU's PI surge and PID fin autopilots) or
`LABEL=A.json[+B.json]` (exported agents, each on its own actuators; the autopilots hold the rest, and a gains or
avoidance file in the list sets the autopilots' gains or switches the FMU's avoidance rule on; a potential-field
file flies the second classical avoidance through the autopilots' setpoints). Here A and B may
also be training folders, whose best model is exported in memory.
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from auv_fmu_gym.basics.agents import AVOIDANCE_RESIDUAL, RESIDUALS, SWITCHES, autopilots
from auv_fmu_gym.basics.files import in_tree, recorded_path
from auv_fmu_gym.export.field import SWITCHES as FIELD_SWITCHES
from auv_fmu_gym.export.policy import FORMAT as POLICY_FORMAT
from auv_fmu_gym.export.policy import NumpyPolicy
from auv_fmu_gym.fmu import load_model

PID = "pid"
AUTOPILOT_NAMES = {"n": "PI surge", "delta_r": "PID rudder", "delta_s": "PID elevator"}


class SpecError(ValueError):
    """A controller SPEC that does not parse, load or combine."""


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
    # The adaptation of an auv-fmu-adaptive-pid file in the list (its base gains are `gains`), flown by
    # evaluation/adaptive.py as the runtime flies it.
    adaptive: dict[str, Any] | None = None
    # The potential field of an auv-fmu-potential-field file in the list, flown by evaluation/field.py through the
    # autopilots' setpoints as the runtime flies it.
    potential: dict[str, float] | None = None
    potential_file: str | None = None
    # The rule with a memory of an auv-fmu-detour file, flown by evaluation/detour.py through the setpoints.
    detour: dict[str, float] | None = None
    detour_file: str | None = None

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
        from auv_fmu_gym.export.adaptive import read_adaptive
        from auv_fmu_gym.export.avoidance import read_avoidance
        from auv_fmu_gym.export.detour import read_detour
        from auv_fmu_gym.export.field import read_field
        from auv_fmu_gym.export.gains import read_gains

        label, files = parse_spec(text)
        # the parameter files a controller may fly with, at most one of each: name -> (values, file)
        readers = {
            "avoidance": read_avoidance,
            "potential-field": read_field,
            "detour": read_detour,
            "adaptive PID": read_adaptive,
            "gains": read_gains,
        }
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
        residual = next((p.agent for p in policies if p.agent == AVOIDANCE_RESIDUAL), None)
        if residual is not None and rule_file is None:
            raise SpecError(
                f"controller {label!r}: the {residual} agent corrects the avoidance rule: give the rule's file "
                "beside it (LABEL=colav_classical.json+AGENT.json)"
            )
        adaptive = None
        if "adaptive PID" in found:
            if gains_file is not None:
                raise SpecError(
                    f"controller {label!r}: a gains file beside an adaptive PID file (which carries its base gains)"
                )
            adaptive, gains_file = found["adaptive PID"]
            gains = adaptive["gains"]
        potential, potential_file = found.get("potential-field", (None, None))
        memory, memory_file = found.get("detour", (None, None))
        made = cls(label, policies, files, gains, gains_file, rule, rule_file, adaptive, potential, potential_file)
        made.detour, made.detour_file = memory, memory_file
        flown = [w for w, f in (("the avoidance rule's", rule_file), ("a potential-field file", potential_file),
                                ("a detour file", memory_file)) if f is not None]  # fmt: skip
        if len(flown) > 1:
            raise SpecError(
                f"controller {label!r}: {flown[1]} beside {flown[0]} (two avoidances bend one pair of targets)"
            )
        if potential is not None or memory is not None:
            what = "potential field" if potential is not None else "detour rule"
            driven = [loop for loop in ("rudder", "elevator") if not made.autopilots[f"autopilot.{loop}"]]
            if driven:
                raise SpecError(
                    f"controller {label!r}: the {what} steers through the {driven[0]} autopilot, which an agent drives"
                )
        if adaptive is not None:
            driven = [loop for loop in adaptive["adaptation"] if not made.autopilots[f"autopilot.{loop}"]]
            if driven:
                raise SpecError(
                    f"controller {label!r}: the adaptive PID adapts the {driven[0]} loop, which an agent drives"
                )
        return made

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
            f"{p.agent} {'residual ' if set(p.action_variables) & set(RESIDUALS) else ''}"
            f"{'law' if p.laws is not None else 'agent'}"
            for p in self.policies
        ]
        parts += [AUTOPILOT_NAMES[i] for i, switch in SWITCHES.items() if on[switch]]
        return (
            " + ".join(parts)
            + (" (adaptive gains)" if self.adaptive else " (tuned gains)" if self.gains else "")
            + (" + avoidance rule" if self.avoidance else "")
            + (" + potential field" if self.potential is not None else "")
            + (" + detour rule" if self.detour is not None else "")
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
            **({"field": dict(sorted(self.potential.items()))} if self.potential is not None else {}),
            **({"detour": dict(sorted(self.detour.items()))} if self.detour is not None else {}),
        }

    @property
    def parameters(self) -> dict[str, float | bool]:
        """What the controller sets on the FMU besides the scenario: the autopilot switches, the gains, and the
        avoidance rule switched on with its parameters."""
        rule = {**self.avoidance, "avoidance.enabled": True} if self.avoidance else {}
        steered = self.potential is not None or self.detour is not None
        setpoints = dict.fromkeys(FIELD_SWITCHES, True) if steered else {}
        return {**self.autopilots, **self.gains, **rule, **setpoints}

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
        if not (c.policies or c.gains or c.avoidance or c.potential or c.detour) and c.label != PID:
            raise SpecError(f"controller {c.label!r}: a controller without agents is `pid`")
        if c.policies or c.gains or c.avoidance or c.potential or c.detour:
            _check_label(c.label, c.label)
    if not out:
        raise SpecError("give at least one controller (pid or LABEL=A.json[+B.json])")
    labels = [c.label for c in out]
    for i, label in enumerate(labels):
        if label in labels[:i]:
            raise SpecError(f"two controllers are labelled {label!r}")
    return out

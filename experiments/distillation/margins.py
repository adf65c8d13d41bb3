"""Near the path: the chosen laws linearized, and the stability margins of each loop measured in closed loop.

`python experiments/distillation/margins.py` (after `run.py select`) writes margins.json and margins.md:

- **The linear part.** Each law's gradient at the observation of a vehicle at rest on a straight path at cruise
  (central differences on the formula itself), written as the fin angle per unit of each physical quantity: the
  gains a reader compares with a PID's.
- **Gain margin.** One loop at a time (the rudder or the elevator), its command multiplied by k (a law: k times the
  formula inside the clip; the agent: its network's last layer times k; a PID: its kp, ki and kd times k) while the
  other loop flies unchanged; the largest k in [1, 64] at which the vehicle, started 3 m off a straight path in
  both planes in calm water, still settles (|e| and |h| below SETTLED over the last 40 s of 150 s, and neither fin
  in a limit cycle: its angle's standard deviation over those 40 s below STILL), found by bisection on log k.
- **Delay margin.** The largest transport delay of every actuator command (`actuator.delay`, 0.1 s ticks, at most
  20) at which the same flight still settles.

The margins are measured on the nonlinear closed loop (the FMU), not computed from a linear model: a linearization
would need the vehicle's own Jacobian, which the FMU does not give. The straight path is not a scenario of any
split.
"""

from __future__ import annotations

import copy
import json
import math
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
sys.path.insert(0, str(ROOT / "python"))

from auv_fmu_gym.evaluation.controllers import Controller  # noqa: E402
from auv_fmu_gym.evaluation.flight import fly  # noqa: E402
from auv_fmu_gym.export import law  # noqa: E402
from auv_fmu_gym.export.policy import NumpyPolicy  # noqa: E402

STEPS = 1500
SETTLED = 0.3  # m
# A fin whose angle still varies by this much (standard deviation over the tail, rad) is in a limit cycle: with the
# fins clipped at 30 degrees a loop of too much gain does not diverge, it chatters at a small amplitude of e and h.
STILL = 0.01
TAIL = 400  # steps: the last 40 s
PATH = "0,0,0; 400,0,0"
START = {"start.y": 3.0, "start.z": 3.0, "start.u_r": 1.5}
# The PID-assisted observation's normalization (MODEL.md section 8): quantity, unit, divisor.
QUANTITIES = [
    ("u_r", "m/s", 2.0), ("v_r", "m/s", 0.3), ("w_r", "m/s", 0.3), ("phi", "rad", math.pi),
    ("theta", "rad", math.pi), ("psi", "rad", math.pi), ("p", "rad/s", 1.2), ("q", "rad/s", 0.4),
    ("r", "rad/s", 0.4), ("u~", "m/s", 2.0), ("chi~", "rad", math.pi), ("upsilon~", "rad", math.pi),
    ("e", "m", 25.0), ("h", "m", 25.0), ("n", "1", 1.0), ("other fin", "rad", math.pi / 6),
]  # fmt: skip
LOOPS = {"rudder": ("delta_r", "autopilot.rudder"), "elevator": ("delta_s", "autopilot.elevator")}


def scenario(extra: dict | None = None) -> dict:
    parameters = {"waypoints": PATH, **START, **(extra or {})}
    return {"parameters": parameters, "step": 0.1, "max_steps": STEPS, "condition": "straight", "u_d": 1.5}


def settles(controller: Controller, extra: dict | None = None) -> bool:
    tr = fly(controller, scenario(extra))
    if tr.error is not None or tr.steps < STEPS:
        return False
    calm = all(tr[fin][-TAIL:].std() < STILL for fin in ("rudder", "elevator"))  # no limit cycle of the fins
    return bool(np.abs(tr["e"][-TAIL:]).max() < SETTLED and np.abs(tr["h"][-TAIL:]).max() < SETTLED and calm)


def scaled_policy(p: NumpyPolicy, k: float) -> NumpyPolicy:
    doc = copy.deepcopy(p.document)
    if p.laws is not None:
        doc["laws"] = [f"{k!r} * ({t})" for t in doc["laws"]]
    else:
        last = doc["layers"][-1]
        last["weights"] = [[k * w for w in row] for row in last["weights"]]
        last["bias"] = [k * b for b in last["bias"]]
    return NumpyPolicy(doc)


def scaled(controller: Controller, loop: str, k: float) -> Controller:
    """`controller` with loop `loop`'s command multiplied by k."""
    fin, _ = LOOPS[loop]
    policies = [scaled_policy(p, k) if fin in p.action_variables else p for p in controller.policies]
    gains = dict(controller.gains)
    if not any(fin in p.action_variables for p in controller.policies):  # the loop's PID: its gains times k
        gains = dict(gains or PAPER_GAINS)
        for term in ("kp", "ki", "kd"):
            gains[f"autopilot.{loop}_{term}"] *= k
    return Controller(f"{controller.label}-{loop}-x{k:.3g}", policies, gains=gains)


def gain_margin(controller: Controller, loop: str) -> float:
    """The largest k in [1, 64] at which the loop still settles (bisection on log k, 8 halvings); 1 if it does not
    settle at 1, 64 if it settles there."""
    if not settles(scaled(controller, loop, 1.0)):
        return 1.0
    lo, hi = 0.0, math.log(64.0)
    if settles(scaled(controller, loop, 64.0)):
        return 64.0
    for _ in range(8):
        mid = (lo + hi) / 2
        lo, hi = (mid, hi) if settles(scaled(controller, loop, math.exp(mid))) else (lo, mid)
    return math.exp(lo)


def delay_margin(controller: Controller) -> int:
    """The largest actuator delay in ticks (0..20) at which the flight settles (-1: not even without delay)."""
    last = -1
    for ticks in range(21):
        if not settles(controller, {"actuator.delay": ticks}):
            break
        last = ticks
    return last


def gradient(p: NumpyPolicy, x0: np.ndarray) -> np.ndarray:
    """d(fin angle, rad)/d(observation) of law `p` at x0, by central differences on the formula."""
    (tree,) = p.laws
    g = np.zeros(len(x0))
    for i in range(len(x0)):
        dx = np.zeros(len(x0))
        dx[i] = 1e-6
        g[i] = (law.evaluate(tree, x0 + dx) - law.evaluate(tree, x0 - dx)) / 2e-6
    return g * p.scale[0]


PAPER_GAINS = {  # MODEL.md section 9: the FMU's defaults, the authors' gains
    "autopilot.rudder_kp": 1.8, "autopilot.rudder_ki": 0.01, "autopilot.rudder_kd": 0.035,
    "autopilot.elevator_kp": 3.5, "autopilot.elevator_ki": 0.05, "autopilot.elevator_kd": 0.03,
}  # fmt: skip


def main() -> None:
    laws = [NumpyPolicy.load(ROOT / f) for f in ("policies/law_cross_track.json", "policies/law_vertical_track.json")]
    nets = [NumpyPolicy.load(ROOT / f) for f in ("policies/cross_track.json", "policies/vertical_track.json")]
    tuned = json.loads((ROOT / "policies/pid_tuned.json").read_text())["gains"]
    controllers = {
        "laws": Controller("laws", laws),
        "agents": Controller("agents", nets),
        "pid (paper)": Controller("pid", [], gains=dict(PAPER_GAINS)),
        "pid-tuned": Controller("pid-tuned", [], gains=tuned),
    }
    # the trim: on the path, aligned, at cruise, nothing moving but the surge
    x0 = np.zeros(16)
    x0[0] = 1.5 / 2.0
    x0[14] = 0.6
    out = {"linear": {}, "margins": {}, "settled_below_m": SETTLED, "path": PATH, "start": START}
    for p in laws:
        g = gradient(p, x0)
        out["linear"][p.agent] = {
            f"{q} ({unit})": float(gi / div) for (q, unit, div), gi in zip(QUANTITIES, g, strict=True) if abs(gi) > 1e-9
        }
    for name, c in controllers.items():
        out["margins"][name] = {
            **{f"gain margin, {loop}": round(gain_margin(c, loop), 2) for loop in LOOPS},
            "delay margin (ticks of 0.1 s)": delay_margin(c),
        }
        print(name, out["margins"][name], flush=True)
    (HERE / "margins.json").write_text(json.dumps(out, indent=1) + "\n")
    lines = [
        "# The laws near the path, and every controller's margins",
        "",
        "Written by `margins.py`. The linear part of each chosen law at the trim (on a straight path, aligned, at",
        "cruise): the fin angle in rad per unit of each quantity the law reads.",
        "",
    ]
    for agent, gains in out["linear"].items():
        lines += [f"- **{agent}**: " + ", ".join(f"{v:+.3g} rad per {q}" for q, v in gains.items())]
    lines += [
        "",
        "Margins on a straight path, the vehicle started 3 m off it in both planes, calm water (settled: |e| and",
        f"|h| below {SETTLED} m over the last 40 s of 150 s, and neither fin's angle varying by more than {STILL} rad",
        "there: with the fins clipped at 30 degrees, too much gain shows as a fin limit cycle, not a divergence):",
        "",
        "| controller | gain margin, rudder loop | gain margin, elevator loop | delay margin (0.1 s ticks) |",
        "|---|---|---|---|",
    ]
    for name, m in out["margins"].items():
        lines.append(
            f"| {name} | {m['gain margin, rudder']} | {m['gain margin, elevator']} | "
            f"{m['delay margin (ticks of 0.1 s)']} |"
        )
    (HERE / "margins.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()

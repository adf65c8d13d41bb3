"""The distillation's record as results.md and figures/: the library comparison, the DAgger runs, the fronts
(imitation and closed loop), the chosen laws as mathematics, and the test splits' tables once they were flown.

`python experiments/distillation/report.py` (after run.py's stages; a stage not run yet is left out).
"""

from __future__ import annotations

import gzip
import json
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
sys.path.insert(0, str(ROOT / "python"))

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from auv_fmu_gym.export import law  # noqa: E402

sys.path.insert(0, str(HERE))
from run import FAMILIES  # noqa: E402

FIGURES = HERE / "figures"
# The PID-assisted observation (MODEL.md section 8), each entry divided by its maximum: a bar marks the
# normalized quantity (e.g. \bar e = e / 25 m).
MEANING = [
    (r"\bar u_r", "u_r / 2 m/s"),
    (r"\bar v_r", "v_r / 0.3 m/s"),
    (r"\bar w_r", "w_r / 0.3 m/s"),
    (r"\bar\phi", "roll / pi"),
    (r"\bar\theta", "pitch / pi"),
    (r"\bar\psi", "yaw / pi"),
    (r"\bar p", "roll rate / 1.2 rad/s"),
    (r"\bar q", "pitch rate / 0.4 rad/s"),
    (r"\bar r", "yaw rate / 0.4 rad/s"),
    (r"\bar{\tilde u}", "surge error / 2 m/s"),
    (r"\bar{\tilde\chi}", "course error / pi"),
    (r"\bar{\tilde\upsilon}", "elevation error / pi"),
    (r"\bar e", "cross-track error / 25 m"),
    (r"\bar h", "vertical-track error / 25 m"),
    (r"n", "thrust command"),
    (r"\bar\delta_o", "the other fin's angle / (pi/6)"),
]
SYMBOLS = {f"obs_{a}[{i + 1}]": s for a in ("ct", "vt") for i, (s, _) in enumerate(MEANING)}
SYMBOLS["obs_ct[16]"], SYMBOLS["obs_vt[16]"] = r"\bar\delta_s", r"\bar\delta_r"
CONTROLLERS = ["laws", "agents", "pid", "pid-tuned", "pid-robust"]
UNITS = {"fin_rms": "rad", "fin_variation": "rad, summed over the run"}


def load(name: str):
    path = HERE / name
    if not path.exists():
        return None
    opener = gzip.open if name.endswith(".gz") else open
    with opener(path, "rt") as f:
        return json.loads(f.read())


def library_section(family: str) -> list[str]:
    lib = load(f"library-{family}.json")
    if lib is None:
        return []
    lines = [
        f"### The library: Operon against gplearn ({family})",
        "",
        f"The same data for both (the pair's own flights, {lib['rows']} states drawn from 6 train flights), the same "
        f"function set (+ - * tanh), at most {lib['budget']} nodes, effort 1 (`run.py library`):",
        "",
        "| agent | library | wall time (s) | front (nodes: MSE) | best formula |",
        "|---|---|---|---|---|",
    ]
    for agent, by in lib["agents"].items():
        for name, r in by.items():
            best = min(r["front"], key=lambda c: c["mse"])
            front = ", ".join(f"{c['nodes']}: {c['mse']:.5f}" for c in r["front"])
            lines.append(f"| {agent} | {name} | {r['seconds']} | {front} | `{best['text']}` |")
    return [*lines, ""]


def distill_section(family: str) -> list[str]:
    runs = [r for r in (load(f"distill-{family}-{s}.json") for s in range(5)) if r is not None]
    if not runs:
        return []
    lines = [
        f"### The DAgger runs ({family})",
        "",
        f"Each seed: iteration 0 fits the agents' own flights (3 train scenarios of each of "
        f"{', '.join(FAMILIES[family]['conditions'])}); iterations 1-3 fly the formulas chosen so far on 6 new "
        "train scenarios each and add "
        "the states they visited, labelled by the agents. The MSE is on all states gathered so far (so it grows as "
        "the laws' own, harder states come in).",
        "",
        "| seed | wall time (s) | iteration | flights completed | states | rudder nodes / MSE | elevator nodes / MSE |",
        "|---|---|---|---|---|---|---|",
    ]
    for r in runs:
        for it in r["iterations"]:
            ct, vt = it["chosen"]
            lines.append(
                f"| {r['seed']} | {r['wall_seconds'] if it['iteration'] == 0 else ''} | {it['iteration']} | "
                f"{it['completed']}/{it['flights']} | {it['states'][0]} | {ct['nodes']} / {ct['mse']:.5f} | "
                f"{vt['nodes']} / {vt['mse']:.5f} |"
            )
    FIGURES.mkdir(exist_ok=True)
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.6), sharey=True)
    names = [json.loads((ROOT / f).read_text())["agent"] for f in FAMILIES[family]["agents"]]
    for ax, i, name in zip(axes, (0, 1), names, strict=True):
        for r in runs:
            f = r["fronts"][i]
            ax.step([c["nodes"] for c in f], [c["mse"] for c in f], where="post", marker="o", ms=3,
                    label=f"seed {r['seed']}")  # fmt: skip
        ax.set_title(name)
        ax.set_xlabel("nodes")
        ax.set_yscale("log")
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("imitation MSE (action units)")
    axes[0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(FIGURES / f"imitation_front_{family}.png", dpi=120)
    plt.close(fig)
    return [*lines, "", f"![imitation front](figures/imitation_front_{family}.png)", ""]


def selection_section(family: str) -> list[str]:
    sel = load(f"selection-{family}.json")
    if sel is None:
        return []
    cands = sel["candidates"]
    lines = [
        f"### The choice, on the validation split ({family})",
        "",
        f"Rule: {sel['rule']}. Written {sel['written']} ({sel['wall_seconds']} s), before the test splits were "
        f"flown. The agents' validation means: RMS e {sel['agents']['rms_e']:.3f} m, RMS h "
        f"{sel['agents']['rms_h']:.3f} m ({sel['suite']} suite: {', '.join(sel['conditions'])}, 10 scenarios each).",
        "",
        "| candidate | nodes (rudder, elevator) | RMS e / agents | RMS h / agents | completed |",
        "|---|---|---|---|---|",
    ]
    for c in sorted(cands, key=lambda c: (c["seed"], c["budget"])):
        mark = " **(chosen)**" if c["label"] == sel["chosen"]["label"] else ""
        lines.append(
            f"| {c['label']}{mark} | {c['nodes'][0]}, {c['nodes'][1]} | {c['ratio']['rms_e']:.3f} | "
            f"{c['ratio']['rms_h']:.3f} | {c['completed']:.0%} |"
        )
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.6), sharey=True)
    for ax, m in zip(axes, ("rms_e", "rms_h"), strict=True):
        for seed in sorted({c["seed"] for c in cands}):
            cs = sorted((c for c in cands if c["seed"] == seed and c["completed"] == 1.0), key=lambda c: c["budget"])
            ax.plot([max(c["nodes"]) for c in cs], [c["ratio"][m] for c in cs], marker="o", ms=3, label=f"seed {seed}")
        ax.axhline(1.0, color="k", lw=0.8)
        ax.axhline(1.05, color="k", lw=0.8, ls="--")
        ax.set_title(f"{m.replace('rms_', 'RMS ')} against the agents (validation)")
        ax.set_xlabel("nodes per fin (the larger of the two)")
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("law / agents")
    axes[0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(FIGURES / f"closed_loop_front_{family}.png", dpi=120)
    plt.close(fig)
    lines += ["", f"![closed-loop front](figures/closed_loop_front_{family}.png)", ""]
    lines += [f"### The chosen laws ({family})", ""]
    for path in FAMILIES[family]["laws"]:
        doc = json.loads((ROOT / path).read_text())
        fin = {"delta_r": r"\delta_r", "delta_s": r"\delta_s", "delta_r_residual": r"\Delta\delta_r",
               "delta_s_residual": r"\Delta\delta_s"}[doc["action"]["variables"][0]]  # fmt: skip
        tree = law.parse(doc["laws"][0], doc["observation"]["variables"])
        scale = doc["action"]["scale"][0]
        lines += [
            f"`{path}` ({law.nodes(tree)} nodes): `{doc['laws'][0]}`",
            "",
            "$$" + rf"{fin} = {scale:.4g}\,\operatorname{{clip}}\left({law.latex(tree, SYMBOLS)}, -1, 1\right)" + "$$",
            "",
        ]
    lines += ["where each barred quantity is the observation's own normalization:", ""]
    lines += [f"- ${s}$: {m}" for s, m in MEANING[:15]]
    lines += [r"- $\bar\delta_s$, $\bar\delta_r$: the other fin's angle / (pi/6)"]
    lines += [r"- $\bar\delta_a$: the fin's autopilot command / (pi/6) (a residual agent's 17th)", ""]
    return lines


def paired(rows, c, metric, a, b="agents", rng=None):
    """(mean, low, high, baseline mean) of a - b on the condition's scenarios, paired; 95% bootstrap."""
    x = {r["index"]: r[metric] for r in rows if r["controller"] == a and r["condition"] == c}
    y = {r["index"]: r[metric] for r in rows if r["controller"] == b and r["condition"] == c}
    d = np.array([x[i] - y[i] for i in sorted(x)])
    means = d[rng.integers(0, len(d), (10_000, len(d)))].mean(axis=1)
    lo, hi = np.quantile(means, [0.025, 0.975])
    return d.mean(), lo, hi, np.mean(list(y.values()))


def test_section(family: str) -> list[str]:
    out = []
    rng = np.random.default_rng(0)
    for suite in ("standard", "robust"):
        doc = load(f"test-{suite}-{family}.json.gz")
        if doc is None:
            continue
        rows = doc["rows"]
        conditions = list(dict.fromkeys(r["condition"] for r in rows))
        out += [
            f"### The {suite} suite's test split ({family})",
            "",
            f"Flown once, {doc['flown']} ({doc['wall_seconds']} s, the runtime), after the choice above. Cells: the "
            "mean over the condition's scenarios; then (laws - agents) with its 95% bootstrap interval over the "
            "scenarios, paired, that difference as a share of the agents' mean, and (laws - tuned PID), (laws - robust "
            "PID). The laws and "
            "the agents are one committed file each (the laws the choice among 5 SR seeds): the intervals are over "
            "scenarios.",
            "",
        ]
        head = [*CONTROLLERS, "laws - agents [95%]", "as share of agents", "laws - pid-tuned [95%]",
                "laws - pid-robust [95%]"]  # fmt: skip
        for metric in ("rms_e", "rms_h", "rms_e_steady", "rms_h_steady", "fin_rms", "fin_variation"):
            out += [f"#### {metric} ({UNITS.get(metric, 'm')})", ""]
            out += ["| condition | " + " | ".join(head) + " |", "|---|" + "---|" * len(head)]
            for c in conditions:
                cells = [
                    f"{np.mean([r[metric] for r in rows if r['controller'] == lab and r['condition'] == c]):.3f}"
                    for lab in CONTROLLERS
                ]
                m, lo, hi, base = paired(rows, c, metric, "laws", rng=rng)
                t, tlo, thi, _ = paired(rows, c, metric, "laws", "pid-tuned", rng=rng)
                b, blo, bhi, _ = paired(rows, c, metric, "laws", "pid-robust", rng=rng)
                cells += [f"{m:+.3f} [{lo:+.3f}, {hi:+.3f}]", f"{m / base:+.1%} [{lo / base:+.1%}, {hi / base:+.1%}]",
                          f"{t:+.3f} [{tlo:+.3f}, {thi:+.3f}]", f"{b:+.3f} [{blo:+.3f}, {bhi:+.3f}]"]  # fmt: skip
                out.append(f"| {c} | " + " | ".join(cells) + " |")
            out.append("")
        out += ["#### Completion", "", "| condition | " + " | ".join(CONTROLLERS) + " |"]
        out.append("|---|" + "---|" * len(CONTROLLERS))
        for c in conditions:
            cells = [
                f"{np.mean([r['completed'] for r in rows if r['controller'] == lab and r['condition'] == c]):.0%}"
                for lab in CONTROLLERS
            ]
            out.append(f"| {c} | " + " | ".join(cells) + " |")
        out.append("")
    return out


def flight_figure() -> list[str]:
    """The chosen laws and the agents on the first random-gauss-markov scenario of the VALIDATION split: the track
    errors and the fins."""
    from auv_fmu_gym.evaluation.controllers import Controller
    from auv_fmu_gym.evaluation.flight import fly, scenario_of

    pair = FAMILIES["pair"]
    if not all((ROOT / f).exists() for f in pair["laws"]):
        return []
    scenario = scenario_of("random-gauss-markov", split="validation")
    flown = {
        "laws": fly(Controller.parse("laws=" + "+".join(str(ROOT / f) for f in pair["laws"])), scenario),
        "agents": fly(Controller.parse("agents=" + "+".join(str(ROOT / f) for f in pair["agents"])), scenario),
    }
    fig, axes = plt.subplots(4, 1, figsize=(10, 8), sharex=True)
    for (label, tr), style in zip(flown.items(), ("-", "--"), strict=True):
        for ax, name, unit in zip(axes, ("e", "h", "rudder", "elevator"), ("m", "m", "rad", "rad"), strict=True):
            ax.plot(tr.time, tr[name], style, lw=0.9, label=label)
            ax.set_ylabel(f"{name} ({unit})")
    for ax in axes:
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=8)
    axes[-1].set_xlabel("time (s)")
    axes[0].set_title("validation, random-gauss-markov scenario 0: the 16-node laws and the agents they came from")
    fig.tight_layout()
    FIGURES.mkdir(exist_ok=True)
    fig.savefig(FIGURES / "flight.png", dpi=110)
    plt.close(fig)
    return ["## A flight", "", "![the laws and the agents on one validation scenario](figures/flight.png)", ""]


def main() -> None:
    lines = ["# Issue 45: agents distilled into control laws", "", "Written by `report.py` from run.py's records.", ""]
    for family in FAMILIES:
        lines += [f"## {family}", ""]
        lines += library_section(family) + distill_section(family) + selection_section(family) + test_section(family)
    lines += flight_figure()
    margins = HERE / "margins.md"
    if margins.exists():
        lines += ["## Near the path: the linear part and the margins", "", *margins.read_text().splitlines()[2:]]
    (HERE / "results.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()

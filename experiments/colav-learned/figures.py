"""The figures of experiments/colav-learned (docs/RESULTS.md shows them):

    python experiments/colav-learned/figures.py [--stage validation|test]

- `learning-curves.png` (training logs only): the validation success over the training steps, the median over the
  seeds with the interquartile band; colav-paper on its stage's level and on expert, with the stage boundaries;
  colav-mix on advanced and expert.
- `sonar-avoidance.png` (validation split): the committed agent flying the first advanced validation scenario, the
  sonar's 15 x 15 readings at four moments of its first avoidance (rows from the lowest ray up, columns from port),
  and the trajectory from above with those moments marked.
- `--stage test` (after analyze.py --stage test has recorded the meetings): `success-per-level.png` from
  summary.json, and `scene-NAME.png` for the walls and both dead ends: the spheres and the trajectories of the
  committed agent and the classical rule in 3D (from `auv-policy-run fly --csv`).
"""

from __future__ import annotations

import argparse
import csv
import json
from pathlib import Path

import numpy as np

from auv_fmu_gym.evaluation.plot import colav_scene_figures
from auv_fmu_gym.evaluation.seeds import band

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
OUT = HERE / "figures"
FMU = ROOT / "target" / "fmu" / "auv_fmu.fmu"
AGENT = ROOT / "policies" / "colav.json"
CLASSICAL = ROOT / "policies" / "colav_classical.json"
SCENES = ("horizontal", "vertical", "deadend", "deadend-closed")
STAGES = [300_000, 750_000, 1_350_000, 2_100_000, 3_000_000]


def plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as pyplot

    return pyplot


def runs(method: str) -> list[Path]:
    return sorted((HERE / "training").glob(f"PathColav-{method}-seed*"))


def column_curves(method: str, column: str) -> list[tuple[np.ndarray, np.ndarray]]:
    curves = []
    for run in runs(method):
        with open(run / "validation.csv", newline="") as f:
            rows = list(csv.DictReader(f))
        curves.append(
            (
                np.array([int(r["timesteps"]) for r in rows]),
                np.array([float(r[column]) for r in rows]),
            )
        )
    return curves


def learning_curves() -> Path:
    p = plt()
    fig, axes = p.subplots(1, 2, figsize=(12, 4.2), sharey=True)
    panels = [
        (
            "colav-paper",
            [("success_rate", "expert"), ("level_success_rate", "the stage's level")],
        ),
        ("colav-mix", [("success_rate", "advanced and expert")]),
    ]
    for ax, (method, columns) in zip(axes, panels, strict=True):
        for column, label in columns:
            curves = column_curves(method, column)
            if not curves:
                continue
            b = band(curves)
            ax.plot(b["x"], b["median"], label=f"{label} (median of {len(curves)} seeds)")
            ax.fill_between(b["x"], b["q25"], b["q75"], alpha=0.25)
        if method == "colav-paper":
            for end, name in zip(
                STAGES,
                ("beginner", "intermediate", "proficient", "advanced", "expert"),
                strict=True,
            ):
                ax.axvline(end, color="0.7", lw=0.8)
                ax.text(end, 1.02, name, ha="right", fontsize=7, color="0.4")
        ax.set(title=method, xlabel="training steps", ylim=(0, 1.08))
        ax.legend(loc="lower right", fontsize=8)
    axes[0].set_ylabel("validation success (10 scenarios per level)")
    fig.tight_layout()
    OUT.mkdir(exist_ok=True)
    path = OUT / "learning-curves.png"
    fig.savefig(path, dpi=110)
    return path


def sonar_avoidance() -> Path:
    """The committed agent on the first advanced validation scenario, flown in FMPy with the numpy policy."""
    from auv_fmu_gym import suite
    from auv_fmu_gym.export.policy import NumpyPolicy
    from auv_fmu_gym.fmu import FmuInstance, load_model

    (scenario,) = suite.expand("colav", "validation", conditions=["advanced"], limit=1)
    model = load_model(str(FMU))
    policy = NumpyPolicy.load(AGENT)
    sonar = [f"sonar.closeness[{k}]" for k in range(1, 226)]
    outputs = [*policy.observation_variables, "x", "y", "collision.clearance", *sonar]
    inst = FmuInstance(model, policy.action_variables, outputs, ["path_complete"])
    n_obs = len(policy.observation_variables)
    parameters = {**scenario["parameters"], **policy.document["autopilots"]}
    inst.reset(parameters)
    track, grids, clearance = [], [], []
    for _ in range(int(scenario["max_steps"])):
        inst.inputs[:] = policy.inputs(inst.outputs[:n_obs])
        inst.step(float(scenario["step"]))
        out = inst.outputs
        track.append((out[n_obs], out[n_obs + 1]))
        clearance.append(out[n_obs + 2])
        grids.append(np.array(out[n_obs + 3 :]).reshape(15, 15))
        if inst.bool_outputs[0]:
            break
    inst.close()
    peak = [float(g.max()) for g in grids]
    nearest = int(np.argmax(peak))  # the strongest return of the flight
    first = next(k for k in range(nearest + 1) if peak[k] > 0)
    moments = sorted({first, (first + nearest) // 2, nearest, min(nearest + 50, len(grids) - 1)})
    p = plt()
    fig, axes = p.subplots(1, len(moments) + 1, figsize=(3.3 * (len(moments) + 1), 3.8))
    ax = axes[0]
    xy = np.array(track)
    ax.plot(xy[:, 1], xy[:, 0], lw=1.2, color="tab:blue")
    spheres = np.array([[float(v) for v in s.split(",")] for s in scenario["obstacles_in_use"].split(";")])
    for x, y, _, r in spheres:
        ax.add_patch(p.Circle((y, x), r, color="0.6", alpha=0.5))
    for n, k in enumerate(moments):
        ax.plot(xy[k, 1], xy[k, 0], "o", ms=6, color=f"C{n + 1}")
        ax.annotate(str(n + 1), (xy[k, 1], xy[k, 0]), xytext=(4, 2), textcoords="offset points", fontsize=8)
    ax.set(aspect="equal", xlabel="east m", ylabel="north m", title="from above")
    ax.set_xlim(xy[:, 1].min() - 30, xy[:, 1].max() + 30)
    for n, k in enumerate(moments):
        a = axes[n + 1]
        image = a.imshow(grids[k], origin="lower", vmin=0, vmax=1, cmap="magma", extent=(-70, 70, -70, 70))
        a.set_title(f"{n + 1}: t = {0.1 * (k + 1):.1f} s, clearance {clearance[k]:.1f} m", fontsize=9)
        a.set_xlabel("port - starboard deg")
        if n == 0:
            a.set_ylabel("down - up deg")
    fig.colorbar(image, ax=axes[1:], shrink=0.8, label="closeness 1 - d / 25 m")
    fig.suptitle("The committed agent's sonar over one avoidance (colav validation split, advanced, scenario 0)")
    path = OUT / "sonar-avoidance.png"
    fig.savefig(path, dpi=110)
    return path


def success_per_level() -> Path:
    summary = json.loads((HERE / "summary.json").read_text())
    conditions = ["intermediate", "proficient", "advanced", "expert", *SCENES]
    p = plt()
    fig, ax = p.subplots(figsize=(12, 4))
    names = list(summary["methods"])
    width = 0.8 / len(names)
    for n, name in enumerate(names):
        figures = [summary["methods"][name][c]["success"] for c in conditions]
        means = np.array([f["mean"] for f in figures])
        low = np.array([f["ci_low"] if f["ci_low"] is not None else f["mean"] for f in figures])
        high = np.array([f["ci_high"] if f["ci_high"] is not None else f["mean"] for f in figures])
        x = np.arange(len(conditions)) + (n - (len(names) - 1) / 2) * width
        ax.bar(x, means, width, label=name, yerr=[means - low, high - means], capsize=2)
    ax.set_xticks(np.arange(len(conditions)), conditions, fontsize=8)
    ax.set(ylabel="success on the test split", ylim=(0, 1.05))
    ax.legend(fontsize=8, ncols=len(names))
    ax.set_title("Success per level and fixed scene (seed-level 95% intervals for the learned methods)")
    fig.tight_layout()
    path = OUT / "success-per-level.png"
    fig.savefig(path, dpi=110)
    return path


def scene_figures() -> list[Path]:
    controllers = {
        "classical": (f"classical={CLASSICAL}", "tab:orange", "classical rule"),
        "agent": (f"agent={AGENT}", "tab:blue", "learned (policies/colav.json)"),
    }
    return colav_scene_figures(controllers, SCENES, OUT, FMU)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--stage", choices=["validation", "test"], default="validation")
    args = parser.parse_args()
    made = [learning_curves()]
    if AGENT.is_file():
        made.append(sonar_avoidance())
    if args.stage == "test":
        made += [success_per_level(), *scene_figures()]
    for path in made:
        print(path.relative_to(ROOT))


if __name__ == "__main__":
    main()

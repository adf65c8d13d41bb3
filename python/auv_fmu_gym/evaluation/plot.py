"""The paper's figures as PNG: 3D path and trajectory, velocities, normalized controls, normalized errors,
the episode reward against time steps of a training run, and the distributions of an evaluation document."""

from __future__ import annotations

import csv
import json
import math
import re
from pathlib import Path
from typing import Any

import numpy as np

from auv_fmu_gym.basics.agents import FIN_MAX
from auv_fmu_gym.evaluation.flight import Trajectory


def _pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _save(fig, path: Path) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    _pyplot().close(fig)
    return path


def trajectory_figures(trs: list[Trajectory], out: str | Path, stem: str) -> list[Path]:
    """Four figures for runs of one condition; several controllers are drawn over each other."""
    plt = _pyplot()
    out = Path(out)
    files = []
    wp = np.array(trs[0].path)

    fig = plt.figure(figsize=(8, 6))
    ax = fig.add_subplot(projection="3d")
    ax.plot(wp[:, 0], wp[:, 1], wp[:, 2], "k--o", label="path", markersize=4)
    for tr in trs:
        ax.plot(tr["x"], tr["y"], tr["z"], label=tr.label)
    ax.set_xlabel("north x [m]")
    ax.set_ylabel("east y [m]")
    ax.set_zlabel("down z [m]")
    ax.invert_zaxis()
    ax.legend()
    ax.set_title(f"Path and trajectory ({trs[0].condition})")
    files.append(_save(fig, out / f"{stem}_3d.png"))

    def panels(rows, title, filename, ylabel):
        fig, axes = plt.subplots(len(rows), 1, figsize=(9, 2.0 * len(rows)), sharex=True)
        for ax, (label, signal, reference) in zip(axes, rows, strict=True):
            for tr in trs:
                ax.plot(tr.time, signal(tr), label=tr.label, linewidth=1)
            if reference is not None:
                ax.axhline(reference, color="k", linestyle="--", linewidth=0.8, label="desired")
            ax.set_ylabel(label)
            ax.grid(alpha=0.3)
        axes[0].legend(loc="upper right", fontsize=8)
        axes[0].set_title(f"{title} ({trs[0].condition})")
        axes[-1].set_xlabel("time [s]")
        fig.supylabel(ylabel)
        files.append(_save(fig, out / f"{stem}_{filename}.png"))

    panels(
        [
            ("u_r [m/s]", lambda t: t["u_r"], trs[0].u_d),
            ("v_r [m/s]", lambda t: t["v_r"], None),
            ("w_r [m/s]", lambda t: t["w_r"], None),
        ],
        "Velocities relative to the water",
        "velocities",
        "",
    )
    panels(
        [
            ("n", lambda t: t["n_cmd"], None),
            ("delta_r / 30 deg", lambda t: t["delta_r_cmd"] / FIN_MAX, None),
            ("delta_s / 30 deg", lambda t: t["delta_s_cmd"] / FIN_MAX, None),
        ],
        "Normalized control inputs",
        "controls",
        "",
    )
    panels(
        [
            ("u~ / 2", lambda t: (t.u_d - t["u_r"]) / 2, None),
            ("chi~ / pi", lambda t: _ssa(t["chi_d"] - t["chi"]) / math.pi, None),
            ("upsilon~ / pi", lambda t: _ssa(t["upsilon_d"] - t["upsilon"]) / math.pi, None),
            ("e / 25 m", lambda t: t["e"] / 25, None),
            ("h / 25 m", lambda t: t["h"] / 25, None),
        ],
        "Normalized errors",
        "errors",
        "",
    )
    return files


def _ssa(a):
    return (a + np.pi) % (2 * np.pi) - np.pi


def _monitor_rows(path: Path) -> list[tuple[float, dict[str, str]]]:
    """The episodes of one monitor file of SB3's `Monitor` (a JSON header line with `t_start`, then r, l, t), each
    with its wall-clock end time (t_start + t), by which the files of several env runners merge."""
    with open(path) as f:
        header = f.readline()
        if not header.startswith("#"):
            raise ValueError(f"{path}: not a monitor file (no JSON header line)")
        t_start = float(json.loads(header[1:]).get("t_start", 0.0))
        return [(t_start + float(row["t"]), row) for row in csv.DictReader(f)]


def reward_figure(run: str | Path, out: str | Path) -> Path:
    """Episode reward against time steps from a training folder's monitor.csv (all environments together), or,
    for an RLlib run, from its env runners' monitor/*.monitor.csv merged in time order (as SB3's `load_results`
    merges them)."""
    plt = _pyplot()
    run = Path(run)
    monitor = run / "monitor.csv"
    if monitor.is_file():
        rows = [row for _, row in _monitor_rows(monitor)]
    elif list((run / "monitor").glob("*.monitor.csv")):
        monitor = run / "monitor"
        merged = [entry for path in sorted(monitor.glob("*.monitor.csv")) for entry in _monitor_rows(path)]
        rows = [row for _, row in sorted(merged, key=lambda entry: entry[0])]
    else:
        raise FileNotFoundError(f"no monitor.csv (SB3) or monitor/*.monitor.csv (RLlib) in {run}")
    lengths = np.array([float(r["l"]) for r in rows])
    rewards = np.array([float(r["r"]) for r in rows])
    if not len(rewards):
        raise ValueError(f"{monitor} holds no finished episode")
    steps = np.cumsum(lengths)
    fig, ax = plt.subplots(figsize=(9, 4))
    ax.plot(steps, rewards, ".", alpha=0.3, markersize=3, label="episode")
    window = max(1, len(rewards) // 50)
    if len(rewards) >= window:
        smooth = np.convolve(rewards, np.ones(window) / window, mode="valid")
        ax.plot(steps[window - 1 :], smooth, label=f"mean of {window}")
    ax.set_xlabel("time steps")
    ax.set_ylabel("episode reward")
    ax.set_title(f"Episode reward during training: {run.name}")
    ax.grid(alpha=0.3)
    ax.legend()
    return _save(fig, Path(out) / f"{run.name}_reward.png")


EVAL_METRICS = (("rms_e", "RMS e [m]"), ("rms_h", "RMS h [m]"))


def _values(rows: list[dict[str, Any]], metric: str) -> dict[str, float]:
    """Per scenario, the metric of the rows flown without an FMU error."""
    out = {}
    for r in rows:
        x = r.get(metric)
        if r.get("error") is None and isinstance(x, int | float) and math.isfinite(x):
            out[r["scenario"]] = float(x)
    return out


def _boxes(ax, data: list[list[float]], labels: list[str]) -> None:
    """Box plots with every scenario drawn over them as a point."""
    keep = [(d, label) for d, label in zip(data, labels, strict=True) if d]
    if not keep:
        ax.text(0.5, 0.5, "no scenario", ha="center", va="center", transform=ax.transAxes)
        return
    data, labels = [d for d, _ in keep], [label for _, label in keep]
    ax.boxplot(data, tick_labels=labels, showfliers=False)
    rng = np.random.default_rng(0)
    for i, d in enumerate(data, start=1):
        ax.plot(i + rng.uniform(-0.12, 0.12, len(d)), d, ".", color="k", alpha=0.4, markersize=4)
    ax.grid(alpha=0.3, axis="y")


def eval_figures(document: dict[str, Any], out: str | Path, stem: str = "eval") -> list[Path]:
    """One figure per condition of an `auv-fmu-eval` document: the distribution of RMS e and RMS h over the
    scenarios per controller, and below (when the document has a baseline) the per-scenario differences of each
    other controller against the baseline, with the zero line."""
    plt = _pyplot()
    rows = document.get("rows", [])
    controllers = list(dict.fromkeys(r["controller"] for r in rows))
    conditions = list(dict.fromkeys(r["condition"] for r in rows))
    baseline = document.get("baseline")
    others = [c for c in controllers if c != baseline] if baseline in controllers else []
    files = []
    for condition in conditions:
        of = {c: [r for r in rows if r["controller"] == c and r["condition"] == condition] for c in controllers}
        n_rows = 2 if others else 1
        fig, axes = plt.subplots(n_rows, 2, figsize=(5 + 1.2 * len(controllers), 3.6 * n_rows), squeeze=False)
        n = max(len(v) for v in of.values())
        fig.suptitle(f"{condition}: {n} scenarios ({document.get('split', '')} split)")
        for k, (metric, title) in enumerate(EVAL_METRICS):
            per = {c: _values(of[c], metric) for c in controllers}
            ax = axes[0][k]
            _boxes(ax, [list(per[c].values()) for c in controllers], controllers)
            ax.set_ylabel(title)
            if others:
                base = per[baseline]
                diffs = [[v - base[s] for s, v in per[c].items() if s in base] for c in others]
                ax = axes[1][k]
                _boxes(ax, diffs, others)
                ax.axhline(0.0, color="k", linestyle="--", linewidth=0.8)
                ax.set_ylabel(f"{title.split(' [')[0]} - {baseline} [m]")
                ax.set_title(f"paired against {baseline} (below zero: better)", fontsize=9)
        safe = re.sub(r"[^A-Za-z0-9._-]+", "_", condition)
        files.append(_save(fig, Path(out) / f"{stem}_{safe}.png"))
    if not files:
        raise ValueError("the evaluation document has no rows to draw")
    return files


def seed_band_panel(ax, curves, reference: float, reference_label: str, title: str, ylabel: str) -> None:
    """One panel of validation curves over seeds (`curves`: (timesteps, score) per seed): the median and the
    interquartile band (`seeds.band`) beside a baseline's score on the same scenarios. The first passes can be
    hundreds of times worse, so the y-range is that of the last three quarters of the steps."""
    from auv_fmu_gym.evaluation.seeds import band

    b = band(curves)
    ax.fill_between(b["x"] / 1e6, b["q25"], b["q75"], alpha=0.3, color="tab:blue", label="interquartile")
    ax.plot(b["x"] / 1e6, b["median"], color="tab:blue", label=f"median of {len(curves)} seeds")
    ax.axhline(reference, color="tab:red", linestyle="--", label=reference_label)
    ax.set_title(title, fontsize=9)
    ax.set_xlabel("time steps (millions)")
    ax.set_ylabel(ylabel)
    tail = slice(len(b["x"]) // 4, None)
    low = min(float(b["q25"][tail].min()), reference)
    high = max(float(b["q75"][tail].max()), reference)
    pad = 0.1 * (high - low or 1.0)
    ax.set_ylim(low - pad, high + pad)
    ax.legend(fontsize=7)


def colav_scene_figures(
    controllers: dict[str, tuple[str, str, str]], scenes: tuple[str, ...], out: str | Path, fmu: str | Path
) -> list[Path]:
    """`scene-NAME.png` per fixed colav scene: its spheres, its path and each controller's trajectory in 3D, flown
    by the runtime (`auv-policy-run fly --csv`, the test split's scene). `controllers`: label -> (spec, colour,
    legend)."""
    import io
    import subprocess
    import tempfile

    from auv_fmu_gym import suite
    from auv_fmu_gym.basics.files import read_section

    suites_file = suite.default_suites_file()
    section = read_section(suites_file, suite.SUITES_VERSIONS, "colav", "suite", suite.SuiteError)
    conditions = {c["name"]: c for c in section["conditions"] if c["name"] in scenes}
    command = [str(suite.find_runtime()), "fly", "--fmu", str(fmu), "--suite", "colav", "--suites", str(suites_file)]
    for spec, _, _ in controllers.values():
        command += ["--controller", spec]
    for name in scenes:
        command += ["--condition", name]
    with tempfile.TemporaryDirectory() as tmp:
        trajectories = Path(tmp) / "scenes.csv"
        subprocess.run([*command, "--csv", str(trajectories)], check=True, capture_output=True, text=True)
        text = trajectories.read_text()
    flown: dict[tuple[str, str], list[tuple[float, float, float]]] = {}
    for r in csv.DictReader(io.StringIO(text)):
        flown.setdefault((r["controller"], r["condition"]), []).append((float(r["x"]), float(r["y"]), float(r["z"])))
    plt = _pyplot()
    paths = []
    for name in scenes:
        spheres = np.array([[float(v) for v in s.split(",")] for s in conditions[name]["obstacles"].split(";")])
        fig = plt.figure(figsize=(7, 5.5))
        ax = fig.add_subplot(projection="3d")
        u, v = np.mgrid[0 : 2 * np.pi : 12j, 0 : np.pi : 7j]
        for x, y, z, r in spheres:
            ax.plot_wireframe(
                x + r * np.cos(u) * np.sin(v), y + r * np.sin(u) * np.sin(v), z + r * np.cos(v), color="0.7", lw=0.3
            )
        waypoints = np.array([[float(c) for c in w.split(",")] for w in conditions[name]["waypoints"].split(";")])
        ax.plot(*waypoints.T, "k--", lw=0.8, label="path")
        for label, (_, colour, legend) in controllers.items():
            ax.plot(*np.array(flown[(label, name)]).T, color=colour, lw=1.5, label=legend)
        ax.set(xlabel="north m", ylabel="east m", zlabel="down m", title=f"{name} (colav test split)")
        ax.invert_zaxis()
        ax.legend(fontsize=8)
        paths.append(_save(fig, Path(out) / f"scene-{name}.png"))
    return paths

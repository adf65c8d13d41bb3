"""The paper's experiments at its budgets (`paper` preset, seeds 0-2): learning curves, the paper's claims checked
against each seed, and the agents on the test split.

Usage: python experiments/paper-budget/analyze.py (after run.sh: the runs trained, exported to policies/ and their
logs copied to training/; this script reads only what is committed).

A curve is SB3's `rollout/ep_rew_mean` (the mean return of the last 100 training episodes) against time steps, as
the paper plots it; "saturated" is the first step from which the curve, smoothed over 5 rollouts, stays within
5% of its final level's distance to its minimum; "peak" is the smoothed curve's maximum; a "dip" is the largest
fall of the smoothed curve below its running maximum within a window, as a share of the curve's whole range.
Three seeds give per-seed values, not an interval about the method (`evaluation.seeds.two_level`).
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np

from auv_fmu_gym import suite
from auv_fmu_gym.evaluation import sealed
from auv_fmu_gym.evaluation.seeds import fmt, paired_matrix, read_progress, read_validation, two_level

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
AGENTS = ("PathFollowing", "CrossTrack", "VerticalTrack")
SHORT = {"PathFollowing": "e2e", "CrossTrack": "ct", "VerticalTrack": "vt"}
SEEDS = (0, 1, 2)
CONDITIONS = ["test-path-calm", "test-path-current", "random-calm", "random-gauss-markov", "random-constant-0.5"]
# The claims' rules, fixed before seeds 1 and 2 were trained (seed 0's verdicts in docs/RESULTS.md section 1):
UNLEARN_FALL = 0.10  # end-to-end "unlearns after 10M": peak at or before 12M, final below it by > 10% of the range
DIP_WINDOW = (5e6, 7e6)  # cross-track "dips at 6M": a fall of > 10% of the range within 5-7M
DIP_FALL = 0.10


def policy(agent: str, seed: int) -> Path:
    """Seed 0's files keep the names its first test flight recorded; later seeds carry theirs."""
    return HERE / "policies" / (f"{SHORT[agent]}.json" if seed == 0 else f"{SHORT[agent]}-seed{seed}.json")


def training(agent: str, seed: int) -> Path:
    return HERE / "training" / f"{agent}-paper-seed{seed}"


def smooth(y: np.ndarray, k: int = 5) -> np.ndarray:
    if len(y) < k:
        return y.copy()
    kernel = np.ones(k) / k
    return np.convolve(np.pad(y, (k // 2, k - 1 - k // 2), mode="edge"), kernel, mode="valid")


def largest_fall(x: np.ndarray, s: np.ndarray, window: tuple[float, float]) -> float:
    """The largest fall of `s` below its running maximum at the steps inside `window`, in units of s's range."""
    inside = (x >= window[0]) & (x <= window[1])
    if not inside.any():
        return 0.0
    fall = np.maximum.accumulate(s) - s
    return float(fall[inside].max() / max(float(s.max() - s.min()), 1e-12))


def landmarks(x: np.ndarray, y: np.ndarray) -> dict[str, float | None]:
    s = smooth(y)
    final = float(np.mean(s[-5:]))
    low = float(s.min())
    within = np.abs(s - final) <= 0.05 * max(abs(final - low), 1e-12)
    # The first index from which every later point is within the band.
    tail_ok = np.flip(np.cumprod(np.flip(within)).astype(bool))
    saturated = float(x[np.argmax(tail_ok)]) if tail_ok.any() else None
    peak = int(np.argmax(s))
    after10 = s[x > 10e6]
    span = max(float(s.max() - low), 1e-12)
    return {
        "final": final,
        "peak_step": float(x[peak]),
        "peak": float(s[peak]),
        "min_step": float(x[int(np.argmin(s))]),
        "min": low,
        "saturated_step": saturated,
        "drop_after_peak": float(s[peak] - final),
        "drop_after_peak_share": float((s[peak] - final) / span),
        "dip_5_7M_share": largest_fall(x, s, DIP_WINDOW),
        "mean_after_10M": float(after10.mean()) if after10.size else None,
    }


def figure(curves, validations, out: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    colours = ("tab:blue", "tab:orange", "tab:green")
    fig, axes = plt.subplots(2, 3, figsize=(13, 6.5), sharex="col")
    for j, agent in enumerate(AGENTS):
        for seed, colour in zip(SEEDS, colours, strict=True):
            x, y = curves[(agent, seed)]
            axes[0, j].plot(x / 1e6, y, color=colour, linewidth=0.4, alpha=0.35)
            axes[0, j].plot(x / 1e6, smooth(y), color=colour, linewidth=1.4, label=f"seed {seed} (smoothed)")
            vx, vy = validations[(agent, seed)]
            axes[1, j].plot(vx / 1e6, vy, "o-", color=colour, markersize=2, linewidth=0.8, label=f"seed {seed}")
        axes[0, j].set_title(f"{agent} (paper preset, {len(SEEDS)} seeds)")
        axes[0, j].set_ylabel("episode reward (ep_rew_mean)")
        axes[0, j].legend(fontsize=7)
        axes[1, j].set_ylabel("validation score (own return)")
        axes[1, j].set_xlabel("time steps (millions)")
        axes[1, j].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def millions(step: float | None) -> str:
    return "-" if step is None else f"{step / 1e6:.1f}M"


def claims(marks: dict, levels: dict) -> list[str]:
    """The paper's claims, one row each, with every seed's value and verdict."""

    def per_seed(cell) -> str:
        return "; ".join(f"s{k}: {cell(k)}" for k in SEEDS)

    def e2e(k: int) -> str:
        m = marks[("PathFollowing", k)]
        unlearns = m["peak_step"] <= 12e6 and m["drop_after_peak_share"] > UNLEARN_FALL
        verdict = "yes" if unlearns else "no"
        return f"peak {millions(m['peak_step'])}, fall after it {m['drop_after_peak_share']:.0%} ({verdict})"

    def ct(k: int) -> str:
        m = marks[("CrossTrack", k)]
        dips = m["dip_5_7M_share"] > DIP_FALL
        verdict = "dip" if dips else "no dip"
        return f"fall in 5-7M {m['dip_5_7M_share']:.0%} ({verdict}), saturated {millions(m['saturated_step'])}"

    def vt(k: int) -> str:
        return f"saturated {millions(marks[('VerticalTrack', k)]['saturated_step'])}"

    def cut(k: int) -> str:
        e = marks[("PathFollowing", k)]["saturated_step"]
        a = [marks[(x, k)]["saturated_step"] for x in ("CrossTrack", "VerticalTrack")]
        if e is None or any(v is None for v in a):
            return "not saturated"
        share = 1 - max(a) / e
        return f"{share:.0%} less ({'yes' if share >= 0.66 else 'no'})"

    def pair(k: int) -> str:
        calm, cur = levels[(f"pair-s{k}", "test-path-calm")], levels[(f"pair-s{k}", "test-path-current")]
        offset = cur["mean_h"]["mean"]
        return f"RMS h {calm['rms_h']['mean']:.3f} calm, {cur['rms_h']['mean']:.3f} current (mean h {offset:+.2f})"

    pid_calm, pid_cur = levels[("pid", "test-path-calm")], levels[("pid", "test-path-current")]
    return [
        "| claim | per seed |",
        "|---|---|",
        f"| end-to-end PPO peaks near 8M steps and unlearns after 10M | {per_seed(e2e)} |",
        f"| the cross-track agent dips at 6M and saturates at 10M | {per_seed(ct)} |",
        f"| the vertical-track agent saturates near 5M | {per_seed(vt)} |",
        f"| PID assistance cuts the learning time by at least 66% | {per_seed(cut)} |",
        "| the combined agents follow the test path very well; under the current a slight vertical offset (PID: "
        f"RMS h {pid_calm['rms_h']['mean']:.3f} calm, {pid_cur['rms_h']['mean']:.3f} current) | {per_seed(pair)} |",
    ]


def main() -> None:
    curves = {(a, k): read_progress(training(a, k)) for a in AGENTS for k in SEEDS}
    validations = {(a, k): read_validation(training(a, k)) for a in AGENTS for k in SEEDS}
    runs = {(a, k): json.loads((training(a, k) / "run.json").read_text()) for a in AGENTS for k in SEEDS}
    marks = {key: landmarks(*curves[key]) for key in curves}
    figure(curves, validations, HERE / "learning_curves.png")

    controllers = ["pid"]
    for k in SEEDS:
        e2e, ct, vt = (policy(a, k) for a in AGENTS)
        controllers += [f"e2e-s{k}={e2e}", f"pair-s{k}={ct}+{vt}", f"ct-s{k}={ct}", f"vt-s{k}={vt}"]
    sealed.meet(HERE, f"paper-budget agents, seeds {SEEDS[0]}-{SEEDS[-1]}", controllers[1:], sealed.CHECKPOINTS)
    document = suite.fly_suite(controllers, split="test", conditions=CONDITIONS, threads=2, baseline="pid")
    (HERE / "statistics.json").write_text(suite.strict_json({k: v for k, v in document.items() if k != "rows"}))
    levels = {(g["controller"], g["condition"]): g["metrics"] for g in document["statistics"]}
    rows = document["rows"]

    lines = [f"# The paper's budgets, seeds {', '.join(map(str, SEEDS))} (generated by analyze.py)", ""]
    lines += ["## Training", ""]
    lines += ["| agent | seed | steps | wall s | steps/s | best validation at | peak at | minimum at | saturated at |"]
    lines += ["|---|---|---|---|---|---|---|---|---|"]
    for a in AGENTS:
        for k in SEEDS:
            r, m = runs[(a, k)], marks[(a, k)]
            best = r.get("validation", {}).get("best_timesteps") or 0
            lines.append(
                f"| {a} | {k} | {r['timesteps']} | {r['wall_seconds']:.0f} | {r['fps']:.0f} | {best / 1e6:.2f}M "
                f"| {millions(m['peak_step'])} ({m['peak']:.1f}) | {millions(m['min_step'])} ({m['min']:.1f}) "
                f"| {millions(m['saturated_step'])} |"
            )
    lines += ["", "## The paper's claims, seed by seed", "", *claims(marks, levels)]
    lines += ["", "## Test split: IQM over the scenarios of (agent - PID), per seed (m)", ""]
    lines += [
        "| agent | condition | d RMS e (per seed) | d RMS h (per seed) | completed (per seed) |",
        "|---|---|---|---|---|",
    ]
    summary: dict = {"landmarks": {f"{a}/seed{k}": m for (a, k), m in marks.items()}, "paired": {}}
    for short in ("e2e", "pair", "ct", "vt"):
        labels = [f"{short}-s{k}" for k in SEEDS]
        for cond in CONDITIONS:
            figures = {m: two_level(paired_matrix(rows, labels, "pid", cond, m)) for m in ("rms_e", "rms_h")}
            summary["paired"][f"{short}/{cond}"] = figures
            done = ", ".join(
                f"{sum(r['controller'] == c and r['condition'] == cond and r.get('error') is None for r in rows)}"
                for c in labels
            )
            lines.append(f"| {short} | {cond} | {fmt(figures['rms_e'])} | {fmt(figures['rms_h'])} | {done} |")
    lines += ["", "## Levels on the test split: mean RMS e, RMS h (m)", ""]
    lines += ["| controller | " + " | ".join(CONDITIONS) + " |", "|---" * (1 + len(CONDITIONS)) + "|"]
    for label in controllers:
        name = label.split("=")[0]
        cells = [
            f"{levels[(name, c)]['rms_e']['mean']:.3f}, {levels[(name, c)]['rms_h']['mean']:.3f}" for c in CONDITIONS
        ]
        lines.append(f"| {name} | " + " | ".join(cells) + " |")
    (HERE / "landmarks.json").write_text(json.dumps(summary["landmarks"], indent=1) + "\n")
    (HERE / "summary.json").write_text(json.dumps(summary, indent=1) + "\n")
    text = "\n".join(lines) + "\n"
    (HERE / "results.md").write_text(text)
    print(text)


if __name__ == "__main__":
    sys.exit(main())

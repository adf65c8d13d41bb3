"""Issue 14: RLlib's PPO against SB3's on the same preset (`metres`, the cross-track agent, 1M steps, seeds 0-4).

Usage: python experiments/rllib-vs-sb3/analyze.py --sweep runs/sweeps/ct-rllib --sweep runs/sweeps/ct-rllib-seeds-3-4
(after run.sh's sweeps).

1. The RLlib trials' best checkpoints (chosen by each run on the validation split, as SB3's were) exported to
   policies/ct-rllib-seedK.json; the SB3 agents of experiments/metres-pairs (ct-seedK.json, K = 0-4, exported for
   an earlier GUID of the same vehicle) copied to policies/ct-sb3-seedK.json and restamped to the current FMU.
2. The test split (random-calm, random-gauss-markov, random-constant-0.5; 100 random 12-waypoint paths each) and the
   test path, every agent on the rudder with the PID elevator, beside the PID.
3. Per backend the interquartile mean over (seed, scenario) of (agent - PID) with rliable's stratified bootstrap
   95% interval; per agent the paired mean difference against the PID with the runtime's interval; training wall
   time and throughput from the runs.
"""

from __future__ import annotations

import argparse
import json
import shutil
import subprocess
from pathlib import Path

import numpy as np

from auv_fmu_gym import suite
from auv_fmu_gym.evaluation import sealed
from auv_fmu_gym.evaluation.seeds import fmt, iqm, paired_matrix, write_report

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
SEEDS = (0, 1, 2, 3, 4)
CONDITIONS = ["test-path-calm", "test-path-current", "random-calm", "random-gauss-markov", "random-constant-0.5"]
RANDOM = ["random-calm", "random-gauss-markov", "random-constant-0.5"]
METRICS = ("rms_e", "fin_rms")
GYM = ROOT / ".venv/bin/auv-fmu-gym"
EVIDENCE = (
    "2026-12-15, issue 14: the committed cross-track agent (policies/cross_track.json, the same network as "
    "experiments/metres-pairs ct-seed0) was restamped across the same GUID changes after auv-policy-run suite "
    "--split test gave all rows JSON-equal on the old and the new FMU; these files read the same variables"
)


def export_rllib(sweeps: list[Path]) -> dict[int, dict]:
    """policies/ct-rllib-seedK.json from each completed trial's best checkpoint; seed -> the trial's run.json."""
    runs = {}
    for row in [r for sweep in sweeps for r in json.loads((sweep / "summary.json").read_text())]:
        if row["status"] != "completed":
            raise SystemExit(f"trial {row['trial']} did not complete: {row['status']}")
        seed = int(row["params"]["seed"])
        folder = Path(row["folder"])
        target = HERE / "policies" / f"ct-rllib-seed{seed}.json"
        subprocess.run([str(GYM), "export", str(folder), str(target)], check=True, stdout=subprocess.DEVNULL)
        runs[seed] = json.loads((folder / "run.json").read_text())
        copy = HERE / "training" / f"CrossTrack-metres-rllib-seed{seed}"
        copy.mkdir(parents=True, exist_ok=True)
        for name in ("run.json", "validation.csv", "progress.csv"):
            shutil.copy(folder / name, copy / name)
    return runs


def copy_sb3() -> dict[int, dict]:
    runs = {}
    for seed in SEEDS:
        source = ROOT / "experiments/metres-pairs/policies" / f"ct-seed{seed}.json"
        target = HERE / "policies" / f"ct-sb3-seed{seed}.json"
        shutil.copy(source, target)
        subprocess.run(
            [str(GYM), "restamp", str(target), "--evidence", EVIDENCE], check=True, stdout=subprocess.DEVNULL
        )
        runs[seed] = json.loads(
            (ROOT / "experiments/metres-pairs/training" / f"CrossTrack-metres-seed{seed}" / "run.json").read_text()
        )
    return runs


def backend_difference(a: np.ndarray, b: np.ndarray, reps: int = 5000, seed: int = 0) -> dict[str, float]:
    """mean(a) - mean(b) of two (seeds, scenarios) matrices on the same scenarios, with the 95% percentile interval
    of a bootstrap that resamples each backend's seeds and then the scenarios (so that 3 seeds count as 3)."""
    rng = np.random.default_rng(seed)
    n = a.shape[1]
    draws = np.empty(reps)
    for i in range(reps):
        sa = rng.integers(0, a.shape[0], a.shape[0])
        sb = rng.integers(0, b.shape[0], b.shape[0])
        sc = rng.integers(0, n, n)
        draws[i] = a[sa][:, sc].mean() - b[sb][:, sc].mean()
    low, high = np.percentile(draws, [2.5, 97.5])
    # "iqm" is the key seeds.fmt reads; here it holds the plain mean difference
    return {"iqm": float(a.mean() - b.mean()), "ci_low": float(low), "ci_high": float(high), "tasks": int(n)}


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--sweep", type=Path, action="append", required=True, help="a sweep's folder (repeatable)")
    args = p.parse_args()
    (HERE / "policies").mkdir(exist_ok=True)
    rllib_runs, sb3_runs = export_rllib(args.sweep), copy_sb3()
    labels = {b: [f"{b}-{k}" for k in SEEDS] for b in ("sb3", "rllib")}
    specs = ["pid"] + [f"{b}-{k}=" + str(HERE / "policies" / f"ct-{b}-seed{k}.json") for b in labels for k in SEEDS]
    sealed.meet(HERE, "RLlib and SB3 metres cross-track agents", specs[1:], sealed.CHECKPOINTS)
    document = suite.fly_suite(specs, split="test", conditions=CONDITIONS, threads=2)
    rows = document["rows"]
    (HERE / "statistics.json").write_text(suite.strict_json({k: v for k, v in document.items() if k != "rows"}))
    groups = {(g["controller"], g["condition"]): g for g in document["statistics"]}

    report = [
        "# RLlib's PPO against SB3's: the cross-track agent, `metres` preset, 1M steps, seeds 0-4 (analyze.py)",
        "",
        "Each run chose its best checkpoint on the validation split; everything below is the test split.",
        "",
        "## Training",
        "",
        "| backend | seed | steps | wall s | env steps/s | best validation score | at step |",
        "|---|---|---|---|---|---|---|",
    ]
    for backend, runs in (("sb3", sb3_runs), ("rllib", rllib_runs)):
        for k in SEEDS:
            r = runs[k]
            v = r["validation"]
            report.append(
                f"| {backend} | {k} | {r['timesteps']} | {r['wall_seconds']} | {r['fps']} | "
                f"{r['validation_score']:.4f} | {v['best_timesteps']} |"
            )

    def cell(g, metric):
        d = g["paired"]["metrics"][metric]
        return f"{d['mean_diff']:+.3f} [{d['ci_low']:+.3f}, {d['ci_high']:+.3f}]"

    report += [
        "",
        "## Each agent minus the PID on the same scenarios, mean [95% interval over the scenarios]",
        "",
        "| agent | condition | completed | RMS e m | d RMS e vs PID m | d fin RMS rad |",
        "|---|---|---|---|---|---|",
    ]
    for label in ["pid", *labels["sb3"], *labels["rllib"]]:
        for cond in CONDITIONS:
            g = groups[(label, cond)]
            diffs = "| " if label == "pid" else f"{cell(g, 'rms_e')} | {cell(g, 'fin_rms')}"
            report.append(
                f"| {label} | {cond} | {g['completed']}/{g['scenarios']} | {g['metrics']['rms_e']['mean']:.3f} | "
                f"{diffs} |"
            )
    report += [
        "",
        "## Across seeds: interquartile mean of (agent - PID) over (seed, scenario), rliable's stratified bootstrap",
        "95% interval",
        "",
        "| backend | seeds | condition | d RMS e m | d fin RMS rad |",
        "|---|---|---|---|---|",
    ]
    summary = {}
    for backend, names in labels.items():
        for cond in RANDOM:
            figures = {m: iqm(paired_matrix(rows, names, "pid", cond, m)) for m in METRICS}
            summary[f"{backend}/pid/{cond}"] = figures
            report.append(
                f"| {backend} | {len(names)} | {cond} | " + " | ".join(fmt(figures[m]) for m in METRICS) + " |"
            )
    report += [
        "",
        "## RLlib minus SB3: mean over seeds and scenarios, 95% interval of a two-level bootstrap (seeds within each",
        "backend, then scenarios)",
        "",
        "| condition | d RMS e m | d fin RMS rad |",
        "|---|---|---|",
    ]
    for cond in RANDOM:
        figures = {}
        for m in METRICS:
            # (agent - PID) per seed and scenario; the PID cancels in the difference of the two backends
            a = paired_matrix(rows, labels["rllib"], "pid", cond, m)
            b = paired_matrix(rows, labels["sb3"], "pid", cond, m)
            figures[m] = backend_difference(a, b)
        summary[f"rllib/sb3/{cond}"] = figures
        report.append(f"| {cond} | " + " | ".join(fmt(figures[m]) for m in METRICS) + " |")
    summary["wall_seconds"] = {
        b: float(np.mean([r["wall_seconds"] for r in runs.values()]))
        for b, runs in (("sb3", sb3_runs), ("rllib", rllib_runs))
    }
    print(write_report(HERE, report, summary, "summary.json"))


if __name__ == "__main__":
    main()

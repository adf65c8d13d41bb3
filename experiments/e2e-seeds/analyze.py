"""The end-to-end agent over five seeds (`fast` preset, 3M steps each) against the PID and the tuned PID.

Usage: python experiments/e2e-seeds/analyze.py (after `auv-fmu-gym train e2e --preset fast --seeds 0-4`).
Per method (the five seeds) the interquartile mean of the paired differences over (seed, scenario) on the test
split, with rliable's stratified-bootstrap 95% interval.
"""

from __future__ import annotations

from pathlib import Path

from auv_fmu_gym import suite
from auv_fmu_gym.cli import main as cli
from auv_fmu_gym.evaluation import sealed
from auv_fmu_gym.evaluation.seeds import fmt, iqm, paired_matrix, write_report

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
SEEDS = range(5)
CONDITIONS = ["random-calm", "random-gauss-markov", "random-constant-0.5"]
METRICS = ("rms_e", "rms_h", "fin_rms")


def main() -> None:
    (HERE / "policies").mkdir(exist_ok=True)
    controllers, labels = ["pid", f"pid-tuned={ROOT / 'policies/pid_tuned.json'}"], []
    for k in SEEDS:
        out = HERE / "policies" / f"e2e-seed{k}.json"
        if not out.is_file() and cli(["export", str(ROOT / f"runs/PathFollowing-fast-seed{k}"), str(out)]) != 0:
            raise SystemExit(f"export of seed {k} failed")
        controllers.append(f"e2e{k}={out}")
        labels.append(f"e2e{k}")
    sealed.meet(HERE, "e2e fast seeds", controllers[2:], sealed.CHECKPOINTS)  # not the baselines
    document = suite.fly_suite(controllers, split="test", conditions=CONDITIONS, threads=2, baseline="pid")
    rows = document["rows"]
    lines = [
        "| baseline | condition | seeds x scenarios | d RMS e m | d RMS h m | d fin RMS |",
        "|---|---|---|---|---|---|",
    ]
    summary = {}
    for base in ("pid", "pid-tuned"):
        for cond in CONDITIONS:
            figures = {m: iqm(paired_matrix(rows, labels, base, cond, m)) for m in METRICS}
            summary[f"{base}/{cond}"] = figures
            n = f"{figures['rms_e']['runs']} x {figures['rms_e']['tasks']}"
            lines.append(f"| {base} | {cond} | {n} | " + " | ".join(fmt(figures[m]) for m in METRICS) + " |")
    per_seed = ["", "| seed | condition | d RMS e vs PID | d RMS h vs PID |", "|---|---|---|---|"]
    for g in document["statistics"]:
        if g["controller"] in labels:
            p = g["paired"]["metrics"]
            cells = " | ".join(
                f"{p[m]['mean_diff']:+.3f} [{p[m]['ci_low']:+.3f}, {p[m]['ci_high']:+.3f}]" for m in ("rms_e", "rms_h")
            )
            per_seed.append(f"| {g['controller']} | {g['condition']} | {cells} |")
    text = write_report(HERE, lines + per_seed, summary, "seeds.json")
    print(text)


if __name__ == "__main__":
    main()

"""Issue 43, "policies that can adapt", the pair: cross-track and vertical-track agents trained on operational
mismatch, with and without a history, against the classical controllers, the adaptive ones among them.

Usage: python experiments/adaptive-pair/analyze.py --stage validation|test (after run.sh).

1. `--stage validation` (the validation split only): for each method (`pair`, the feed-forward agents of
   `metres-operational` and `metres-gaussian-operational`; `pair-history`, the same presets with 0.8 s of history),
   the seed whose pair (seed k's cross-track agent with seed k's vertical-track agent, fixed before any flight) has
   the lowest mean RMS e + RMS h over the robust suite's validation scenarios of the nominal and the five severe
   operational conditions, every scenario completed (`sealed.choose`, the rule of every selection here, and of
   experiments/operational-adaptation's), and the best method. Every seed of every method is reported in the test
   stage.
2. `--stage test` (once the choice is fixed): each method's meeting with the test split recorded
   (test-flights.json), then the test split's nominal and severe conditions flown by the robust-tuned PID, the
   operational-tuned PID, both adaptive PIDs (policies/pid_adaptive.json, and pid_adaptive_fin.json with its fin
   use counted) and every seed of both methods. Per method and condition, the IQM over (seed, scenario) of
   (controller - baseline) with the two-level bootstrap 95% interval (`evaluation.seeds.two_level`). The target
   (issue 43): against the robust-tuned PID the RMS e and RMS h intervals below 0 on every severe condition, at most
   +0.005 m on the nominal vehicle, and below an adaptive PID's (both metrics) on at least half of the severe
   conditions; judged here against each adaptive PID, and met only when it holds against both.
"""

from __future__ import annotations

from pathlib import Path

from auv_fmu_gym.evaluation import sealed
from auv_fmu_gym.evaluation.seeds import levels_table, method_table, write_report

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
POLICIES = HERE / "policies"
SEEDS = range(5)
# method -> (cross-track preset, vertical-track preset)
METHODS = {
    "pair": ("metres-operational", "metres-gaussian-operational"),
    "pair-history": ("metres-operational-history", "metres-gaussian-operational-history"),
}
SEVERE = ["payload-severe", "fouling-severe", "fin-damage-severe", "thruster-loss-severe", "combined-severe"]
CONDITIONS = ["nominal", *SEVERE]
BASELINES = {
    "pid-robust": f"pid-robust={ROOT / 'policies' / 'pid_robust.json'}",
    "pid-operational": f"pid-operational={ROOT / 'policies' / 'pid_operational.json'}",
    "pid-adaptive": f"pid-adaptive={ROOT / 'policies' / 'pid_adaptive.json'}",
    "pid-adaptive-fin": f"pid-adaptive-fin={ROOT / 'policies' / 'pid_adaptive_fin.json'}",
}
ADAPTIVE = ("pid-adaptive", "pid-adaptive-fin")
METRICS = ("rms_e", "rms_h", "rms_e_steady", "rms_h_steady", "fin_rms")


def methods() -> dict[str, list[tuple[str, str]]]:
    """method -> [(label, controller spec)] for every seed whose two files exist."""
    out: dict[str, list[tuple[str, str]]] = {}
    for method, (ct_preset, vt_preset) in METHODS.items():
        for k in SEEDS:
            ct = POLICIES / f"CrossTrack-{ct_preset}-seed{k}.json"
            vt = POLICIES / f"VerticalTrack-{vt_preset}-seed{k}.json"
            if ct.is_file() and vt.is_file():
                out.setdefault(method, []).append((f"{method}-s{k}", f"{method}-s{k}={ct}+{vt}"))
    return out


def choose(out: Path) -> None:
    """Stage 1: the best seed of each method, then the best method, on the validation split only."""
    sealed.choose_methods(out, methods(), CONDITIONS, suite_name="robust")


def target(got: dict, severe: list[str]) -> dict:
    """Issue 43's target for one method's figures ({"CONDITION/BASELINE": {metric: two_level}})."""

    def below(condition: str, baseline: str, bound: float = 0.0) -> bool:
        return all(got[f"{condition}/{baseline}"][m]["ci_high"] < bound for m in ("rms_e", "rms_h"))

    out = {
        "below_robust_pid_on_every_severe": all(below(c, "pid-robust") for c in severe),
        "nominal_within_0.005": all(got["nominal/pid-robust"][m]["ci_high"] <= 0.005 for m in ("rms_e", "rms_h")),
    }
    for baseline in ADAPTIVE:
        out[f"severe_conditions_below_{baseline}"] = sum(below(c, baseline) for c in severe)
    out["met"] = (
        out["below_robust_pid_on_every_severe"]
        and out["nominal_within_0.005"]
        and all(out[f"severe_conditions_below_{b}"] * 2 >= len(severe) for b in ADAPTIVE)
    )
    return out


def main(out: Path) -> None:
    """Stage 2: the test split, once per method."""
    choice, selection = sealed.chosen(out)
    all_methods = methods()
    document, seconds = sealed.fly_methods(
        out, all_methods, list(BASELINES.values()), "robust", CONDITIONS, baseline="pid-robust"
    )
    rows = document["rows"]
    labels = {m: [label for label, _ in c] for m, c in all_methods.items()}
    table, figures = method_table(rows, labels, list(BASELINES), CONDITIONS, METRICS)
    summary: dict = {"seconds": seconds, "best": choice["best"], "methods": figures, "target": {}}
    for method, got in figures.items():
        summary["target"][method] = target(got, SEVERE)
    lines = [
        "# Adaptive pair: PID-assisted pairs trained on operational mismatch, with and without a history (analyze.py)",
        "",
        "## Choice (validation split only)",
        "",
        selection,
        "",
        f"## Test split ({len(rows)} rows, {seconds:.0f} s on 2 threads), each method once",
        "",
        "IQM over (seed, scenario) of controller - baseline, two-level bootstrap 95% (seeds, then scenarios).",
        "",
        *table,
        "",
        "## Target",
        "",
        "| method | below the robust PID (every severe) | nominal within +0.005 | "
        + " | ".join(f"severe conditions below {b}" for b in ADAPTIVE)
        + " | met |",
        "|---" * (4 + len(ADAPTIVE)) + "|",
    ]
    for method, t in summary["target"].items():
        lines.append(
            f"| {method} | {t['below_robust_pid_on_every_severe']} | {t['nominal_within_0.005']} | "
            + " | ".join(f"{t[f'severe_conditions_below_{b}']} of {len(SEVERE)}" for b in ADAPTIVE)
            + f" | {t['met']} |"
        )
    lines += ["", "## Levels: mean RMS e, RMS h (m) and fin RMS per controller and condition", ""]
    everyone = [*BASELINES, *(label for c in all_methods.values() for label, _ in c)]
    lines += levels_table(document["statistics"], everyone, CONDITIONS, ("rms_e", "rms_h", "fin_rms"))
    print(write_report(out, lines, summary, "summary.json"))


if __name__ == "__main__":
    sealed.stages(__doc__.splitlines()[0], HERE, choose, main)

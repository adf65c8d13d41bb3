"""Issue 43, "policies that can adapt": residual agents with and without a history on operational mismatch.

Usage: python experiments/operational-adaptation/analyze.py --stage validation|test (after run.sh).

1. `--stage validation` (the validation split only): for each method (`residual-operational`, feed-forward;
   `residual-operational-history`, the same with 0.8 s of history), the seed whose controller (the residual agents
   on the operational-tuned PID) has the lowest mean RMS e + RMS h over the robust suite's validation scenarios of
   the nominal and the five severe operational conditions (every scenario completed; `sealed.choose`), and the
   best method. Every seed of every method is reported in the test stage.
2. `--stage test` (once the choice is fixed): each method's meeting with the test split recorded
   (test-flights.json), then the test split's nominal and severe conditions flown by the robust-tuned PID, the
   operational-tuned PID, the adaptive PID (policies/pid_adaptive.json) and every seed of both methods. Per method
   and condition, the IQM over (seed, scenario) of (controller - baseline) with the two-level bootstrap 95%
   interval (seeds, then scenarios; `evaluation.seeds.two_level`), against each classical baseline. The target
   (issue 43): against the robust-tuned PID the RMS e and RMS h intervals below 0 on every severe condition, at most
   +0.005 m on the nominal vehicle, and below the adaptive PID's on at least half of the severe conditions.
"""

from __future__ import annotations

from pathlib import Path

from auv_fmu_gym.evaluation import sealed
from auv_fmu_gym.evaluation.seeds import levels_table, method_table, write_report

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
POLICIES = HERE / "policies"
GAINS = ROOT / "policies" / "pid_operational.json"
SEEDS = range(5)
METHODS = {"feed-forward": "residual-operational", "history": "residual-operational-history"}
SEVERE = ["payload-severe", "fouling-severe", "fin-damage-severe", "thruster-loss-severe", "combined-severe"]
CONDITIONS = ["nominal", *SEVERE]
BASELINES = {
    "pid-robust": f"pid-robust={ROOT / 'policies' / 'pid_robust.json'}",
    "pid-operational": f"pid-operational={GAINS}",
    "pid-adaptive": f"pid-adaptive={ROOT / 'policies' / 'pid_adaptive.json'}",
}
METRICS = ("rms_e", "rms_h", "rms_e_steady", "rms_h_steady", "fin_rms")


def methods() -> dict[str, list[tuple[str, str]]]:
    """method -> [(label, controller spec)] for every seed whose files exist."""
    out: dict[str, list[tuple[str, str]]] = {}
    for method, preset in METHODS.items():
        for k in SEEDS:
            rr = POLICIES / f"ResidualRudder-{preset}-seed{k}.json"
            re = POLICIES / f"ResidualElevator-{preset}-seed{k}.json"
            if rr.is_file() and re.is_file():
                out.setdefault(method, []).append((f"{method}-s{k}", f"{method}-s{k}={GAINS}+{rr}+{re}"))
    return out


def choose(out: Path) -> None:
    """Stage 1: the best seed of each method, then the best method, on the validation split only."""
    sealed.choose_methods(out, methods(), CONDITIONS, suite_name="robust")


def main(out: Path) -> None:
    """Stage 2: the test split, once per method."""
    choice, selection = sealed.chosen(out)
    all_methods = methods()
    document, seconds = sealed.fly_methods(
        out, all_methods, list(BASELINES.values()), "robust", CONDITIONS, baseline="pid-robust"
    )
    rows = document["rows"]
    methods_labels = {m: [label for label, _ in c] for m, c in all_methods.items()}
    table, figures = method_table(rows, methods_labels, list(BASELINES), CONDITIONS, METRICS)
    lines = [
        "# Operational adaptation: residual agents with and without a history (analyze.py)",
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
    ]
    summary: dict = {"seconds": seconds, "best": choice["best"], "methods": figures, "target": {}}
    for method, got in figures.items():

        def high(condition, baseline, metric, got=got):
            return got[f"{condition}/{baseline}"][metric]["ci_high"]

        below_robust = all(high(c, "pid-robust", m) < 0 for c in SEVERE for m in ("rms_e", "rms_h"))
        nominal = all(high("nominal", "pid-robust", m) <= 0.005 for m in ("rms_e", "rms_h"))
        beats_adaptive = sum(all(high(c, "pid-adaptive", m) < 0 for m in ("rms_e", "rms_h")) for c in SEVERE)
        summary["target"][method] = {
            "below_robust_pid_on_every_severe": below_robust,
            "nominal_within_0.005": nominal,
            "severe_conditions_beating_the_adaptive_pid": beats_adaptive,
            "met": below_robust and nominal and beats_adaptive * 2 >= len(SEVERE),
        }
    lines += ["", "## Target", "", "| method | below the robust PID (every severe) | nominal within +0.005 | "]
    lines[-1] += "severe conditions below the adaptive PID | met |"
    lines.append("|---|---|---|---|---|")
    for method, t in summary["target"].items():
        lines.append(
            f"| {method} | {t['below_robust_pid_on_every_severe']} | {t['nominal_within_0.005']} | "
            f"{t['severe_conditions_beating_the_adaptive_pid']} of {len(SEVERE)} | {t['met']} |"
        )
    lines += ["", "## Levels: mean RMS e, RMS h (m) and fin RMS per controller and condition", ""]
    labels = [*BASELINES, *(label for c in all_methods.values() for label, _ in c)]
    lines += levels_table(document["statistics"], labels, CONDITIONS, ("rms_e", "rms_h", "fin_rms"))
    print(write_report(out, lines, summary, "summary.json"))


if __name__ == "__main__":
    sealed.stages(__doc__.splitlines()[0], HERE, choose, main)

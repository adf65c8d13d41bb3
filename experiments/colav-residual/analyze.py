"""Issue 44, learned avoidance that keeps its path: residuals on the tuned classical rule (`colav-residual`, 5 seeds)
against the PID path follower, the rule itself and issue 29's learned methods, on the colav suite.

Usage: python experiments/colav-residual/analyze.py --stage validation|test (after train.sh).

1. `--stage validation` (the 50-scenario validation split of suites version 4 only): the PID, the rule and every
   colav-residual seed fly the five levels; issue 29's ten seeds are read from experiments/colav-validation, which
   flew them on the same scenarios with the same FMU. One rule chooses for every method (colav-learned's): a
   method's figure is the mean success over intermediate, proficient, advanced and expert over its seeds; the
   method with the highest is the best, and its seed of the highest mean success (ties: the success score,
   success - 0.002 x RMS e + h) the agent to commit. The tracking beside it (mean RMS h per level) is reported, not
   chosen on.
2. `--stage test` (once the choice is fixed): colav-residual's meeting with the test split recorded
   (test-flights.json), then the test split (500 drawn scenarios and the six fixed ones) flown by the PID, the rule
   and every colav-residual seed. Per level and fixed scene: success, collided, least clearance, RMS e and h, time
   to finish and fin use as means over (seed, scenario) with the two-level bootstrap, (residual - rule) success and
   RMS h paired per scenario; issue 44's target against the rule (the best classical method here).
"""

from __future__ import annotations

import gzip
import json
import time
from pathlib import Path

import numpy as np

from auv_fmu_gym import suite
from auv_fmu_gym.evaluation import sealed
from auv_fmu_gym.evaluation.colav_rows import METRICS, flatten, matrix, paired
from auv_fmu_gym.evaluation.seeds import two_level, write_report

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
RULE = ROOT / "policies" / "colav_classical.json"
LEVELS = ("beginner", "intermediate", "proficient", "advanced", "expert")
CHOOSE_ON = ("intermediate", "proficient", "advanced", "expert")
FIXED = ("test-sphere", "test-sphere-current", "horizontal", "vertical", "deadend", "deadend-closed")
BASELINES = {"pid": "pid", "classical": f"classical={RULE}"}
METHOD = "colav-residual"
# issue 29's methods, flown on the same validation scenarios by experiments/colav-validation
EARLIER = {"colav-paper": "paper", "colav-mix": "mix"}
# Issue 44's target rates (success at least, the whole interval), per level.
TARGET = {"intermediate": 0.97, "proficient": 0.97, "advanced": 0.97, "expert": 0.95}
TRACKING_RATIO = 1.25


def candidates() -> list[tuple[str, str]]:
    found = []
    for k in range(5):
        policy = HERE / "policies" / f"ResidualColav-{METHOD}-seed{k}.json"
        if policy.is_file():
            found.append((f"rc-s{k}", f"rc-s{k}={RULE}+{policy}"))
    return found


def success_and_score(rows: list[dict], label: str, conditions) -> tuple[float, float]:
    mine = [r for r in rows if r["controller"] == label and r["condition"] in conditions]
    success = float(np.mean([r["success"] or 0.0 for r in mine]))
    score = float(np.mean([(r["success"] or 0.0) - 0.002 * (r["rms_e"] + r["rms_h"]) for r in mine]))
    return success, score


def choose(out: Path) -> None:
    """Stage 1: the best method and its seed, on the 50-scenario validation split only."""
    seeds = candidates()
    started = time.time()
    document = suite.fly_suite(
        [*BASELINES.values(), *(s for _, s in seeds)], suite="colav", split="validation", conditions=list(LEVELS)
    )
    seconds = time.time() - started
    if document["suite"]["version"] < 4:
        raise sealed.SealError("the choice of issue 44 is made on the suites file's version 4 (50 scenarios a level)")
    rows = flatten(document["rows"])
    with gzip.open(HERE / "validation-rows.json.gz", "wt") as f:
        f.write(suite.strict_json({"rows": [{k: v for k, v in r.items() if k != "parameters"} for r in rows]}))
    with gzip.open(ROOT / "experiments" / "colav-validation" / "rows.json.gz", "rt") as f:
        earlier = flatten(json.load(f)["rows"])
    methods = {METHOD: ([label for label, _ in seeds], rows)}
    for method, short in EARLIER.items():
        methods[method] = ([f"{short}-s{k}" for k in range(5)], earlier)
    lines = [
        f"Validation split, suites version {document['suite']['version']} (50 scenarios a level); colav-residual "
        f"flown here ({len(rows)} flights, {seconds:.0f} s on 2 threads), issue 29's methods read from "
        "experiments/colav-validation.",
        "",
        "| controller | method | " + " | ".join(LEVELS) + " | mean success (intermediate-expert) | success score | "
        "RMS h per level (m) |",
        "|---" * (5 + len(LEVELS)) + "|",
    ]

    def line(label: str, method: str, source: list[dict]) -> tuple[float, float]:
        cells = [f"{success_and_score(source, label, [c])[0]:.0%}" for c in LEVELS]
        success, score = success_and_score(source, label, CHOOSE_ON)
        rms_h = ", ".join(
            f"{np.mean([r['rms_h'] for r in source if r['controller'] == label and r['condition'] == c]):.2f}"
            for c in LEVELS
        )
        lines.append(f"| {label} | {method} | " + " | ".join(cells) + f" | {success:.1%} | {score:.4f} | {rms_h} |")
        return success, score

    for label in BASELINES:
        line(label, "baseline", rows)
    per_method = {}
    for method, (labels, source) in methods.items():
        figures = {label: line(label, method, source) for label in labels}
        per_method[method] = {
            "mean_success": float(np.mean([s for s, _ in figures.values()])),
            "seeds": {label: {"success": s, "score": sc} for label, (s, sc) in figures.items()},
            "best_seed": max(figures, key=lambda lb: figures[lb]),
        }
    best = max(per_method, key=lambda m: per_method[m]["mean_success"])
    pick = per_method[best]["best_seed"]
    lines += ["", "| method | seeds | mean success over its seeds (intermediate-expert) | best seed |"]
    lines.append("|---|---|---|---|")
    for method, m in per_method.items():
        lines.append(f"| {method} | {len(m['seeds'])} | {m['mean_success']:.1%} | {m['best_seed']} |")
    lines += ["", f"Best method on validation: {best}; its seed {pick}."]
    choice = {
        "best": best,
        "agent": pick,
        "methods": per_method,
        "seconds": seconds,
        "chosen_on": "validation split of colav, suites version 4 (intermediate, proficient, advanced, expert; 50 "
        "scenarios each): the highest mean success over the method's seeds, then its seed of the highest mean "
        "success (ties: the success score)",
        "date": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
    }
    (out / sealed.CHOICE).write_text(json.dumps(choice, indent=1) + "\n")
    (out / "validation.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


def cell(figures: dict, percent: bool = False, digits: int = 2) -> str:
    value, low, high = figures.get("mean"), figures.get("ci_low"), figures.get("ci_high")
    if value is None or (isinstance(value, float) and not np.isfinite(value)):
        return "-"
    if percent:
        return f"{value:.0%}" + (f" [{low:.0%}, {high:.0%}]" if low is not None else "")
    return f"{value:.{digits}f}" + (f" [{low:.{digits}f}, {high:.{digits}f}]" if low is not None else "")


def main(out: Path) -> None:
    """Stage 2: the colav test split, once."""
    choice, selection = sealed.chosen(out)
    seeds = candidates()
    labels = [label for label, _ in seeds]
    recorded = out / "rows.json.gz"
    if recorded.is_file():  # flown once already (test-flights.json): the report again from its rows
        with gzip.open(recorded, "rt") as f:
            kept = json.load(f)
        rows, seconds = kept["rows"], kept["seconds"]
    else:
        sealed.meet(out, METHOD, [s for _, s in seeds], f"validation split, chosen.json: best {choice['best']}")
        started = time.time()
        document = suite.fly_suite(
            [*BASELINES.values(), *(s for _, s in seeds)], suite="colav", split="test", baseline="classical"
        )
        seconds = time.time() - started
        rows = [{k: v for k, v in r.items() if k != "parameters"} for r in flatten(document["rows"])]
        with gzip.open(recorded, "wt") as f:
            kept = {k: document[k] for k in ("suite", "split", "fmu", "controllers")}
            f.write(suite.strict_json(kept | {"seconds": seconds, "rows": rows}))
    conditions = [*LEVELS, *FIXED]
    lines = [
        "# Residuals on the classical rule among obstacles (analyze.py)",
        "",
        "## Choice (validation split only, 50 scenarios a level)",
        "",
        selection,
        "",
        f"## Test split of the colav suite ({len(rows)} rows, {seconds:.0f} s on 2 threads), met once",
        "",
        "Means over (seed, scenario); 95% two-level bootstrap intervals (seeds, then scenarios within each seed); "
        "the baselines are deterministic (scenarios resampled only). Clearance: the least distance from the safety "
        "sphere to a surface (m, negative inside); time to finish over the runs that completed.",
        "",
        "| controller | condition | success | collided | least clearance m | RMS e m | RMS h m | time to finish s "
        "| fin RMS | d success vs rule | d RMS h vs rule (m) |",
        "|---" * 11 + "|",
    ]
    summary: dict = {"seconds": seconds, "choice": choice, "methods": {}, "per_seed": {}, "target": {}}
    groups = [(label, [label]) for label in BASELINES] + [(METHOD, labels)]
    for condition in conditions:
        for name, group in groups:
            figures = {m: two_level(matrix(rows, group, condition, m), statistic="mean") for m in METRICS}
            d_success = two_level(paired(rows, group, "classical", condition, "success"), statistic="mean")
            d_rms_h = two_level(paired(rows, group, "classical", condition, "rms_h"), statistic="mean")
            summary["methods"].setdefault(name, {})[condition] = {
                **figures,
                "d_success_vs_rule": d_success,
                "d_rms_h_vs_rule": d_rms_h,
            }
            summary["per_seed"].setdefault(name, {})[condition] = {
                m: figures[m]["per_seed"] for m in ("success", "collided", "rms_h")
            }
            learned = name not in BASELINES
            lines.append(
                f"| {name} | {condition} | {cell(figures['success'], True)} | {cell(figures['collided'], True)} | "
                f"{cell(figures['clearance_min'])} | {cell(figures['rms_e'])} | {cell(figures['rms_h'])} | "
                f"{cell(figures['time_to_finish'], digits=1)} | {cell(figures['fin_rms'], digits=3)} | "
                f"{cell(d_success, True) if learned else '-'} | {cell(d_rms_h) if learned else '-'} |"
            )
    got, rule = summary["methods"][METHOD], summary["methods"]["classical"]
    target = []
    for level, rate in TARGET.items():
        s = got[level]["success"]
        target.append((f"success at {level} >= {rate:.0%} (whole interval)", s["ci_low"] >= rate, cell(s, True)))
    d = got["expert"]["d_success_vs_rule"]
    target.append(("(residual - rule) success at expert above 0", d["ci_low"] > 0, cell(d, True)))
    for level in LEVELS[1:]:
        for m in ("rms_e", "rms_h"):
            ratio = got[level][m]["mean"] / rule[level][m]["mean"]
            target.append((f"{m} at {level} <= {TRACKING_RATIO} x the rule's", ratio <= TRACKING_RATIO, f"{ratio:.2f}"))
    left = [s for s in got["deadend-closed"]["success"]["per_seed"]]
    target.append(("the closed dead end left in >= 4 of 5 seeds", sum(v == 1.0 for v in left) >= 4, f"{left}"))
    for wall in ("horizontal", "vertical"):
        hit = got[wall]["collided"]["per_seed"]
        target.append((f"no collision at the {wall} wall", not any(hit), f"{hit}"))
    summary["target"] = {what: {"met": bool(ok), "figure": figure} for what, ok, figure in target}
    summary["target_met"] = all(ok for _, ok, _ in target)
    lines += ["", "## Issue 44's target against the rule", "", "| criterion | figure | met |", "|---|---|---|"]
    lines += [f"| {what} | {figure} | {'yes' if ok else 'no'} |" for what, ok, figure in target]
    lines += ["", f"Target met: {'yes' if summary['target_met'] else 'no'}."]
    print(write_report(out, lines, summary, "summary.json"))


if __name__ == "__main__":
    sealed.stages(__doc__.splitlines()[0], HERE, choose, main)

"""Issue 29, learned collision avoidance: colav-paper (the authors' curriculum) and colav-mix (ours) against the PID
path follower and the classical avoidance rule on the colav suite.

Usage: python experiments/colav-learned/analyze.py --stage validation|test [--out OUT_DIR] (after train.sh and
collect.sh).

1. `--stage validation` (the validation split only): the PID, the classical rule and every seed of both methods fly
   the colav validation split (the five levels, 10 scenarios each in the suites file's version 3, when it ran;
   version 4's 50 now, experiments/colav-validation). A method's validation figure is the mean
   success over intermediate, proficient, advanced and expert over its seeds; the method with the higher one is
   the chosen preset. Within it, the seed with the highest mean success over those levels (ties: the higher mean
   success score, success - 0.002 x RMS e + h) is the committed agent (copied to policies/colav.json by
   collect.sh --commit). Nothing else is chosen: every seed of every method is reported.
2. `--stage test` (once the choice is fixed): each method's meeting with the colav test split recorded
   (test-flights.json), then the whole test split (500 drawn scenarios and the six fixed ones) flown by the PID,
   the rule and every seed. Per method, level and fixed scenario: success, collisions, least clearance, RMS e and h,
   time to finish and fin use as means over (seed, scenario) with the two-level bootstrap (seeds, then scenarios),
   and (learned - classical) success paired per scenario; the committed agent on its own with Clopper-Pearson
   intervals over the scenarios; the target of issue 29.
"""

from __future__ import annotations

import gzip
import json
import time
from pathlib import Path

import numpy as np

from auv_fmu_gym import suite
from auv_fmu_gym.evaluation import sealed
from auv_fmu_gym.evaluation.colav_rows import METRICS, clopper_pearson, flatten, matrix, paired
from auv_fmu_gym.evaluation.seeds import two_level, write_report

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
POLICIES = HERE / "policies"
SEEDS = range(5)
METHODS = ("colav-paper", "colav-mix")
LEVELS = ("beginner", "intermediate", "proficient", "advanced", "expert")
CHOOSE_ON = ("intermediate", "proficient", "advanced", "expert")
FIXED = (
    "test-sphere",
    "test-sphere-current",
    "horizontal",
    "vertical",
    "deadend",
    "deadend-closed",
)
BASELINES = {
    "pid": "pid",
    "classical": f"classical={ROOT / 'policies' / 'colav_classical.json'}",
}
# Issue 29's target rates (success at least), per level.
TARGET = {"intermediate": 0.95, "proficient": 0.95, "advanced": 0.90, "expert": 0.90}


def policy(method: str, seed: int) -> Path:
    return POLICIES / f"{method}-seed{seed}.json"


def methods() -> dict[str, list[tuple[str, str]]]:
    """method -> [(label, controller spec)] for every seed whose exported policy exists."""
    out = {}
    for method in METHODS:
        short = method.removeprefix("colav-")
        found = [(f"{short}-s{k}", f"{short}-s{k}={policy(method, k)}") for k in SEEDS if policy(method, k).is_file()]
        if found:
            out[method] = found
    return out


def mean_success(rows: list[dict], label: str, conditions) -> tuple[float, float]:
    """(mean success, mean success score) of `label` over `conditions`."""
    mine = [r for r in rows if r["controller"] == label and r["condition"] in conditions]
    success = float(np.mean([r["success"] for r in mine]))
    score = float(np.mean([r["success"] - 0.002 * (r["rms_e"] + r["rms_h"]) for r in mine]))
    return success, score


def choose(out: Path) -> None:
    """Stage 1: the preset, then its best seed, on the validation split only."""
    candidates = methods()
    specs = list(BASELINES.values()) + [s for c in candidates.values() for _, s in c]
    document = suite.fly_suite(specs, suite="colav", split="validation", threads=2, baseline="classical")
    rows = flatten(document["rows"])
    (out / "validation.json").write_text(suite.strict_json({k: v for k, v in document.items() if k != "rows"}))
    with gzip.open(out / "validation-rows.json.gz", "wt") as f:
        f.write(suite.strict_json({"rows": [{k: v for k, v in r.items() if k != "parameters"} for r in rows]}))
    head = " | ".join(LEVELS)
    lines = [
        "| controller | method | " + head + " | mean success (intermediate-expert) | success score |",
        "|---" * (4 + len(LEVELS)) + "|",
    ]

    def line(label: str, method: str) -> tuple[float, float]:
        cells = [f"{mean_success(rows, label, [c])[0]:.0%}" for c in LEVELS]
        success, score = mean_success(rows, label, CHOOSE_ON)
        lines.append(f"| {label} | {method} | " + " | ".join(cells) + f" | {success:.1%} | {score:.4f} |")
        return success, score

    for label in BASELINES:
        line(label, "baseline")
    per_method = {}
    for method, seeds in candidates.items():
        figures = {label: line(label, method) for label, _ in seeds}
        per_method[method] = {
            "mean_success": float(np.mean([s for s, _ in figures.values()])),
            "seeds": {label: {"success": s, "score": sc} for label, (s, sc) in figures.items()},
            "best_seed": max(figures, key=lambda lb: figures[lb]),
        }
    best = max(per_method, key=lambda m: per_method[m]["mean_success"])
    pick = per_method[best]["best_seed"]
    spec = dict(candidates[best])[pick]
    lines += [
        "",
        "| method | seeds | mean success over its seeds (intermediate-expert) | best seed |",
        "|---|---|---|---|",
    ]
    for method, m in per_method.items():
        lines.append(f"| {method} | {len(m['seeds'])} | {m['mean_success']:.1%} | {m['best_seed']} |")
    lines += [
        "",
        f"Chosen: the method {best}; its seed {pick} is the committed agent ({spec.split('=', 1)[1]}).",
    ]
    choice = {
        "best": best,
        "agent": pick,
        "agent_file": str(Path(spec.split("=", 1)[1]).relative_to(ROOT)),
        "agent_run": f"PathColav-{best}-seed{pick.rsplit('-s', 1)[1]}",
        "methods": per_method,
        "chosen_on": "validation split of colav (intermediate, proficient, advanced, expert): the highest mean "
        "success over the method's seeds, then its seed of the highest mean success (ties: the success score)",
        "date": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
    }
    (out / sealed.CHOICE).write_text(json.dumps(choice, indent=1) + "\n")
    (out / "validation.md").write_text("\n".join(lines) + "\n")


def cell(figures: dict, percent: bool = False, digits: int = 2) -> str:
    key = "mean"
    value, low, high = figures.get(key), figures.get("ci_low"), figures.get("ci_high")
    if value is None or (isinstance(value, float) and not np.isfinite(value)):
        return "-"
    if percent:
        body = f"{value:.0%}"
        return body + (f" [{low:.0%}, {high:.0%}]" if low is not None else "")
    body = f"{value:.{digits}f}"
    return body + (f" [{low:.{digits}f}, {high:.{digits}f}]" if low is not None else "")


def main(out: Path) -> None:
    """Stage 2: the colav test split, once per method."""
    choice, selection = sealed.chosen(out)
    all_methods = methods()
    agent_file = ROOT / "policies" / "colav.json"
    recorded = out / "rows.json.gz"
    if recorded.is_file():  # flown once already (test-flights.json): the report again from its rows, nothing flown
        with gzip.open(recorded, "rt") as f:
            rows = json.loads(f.read())["rows"]
        seconds = json.loads((out / "summary.json").read_text())["seconds"]
        write_test(out, rows, seconds, all_methods, choice, selection)
        return
    for method, candidates in all_methods.items():
        sealed.meet(
            out,
            method,
            [s for _, s in candidates],
            "validation split, chosen.json: every seed reported",
        )
    sealed.meet(
        out,
        "classical rule",
        [BASELINES["classical"]],
        "experiments/colav-classical (validation split)",
    )
    sealed.meet(
        out,
        "committed agent",
        [f"agent={agent_file}"],
        f"validation split, chosen.json: {choice['agent']}",
    )
    specs = list(BASELINES.values()) + [s for c in all_methods.values() for _, s in c] + [f"agent={agent_file}"]
    started = time.time()
    document = suite.fly_suite(specs, suite="colav", split="test", threads=2, baseline="classical")
    seconds = time.time() - started
    rows = flatten(document["rows"])
    with gzip.open(out / "rows.json.gz", "wt") as f:
        slim = [{k: v for k, v in r.items() if k != "parameters"} for r in rows]
        f.write(suite.strict_json({k: document[k] for k in ("suite", "split", "fmu", "controllers")} | {"rows": slim}))
    (out / "statistics.json").write_text(suite.strict_json({k: v for k, v in document.items() if k != "rows"}))
    write_test(out, rows, seconds, all_methods, choice, selection)


def write_test(out: Path, rows: list[dict], seconds: float, all_methods: dict, choice: dict, selection: str) -> None:
    """results.md and summary.json from the test split's rows."""
    conditions = [*LEVELS, *FIXED]

    lines = [
        "# Learned collision avoidance against the classical rule (analyze.py)",
        "",
        "## Choice (validation split only)",
        "",
        selection,
        "",
        f"## Test split of the colav suite ({len(rows)} rows, {seconds:.0f} s on 2 threads), each method once",
        "",
        "Means over (seed, scenario); 95% two-level bootstrap intervals (seeds, then scenarios within each seed). "
        "The baselines are deterministic: their intervals resample scenarios only. Clearance: the least distance "
        "from the safety sphere to a surface over the run (m, negative inside); time to finish over the runs that "
        "completed.",
        "",
        "| controller | condition | success | collided | least clearance m | RMS e m | RMS h m | time to finish s "
        "| fin RMS | d success vs classical |",
        "|---" * 10 + "|",
    ]
    summary: dict = {
        "seconds": seconds,
        "choice": choice,
        "methods": {},
        "per_seed": {},
    }
    groups = [(label, [label]) for label in BASELINES] + [
        (method, [label for label, _ in c]) for method, c in all_methods.items()
    ]
    for condition in conditions:
        for name, labels in groups:
            figures = {m: two_level(matrix(rows, labels, condition, m), statistic="mean") for m in METRICS}
            if name == "classical":
                diff = {"mean": 0.0, "ci_low": None, "ci_high": None}
            else:
                diff = two_level(
                    paired(rows, labels, "classical", condition, "success"),
                    statistic="mean",
                )
            summary["methods"].setdefault(name, {})[condition] = {
                **figures,
                "d_success_vs_classical": diff,
            }
            summary["per_seed"].setdefault(name, {})[condition] = {
                m: figures[m]["per_seed"] for m in ("success", "collided", "clearance_min")
            }
            lines.append(
                f"| {name} | {condition} | {cell(figures['success'], True)} | {cell(figures['collided'], True)} | "
                f"{cell(figures['clearance_min'])} | {cell(figures['rms_e'])} | {cell(figures['rms_h'])} | "
                f"{cell(figures['time_to_finish'], digits=1)} | {cell(figures['fin_rms'], digits=3)} | "
                f"{cell(diff, True) if name not in BASELINES else '-'} |"
            )
    # The committed agent alone: success with Clopper-Pearson intervals over the scenarios.
    lines += [
        "",
        "## The committed agent (policies/colav.json) alone: success over the test scenarios (Clopper-Pearson 95%)",
        "",
        "| condition | success | collided | least clearance m, mean (worst) | target | met |",
        "|---|---|---|---|---|---|",
    ]
    target_rows = []
    for condition in conditions:
        mine = [r for r in rows if r["controller"] == "agent" and r["condition"] == condition]
        k, n = int(sum(r["success"] for r in mine)), len(mine)
        low, high = clopper_pearson(k, n)
        collided = int(sum(r["collided"] for r in mine))
        clear = [r["clearance_min"] for r in mine if r["clearance_min"] is not None]
        goal = TARGET.get(condition)
        # A rate is met when its whole interval is at the target; a point estimate at the target whose interval
        # reaches below it is not (issue 44). The closed dead end is met when it is left: the path completed
        # within the cap and the goal radius, without a collision (a vehicle that circles in front of it to the
        # cap has not left it).
        if condition in ("horizontal", "vertical"):
            target, met = "no collision", "yes" if collided == 0 else "no"
        elif condition == "deadend-closed":
            target, met = "left, no collision", "yes" if k == n and collided == 0 else "no"
        elif goal is not None:
            target = f">= {goal:.0%}"
            met = "yes" if low >= goal else "point estimate only" if k / n >= goal else "no"
        else:
            target, met = "", None
        target_rows.append(
            {
                "condition": condition,
                "success": k,
                "n": n,
                "ci": [low, high],
                "met": met,
            }
        )
        clearance = f"{np.mean(clear):.2f} ({min(clear):.2f})" if clear else "-"
        lines.append(
            f"| {condition} | {k}/{n} [{low:.0%}, {high:.0%}] | {collided}/{n} | {clearance} | {target} | "
            f"{'' if met is None else met} |"
        )
    summary["committed_agent"] = target_rows
    # The target's seed-level cells: (learned - classical) success above 0 at advanced and expert.
    lines += [
        "",
        "## (learned - classical) success, seed-level 95% intervals (the target: above 0)",
        "",
    ]
    lines += ["| method | advanced | expert |", "|---|---|---|"]
    for method in all_methods:
        cells = [cell(summary["methods"][method][c]["d_success_vs_classical"], True) for c in ("advanced", "expert")]
        lines.append(f"| {method} | " + " | ".join(cells) + " |")
    # Issue 29's target per method: each rate met when its whole seed-level interval is at the target.
    lines += [
        "",
        "## Issue 29's target per method (a rate is met when its whole 95% interval is at the target)",
        "",
        "| method | " + " | ".join(f"{c} (>= {g:.0%})" for c, g in TARGET.items()) + " | closed dead end left |",
        "|---" * (len(TARGET) + 2) + "|",
    ]
    for name, _ in groups:
        if name == "pid":
            continue
        cells = []
        for c, goal in TARGET.items():
            f = summary["methods"][name][c]["success"]
            if name in BASELINES:  # deterministic: Clopper-Pearson over the scenarios, as the committed agent's
                mine = [r["success"] for r in rows if r["controller"] == name and r["condition"] == c]
                low, high = clopper_pearson(int(sum(mine)), len(mine))
                f = {**f, "ci_low": low, "ci_high": high}
            verdict = "met" if f["ci_low"] >= goal else "point estimate only" if f["mean"] >= goal else "not met"
            cells.append(f"{verdict} ({cell(f, True)})")
        left = summary["methods"][name]["deadend-closed"]["success"]["mean"]
        cells.append(f"{'every seed' if left == 1.0 else 'no' if left == 0.0 else f'{left:.0%} of seeds'}")
        lines.append(f"| {name} | " + " | ".join(cells) + " |")
    lines += ["", "## Per seed: success per level and fixed scenario", ""]
    lines += [
        "| method | condition | " + " | ".join(f"seed {k}" for k in SEEDS) + " |",
        "|---" * 7 + "|",
    ]
    for method in all_methods:
        for condition in conditions:
            values = summary["per_seed"][method][condition]["success"]
            lines.append(f"| {method} | {condition} | " + " | ".join(f"{v:.0%}" for v in values) + " |")
    print(write_report(out, lines, summary, "summary.json"))


if __name__ == "__main__":
    sealed.stages(__doc__.splitlines()[0], HERE, choose, main)

"""The colav experiments' report on the test split, and issue 44's target: per level and fixed scene, the means over
(seed, scenario) of every colav metric with the two-level bootstrap, the (learned - rule) success and RMS h paired
per scenario, and the target's criteria against the rule (the best classical method). Experiments call it on
rows flattened by `colav_rows.flatten`."""

from __future__ import annotations

import gzip
import json
import time
from pathlib import Path
from typing import Any

import numpy as np

from auv_fmu_gym import suite
from auv_fmu_gym.evaluation import sealed
from auv_fmu_gym.evaluation.colav_rows import METRICS, flatten, matrix, paired
from auv_fmu_gym.evaluation.seeds import MIN_SEEDS, two_level

LEVELS = ("beginner", "intermediate", "proficient", "advanced", "expert")
CHOOSE_ON = ("intermediate", "proficient", "advanced", "expert")
FIXED = ("test-sphere", "test-sphere-current", "horizontal", "vertical", "deadend", "deadend-closed")
# Issue 44's target: success at least (the whole interval) per level, tracking within this ratio of the rule's.
TARGET = {"intermediate": 0.97, "proficient": 0.97, "advanced": 0.97, "expert": 0.95}
TRACKING_RATIO = 1.25
RULE = "classical"


def success_and_score(
    rows: list[dict[str, Any]], label: str, conditions, indices: set[int] | None = None
) -> tuple[float, float]:
    """(mean success, mean success score = success - 0.002 (RMS e + RMS h)) of `label` over `conditions` (and the
    scenario `indices`, if given)."""
    mine = [
        r
        for r in rows
        if r["controller"] == label and r["condition"] in conditions and (indices is None or r["index"] in indices)
    ]
    success = float(np.mean([r["success"] or 0.0 for r in mine]))
    score = float(np.mean([(r["success"] or 0.0) - 0.002 * (r["rms_e"] + r["rms_h"]) for r in mine]))
    return success, score


def cell(figures: dict[str, Any], percent: bool = False, digits: int = 2) -> str:
    value, low, high = figures.get("mean"), figures.get("ci_low"), figures.get("ci_high")
    if value is None or (isinstance(value, float) and not np.isfinite(value)):
        return "-"
    if percent:
        return f"{value:.0%}" + (f" [{low:.0%}, {high:.0%}]" if low is not None else "")
    return f"{value:.{digits}f}" + (f" [{low:.{digits}f}, {high:.{digits}f}]" if low is not None else "")


def _mean(values: np.ndarray, min_seeds: int = MIN_SEEDS) -> dict[str, Any]:
    """`two_level`'s mean, or no figure where no scenario has the metric (rows flown before it was recorded, or no
    clear stretch)."""
    if values.size == 0:
        return {"mean": None, "per_seed": [None] * values.shape[0]}
    return two_level(values, statistic="mean", min_seeds=min_seeds)


def test_tables(
    rows: list[dict[str, Any]],
    groups: list[tuple[str, list[str]]],
    baselines: tuple[str, ...],
    reference: str = RULE,
    min_seeds: int = MIN_SEEDS,
) -> tuple[list[str], dict[str, Any], dict[str, Any]]:
    """The per-condition table of `groups` ((name, seed labels); a baseline is one label) on the levels and the
    fixed scenes, the non-baselines paired against `reference` (the figures' `d_*_vs_rule`); intervals need
    `min_seeds` seeds (1: a deterministic controller's over the scenarios). Returns the markdown lines, {name:
    {condition: figures}} and {name: {condition: per-seed}}."""
    against = "rule" if reference == RULE else reference
    lines = [
        "| controller | condition | success | collided | least clearance m | RMS e m | RMS h m | RMS e clear m "
        f"| RMS h clear m | time to finish s | fin RMS | d success vs {against} | d RMS h vs {against} (m) |",
        "|---" * 13 + "|",
    ]
    methods: dict[str, Any] = {}
    per_seed: dict[str, Any] = {}
    for condition in (*LEVELS, *FIXED):
        for name, group in groups:
            figures = {m: _mean(matrix(rows, group, condition, m), min_seeds) for m in METRICS}
            d_success = _mean(paired(rows, group, reference, condition, "success"), min_seeds)
            d_rms_h = _mean(paired(rows, group, reference, condition, "rms_h"), min_seeds)
            methods.setdefault(name, {})[condition] = {
                **figures,
                "d_success_vs_rule": d_success,
                "d_rms_h_vs_rule": d_rms_h,
            }
            per_seed.setdefault(name, {})[condition] = {
                m: figures[m]["per_seed"] for m in ("success", "collided", "rms_h")
            }
            learned = name not in baselines
            lines.append(
                f"| {name} | {condition} | {cell(figures['success'], True)} | {cell(figures['collided'], True)} | "
                f"{cell(figures['clearance_min'])} | {cell(figures['rms_e'])} | {cell(figures['rms_h'])} | "
                f"{cell(figures['rms_e_clear'])} | {cell(figures['rms_h_clear'])} | "
                f"{cell(figures['time_to_finish'], digits=1)} | {cell(figures['fin_rms'], digits=3)} | "
                f"{cell(d_success, True) if learned else '-'} | {cell(d_rms_h) if learned else '-'} |"
            )
    return lines, methods, per_seed


def target(
    got: dict[str, Any], rule: dict[str, Any], name: str = "learned", against: str = "rule"
) -> list[tuple[str, bool, str]]:
    """Issue 44's criteria for one method's figures (`test_tables`) against the best classical method's (`rule`,
    named `against` in the criteria): (what, met, figure)."""
    out = []
    for level, rate in TARGET.items():
        s = got[level]["success"]
        out.append((f"success at {level} >= {rate:.0%} (whole interval)", s["ci_low"] >= rate, cell(s, True)))
    d = got["expert"]["d_success_vs_rule"]
    out.append((f"({name} - {against}) success at expert above 0", d["ci_low"] > 0, cell(d, True)))
    for level in LEVELS[1:]:
        for m in ("rms_e", "rms_h"):
            ratio = got[level][m]["mean"] / rule[level][m]["mean"]
            within = ratio <= TRACKING_RATIO
            out.append((f"{m} at {level} <= {TRACKING_RATIO} x the {against}'s", within, f"{ratio:.2f}"))
    left = list(got["deadend-closed"]["success"]["per_seed"])
    out.append(("the closed dead end left in >= 4 of 5 seeds", sum(v == 1.0 for v in left) >= 4, f"{left}"))
    for wall in ("horizontal", "vertical"):
        hit = got[wall]["collided"]["per_seed"]
        out.append((f"no collision at the {wall} wall", not any(hit), f"{hit}"))
    return out


def targets_against(
    reference: list[dict[str, Any]],
    best: str,
    learned: dict[str, tuple[list[str], list[dict[str, Any]]]],
    against: str = "rule",
) -> tuple[list[str], dict[str, Any]]:
    """Issue 44's target for each learned method ({method: (its seed labels, its kept test rows)}) against the
    classical method `best` (its test rows `reference`, flown on the same scenarios; named `against`): the markdown
    sections and {method: {criterion: {met, figure}}}. Nothing is flown."""
    lines: list[str] = []
    out: dict[str, Any] = {}
    for method, (labels, rows) in learned.items():
        theirs = [r for r in rows if r["controller"] in labels]
        _, got, _ = test_tables(theirs + reference, [(best, [best]), (method, labels)], (best,), best)
        criteria = target(got[method], got[best], method, against)
        out[method] = {what: {"met": bool(ok), "figure": figure} for what, ok, figure in criteria}
        met = sum(ok for _, ok, _ in criteria)
        lines += [f"### {method}: {met} of {len(criteria)} criteria met", "", *target_lines(criteria), ""]
    return lines, out


def target_lines(criteria: list[tuple[str, bool, str]]) -> list[str]:
    lines = ["| criterion | figure | met |", "|---|---|---|"]
    lines += [f"| {what} | {figure} | {'yes' if ok else 'no'} |" for what, ok, figure in criteria]
    return [*lines, "", f"Target met: {'yes' if all(ok for _, ok, _ in criteria) else 'no'}."]


def choice_table(
    methods: dict[str, tuple[list[str], list[dict[str, Any]]]],
    baselines: tuple[str, ...],
    baseline_rows: list[dict[str, Any]],
    indices: set[int] | None = None,
) -> tuple[list[str], dict[str, Any], str, str]:
    """The validation table and colav-learned's rule for every method ({name: (seed labels, their rows)}): the
    highest mean success over intermediate to expert over a method's seeds, then its seed of the highest mean
    success (ties: the success score), over the scenario `indices` if given. Returns the lines, the per-method
    figures, the best method and its seed."""
    lines = [
        "| controller | method | " + " | ".join(LEVELS) + " | mean success (intermediate-expert) | success score | "
        "RMS h per level (m) |",
        "|---" * (5 + len(LEVELS)) + "|",
    ]

    def line(label: str, method: str, source: list[dict[str, Any]]) -> tuple[float, float]:
        cells = [f"{success_and_score(source, label, [c], indices)[0]:.0%}" for c in LEVELS]
        success, score = success_and_score(source, label, CHOOSE_ON, indices)

        def rms_h(c: str) -> float:
            mine = [r for r in source if r["controller"] == label and r["condition"] == c]
            return float(np.mean([r["rms_h"] for r in mine if indices is None or r["index"] in indices]))

        per_level = ", ".join(f"{rms_h(c):.2f}" for c in LEVELS)
        lines.append(f"| {label} | {method} | " + " | ".join(cells) + f" | {success:.1%} | {score:.4f} | {per_level} |")
        return success, score

    for label in baselines:
        line(label, "baseline", baseline_rows)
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
    return lines, per_method, best, pick


def test_rows(
    out: Path, method: str, baselines: list[str], seeds: list[str], chosen_on: str
) -> tuple[list[dict[str, Any]], float]:
    """The colav test split's rows of the baselines and `seeds` (controller specs), flattened, and the seconds they
    took: read from out/rows.json.gz when the method has met the test split already (the report again, nothing
    flown), else `method`'s meeting recorded (`sealed.meet`) and then flown, and kept there."""
    recorded = out / "rows.json.gz"
    if recorded.is_file():
        with gzip.open(recorded, "rt") as f:
            kept = json.load(f)
        return kept["rows"], kept["seconds"]
    sealed.meet(out, method, seeds, chosen_on)
    started = time.time()
    document = suite.fly_suite([*baselines, *seeds], suite="colav", split="test", baseline=RULE)
    seconds = time.time() - started
    rows = [{k: v for k, v in r.items() if k != "parameters"} for r in flatten(document["rows"])]
    with gzip.open(recorded, "wt") as f:
        kept = {k: document[k] for k in ("suite", "split", "fmu", "controllers")}
        f.write(suite.strict_json(kept | {"seconds": seconds, "rows": rows}))
    return rows, seconds


def validation_stage(
    out: Path,
    method: str,
    seeds: list[tuple[str, str]],
    baselines: dict[str, str],
    earlier: dict[str, tuple[list[str], list[dict[str, Any]]]],
    indices: set[int] | None,
    header: str,
) -> dict[str, Any]:
    """An issue 44 method's choice on the colav validation split: the baselines and its `seeds` ((label, spec))
    flown on the five levels (their rows kept in out/validation-rows.json.gz), the `earlier` methods' rows beside
    them, `choice_table` over the scenario `indices`; chosen.json and validation.md written, the choice returned.
    `header` introduces the table ({flights} and {seconds} are filled in)."""
    started = time.time()
    document = suite.fly_suite(
        [*baselines.values(), *(s for _, s in seeds)], suite="colav", split="validation", conditions=list(LEVELS)
    )
    seconds = time.time() - started
    rows = flatten(document["rows"])
    with gzip.open(out / "validation-rows.json.gz", "wt") as f:
        f.write(suite.strict_json({"rows": [{k: v for k, v in r.items() if k != "parameters"} for r in rows]}))
    methods = {method: ([label for label, _ in seeds], rows), **earlier}
    table, per_method, best, pick = choice_table(methods, tuple(baselines), rows, indices)
    where = "all 50 scenarios" if indices is None else f"scenarios {min(indices)}-{max(indices)}"
    choice = {
        "best": best,
        "agent": pick,
        "methods": per_method,
        "seconds": seconds,
        "chosen_on": f"validation split of colav, suites version 4, {where} of intermediate, proficient, advanced "
        "and expert: the highest mean success over the method's seeds, then its seed of the highest mean success "
        "(ties: the success score)",
        "date": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
    }
    lines = [header.format(flights=len(rows), seconds=f"{seconds:.0f}"), "", *table]
    (out / sealed.CHOICE).write_text(json.dumps(choice, indent=1) + "\n")
    (out / "validation.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))
    return choice


def test_stage(
    out: Path, method: str, seeds: list[tuple[str, str]], baselines: dict[str, str], title: str, name: str
) -> str:
    """An issue 44 method's meeting with the colav test split (`test_rows`: once, or its kept rows), its tables and
    the target against the rule; results.md and summary.json written, the markdown returned."""
    from auv_fmu_gym.evaluation.seeds import write_report

    choice, selection = sealed.chosen(out)
    labels = [label for label, _ in seeds]
    chosen_on = f"validation split, chosen.json: best {choice['best']}"
    rows, seconds = test_rows(out, method, list(baselines.values()), [s for _, s in seeds], chosen_on)
    table, methods, per_seed = test_tables(
        rows, [(label, [label]) for label in baselines] + [(method, labels)], tuple(baselines)
    )
    criteria = target(methods[method], methods[RULE], name)
    lines = [
        f"# {title} (analyze.py)",
        "",
        "## Choice (validation split only, the 40 scenarios a level no checkpoint choice saw)",
        "",
        selection,
        "",
        f"## Test split of the colav suite ({len(rows)} rows, {seconds:.0f} s on 2 threads), met once",
        "",
        "Means over (seed, scenario); 95% two-level bootstrap intervals (seeds, then scenarios within each seed); "
        "the baselines are deterministic (scenarios resampled only).",
        "",
        *table,
        "",
        "## Issue 44's target against the rule",
        "",
        *target_lines(criteria),
    ]
    summary: dict[str, Any] = {"seconds": seconds, "choice": choice, "methods": methods, "per_seed": per_seed}
    summary["target"] = {what: {"met": bool(ok), "figure": figure} for what, ok, figure in criteria}
    summary["target_met"] = all(ok for _, ok, _ in criteria)
    return write_report(out, lines, summary, "summary.json")

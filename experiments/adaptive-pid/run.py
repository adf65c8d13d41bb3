"""The adaptive PID (policy-runtime/src/adaptive.rs), the classical baseline of adaptation for issue 43: its
calibration, its choice, and its one flight on the robust suite's sealed test split.

`python experiments/adaptive-pid/run.py STAGE` with the runtime at target/release/auv-policy-run (or $AUV_RUNTIME):

- `calibrate`: per base gains, fly the nominal condition of the TRAIN split with the multiplier held at 1 (the base
  PID flies, the estimator only estimates) and take the median final estimate of each loop as its reference (the
  nominal vehicle's rate dynamics and fin effectiveness); also the estimates in the operational conditions, which
  say whether the estimator sees each mismatch (calibration.json, calibration.md).
- `search`: every candidate of GRID on TRAIN (`--limit` scenarios per operational condition), scored by the mean
  RMS e + RMS h over the conditions (search.json).
- `select`: the best `--top` train candidates flown on the VALIDATION split; the best there is written as
  policies/pid_adaptive.json with the record of the choice (selection.json).
- `test`: the chosen file, the robust-tuned PID, the operational-tuned PID and the nominal-tuned PID on the TEST
  split, once (test.json.gz, results.md); refuses to run a second time unless `--again` says why.

`--objective fin` is a second method (FIN_WEIGHT): the same stages, scored with the fin RMS added, over more
multiplier bounds; its files end in -fin (policies/pid_adaptive_fin.json), and its test flies the first method
beside it.
"""

from __future__ import annotations

import argparse
import datetime as dt
import gzip
import itertools
import json
import os
import subprocess
import tempfile
import time
from pathlib import Path

import numpy as np

from auv_fmu_gym.evaluation import sealed

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
RUNTIME = os.environ.get("AUV_RUNTIME", str(ROOT / "target/release/auv-policy-run"))
OPERATIONAL = [
    "nominal",
    "current-only",
    "payload-moderate",
    "payload-severe",
    "fouling-moderate",
    "fouling-severe",
    "fin-damage-moderate",
    "fin-damage-severe",
    "thruster-loss-moderate",
    "thruster-loss-severe",
    "combined-moderate",
    "combined-severe",
]
SEVERE = [c for c in OPERATIONAL if c.endswith("-severe")]
BASES = {"tuned": "policies/pid_tuned.json", "operational": "policies/pid_operational.json"}
# The candidates: the base gains, the forgetting factor, the multiplier's upper bound (the lower is 0.5).
GRID = list(itertools.product(BASES, [0.999, 0.9995], [2.0, 4.0]))
# The objectives, each a method of its own: `tracking` (the first, policies/pid_adaptive.json) scores RMS e + RMS h;
# `fin` (written down before its search ran, after the first's elevator limit cycle in combined-severe) adds the fin
# RMS at FIN_WEIGHT m per rad, so that a lead bought with a chattering fin does not win, and searches more multiplier
# bounds (policies/pid_adaptive_fin.json; its files end in -fin).
FIN_WEIGHT = {"tracking": 0.0, "fin": 1.0}
GRIDS = {"tracking": GRID, "fin": list(itertools.product(BASES, [0.999, 0.9995], [1.5, 2.0, 3.0, 4.0]))}
POLICY = {"tracking": "policies/pid_adaptive.json", "fin": "policies/pid_adaptive_fin.json"}


def named(args, stem: str, ext: str) -> Path:
    """A record of the objective's method: search.json, search-fin.json, ..."""
    return HERE / (stem + ("" if args.objective == "tracking" else f"-{args.objective}") + ext)


# The calibration's start, and its box wide enough to hold nothing back (spread 1000, bias 1).
INITIAL = {"rudder": [-0.1, -0.05, 0.0], "elevator": [-0.1, -0.05, 0.0, -0.05]}
FIXED = {"covariance": 1.0, "excitation": 0.002, "u_ref": 1.5, "u_min": 0.5, "spread": 4.0, "bias": 0.02}


def gains(base: str) -> dict[str, float]:
    return json.loads((ROOT / BASES[base]).read_text())["gains"]


def guid() -> str:
    return json.loads((ROOT / BASES["operational"]).read_text())["description"]["fmu_guid"]


def document(base: str, reference: dict, forgetting: float, bounds: list[float], description=None, box=None) -> dict:
    spread, bias = box or (FIXED["spread"], FIXED["bias"])
    loop = lambda name: {  # noqa: E731
        "reference": reference[name],
        "u_ref": FIXED["u_ref"],
        "forgetting": forgetting,
        "covariance": FIXED["covariance"],
        "excitation": FIXED["excitation"],
        "u_min": FIXED["u_min"],
        "multiplier": bounds,
        "spread": spread,
        "bias": bias,
    }
    doc = {"format": "auv-fmu-adaptive-pid", "version": 1}
    if description is not None:
        doc["description"] = description
    doc |= {"gains": gains(base), "adaptation": {"rudder": loop("rudder"), "elevator": loop("elevator")}}
    return doc


def fly(controllers: dict[str, dict | str], conditions, split: str, limit: int | None, baseline=None) -> dict:
    """The runtime's evaluation document: each controller a document (written to a file here) or a spec."""
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "rows.json"
        cmd = [RUNTIME, "suite", "--suite", "robust", "--split", split, "--threads", "2", "--quiet"]
        cmd += ["--json", str(out)]
        if limit is not None:
            cmd += ["--limit", str(limit)]
        if baseline:
            cmd += ["--baseline", baseline]
        for c in conditions:
            cmd += ["--condition", c]
        for label, c in controllers.items():
            if isinstance(c, dict):
                f = Path(tmp) / f"{label}.json"
                f.write_text(json.dumps(c))
                c = f"{label}={f}"
            cmd += ["--controller", c]
        subprocess.run(cmd, check=True, cwd=ROOT)
        return json.loads(out.read_text())


def score(rows: list[dict], label: str, conditions, fin_weight: float = 0.0) -> float:
    """Mean over the conditions of the mean RMS e + RMS h (+ fin_weight x fin RMS); a run not completed counts as
    10 m."""
    per = []
    for c in conditions:
        rs = [r for r in rows if r["controller"] == label and r["condition"] == c]
        per.append(
            np.mean([(r["rms_e"] + r["rms_h"] + fin_weight * r["fin_rms"]) if r["completed"] else 10.0 for r in rs])
        )
    return float(np.mean(per))


def calibrate(args) -> None:
    t0 = time.time()
    out = {"split": "train", "limit": args.limit, "bases": {}}
    lines = [
        "# The adaptive PID's calibration",
        "",
        f"`run.py calibrate --limit {args.limit}`: the estimator on the TRAIN split with the multiplier held at 1.",
        "Per base gains, condition and loop: the median final estimate (a, b, c[, d]) over the scenarios and b's",
        "ratio to the nominal b (what the estimator sees of the mismatch).",
        "",
    ]
    for base in BASES:
        doc = document(base, INITIAL, 0.999, [1.0, 1.0], box=(1000.0, 1.0))
        rows = fly({"estimate": doc}, OPERATIONAL, "train", args.limit)["rows"]
        est = {}
        for c in OPERATIONAL:
            rs = [r for r in rows if r["condition"] == c]
            est[c] = {
                loop: np.median([r["adaptation"][loop]["estimate"] for r in rs], axis=0).tolist() for loop in INITIAL
            }
        out["bases"][base] = {"reference": est["nominal"], "by_condition": est}
        lines += [f"## Base gains: {BASES[base]}", "", "| condition | rudder b | ratio | elevator b | ratio |"]
        lines += ["|---|---|---|---|---|"]
        for c in OPERATIONAL:
            br, be = est[c]["rudder"][1], est[c]["elevator"][1]
            nr, ne = est["nominal"]["rudder"][1], est["nominal"]["elevator"][1]
            lines.append(f"| {c} | {br:.4f} | {br / nr:.2f} | {be:.4f} | {be / ne:.2f} |")
        lines.append("")
    out["wall_seconds"] = round(time.time() - t0, 1)
    lines.append(f"Wall time {out['wall_seconds']} s.")
    (HERE / "calibration.json").write_text(json.dumps(out, indent=1) + "\n")
    (HERE / "calibration.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


def reference(base: str) -> dict:
    return json.loads((HERE / "calibration.json").read_text())["bases"][base]["reference"]


def label(base: str, forgetting: float, high: float) -> str:
    return f"{base}-l{forgetting}-m{high:g}"


def search(args) -> None:
    t0 = time.time()
    w = FIN_WEIGHT[args.objective]
    candidates = {label(*g): document(g[0], reference(g[0]), g[1], [0.5, g[2]]) for g in GRIDS[args.objective]}
    controllers = {**candidates, **{f"pid-{b}": f"pid-{b}={p}" for b, p in BASES.items()}}
    rows = fly(controllers, OPERATIONAL, "train", args.limit)["rows"]
    scores = {name: score(rows, name, OPERATIONAL, w) for name in controllers}
    severe = {name: score(rows, name, SEVERE, w) for name in controllers}
    by_condition = {name: {c: score(rows, name, [c], w) for c in OPERATIONAL} for name in controllers}
    out = {
        "objective": args.objective,
        "fin_weight": w,
        "split": "train",
        "limit": args.limit,
        "scores": scores,
        "severe": severe,
        "by_condition": by_condition,
        "wall_seconds": round(time.time() - t0, 1),
    }
    named(args, "search", ".json").write_text(json.dumps(out, indent=1) + "\n")
    for name in sorted(scores, key=scores.get):
        print(f"{name:28s} all {scores[name]:.4f}  severe {severe[name]:.4f}")


def select(args) -> None:
    t0 = time.time()
    found = json.loads(named(args, "search", ".json").read_text())
    w = FIN_WEIGHT[args.objective]
    grid = GRIDS[args.objective]
    ranked = [g for g in sorted(grid, key=lambda g: found["scores"][label(*g)])][: args.top]
    candidates = {label(*g): document(g[0], reference(g[0]), g[1], [0.5, g[2]]) for g in ranked}
    rows = fly(candidates, OPERATIONAL, "validation", None)["rows"]
    scores = {name: score(rows, name, OPERATIONAL, w) for name in candidates}
    best = min(ranked, key=lambda g: scores[label(*g)])
    record = {
        "tool": "experiments/adaptive-pid/run.py",
        "created": dt.datetime.now(dt.UTC).isoformat(timespec="seconds"),
        "fmu_guid": guid(),
        "base_gains": BASES[best[0]],
        "calibration": "the median final estimate on the nominal condition of the robust train split, multiplier 1",
        "objective": "mean over the operational conditions of the mean RMS e + RMS h (m)"
        + (f" + {w:g} x fin RMS (rad)" if w else "")
        + ", a run not completed 10 m",
        "search": f"{len(grid)} candidates (base x forgetting x multiplier bound) on {found['limit']} train "
        "scenarios per condition",
        "selection": f"the best of the {args.top} best train candidates on the validation split",
        "chosen": label(*best),
        "train_score": found["scores"][label(*best)],
        "validation_scores": scores,
    }
    doc = document(best[0], reference(best[0]), best[1], [0.5, best[2]], description=record)
    (ROOT / POLICY[args.objective]).write_text(json.dumps(doc, indent=1) + "\n")
    named(args, "selection", ".json").write_text(
        json.dumps({**record, "wall_seconds": round(time.time() - t0, 1)}, indent=1) + "\n"
    )
    for name in sorted(scores, key=scores.get):
        print(f"{name:28s} validation {scores[name]:.4f}")
    print(f"chosen {label(*best)} -> {POLICY[args.objective]}")


def test(args) -> None:
    done = named(args, "test", ".json.gz")
    if done.exists() and not args.again:
        raise SystemExit(f"{done} exists: the test split was flown (pass --again REASON to fly it again)")
    t0 = time.time()
    controllers = {
        "pid-robust": "pid-robust=policies/pid_robust.json",
        "pid-operational": "pid-operational=policies/pid_operational.json",
        "pid-tuned": "pid-tuned=policies/pid_tuned.json",
        "pid-adaptive": "pid-adaptive=policies/pid_adaptive.json",
    }
    if args.objective != "tracking":  # a new method beside the first: its meeting recorded before it flies
        name = f"pid-adaptive-{args.objective}"
        controllers[name] = f"{name}={POLICY[args.objective]}"
        sealed.meet(HERE, name, [controllers[name]], f"validation split, {named(args, 'selection', '.json').name}")
    doc = fly(controllers, OPERATIONAL, "test", None, baseline="pid-robust")
    doc["flown"] = dt.datetime.now(dt.UTC).isoformat(timespec="seconds")
    doc["again"] = args.again
    doc["wall_seconds"] = round(time.time() - t0, 1)
    with gzip.open(done, "wt") as f:  # the rows, kept (13 MB as text)
        f.write(json.dumps(doc) + "\n")
    write_results(doc, named(args, "results", ".md"))


def write_results(doc: dict, path: Path) -> None:
    rows = doc["rows"]
    labels = list(dict.fromkeys(r["controller"] for r in rows))
    rng = np.random.default_rng(0)

    def paired(c, metric, a, b="pid-robust"):
        x = {r["index"]: r[metric] for r in rows if r["controller"] == a and r["condition"] == c}
        y = {r["index"]: r[metric] for r in rows if r["controller"] == b and r["condition"] == c}
        d = np.array([x[i] - y[i] for i in sorted(x)])
        means = d[rng.integers(0, len(d), (10_000, len(d)))].mean(axis=1)
        lo, hi = np.quantile(means, [0.025, 0.975])
        return d.mean(), lo, hi

    lines = [
        "# The adaptive PID on the robust suite's test split",
        "",
        f"Flown once, {doc['flown']}, by `run.py test` ({doc['wall_seconds']} s), after the choice recorded in",
        f"{path.name.replace('results', 'selection').replace('.md', '.json')} (made on train and validation). Per "
        "condition the 100 test scenarios; the cells are the mean,",
        "and for the others the paired difference against the robust-tuned PID on the same scenarios with its 95%",
        "bootstrap interval over the scenarios (the classical controllers are deterministic: there is no seed level).",
        "",
    ]
    for metric, what in (
        ("rms_e", "RMS e (m)"),
        ("rms_h", "RMS h (m)"),
        ("rms_e_steady", "RMS e, steady part (m)"),
        ("rms_h_steady", "RMS h, steady part (m)"),
        ("fin_rms", "fin RMS (rad)"),
    ):
        lines += [f"## {what}", "", "| condition | " + " | ".join(labels) + " |", "|---|" + "---|" * len(labels)]
        for c in OPERATIONAL:
            cells = []
            for lab in labels:
                v = np.mean([r[metric] for r in rows if r["controller"] == lab and r["condition"] == c])
                if lab == "pid-robust":
                    cells.append(f"{v:.3f}")
                else:
                    m, lo, hi = paired(c, metric, lab)
                    cells.append(f"{v:.3f} ({m:+.3f} [{lo:+.3f}, {hi:+.3f}])")
            lines.append(f"| {c} | " + " | ".join(cells) + " |")
        lines.append("")
    lines += ["## Completion", "", "| condition | " + " | ".join(labels) + " |", "|---|" + "---|" * len(labels)]
    for c in OPERATIONAL:
        cells = [
            f"{np.mean([r['completed'] for r in rows if r['controller'] == lab and r['condition'] == c]):.0%}"
            for lab in labels
        ]
        lines.append(f"| {c} | " + " | ".join(cells) + " |")
    path.write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("stage", choices=["calibrate", "search", "select", "test"])
    p.add_argument("--limit", type=int, default=20, help="train scenarios per condition (default 20)")
    p.add_argument("--top", type=int, default=3, help="train candidates flown on validation (default 3)")
    p.add_argument("--again", default=None, help="fly the test split again, for this reason")
    p.add_argument("--objective", choices=list(FIN_WEIGHT), default="tracking", help="the method (default tracking)")
    args = p.parse_args()
    {"calibrate": calibrate, "search": search, "select": select, "test": test}[args.stage](args)


if __name__ == "__main__":
    main()

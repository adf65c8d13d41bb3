"""Issue 45: the committed pair (policies/cross_track.json, policies/vertical_track.json) distilled into control laws
by symbolic regression, chosen on validation, judged once on the test splits.

`python experiments/distillation/run.py STAGE`:

- `library`: Operon and gplearn on the same data (the pair's own flights, iteration 0 of the loop), formulas of at
  most 20 nodes: the front each finds and its wall time (library.json). This is the measurement behind the choice of
  library.
- `distill`: the DAgger loop (auv_fmu_gym.distill.dagger) at a budget of 20 nodes per fin, one run per SR seed in
  SEEDS, on the TRAIN split of the standard suite (random-calm and random-gauss-markov); each run's fronts, choices
  and wall time (distill-SEED.json).
- `select`: every (seed, budget) pair of laws, the best per fin within the budget on that seed's final fronts, flown
  on the VALIDATION split beside the agents; the choice is the pair with the lowest worst ratio to the agents
  (RMS e and RMS h, mean over the validation scenarios, random-calm and random-gauss-markov), fewer nodes on a
  tie. Written as policies/law_cross_track.json and policies/law_vertical_track.json with the record
  (selection.json, validation.json.gz: every candidate's validation figures, the closed-loop Pareto front).
- `test`: the chosen laws, the agents, the paper's PID, the tuned PID and the robust PID on the TEST splits of the
  standard and the robust suite, once, through the runtime (test-standard.json.gz, test-robust.json.gz,
  results.md); refuses to fly a second time unless `--again REASON` says why.
"""

from __future__ import annotations

import argparse
import datetime as dt
import gzip
import json
import sys
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
sys.path.insert(0, str(ROOT / "python"))

from auv_fmu_gym.distill import dagger, data, regress  # noqa: E402
from auv_fmu_gym.evaluation.controllers import Controller  # noqa: E402
from auv_fmu_gym.evaluation.suite_eval import evaluate_suite  # noqa: E402
from auv_fmu_gym.export import law  # noqa: E402
from auv_fmu_gym.export.policy import NumpyPolicy  # noqa: E402

AGENTS = ["policies/cross_track.json", "policies/vertical_track.json"]
LAWS = ["policies/law_cross_track.json", "policies/law_vertical_track.json"]
CONDITIONS = ["random-calm", "random-gauss-markov"]
SEEDS = [0, 1, 2, 3, 4]
BUDGET = 20
BUDGETS = list(range(4, BUDGET + 1, 2))
DAGGER = {"iterations": 3, "per_iteration": 3, "rows": 20_000}


def agents() -> list[NumpyPolicy]:
    return [NumpyPolicy.load(ROOT / f) for f in AGENTS]


def write_json(path: Path, document) -> None:
    path.write_text(json.dumps(document, indent=1) + "\n")


def library(args) -> None:
    pair = agents()
    flown = data.flights(Controller("agents", pair), data.train_scenarios(CONDITIONS, DAGGER["per_iteration"]))
    rng = np.random.default_rng(0)
    out = {"budget": BUDGET, "rows": DAGGER["rows"], "agents": {}}
    for a in pair:
        X, y = data.label(a, flown)
        pick = rng.choice(len(X), min(DAGGER["rows"], len(X)), replace=False)
        out["agents"][a.agent] = {}
        for lib in regress.LIBRARIES:
            f, seconds = regress.fit(X[pick], y[pick, 0], a.observation_variables, BUDGET, 0, lib)
            out["agents"][a.agent][lib] = {"seconds": round(seconds, 1), "front": [vars(c) for c in f]}
            best = min(f, key=lambda c: c.mse)
            print(f"{a.agent} {lib}: {seconds:.1f} s, best {best.nodes} nodes mse {best.mse:.5f}: {best.text}")
    write_json(HERE / "library.json", out)


def distill(args) -> None:
    for seed in args.seeds:
        t0 = time.time()
        run = dagger.run(agents(), CONDITIONS, BUDGET, seed=seed, **DAGGER)
        run["wall_seconds"] = round(time.time() - t0, 1)
        write_json(HERE / f"distill-{seed}.json", run)
        print(f"seed {seed}: {run['wall_seconds']} s", flush=True)


def candidates() -> dict[str, list[dict]]:
    """label -> the pair of chosen candidates, for every seed and budget (duplicates flown once)."""
    out, seen = {}, {}
    for seed in SEEDS:
        run = json.loads((HERE / f"distill-{seed}.json").read_text())
        fronts = [[regress.Candidate(**c) for c in f] for f in run["fronts"]]
        for budget in BUDGETS:
            try:
                pair = dagger.choose(fronts, budget)
            except ValueError:
                continue
            key = tuple(c.text for c in pair)
            if key in seen:
                out[seen[key]]["also"].append([seed, budget])
                continue
            label = f"s{seed}-b{budget}"
            seen[key] = label
            out[label] = {"seed": seed, "budget": budget, "laws": [vars(c) for c in pair], "also": []}
    return out


def law_controller(label: str, laws: list[dict]) -> Controller:
    meta = {"distilled_from": AGENTS}
    return Controller(label, [dagger.law_policy(a, [c["text"]], meta) for a, c in zip(agents(), laws, strict=True)])


def mean(rows, label, metric):
    return float(np.mean([r[metric] for r in rows if r["controller"] == label]))


def select(args) -> None:
    cands = candidates()
    controllers = [Controller("agents", agents())] + [law_controller(k, v["laws"]) for k, v in cands.items()]
    t0 = time.time()
    doc = evaluate_suite(controllers, "standard", "validation", CONDITIONS, backend="python", baseline="agents")
    rows = doc["rows"]
    base = {m: mean(rows, "agents", m) for m in ("rms_e", "rms_h")}
    table = []
    for k, v in cands.items():
        ratio = {m: mean(rows, k, m) / base[m] for m in ("rms_e", "rms_h")}
        nodes = [c["nodes"] for c in v["laws"]]
        completed = float(np.mean([r["completed"] for r in rows if r["controller"] == k]))
        table.append({"label": k, **v, "nodes": nodes, "ratio": ratio, "completed": completed,
                      "worst": max(ratio.values()) if completed == 1.0 else float("inf")})  # fmt: skip
    table.sort(key=lambda t: (t["worst"], sum(t["nodes"])))
    chosen = table[0]
    for path, agent, c in zip(LAWS, agents(), chosen["laws"], strict=True):
        meta = {
            "distilled_from": AGENTS[LAWS.index(path)],
            "nodes": [c["nodes"]],
            "seed": chosen["seed"],
            "budget": chosen["budget"],
            "chosen_by": "experiments/distillation/run.py select (standard suite, validation split)",
        }
        law.save(law.document(agent.document, [c["text"]], meta), ROOT / path)
    with gzip.open(HERE / "validation.json.gz", "wt") as f:
        f.write(json.dumps(doc) + "\n")
    write_json(
        HERE / "selection.json",
        {
            "chosen": chosen,
            "agents": base,
            "rule": "lowest worst ratio (RMS e, RMS h against the agents, mean over validation), all completed; "
            "fewer nodes on a tie",
            "written": dt.datetime.now(dt.UTC).isoformat(timespec="seconds"),
            "wall_seconds": round(time.time() - t0, 1),
            "candidates": table,
        },
    )
    for t in table[:10]:
        print(t["label"], t["nodes"], {m: round(r, 3) for m, r in t["ratio"].items()}, t["completed"])


def test(args) -> None:
    from auv_fmu_gym.evaluation.suite_eval import evaluate_suite as flies

    done = [HERE / f"test-{s}.json.gz" for s in ("standard", "robust")]
    if any(d.exists() for d in done) and not args.again:
        raise SystemExit("the test splits were flown (test-*.json.gz): pass --again REASON to fly them again")
    controllers = [
        "laws=" + "+".join(LAWS),
        "agents=" + "+".join(AGENTS),
        "pid",
        "pid-tuned=policies/pid_tuned.json",
        "pid-robust=policies/pid_robust.json",
    ]
    for suite, path in zip(("standard", "robust"), done, strict=True):
        t0 = time.time()
        doc = flies(controllers, suite, "test", backend="runtime", threads=2, baseline="agents")
        doc["flown"] = dt.datetime.now(dt.UTC).isoformat(timespec="seconds")
        doc["again"] = args.again
        doc["wall_seconds"] = round(time.time() - t0, 1)
        with gzip.open(path, "wt") as f:
            f.write(json.dumps(doc) + "\n")
        print(f"{suite}: {doc['wall_seconds']} s", flush=True)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("stage", choices=["library", "distill", "select", "test"])
    p.add_argument("--seeds", type=int, nargs="*", default=SEEDS)
    p.add_argument("--again", default=None, help="why the test splits are flown a second time")
    args = p.parse_args()
    {"library": library, "distill": distill, "select": select, "test": test}[args.stage](args)


if __name__ == "__main__":
    main()

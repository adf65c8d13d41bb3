"""Issue 45: committed agents distilled into control laws by symbolic regression, chosen on validation, judged once
on the test splits. A FAMILY is what is distilled (FAMILIES): `pair`, the PID-assisted pair
(policies/cross_track.json, policies/vertical_track.json), or `residual`, the residual agents on the robust-tuned
PID.

`python experiments/distillation/run.py STAGE [--family pair|residual]` (the runtime at target/release):

- `library`: Operon and gplearn on the same data (the agents' own flights, iteration 0 of the loop), formulas of at
  most 20 nodes: the front each finds and its wall time (library-FAMILY.json). This is the measurement behind the
  choice of library.
- `distill`: the DAgger loop (auv_fmu_gym.distill.dagger) at a budget of 20 nodes per fin, one run per SR seed in
  SEEDS, on the TRAIN split of the family's suite and conditions; each run's fronts, choices and wall time
  (distill-FAMILY-SEED.json).
- `select`: every (seed, budget) pair of laws, the best per fin within the budget on that seed's final fronts, flown
  on the VALIDATION split beside the agents; the choice is the pair with the lowest worst ratio to the agents
  (RMS e and RMS h, mean over the validation scenarios of the family's conditions), every run completed, fewer
  nodes on a tie. Written as the family's `laws` files in policies/ with the record (selection-FAMILY.json,
  validation-FAMILY.json.gz: every candidate's validation rows, the closed-loop front).
- `test`: the chosen laws, the agents, the paper's PID, the tuned PID and the robust PID on the TEST splits of the
  standard and the robust suite, once, through the runtime (test-standard-FAMILY.json.gz,
  test-robust-FAMILY.json.gz); refuses to fly a second time unless `--again REASON` says why.

`report.py` writes results.md and figures/ from these records.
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
from auv_fmu_gym.evaluation import sealed  # noqa: E402
from auv_fmu_gym.evaluation.controllers import Controller  # noqa: E402
from auv_fmu_gym.evaluation.suite_eval import evaluate_suite  # noqa: E402
from auv_fmu_gym.export import law  # noqa: E402
from auv_fmu_gym.export.policy import NumpyPolicy  # noqa: E402

# What is distilled: the agents, where the laws go, the gains beneath them, and the suite and conditions they are
# distilled (train), chosen (validation) and judged on (test).
FAMILIES = {
    "pair": {
        "agents": ["policies/cross_track.json", "policies/vertical_track.json"],
        "laws": ["policies/law_cross_track.json", "policies/law_vertical_track.json"],
        "gains": None,
        "suite": "standard",
        "conditions": ["random-calm", "random-gauss-markov"],
    },
    # the residual agents correct the robust-tuned PID, and were chosen on the robust suite (policies/README.md)
    "residual": {
        "agents": ["policies/residual_rudder.json", "policies/residual_elevator.json"],
        "laws": ["policies/law_residual_rudder.json", "policies/law_residual_elevator.json"],
        "gains": "policies/pid_robust.json",
        "suite": "robust",
        "conditions": ["mismatch-30", "all"],
    },
}
SEEDS = [0, 1, 2, 3, 4]
BUDGET = 20
BUDGETS = list(range(4, BUDGET + 1, 2))
DAGGER = {"iterations": 3, "per_iteration": 3, "rows": 8_000, "effort": 0.4}


def agents(family: dict) -> list[NumpyPolicy]:
    return [NumpyPolicy.load(ROOT / f) for f in family["agents"]]


def gains(family: dict) -> dict[str, float]:
    return json.loads((ROOT / family["gains"]).read_text())["gains"] if family["gains"] else {}


def record(args, stage: str, seed: int | None = None) -> Path:
    name = f"{stage}-{args.family}" + (f"-{seed}" if seed is not None else "")
    return HERE / name


def write_json(path: Path, document) -> None:
    path.write_text(json.dumps(document, indent=1) + "\n")


def library(args) -> None:
    family = FAMILIES[args.family]
    pair = agents(family)
    scenarios = data.train_scenarios(family["conditions"], DAGGER["per_iteration"], 0, family["suite"])
    flown = data.flights(Controller("agents", pair, gains=gains(family)), scenarios)
    rng = np.random.default_rng(0)
    out = {"budget": BUDGET, "rows": DAGGER["rows"], "agents": {}}
    for a in pair:
        X, y = data.label(a, flown)
        pick = rng.choice(len(X), min(DAGGER["rows"], len(X)), replace=False)
        out["agents"][a.agent] = {}
        for lib in regress.LIBRARIES:
            f, seconds = regress.fit(X[pick], y[pick, 0], a.observation_variables, BUDGET, 0, lib)  # effort 1 each
            out["agents"][a.agent][lib] = {"seconds": round(seconds, 1), "front": [vars(c) for c in f]}
            best = min(f, key=lambda c: c.mse)
            print(f"{a.agent} {lib}: {seconds:.1f} s, best {best.nodes} nodes mse {best.mse:.5f}: {best.text}")
    write_json(record(args, "library").with_suffix(".json"), out)


def distill(args) -> None:
    family = FAMILIES[args.family]
    for seed in args.seeds:
        t0 = time.time()
        run = dagger.run(
            agents(family), family["conditions"], BUDGET, seed=seed, gains=gains(family), suite=family["suite"],
            **DAGGER,
        )  # fmt: skip
        run["wall_seconds"] = round(time.time() - t0, 1)
        write_json(record(args, "distill", seed).with_suffix(".json"), run)
        print(f"seed {seed}: {run['wall_seconds']} s", flush=True)


def candidates(args) -> dict[str, dict]:
    """label -> the pair of chosen candidates, for every seed and budget (duplicates flown once)."""
    out, seen = {}, {}
    for seed in SEEDS:
        run = json.loads(record(args, "distill", seed).with_suffix(".json").read_text())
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


def law_controller(family: dict, label: str, laws: list[dict]) -> Controller:
    meta = {"distilled_from": family["agents"]}
    policies = [dagger.law_policy(a, [c["text"]], meta) for a, c in zip(agents(family), laws, strict=True)]
    return Controller(label, policies, gains=gains(family))


def mean(rows, label, metric):
    return float(np.mean([r[metric] for r in rows if r["controller"] == label]))


def select(args) -> None:
    family = FAMILIES[args.family]
    cands = candidates(args)
    controllers = [Controller("agents", agents(family), gains=gains(family))]
    controllers += [law_controller(family, k, v["laws"]) for k, v in cands.items()]
    t0 = time.time()
    doc = evaluate_suite(
        controllers, family["suite"], "validation", family["conditions"], backend="runtime", threads=2,
        baseline="agents",
    )  # fmt: skip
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
    for path, source, agent, c in zip(family["laws"], family["agents"], agents(family), chosen["laws"], strict=True):
        meta = {
            "distilled_from": source,
            "nodes": [c["nodes"]],
            "seed": chosen["seed"],
            "budget": chosen["budget"],
            "chosen_by": f"experiments/distillation/run.py select --family {args.family} "
            f"({family['suite']} suite, validation split)",
            **({"gains": family["gains"]} if family["gains"] else {}),
        }
        law.save(law.document(agent.document, [c["text"]], meta), ROOT / path)
    with gzip.open(record(args, "validation").with_suffix(".json.gz"), "wt") as f:
        f.write(json.dumps(doc) + "\n")
    write_json(
        record(args, "selection").with_suffix(".json"),
        {
            "chosen": chosen,
            "agents": base,
            "suite": family["suite"],
            "conditions": family["conditions"],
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
    family = FAMILIES[args.family]
    done = [record(args, f"test-{s}").with_suffix(".json.gz") for s in ("standard", "robust")]
    if any(d.exists() for d in done) and not args.again:
        raise SystemExit("the test splits were flown (test-*.json.gz): pass --again REASON to fly them again")
    under = [family["gains"]] if family["gains"] else []
    controllers = [
        "laws=" + "+".join(under + family["laws"]),
        "agents=" + "+".join(under + family["agents"]),
        "pid",
        "pid-tuned=policies/pid_tuned.json",
        "pid-robust=policies/pid_robust.json",
    ]
    sealed.meet(HERE, f"laws-{args.family}", controllers[:1], f"validation split, selection-{args.family}.json")
    for suite, path in zip(("standard", "robust"), done, strict=True):
        t0 = time.time()
        doc = evaluate_suite(controllers, suite, "test", backend="runtime", threads=2, baseline="agents")
        doc["flown"] = dt.datetime.now(dt.UTC).isoformat(timespec="seconds")
        doc["again"] = args.again
        doc["wall_seconds"] = round(time.time() - t0, 1)
        with gzip.open(path, "wt") as f:
            f.write(json.dumps(doc) + "\n")
        print(f"{suite}: {doc['wall_seconds']} s", flush=True)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("stage", choices=["library", "distill", "select", "test"])
    p.add_argument("--family", choices=list(FAMILIES), default="pair")
    p.add_argument("--seeds", type=int, nargs="*", default=SEEDS)
    p.add_argument("--again", default=None, help="why the test splits are flown a second time")
    args = p.parse_args()
    {"library": library, "distill": distill, "select": select, "test": test}[args.stage](args)


if __name__ == "__main__":
    main()

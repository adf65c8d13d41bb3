"""Issue 12, "Out-track the PID": vertical-track agents of the new presets paired with the committed cross-track
agent, selected on the validation split, reported on the test split against the PID.

Usage: python experiments/outtrack/analyze.py --stage validation|test [--out OUT_DIR] (after run.sh has exported
the agents to experiments/outtrack/policies/; $AUV_FMU the FMU they were exported for).

The test split is sealed (auv_fmu_gym.evaluation.sealed): `--stage validation` flies only the validation split and
writes the choice (chosen.json, validation.md); `--stage test` reads that choice, records each method's meeting with
the test split in test-flights.json (refused if a method met it before with other files), and only then flies it.

Pairs: the committed cross-track agent (`policies/cross_track.json` at the start of this experiment, copied to
policies/ct.json: `metres` seed 0) with each vertical-track agent `policies/vt-METHOD-seedK.json`; `committed`
is the committed pair (policies/vertical_track.json copied to policies/vt-committed.json, `metres-smooth` seed 0).

1. Selection (`--stage validation`), on the validation split only (random-calm and random-gauss-markov, 10 paths
   each): the pair with the lowest mean RMS e + RMS h with every scenario completed (experiments/metres-pairs'
   rule). The validation table also gives each pair's mean RMS e and RMS h per condition beside the PID's.
2. The test split (`--stage test`): the PID, the committed pair and every pair on the test path (calm, current)
   and the 100 random 12-waypoint paths of random-calm, random-gauss-markov and random-constant-0.5.
3. Statistics: per pair the paired differences against the PID with the runtime's 95% bootstrap intervals over
   the scenarios; per method the interquartile mean over (seed, scenario) with rliable's stratified bootstrap.
"""

from __future__ import annotations

import re
from pathlib import Path

from auv_fmu_gym import suite
from auv_fmu_gym.evaluation import sealed
from auv_fmu_gym.evaluation.seeds import fmt, iqm, paired_matrix, write_report

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
SELECT_ON = ["random-calm", "random-gauss-markov"]
TEST_CONDITIONS = ["test-path-calm", "test-path-current", "random-calm", "random-gauss-markov", "random-constant-0.5"]
RANDOM = ["random-calm", "random-gauss-markov", "random-constant-0.5"]
METRICS = ("rms_e", "rms_h", "fin_rms")
CT = HERE / "policies/ct.json"


def candidates() -> dict[str, list[tuple[str, str]]]:
    """method -> [(label, controller spec)] for every vertical-track file in policies/."""
    methods: dict[str, list[tuple[str, str]]] = {}
    committed = HERE / "policies/vt-committed.json"
    if committed.is_file():
        methods["committed"] = [("committed", f"committed={CT}+{committed}")]
    for f in sorted((HERE / "policies").glob("vt-*-seed*.json")):
        m = re.fullmatch(r"vt-(.+)-seed(\d+)\.json", f.name)
        method, k = m.group(1), int(m.group(2))
        methods.setdefault(method, []).append((f"{method}-{k}", f"{method}-{k}={CT}+{f}"))
    return methods


def main(out: Path) -> None:
    """Stage 2: the test split, once the choice is fixed (chosen.json) and each method's meeting recorded."""
    methods = candidates()
    pairs = [p for ps in methods.values() for p in ps]
    choice, selection = sealed.chosen(out)
    chosen = next((label, spec) for label, spec in pairs if label == choice["pair"])
    for method, ps in methods.items():
        sealed.meet(out, method, [s for _, s in ps], f"validation split, {sealed.CHOICE}: {choice['chosen_on']}")

    # 2. The test split.
    document = suite.fly_suite(["pid"] + [s for _, s in pairs], split="test", conditions=TEST_CONDITIONS, threads=2)
    rows = document["rows"]
    (out / "statistics.json").write_text(
        suite.strict_json({k: v for k, v in document.items() if k != "rows"} | {"chosen_pair": chosen[1]})
    )

    # 3. Tables.
    groups = {(g["controller"], g["condition"]): g for g in document["statistics"]}

    def cell(g, metric):
        p = g["paired"]["metrics"][metric]
        return f"{p['mean_diff']:+.3f} [{p['ci_low']:+.3f}, {p['ci_high']:+.3f}]"

    report = [
        "# Out-track the PID: vertical-track agents paired with the committed cross-track agent (analyze.py)",
        "",
        "## Selection (validation split, random-calm and random-gauss-markov, 10 paths each)",
        "",
        selection,
        "",
        "## Test split: each pair minus the PID on the same scenarios, mean [95% interval over the scenarios]",
        "",
        "| pair | condition | completed | RMS e m | RMS h m | d RMS e vs PID | d RMS h vs PID | d fin RMS | mean h m |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for label, _ in [("pid", "pid"), *pairs]:
        for cond in TEST_CONDITIONS:
            g = groups[(label, cond)]
            m = g["metrics"]
            diffs = f"{cell(g, 'rms_e')} | {cell(g, 'rms_h')} | {cell(g, 'fin_rms')}" if label != "pid" else "| |"
            report.append(
                f"| {label} | {cond} | {g['completed']}/{g['scenarios']} | {m['rms_e']['mean']:.3f} | "
                f"{m['rms_h']['mean']:.3f} | {diffs} | {m['mean_h']['mean']:+.3f} |"
            )
    report += [
        "",
        "## Across seeds: interquartile mean of (pair - PID) over (seed, scenario), rliable's stratified bootstrap",
        "95% interval",
        "",
        "| method | seeds | condition | d RMS e m | d RMS h m | d fin RMS |",
        "|---|---|---|---|---|---|",
    ]
    summary = {"chosen": chosen[0]}
    for method, ps in methods.items():
        labels = [c for c, _ in ps]
        for cond in RANDOM:
            figures = {m: iqm(paired_matrix(rows, labels, "pid", cond, m)) for m in METRICS}
            summary[f"{method}/pid/{cond}"] = figures
            report.append(
                f"| {method} | {len(labels)} | {cond} | " + " | ".join(fmt(figures[m]) for m in METRICS) + " |"
            )
    print(write_report(out, report, summary, "seeds.json"))


def select(out: Path) -> None:
    """Stage 1: the choice on the validation split (`sealed.choose`)."""
    sealed.choose(
        out, [p for ps in candidates().values() for p in ps], SELECT_ON, roles=("cross_track", "vertical_track")
    )


if __name__ == "__main__":
    sealed.stages(__doc__.splitlines()[0], HERE, select, main)

"""PID-assisted pairs (cross-track + vertical-track agents + the PI surge) against the paper's PID and a tuned PID.

Usage: python experiments/metres-pairs/analyze.py --stage validation|test [--out OUT_DIR] (after run.sh has trained
and exported the agents). The test split is sealed (auv_fmu_gym.evaluation.sealed): `--stage validation` flies only
the validation split and writes the choice (chosen.json, validation.md); `--stage test` reads it, records each
method's meeting with the test split in test-flights.json (refused if a method met it before with other files),
and only then flies it.

Methods (pairs of seed k: the cross-track agent of seed k with the vertical-track agent of seed k):
- `metres`: both agents of the `metres` preset (seeds 0-4);
- `smooth`: the `metres` cross-track agent with a `metres-smooth` vertical-track agent (the seeds trained);
- `paper`: both agents of experiments/fast-seeds, the `fast` preset with the paper's reward (the reward
  ablation: the same preset but for the reward and the selection score);
- `metres-ct`: the metres cross-track agents alone, the PID on the elevator.

1. Selection (`--stage validation`), on the validation split only: every metres and smooth pair flies random-calm and
   random-gauss-markov; the pair with the lowest mean RMS e + RMS h (every scenario completed) is the one that
   `policies/` commits.
2. The test split (`--stage test`): the PID, the tuned PID and every pair, on the test path (calm, current) and 100
   random 12-waypoint paths in calm water, the Gauss-Markov current and a 0.5 m/s constant current.
3. Statistics: per pair the paired differences against the PID (and the tuned PID) with their 95% bootstrap
   intervals over the scenarios; per method, the interquartile mean of the paired differences over
   (seed, scenario) with rliable's stratified-bootstrap 95% interval.
"""

from __future__ import annotations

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
FAST = ROOT / "experiments/fast-seeds/policies"
# method: (cross-track file of seed k, vertical-track file of seed k)
METHODS = {
    "metres": (HERE / "policies/ct-seed{k}.json", HERE / "policies/vt-seed{k}.json"),
    "smooth": (HERE / "policies/ct-seed{k}.json", HERE / "policies/vt-smooth-seed{k}.json"),
    "paper": (FAST / "ct-seed{k}.json", FAST / "vt-seed{k}.json"),
    # The metres cross-track agents alone (the PID on the elevator): what the pair's RMS e owes to them.
    "metres-ct": (HERE / "policies/ct-seed{k}.json", None),
}
SELECTABLE = ("metres", "smooth")


def pairs(method: str) -> list[tuple[str, str]]:
    """(label, controller spec) of every seed of `method` whose two files exist."""
    ct, vt = METHODS[method]
    out = []
    for k in range(10):
        a = Path(str(ct).format(k=k))
        if vt is None:
            if a.is_file():
                out.append((f"{method}{k}", f"{method}{k}={a}"))
            continue
        b = Path(str(vt).format(k=k))
        if a.is_file() and b.is_file():
            out.append((f"{method}-pair{k}", f"{method}-pair{k}={a}+{b}"))
    return out


def methods_of() -> dict[str, list[tuple[str, str]]]:
    return {m: p for m, p in ((m, pairs(m)) for m in METHODS) if p}


def main(out: Path) -> None:
    """Stage 2: the test split, once the choice is fixed (chosen.json) and each method's meeting recorded."""
    tuned = ROOT / "policies/pid_tuned.json"
    methods = methods_of()
    choice, selection = sealed.chosen(out)
    chosen = next((label, spec) for m in SELECTABLE for label, spec in methods.get(m, []) if label == choice["pair"])
    for method, p in methods.items():
        sealed.meet(out, method, [spec for _, spec in p], f"validation split, {sealed.CHOICE}: {choice['chosen_on']}")

    # 2. The test split.
    controllers = ["pid", f"pid-tuned={tuned}"] + [spec for p in methods.values() for _, spec in p]
    document = suite.fly_suite(controllers, split="test", conditions=TEST_CONDITIONS, threads=2, baseline="pid")
    rows = document["rows"]
    against_tuned = suite.statistics(document, baseline="pid-tuned")
    kept = {k: v for k, v in document.items() if k != "rows"}
    (out / "statistics.json").write_text(suite.strict_json(kept | {"chosen_pair": chosen[1]}))
    vs_tuned = {k: v for k, v in against_tuned.items() if k != "rows"}
    (out / "statistics-vs-tuned.json").write_text(suite.strict_json(vs_tuned))

    # 3. Tables.
    groups = {(g["controller"], g["condition"]): g for g in document["statistics"]}
    tuned_groups = {(g["controller"], g["condition"]): g for g in against_tuned["statistics"]}
    report = [
        "# PID-assisted pairs against the PID (generated by analyze.py)",
        "",
        "## Selection (validation split, random-calm and random-gauss-markov, 10 paths each)",
        "",
        selection,
        "",
        "## Test split: each controller's mean (95% bootstrap interval over the scenarios)",
        "",
        "| controller | condition | completed | RMS e m | RMS h m | fin RMS | mean h m |",
        "|---|---|---|---|---|---|---|",
    ]
    shown = ["pid", "pid-tuned", chosen[0]] + [p[0][0] for m, p in methods.items() if p[0][0] != chosen[0]]
    for c in shown:
        for cond in TEST_CONDITIONS:
            g = groups[(c, cond)]
            m = g["metrics"]
            cells = " | ".join(f"{m[x]['mean']:.3f} [{m[x]['ci_low']:.3f}, {m[x]['ci_high']:.3f}]" for x in METRICS)
            report.append(
                f"| {c} | {cond} | {g['completed']}/{g['scenarios']} | {cells} | {m['mean_h']['mean']:+.3f} |"
            )
    report += [
        "",
        "## Test split: each pair minus the PID on the same scenarios, mean [95% interval], and minus the tuned PID",
        "",
        "| pair | condition | d RMS e vs PID | d RMS h vs PID | d RMS e vs tuned | d RMS h vs tuned | completed |",
        "|---|---|---|---|---|---|---|",
    ]

    def cell(g, metric):
        p = g["paired"]["metrics"][metric]
        return f"{p['mean_diff']:+.3f} [{p['ci_low']:+.3f}, {p['ci_high']:+.3f}]"

    for p in methods.values():
        for c, _ in p:
            for cond in TEST_CONDITIONS:
                g, t = groups[(c, cond)], tuned_groups[(c, cond)]
                report.append(
                    f"| {c} | {cond} | {cell(g, 'rms_e')} | {cell(g, 'rms_h')} | {cell(t, 'rms_e')} "
                    f"| {cell(t, 'rms_h')} | {g['completed']}/{g['scenarios']} |"
                )
    report += [
        "",
        "## Across seeds: interquartile mean of (pair - baseline) over (seed, scenario), rliable's stratified",
        "bootstrap 95% interval",
        "",
        "| method | seeds | baseline | condition | d RMS e m | d RMS h m | d fin RMS |",
        "|---|---|---|---|---|---|---|",
    ]
    summary = {}
    for method, p in methods.items():
        labels = [c for c, _ in p]
        for base in ("pid", "pid-tuned"):
            for cond in RANDOM:
                figures = {m: iqm(paired_matrix(rows, labels, base, cond, m)) for m in METRICS}
                summary[f"{method}/{base}/{cond}"] = figures
                report.append(
                    f"| {method} | {len(labels)} | {base} | {cond} | "
                    + " | ".join(fmt(figures[m]) for m in METRICS)
                    + " |"
                )
    text = write_report(out, report, summary, "seeds.json")
    print(text)


def select(out: Path) -> None:
    """Stage 1: the choice on the validation split (`sealed.choose`)."""
    sealed.choose(
        out,
        [p for m in SELECTABLE for p in methods_of().get(m, [])],
        SELECT_ON,
        roles=("cross_track", "vertical_track"),
    )


if __name__ == "__main__":
    sealed.stages(__doc__.splitlines()[0], HERE, select, main)

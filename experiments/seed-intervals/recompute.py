"""The multi-seed claims of docs/RESULTS.md ("The committed agents, in short") with intervals that resample seeds,
beside the intervals published (issue 24).

Usage: python experiments/seed-intervals/recompute.py OUT_DIR

The published intervals are rliable's stratified bootstrap over (seed, scenario), which resamples runs within fixed
scenarios and, with few seeds, is about as narrow as one seed's. This flies the committed agents of each claim
again on the standard suite's test split (the same scenarios as the published figures; nothing is chosen here, so
this is a recomputation of published claims, not a selection), and reports for each claim the IQM of the paired
differences against the paper's PID with (a) rliable's stratified interval, which reproduces the published one,
and (b) the two-level bootstrap of `auv_fmu_gym.evaluation.seeds.two_level` (seeds, then scenarios within each
seed). With fewer than five seeds there is no interval: the per-seed values instead.

Some of these policies were exported for older vehicle GUIDs (experiments/metres-pairs and e2e-seeds: {8c4e3f2a-...},
from before three interface changes, each shown to leave the committed controllers' test rows identical). They fly
here from temporary copies stamped for the current FMU; the committed files stay as they are. Whether their
behaviour is unchanged shows in the table itself: the recomputed rliable interval must equal the published one.
"""

from __future__ import annotations

import gzip
import json
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from auv_fmu_gym import suite
from auv_fmu_gym.evaluation.seeds import (
    fmt,
    iqm,
    paired_matrix,
    two_level,
    write_report,
)
from auv_fmu_gym.export.policy import restamp, save
from auv_fmu_gym.fmu import load_model
from auv_fmu_gym.training import provenance

ROOT = Path(__file__).resolve().parents[2]
CONDITIONS = [
    "random-calm",
    "random-gauss-markov",
    "random-constant-0.5",
    "random-constant-1.0",
    "test-path-current",
]


def policy(path: str) -> str:
    return str(ROOT / path)


# The methods, by the name the results table gives them.
SB3_CT = "metres cross-track agents + PID elevator (experiments/metres-pairs)"
CO2M = "metres-gaussian-co 2M pairs (experiments/outtrack)"
RLLIB_CT = "metres cross-track agents on RLlib + PID elevator (experiments/rllib-vs-sb3)"
PAPER = "paper-reward pairs, fast preset (experiments/fast-seeds)"
E2E = "end-to-end agents, fast preset (experiments/e2e-seeds)"

METHODS = {
    # docs/RESULTS.md: "The cross-track agents trained with the track error in metres out-track the paper's PID, ..."
    SB3_CT: [(f"ct-s{i}", policy(f"experiments/metres-pairs/policies/ct-seed{i}.json")) for i in range(5)],
    # docs/RESULTS.md: "Over the three seeds of its method" (the committed pair's, metres-gaussian-co at 2M steps)
    CO2M: [
        (
            f"co2m-s{i}",
            policy("experiments/outtrack/policies/ct.json")
            + "+"
            + policy(f"experiments/outtrack/policies/vt-gaussian-co2m-seed{i}.json"),
        )
        for i in range(3)
    ],
    # docs/RESULTS.md section 7: the same preset on RLlib
    RLLIB_CT: [
        (
            f"ct-rllib-s{i}",
            policy(f"experiments/rllib-vs-sb3/policies/ct-rllib-seed{i}.json"),
        )
        for i in range(5)
    ],
    # docs/RESULTS.md, "The committed agents, in short" and section 3: the pairs trained with the paper's reward
    PAPER: [
        (
            f"paper-s{i}",
            policy(f"experiments/fast-seeds/policies/ct-seed{i}.json")
            + "+"
            + policy(f"experiments/fast-seeds/policies/vt-seed{i}.json"),
        )
        for i in range(5)
    ],
    # docs/RESULTS.md: "End to end, over five seeds"
    E2E: [(f"e2e-s{i}", policy(f"experiments/e2e-seeds/policies/e2e-seed{i}.json")) for i in range(5)],
}
# The methods of docs/RESULTS.md's other multi-seed rows (section 3's pairs, section 4's end-to-end RMS h, section
# 5's offsets, section 6's variants): the two-level interval where there are five seeds, the per-seed values
# where there are three.
METRES_PAIRS = "metres pairs (experiments/metres-pairs)"
SMOOTH_PAIRS = "metres CT + metres-smooth VT pairs (experiments/metres-pairs)"
CALM_TRAINED = "metres-calm pairs, calm-trained (experiments/current)"
CURRENT_TRAINED = "metres pairs, current-trained (experiments/current)"
OUTTRACK = {
    "metres-gaussian 1M pairs (experiments/outtrack)": "vt-gaussian1m",
    "metres-gaussian 2M pairs (experiments/outtrack)": "vt-gaussian2m",
    "metres-gaussian-wide 1M pairs (experiments/outtrack)": "vt-gaussian-wide",
    "metres-gaussian-co 1M pairs (experiments/outtrack)": "vt-gaussian-co",
}


def pairs_of(folder: str, ct: str, vt: str, seeds: int, label: str) -> list[tuple[str, str]]:
    return [
        (
            f"{label}-s{i}",
            policy(f"{folder}/{ct.format(i=i)}") + "+" + policy(f"{folder}/{vt.format(i=i)}"),
        )
        for i in range(seeds)
    ]


METHODS |= {
    METRES_PAIRS: pairs_of(
        "experiments/metres-pairs/policies",
        "ct-seed{i}.json",
        "vt-seed{i}.json",
        5,
        "mp",
    ),
    SMOOTH_PAIRS: pairs_of(
        "experiments/metres-pairs/policies",
        "ct-seed{i}.json",
        "vt-smooth-seed{i}.json",
        3,
        "sp",
    ),
    CALM_TRAINED: pairs_of(
        "experiments/current/policies",
        "metres-calm-CrossTrack-seed{i}.json",
        "metres-calm-VerticalTrack-seed{i}.json",
        3,
        "calm",
    ),
    CURRENT_TRAINED: pairs_of(
        "experiments/current/policies",
        "metres-CrossTrack-seed{i}.json",
        "metres-VerticalTrack-seed{i}.json",
        3,
        "cur",
    ),
} | {
    method: pairs_of("experiments/outtrack/policies", "ct.json", stem + "-seed{i}.json", 3, stem)
    for method, stem in OUTTRACK.items()
}
# The tuned PID, the baseline of some claims (a gains file: the runtime's PID with its gains).
TUNED = "pid-tuned"
TUNED_SPEC = f"{TUNED}={policy('policies/pid_tuned.json')}"
# (method, condition, metric, the interval the docs publish, baseline): baseline "pid" or TUNED pairs each seed's
# rows with that controller's on the same scenarios; None takes the levels themselves (section 5's offsets).
CLAIMS = [
    (SB3_CT, "random-calm", "rms_e", "-0.058 [-0.060, -0.056]", "pid"),
    (SB3_CT, "random-gauss-markov", "rms_e", "-0.034 [-0.037, -0.031]", "pid"),
    (SB3_CT, "random-constant-0.5", "rms_e", "-0.044 [-0.047, -0.041]", "pid"),
    (SB3_CT, "random-calm", "fin_rms", "+0.017 [+0.016, +0.017]", "pid"),
    (SB3_CT, "random-gauss-markov", "fin_rms", "+0.014 [+0.014, +0.015]", "pid"),
    (SB3_CT, "random-calm", "rms_e", "+0.030 [+0.028, +0.032]", TUNED),
    (SB3_CT, "random-calm", "rms_h", "+0.028 [+0.028, +0.028]", TUNED),
    (SB3_CT, "random-calm", "fin_rms", "-0.051 [-0.052, -0.051]", TUNED),
    (METRES_PAIRS, "random-calm", "rms_e", "-0.014 [-0.023, -0.004]", "pid"),
    (METRES_PAIRS, "random-calm", "rms_h", "+0.716 [+0.675, +0.759]", "pid"),
    (METRES_PAIRS, "random-calm", "fin_rms", "+0.097 [+0.079, +0.117]", "pid"),
    (METRES_PAIRS, "random-gauss-markov", "rms_e", "-0.000 [-0.006, +0.006]", "pid"),
    (METRES_PAIRS, "random-gauss-markov", "rms_h", "+0.779 [+0.738, +0.819]", "pid"),
    (METRES_PAIRS, "random-gauss-markov", "fin_rms", "+0.065 [+0.054, +0.077]", "pid"),
    (SMOOTH_PAIRS, "random-calm", "rms_e", "-0.038 [-0.049, -0.024]", "pid"),
    (SMOOTH_PAIRS, "random-calm", "rms_h", "+0.371 [+0.319, +0.427]", "pid"),
    (SMOOTH_PAIRS, "random-calm", "fin_rms", "+0.092 [+0.082, +0.103]", "pid"),
    (SMOOTH_PAIRS, "random-gauss-markov", "rms_e", "-0.006 [-0.016, +0.005]", "pid"),
    (SMOOTH_PAIRS, "random-gauss-markov", "rms_h", "+0.449 [+0.405, +0.494]", "pid"),
    (SMOOTH_PAIRS, "random-gauss-markov", "fin_rms", "+0.101 [+0.090, +0.113]", "pid"),
    (CO2M, "random-calm", "rms_h", "-0.011 [-0.012, -0.010]", "pid"),
    (CO2M, "random-gauss-markov", "rms_h", "-0.010 [-0.010, -0.009]", "pid"),
    (CO2M, "random-calm", "rms_e", "-0.072 [-0.073, -0.072]", "pid"),
    (CO2M, "random-calm", "fin_rms", "+0.029 [+0.029, +0.030]", "pid"),
    *[
        row
        for method, published in zip(
            OUTTRACK,
            [
                (
                    "+0.014 [+0.012, +0.016]",
                    "+0.022 [+0.019, +0.024]",
                    "-0.075 [-0.075, -0.074]",
                    "+0.045 [+0.041, +0.048]",
                ),
                (
                    "-0.000 [-0.002, +0.001]",
                    "+0.005 [+0.003, +0.007]",
                    "-0.074 [-0.075, -0.074]",
                    "+0.034 [+0.028, +0.040]",
                ),
                (
                    "+0.005 [+0.003, +0.007]",
                    "+0.007 [+0.005, +0.009]",
                    "-0.075 [-0.075, -0.075]",
                    "+0.023 [+0.021, +0.024]",
                ),
                (
                    "+0.000 [-0.001, +0.001]",
                    "+0.002 [+0.000, +0.003]",
                    "-0.074 [-0.074, -0.073]",
                    "+0.023 [+0.023, +0.024]",
                ),
            ],
            strict=True,
        )
        for row in (
            (method, "random-calm", "rms_h", published[0], "pid"),
            (method, "random-gauss-markov", "rms_h", published[1], "pid"),
            (method, "random-calm", "rms_e", published[2], "pid"),
            (method, "random-calm", "fin_rms", published[3], "pid"),
        )
    ],
    (RLLIB_CT, "random-calm", "rms_e", "-0.072 [-0.073, -0.071]", "pid"),
    (RLLIB_CT, "random-gauss-markov", "rms_e", "-0.054 [-0.055, -0.052]", "pid"),
    (RLLIB_CT, "random-constant-0.5", "rms_e", "-0.065 [-0.065, -0.064]", "pid"),
    (PAPER, "random-calm", "rms_e", "+0.206 [+0.190, +0.221]", "pid"),
    (PAPER, "random-calm", "rms_h", "+0.406 [+0.385, +0.428]", "pid"),
    (PAPER, "random-calm", "fin_rms", "-0.007 [-0.008, -0.005]", "pid"),
    (PAPER, "random-gauss-markov", "rms_e", "+0.241 [+0.224, +0.259]", "pid"),
    (PAPER, "random-gauss-markov", "rms_h", "+0.490 [+0.463, +0.519]", "pid"),
    (PAPER, "random-gauss-markov", "fin_rms", "-0.011 [-0.012, -0.009]", "pid"),
    (E2E, "random-calm", "rms_e", "+0.036 [+0.030, +0.043]", "pid"),
    (E2E, "random-gauss-markov", "rms_e", "+0.071 [+0.064, +0.078]", "pid"),
    (E2E, "random-calm", "rms_h", "-0.004 [-0.005, -0.003]", "pid"),
    (E2E, "random-gauss-markov", "rms_h", "+0.005 [+0.004, +0.007]", "pid"),
    (E2E, "random-calm", "rms_e", "+0.129", TUNED),
    (E2E, "random-gauss-markov", "rms_e", "+0.153", TUNED),
    *[
        (method, condition, "abs_mean_h", published, None)
        for method, column in ((CALM_TRAINED, 0), (CURRENT_TRAINED, 1))
        for condition, published in zip(
            [
                "test-path-current",
                "random-constant-0.5",
                "random-constant-1.0",
                "random-calm",
            ],
            [
                ("6.47 [0.29, 18.39]", "0.38 [0.03, 0.96]"),
                ("2.36 [1.67, 3.34]", "0.79 [0.74, 0.85]"),
                ("7.86 [4.36, 20.34]", "1.04 [0.98, 1.11]"),
                ("3.32 [1.60, 7.97]", "0.69 [0.64, 0.74]"),
            ],
            strict=True,
        )
        for published in [published[column]]
    ],
]


def matrix_of(
    rows: list[dict],
    labels: list[str],
    baseline: str | None,
    condition: str,
    metric: str,
) -> np.ndarray:
    """(seeds, scenarios): paired differences against `baseline`, or with None the levels (`abs_mean_h` is |mean h|:
    rows carry the signed mean)."""
    if metric == "abs_mean_h":
        rows = [dict(r, abs_mean_h=None if r.get("mean_h") is None else abs(r["mean_h"])) for r in rows]
    if baseline is not None:
        return paired_matrix(rows, labels, baseline, condition, metric)
    table = {(r["controller"], r["index"]): r.get(metric) for r in rows if r["condition"] == condition}
    indices = sorted({i for (c, i) in table if c == labels[0]})
    keep = [i for i in indices if all(table.get((c, i)) is not None for c in labels)]
    return np.array([[table[(c, i)] for i in keep] for c in labels], float)


def stamped(spec: str, folder: Path, description) -> str:
    """`spec` with every policy file of another GUID replaced by a copy for the current FMU in `folder`."""
    files = []
    for path in spec.split("+"):
        document = json.loads(Path(path).read_text())
        if document["fmu"]["guid"] != description.guid:
            copy = folder / f"{Path(path).parent.parent.name}-{Path(path).name}"
            evidence = "a temporary copy for experiments/seed-intervals (the recomputed interval is the check)"
            save(restamp(document, description, evidence), copy)
            path = str(copy)
        files.append(path)
    return "+".join(files)


def main(out: Path) -> None:
    out.mkdir(parents=True, exist_ok=True)
    commit = provenance.source()["commit"]
    description = load_model().description
    with tempfile.TemporaryDirectory(prefix="seed-intervals-") as tmp:
        specs = ["pid", TUNED_SPEC] + [
            f"{label}={stamped(spec, Path(tmp), description)}" for seeds in METHODS.values() for label, spec in seeds
        ]
        started = time.time()
        document = suite.fly_suite(specs, split="test", conditions=CONDITIONS, threads=2, baseline="pid")
        seconds = time.time() - started
    rows = document["rows"]
    # The rows without their parameters (the scenario's expansion, `auv-policy-run suite --expand`, recreates
    # them bit for bit): a third of the size.
    slim = [{k: v for k, v in r.items() if k != "parameters"} for r in rows]
    with gzip.open(out / "rows.json.gz", "wt") as f:
        f.write(suite.strict_json({k: document[k] for k in ("suite", "split", "fmu", "controllers")} | {"rows": slim}))
    lines = [
        "# Multi-seed claims: the published interval, rliable's recomputed, and a two-level bootstrap",
        "",
        f"The test split flown at commit {commit} ({len(rows)} rows, {seconds:.0f} s, 2 threads): a recomputation",
        "of published claims (nothing chosen). Each figure is the IQM over (seed, scenario) of agent - baseline on",
        "the same scenario (pid: the paper's PID; pid-tuned: policies/pid_tuned.json), or of the metric itself where",
        "the baseline says (levels): section 5's steady offsets |mean h| (abs_mean_h).",
        "",
        "| method | condition | metric | baseline | seeds | published (rliable) | rliable, recomputed "
        "| two-level bootstrap |",
        "|---|---|---|---|---|---|---|---|",
    ]
    summary = []
    for method, condition, metric, published, baseline in CLAIMS:
        labels = [label for label, _ in METHODS[method]]
        matrix = matrix_of(rows, labels, baseline, condition, metric)
        old, new = iqm(matrix), two_level(matrix)
        digits = 3 if baseline else 2
        lines.append(
            f"| {method} | {condition} | {metric} | {baseline or '(levels)'} | {matrix.shape[0]} | {published} "
            f"| {fmt(old, digits)} | {fmt(new, digits)} |"
        )
        summary.append(
            {
                "method": method,
                "condition": condition,
                "metric": metric,
                "baseline": baseline,
                "published": published,
                "rliable": old,
                "two_level": new,
            }
        )
    lines += [
        "",
        "A claim about a method needs the two-level interval: it holds the spread between training seeds. Three seeds",
        "give no interval (10 distinct resamples of seeds): their per-seed values are listed instead.",
    ]
    print(write_report(out, lines, {"commit": commit, "seconds": seconds, "claims": summary}))


if __name__ == "__main__":
    main(Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "experiments" / "seed-intervals")

"""The README's multi-seed claims with intervals that resample seeds, beside the intervals published (issue 24).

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
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from auv_fmu_gym import suite
from auv_fmu_gym.evaluation.seeds import fmt, iqm, paired_matrix, two_level, write_report
from auv_fmu_gym.export.policy import restamp, save
from auv_fmu_gym.fmu import load_model

ROOT = Path(__file__).resolve().parents[2]
CONDITIONS = ["random-calm", "random-gauss-markov", "random-constant-0.5"]


def policy(path: str) -> str:
    return str(ROOT / path)


# The methods, by the name the results table gives them.
SB3_CT = "metres cross-track agents + PID elevator (experiments/metres-pairs)"
CO2M = "metres-gaussian-co 2M pairs (experiments/outtrack)"
RLLIB_CT = "metres cross-track agents on RLlib + PID elevator (experiments/rllib-vs-sb3)"
PAPER = "paper-reward pairs, fast preset (experiments/fast-seeds)"
E2E = "end-to-end agents, fast preset (experiments/e2e-seeds)"

METHODS = {
    # README: "The cross-track agents trained with the track error in metres out-track the paper's PID, over seeds"
    SB3_CT: [(f"ct-s{i}", policy(f"experiments/metres-pairs/policies/ct-seed{i}.json")) for i in range(5)],
    # README: "Over the three seeds of its method" (the committed pair's, metres-gaussian-co at 2M steps)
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
        (f"ct-rllib-s{i}", policy(f"experiments/rllib-vs-sb3/policies/ct-rllib-seed{i}.json")) for i in range(5)
    ],
    # README and docs/RESULTS.md section 3: the pairs trained with the paper's reward
    PAPER: [
        (
            f"paper-s{i}",
            policy(f"experiments/fast-seeds/policies/ct-seed{i}.json")
            + "+"
            + policy(f"experiments/fast-seeds/policies/vt-seed{i}.json"),
        )
        for i in range(5)
    ],
    # README: "End to end, over five seeds"
    E2E: [(f"e2e-s{i}", policy(f"experiments/e2e-seeds/policies/e2e-seed{i}.json")) for i in range(5)],
}
# (method, condition, metric, the interval the README publishes)
CLAIMS = [
    (
        SB3_CT,
        "random-calm",
        "rms_e",
        "-0.058 [-0.060, -0.056]",
    ),
    (
        SB3_CT,
        "random-gauss-markov",
        "rms_e",
        "-0.034 [-0.037, -0.031]",
    ),
    (
        SB3_CT,
        "random-constant-0.5",
        "rms_e",
        "-0.044 [-0.047, -0.041]",
    ),
    (CO2M, "random-calm", "rms_h", "-0.011 [-0.012, -0.010]"),
    (CO2M, "random-gauss-markov", "rms_h", "-0.010 [-0.010, -0.009]"),
    (
        RLLIB_CT,
        "random-calm",
        "rms_e",
        "-0.072 [-0.073, -0.071]",
    ),
    (
        RLLIB_CT,
        "random-gauss-markov",
        "rms_e",
        "-0.054 [-0.055, -0.052]",
    ),
    (
        RLLIB_CT,
        "random-constant-0.5",
        "rms_e",
        "-0.065 [-0.065, -0.064]",
    ),
    (PAPER, "random-calm", "rms_e", "+0.206 [+0.190, +0.221]"),
    (PAPER, "random-calm", "rms_h", "+0.406 [+0.385, +0.428]"),
    (PAPER, "random-calm", "fin_rms", "-0.007 [-0.008, -0.005]"),
    (E2E, "random-calm", "rms_e", "+0.036 [+0.030, +0.043]"),
    (
        E2E,
        "random-gauss-markov",
        "rms_e",
        "+0.071 [+0.064, +0.078]",
    ),
]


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
    commit = subprocess.run(
        ["git", "-C", str(ROOT), "rev-parse", "HEAD"], capture_output=True, text=True
    ).stdout.strip()
    description = load_model().description
    with tempfile.TemporaryDirectory(prefix="seed-intervals-") as tmp:
        specs = ["pid"] + [
            f"{label}={stamped(spec, Path(tmp), description)}" for seeds in METHODS.values() for label, spec in seeds
        ]
        started = time.time()
        document = suite.fly_suite(specs, split="test", conditions=CONDITIONS, threads=2, baseline="pid")
        seconds = time.time() - started
    rows = document["rows"]
    with gzip.open(out / "rows.json.gz", "wt") as f:
        f.write(suite.strict_json({k: document[k] for k in ("suite", "split", "fmu", "controllers")} | {"rows": rows}))
    lines = [
        "# Multi-seed claims: the published interval, rliable's recomputed, and a two-level bootstrap",
        "",
        f"The test split flown at commit {commit} ({len(rows)} rows, {seconds:.0f} s, 2 threads): a recomputation",
        "of published claims (nothing chosen). d = agent - the paper's PID on the same scenario; IQM over",
        "(seed, scenario).",
        "",
        "| method | condition | metric | seeds | published (rliable) | rliable, recomputed | two-level bootstrap |",
        "|---|---|---|---|---|---|---|",
    ]
    summary = []
    for method, condition, metric, published in CLAIMS:
        labels = [label for label, _ in METHODS[method]]
        matrix = paired_matrix(rows, labels, "pid", condition, metric)
        old, new = iqm(matrix), two_level(matrix)
        lines.append(
            f"| {method} | {condition} | {metric} | {matrix.shape[0]} | {published} | {fmt(old)} | {fmt(new)} |"
        )
        summary.append(
            {
                "method": method,
                "condition": condition,
                "metric": metric,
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

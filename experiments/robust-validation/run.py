"""The robust suite's validation split flown by the paper's PID, the nominal-tuned PID, the robust-tuned PID, the
committed pair and the residual agents on the robust-tuned PID (issue 23's table): each paired against the paper's
PID on the same scenarios, the start transient apart from the rest.

Usage: python experiments/robust-validation/run.py [OUT_DIR]

Only the validation split: the robust suite's test split is sealed for the results (issue 25). Ten scenarios per
condition, so the intervals (the runtime's paired bootstrap over the scenarios) are wide; this says where each
controller stands, not yet by how much.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

from auv_fmu_gym import suite
from auv_fmu_gym.evaluation.seeds import write_report
from auv_fmu_gym.training import provenance

ROOT = Path(__file__).resolve().parents[2]
HERE = Path(__file__).resolve().parent
CONTROLLERS = {
    "pid": "pid",
    "pid-tuned": f"pid-tuned={ROOT}/policies/pid_tuned.json",
    "pid-robust": f"pid-robust={ROOT}/policies/pid_robust.json",
    "pair": f"pair={ROOT}/policies/cross_track.json+{ROOT}/policies/vertical_track.json",
    # the residual agents on the robust-tuned PID (one seed, checkpoints chosen on this same validation split: an
    # anecdote until the results issue flies them over seeds on the test split)
    "residual": f"residual={ROOT}/policies/pid_robust.json+{ROOT}/policies/residual_rudder.json"
    f"+{ROOT}/policies/residual_elevator.json",
}
METRICS = ("rms_e", "rms_h", "rms_e_transient", "rms_e_steady", "rms_h_transient", "rms_h_steady")


def cell(group: dict, metric: str) -> str:
    paired = (group.get("paired") or {}).get("metrics", {}).get(metric)
    level = group["metrics"][metric]["mean"]
    text = "-" if level is None else f"{level:.3f}"
    if paired and paired["mean_diff"] is not None:
        text += f" {paired['mean_diff']:+.3f} [{paired['ci_low']:+.3f}, {paired['ci_high']:+.3f}]"
    return text


def main(out: Path) -> None:
    out.mkdir(parents=True, exist_ok=True)
    commit = provenance.source()["commit"]
    started = time.time()
    document = suite.fly_suite(
        list(CONTROLLERS.values()), suite="robust", split="validation", threads=2, baseline="pid"
    )
    seconds = time.time() - started
    (out / "eval.json").write_text(suite.strict_json(document))
    groups = {(g["controller"], g["condition"]): g for g in document["statistics"]}
    conditions = list(dict.fromkeys(r["condition"] for r in document["rows"]))
    lines = [
        "# The robust suite's validation split: the PIDs and the committed pair",
        "",
        f"`python experiments/robust-validation/run.py` at commit {commit}, the FMU {document['fmu']['guid']}: "
        f"{len(document['rows'])} rows in {seconds:.0f} s on 2 threads (eval.json). Each cell: the mean, then "
        "minus the paper's PID on the same scenarios (mean [95% paired bootstrap over the 10 scenarios]). The "
        "transient is the start until the vehicle is first within 0.5 m of the path in both planes (the -on-path "
        "conditions have none); the steady part is the rest.",
        "",
        "| condition | controller | completed | " + " | ".join(METRICS) + " |",
        "|---" * (3 + len(METRICS)) + "|",
    ]
    for c in conditions:
        for label in CONTROLLERS:
            g = groups[(label, c)]
            cells = " | ".join(cell(g, m) for m in METRICS)
            lines.append(f"| {c} | {label} | {g['completed']}/{g['scenarios']} | {cells} |")
    summary = {
        "commit": commit,
        "seconds": seconds,
        "groups": {f"{k[0]}/{k[1]}": {"metrics": v["metrics"], "paired": v.get("paired")} for k, v in groups.items()},
    }
    print(write_report(out, lines, summary))


if __name__ == "__main__":
    main(Path(sys.argv[1]) if len(sys.argv) > 1 else HERE)

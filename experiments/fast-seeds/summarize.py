"""Per-seed paired differences against the PID, and their spread across seeds, from an auv-fmu-eval document."""

import json
import statistics
import sys
from pathlib import Path

document = json.loads(Path(sys.argv[1]).read_text())
out = Path(sys.argv[2])
groups = {(g["controller"], g["condition"]): g for g in document["statistics"]}
(out / "statistics.json").write_text(json.dumps({k: document[k] for k in document if k != "rows"}, indent=1) + "\n")

lines = [
    "Standard suite, test split, 100 paths per condition; d = agent alone (PID on the other axis) - PID on the same",
    "paths, mean with its 95% bootstrap interval; win = share of paths where the agent's error is smaller.",
    "",
    "| agent | condition | seed | d RMS e m | d RMS h m | win e / h | agent's own return - PID's |",
    "|---|---|---|---|---|---|---|",
]
spread = {}
for agent, metric, own in (("ct", "rms_e", "ct_return"), ("vt", "rms_h", "vt_return")):
    for condition in ("random-calm", "random-gauss-markov"):
        diffs = []
        for seed in range(5):
            g = groups.get((f"{agent}-seed{seed}", condition))
            if g is None:
                continue
            p = g["paired"]["metrics"]
            e, h, r = p["rms_e"], p["rms_h"], p[own]
            lines.append(
                f"| {agent} | {condition} | {seed} | {e['mean_diff']:+.3f} [{e['ci_low']:+.3f}, {e['ci_high']:+.3f}] "
                f"| {h['mean_diff']:+.3f} [{h['ci_low']:+.3f}, {h['ci_high']:+.3f}] "
                f"| {100 * e['win_rate']:.0f}% / {100 * h['win_rate']:.0f}% "
                f"| {r['mean_diff']:+.3f} [{r['ci_low']:+.3f}, {r['ci_high']:+.3f}] |"
            )
            diffs.append(p[metric]["mean_diff"])
        if diffs:
            spread[(agent, condition)] = diffs
lines += ["", "Across seeds (the driven axis: RMS e for ct, RMS h for vt), mean paired difference per seed:", ""]
lines += ["| agent | condition | seeds | median | min | max |", "|---|---|---|---|---|---|"]
for (agent, condition), d in spread.items():
    lines.append(f"| {agent} | {condition} | {len(d)} | {statistics.median(d):+.3f} | {min(d):+.3f} | {max(d):+.3f} |")
(out / "results.md").write_text("\n".join(lines) + "\n")
print("\n".join(lines))

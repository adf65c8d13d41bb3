"""Issue 44's trade-off as one picture, from what the colav experiments committed (nothing is flown or chosen here).

Usage: python experiments/colav-track/figures.py [OUT_DIR]

tradeoff.png: per level of the colav test split (intermediate to expert), each method's success against its RMS h,
means over (seed, scenario) with the two-level 95% intervals of its experiment's summary.json (the rule, one
deterministic controller: its point), for
the rule, colav-paper and colav-mix (experiments/colav-learned), colav-residual, colav-track, colav-track-obs and
colav-track-heavy, and the other classical methods, the potential field (experiments/colav-field) and the rule with a
memory (experiments/colav-detour), both deterministic: their intervals are over the scenarios.
Up and to the left is better: issue 44 asks for the upper left corner beside the rule.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
EXPERIMENTS = HERE.parent
LEVELS = ("intermediate", "proficient", "advanced", "expert")
# method -> the experiment whose test summary holds it
SOURCES = {
    "classical rule": ("colav-learned", "classical"),
    "colav-paper": ("colav-learned", "colav-paper"),
    "colav-mix": ("colav-learned", "colav-mix"),
    "colav-residual": ("colav-residual", "colav-residual"),
    "colav-track": ("colav-track", "colav-track"),
    "colav-track-obs": ("colav-track-obs", "colav-track-obs"),
    "colav-track-heavy": ("colav-track-heavy", "colav-track-heavy"),
    "potential field": ("colav-field", "field"),
    "rule with a memory": ("colav-detour", "detour"),
}


def main(out: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    summaries = {name: json.loads((EXPERIMENTS / name / "summary.json").read_text()) for name, _ in SOURCES.values()}
    fig, axes = plt.subplots(1, len(LEVELS), figsize=(15, 4.2), sharey=True)
    for ax, level in zip(axes, LEVELS, strict=True):
        for label, (experiment, method) in SOURCES.items():
            f = summaries[experiment]["methods"][method][level]
            x, y = f["rms_h"], f["success"]

            def err(v):
                low, high = v.get("ci_low"), v.get("ci_high")
                return [[0.0], [0.0]] if low is None else [[v["mean"] - low], [high - v["mean"]]]

            ax.errorbar(
                x["mean"],
                100 * y["mean"],
                xerr=err(x),
                yerr=[[100 * e[0]] for e in err(y)],
                fmt="o",
                capsize=3,
                label=label,
            )
        ax.set_title(f"{level}: test split, 100 scenarios")
        ax.set_xlabel("RMS h (m)")
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("success (%)")
    axes[0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out / "tradeoff.png", dpi=110)


if __name__ == "__main__":
    target = Path(sys.argv[1]) if len(sys.argv) > 1 else HERE / "figures"
    target.mkdir(parents=True, exist_ok=True)
    main(target)

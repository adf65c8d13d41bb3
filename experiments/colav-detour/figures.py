"""The figures of experiments/colav-detour (docs/COLAV.md and docs/RESULTS.md show them):

    python experiments/colav-detour/figures.py (after analyze.py --stage test)

- `scene-NAME.png` for both walls and both dead ends: the spheres, the path and the trajectories of the best
  classical method on validation (the rule with a memory), the rule and the committed learned agent
  (policies/colav.json) in 3D, the fixed test scenes each method met once already (flown again deterministically
  for the picture; nothing is chosen on them).
"""

from __future__ import annotations

from pathlib import Path

from auv_fmu_gym.evaluation.plot import colav_scene_figures

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
POLICIES = ROOT / "policies"
CONTROLLERS = {
    "classical": (f"classical={POLICIES / 'colav_classical.json'}", "tab:orange", "classical rule"),
    "detour": (f"detour={POLICIES / 'colav_detour.json'}", "tab:red", "rule with a memory (best classical)"),
    "agent": (f"agent={POLICIES / 'colav.json'}", "tab:blue", "learned (policies/colav.json)"),
}
SCENES = ("horizontal", "vertical", "deadend", "deadend-closed")


def main() -> None:
    for path in colav_scene_figures(CONTROLLERS, SCENES, HERE / "figures", ROOT / "target" / "fmu" / "auv_fmu.fmu"):
        print(path.relative_to(ROOT))


if __name__ == "__main__":
    main()

"""Fly the collision-avoidance scenes in FMPy and draw them: the walls and both dead ends of configs/scenarios.toml's
`colav` suite, each by the PID path follower and by the FMU's classical avoidance rule.

    python examples/colav_scenes.py target/fmu/auv_fmu.fmu [--rule policies/colav_classical.json] [--out figures]

Per scene it prints, for both controllers, whether the path was completed, the collisions and the least clearance,
and writes `OUT/colav-SCENE.png`: the path, the spheres and both trajectories in 3D, and the sonar's readings as an
image at the rule's closest approach, its centre outside every sphere (rows from the lowest ray up, columns from port
to starboard). Everything is set through the FMU's own variables (`obstacles`, `avoidance.*`): any FMI tool can
do the same.
"""

import argparse
import json
import sys
import tomllib
from pathlib import Path

import numpy as np
from fmpy import simulate_fmu

ROOT = Path(__file__).resolve().parents[1]
SCENES = ("horizontal", "vertical", "deadend", "deadend-closed")
SONAR = [f"sonar.closeness[{k}]" for k in range(1, 226)]
OUTPUTS = ["x", "y", "z", "path_complete", "collision.count", "collision.clearance", "collision.clearance_min", *SONAR]


def scenes() -> dict[str, dict]:
    suites = tomllib.loads((ROOT / "configs" / "scenarios.toml").read_text())
    return {c["name"]: c for c in suites["colav"]["conditions"] if c["name"] in SCENES}


def fly(fmu: str, scene: dict, rule: dict[str, float] | None):
    """To the end of the path, or to the suite's step cap (2 x the path length at 1.5 m/s)."""
    path = np.array([[float(c) for c in w.split(",")] for w in scene["waypoints"].split(";")])
    stop = 2 * np.linalg.norm(np.diff(path, axis=0), axis=1).sum() / 1.5
    values = {"waypoints": scene["waypoints"], "obstacles": scene["obstacles"], "stop_at_path_end": True}
    if rule is not None:
        values |= {"avoidance.enabled": True, **rule}
    return simulate_fmu(fmu, stop_time=stop, step_size=0.1, output_interval=0.1, start_values=values, output=OUTPUTS)


def summary(r) -> dict:
    return {
        "complete": bool(r["path_complete"][-1]),
        "collisions": int(r["collision.count"][-1]),
        "clearance_min_m": round(float(r["collision.clearance_min"][-1]), 3),
    }


def spheres_of(text: str) -> np.ndarray:
    return np.array([[float(v) for v in s.split(",")] for s in text.split(";")])


def draw(name: str, scene: dict, flights: dict, out: Path) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig = plt.figure(figsize=(14, 6))
    ax = fig.add_subplot(1, 2, 1, projection="3d")
    u, v = np.mgrid[0 : 2 * np.pi : 24j, 0 : np.pi : 12j]
    for x, y, z, r in spheres_of(scene["obstacles"]):
        # NED drawn with down pointing down: plot -z
        ax.plot_surface(
            x + r * np.cos(u) * np.sin(v), y + r * np.sin(u) * np.sin(v), -(z + r * np.cos(v)), color="0.6", alpha=0.25
        )
    path = np.array([[float(c) for c in w.split(",")] for w in scene["waypoints"].split(";")])
    ax.plot(path[:, 0], path[:, 1], -path[:, 2], "k--", label="path")
    for label, r in flights.items():
        ax.plot(r["x"], r["y"], -r["z"], label=label)
    spheres = spheres_of(scene["obstacles"])
    corners = np.concatenate([spheres[:, :3] - spheres[:, 3:], spheres[:, :3] + spheres[:, 3:]]) * [1, 1, -1]
    every = np.concatenate([corners, *(np.column_stack([r["x"], r["y"], -r["z"]]) for r in flights.values())])
    low, high = every.min(axis=0), every.max(axis=0)
    ax.set_xlim(low[0], high[0])
    ax.set_ylim(low[1], high[1])
    ax.set_zlim(low[2], high[2])
    ax.set_box_aspect(high - low)  # metres alike on every axis
    ax.set_xlabel("north, m")
    ax.set_ylabel("east, m")
    ax.set_zlabel("up, m")
    ax.set_title(name)
    ax.legend(loc="upper left")
    rule = flights["avoidance rule"]
    # the closest approach with the vehicle's centre outside every sphere (inside one, every ray reads 1)
    clearance = np.where(rule["collision.clearance"] > -1.0, rule["collision.clearance"], np.inf)
    k = int(np.argmin(clearance))
    grid = np.array([rule[s][k] for s in SONAR]).reshape(15, 15)
    ax2 = fig.add_subplot(1, 2, 2)
    image = ax2.imshow(grid, origin="lower", vmin=0, vmax=1, cmap="magma")
    ax2.set_xlabel("column, port to starboard")
    ax2.set_ylabel("row, lowest ray up")
    ax2.set_title(f"sonar at t = {rule['time'][k]:.1f} s (the rule's closest approach)")
    fig.colorbar(image, ax=ax2, label="closeness 1 - d/25")
    out.mkdir(parents=True, exist_ok=True)
    path_out = out / f"colav-{name}.png"
    fig.savefig(path_out, dpi=90)
    plt.close(fig)
    return path_out


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("fmu")
    p.add_argument("--rule", default=str(ROOT / "policies" / "colav_classical.json"), help="an auv-fmu-avoidance file")
    p.add_argument("--out", default="figures", help="folder for the figures")
    p.add_argument("--scene", action="append", choices=SCENES, help="a scene (repeatable; default: all four)")
    p.add_argument("--no-plots", action="store_true")
    args = p.parse_args()
    try:
        rule = json.loads(Path(args.rule).read_text())["parameters"]
    except (OSError, ValueError, KeyError) as e:
        print(f"colav_scenes.py: cannot read the rule file {args.rule}: {e}", file=sys.stderr)
        return 2
    report = {}
    for name, scene in scenes().items():
        if args.scene and name not in args.scene:
            continue
        flights = {"PID path follower": fly(args.fmu, scene, None), "avoidance rule": fly(args.fmu, scene, rule)}
        report[name] = {label: summary(r) for label, r in flights.items()}
        if not args.no_plots:
            report[name]["figure"] = str(draw(name, scene, flights, Path(args.out)))
    print(json.dumps(report, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""A Monte Carlo over the vehicle's physics in FMPy: the test path flown on the FMU's autopilots by vehicles whose
mass and hydrodynamic coefficients are each drawn within +-P% of the paper's LAUV.

    python examples/monte_carlo.py target/fmu/auv_fmu.fmu [--runs 20] [--spread 30] [--seed 0]

Every `vehicle.*` coefficient that the robust suite's mismatch conditions move (configs/scenarios.toml: the groups
mass, hydrostatics, damping, lift and thrust of `[robust.groups]`, the one list) is multiplied by
exp(U(-ln(1 + p), ln(1 + p))) independently, its sign kept; gravity, density, sizes and positions stay. The FMU is
extracted once and each run is a plain `fmpy.simulate_fmu` with the draws as start values, as any FMI tool would
set them.
"""

import argparse
import math
import shutil
import sys
import tomllib
from pathlib import Path

import numpy as np
from fmpy import extract, read_model_description, simulate_fmu

SUITES = Path(__file__).resolve().parents[1] / "configs" / "scenarios.toml"


def varied(condition: str = "mismatch-30") -> list[str]:
    """The coefficients a robust-suite mismatch condition moves: masses and hydrodynamic coefficients (not the
    geometry, the water or gravity)."""
    robust = tomllib.loads(SUITES.read_text())["robust"]
    (spec,) = [c for c in robust["conditions"] if c["name"] == condition]
    return [name for p in spec["vehicle"] for group in p["groups"] for name in robust["groups"][group]]


VARIED = varied()
OUTPUTS = ["e", "h", "u_r", "path_complete"]


def draw(rng: np.random.Generator, paper: dict[str, float], spread: float) -> dict[str, float]:
    bound = math.log(1 + spread)
    return {f"vehicle.{name}": paper[name] * math.exp(rng.uniform(-bound, bound)) for name in VARIED}


def fly(unzipdir: str, md, start_values: dict[str, float]) -> dict[str, float]:
    r = simulate_fmu(
        unzipdir,
        model_description=md,
        stop_time=300.0,
        step_size=0.1,
        output_interval=0.1,
        start_values={"stop_at_path_end": True, **start_values},
        output=OUTPUTS,
    )
    return {
        "complete": bool(r["path_complete"][-1]),
        "time": float(r["time"][-1]),
        "rms_e": float(np.sqrt(np.mean(r["e"] ** 2))),
        "rms_h": float(np.sqrt(np.mean(r["h"] ** 2))),
        "max_e": float(np.max(np.abs(r["e"]))),
    }


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("fmu")
    ap.add_argument("--runs", type=int, default=20)
    ap.add_argument("--spread", type=float, default=30.0, help="percent: each coefficient within +-P%% (default 30)")
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args()
    if args.runs < 1 or not 0 <= args.spread < 100:
        print("monte_carlo: give --runs >= 1 and 0 <= --spread < 100", file=sys.stderr)
        return 2
    md = read_model_description(args.fmu)
    paper = {
        v.name.removeprefix("vehicle."): float(v.start)
        for v in md.modelVariables
        if v.name.startswith("vehicle.") and v.causality == "parameter"
    }
    missing = [n for n in VARIED if n not in paper]
    if missing:
        print(
            f"monte_carlo: {args.fmu} has no vehicle.{missing[0]} (an FMU before the uncertainty interface?)",
            file=sys.stderr,
        )
        return 2
    rng = np.random.default_rng(args.seed)
    unzipdir = extract(args.fmu)
    try:
        rows = [("nominal", fly(unzipdir, md, {}))]
        for k in range(args.runs):
            rows.append((str(k), fly(unzipdir, md, draw(rng, paper, args.spread / 100))))
    finally:
        shutil.rmtree(unzipdir, ignore_errors=True)
    print(f"{'run':<8} {'end':>4} {'time s':>7} {'RMS e m':>8} {'RMS h m':>8} {'max e m':>8}")
    for name, r in rows:
        end = "yes" if r["complete"] else "no"
        print(f"{name:<8} {end:>4} {r['time']:>7.1f} {r['rms_e']:>8.3f} {r['rms_h']:>8.3f} {r['max_e']:>8.3f}")
    drawn = rows[1:]
    e = np.array([r["rms_e"] for _, r in drawn])
    h = np.array([r["rms_h"] for _, r in drawn])
    done = sum(r["complete"] for _, r in drawn)
    print(
        f"{len(drawn)} vehicles within +-{args.spread:g}% (seed {args.seed}): {done} completed the path; "
        f"RMS e median {np.median(e):.3f} m, worst {e.max():.3f} m; RMS h median {np.median(h):.3f} m, "
        f"worst {h.max():.3f} m (nominal {rows[0][1]['rms_e']:.3f} m, {rows[0][1]['rms_h']:.3f} m)"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())

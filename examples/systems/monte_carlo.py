"""A Monte Carlo over the vehicle's physics in a co-simulation: an agent system of `make ssp` flown by vehicles drawn
from the robust suite, in FMPy and in libcosim, from the same parameter sets.

    python examples/systems/monte_carlo.py target/ssp/auv_residual [--runs 5] [--condition mismatch-30]
        [--steps 1073] [--master both|fmpy|libcosim]

The draws are the robust suite's: the `vehicle.*` values of the first RUNS validation scenarios of CONDITION, as the
runtime's one expansion draws them (`auv-policy-run suite --expand`), so each run here is a vehicle some evaluation
row flew. Each run's parameter set is the system's own vehicle parameters (the autopilot switches, the gains of a
residual system) plus that vehicle, on the system's test path:
- FMPy: `auv_fmu_gym.cosim.masters.fly_fmpy` in the masters' order (`transfer="jacobi"`), the loop that applies the
  bindings (FMPy's own `simulate_ssp` does not: examples/systems/README.md);
- libcosim: the same system written as an OSP folder per run (the vehicle's InitialValues are the parameter set),
  `CosimExecution.from_osp_config_file`.
The two must agree (to 3e-12: libcosim's times are integer nanoseconds); the script prints each run's RMS e and h
and the largest difference between the masters, and exits 1 if they disagree by more than 1e-9.
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
import tempfile
from pathlib import Path

import numpy as np

from auv_fmu_gym import suite
from auv_fmu_gym.cosim import masters, structure

FLOWN = masters.FLOWN  # x, y, z, e, h


def vehicles(condition: str, runs: int) -> list[dict[str, float]]:
    """The `vehicle.*` values of the first `runs` validation scenarios of the robust suite's `condition`."""
    scenarios = suite.expand("robust", "validation", [condition], limit=runs)
    out = [{k: v for k, v in s["parameters"].items() if k.startswith("vehicle.")} for s in scenarios]
    if not out or not out[0]:
        raise SystemExit(f"monte_carlo: robust/{condition} draws no vehicle coefficient")
    return out


def with_vehicle(system: structure.System, values: dict[str, float]) -> structure.System:
    """The system with `values` added to the vehicle's parameter set."""
    components = [
        dataclasses.replace(c, parameters={**c.parameters, **values}) if c.name == "vehicle" else c
        for c in system.components
    ]
    return dataclasses.replace(system, components=components)


def fly_libcosim(system: structure.System, steps: int, folder: Path) -> np.ndarray:
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.ERROR)
    osp = structure.write_osp(system, folder)
    execution = CosimExecution.from_osp_config_file(str(osp))
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer)
    vehicle = execution.slave_index_from_instance_name("vehicle")
    refs = {v.name.decode(): v.reference for v in execution.slave_variables(vehicle)}
    rows = []
    for _ in range(steps):
        if not execution.step():
            raise RuntimeError("libcosim refused a step")
        rows.append(observer.last_real_values(vehicle, [refs[v] for v in FLOWN]))
    return np.array(rows)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("system", help="an OSP folder of `make ssp` (target/ssp/auv_residual)")
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--condition", default="mismatch-30", help="a robust condition that perturbs the vehicle")
    ap.add_argument("--steps", type=int, default=1073, help="0.1 s steps per run (the test path: about 1073)")
    ap.add_argument("--master", choices=["both", "fmpy", "libcosim"], default="both")
    args = ap.parse_args(argv)
    if args.runs < 1 or args.steps < 1:
        print("monte_carlo: give --runs >= 1 and --steps >= 1", file=sys.stderr)
        return 2
    base = structure.system_from_osp(args.system)
    draws = [{}, *vehicles(args.condition, args.runs)]
    print(f"{'run':<16} {'master':<9} {'RMS e m':>8} {'RMS h m':>8}")
    worst = 0.0
    with tempfile.TemporaryDirectory(prefix="auv-monte-carlo-") as tmp:
        for k, values in enumerate(draws):
            name = "nominal" if k == 0 else f"{args.condition}/{k - 1}"
            system = with_vehicle(base, values)
            flown = {}
            if args.master in ("both", "fmpy"):
                rows = masters.fly_fmpy(system, args.steps, transfer="jacobi", stop_at_path_end=False)
                flown["fmpy"] = np.array(rows)
            if args.master in ("both", "libcosim"):
                flown["libcosim"] = fly_libcosim(system, args.steps, Path(tmp) / f"run{k}")
            for master, rows in flown.items():
                rms = np.sqrt(np.mean(rows[:, 3:5] ** 2, axis=0))
                print(f"{name:<16} {master:<9} {rms[0]:>8.3f} {rms[1]:>8.3f}")
            if len(flown) == 2:
                worst = max(worst, float(np.abs(flown["fmpy"] - flown["libcosim"]).max()))
    if args.master == "both":
        print(f"largest difference between FMPy and libcosim over {len(draws)} runs: {worst:.1e}")
        return 0 if worst <= 1e-9 else 1
    return 0


if __name__ == "__main__":
    sys.exit(main())

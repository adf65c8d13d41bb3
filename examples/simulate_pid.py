"""Fly the test path on the FMU's own autopilots through FMPy and print the tracking errors.

    python examples/simulate_pid.py target/fmu/auv_fmu.fmu [--current]

This is what `make demo` runs: a plain `fmpy.simulate_fmu` of the FMU, with the PI surge, PID course and PID
elevation controllers on (the defaults), stopping at the end of the path.
"""

import argparse
import sys

import numpy as np
from fmpy import simulate_fmu

OUTPUTS = ["x", "y", "z", "u_r", "e", "h", "s", "segment", "path_complete", "n_cmd", "delta_r_cmd", "delta_s_cmd"]


def fly(fmu: str, current: bool, step: float = 0.1):
    params = {"stop_at_path_end": True}
    if current:
        # The paper's test current, constant: V = 0.75 m/s, alpha = pi/4, beta = pi/6 (MODEL.md 7).
        params["current.model"] = 3
    return simulate_fmu(fmu, stop_time=300.0, output_interval=step, step_size=step, start_values=params, output=OUTPUTS)


def summary(r) -> dict:
    e, h = r["e"], r["h"]
    return {
        "steps": len(r) - 1,
        "time_s": float(r["time"][-1]),
        "complete": bool(r["path_complete"][-1]),
        "rms_e": float(np.sqrt(np.mean(e**2))),
        "max_e": float(np.max(np.abs(e))),
        "rms_h": float(np.sqrt(np.mean(h**2))),
        "max_h": float(np.max(np.abs(h))),
        "mean_u": float(np.mean(r["u_r"][len(r) // 4 :])),
    }


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("fmu")
    ap.add_argument("--current", action="store_true", help="only the run with the test current")
    args = ap.parse_args()
    cases = [("with test current", True)] if args.current else [("calm", False), ("with test current", True)]
    print(f"Test path flown on the FMU's PI/PID autopilots ({args.fmu}):")
    print(f"{'case':<18} {'steps':>6} {'time s':>7} {'RMS e m':>8} {'max e m':>8} {'RMS h m':>8} {'max h m':>8}")
    for name, current in cases:
        s = summary(fly(args.fmu, current))
        if not s["complete"]:
            print(f"{name}: the path was not completed in 300 s", file=sys.stderr)
            return 1
        print(
            f"{name:<18} {s['steps']:>6} {s['time_s']:>7.1f} {s['rms_e']:>8.3f} {s['max_e']:>8.3f}"
            f" {s['rms_h']:>8.3f} {s['max_h']:>8.3f}"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())

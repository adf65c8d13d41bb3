"""The vehicle FMU as an FMUGym plant: domain randomization of `vehicle.*` through FMUGym's own `random_vars`.

    .venv-fmugym/bin/python examples/fmugym/auv_plant.py target/fmu/auv_fmu.fmu [--episodes 3] [--seed 0]

FMUGym (`pip install fmugym`, 0.2; https://github.com/Fraunhofer-IIS/fmugym) is an FMU-based RL tool for control
under uncertainty: a gymnasium environment over any FMU whose config names the inputs, the outputs, their noise and
the "random variables" it samples per episode. It pins gymnasium below 0.30, so it runs in an environment of its own
(`make venv-fmugym`, from python/locks/fmugym.txt), not in this project's.

The plant: the FMU's test path on its autopilots, the action a residual on the rudder's PID (`delta_r_residual`, so
no Boolean switch needs to be set: FMUGym sets Reals only), the observation the cross-track error, the vertical-track
error and the rudder autopilot's own command. FMUGym's `random_vars` draw, per episode, every coefficient the robust
suite's `mismatch-30` condition moves (configs/scenarios.toml) uniformly in [nominal / 1.3, nominal * 1.3]: FMUGym's
boxes are uniform in the value, where the suite's factors are log-uniform, so the two Monte Carlos differ in shape,
not in range. Each episode reads the values back from the FMU, to show that FMUGym's draws reached it.
"""

from __future__ import annotations

import argparse
import sys
import tomllib
from pathlib import Path

import numpy as np
from fmpy import read_model_description
from fmugym import FMUGym, FMUGymConfig, VarSpace

SUITES = Path(__file__).resolve().parents[2] / "configs" / "scenarios.toml"
SPREAD = 1.3  # the robust suite's mismatch-30: factors within [1/1.3, 1.3]
OUTPUTS = {"e": 50.0, "h": 50.0, "delta_r_autopilot": 0.6}  # name: the observation box's half-width


def mismatched() -> list[str]:
    """The `vehicle.*` names the robust suite's mismatch-30 condition moves."""
    robust = tomllib.loads(SUITES.read_text())["robust"]
    (spec,) = [c for c in robust["conditions"] if c["name"] == "mismatch-30"]
    return [f"vehicle.{n}" for p in spec["vehicle"] for g in p["groups"] for n in robust["groups"][g]]


class AuvResidualPlant(FMUGym):
    """The rudder residual on the vehicle FMU: reward minus the squared cross-track error."""

    def __init__(self, config, seed: int = 0):
        self.init_states: dict[int, float] = {}  # FMUGym's _noisy_init fills it
        self._rng = np.random.default_rng(seed)
        super().__init__(config)

    def _noisy_init(self):
        # FMUGym's own: one sample of each random variable's box per episode (here from a seeded generator, so a
        # run is repeatable: gymnasium's Box.sample draws from the space's own unseeded stream)
        self.init_states = {}
        for reference, box in self.random_vars_refs.values():
            self.init_states[reference] = float(self._rng.uniform(box.low[0], box.high[0]))
        return self.init_states

    def compute_reward(self, obs, info):
        return -(float(obs[0]) ** 2)

    def _get_terminated(self):
        return self.time >= self.stop_time - 1e-9, False


def config(fmu: str, episode_seconds: float) -> FMUGymConfig:
    md = read_model_description(fmu)
    nominal = {v.name: float(v.start) for v in md.modelVariables if v.name.startswith("vehicle.") and v.start}
    inputs = VarSpace("inputs")
    inputs.add_var_box("delta_r_residual", -0.17, 0.17)
    outputs = VarSpace("outputs")
    for name, half in OUTPUTS.items():
        outputs.add_var_box(name, -half, half)
    random_vars = VarSpace("random_vars")
    for name in mismatched():
        low, high = sorted((nominal[name] / SPREAD, nominal[name] * SPREAD))
        random_vars.add_var_box(name, low, high)
    return FMUGymConfig(
        fmu_path=fmu,
        start_time=0.0,
        stop_time=episode_seconds,
        sim_step_size=0.1,
        action_step_size=0.1,
        inputs=inputs,
        outputs=outputs,
        random_vars=random_vars,
    )


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("fmu")
    ap.add_argument("--episodes", type=int, default=3)
    ap.add_argument("--seconds", type=float, default=60.0, help="episode length, s (the test path turns after 20 s)")
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args(argv)
    if args.episodes < 1 or not args.seconds > 0:
        print("auv_plant: give --episodes >= 1 and --seconds > 0", file=sys.stderr)
        return 2
    cfg = config(args.fmu, args.seconds)
    env = AuvResidualPlant(cfg, seed=args.seed)
    names = mismatched()
    refs = [env.random_vars_refs[n][0] for n in names]
    print(f"FMUGym randomizes {len(names)} vehicle coefficients (the robust suite's mismatch-30 groups)")
    print(f"{'episode':<8} {'vehicle.m':>10} {'vehicle.x_u':>12} {'RMS e m':>8} {'return':>9}")
    try:
        for k in range(args.episodes):
            obs, _ = env.reset()
            drawn = dict(zip(refs, env.fmu.getReal(refs), strict=True))
            if any(abs(drawn[r] - env.init_states[r]) > 1e-12 for r in refs):
                print(f"auv_plant: episode {k}: the FMU does not hold FMUGym's draws", file=sys.stderr)
                return 1
            errors, total, done = [float(obs[0])], 0.0, False
            while not done:
                obs, reward, done, truncated, _ = env.step(np.zeros(1, np.float32))
                errors.append(float(obs[0]))
                total += reward
                done = done or truncated
            m, x_u = (drawn[env.random_vars_refs[n][0]] for n in ("vehicle.m", "vehicle.x_u"))
            rms = float(np.sqrt(np.mean(np.square(errors))))
            print(f"{k:<8} {m:>10.3f} {x_u:>12.4f} {rms:>8.3f} {total:>9.2f}")
    finally:
        env.close()
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""auv-fmu-gym: train, evaluate, export and plot the paper's agents on the auv_fmu FMU."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from .envs import ENVS

AGENT_ALIASES = {"e2e": "PathFollowing", "ct": "CrossTrack", "vt": "VerticalTrack", **{name: name for name in ENVS}}


def _agent(text: str) -> str:
    if text not in AGENT_ALIASES:
        raise argparse.ArgumentTypeError(f"unknown agent {text!r}; one of {', '.join(AGENT_ALIASES)}")
    return AGENT_ALIASES[text]


def _policy(path: str | None, agent: str, fmu: str | None):
    """A policy for evaluation: an exported JSON file, or a training folder (its best model)."""
    from .export import NumpyPolicy, export_policy
    from .fmu import load_model
    from .train import load_run

    if path is None:
        return None
    p = Path(path)
    if p.is_file() and p.suffix == ".json":
        return NumpyPolicy.load(p)
    if p.is_dir():
        model, vec_normalize = load_run(p, "best")
        return NumpyPolicy(export_policy(model, agent, load_model(fmu).description, vec_normalize))
    raise FileNotFoundError(f"{path}: neither an exported policy (.json) nor a training folder")


def _controllers(args):
    from .evaluate import Controller

    controllers = []
    if args.pid:
        controllers.append(Controller("PID"))
    if args.e2e:
        controllers.append(Controller("end-to-end", e2e=_policy(args.e2e, "PathFollowing", args.fmu)))
    ct = _policy(args.ct, "CrossTrack", args.fmu)
    vt = _policy(args.vt, "VerticalTrack", args.fmu)
    if ct is not None and vt is not None and args.single:
        controllers.append(Controller("CT agent + PID elevator + PI surge", ct=ct))
        controllers.append(Controller("VT agent + PID rudder + PI surge", vt=vt))
    if ct is not None or vt is not None:
        agents = " + ".join(x for x, p in (("CT agent", ct), ("VT agent", vt)) if p is not None)
        controllers.append(Controller(f"{agents} + PI surge", ct=ct, vt=vt))
    if not controllers:
        raise ValueError("nothing to run: give --pid, --e2e POLICY, and/or --ct POLICY --vt POLICY")
    return controllers


def cmd_train(args) -> None:
    from .config import load_preset
    from .fmu import find_fmu
    from .train import train

    preset = load_preset(args.preset, args.config)
    out = Path(args.out or f"runs/{args.agent}-{args.preset}-seed{args.seed}")
    summary = train(
        args.agent,
        preset,
        out,
        fmu=str(find_fmu(args.fmu)),
        seed=args.seed,
        timesteps=args.timesteps,
        progress=not args.no_progress,
    )
    print(
        f"{summary['agent']}: {summary['timesteps']} steps in {summary['wall_seconds']} s "
        f"({summary['fps']} steps/s), best test-path reward {summary['best_eval_reward']}; saved in {out}"
    )


def cmd_export(args) -> None:
    import datetime

    from .export import export_policy, save
    from .fmu import load_model
    from .train import load_run

    model, vec_normalize = load_run(args.run, args.which)
    run_json = Path(args.run) / "run.json"
    run = json.loads(run_json.read_text()) if run_json.is_file() else {}
    agent = args.agent or run.get("agent")
    if agent is None:
        raise ValueError(f"{args.run} has no run.json: give --agent")
    metadata = {
        k: run[k]
        for k in ("preset", "config_version", "seed", "timesteps", "wall_seconds", "fps", "best_eval_reward")
        if k in run
    }
    if "preset_values" in run:
        metadata["training_env"] = run["preset_values"]["env"]
    metadata.update(model=args.which, exported=datetime.date.today().isoformat())
    document = export_policy(model, agent, load_model(args.fmu).description, vec_normalize, metadata)
    save(document, args.out)
    print(f"exported the {args.which} {agent} policy of {args.run} to {args.out}")


def cmd_eval(args) -> None:
    from .evaluate import evaluate, print_table, write
    from .fmu import find_fmu, load_model

    fmu = str(find_fmu(args.fmu))
    load_model(fmu)
    controllers = _controllers(args)
    rows = evaluate(controllers, args.conditions, fmu, args.max_steps)
    print_table(rows)
    about = {
        "path": "the FMU's test path, from rest at its first waypoint",
        "dt": 0.1,
        "conditions": {"calm": "no current", "current": "the test current (constant, current.model=constant)"},
        "policies": {"e2e": args.e2e, "ct": args.ct, "vt": args.vt},
    }
    write(rows, args.json, args.markdown, about)


def cmd_plot(args) -> None:
    from .evaluate import fly
    from .fmu import find_fmu, load_model
    from .plot import reward_figure, trajectory_figures

    fmu = str(find_fmu(args.fmu))
    load_model(fmu)
    files = []
    if args.pid or args.e2e or args.ct or args.vt:
        controllers = _controllers(args)
        for condition in args.conditions:
            trs = [fly(c, condition, fmu, args.max_steps) for c in controllers]
            files += trajectory_figures(trs, args.out, condition)
    for run in args.run or []:
        files.append(reward_figure(run, args.out))
    if not files:
        raise ValueError("nothing to plot: give controllers (--pid, --e2e, --ct, --vt) and/or --run FOLDER")
    for f in files:
        print(f)


class _Parser(argparse.ArgumentParser):
    """Usage errors as one line (and exit status 2), like every other error of the tool."""

    def error(self, message: str):
        self.exit(2, f"{self.prog}: error: {message} (see --help)\n")


def parser() -> argparse.ArgumentParser:
    p = _Parser(prog="auv-fmu-gym", description=__doc__)
    p.add_argument("--fmu", help="the FMU (default: $AUV_FMU or target/fmu/auv_fmu.fmu)")
    sub = p.add_subparsers(dest="command", required=True)

    t = sub.add_parser("train", help="train one agent with SB3 PPO and a preset")
    t.add_argument("agent", type=_agent, help="PathFollowing (e2e), CrossTrack (ct) or VerticalTrack (vt)")
    t.add_argument("--preset", default="fast", help="preset of the config file (paper, fast)")
    t.add_argument("--config", help="config file (default: configs/ppo.toml)")
    t.add_argument("--timesteps", type=int, help="override the preset's budget")
    t.add_argument("--seed", type=int, default=0)
    t.add_argument("--out", help="output folder (default: runs/AGENT-PRESET-seedN)")
    t.add_argument("--no-progress", action="store_true", help="no progress bar")
    t.set_defaults(func=cmd_train)

    x = sub.add_parser("export", help="export a trained policy to JSON for the Rust runtime")
    x.add_argument("run", help="training folder")
    x.add_argument("out", help="JSON file to write")
    x.add_argument("--which", choices=("best", "final"), default="best")
    x.add_argument("--agent", type=_agent, help="agent, if the folder has no run.json")
    x.set_defaults(func=cmd_export)

    for name, func, text in (
        ("eval", cmd_eval, "evaluate controllers on the test path"),
        ("plot", cmd_plot, "draw the paper's figures as PNG"),
    ):
        e = sub.add_parser(name, help=text)
        e.add_argument("--pid", action="store_true", help="the FMU's PID autopilots")
        e.add_argument("--e2e", metavar="POLICY", help="end-to-end agent (.json or training folder)")
        e.add_argument("--ct", metavar="POLICY", help="cross-track agent (rudder)")
        e.add_argument("--vt", metavar="POLICY", help="vertical-track agent (elevator)")
        e.add_argument("--single", action="store_true", help="with --ct and --vt: also each agent alone")
        e.add_argument("--conditions", nargs="+", choices=("calm", "current"), default=["calm", "current"])
        e.add_argument("--max-steps", type=int, default=3000)
        if name == "eval":
            e.add_argument("--json", help="write the results as JSON")
            e.add_argument("--markdown", help="write the table as markdown")
        else:
            e.add_argument("--run", nargs="+", help="training folders: episode reward against time steps")
            e.add_argument("--out", default="figures", help="folder for the PNG files")
        e.set_defaults(func=func)
    return p


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    try:
        args.func(args)
    except KeyboardInterrupt:
        print("auv-fmu-gym: interrupted", file=sys.stderr)
        return 130
    except Exception as err:  # every failure is reported as one line; the traceback is not for users
        reason = str(err).strip().splitlines()[0] if str(err).strip() else type(err).__name__
        print(f"auv-fmu-gym {args.command}: error: {reason}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())

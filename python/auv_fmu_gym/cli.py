"""auv-fmu-gym: train, evaluate, export and plot the paper's agents on the auv_fmu FMU."""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path

from auv_fmu_gym.basics.agents import ALIASES
from auv_fmu_gym.envs import ENVS


def _agent(text: str) -> str:
    if text not in ALIASES:
        raise argparse.ArgumentTypeError(f"unknown agent {text!r}; one of {', '.join(ALIASES)}")
    return ALIASES[text]


def _agents(names: list[str], budgets: dict | None = None) -> list[str]:
    """Agent names and aliases, `all` for every agent with a budget in `budgets` (a preset's timesteps: the paper's
    three), in order, without repeats."""
    agents: list[str] = []
    for name in names:
        every = [a for a in ENVS if budgets is None or a in budgets]
        for agent in every if name == "all" else [_agent(name)]:
            if agent not in agents:
                agents.append(agent)
    return agents


def cmd_train(args) -> None:
    from auv_fmu_gym.fmu import find_fmu
    from auv_fmu_gym.training.jobs import Job, command, parse_seeds, run_all
    from auv_fmu_gym.training.presets import load_preset
    from auv_fmu_gym.training.sb3 import train

    preset = load_preset(args.preset, args.config)
    if args.backend == "rllib" and args.ppo_impl is not None:
        raise ValueError("--ppo-impl is for --backend sb3 (RLlib runs its own PPO)")
    overrides = {"ppo_impl": args.ppo_impl, "vector": args.vector}
    preset.update({k: v for k, v in overrides.items() if v is not None})
    agents = _agents(args.agent, preset["timesteps"])
    if args.timesteps is None:
        unbudgeted = [a for a in agents if a not in preset["timesteps"]]
        if unbudgeted:
            raise ValueError(f"preset {args.preset!r} has no budget for {unbudgeted[0]}: pass --timesteps")
    seeds = parse_seeds(args.seeds) if args.seeds is not None else [args.seed]
    fmu = str(find_fmu(args.fmu))
    if args.timesteps is not None and args.timesteps < 1:
        raise ValueError(f"--timesteps {args.timesteps}: give at least 1")
    single = len(agents) * len(seeds) == 1
    folder = "resume" if args.resume else "overwrite" if args.overwrite else "new"
    rllib_only = [
        flag
        for flag, value in (
            ("--env-runners", args.env_runners),
            ("--cpus-per-env-runner", args.cpus_per_env_runner),
            ("--address", args.address),
        )
        if value is not None
    ]
    if args.backend == "sb3" and rllib_only:
        raise ValueError(f"{rllib_only[0]} is for --backend rllib")
    if args.backend == "rllib":
        if not single:
            raise ValueError(
                "--backend rllib trains one agent and seed per command (its env runners use the cores); "
                "several seeds or a search: `auv-fmu-gym sweep CONFIG`"
            )
        if args.jobs is not None:
            raise ValueError("--jobs is for several SB3 trainings; RLlib spreads one over --env-runners")
        from auv_fmu_gym.training.rllib import train_rllib

        out = Path(args.out or f"runs/{agents[0]}-{args.preset}-rllib-seed{seeds[0]}")
        summary = train_rllib(
            agents[0],
            preset,
            out,
            fmu,
            seed=seeds[0],
            timesteps=args.timesteps,
            env_runners=2 if args.env_runners is None else args.env_runners,
            cpus_per_env_runner=0.5 if args.cpus_per_env_runner is None else args.cpus_per_env_runner,
            address=args.address,
            progress=not args.no_progress,
            folder=folder,
        )
        print(
            f"{summary['agent']} (RLlib, {summary['env_runners']} env runners): {summary['timesteps']} steps in "
            f"{summary['wall_seconds']} s ({summary['fps']} steps/s), best validation score "
            f"{summary['validation_score']}; saved in {out}"
        )
        return
    if args.out and not single:
        raise ValueError(
            "--out names one run's folder: with several agents or seeds, each goes to runs/AGENT-PRESET-seedN"
        )
    if single:
        out = Path(args.out or f"runs/{agents[0]}-{args.preset}-seed{seeds[0]}")
        summary = train(
            agents[0],
            preset,
            out,
            fmu=fmu,
            seed=seeds[0],
            timesteps=args.timesteps,
            progress=not args.no_progress,
            folder=folder,
        )
        print(
            f"{summary['agent']}: {summary['timesteps']} steps in {summary['wall_seconds']} s "
            f"({summary['fps']} steps/s), best validation score {summary['validation_score']}; saved in {out}"
        )
        return
    jobs = [
        Job(
            agent,
            seed,
            Path(f"runs/{agent}-{args.preset}-seed{seed}"),
            int(args.timesteps or preset["timesteps"][agent]),
        )
        for agent in agents
        for seed in seeds
    ]
    parallel = args.jobs or os.cpu_count() or 1
    print(f"{len(jobs)} trainings ({', '.join(agents)} x seeds {args.seeds or seeds[0]}), {parallel} at a time")
    done = run_all(
        jobs,
        lambda j: command(j, args.preset, args.config, fmu, args.timesteps, folder, args.ppo_impl, args.vector),
        parallel,
        progress=not args.no_progress,
    )
    for job in done:
        status = f"done in {job.wall:.0f} s" if job.code == 0 else f"failed: {job.reason}"
        print(f"{job.label}: {status}; {job.out}")
    failed = [j for j in done if j.code != 0]
    if failed:
        raise RuntimeError(
            f"{len(failed)} of {len(done)} trainings failed, first {failed[0].label}: {failed[0].reason}"
        )


def cmd_sweep(args) -> None:
    from auv_fmu_gym.fmu import find_fmu
    from auv_fmu_gym.training.sweep import run_sweep, table

    out = Path(args.out or f"runs/sweeps/{Path(args.config).stem}")
    rows = run_sweep(
        args.config, out, str(find_fmu(args.fmu)), address=args.address, overwrite=args.overwrite, resume=args.resume
    )
    print(table(rows))
    print(f"{len(rows)} trials; the table: {out / 'summary.csv'}, the trials' run folders: {out / 'trials'}")
    failed = [r for r in rows if r["status"].startswith("error")]
    if failed:
        raise RuntimeError(
            f"{len(failed)} of {len(rows)} trials failed, first {failed[0]['trial']}: {failed[0]['status']}"
        )


def cmd_export(args) -> None:
    import datetime

    from auv_fmu_gym.export.policy import save
    from auv_fmu_gym.fmu import find_fmu, load_model
    from auv_fmu_gym.training.backends import export_run

    run_json = Path(args.run) / "run.json"
    run = json.loads(run_json.read_text()) if run_json.is_file() else {}
    agent = args.agent or run.get("agent")
    if agent is None:
        raise ValueError(f"{args.run} has no run.json: give --agent")
    metadata = {
        k: run[k]
        for k in ("preset", "config_version", "seed", "timesteps", "wall_seconds", "fps", "validation_score")
        if k in run
    }
    if "preset_values" in run:
        metadata["training_env"] = run["preset_values"]["env"]
    if "provenance" in run:
        metadata["provenance"] = run["provenance"]
    from auv_fmu_gym.training import provenance

    metadata["export_provenance"] = provenance.collect(find_fmu(args.fmu))
    metadata.update(model=args.which, exported=datetime.date.today().isoformat())
    document = export_run(args.run, args.which, agent, load_model(args.fmu).description, metadata)
    out = Path(args.out)
    written = []
    if args.format in ("onnx", "both"):  # built first: nothing is written if it cannot be
        try:
            from auv_fmu_gym.export.onnx_export import save_onnx, to_onnx
        except ModuleNotFoundError as err:
            raise RuntimeError(f"ONNX export needs {err.name}: pip install -e './python[dev]'") from None
        onnx_model = to_onnx(document)
    if args.format in ("json", "both"):
        written.append(out.with_suffix(".json") if args.format == "both" else out)
        save(document, written[-1])
    if args.format in ("onnx", "both"):
        written.append(out.with_suffix(".onnx") if args.format == "both" else out)
        save_onnx(onnx_model, written[-1])
    print(f"exported the {args.which} {agent} policy of {args.run} to {' and '.join(map(str, written))}")


def cmd_collect(args) -> None:
    """Each finished run into an experiment's folder: its best policy exported to INTO/policies/NAME.json, and its
    record (run.json, validation.csv, progress.csv gzipped) to INTO/training/NAME/, NAME the run's folder name; each
    file complete or absent. A folder without run.json (not finished) is refused before anything is written."""
    import argparse
    import gzip

    from auv_fmu_gym.basics.files import save_text

    runs = [Path(r) for r in args.runs]
    unfinished = [str(r) for r in runs if not (r / "run.json").is_file()]
    if unfinished:
        raise ValueError(f"not finished (no run.json): {', '.join(unfinished)}")
    into = Path(args.into)
    for run in runs:
        name = run.resolve().name
        export = {"run": str(run), "out": str(into / "policies" / f"{name}.json"), "format": "json"}
        cmd_export(argparse.Namespace(**export, which="best", agent=None, fmu=args.fmu))
        record = into / "training" / name
        for part in ("run.json", "validation.csv"):
            save_text(record / part, (run / part).read_text())
        partial = record / ".progress.csv.gz.partial"
        with gzip.GzipFile(partial, "wb", mtime=0) as f:
            f.write((run / "progress.csv").read_bytes())
        partial.replace(record / "progress.csv.gz")


def cmd_restamp(args) -> None:
    from auv_fmu_gym.basics.files import save_text
    from auv_fmu_gym.evaluation.field import INPUTS as FIELD_INPUTS
    from auv_fmu_gym.export import detour, field, law
    from auv_fmu_gym.export.avoidance import FORMAT as AVOIDANCE_FORMAT
    from auv_fmu_gym.export.gains import FORMAT as GAINS_FORMAT
    from auv_fmu_gym.export.gains import restamp_gains
    from auv_fmu_gym.export.policy import restamp, save
    from auv_fmu_gym.fmu import load_model

    description = load_model(args.fmu).description
    documents = [json.loads(Path(p).read_text()) for p in args.policy]
    # the parameter files (gains, the avoidance rule, the potential field) by format: the key of their values, and
    # what the FMU must have for them (None: the values' names, FMU parameters; the field sets the setpoints)
    parameter_files = {
        GAINS_FORMAT: ("gains", None),
        AVOIDANCE_FORMAT: ("parameters", None),
        field.FORMAT: ("parameters", [*FIELD_INPUTS, *field.SWITCHES]),
        detour.FORMAT: ("parameters", [*FIELD_INPUTS, *field.SWITCHES]),
    }

    def stamp(document):
        if document.get("format") in parameter_files:
            return restamp_gains(document, description, args.evidence, *parameter_files[document["format"]])
        return restamp(document, description, args.evidence)

    def guid(document):
        return (
            document["description"].get("fmu_guid")
            if document.get("format") in parameter_files
            else document["fmu"]["guid"]
        )

    stamped = [stamp(d) for d in documents]  # every check before any write
    for path, before, after in zip(args.policy, documents, stamped, strict=True):
        if after is before:
            print(f"{path}: already for the FMU {description.guid}")
            continue
        if after.get("format") in parameter_files:
            save_text(path, json.dumps(after, indent=1) + "\n")
        elif after.get("format") == law.FORMAT:  # a control law restamps as a policy does, written as a law is
            law.save(after, path)
        else:
            save(after, path)
        print(f"{path}: {guid(before)} -> {description.guid}")


def cmd_seal(args) -> None:
    from auv_fmu_gym.evaluation import sealed

    record = sealed.meet(args.folder, args.method, args.controller, args.chosen_on or sealed.CHECKPOINTS)
    repeat = f", a repeat of commit {record['repeat_of'][:12]}" if "repeat_of" in record else ""
    print(
        f"{args.method}: meets the test split at commit {record['commit'][:12]}{repeat} ({args.folder}/{sealed.LEDGER})"
    )


def cmd_eval(args) -> None:
    from auv_fmu_gym.evaluation.suite_eval import evaluate_suite
    from auv_fmu_gym.evaluation.tables import print_table, write

    document = evaluate_suite(
        args.controller,
        args.suite,
        args.split,
        args.condition,
        args.limit,
        args.fmu,
        backend=args.backend,
        threads=args.threads,
        baseline=args.baseline,
        suites_file=args.suites,
        progress=_progress if sys.stderr.isatty() else None,
    )
    print_table(document)
    errors = [r for r in document["rows"] if r.get("error")]
    for r in errors:
        print(f"{r['controller']} on {r['scenario']}: {r['error']}")
    write(document, args.json, args.markdown)


def cmd_report(args) -> None:
    try:
        import matplotlib  # noqa: F401
    except ImportError as err:
        raise ImportError("the report draws with matplotlib: pip install 'auv-fmu-gym[report]'") from err
    from auv_fmu_gym.report.build import build

    path = build(args.out, args.fmu, args.threads, args.quiet)
    # the page's path last, so that a terminal user can open it straight away
    print(f"report: {path.resolve().as_uri()}")


def _progress(done: int, total: int) -> None:
    print(f"\r{done}/{total} flights", end="\n" if done == total else "", file=sys.stderr, flush=True)


def cmd_plot(args) -> None:
    from auv_fmu_gym.evaluation.controllers import parse_controllers
    from auv_fmu_gym.evaluation.flight import TEST_PATH_CONDITIONS, fly
    from auv_fmu_gym.evaluation.plot import eval_figures, reward_figure, trajectory_figures
    from auv_fmu_gym.fmu import find_fmu
    from auv_fmu_gym.suite import expand

    files = []
    if args.controller:
        fmu = str(find_fmu(args.fmu))
        chosen = parse_controllers(args.controller, fmu)
        conditions = args.condition or list(TEST_PATH_CONDITIONS)
        for scenario in expand(args.suite, args.split, conditions, 1, fmu, args.suites):
            trs = [fly(c, scenario, fmu) for c in chosen]
            files += trajectory_figures(trs, args.out, scenario["condition"])
    elif args.condition:
        raise ValueError("--condition chooses the scenarios that --controller flies: give --controller too")
    if args.eval:
        files += eval_figures(_eval_document(args.eval), args.out)
    for run in args.run or []:
        files.append(reward_figure(run, args.out))
    if not files:
        raise ValueError("nothing to plot: give --controller SPEC, --eval DOC.json and/or --run FOLDER")
    for f in files:
        print(f)


def _eval_document(path: str) -> dict:
    from auv_fmu_gym.suite import EVAL_FORMAT

    p = Path(path)
    if not p.is_file():
        raise FileNotFoundError(f"{p}: no such evaluation document")
    try:
        document = json.loads(p.read_text())
    except json.JSONDecodeError as err:
        raise ValueError(f"{p}: not JSON ({err})") from None
    if not isinstance(document, dict) or document.get("format") != EVAL_FORMAT:
        raise ValueError(f"{p}: not an {EVAL_FORMAT} document (written by `auv-fmu-gym eval --json`)")
    return document


def _split(text: str) -> str:
    if text == "train":
        raise argparse.ArgumentTypeError("the train split is what training draws from: evaluate on test or validation")
    if text not in ("test", "validation"):
        raise argparse.ArgumentTypeError(f"split {text!r}: one of test, validation")
    return text


def _positive(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        value = 0
    if value < 1:
        raise argparse.ArgumentTypeError(f"{text!r} is not a positive integer")
    return value


class _Parser(argparse.ArgumentParser):
    """Usage errors as one line (and exit status 2), like every other error of the tool."""

    def error(self, message: str):
        self.exit(2, f"{self.prog}: error: {message} (see --help)\n")


def parser() -> argparse.ArgumentParser:
    p = _Parser(prog="auv-fmu-gym", description=__doc__)
    p.add_argument("--fmu", help="the FMU (default: $AUV_FMU or target/fmu/auv_fmu.fmu)")
    sub = p.add_subparsers(dest="command", required=True)

    t = sub.add_parser("train", help="train agents with PPO and a preset: SB3 (several: one process each) or Ray RLlib")
    t.add_argument(
        "agent",
        nargs="+",
        type=lambda x: x if x == "all" else _agent(x),
        help="PathFollowing (e2e), CrossTrack (ct), VerticalTrack (vt), or all",
    )
    t.add_argument("--preset", default="fast", help="preset of the config file (paper, fast)")
    t.add_argument("--config", help="config file (default: configs/ppo.toml)")
    t.add_argument("--timesteps", type=int, help="override the preset's budget")
    t.add_argument("--seed", type=int, default=0)
    t.add_argument("--seeds", help="several seeds: 0-4, or 0,2,7-9 (one run each)")
    t.add_argument("--jobs", type=_positive, help="trainings at once (default: the number of cores)")
    t.add_argument("--out", help="output folder (default: runs/AGENT-PRESET-seedN)")
    t.add_argument("--no-progress", action="store_true", help="no progress bar")
    t.add_argument(
        "--ppo-impl",
        choices=("jax", "lean", "sb3"),
        help="SB3's PPO as: jax (the update compiled by JAX), lean (a numpy rollout, SB3's update) or sb3 (stock); "
        "default: the preset's ppo_impl, else $AUV_PPO_IMPL, else jax if installed, else lean",
    )
    t.add_argument(
        "--vector",
        choices=("fmpy", "native"),
        help="the environments: native (one Rust batch, the same numbers bitwise) or fmpy (an FMPy instance each); "
        "default: the preset's vector, else $AUV_VECTOR, else fmpy",
    )
    t.add_argument(
        "--backend",
        choices=("sb3", "rllib"),
        default="sb3",
        help="sb3: Stable-Baselines3 PPO in this process (default); rllib: Ray RLlib's PPO over env runners",
    )
    t.add_argument("--env-runners", type=int, metavar="N", help="rllib: env runners (default 2; 0: the driver)")
    t.add_argument(
        "--cpus-per-env-runner", type=float, metavar="C", help="rllib: CPUs each env runner reserves (default 0.5)"
    )
    t.add_argument("--address", help="rllib: a running Ray cluster (`ray start --head` prints it; default: local)")
    mode = t.add_mutually_exclusive_group()
    mode.add_argument("--overwrite", action="store_true", help="empty the run folder first")
    mode.add_argument("--resume", action="store_true", help="continue from the run folder's last checkpoint")
    t.set_defaults(func=cmd_train)

    w = sub.add_parser("sweep", help="search seeds, preset values and reward variants with Ray Tune, on either backend")
    w.add_argument("config", help="sweep file (TOML; examples in configs/sweeps/)")
    w.add_argument("--out", help="folder for the trials and the summary (default: runs/sweeps/CONFIG-NAME)")
    w.add_argument("--address", help="a running Ray cluster (default: a local Ray on this machine's cores)")
    again = w.add_mutually_exclusive_group()
    again.add_argument("--overwrite", action="store_true", help="replace the sweep in --out")
    again.add_argument(
        "--resume", action="store_true", help="continue the sweep in --out (its trials from their last checkpoints)"
    )
    w.set_defaults(func=cmd_sweep)

    x = sub.add_parser("export", help="export a trained policy to JSON for the Rust runtime, or to ONNX")
    x.add_argument("run", help="training folder (SB3 or RLlib), or an RLlib checkpoint folder")
    x.add_argument("out", help="file to write (--format both: OUT with the suffixes .json and .onnx)")
    x.add_argument(
        "--format",
        choices=("json", "onnx", "both"),
        default="json",
        help="json: the runtime's auv-fmu-policy file (default); onnx: an ONNX model of the same document",
    )
    x.add_argument("--which", choices=("best", "final"), default="best")
    x.add_argument("--agent", type=_agent, help="agent, if the folder has no run.json")
    x.set_defaults(func=cmd_export)

    c = sub.add_parser(
        "collect", help="finished runs into an experiment's folder: each best policy exported, each run's record copied"
    )
    c.add_argument("runs", nargs="+", help="finished training folders (each with its run.json)")
    c.add_argument("--into", required=True, help="the experiment's folder (policies/ and training/ are made there)")
    c.set_defaults(func=cmd_collect)

    r = sub.add_parser(
        "restamp",
        help="move exported policies to the current FMU's GUID after an interface change that kept the behaviour",
    )
    r.add_argument("policy", nargs="+", help="exported policy files or PID gains files, rewritten in place")
    r.add_argument("--evidence", required=True, help="how the behaviour was shown unchanged (recorded in the file)")
    r.set_defaults(func=cmd_restamp)

    controller_help = "`pid` or `LABEL=A.json[+B.json]` (A, B: exported policies or training folders); repeatable"

    m = sub.add_parser(
        "seal",
        help="record that a method meets the sealed test split (once; refused if it met it with other files)",
    )
    m.add_argument("folder", type=Path, help="the experiment's folder (its test-flights.json)")
    m.add_argument("--method", required=True, help="the method's name in the experiment")
    m.add_argument(
        "--chosen-on",
        help="how its choice was made on the validation split (default: each run's best checkpoint by its own "
        "validation score, every seed reported)",
    )
    m.add_argument("--controller", action="append", required=True, metavar="SPEC", help=controller_help)
    m.set_defaults(func=cmd_seal)

    def scenarios(e, conditions_help):
        e.add_argument("--suite", default="standard", help="suite of the suites file (default: standard)")
        e.add_argument("--suites", metavar="FILE", help="suites file (default: configs/scenarios.toml)")
        e.add_argument("--split", type=_split, default="test", help="test (default) or validation")
        e.add_argument("--condition", action="append", metavar="C", help=conditions_help)

    e = sub.add_parser("eval", help="evaluate controllers on a scenario suite: rows, statistics, report")
    e.add_argument("--controller", action="append", required=True, metavar="SPEC", help=controller_help)
    scenarios(e, "a condition of the suite (repeatable; default: all)")
    e.add_argument("--limit", type=_positive, metavar="N", help="only the first N scenarios of each condition")
    e.add_argument(
        "--backend",
        choices=("python", "runtime"),
        default="runtime",
        help="runtime: auv-policy-run flies everything (default); python: FMPy and numpy policies",
    )
    e.add_argument("--threads", type=_positive, default=1, help="worker threads of the runtime backend")
    e.add_argument("--baseline", metavar="LABEL", help="the controller the others are paired against (default: pid)")
    e.add_argument("--json", metavar="OUT", help="write the auv-fmu-eval document")
    e.add_argument("--markdown", metavar="OUT", help="write the report as markdown")
    e.set_defaults(func=cmd_eval)

    g = sub.add_parser("plot", help="draw the paper's figures and an evaluation's distributions as PNG")
    g.add_argument("--controller", action="append", metavar="SPEC", help=controller_help + ": trajectory figures")
    scenarios(g, "the condition whose first scenario --controller flies (default: test-path-calm, test-path-current)")
    g.add_argument("--eval", metavar="DOC.json", help="an evaluation document: RMS e and h per condition")
    g.add_argument("--run", nargs="+", help="training folders: episode reward against time steps")
    g.add_argument("--out", default="figures", help="folder for the PNG files")
    g.set_defaults(func=cmd_plot)

    o = sub.add_parser(
        "report",
        help="fly the committed controllers on a sample of the test splits: a compact table and an HTML report",
    )
    o.add_argument("--out", default="target/report", help="folder for index.html (default: target/report)")
    o.add_argument("--fmu", help="the vehicle FMU (default: $AUV_FMU, the checkout's or the bundled one)")
    o.add_argument("--threads", type=_positive, default=2, help="worker threads of the policy runtime (default: 2)")
    o.add_argument("--quiet", action="store_true", help="no progress lines on standard error")
    o.set_defaults(func=cmd_report)

    u = sub.add_parser("tune-pid", help="tune the autopilots' gains with Optuna on the train split (a baseline)")
    u.add_argument("out", help="gains file to write (auv-fmu-pid-gains; OUT.trials.csv beside it)")
    u.add_argument("--suite", default="standard", help="suite of configs/scenarios.toml (default: standard)")
    _search_options(u, 20, "the suite", "random-calm, random-gauss-markov")
    u.set_defaults(func=cmd_tune_pid)

    a = sub.add_parser(
        "tune-avoidance",
        help="tune a classical avoidance (the FMU's rule, or the potential field) with Optuna on the colav suite's "
        "train split",
    )
    a.add_argument(
        "out", help="file to write (auv-fmu-avoidance, or auv-fmu-potential-field; OUT.trials.csv beside it)"
    )
    a.add_argument(
        "--method", choices=["rule", "field", "detour"], default="rule", help="the FMU's gap-seeking rule "
        "(default), the potential field or the rule with a memory (detour), the last two flown by the master through "
        "the autopilots' setpoints",
    )  # fmt: skip
    _search_options(a, 40, "the colav suite", "intermediate, proficient, advanced, expert")
    a.set_defaults(func=cmd_tune_avoidance)

    d = sub.add_parser(
        "distill",
        help="write agents as short formulas (control laws) by symbolic regression on their flights (DAgger)",
    )
    d.add_argument("policy", nargs="+", help="the agents' policy files (flown together, one action each)")
    d.add_argument("--out", required=True, help="folder for law_NAME.json per agent and distill.json (the record)")
    d.add_argument("--budget", type=_positive, default=16, help="most nodes per formula (default 16)")
    d.add_argument("--gains", help="an auv-fmu-pid-gains file the autopilots fly with beneath the agents")
    d.add_argument("--suite", default="standard", help="suite whose train split is flown (default: standard)")
    d.add_argument(
        "--condition", action="append", metavar="C", help="a condition to fly (repeatable; default: random-calm, "
        "random-gauss-markov)",
    )  # fmt: skip
    d.add_argument("--iterations", type=int, default=3, help="DAgger iterations after the agents' own (default 3)")
    d.add_argument("--per-iteration", type=_positive, default=3, help="train scenarios per condition and iteration")
    d.add_argument("--seed", type=int, default=0, help="the regression's seed")
    d.add_argument("--library", choices=["operon", "gplearn"], default="operon")
    d.add_argument("--effort", type=float, default=0.4, help="the search's size (generations; default 0.4)")
    d.set_defaults(func=cmd_distill)
    return p


def cmd_distill(args) -> None:
    from auv_fmu_gym.basics.files import save_text
    from auv_fmu_gym.distill import dagger
    from auv_fmu_gym.export import law
    from auv_fmu_gym.export.gains import read_gains
    from auv_fmu_gym.export.policy import NumpyPolicy

    agents = [NumpyPolicy.load(p) for p in args.policy]
    gains = None
    if args.gains is not None:
        gains = read_gains(args.gains)
        if gains is None:
            raise ValueError(f"{args.gains} is not an auv-fmu-pid-gains file")
    if args.iterations < 0 or args.effort <= 0:
        raise ValueError("--iterations must be at least 0 and --effort positive")
    conditions = args.condition or ["random-calm", "random-gauss-markov"]
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    run = dagger.run(
        agents, conditions, args.budget, args.iterations, args.per_iteration, args.seed, library=args.library,
        effort=args.effort, gains=gains, suite=args.suite, fmu=args.fmu,
    )  # fmt: skip
    for source, agent, chosen in zip(args.policy, agents, run["chosen"], strict=True):
        meta = {"distilled_from": source, "nodes": [chosen["nodes"]], "budget": args.budget, "seed": args.seed}
        path = out / f"law_{Path(source).stem}.json"
        law.save(law.document(agent.document, [chosen["text"]], meta), path)
        print(f"{path}: {agent.action_variables[0]} = clip({chosen['text']}, -1, 1) ({chosen['nodes']} nodes)")
    save_text(out / "distill.json", json.dumps(run, indent=1) + "\n")


def _search_options(parser, scenarios: int, suite: str, conditions: str) -> None:
    """The options of a tuning search (evaluation/tuning.py)."""
    parser.add_argument("--trials", type=_positive, default=150, help="Optuna trials (default 150)")
    parser.add_argument(
        "--scenarios", type=_positive, default=scenarios, help=f"train scenarios per condition (default {scenarios})"
    )
    parser.add_argument("--top", type=_positive, default=5, help="best trials flown on validation (default 5)")
    parser.add_argument("--seed", type=int, default=0, help="the sampler's seed")
    parser.add_argument(
        "--condition",
        action="append",
        metavar="C",
        help=f"a condition of {suite} to score on (repeatable; default: {conditions})",
    )
    parser.add_argument("--threads", type=_positive, default=2, help="worker threads of the runtime")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")


def cmd_tune_avoidance(args) -> None:
    from auv_fmu_gym.evaluation.avoidance_search import CONDITIONS, search_avoidance

    d = search_avoidance(
        args.out,
        trials=args.trials,
        scenarios=args.scenarios,
        top=args.top,
        conditions=tuple(args.condition or CONDITIONS),
        seed=args.seed,
        fmu=args.fmu,
        threads=args.threads,
        progress=not args.no_progress,
        method=args.method,
    )["description"]
    print(
        f"trial {d['chosen_trial']} of {d['trials']} ({d['completed_trials']} completed): success "
        f"{100 * d['train_success']:.1f}% on train, {100 * d['validation_success']:.1f}% on validation (the "
        f"provisional values: {100 * d['provisional_validation_success']:.1f}% on validation); written to {args.out}"
    )


def cmd_tune_pid(args) -> None:
    from auv_fmu_gym.evaluation.pid_search import CONDITIONS, search_gains

    d = search_gains(
        args.out,
        trials=args.trials,
        scenarios=args.scenarios,
        top=args.top,
        conditions=tuple(args.condition or CONDITIONS),
        suite_name=args.suite,
        seed=args.seed,
        fmu=args.fmu,
        threads=args.threads,
        progress=not args.no_progress,
    )["description"]
    paper_v = d["paper_validation_score"]
    print(
        f"trial {d['chosen_trial']} of {d['trials']} ({d['completed_trials']} completed): mean RMS e + h "
        f"{d['train_score']:.3f} m on train, {d['validation_score']:.3f} m on validation (the paper's gains: "
        f"{d['paper_train_score']:.3f} and {'-' if paper_v is None else f'{paper_v:.3f}'} m); written to {args.out}"
    )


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
        # Bad input (a spec, a condition, a file, a value) is a usage error, as argparse's: status 2.
        return 2 if isinstance(err, ValueError | FileNotFoundError | KeyError) else 1
    return 0


if __name__ == "__main__":
    sys.exit(main())

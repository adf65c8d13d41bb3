"""Searches over seeds, preset values and reward variants with Ray Tune, on either training backend.

A sweep file (TOML, `version = 1`) holds one `[sweep]` table (agent, backend, preset, budget, search, samples,
concurrency), a `[space]` table (the searched keys: `seed`, or `SECTION.KEY` of the preset such as
`ppo.learning_rate` or `env.reward`; a list is a grid axis, or a choice for random and Optuna searches; a table
`{ uniform = [a, b] }`, `{ loguniform = [a, b] }`, `{ randint = [a, b] }` (b excluded) or `{ choice = [...] }` a
distribution) and optionally `[asha]` (early stopping on the validation score). Each trial is a function trainable
that runs `sb3.train` (SB3) or `rllib.train_rllib` into `OUT/trials/TRIAL` and reports after every validation
pass with the checkpoint of that pass; a trial that dies restarts from its last checkpoint through the same
`--resume` path. The table of every trial goes to `OUT/summary.csv` and `OUT/summary.json`.
"""

from __future__ import annotations

import copy
import csv
import json
import math
import shutil
from pathlib import Path
from typing import Any

from auv_fmu_gym.basics.files import recorded_path
from auv_fmu_gym.training.run import CHECKPOINT, swap_in

SWEEP_VERSION = 1
SEARCHES = ("grid", "random", "optuna")
BACKENDS = ("sb3", "rllib")
SWEEP_KEYS = {
    "agent": None,
    "backend": "sb3",
    "preset": "fast",
    "config": None,
    "timesteps": None,
    "seed": 0,
    "search": "grid",
    "samples": 1,
    "concurrency": None,
    "max_failures": 2,
    "env_runners": 2,
    "cpus_per_env_runner": 0.5,
    "description": "",
}
ASHA_KEYS = ("grace_period", "reduction_factor")
DISTRIBUTIONS = ("uniform", "loguniform", "randint", "choice")
METRIC = "score"  # the validation score, higher is better
SUMMARY_FIELDS = ("trial", "status", "best_score", "last_score", "timesteps", "restarts", "node", "params", "folder")


def load_sweep(path: str | Path) -> dict[str, Any]:
    """The sweep of a sweep file, checked: every key known, the space's keys in the preset, the searches' rules."""
    from auv_fmu_gym.basics.agents import ALIASES
    from auv_fmu_gym.basics.files import read_versioned
    from auv_fmu_gym.training.presets import load_preset

    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"sweep file not found: {path}")
    document = read_versioned(path, SWEEP_VERSION)
    unknown = [k for k in document if k not in ("version", "sweep", "space", "asha")]
    if unknown:
        raise ValueError(f"{path}: unknown table {unknown[0]!r}; tables: sweep, space, asha")
    table = document.get("sweep")
    if not isinstance(table, dict):
        raise ValueError(f"{path}: no [sweep] table")
    for key in table:
        if key not in SWEEP_KEYS:
            raise ValueError(f"{path}: unknown key {key!r} in [sweep]; known: {', '.join(SWEEP_KEYS)}")
    sweep = {k: table.get(k, default) for k, default in SWEEP_KEYS.items()}
    if sweep["agent"] not in ALIASES:
        raise ValueError(f"{path}: [sweep] agent {sweep['agent']!r}; one of {', '.join(ALIASES)}")
    sweep["agent"] = ALIASES[sweep["agent"]]
    if sweep["backend"] not in BACKENDS:
        raise ValueError(f"{path}: [sweep] backend {sweep['backend']!r}; one of {', '.join(BACKENDS)}")
    if sweep["search"] not in SEARCHES:
        raise ValueError(f"{path}: [sweep] search {sweep['search']!r}; one of {', '.join(SEARCHES)}")
    for key in ("samples", "max_failures", "env_runners"):
        if not isinstance(sweep[key], int) or sweep[key] < (1 if key == "samples" else 0):
            raise ValueError(f"{path}: [sweep] {key} = {sweep[key]!r} is not a valid count")
    if sweep["config"] is not None:
        sweep["config"] = str((path.parent / sweep["config"]).resolve())
    preset = load_preset(sweep["preset"], sweep["config"])
    sweep["config"] = preset["config"]
    space = document.get("space", {})
    if not isinstance(space, dict) or not space:
        raise ValueError(f"{path}: an empty [space]: give at least one searched key (seed = [0, 1], ...)")
    for key, value in space.items():
        _check_axis(path, key, value, sweep["search"])
        if key != "seed":
            apply(preset, {key: _example(value)}, path)  # a key the preset does not read is refused here
    asha = document.get("asha")
    if asha is not None:
        for key in asha:
            if key not in ASHA_KEYS:
                raise ValueError(f"{path}: unknown key {key!r} in [asha]; known: {', '.join(ASHA_KEYS)}")
        asha = {
            "grace_period": int(asha.get("grace_period", 1)),
            "reduction_factor": int(asha.get("reduction_factor", 2)),
        }
    return {**sweep, "space": space, "asha": asha, "file": str(path.resolve())}


def _check_axis(path: Path, key: str, value, search: str) -> None:
    if isinstance(value, list):
        if not value:
            raise ValueError(f"{path}: [space] {key} is an empty list")
        return
    if not isinstance(value, dict) or len(value) != 1 or next(iter(value)) not in DISTRIBUTIONS:
        raise ValueError(
            f"{path}: [space] {key} must be a list or one of {{ {' | '.join(DISTRIBUTIONS)} = [...] }}, not {value!r}"
        )
    ((kind, args),) = value.items()
    if kind != "choice" and (not isinstance(args, list) or len(args) != 2 or not args[0] < args[1]):
        raise ValueError(f"{path}: [space] {key}: {kind} takes [low, high] with low < high, not {args!r}")
    if kind == "loguniform" and args[0] <= 0:
        raise ValueError(f"{path}: [space] {key}: loguniform needs low > 0")
    if kind == "choice" and (not isinstance(args, list) or not args):
        raise ValueError(f"{path}: [space] {key}: choice takes a non-empty list")


def _example(value):
    if isinstance(value, list):
        return value[0]
    ((_, args),) = value.items()
    return args[0]


def apply(preset: dict[str, Any], overrides: dict[str, Any], where: str | Path = "sweep") -> dict[str, Any]:
    """A copy of `preset` with `SECTION.KEY` (or top-level `KEY`) values replaced, checked as a preset is."""
    from auv_fmu_gym.training.presets import SECTIONS, check_keys

    out = copy.deepcopy(preset)
    for key, value in overrides.items():
        section, _, name = key.partition(".")
        if name:
            if section not in SECTIONS:
                raise ValueError(f"{where}: [space] {key}: {section!r} is not a preset section ({', '.join(SECTIONS)})")
            out[section][name] = value
        else:
            out[key] = value
    check_keys(
        {k: v for k, v in out.items() if k not in ("name", "config", "config_version")}, out["name"], Path(where)
    )
    return out


def param_space(sweep: dict[str, Any]) -> dict[str, Any]:
    """The space as Ray Tune's: lists as grid axes (grid search) or choices, tables as distributions."""
    from ray import tune

    space = {}
    for key, value in sweep["space"].items():
        if isinstance(value, list):
            space[key] = tune.grid_search(value) if sweep["search"] == "grid" else tune.choice(value)
            continue
        ((kind, args),) = value.items()
        sample = {"uniform": tune.uniform, "loguniform": tune.loguniform, "randint": tune.randint}
        space[key] = tune.choice(args) if kind == "choice" else sample[kind](*args)
    return space


def trial_bundles(sweep: dict[str, Any]) -> list[dict[str, float]]:
    """What one trial reserves: a CPU for SB3 (its envs step in the trial's process); for RLlib the learner's
    CPU plus one bundle per env runner, in one placement group so that they are scheduled together."""
    if sweep["backend"] == "sb3":
        return [{"CPU": 1.0}]
    return [{"CPU": 1.0}] + [{"CPU": float(sweep["cpus_per_env_runner"])}] * int(sweep["env_runners"])


def trial_resources(sweep: dict[str, Any]):
    from ray import tune

    bundles = trial_bundles(sweep)
    return {"cpu": bundles[0]["CPU"]} if len(bundles) == 1 else tune.PlacementGroupFactory(bundles)


def trial_cpus(sweep: dict[str, Any]) -> float:
    return sum(b["CPU"] for b in trial_bundles(sweep))


def run_trial(config: dict[str, Any], sweep: dict[str, Any], fmu: str, out: str) -> None:
    """One trial (a Tune function trainable): the preset with the trial's values, trained into its folder."""
    from ray import tune

    from auv_fmu_gym.training.presets import load_preset
    from auv_fmu_gym.training.rllib import ray_node

    preset = apply(load_preset(sweep["preset"], sweep["config"]), {k: v for k, v in config.items() if k != "seed"})
    if preset["env"].get("partner"):
        preset["env"]["partner"] = str(_absolute(preset["env"]["partner"]))
    seed = int(config.get("seed", sweep["seed"]))
    folder = Path(out) / "trials" / tune.get_context().get_trial_name()
    checkpoint = tune.get_checkpoint()
    if checkpoint is not None:  # a restart: the last reported checkpoint, resumed as `train --resume` resumes
        folder.mkdir(parents=True, exist_ok=True)
        restored = folder / "checkpoint.restored"
        shutil.rmtree(restored, ignore_errors=True)
        with checkpoint.as_directory() as d:
            shutil.copytree(d, restored)
        swap_in(restored, folder / CHECKPOINT)
        mode = "resume"
    else:
        mode = "overwrite" if folder.is_dir() and any(folder.iterdir()) else "new"

    def report(figures: dict[str, Any], checkpoint_folder: Path) -> None:
        figures = {**figures, "run_folder": str(folder), "node": ray_node()}
        tune.report(figures, checkpoint=tune.Checkpoint.from_directory(str(checkpoint_folder)))

    if sweep["backend"] == "sb3":
        from auv_fmu_gym.training.sb3 import train

        train(sweep["agent"], preset, folder, fmu=fmu, seed=seed, timesteps=sweep["timesteps"], progress=False,
              folder=mode, report=report)  # fmt: skip
    else:
        from auv_fmu_gym.training.rllib import train_rllib

        train_rllib(sweep["agent"], preset, folder, fmu, seed=seed, timesteps=sweep["timesteps"],
                    env_runners=sweep["env_runners"], cpus_per_env_runner=sweep["cpus_per_env_runner"],
                    progress=False, folder=mode, report=report)  # fmt: skip


def _absolute(path: str) -> Path:
    from auv_fmu_gym.basics.files import repository_root

    p = Path(path)
    return p if p.is_absolute() else (repository_root() / p).resolve()


def tune_config(sweep: dict[str, Any], concurrency: int):
    """Tune's TuneConfig for the sweep: the search algorithm, ASHA on the validation score if asked."""
    from ray import tune

    search_alg = None
    if sweep["search"] == "optuna":
        from ray.tune.search.optuna import OptunaSearch

        search_alg = OptunaSearch(seed=int(sweep["seed"]))
    scheduler = None
    if sweep["asha"] is not None:
        from ray.tune.schedulers import ASHAScheduler

        scheduler = ASHAScheduler(
            time_attr="training_iteration",  # validation passes: one report each
            max_t=max(1, passes(sweep)),
            grace_period=sweep["asha"]["grace_period"],
            reduction_factor=sweep["asha"]["reduction_factor"],
        )
    return tune.TuneConfig(
        metric=METRIC,
        mode="max",
        search_alg=search_alg,
        scheduler=scheduler,
        num_samples=int(sweep["samples"]),
        max_concurrent_trials=concurrency,
    )


def passes(sweep: dict[str, Any]) -> int:
    """The validation passes of a full trial (its reports)."""
    from auv_fmu_gym.training.presets import load_preset

    preset = load_preset(sweep["preset"], sweep["config"])
    total = int(sweep["timesteps"] or preset["timesteps"][sweep["agent"]])
    return math.ceil(total / int(preset["validation"]["freq"]))


def run_sweep(
    path: str | Path,
    out: str | Path,
    fmu: str,
    address: str | None = None,
    overwrite: bool = False,
    resume: bool = False,
) -> list[dict[str, Any]]:
    """Run the sweep of file `path` into folder `out`; the summary rows, best first. `resume` continues a sweep
    whose driver stopped (Tune's experiment state in OUT/tune; unfinished and errored trials go on from their
    last checkpoints), provided the sweep file still says what OUT/sweep.json recorded."""
    from auv_fmu_gym.training.rllib import init_ray, require_ray

    require_ray()
    import ray
    from ray import tune

    sweep = load_sweep(path)
    out = Path(out).resolve()
    recorded = out / "sweep.json"
    if resume:
        if not tune.Tuner.can_restore(str(out / "tune")):
            raise ValueError(f"{out} holds no sweep to resume (no Tune experiment in {out / 'tune'})")
        before = json.loads(recorded.read_text()) if recorded.is_file() else {}
        changed = [k for k in sweep if k != "file" and before.get(k) != sweep[k]]
        if changed:
            raise ValueError(f"{path} is not the sweep {out} ran: {changed[0]} differs from {recorded}")
    elif out.is_dir() and any(out.iterdir()):
        if not overwrite:
            raise ValueError(
                f"{out} is not empty: pass --overwrite to replace the sweep in it, --resume to continue it"
            )
        if not recorded.is_file():
            raise ValueError(f"{out} holds no sweep (no sweep.json): refusing to empty it")
        shutil.rmtree(out)
    if not resume:
        out.mkdir(parents=True, exist_ok=True)
        recorded.write_text(json.dumps(sweep, indent=1) + "\n")
    fmu = str(Path(fmu).resolve())

    started = init_ray(address)
    try:
        cpus = float(ray.cluster_resources().get("CPU", 1))
        fits = max(1, int(cpus // trial_cpus(sweep)))
        concurrency = int(sweep["concurrency"] or fits)
        trainable = tune.with_resources(
            tune.with_parameters(run_trial, sweep=sweep, fmu=fmu, out=str(out)), trial_resources(sweep)
        )
        if resume:
            tuner = tune.Tuner.restore(
                str(out / "tune"),
                trainable,
                resume_unfinished=True,
                resume_errored=True,
                param_space=param_space(sweep),
            )
        else:
            tuner = tune.Tuner(
                trainable,
                param_space=param_space(sweep),
                tune_config=tune_config(sweep, concurrency),
                run_config=tune.RunConfig(
                    name="tune",
                    storage_path=str(out),
                    failure_config=tune.FailureConfig(max_failures=int(sweep["max_failures"])),
                    checkpoint_config=tune.CheckpointConfig(num_to_keep=2),
                    verbose=1,  # Tune's status table now and then: a sweep runs for hours
                ),
            )
        results = tuner.fit()
    finally:
        if started:
            ray.shutdown()
    rows = summarize(results)
    write_summary(rows, out)
    return rows


def summarize(results) -> list[dict[str, Any]]:
    """A row per trial: status (completed, stopped early by ASHA, or error), best and last validation score,
    steps, restarts (resumes from a checkpoint), its Ray node, the trial's values and its run folder; best first."""
    rows = []
    for result in results:
        frame = result.metrics_dataframe
        scores = [] if frame is None or METRIC not in frame else [float(x) for x in frame[METRIC].dropna()]
        metrics = result.metrics or {}
        folder = Path(metrics["run_folder"]) if metrics.get("run_folder") else None
        completed = folder is not None and (folder / "run.json").is_file()
        if result.error is not None:
            status = f"error: {str(result.error).strip().splitlines()[-1][:200]}"
        else:
            status = "completed" if completed else "stopped early (ASHA)"
        rows.append(
            {
                "trial": metrics.get("trial_id") or Path(result.path).name,
                "status": status,
                "best_score": max(scores) if scores else None,
                "last_score": scores[-1] if scores else None,
                "timesteps": metrics.get("timesteps"),
                # each resume renames the progress log it continues
                "restarts": len(list(folder.glob("progress.before-*.csv"))) if folder is not None else 0,
                "node": metrics.get("node"),  # the Ray node of its last report (first 8 hex digits of the id)
                "params": dict(result.config or {}),
                "folder": recorded_path(folder) if folder is not None else None,
            }
        )
    rows.sort(key=lambda r: -math.inf if r["best_score"] is None else r["best_score"], reverse=True)
    return rows


def write_summary(rows: list[dict[str, Any]], out: Path) -> None:
    """OUT/summary.json and OUT/summary.csv (the values as JSON in one column), each complete or absent."""
    import io

    from auv_fmu_gym.basics.files import save_text

    save_text(out / "summary.json", json.dumps(rows, indent=1) + "\n")
    buffer = io.StringIO()
    writer = csv.writer(buffer)
    writer.writerow(SUMMARY_FIELDS)
    for r in rows:
        writer.writerow([json.dumps(r[k], sort_keys=True) if k == "params" else r[k] for k in SUMMARY_FIELDS])
    save_text(out / "summary.csv", buffer.getvalue())


def table(rows: list[dict[str, Any]]) -> str:
    """The summary as a text table, best first."""

    def fmt(x):
        return "-" if x is None else f"{x:.4g}" if isinstance(x, float) else str(x)

    header = ["trial", "status", "best score", "last score", "steps", "restarts", "node", "values"]
    body = [
        [r["trial"], r["status"], fmt(r["best_score"]), fmt(r["last_score"]), fmt(r["timesteps"]), str(r["restarts"]),
         fmt(r["node"]), ", ".join(f"{k}={fmt(v)}" for k, v in r["params"].items())]
        for r in rows
    ]  # fmt: skip
    widths = [max(len(row[i]) for row in [header, *body]) for i in range(len(header))]
    return "\n".join(
        "  ".join(c.ljust(w) for c, w in zip(row, widths, strict=True)).rstrip() for row in [header, *body]
    )

"""The scenario suites of configs/scenarios.toml, through the Rust policy runtime.

A scenario becomes FMU parameter values in one place only, `auv-policy-run suite --expand`; this module runs
that command (and the runtime's `suite` and `stats` commands) and reads what they write. It never draws an
evaluation scenario itself. The one thing Python reads from the suites file directly is the `train` split's seed
range, from which the environments draw their training episodes (`train_range`).
"""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import Any

from auv_fmu_gym.basics.files import data_file, read_section

RUNTIME_ENV = "AUV_POLICY_RUN"
# configs/scenarios.toml's formats: 2 adds the vehicle, sensor and actuator distributions, 3 the vehicle's given
# factors, 4 no key (the colav validation split's 50 scenarios a level)
SUITES_VERSIONS = (1, 2, 3, 4)
SEED_MAX = 2**31 - 1
EVAL_SPLITS = ("test", "validation")
SCENARIOS_FORMAT = "auv-fmu-scenarios"
EVAL_FORMAT = "auv-fmu-eval"
DOCUMENT_VERSION = 3  # of both formats (2: the start transient apart; 3: drawn values and `factors` in the rows)


class SuiteError(ValueError):
    """A refusal of the policy runtime (its one-line reason) or a malformed suites file."""


def default_suites_file() -> Path:
    return data_file("configs/scenarios.toml")


def find_runtime() -> Path:
    """$AUV_POLICY_RUN, else target/release/auv-policy-run of the source tree, else the wheel's."""
    path = os.environ.get(RUNTIME_ENV)
    if path:
        found = Path(path).expanduser().resolve()
        if not found.is_file():
            raise FileNotFoundError(f"${RUNTIME_ENV} = {path}: no such file")
        return found
    found = data_file("target/release/auv-policy-run")
    if not found.is_file():
        raise FileNotFoundError(f"the policy runtime {found} is not built: run `make runtime` (or set ${RUNTIME_ENV})")
    return found


def runtime_command() -> None:
    """The `auv-policy-run` command of an installed package: the policy runtime (`find_runtime`: the bundled binary
    of a wheel) in this process's place, with the same arguments; it finds the bundled FMU, suites and policies
    beside itself (policy-runtime/src/locate.rs)."""
    try:
        binary = find_runtime()
    except FileNotFoundError as err:
        sys.exit(f"auv-policy-run: {err}")
    if binary == Path(sys.argv[0]).resolve():
        sys.exit(f"auv-policy-run: ${RUNTIME_ENV} names this command, not the runtime binary")
    os.execv(binary, [str(binary), *sys.argv[1:]])


def _suites_file(suites_file: str | os.PathLike | None) -> Path:
    path = Path(suites_file) if suites_file is not None else default_suites_file()
    if not path.is_file():
        raise FileNotFoundError(f"suites file not found: {path}")
    return path.resolve()


def train_range(suite: str = "standard", suites_file: str | os.PathLike | None = None) -> tuple[int, int]:
    """(first, last) of the suite's `train` split: the seeds that training may draw, both ends included."""
    path = _suites_file(suites_file)
    split = read_section(path, SUITES_VERSIONS, suite, "suite", SuiteError).get("splits", {}).get("train")
    if not isinstance(split, dict):
        raise SuiteError(f"{path}: suite {suite!r} has no [{suite}.splits] train range")
    first, last = split.get("first"), split.get("last")
    if not (isinstance(first, int) and isinstance(last, int) and 0 <= first <= last <= SEED_MAX):
        raise SuiteError(f"{path}: {suite}.splits.train must have integers 0 <= first <= last <= 2^31 - 1")
    return first, last


def goal_radius(suite: str, suites_file: str | os.PathLike | None = None) -> float | None:
    """The suite's `goal_radius` (m): a run among obstacles succeeds only if it ends within it of the path's last
    waypoint; None when the suite sets none."""
    value = read_section(_suites_file(suites_file), SUITES_VERSIONS, suite, "suite", SuiteError).get("goal_radius")
    return None if value is None else float(value)


# `auv-policy-run suite`'s exit status when it flew everything and wrote its documents, but a controller failed on
# every flight (the rows carry each error; docs/EVALUATION.md, exit codes): a result to read, not a refusal.
ALL_FAILED = 1


def run(arguments: list[str], accept: tuple[int, ...] = (0,)) -> str:
    """Runs `auv-policy-run ARGUMENTS`; its standard output, or a SuiteError with its one-line reason (for an exit
    status not in `accept`)."""
    runtime = find_runtime()
    done = subprocess.run([str(runtime), *arguments], capture_output=True, text=True)
    if done.returncode not in accept:
        lines = [line for line in done.stderr.splitlines() if line.strip()]
        reason = lines[-1] if lines else f"exit status {done.returncode}"
        raise SuiteError(reason.removeprefix("auv-policy-run: "))
    return done.stdout


def _common(
    suite: str,
    split: str,
    conditions,
    fmu: str | os.PathLike | None,
    suites_file: str | os.PathLike | None,
    limit: int | None = None,
) -> list[str]:
    from auv_fmu_gym.fmu import find_fmu

    if split == "train":
        # Its first scenarios are what the PID search (evaluation.pid_search) flies; an evaluation never does.
        if limit is None:
            raise SuiteError("the train split is what training draws from: evaluate on test or validation")
    elif split not in EVAL_SPLITS:
        raise SuiteError(f"split {split!r}: evaluate on one of {', '.join(EVAL_SPLITS)}")
    args = ["--fmu", str(find_fmu(fmu)), "--suites", str(_suites_file(suites_file)), "--suite", suite]
    args += ["--split", split]
    for c in conditions or ():
        args += ["--condition", c]
    return args


def _limit(limit: int | None) -> list[str]:
    if limit is None:
        return []
    if int(limit) < 1:
        raise SuiteError(f"--limit {limit}: give at least 1")
    return ["--limit", str(int(limit))]


def expansion(
    suite: str = "standard",
    split: str = "test",
    conditions: list[str] | None = None,
    limit: int | None = None,
    fmu: str | os.PathLike | None = None,
    suites_file: str | os.PathLike | None = None,
) -> dict[str, Any]:
    """The `auv-fmu-scenarios` document: the suite, the split, the FMU and the expanded scenarios."""
    args = ["suite", *_common(suite, split, conditions, fmu, suites_file, limit), *_limit(limit), "--expand"]
    document = json.loads(run(args))
    if document.get("format") != SCENARIOS_FORMAT or document.get("version") != DOCUMENT_VERSION:
        raise SuiteError(
            f"the runtime wrote {document.get('format')!r} version {document.get('version')!r}, "
            f"not an {SCENARIOS_FORMAT} document of version {DOCUMENT_VERSION}: rebuild it with `make runtime`"
        )
    return document


def expand(
    suite: str = "standard",
    split: str = "test",
    conditions: list[str] | None = None,
    limit: int | None = None,
    fmu: str | os.PathLike | None = None,
    suites_file: str | os.PathLike | None = None,
) -> list[dict[str, Any]]:
    """The scenarios of `conditions` (default: all of the suite's) in `split`, the first `limit` of each:
    `{suite, condition, split, index, scenario, seed, current_seed, parameters, step, max_steps, path_length, u_d}`.
    """
    return expansion(suite, split, conditions, limit, fmu, suites_file)["scenarios"]


def fly_suite(
    controllers: list[str],
    suite: str = "standard",
    split: str = "test",
    conditions: list[str] | None = None,
    limit: int | None = None,
    fmu: str | os.PathLike | None = None,
    suites_file: str | os.PathLike | None = None,
    threads: int = 1,
    baseline: str | None = None,
    transfer: str | None = None,
) -> dict[str, Any]:
    """`auv-policy-run suite`: every controller SPEC on every scenario; the `auv-fmu-eval` document. The train
    split flies only with a `limit` (its first scenarios: tuning on train). `transfer` is the runtime's
    `--transfer` (ordered, the default, or delayed: a Jacobi master's order)."""
    args = ["suite", *_common(suite, split, conditions, fmu, suites_file, limit), *_limit(limit)]
    for spec in controllers:
        args += ["--controller", spec]
    args += ["--threads", str(max(1, int(threads))), "--quiet"]
    if baseline is not None:
        args += ["--baseline", baseline]
    if transfer is not None:
        args += ["--transfer", transfer]
    with tempfile.TemporaryDirectory(prefix="auv-fmu-eval-") as tmp:
        out = Path(tmp) / "eval.json"
        # a controller that failed everywhere still has its rows (a search prunes it; an evaluation shows it at 0%)
        run([*args, "--json", str(out)], accept=(0, ALL_FAILED))
        return json.loads(out.read_text())


def statistics(document: dict[str, Any], baseline: str | None = None) -> dict[str, Any]:
    """`auv-policy-run stats`: the document with the statistics of its rows (NaN metrics written as null)."""
    with tempfile.TemporaryDirectory(prefix="auv-fmu-stats-") as tmp:
        rows, out = Path(tmp) / "rows.json", Path(tmp) / "stats.json"
        rows.write_text(strict_json(document))
        args = ["stats", "--rows", str(rows), "--json", str(out), "--quiet"]
        if baseline is not None:
            args += ["--baseline", baseline]
        run(args)
        return json.loads(out.read_text())


def _no_nan(value):
    """JSON has no NaN: as the runtime does, write it (and infinities) as null."""
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, dict):
        return {k: _no_nan(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_no_nan(v) for v in value]
    return value


def strict_json(document: dict[str, Any], indent: int | None = 1) -> str:
    """A document as strict JSON, NaN and infinities as null (the runtime's documents; export.policy_text is the
    policy file's own layout)."""
    return json.dumps(_no_nan(document), indent=indent, allow_nan=False) + "\n"

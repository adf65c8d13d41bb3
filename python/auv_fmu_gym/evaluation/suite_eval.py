"""A suite's evaluation, the `auv-fmu-eval` document, by either backend: `python` flies the runtime's expansion
through FMPy with the numpy policies (`flight`, `metrics`), `runtime` hands it whole to `auv-policy-run suite`. Its
statistics always come from `auv-policy-run stats`.
"""

from __future__ import annotations

import json
import os
import tempfile
from collections.abc import Callable
from pathlib import Path
from typing import Any

from auv_fmu_gym import suite as suites
from auv_fmu_gym.basics.files import recorded_path
from auv_fmu_gym.evaluation.controllers import PID, Controller, SpecError, parse_controllers
from auv_fmu_gym.evaluation.flight import fly_each
from auv_fmu_gym.evaluation.metrics import row
from auv_fmu_gym.fmu import find_fmu, load_model

BACKENDS = ("python", "runtime")


def _fly_python(
    chosen: list[Controller],
    scenarios: list[dict[str, Any]],
    fmu: str,
    progress: Callable[[int, int], None] | None,
) -> list[dict[str, Any]]:
    rows, total = [], len(chosen) * len(scenarios)
    for c in chosen:
        for trajectory in fly_each(c, scenarios, fmu):
            rows.append(row(trajectory))
            if progress is not None:
                progress(len(rows), total)
    return rows


def evaluate_suite(
    controllers: list[str | Controller],
    suite: str = "standard",
    split: str = "test",
    conditions: list[str] | None = None,
    limit: int | None = None,
    fmu: str | os.PathLike | None = None,
    backend: str = "runtime",
    threads: int = 1,
    baseline: str | None = None,
    suites_file: str | os.PathLike | None = None,
    progress: Callable[[int, int], None] | None = None,
) -> dict[str, Any]:
    """Every controller on every scenario of `split` (the first `limit` of each condition): the `auv-fmu-eval`
    document `{format, version, suite, split, fmu, controllers, baseline, bootstrap, rows, statistics, backend}`.

    backend "python" flies the runtime's expansion through FMPy with the numpy policies (`threads` is not used);
    "runtime" hands the whole evaluation to `auv-policy-run suite` (on `threads` workers). Either way the
    statistics come from the runtime (per controller and condition, paired against `baseline`, default `pid`).
    """
    if backend not in BACKENDS:
        raise ValueError(f"backend {backend!r}: one of {', '.join(BACKENDS)}")
    fmu = str(find_fmu(fmu))
    chosen = parse_controllers(controllers, fmu)
    labels = [c.label for c in chosen]
    if baseline is not None and baseline not in labels:
        raise SpecError(f"the baseline {baseline!r} is none of the controllers ({', '.join(labels)})")
    if backend == "runtime":
        document = _runtime_suite(chosen, suite, split, conditions, limit, fmu, threads, baseline, suites_file)
    else:
        expansion = suites.expansion(suite, split, conditions, limit, fmu, suites_file)
        model = load_model(fmu)
        for c in chosen:
            c.check_fmu(model.description.guid)
        head = {k: expansion[k] for k in ("suite", "split", "fmu")}
        rows = _fly_python(chosen, expansion["scenarios"], fmu, progress)
        document = {
            "format": suites.EVAL_FORMAT,
            "version": suites.DOCUMENT_VERSION,
            **head,
            "controllers": [c.info() for c in chosen],
            "rows": rows,
        }
        document = suites.statistics(document, baseline)
    document["backend"] = backend
    return document


def _runtime_suite(chosen, suite_name, split, conditions, limit, fmu, threads, baseline, suites_file):
    """`auv-policy-run suite`; agents given as training folders go to it as temporary exported files."""
    with tempfile.TemporaryDirectory(prefix="auv-fmu-policies-") as tmp:
        specs = []
        for i, c in enumerate(chosen):
            if not (c.policies or c.gains or c.avoidance or c.potential or c.detour):
                specs.append(PID)
                continue
            parameter_files = [f for f in (c.gains_file, c.avoidance_file, c.potential_file, c.detour_file) if f]
            files = list(parameter_files)
            policy_files = [f for f in c.files if f not in parameter_files]
            for j, p in enumerate(c.policies):
                f = policy_files[j] if j < len(policy_files) else None
                if f is None or not Path(f).is_file():  # a training folder, or a policy held in memory only
                    f = str(Path(tmp) / f"{i}-{j}.json")
                    Path(f).write_text(json.dumps(p.document))
                files.append(f)
            specs.append(f"{c.label}={'+'.join(files)}")
        document = suites.fly_suite(specs, suite_name, split, conditions, limit, fmu, suites_file, threads, baseline)
    for info, c in zip(document.get("controllers", []), chosen, strict=False):
        info["files"] = [recorded_path(f) for f in c.files]
    return document

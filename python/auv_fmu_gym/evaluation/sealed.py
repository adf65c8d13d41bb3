"""The sealed test split: every choice (preset, variant, seed, checkpoint, when to stop trying) is made on the
validation split, and a method meets the test split once, after its choice is fixed. An experiment's analysis
makes its choice with `choose` (the validation split only: chosen.json and validation.md in its folder), reads it
back with `chosen`, and records each method's meeting with the test split in its folder's `test-flights.json`
(`meet`): the method, the commit, the date, and a fingerprint of every policy file it flew (`digest`). Flying the
same files again (a reproduction, which chooses nothing) is recorded as a repeat; flying a method again with other
files is refused, since that is a second look at the test split after a choice was changed.

Regression checks that choose nothing fly the test split without this record, by name: `make demo`, the restamp
comparisons of identical rows, and the recomputations of published figures (experiments/seed-intervals,
experiments/delay-cost).
"""

from __future__ import annotations

import datetime
import gzip
import hashlib
import json
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from .. import suite
from ..basics.files import recorded_path, save_text
from ..training import provenance
from .pid_search import score

LEDGER = "test-flights.json"
CHOICE = "chosen.json"
# How a method of several seeds is chosen when nothing is chosen among its seeds.
CHECKPOINTS = "each training run's best checkpoint by its own validation score; every seed reported, none chosen"
VERSION = 1


class SealError(RuntimeError):
    """A method would meet the test split a second time with other controllers."""


def files_of(specs: list[str]) -> list[Path]:
    """The policy and gains files named by controller SPECs (`LABEL=A.json+B.json`, a part may carry a `KIND:`
    prefix); the built-in `pid` names none."""
    files = []
    for spec in specs:
        body = spec.split("=", 1)[1] if "=" in spec else spec
        for part in body.split("+"):
            if ":" in part and not Path(part).exists():
                part = part.split(":", 1)[1]
            if part.endswith(".json"):
                files.append(Path(part))
    return files


def digest(path: str | Path) -> str:
    """sha256 of what a policy, control-law or parameter file (gains, the avoidance rule) makes the vehicle do: the
    file without its FMU stamp (the GUID and the restamp history), so that a restamp, which moves a controller to a
    new GUID with the evidence that its rows are unchanged, is not a new controller; any other change is. Other
    files: their bytes."""
    raw = Path(path).read_bytes()
    try:
        document = json.loads(raw)
    except ValueError:
        return hashlib.sha256(raw).hexdigest()
    if (
        isinstance(document, dict)
        and isinstance(document.get("fmu"), dict)
        and ("layers" in document or "laws" in document)
    ):
        document = {k: v for k, v in document.items() if k != "fmu"}
        if isinstance(document.get("metadata"), dict):
            document["metadata"] = {k: v for k, v in document["metadata"].items() if k != "restamped"}
    elif (
        isinstance(document, dict)
        and isinstance(document.get("description"), dict)
        and ("gains" in document or "parameters" in document)  # a gains file, an avoidance-rule file
    ):
        stamp = ("fmu_guid", "restamped")
        document = dict(document, description={k: v for k, v in document["description"].items() if k not in stamp})
    canonical = json.dumps(document, sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(canonical.encode()).hexdigest()


def fingerprint(specs: list[str]) -> dict[str, str]:
    """`digest` of each file the specs fly, by its recorded path (`recorded_path`: from the checkout inside it)."""
    return {recorded_path(path): digest(path) for path in files_of(specs)}


def _commit() -> str:
    return provenance.source()["commit"] or "unknown"


def read(folder: str | Path) -> dict[str, Any]:
    path = Path(folder) / LEDGER
    if not path.is_file():
        return {"version": VERSION, "flights": []}
    document = json.loads(path.read_text())
    if document.get("version") != VERSION:
        raise SealError(f"{path}: version {document.get('version')!r}, expected {VERSION}")
    return document


def meet(folder: str | Path, method: str, specs: list[str], chosen_on: str, now: str | None = None) -> dict[str, Any]:
    """Records that `method` (flying `specs`) meets the test split now, chosen as `chosen_on` says (for example
    "validation split, chosen.json"), and returns the record; raises SealError if the method met it before with
    other files. Call it before flying the test split."""
    if not chosen_on.strip():
        raise SealError(
            f"{method}: say how its choice was made (on the validation split) before it meets the test split"
        )
    ledger = read(folder)
    files = fingerprint(specs)
    record = {
        "method": method,
        "commit": _commit(),
        "date": now or datetime.datetime.now(datetime.UTC).isoformat(timespec="seconds"),
        "chosen_on": chosen_on,
        "files": files,
    }
    earlier = [f for f in ledger["flights"] if f["method"] == method]
    if earlier:
        first = earlier[0]
        if first["files"] != files:
            changed = sorted(set(first["files"].items()) ^ set(files.items()))
            raise SealError(
                f"{method} met the test split at commit {first['commit'][:12]} ({first['date']}) with other files "
                f"({', '.join(sorted({name for name, _ in changed}))}): a method meets the test split once; "
                "make the choice on the validation split and name the new choice as a new method"
            )
        record["repeat_of"] = first["commit"]
    ledger["flights"].append(record)
    save_text(Path(folder) / LEDGER, json.dumps(ledger, indent=1) + "\n")
    return record


def choose(
    out: str | Path,
    candidates: list[tuple[str, str]],
    conditions: list[str],
    roles: tuple[str, ...] = (),
    threads: int = 2,
    suite_name: str = "standard",
) -> dict[str, Any]:
    """Stage one of an experiment: flies the PID and every candidate (label, controller spec) on the validation
    split's `conditions` of `suite_name` only, and chooses the candidate with the lowest mean RMS e + RMS h over
    them with every scenario completed (`pid_search.score`, the rule of every selection here). Writes
    validation.json (the rows), validation.md (the table) and chosen.json (the label, the spec's files, under
    `roles` if given, the score, the commit and the date) to `out`, and returns the choice."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    document = suite.fly_suite(
        ["pid"] + [s for _, s in candidates],
        suite=suite_name,
        split="validation",
        conditions=conditions,
        threads=threads,
    )
    rows = document["rows"]
    save_text(out / "validation.json", suite.strict_json({k: v for k, v in document.items() if k != "statistics"}))

    def mean(label: str, condition: str, metric: str) -> float:
        return float(np.mean([r[metric] for r in rows if r["controller"] == label and r["condition"] == condition]))

    head = " | ".join(f"RMS e {c} | RMS h {c}" for c in conditions)
    lines = [f"| controller | mean RMS e + h (m) | all completed | {head} |", "|---" * (3 + 2 * len(conditions)) + "|"]
    best = None
    for label, spec in [("pid", "pid"), *candidates]:
        value, ok = score([r for r in rows if r["controller"] == label])
        cells = " | ".join(f"{mean(label, c, 'rms_e'):.3f} | {mean(label, c, 'rms_h'):.3f}" for c in conditions)
        lines.append(f"| {label} | {value:.3f} | {'yes' if ok else 'no'} | {cells} |")
        if label != "pid" and ok and (best is None or value < best[1]):
            best = (label, value, spec)
    if best is None:
        raise SealError("no candidate completed every validation scenario: nothing to choose")
    label, value, spec = best
    files = [recorded_path(f) for f in files_of([spec])]
    choice: dict[str, Any] = {"pair": label, "files": files}
    if roles:
        if len(roles) != len(files):
            raise SealError(f"{label}: {len(files)} files for the roles {', '.join(roles)}")
        choice |= dict(zip(roles, files, strict=True))
    choice |= {
        "validation_score": round(value, 6),
        "chosen_on": f"validation split ({', '.join(conditions)}): the lowest mean RMS e + RMS h, all completed",
        "commit": _commit(),
        "date": datetime.datetime.now(datetime.UTC).isoformat(timespec="seconds"),
    }
    save_text(out / CHOICE, json.dumps(choice, indent=1) + "\n")
    save_text(
        out / "validation.md",
        "\n".join([*lines, "", f"Chosen: {label} (validation mean RMS e + h {value:.3f} m)."]) + "\n",
    )
    return choice


def choose_methods(
    out: str | Path, methods: dict[str, list[tuple[str, str]]], conditions: list[str], suite_name: str = "standard"
) -> dict[str, Any]:
    """Stage one of an experiment with several methods: per method its best seed (`choose`, in
    out/choice/METHOD), then the method whose choice scores lowest; writes choice/methods.md and methods.json, and
    at the top of `out` the choice and its table that stage two reads (`chosen`). Returns {best, chosen}."""
    out = Path(out)
    lines = ["| method | seeds | chosen | validation mean RMS e + h (m) |", "|---|---|---|---|"]
    picks = {}
    for method, candidates in methods.items():
        choice = choose(out / "choice" / method, candidates, conditions, suite_name=suite_name)
        picks[method] = choice
        lines.append(f"| {method} | {len(candidates)} | {choice['pair']} | {choice['validation_score']:.4f} |")
    best = min(picks, key=lambda m: picks[m]["validation_score"])
    lines += ["", f"Best method on validation: {best} ({picks[best]['pair']})."]
    record = json.dumps({"best": best, "chosen": picks}, indent=1) + "\n"
    save_text(out / "choice" / "methods.md", "\n".join(lines) + "\n")
    save_text(out / "choice" / "methods.json", record)
    save_text(out / CHOICE, record)
    save_text(out / "validation.md", "\n".join(lines) + "\n")
    return {"best": best, "chosen": picks}


def chosen(out: str | Path) -> tuple[dict[str, Any], str]:
    """The choice stage one wrote to `out` and its validation table; stage two refuses to start without them."""
    out = Path(out)
    if not (out / CHOICE).is_file() or not (out / "validation.md").is_file():
        raise SealError(f"{out / CHOICE}: no choice yet; make it on the validation split first (--stage validation)")
    return json.loads((out / CHOICE).read_text()), (out / "validation.md").read_text().strip()


def fly_methods(
    out: str | Path,
    methods: dict[str, list[tuple[str, str]]],
    baselines: list[str],
    suite_name: str,
    conditions: list[str],
    baseline: str,
    threads: int = 2,
) -> tuple[dict[str, Any], float]:
    """Stage two of an experiment with several methods: each method's meeting with the test split recorded
    (`meet`, its choice read from `out`'s chosen.json: `choose_methods`), then the baselines' and every candidate's
    flights of the test split's `conditions`, their rows kept in out/rows.json.gz (without the parameters, which
    the expansion gives again). Returns the suite document and the seconds the flights took."""
    choice, _ = chosen(out)
    for method, candidates in methods.items():
        pick = choice["chosen"][method]["pair"]
        meet(out, method, [s for _, s in candidates], f"validation split, choice/{method}: {pick}")
    specs = list(baselines) + [s for c in methods.values() for _, s in c]
    started = time.time()
    document = suite.fly_suite(
        specs, suite=suite_name, split="test", conditions=conditions, threads=threads, baseline=baseline
    )
    seconds = time.time() - started
    kept = {k: document[k] for k in ("suite", "split", "fmu", "controllers")}
    kept["rows"] = [{k: v for k, v in r.items() if k != "parameters"} for r in document["rows"]]
    with gzip.open(Path(out) / "rows.json.gz", "wt") as f:
        f.write(suite.strict_json(kept))
    return document, seconds


def stages(
    description: str,
    default_out: Path,
    select: Callable[[Path], None],
    test: Callable[[Path], None],
    argv: list[str] | None = None,
) -> None:
    """An analysis script's command line: `--stage validation` runs `select(out)`, which makes the choice on the
    validation split (`choose`, or several) and writes chosen.json and validation.md, and prints the table;
    `--stage test` runs `test(out)`, which reads the choice (`chosen`) and records each method's meeting (`meet`)
    before it flies the test split. A refusal is one line."""
    import argparse

    parser = argparse.ArgumentParser(description=description)
    parser.add_argument("--stage", choices=["validation", "test"], required=True)
    parser.add_argument("--out", type=Path, default=default_out)
    args = parser.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    try:
        if args.stage == "validation":
            select(args.out)
            print((args.out / "validation.md").read_text())
        else:
            test(args.out)
    except SealError as err:
        raise SystemExit(f"{parser.prog}: {err}") from None

"""The README's cold block from a log of `.ci/cold`: each command's wall time and where it went, read from the
stamped lines (seconds since the command started, then make's echo of each recipe line or a tool's own output).

    python3 .ci/cold_block.py LOG [--write README.md]

Prints the block; with --write, replaces what stands between `<!-- cold:begin -->` and `<!-- cold:end -->`."""

from __future__ import annotations

import argparse
import re
import sys
from datetime import UTC, datetime
from pathlib import Path

BEGIN, END = "<!-- cold:begin -->", "<!-- cold:end -->"
STAMPED = re.compile(r"^\s*(\d+\.\d)  (.*)$")
TOOK = re.compile(r"^cold: (make \w+) took (\d+) s \(exit (\d+)\)$")
CLONE = re.compile(r"^cold: clone of (\w+)")

# make demo's phases, one after the other: (what, the first line of the next phase; None: to the end). A phase
# whose line is missing (the Makefile changed) is left out rather than guessed.
DEMO_PHASES = [
    ("set-up: cargo's compiles, zig's link, pip's installs", "examples/simulate_pid.py"),
    ("the test path through FMPy", "auv-fmu-gym report"),
    ("the report (its flights, figures and page)", None),
]
# make test: the set-up, then pytest and beside it the other suites (make -O prints each suite's output when it
# ends: pytest's summary says how long it ran, the last line before its output when the others had ended).
TEST_SETUP_END = "py-test-run other-suites"
PYTEST_STARTS = "-m pytest"
# pytest's summary ("383 passed, 4 skipped in 349.73s"), not cargo's ("2 passed; 0 failed; ...")
PYTEST_TOOK = re.compile(r"^=*\s*\d+ passed[^;]* in ([\d.]+)s")


def parse(log: str) -> tuple[str | None, dict[str, dict]]:
    commit, runs, lines = None, {}, []
    for raw in log.splitlines():
        if m := CLONE.match(raw):
            commit = m.group(1)
        elif m := TOOK.match(raw):
            runs[m.group(1)] = {"seconds": int(m.group(2)), "status": int(m.group(3)), "lines": lines}
            lines = []
        elif m := STAMPED.match(raw):
            lines.append((float(m.group(1)), m.group(2)))
    return commit, runs


def _seconds(took: float) -> str:
    return f"{took:.0f} s" if took >= 10 else f"{took:.1f} s"


def _first(lines: list[tuple[float, str]], pattern: str) -> int | None:
    return next((k for k, (_, text) in enumerate(lines) if pattern in text), None)


def breakdown(name: str, run: dict) -> list[str]:
    lines, total = run["lines"], float(run["seconds"])
    if name == "make test":
        return _test_breakdown(lines, total)
    parts, start = [], 0.0
    for what, pattern in DEMO_PHASES:
        k = None if pattern is None else _first(lines, pattern)
        if pattern is not None and k is None:
            continue
        end = total if k is None else lines[k][0]
        parts.append(f"{what} {_seconds(end - start)}")
        start = end
    return parts


def _test_breakdown(lines: list[tuple[float, str]], total: float) -> list[str]:
    setup, pytest = _first(lines, TEST_SETUP_END), _first(lines, PYTEST_STARTS)
    took = next((float(m.group(1)) for _, t in lines if (m := PYTEST_TOOK.search(t))), None)
    summary = next((t.strip().strip("=").strip() for _, t in lines if PYTEST_TOOK.search(t)), None)
    if setup is None or pytest is None or took is None:
        return []
    begun = lines[setup][0]
    others = lines[pytest - 1][0] if pytest > setup else begun
    return [
        f"set-up (the dev extra, the release, test and bench builds, the agent FMUs, the wheel, Chromium) "
        f"{_seconds(begun)}",
        f"then pytest on two workers {_seconds(took)} (`{summary}`), and beside it the Rust tests, valgrind's "
        f"memcheck and every bench once, done {_seconds(others - begun)} after the set-up",
        f"the rest (pytest's start-up and collection, the suites' summaries) {_seconds(total - begun - took)}",
    ]


def block(log: str) -> str:
    commit, runs = parse(log)
    if not runs:
        raise SystemExit("cold_block: no `cold: make ... took` line in the log")
    day = datetime.now(UTC).strftime("%Y-%m-%d")
    lines = [
        f"Measured by `.ci/cold --write` on {day}, commit {commit or 'unknown'}: a fresh clone, an empty `HOME`, empty "
        "cargo, pip and zig caches, one command after the other on a 2-core machine of this project's kind.",
        "",
    ]
    for name, run in runs.items():
        state = "green" if run["status"] == 0 else f"FAILED (exit {run['status']})"
        lines.append(f"- **`{name}` {run['seconds']} s**, {state}: " + "; ".join(breakdown(name, run)) + ".")
    return "\n".join(lines)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("log")
    parser.add_argument("--write", metavar="README")
    args = parser.parse_args()
    text = block(Path(args.log).read_text())
    print(text)
    if args.write:
        path = Path(args.write)
        readme = path.read_text()
        if readme.count(BEGIN) != 1 or readme.count(END) != 1:
            sys.exit(f"cold_block: {path} needs exactly one {BEGIN} ... {END}")
        head, rest = readme.split(BEGIN)
        _, tail = rest.split(END)
        path.write_text(f"{head}{BEGIN}\n{text}\n{END}{tail}")


if __name__ == "__main__":
    main()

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

# The phases of each command: (what, the first line that starts the next phase); a phase whose line is missing (the
# Makefile changed) is left out rather than guessed.
PHASES = {
    "make demo": [
        ("set-up: cargo's compiles, zig's link, pip's installs", "examples/simulate_pid.py"),
        ("the test path through FMPy", "auv-fmu-gym report"),
        ("the report (its flights, figures and page)", None),
    ],
    "make test": [
        (
            "set-up: the dev extra, the release, test and bench builds, the agent FMUs, the wheel, Chromium",
            "cargo test --locked",
        ),
        ("the Rust tests", "-m pytest"),
        ("pytest", "valgrind --error-exitcode"),
        ("valgrind's memcheck", "AUV_BENCH_SMOKE=1"),
        ("every bench once", None),
    ],
}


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


def breakdown(name: str, run: dict) -> list[str]:
    marks = []
    for what, pattern in PHASES.get(name, []):
        if pattern is None:
            marks.append((what, float(run["seconds"])))
            continue
        at = next((t for t, text in run["lines"] if pattern in text), None)
        if at is not None:
            marks.append((what, at))
    parts, start = [], 0.0
    for what, end in marks:
        took = end - start
        parts.append(f"{what} {took:.0f} s" if took >= 10 else f"{what} {took:.1f} s")
        start = end
    tests = [text for _, text in run["lines"] if re.search(r"\d+ passed", text) and " in " in text]
    if tests:
        parts.append(f"pytest's summary: `{tests[-1].strip().strip('=').strip()}`")
    return parts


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

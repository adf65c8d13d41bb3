"""Where a run or a policy came from: the source commit, the FMU (hash and GUID), the command line and the versions
of the libraries that shaped it. `train` writes it to run.json; `export` copies it into the policy file."""

from __future__ import annotations

import hashlib
import importlib.metadata
import platform
import subprocess
import sys
from pathlib import Path
from typing import Any

from auv_fmu_gym.basics.files import recorded_path, repository_root

PACKAGES = ("gymnasium", "stable-baselines3", "torch", "numpy", "fmpy", "auv-fmu-gym")


def _git(root: Path, *args: str) -> str | None:
    try:
        done = subprocess.run(["git", "-C", str(root), *args], capture_output=True, text=True, timeout=10)
    except (OSError, subprocess.TimeoutExpired):
        return None
    return done.stdout.strip() if done.returncode == 0 else None


def source(root: Path | None = None) -> dict[str, Any]:
    """The git commit of the source tree and whether it had uncommitted changes (None outside a checkout)."""
    root = root or repository_root()
    commit = _git(root, "rev-parse", "HEAD")
    status = _git(root, "status", "--porcelain", "--untracked-files=no")
    return {"commit": commit, "dirty": bool(status) if status is not None else None}


def fmu(path: str | Path) -> dict[str, Any]:
    from auv_fmu_gym.fmu import load_model

    digest = hashlib.sha256(Path(path).read_bytes()).hexdigest()
    description = load_model(path).description
    return {"file": recorded_path(path), "sha256": digest, "guid": description.guid}


def versions() -> dict[str, str | None]:
    found: dict[str, str | None] = {"python": platform.python_version()}
    for name in PACKAGES:
        try:
            found[name] = importlib.metadata.version(name)
        except importlib.metadata.PackageNotFoundError:
            found[name] = None
    return found


def command(argv: list[str]) -> list[str]:
    """The command line as recorded: each absolute path in it (an argument, or an option's value after `=`) by
    `recorded_path`; relative arguments stay as typed, since nothing tells a relative path from a word."""
    recorded = []
    for arg in argv:
        option, eq, value = arg.partition("=") if arg.startswith("-") else ("", "", arg)
        recorded.append(option + eq + recorded_path(value) if Path(value).is_absolute() else arg)
    return recorded


def collect(fmu_path: str | Path, argv: list[str] | None = None) -> dict[str, Any]:
    return {
        "source": source(),
        "fmu": fmu(fmu_path),
        "command": command(sys.argv if argv is None else argv),
        "versions": versions(),
        "machine": {"platform": platform.platform(), "processor": platform.machine()},
    }

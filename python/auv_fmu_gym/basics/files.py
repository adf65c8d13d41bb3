"""The basics every layer may use and that use nothing of the package: where the source tree is, writing a file
complete or not at all, and reading a versioned TOML file (presets, suites, sweeps)."""

from __future__ import annotations

import tomllib
from pathlib import Path
from typing import Any

# What marks the top of the source tree: the Cargo workspace beside the Python package.
_ROOT_MARKERS = ("Cargo.toml", "python/pyproject.toml")


def repository_root() -> Path:
    """The source tree this package is installed from (an editable install): configs/, policies/, tests/. The first
    folder above this file that holds the Cargo workspace and the Python project, so that no module depends on how
    deep it sits; outside a checkout, the folder above the package's own (where a checkout would have it)."""
    here = Path(__file__).resolve()
    for folder in here.parents:
        if all((folder / marker).is_file() for marker in _ROOT_MARKERS):
            return folder
    return here.parents[3]


def in_tree(path: str | Path) -> Path:
    """A file that a preset names relative to the source tree (`gains = "policies/pid_robust.json"`), when it is
    not found from the current folder."""
    found = Path(path)
    return found if found.is_absolute() or found.exists() else repository_root() / found


def save_text(path: str | Path, text: str) -> None:
    """Write `text` to `path`, complete or not at all (a temporary file beside it, then renamed)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.partial")
    try:
        tmp.write_text(text)
        tmp.replace(path)
    finally:
        tmp.unlink(missing_ok=True)


def read_versioned(path: Path, version: int | tuple[int, ...], error=ValueError) -> dict[str, Any]:
    """A TOML file whose top-level `version` must be `version` (or one of them)."""
    try:
        document = tomllib.loads(path.read_text())
    except tomllib.TOMLDecodeError as err:
        raise error(f"{path}: {err}") from None
    versions = version if isinstance(version, tuple) else (version,)
    if document.get("version") not in versions:
        readable = " or ".join(str(v) for v in versions)
        raise error(f"{path}: version {document.get('version')!r}, this tool reads version {readable}")
    return document


def read_section(path: Path, version: int | tuple[int, ...], name: str, kind: str, error=ValueError) -> dict[str, Any]:
    """Table `name` of a versioned TOML file (`read_versioned`); `kind` names the tables in messages ("preset",
    "suite")."""
    document = read_versioned(path, version, error)
    names = [k for k, v in document.items() if isinstance(v, dict)]
    if name not in names:
        raise error(f"{path}: no {kind} {name!r}; {kind}s: {', '.join(names)}")
    return document[name]

"""The basics every layer may use and that use nothing of the package: where the source tree is, and writing a file
complete or not at all."""

from __future__ import annotations

from pathlib import Path


def repository_root() -> Path:
    """The source tree this package is installed from (an editable install): configs/, policies/, tests/."""
    return Path(__file__).resolve().parents[2]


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

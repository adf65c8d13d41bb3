"""Training presets from the versioned config file (configs/ppo.toml)."""

from __future__ import annotations

import tomllib
from pathlib import Path
from typing import Any

CONFIG_VERSION = 1
SECTIONS = ("timesteps", "ppo", "policy", "normalize", "env", "validation")


def default_config() -> Path:
    """configs/ppo.toml of the source tree this package is installed from (editable install)."""
    return Path(__file__).resolve().parents[2] / "configs" / "ppo.toml"


def read_section(path: Path, version: int, name: str, kind: str, error=ValueError) -> dict[str, Any]:
    """Table `name` of a versioned TOML file (its top-level `version` must be `version`); `kind` names the tables
    in messages ("preset", "suite")."""
    try:
        document = tomllib.loads(path.read_text())
    except tomllib.TOMLDecodeError as err:
        raise error(f"{path}: {err}") from None
    if document.get("version") != version:
        raise error(f"{path}: version {document.get('version')!r}, this tool reads version {version}")
    names = [k for k, v in document.items() if isinstance(v, dict)]
    if name not in names:
        raise error(f"{path}: no {kind} {name!r}; {kind}s: {', '.join(names)}")
    return document[name]


def load_preset(name: str, path: str | Path | None = None) -> dict[str, Any]:
    """Preset `name` of the config file, checked for its version and sections."""
    path = Path(path) if path is not None else default_config()
    if not path.is_file():
        raise FileNotFoundError(f"config file not found: {path} (pass --config)")
    preset = read_section(path, CONFIG_VERSION, name, "preset")
    missing = [s for s in SECTIONS if s not in preset]
    if missing:
        raise ValueError(f"{path}: preset {name!r} lacks [{name}.{missing[0]}]")
    preset = dict(preset, name=name, config=str(path), config_version=CONFIG_VERSION)
    return preset

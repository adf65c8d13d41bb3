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


def load_preset(name: str, path: str | Path | None = None) -> dict[str, Any]:
    """Preset `name` of the config file, checked for its version and sections."""
    path = Path(path) if path is not None else default_config()
    if not path.is_file():
        raise FileNotFoundError(f"config file not found: {path} (pass --config)")
    try:
        document = tomllib.loads(path.read_text())
    except tomllib.TOMLDecodeError as err:
        raise ValueError(f"{path}: {err}") from None
    if document.get("version") != CONFIG_VERSION:
        raise ValueError(f"{path}: version {document.get('version')!r}, this tool reads version {CONFIG_VERSION}")
    presets = [k for k, v in document.items() if isinstance(v, dict)]
    if name not in presets:
        raise ValueError(f"{path}: no preset {name!r}; presets: {', '.join(presets)}")
    preset = document[name]
    missing = [s for s in SECTIONS if s not in preset]
    if missing:
        raise ValueError(f"{path}: preset {name!r} lacks [{name}.{missing[0]}]")
    preset = dict(preset, name=name, config=str(path), config_version=CONFIG_VERSION)
    return preset

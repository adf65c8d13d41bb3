"""Which optional parts are installed: an extra's packages, the native extension."""

from __future__ import annotations

import importlib.util


def installed(*modules: str) -> bool:
    """Whether every one of `modules` can be imported here (found, not imported)."""
    return all(importlib.util.find_spec(m) is not None for m in modules)

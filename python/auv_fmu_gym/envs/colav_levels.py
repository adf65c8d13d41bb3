"""The collision-avoidance levels an episode draws from: the conditions of a colav suite (configs/scenarios.toml)
whose path and start are drawn (`start = "colav"`), as the runtime's expansion resolves them, each as the FMU's
`obstacle.level` item (None: no obstacles) and the environments' `current`."""

from __future__ import annotations

import os
from functools import cache
from pathlib import Path

from auv_fmu_gym.suite import expansion

DRAWN_START = "colav"
# The suite's current kinds that an episode can draw, as the environments' `current` (its current.model).
CURRENTS = {"calm": "none", "gauss-markov": "training"}


@cache
def _table(suite: str, suites_file: str | None, fmu: str | None) -> dict[str, tuple[str | None, str]]:
    # The expansion of one scenario per condition: the conditions it resolves are the whole suite's.
    conditions = expansion(suite, "validation", None, 1, fmu, suites_file)["suite"]["conditions"]
    table = {}
    for c in conditions:
        if c.get("start") != DRAWN_START:
            continue
        if c["current"] not in CURRENTS:
            raise ValueError(
                f"suite {suite!r}, level {c['name']!r}: current {c['current']!r}, not one an episode draws "
                f"({', '.join(CURRENTS)})"
            )
        table[c["name"]] = (c.get("obstacle_level"), CURRENTS[c["current"]])
    return table


def level_table(
    suite: str = "colav", suites_file: str | os.PathLike | None = None, fmu: str | os.PathLike | None = None
) -> dict[str, tuple[str | None, str]]:
    """{level: (obstacle level or None, current)}, in the suite's order."""
    return _table(
        suite,
        None if suites_file is None else str(Path(suites_file).resolve()),
        None if fmu is None else str(fmu),
    )


def colav_levels(level, suite: str = "colav", suites_file=None, fmu=None) -> tuple[str, ...]:
    """A level name, "a,b" or a sequence of names, as a tuple of known levels (an episode draws one uniformly)."""
    table = level_table(suite, suites_file, fmu)
    names = [x.strip() for x in level.split(",")] if isinstance(level, str) else [str(x) for x in level]
    if not names or any(x not in table for x in names):
        raise ValueError(f"level {level!r}: one or more of {', '.join(table)}")
    return tuple(names)

"""What fails, in one line: Ray missing (which extra to install), and what failed in an env runner (the reason
taken from RLlib's logged tracebacks, kept in the run folder's log)."""

from __future__ import annotations

import logging
import re
import time
from pathlib import Path


def require_ray() -> None:
    """Ray RLlib and Tune importable, or a one-line reason naming the extra to install."""
    try:
        import ray  # noqa: F401
        from ray.rllib.algorithms.ppo import PPOConfig  # noqa: F401
    except ModuleNotFoundError as err:
        raise RuntimeError(
            f"this needs Ray RLlib and Tune ({err.name} is missing): pip install -e './python[ray]'"
        ) from None


# The last line of a traceback that says what failed in an env runner: our FMU driver's errors (FmuError), a missing
# FMU, a set-up our environments refuse.
_REASON = re.compile(r"^(?:auv_fmu_gym\.[\w.]*Error|FileNotFoundError|ValueError): .+$", re.M)


class EnvRunnerErrors(logging.Handler):
    """Collects the errors RLlib logs about its env runners (an env runner's exception reaches the driver only as
    RLlib's log line, and its build then fails with an IndexError of its own); appends them to `log` and gives the
    FMU's message, the last error line of the last record that has one."""

    def __init__(self, log: Path):
        super().__init__(level=logging.ERROR)
        self.log = log
        self.reason: str | None = None

    def emit(self, record: logging.LogRecord) -> None:
        text = record.getMessage()
        found = _REASON.findall(text)
        if found:
            self.reason = found[-1].strip()
        with open(self.log, "a") as f:
            f.write(f"{time.strftime('%Y-%m-%dT%H:%M:%S')} {text}\n")

    def __enter__(self) -> EnvRunnerErrors:
        self.reason = None  # only what is logged inside this block explains an error raised in it
        logging.getLogger("ray.rllib").addHandler(self)
        return self

    def __exit__(self, kind, err, tb) -> None:
        logging.getLogger("ray.rllib").removeHandler(self)
        if err is not None and self.reason is not None and not isinstance(err, KeyboardInterrupt):
            raise RuntimeError(f"an env runner failed: {self.reason}") from err

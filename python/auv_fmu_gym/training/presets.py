"""Training presets from the versioned config file (configs/ppo.toml)."""

from __future__ import annotations

import itertools
from pathlib import Path
from typing import Any

from auv_fmu_gym.basics.agents import AGENTS
from auv_fmu_gym.basics.files import data_file, read_section

CONFIG_VERSION = 2
SECTIONS = ("timesteps", "ppo", "policy", "normalize", "env", "validation")
# The keys each part of a preset may hold; [ppo] and [env] are checked against the signatures they are passed to.
TOP_KEYS = (
    "description",
    "n_envs",
    "lr_schedule",
    "ppo_impl",
    "vector",
    "vector_threads",
    "checkpoint_freq",
    "curriculum",
    *SECTIONS,
)
SECTION_KEYS = {
    "timesteps": tuple(AGENTS),
    "policy": ("pi", "vf", "activation", "log_std_init", "history"),
    "normalize": ("obs", "reward"),
    "validation": ("conditions", "freq", "limit", "threads", "score"),
}


def default_config() -> Path:
    """configs/ppo.toml of the source tree this package is installed from (editable install), else the wheel's."""
    return data_file("configs/ppo.toml")


def load_preset(name: str, path: str | Path | None = None) -> dict[str, Any]:
    """Preset `name` of the config file, checked for its version and sections."""
    path = Path(path) if path is not None else default_config()
    if not path.is_file():
        raise FileNotFoundError(f"config file not found: {path} (pass --config)")
    preset = read_section(path, CONFIG_VERSION, name, "preset")
    missing = [s for s in SECTIONS if s not in preset]
    if missing:
        raise ValueError(f"{path}: preset {name!r} lacks [{name}.{missing[0]}]")
    check_keys(preset, name, path)
    if "curriculum" in preset:
        stages = Curriculum(preset["curriculum"])
        for agent, budget in preset["timesteps"].items():
            if int(budget) != stages.total:
                raise ValueError(
                    f"{path}: preset {name!r}: [timesteps] {agent} = {budget}, but its curriculum's stages add up "
                    f"to {stages.total}"
                )
    preset = dict(preset, name=name, config=str(path), config_version=CONFIG_VERSION)
    return preset


class Curriculum:
    """Stages of one run (the preset's [curriculum]: `levels` and their `timesteps`): the environments train on
    stage k's level from the step where the stages before it end, each stage continuing from the model the one
    before left (one PPO run, the same optimizer; the episodes in flight at a boundary finish on the old level).
    The stages are the preset's whatever the run's budget: a shorter `--timesteps` stops inside them, and a resumed
    run continues the stage of its checkpoint's step."""

    def __init__(self, spec: dict[str, Any]):
        levels, steps = list(spec.get("levels", ())), [int(x) for x in spec.get("timesteps", ())]
        unknown = set(spec) - {"levels", "timesteps"}
        if unknown or not levels or len(levels) != len(steps) or min(steps) < 1:
            raise ValueError(
                "[curriculum] takes levels and timesteps, two lists of the same length (a positive budget per "
                f"level), not {spec!r}"
            )
        self.levels, self.timesteps = levels, steps
        self.ends = list(itertools.accumulate(steps))

    @property
    def total(self) -> int:
        return self.ends[-1]

    def stage_at(self, timesteps: int) -> tuple[int, str]:
        """(stage index, level) that trains at step `timesteps` (the last stage from its end on)."""
        for k, end in enumerate(self.ends):
            if timesteps < end:
                return k, self.levels[k]
        return len(self.levels) - 1, self.levels[-1]

    def summary(self) -> list[dict[str, Any]]:
        starts = [0, *self.ends[:-1]]
        return [
            {"stage": k, "level": lv, "start": a, "end": b}
            for k, (lv, a, b) in enumerate(zip(self.levels, starts, self.ends, strict=True))
        ]


def _allowed(section: str) -> tuple[str, ...]:
    import inspect

    if section == "ppo":
        from stable_baselines3 import PPO

        taken = ("self", "policy", "env", "seed", "device", "policy_kwargs", "verbose", "_init_setup_model")
        return tuple(p for p in inspect.signature(PPO.__init__).parameters if p not in taken)
    if section == "env":
        from auv_fmu_gym.envs import ENVS

        names = [p for cls in ENVS.values() for c in cls.__mro__ for p in inspect.signature(c.__init__).parameters]
        return tuple(p for p in dict.fromkeys(names) if p not in ("self", "fmu", "args", "kwargs"))
    return SECTION_KEYS[section]


def check_keys(preset: dict[str, Any], name: str, path: Path) -> None:
    """Refuses a key that nothing reads (a typo such as `lr_schedul` would otherwise be ignored silently)."""
    import difflib

    def refuse(key: str, where: str, allowed) -> None:
        close = difflib.get_close_matches(key, allowed, n=1)
        hint = f"; did you mean {close[0]!r}?" if close else f"; known: {', '.join(allowed)}"
        raise ValueError(f"{path}: unknown key {key!r} in [{where}]{hint}")

    for key in preset:
        if key not in TOP_KEYS:
            refuse(key, name, TOP_KEYS)
    for section in SECTIONS:
        if not isinstance(preset[section], dict):
            raise ValueError(f"{path}: [{name}.{section}] must be a table")
        allowed = _allowed(section)
        for key in preset[section]:
            if key not in allowed:
                refuse(key, f"{name}.{section}", allowed)

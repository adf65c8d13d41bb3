"""A training run whichever backend trains it (SB3 in `sb3`, RLlib in `rllib`): the validation passes and their
score, the run folder (new, overwritten or resumed), the checkpoint folder swapped in whole, the learning-rate
schedule, and the budget."""

from __future__ import annotations

import csv
import io
import json
import shutil
import time
from pathlib import Path
from typing import Any

import numpy as np

from auv_fmu_gym.basics.agents import AGENTS, AVOIDANCE_RESIDUAL
from auv_fmu_gym.basics.files import in_tree
from auv_fmu_gym.envs import ENVS
from auv_fmu_gym.training.presets import Curriculum

# The agent's own paper reward, summed over an episode: the validation score is its mean over the scenarios.
# A residual agent's own return is the one-fin agent's of its fin (it is rewarded as that agent is).
OWN_RETURN = {
    "PathFollowing": "e2e_return",
    "CrossTrack": "ct_return",
    "VerticalTrack": "vt_return",
    "ResidualRudder": "ct_return",
    "ResidualElevator": "vt_return",
}
VALIDATION_FIELDS = ("timesteps", "score", "rms_e", "rms_h", "success_rate", "seconds")
# A curriculum's passes also log the stage, its level and the success rate on that level's scenarios.
CURRICULUM_FIELDS = ("stage", "level", "level_success_rate")


# The track errors each agent drives, whose RMS (m) the `tracking` score averages.
DRIVEN_ERRORS = {
    "PathFollowing": ("rms_e", "rms_h"),
    "CrossTrack": ("rms_e",),
    "VerticalTrack": ("rms_h",),
    "ResidualRudder": ("rms_e",),
    "ResidualElevator": ("rms_h",),
    "PathColav": ("rms_e", "rms_h"),
    "ResidualColav": ("rms_e", "rms_h"),
    "PathColavTrack": ("rms_e", "rms_h"),
}
SCORES = ("return", "tracking", "success")
# The `success` score's weight of the mean RMS e + h (m): the classical rule's tuning score (evaluation/tuning.py)
# with the sign turned, so that among policies of equal success rate the better tracker is kept.
SUCCESS_TRACKING_WEIGHT = 0.002


def row_success(row: dict[str, Any]) -> bool:
    """A row's success: among obstacles the colav part's (the path complete within the cap, no collision), else the
    path complete."""
    colav = row.get("colav")
    return bool(colav["success"]) if colav else bool(row.get("completed"))


def default_score(agent: str) -> str:
    """The validation score an agent's presets use unless they say: success for the collision-avoidance agents
    (they have no paper return in the runtime), else its own return."""
    return "success" if AGENTS[agent]["colav"] else "return"


def check_score(score: str) -> None:
    if score not in SCORES:
        raise ValueError(f"validation score must be one of {', '.join(SCORES)}, not {score!r}")


def validation_score(agent: str, rows: list[dict[str, Any]], score: str = "return") -> float:
    """The validation score of `rows` (a refused scenario scores -inf), higher is better:
    `return`: the mean of the agent's own paper return; `tracking`: minus the mean over the scenarios of the RMS
    track error of the axis the agent drives, in metres (the sum of RMS e and RMS h end to end)."""
    check_score(score)
    if score == "success":
        keys = DRIVEN_ERRORS[agent]
        values = [
            float(row_success(r)) - SUCCESS_TRACKING_WEIGHT * sum(r[k] for k in keys)
            if r.get("error") is None and all(r.get(k) is not None for k in keys)
            else -np.inf
            for r in rows
        ]
    elif score == "return":
        key = OWN_RETURN[agent]
        values = [r[key] if r.get("error") is None and r.get(key) is not None else -np.inf for r in rows]
    else:
        keys = DRIVEN_ERRORS[agent]
        values = [
            -sum(r[k] for k in keys) if r.get("error") is None and all(r.get(k) is not None for k in keys) else -np.inf
            for r in rows
        ]
    return float(np.mean(values)) if values else float("nan")


def score_description(agent: str, score: str) -> str:
    if score == "success":
        errors = " + ".join(DRIVEN_ERRORS[agent])
        return f"the success rate minus {SUCCESS_TRACKING_WEIGHT} x the mean {errors} (m) over the scenarios"
    if score == "return":
        return f"mean {OWN_RETURN[agent]} over the scenarios"
    return f"minus the mean {' + '.join(DRIVEN_ERRORS[agent])} (m) over the scenarios"


def default_seed_suite(agent: str) -> str:
    """The suite whose train split an agent's environment draws from unless told (`seed_suite`'s default)."""
    import inspect

    for cls in ENVS[agent].__mro__:  # the first class whose own __init__ names it (most take **kwargs)
        parameter = inspect.signature(cls.__init__).parameters.get("seed_suite")
        if parameter is not None:
            return parameter.default
    raise AssertionError("AuvFmuEnv.__init__ takes seed_suite")


def validation_spec(
    agent: str, policy: Path, partner: str | None = None, gains: str | None = None, avoidance: str | None = None
) -> str:
    """The runtime's controller for a validation pass: the agent alone (the PID on the other fin), or with a
    co-training partner (the preset's `env.partner`) the pair as it trained, cross-track file first; with the
    preset's `env.gains`, the autopilots fly those gains (the PID a residual agent corrects) as in training; with
    its `env.avoidance`, the avoidance rule flies with that file's parameters (the rule a ResidualColav agent
    corrects)."""
    if agent == AVOIDANCE_RESIDUAL and avoidance is None:
        raise ValueError(f"{agent} corrects the avoidance rule: give the preset an env.avoidance file")
    if gains is not None or avoidance is not None:
        if partner is not None:
            raise ValueError("env.gains and env.partner together: a partner flies the other fin, not a PID")
        return "agent=" + "+".join(str(f) for f in (gains, avoidance, policy) if f is not None)
    if partner is None:
        return f"agent={policy}"
    ct, vt = (policy, partner) if agent == "CrossTrack" else (partner, policy)
    return f"pair={ct}+{vt}"


class Validator:
    """The validation passes of a run, whichever library trains it: every `validation_freq` steps (and at the
    end) the policy as it stands, exported, flies the validation scenarios of the conditions the preset trains in
    with the runtime; the score goes to validation.csv and the best one is remembered (the caller keeps the best
    model: SB3 a zip, RLlib a checkpoint). The scenarios are those of the suite whose train split the environments
    draw their seeds from (the preset's `env.seed_suite` in `env.suites_file`), so that another suite validates on
    its own validation split."""

    def __init__(
        self,
        agent: str,
        out: Path,
        fmu: str,
        preset: dict[str, Any],
        resumed_at: int | None = None,
        curriculum: Curriculum | None = None,
    ):
        validation = preset["validation"]
        # With a curriculum, each pass also flies the current stage's level; the score stays on `conditions`.
        self.curriculum = curriculum
        self.agent, self.out, self.fmu = agent, out, fmu
        self.partner = preset["env"].get("partner")
        gains, avoidance = preset["env"].get("gains"), preset["env"].get("avoidance")
        self.gains = None if gains is None else str(in_tree(gains))
        self.avoidance = None if avoidance is None else str(in_tree(avoidance))
        validation_spec(agent, Path("policy.json"), self.partner, self.gains, self.avoidance)  # refused at the start
        self.suite = preset["env"].get("seed_suite", default_seed_suite(agent))
        # a residual agent's action scale, which its exported policy must carry
        self.residual_scale = preset["env"].get("residual_scale")
        self.suites_file = preset["env"].get("suites_file")
        self.conditions = list(validation["conditions"])
        self.freq = int(validation["freq"])
        self.limit = validation.get("limit")
        self.threads = int(validation.get("threads", 2))
        self.score_kind = validation.get("score", default_score(agent))
        check_score(self.score_kind)  # at the start, not at the first validation pass
        self.best_score = -np.inf
        self.best_timesteps = None
        self.seconds = 0.0
        self.passes = 0
        self.last = -1
        self.latest: dict[str, float] = {}  # the figures of the last pass
        self.log = out / "validation.csv"
        kept = []
        if resumed_at is not None and self.log.is_file():
            # A run resumed from the checkpoint at step `resumed_at` validates again what came after it (a pass
            # logged after the last checkpoint, before a crash): those rows go, so that no step is logged twice.
            with open(self.log, newline="") as f:
                kept = list(csv.reader(f))[1:]
            kept = [r for r in kept if r and int(r[0]) <= resumed_at]
        from auv_fmu_gym.basics.files import save_text

        text = io.StringIO()
        self.fields = VALIDATION_FIELDS + (CURRICULUM_FIELDS if curriculum is not None else ())
        csv.writer(text).writerows([self.fields, *kept])
        save_text(self.log, text.getvalue())

    def due(self, timesteps: int) -> bool:
        """A pass each time the step count crosses a multiple of freq (so a resumed run keeps the rhythm)."""
        return timesteps // self.freq > max(self.last, 0) // self.freq

    def validate(self, timesteps: int, document: dict[str, Any]) -> tuple[dict[str, float], bool]:
        """Fly the exported policy `document`; (its figures, whether it is the best so far)."""
        from auv_fmu_gym import suite
        from auv_fmu_gym.export.policy import save

        started = time.perf_counter()
        self.last = timesteps
        policy = self.out / "validation_policy.json"
        save(document, policy)
        conditions = list(self.conditions)
        if self.curriculum is not None:
            stage, level = self.curriculum.stage_at(timesteps)
            conditions = list(dict.fromkeys([level, *conditions]))
        try:
            flown = suite.fly_suite(
                [validation_spec(self.agent, policy, self.partner, self.gains, self.avoidance)],
                suite=self.suite,
                suites_file=self.suites_file,
                split="validation",
                conditions=conditions,
                limit=self.limit,
                fmu=self.fmu,
                threads=self.threads,
            )
        finally:
            policy.unlink(missing_ok=True)
        every = flown["rows"]
        rows = [r for r in every if r["condition"] in self.conditions]
        figures = {
            "score": validation_score(self.agent, rows, self.score_kind),
            "rms_e": float(np.mean([r["rms_e"] for r in rows if r["rms_e"] is not None])),
            "rms_h": float(np.mean([r["rms_h"] for r in rows if r["rms_h"] is not None])),
            "success_rate": float(np.mean([row_success(r) for r in rows])),
        }
        extra = []
        if self.curriculum is not None:
            own = [row_success(r) for r in every if r["condition"] == level]
            figures["level_success_rate"] = float(np.mean(own))
            extra = [stage, level, figures["level_success_rate"]]
        self.latest = figures
        best = figures["score"] > self.best_score
        if best:
            self.best_score, self.best_timesteps = figures["score"], timesteps
        self.passes += 1
        spent = time.perf_counter() - started
        self.seconds += spent
        with open(self.log, "a", newline="") as f:
            csv.writer(f).writerow([timesteps, *(figures[k] for k in VALIDATION_FIELDS[1:-1]), round(spent, 3), *extra])
        return figures, best

    def state(self) -> dict[str, Any]:
        keys = ("best_score", "best_timesteps", "seconds", "passes", "last")
        return {k: (None if k == "best_score" and not np.isfinite(self.best_score) else getattr(self, k)) for k in keys}

    def restore(self, state: dict[str, Any]) -> None:
        for k, v in state.items():
            setattr(self, k, -np.inf if k == "best_score" and v is None else v)

    def summary(self) -> dict[str, Any]:
        return {
            "suite": self.suite,
            **({"suites_file": str(self.suites_file)} if self.suites_file is not None else {}),
            "split": "validation",
            "conditions": self.conditions,
            "limit": self.limit,
            "score": score_description(self.agent, self.score_kind),
            "freq": self.freq,
            "passes": self.passes,
            "best_score": float(self.best_score) if np.isfinite(self.best_score) else None,
            "best_timesteps": self.best_timesteps,
            "seconds": round(self.seconds, 2),
        }


RUN_MARKERS = (
    "run.json",
    "progress.csv",
    "validation.csv",
    "monitor.csv",
    "checkpoint",
    "best_model.zip",
    "best_checkpoint",
)
CHECKPOINT = "checkpoint"


def prepare_folder(out: Path, mode: str) -> None:
    """A new run needs an empty folder (a `train.log` beside it is the launcher's); `overwrite` empties a run folder
    first (never a folder that holds no run), `resume` needs the folder's checkpoint. So no stale weights survive."""
    if mode not in ("new", "overwrite", "resume"):
        raise ValueError(f"folder mode {mode!r}")
    present = [p for p in out.iterdir() if p.name != "train.log"] if out.is_dir() else []
    if mode == "resume":
        if not (out / CHECKPOINT / "state.json").is_file():
            raise ValueError(f"{out} has no checkpoint to resume (a run writes one every checkpoint_freq steps)")
        return
    if present and mode == "new":
        raise ValueError(
            f"{out} is not empty: pass --overwrite to replace the run in it, or --resume to continue its checkpoint"
        )
    if present:
        if not any((out / m).exists() for m in RUN_MARKERS):
            raise ValueError(f"{out} holds no training run (no run.json, progress.csv, ...): refusing to empty it")
        for p in present:
            shutil.rmtree(p) if p.is_dir() and not p.is_symlink() else p.unlink()
    out.mkdir(parents=True, exist_ok=True)


def swap_in(new: Path, final: Path) -> None:
    """Replace folder `final` by `new` whole: a crash leaves the old one or the new one, never a mix."""
    old = final.with_name(final.name + ".old")
    shutil.rmtree(old, ignore_errors=True)
    if final.exists():
        final.rename(old)
    new.rename(final)
    shutil.rmtree(old, ignore_errors=True)


def linear_lr(preset: dict[str, Any]) -> bool:
    """Whether the preset's learning rate falls linearly to 0 over the budget (`lr_schedule`, default constant)."""
    schedule = preset.get("lr_schedule", "constant")
    if schedule not in ("constant", "linear"):
        raise ValueError(f"lr_schedule must be constant or linear, not {schedule!r}")
    return schedule == "linear"


def start_run(agent: str, preset: dict[str, Any], out: Path, folder: str, timesteps: int | None):
    """The folder prepared for a run of either backend (`prepare_folder`), and (the checkpoint's state or None,
    the step the run starts from, the budget), with the budget checked."""
    if agent not in ENVS:
        raise ValueError(f"unknown agent {agent!r}; one of {', '.join(ENVS)}")
    prepare_folder(out, folder)
    state = json.loads((out / CHECKPOINT / "state.json").read_text()) if folder == "resume" else None
    done = int(state["num_timesteps"]) if state is not None else 0
    total = int(timesteps if timesteps is not None else preset["timesteps"][agent])
    if total < 1:
        raise ValueError(f"--timesteps {total}: give at least 1")
    if state is not None and (done > total or (done == total and finished_at(out) == done)):
        raise ValueError(f"{out}: its checkpoint is at {done} steps, the budget {total}: nothing to resume")
    # A checkpoint at the budget whose run never wrote run.json was stopped between its last checkpoint and its
    # end (a sweep trial killed there is restarted from it): the resume trains nothing and finishes the run.
    return state, done, total


def finished_at(out: Path) -> int | None:
    """The step count run.json records for the run in `out`, or None where the run has not finished."""
    path = out / "run.json"
    return int(json.loads(path.read_text())["timesteps"]) if path.is_file() else None

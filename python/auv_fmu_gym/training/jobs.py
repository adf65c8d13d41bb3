"""Several trainings at once on this machine: each (agent, seed) is its own process with one torch thread, at
most `jobs` at a time, with one progress display for all; each writes the same run folder a single run writes.

This is the one local way to run several agents or seeds. Beyond one machine, use Ray Tune (`auv-fmu-gym sweep`).
"""

from __future__ import annotations

import csv
import os
import subprocess
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path


def parse_seeds(text: str) -> list[int]:
    """`3`, `0-4` or `0,2,7-9` as a sorted list of distinct non-negative seeds."""
    seeds: set[int] = set()
    for part in text.split(","):
        part = part.strip()
        try:
            if "-" in part:
                lo, hi = (int(x) for x in part.split("-", 1))
                if lo > hi:
                    raise ValueError
                seeds.update(range(lo, hi + 1))
            else:
                seeds.add(int(part))
        except ValueError:
            raise ValueError(f"--seeds {text!r}: expected seeds such as 3, 0-4 or 0,2,7-9") from None
    if not seeds or min(seeds) < 0:
        raise ValueError(f"--seeds {text!r}: seeds are non-negative integers")
    return sorted(seeds)


@dataclass
class Job:
    agent: str
    seed: int
    out: Path
    total: int
    process: subprocess.Popen | None = None
    started: float = 0.0
    wall: float = 0.0
    code: int | None = None
    reason: str = ""
    log: Path = field(init=False)

    def __post_init__(self):
        self.log = self.out / "train.log"

    @property
    def label(self) -> str:
        return f"{self.agent} seed {self.seed}"

    def steps(self) -> int:
        """The last `time/total_timesteps` the run logged (SB3 writes progress.csv after each update)."""
        path = self.out / "progress.csv"
        try:
            with open(path, newline="") as f:
                rows = list(csv.DictReader(f))
        except (OSError, csv.Error):
            return 0
        for row in reversed(rows):
            value = row.get("time/total_timesteps")
            if value:
                try:
                    return int(float(value))
                except ValueError:
                    return 0
        return 0


def command(
    job: Job,
    preset: str,
    config: str | None,
    fmu: str,
    timesteps: int | None,
    folder: str = "new",
    ppo_impl: str | None = None,
    vector: str | None = None,
) -> list[str]:
    cmd = [sys.executable, "-m", "auv_fmu_gym.cli", "--fmu", fmu, "train", job.agent, "--preset", preset]
    if folder != "new":
        cmd.append(f"--{folder}")
    cmd += ["--seed", str(job.seed), "--out", str(job.out), "--no-progress"]
    if config:
        cmd += ["--config", config]
    if timesteps is not None:
        cmd += ["--timesteps", str(timesteps)]
    for flag, value in (("--ppo-impl", ppo_impl), ("--vector", vector)):
        if value is not None:
            cmd += [flag, value]
    return cmd


def run_all(jobs: list[Job], argv_of, parallel: int, progress: bool = True, poll: float = 1.0) -> list[Job]:
    """Runs the jobs, `parallel` at a time, the longest budgets first (so that a 30M-step run does not start last
    beside idle cores); returns them in the given order with their exit codes (a failure stops no other job)."""
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

    pending, running = sorted(jobs, key=lambda j: -j.total), []
    # A native vector environment's threads: the cores per job (one each when two jobs share two cores).
    threads = str(max(1, (os.cpu_count() or 1) // max(1, parallel)))
    env = dict(os.environ, OMP_NUM_THREADS="1", MKL_NUM_THREADS="1")
    env.setdefault("AUV_VECTOR_THREADS", threads)
    with Progress(
        TextColumn("{task.description:28s}"),
        BarColumn(),
        MofNCompleteColumn(),
        TextColumn("{task.fields[status]}"),
        TimeElapsedColumn(),
        disable=not progress,
    ) as bar:
        # Tasks start their clocks when their process starts, not while they wait.
        tasks = {id(j): bar.add_task(j.label, total=j.total, status="waiting", start=False) for j in jobs}
        while pending or running:
            while pending and len(running) < parallel:
                job = pending.pop(0)
                job.out.mkdir(parents=True, exist_ok=True)
                log = open(job.log, "w")
                job.process = subprocess.Popen(argv_of(job), stdout=log, stderr=subprocess.STDOUT, env=env)
                log.close()
                job.started = time.perf_counter()
                running.append(job)
                bar.start_task(tasks[id(job)])
                bar.update(tasks[id(job)], status="running")
            time.sleep(poll)
            for job in list(running):
                bar.update(tasks[id(job)], completed=min(job.steps(), job.total))
                code = job.process.poll()
                if code is None:
                    continue
                running.remove(job)
                job.code, job.wall = code, time.perf_counter() - job.started
                if code == 0:
                    bar.update(tasks[id(job)], completed=job.total, status="done")
                else:
                    lines = [x for x in job.log.read_text(errors="replace").splitlines() if x.strip()]
                    job.reason = lines[-1] if lines else f"exit status {code}"
                    bar.update(tasks[id(job)], status=f"failed ({code})")
    return jobs

"""The report, start to end: fly the samples and the scenes, print the compact table, draw, write the page."""

from __future__ import annotations

import sys
import time
from datetime import UTC, datetime
from pathlib import Path

from auv_fmu_gym.basics.files import save_text
from auv_fmu_gym.fmu import find_fmu
from auv_fmu_gym.report import figures, flights, tables
from auv_fmu_gym.report.page import Figure, Section, Table, render

PAGE = "index.html"


def _log(quiet: bool, text: str) -> None:
    if not quiet:
        print(text, file=sys.stderr, flush=True)


def _flights_section(
    title: str, text: str, figure: Figure, table_id: str, flown: list[flights.Flight], colav: bool = False
) -> Section:
    """A figure of single flights and the table of those flights."""
    header, body = tables.flight_rows([f.row for f in flown], colav)
    return Section(title, text, [figure, Table(table_id, "The flights of the figure", header, body)])


def build(out: str | Path, fmu: str | Path | None = None, threads: int = 2, quiet: bool = False) -> Path:
    """Writes OUT/index.html and returns its path; prints the compact table on standard output."""
    started = time.perf_counter()
    fmu = find_fmu(fmu)

    documents = {}
    for s in flights.SAMPLES:
        t = time.perf_counter()
        documents[s.key] = flights.fly_sample(s, fmu, threads)
        _log(
            quiet,
            f"report: {s.suite} test split, {len(documents[s.key]['rows'])} flights in {time.perf_counter() - t:.1f} s",
        )
    summary = tables.summarize(documents, flights.SAMPLES)
    guid = documents[flights.SAMPLES[0].key]["fmu"]["guid"]  # as the runtime read it from the FMU it flew

    t = time.perf_counter()
    path_flights = flights.fly_scenes("standard", flights.TEST_PATH, flights.TEST_PATH_CONTROLLERS, fmu)
    scene_flights = flights.fly_scenes("colav", flights.SCENES, flights.SCENE_CONTROLLERS, fmu)
    sonar = flights.fly_sonar(fmu)
    _log(quiet, f"report: the trajectories and the sonar flight in {time.perf_counter() - t:.1f} s")

    t = time.perf_counter()
    pictures = {
        "path": figures.test_path(path_flights),
        "scenes": figures.scenes(scene_flights),
        "sonar": figures.sonar(sonar),
    }
    _log(quiet, f"report: figures drawn in {time.perf_counter() - t:.1f} s")

    groups = [("", 1)] + [
        (f"{s.title} ({s.suite}, {summary.scenarios[s.key]} scenarios)", len(s.metrics)) for s in flights.SAMPLES
    ]
    header = ["controller"] + [
        f"{tables.METRICS[m][0]} {tables.METRICS[m][1]}" for s in flights.SAMPLES for m in s.metrics
    ]
    body = [[c, *summary.row(c)] for c in summary.controllers]
    what = [[c.label, c.what, " + ".join(c.files) or "(the FMU's defaults)"] for c in flights.CONTROLLERS.values()]
    sections = [
        Section(
            "Summary",
            f"The committed controllers on a sample of the sealed test splits (the first scenarios of each "
            f"condition; {sum(summary.flights.values())} flights). Each figure is the mean over the sample's "
            "scenarios with a 95% bootstrap interval over them (auv-policy-run stats); one controller file each, so "
            "these describe the committed controllers, not the training methods (docs/RESULTS.md has those, over "
            "seeds). Success among obstacles: the path's end reached within the goal radius, without a collision.",
            [
                Table("summary", "The committed controllers on the test splits", header, body, groups),
                Table("controllers", "What each controller is", ["controller", "what", "files in policies/"], what),
            ],
        ),
        _flights_section(
            "The test path",
            "The paper's test path, calm and in its constant current (0.75 m/s), flown by the PID, the tuned PID, "
            "the PID-assisted pair and the end-to-end agent.",
            Figure("fig-test-path", "The test path: the flights in 3D, then e and h in the current", pictures["path"]),
            "test-path-flights",
            path_flights,
        ),
        _flights_section(
            "Avoidance at the walls and in the dead ends",
            "The colav suite's fixed scenes, with their spheres: the PID path follower (no avoidance), the FMU's "
            "tuned classical avoidance rule, the rule with a memory (the best classical method on validation) and the "
            "learned avoidance agent.",
            Figure("fig-scenes", "The walls and dead ends: the spheres, the path and each flight", pictures["scenes"]),
            "scene-flights",
            scene_flights,
            colav=True,
        ),
        Section(
            "The sonar over one avoidance",
            f"The classical rule at the {sonar.condition} wall, flown through FMPy: the 15 x 15 rays' closeness "
            "(1 - distance / range) at four moments.",
            [Figure("fig-sonar", "The sonar grid over an avoidance", pictures["sonar"])],
        ),
        Section(
            "Per condition",
            "The same flights as the summary, condition by condition (open each table).",
            [
                Table(
                    f"detail-{s.key}",
                    f"{s.title} ({s.suite} test split)",
                    *tables.detail(documents[s.key], s),
                    folded=True,
                )
                for s in flights.SAMPLES
            ],
        ),
    ]
    stamp = datetime.now(UTC).strftime("%Y-%m-%d %H:%M UTC")
    page = render(
        "auv-fmu: the vehicle, its controllers and their flights",
        f"The LAUV 6-DOF FMU (GUID {guid}) with the committed controllers, flown by the Rust policy runtime and "
        f"FMPy; written {stamp}.",
        sections,
        "Made by `make demo` (auv-fmu-gym report). The full evaluation, every test scenario: `make eval`.",
    )
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    path = out / PAGE
    save_text(path, page)
    print(summary.text())
    _log(quiet, f"report: {time.perf_counter() - started:.1f} s in all")
    return path

"""The report's tables from the runtime's evaluation documents: the compact summary (each sample's scenarios pooled
into one figure per controller and metric, with the runtime's own bootstrap interval over those scenarios) and the
per-condition detail, as text for the terminal and as rows for the page.

The pooling relabels every row of a sample with the sample's key and hands the document back to `auv-policy-run
stats`: one home for the statistics (policy-runtime/src/stats.rs), none computed here."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from auv_fmu_gym import suite
from auv_fmu_gym.report.flights import CONTROLLERS, Sample

# How each metric is shown: a heading, a unit, and whether it is a fraction shown in percent.
METRICS = {
    "rms_e": ("RMS e", "m", False),
    "rms_h": ("RMS h", "m", False),
    "success": ("success", "%", True),
    "collided": ("collided", "%", True),
    "clearance_min": ("min clearance", "m", False),
}


def pooled(document: dict[str, Any], sample: Sample) -> dict[str, dict[str, Any]]:
    """Per controller, the statistics of all the sample's scenarios together (the document's `statistics` entry
    for the one pooled condition)."""
    rows = [{**r, "condition": sample.key} for r in document["rows"]]
    together = {k: v for k, v in document.items() if k != "statistics"}
    together["rows"] = rows
    stats = suite.statistics(together, baseline=sample.baseline)["statistics"]
    return {s["controller"]: s for s in stats}


def cell(stat: dict[str, Any] | None, metric: str) -> str:
    """`mean [low, high]`, in percent for a fraction; `-` where the controller did not fly or the metric is empty."""
    if stat is None:
        return "-"
    figure = stat["metrics"].get(metric)
    if figure is None or figure.get("mean") is None:
        return "-"
    percent = METRICS[metric][2]
    low, high = figure.get("ci_low"), figure.get("ci_high")
    if percent:
        text = f"{100 * figure['mean']:.0f}%"
        return text if low is None else f"{text} [{100 * low:.0f}, {100 * high:.0f}]"
    text = f"{figure['mean']:.2f}"
    return text if low is None else f"{text} [{low:.2f}, {high:.2f}]"


@dataclass
class Summary:
    """The compact table: a column group per sample, a row per controller that flew in any of them."""

    samples: tuple[Sample, ...]
    flights: dict[str, int]  # per sample: the flights behind it (scenarios x controllers)
    scenarios: dict[str, int]
    conditions: dict[str, int]
    cells: dict[tuple[str, str], dict[str, Any]]  # (sample key, controller) -> pooled statistics

    @property
    def controllers(self) -> list[str]:
        flown = {c for s in self.samples for c in s.controllers}
        return [c for c in CONTROLLERS if c in flown]

    def header(self) -> list[tuple[str, str]]:
        """(sample key, metric) per column."""
        return [(s.key, m) for s in self.samples for m in s.metrics]

    def row(self, controller: str) -> list[str]:
        return [cell(self.cells.get((key, controller)), m) for key, m in self.header()]

    def text(self) -> str:
        label_width, width = 12, 19
        lines = []
        groups, units = " " * label_width, "controller".ljust(label_width)
        for s in self.samples:
            span = width * len(s.metrics)
            groups += f" {s.suite}: {self.scenarios[s.key]} scenarios"[:span].ljust(span)
            for m in s.metrics:
                name, unit, _ = METRICS[m]
                units += f" {name} {unit}".ljust(width)
        lines += [groups.rstrip(), units.rstrip()]
        for c in self.controllers:
            lines.append((c.ljust(label_width) + "".join(f" {v}".ljust(width) for v in self.row(c))).rstrip())
        total = sum(self.flights.values())
        lines.append(
            "; ".join(
                f"{s.suite}: {s.title.lower()}, up to {s.limit} in each of {self.conditions[s.key]} conditions"
                for s in self.samples
            )
        )
        lines.append(
            f"{total} flights on the test splits; mean [95% bootstrap interval over the scenarios]; "
            "- : not flown in that sample"
        )
        return "\n".join(lines)


def summarize(documents: dict[str, dict[str, Any]], samples: tuple[Sample, ...]) -> Summary:
    cells, flights, scenarios, conditions = {}, {}, {}, {}
    for s in samples:
        document = documents[s.key]
        flights[s.key] = len(document["rows"])
        scenarios[s.key] = len({r["scenario"] for r in document["rows"]})
        conditions[s.key] = len(conditions_of(document))
        for controller, stat in pooled(document, s).items():
            cells[(s.key, controller)] = stat
    return Summary(samples, flights, scenarios, conditions, cells)


def conditions_of(document: dict[str, Any]) -> list[str]:
    """The conditions flown, in the suite's order (the runtime's rows follow it)."""
    return list(dict.fromkeys(r["condition"] for r in document["rows"]))


def detail(document: dict[str, Any], sample: Sample) -> tuple[list[str], list[list[str]]]:
    """Per controller and condition of a sample: n, and each of its metrics with the runtime's interval."""
    header = ["controller", "condition", "n", *(f"{METRICS[m][0]} {METRICS[m][1]}" for m in sample.metrics)]
    body = []
    order = {c: i for i, c in enumerate(sample.controllers)}
    conditions = conditions_of(document)
    stats = sorted(
        document["statistics"],
        key=lambda s: (order.get(s["controller"], len(order)), conditions.index(s["condition"])),
    )
    for s in stats:
        body.append([s["controller"], s["condition"], str(s["scenarios"]), *(cell(s, m) for m in sample.metrics)])
    return header, body


def flight_rows(rows: list[dict[str, Any]], colav: bool) -> tuple[list[str], list[list[str]]]:
    """The single flights of the figures: steps, RMS e and h, and how each ended."""
    header = ["controller", "condition", "steps", "RMS e m", "RMS h m", "end"]
    if colav:
        header += ["clearance min m"]
    body = []
    for r in rows:
        if r.get("error"):
            end = f"error: {r['error']}"
        elif colav:
            c = r["colav"]
            end = "collided" if c["collided"] else "reached the goal" if c["success"] else "did not reach the goal"
        else:
            end = "path complete" if r["completed"] else "step cap"
        line = [r["controller"], r["condition"], str(r["steps"]), f"{r['rms_e']:.3f}", f"{r['rms_h']:.3f}", end]
        if colav:
            line.append(f"{r['colav']['clearance_min']:.2f}")
        body.append(line)
    return header, body

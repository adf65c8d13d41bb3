"""An evaluation document as tables: the markdown report, the console's table, and the files written."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

from auv_fmu_gym import suite as suites


def _f(x, fmt: str = "{:.3f}") -> str:
    return "n/a" if x is None or (isinstance(x, float) and not math.isfinite(x)) else fmt.format(x)


def _interval(s: dict[str, Any] | None, signed: bool = False) -> str:
    if not s:
        return ""
    fmt = "{:+.3f}" if signed else "{:.3f}"
    centre = s.get("mean_diff", s.get("mean"))
    return f"{_f(centre, fmt)} [{_f(s.get('ci_low'), fmt)}, {_f(s.get('ci_high'), fmt)}]"


def _pct(x) -> str:
    return "" if x is None else f"{100 * x:.0f}%"


REPORT_HEADER = [
    "controller",
    "condition",
    "n",
    "success",
    "RMS e m, mean [95% CI]",
    "RMS h m, mean [95% CI]",
    "d RMS e vs baseline [95% CI]",
    "win e",
    "d RMS h vs baseline [95% CI]",
    "win h",
    "|mean h| m",
]
# In a markdown table a bare `|` ends the cell.
MARKDOWN_HEADER = [title.replace("|", "\\|") for title in REPORT_HEADER]


def report_rows(document: dict[str, Any]) -> list[list[str]]:
    """The cells of the report table, one line per controller and condition."""
    lines = []
    for g in document.get("statistics", []):
        m, p = g["metrics"], (g.get("paired") or {}).get("metrics", {})
        lines.append(
            [
                g["controller"],
                g["condition"],
                str(g["scenarios"]),
                f"{100 * g['success_rate']:.0f}%",
                _interval(m.get("rms_e")),
                _interval(m.get("rms_h")),
                _interval(p.get("rms_e"), signed=True),
                _pct(p.get("rms_e", {}).get("win_rate")),
                _interval(p.get("rms_h"), signed=True),
                _pct(p.get("rms_h", {}).get("win_rate")),
                _f(m.get("abs_mean_h", {}).get("mean")),
            ]
        )
    return lines


COLAV_HEADER = [
    "controller",
    "condition",
    "n",
    "success [95% CI]",
    "collided [95% CI]",
    "least clearance m, mean (worst)",
    "time to finish s",
    "d success vs baseline [95% CI]",
]


def colav_rows(document: dict[str, Any]) -> list[list[str]]:
    """The cells of the collision-avoidance table: the groups flown among obstacles (the runtime's `colav_table`)."""

    def rate(s: dict[str, Any] | None, signed: bool = False) -> str:
        if not s:
            return ""
        sign = "+" if signed else ""
        centre = s.get("mean_diff", s.get("mean"))
        return f"{100 * centre:{sign}.0f}% [{100 * s['ci_low']:{sign}.0f}, {100 * s['ci_high']:{sign}.0f}]"

    lines = []
    for g in document.get("statistics", []):
        m, p = g["metrics"], (g.get("paired") or {}).get("metrics", {})
        if "success" not in m:
            continue
        finish = m["time_to_finish"]
        lines.append(
            [
                g["controller"],
                g["condition"],
                str(g["scenarios"]),
                rate(m["success"]),
                rate(m["collided"]),
                f"{_f(m['clearance_min']['mean'], '{:.2f}')} ({_f(m['clearance_min']['worst'], '{:.2f}')})",
                _f(finish["mean"], "{:.1f}") if finish["n"] else "-",
                rate(p.get("success"), signed=True),
            ]
        )
    return lines


def markdown(document: dict[str, Any]) -> str:
    """The evaluation as markdown: what was flown, then the table per controller and condition."""
    s = document.get("suite", {})
    b = document.get("bootstrap", {})
    lines = [
        f"Suite `{s.get('name')}` (version {s.get('version')}), split `{document.get('split')}`; "
        f"FMU {document.get('fmu', {}).get('guid')}; backend {document.get('backend', 'runtime')}. "
        f"Means with {100 * b.get('confidence', 0.95):.0f}% percentile-bootstrap intervals "
        f"({b.get('resamples')} resamples, seed {b.get('seed')}); d = controller - baseline "
        f"(`{document.get('baseline')}`) on the same scenarios; win = share of scenarios with the smaller error.",
        "",
    ]
    for c in document.get("controllers", []):
        files = f" ({', '.join(f'`{f}`' for f in c['files'])})" if c.get("files") else ""
        lines.append(f"- `{c['label']}`: {c['description']}{files}")
    lines += ["", "| " + " | ".join(MARKDOWN_HEADER) + " |", "|" + "---|" * len(MARKDOWN_HEADER)]
    lines += ["| " + " | ".join(cells) + " |" for cells in report_rows(document)]
    colav = colav_rows(document)
    if colav:
        lines += [
            "",
            "Among obstacles: success = the path completed within the step cap without a collision; rates with their "
            "intervals.",
            "",
            "| " + " | ".join(COLAV_HEADER) + " |",
            "|" + "---|" * len(COLAV_HEADER),
        ]
        lines += ["| " + " | ".join(cells) + " |" for cells in colav]
    errors = [r for r in document.get("rows", []) if r.get("error")]
    if errors:
        lines += ["", f"{len(errors)} flights ended in an FMU error:", ""]
        lines += [f"- {r['controller']} on {r['scenario']}: {r['error']}" for r in errors]
    return "\n".join(lines) + "\n"


def print_table(document: dict[str, Any]) -> None:
    """The report as a table on the console: rich's (the train extra has it), else plain aligned columns (the bare
    install: the environments, FMPy and the runtime)."""
    try:
        from rich.console import Console
        from rich.table import Table
    except ModuleNotFoundError:
        rows = [list(REPORT_HEADER), *report_rows(document)]
        widths = [max(len(r[i]) for r in rows) for i in range(len(REPORT_HEADER))]
        for r in rows:
            cells = zip(r, widths, strict=True)
            print("  ".join(c.ljust(w) if i < 2 else c.rjust(w) for i, (c, w) in enumerate(cells)))
        return
    s = document.get("suite", {})
    table = Table(title=f"suite {s.get('name')}, split {document.get('split')}, baseline {document.get('baseline')}")
    for i, title in enumerate(REPORT_HEADER):
        table.add_column(title, justify="left" if i < 2 else "right")
    for cells in report_rows(document):
        table.add_row(*cells)
    Console(width=220).print(table)


def write(document: dict[str, Any], json_path: str | Path | None, markdown_path: str | Path | None) -> None:
    """The document as JSON (NaN as null) and/or its markdown report, each written whole or not at all."""
    from auv_fmu_gym.basics.files import save_text

    for path, text in ((json_path, lambda: suites.strict_json(document)), (markdown_path, lambda: markdown(document))):
        if path:
            save_text(path, text())

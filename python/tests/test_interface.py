"""docs/INTERFACE.md, the interface document a clone has, names exactly the variables of the model description, each
in the section of its causality, and states their start values as defaults: a variable added, renamed or removed, or a
start value changed, on one side only fails here."""

import math
import re
import xml.etree.ElementTree as ET
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
SECTIONS = {
    "Inputs": "input",
    "Outputs": "output",
    "Parameters": "parameter",
    "Calculated parameters": "calculatedParameter",
}


def documented() -> dict[str, set[str]]:
    """causality -> the names in the first column of that section's table (`name[a..b]` stands for a..b)."""
    names: dict[str, set[str]] = {c: set() for c in SECTIONS.values()}
    causality = None
    for line in (ROOT / "docs" / "INTERFACE.md").read_text().splitlines():
        if line.startswith("## "):
            title = re.sub(r"\s*\(.*", "", line[3:]).strip()
            causality = SECTIONS.get(title)
        elif causality and line.startswith("| `"):
            for name in re.findall(r"`([^`]+)`", line.split("|")[1]):
                if m := re.fullmatch(r"(.+)\[(\d+)\.\.(\d+)\]", name):
                    names[causality] |= {f"{m[1]}[{i}]" for i in range(int(m[2]), int(m[3]) + 1)}
                else:
                    names[causality].add(name)
    return names


def test_the_interface_document_lists_exactly_the_model_descriptions_variables():
    variables = ET.parse(ROOT / "modelDescription" / "modelDescription.xml").getroot().find("ModelVariables")
    declared: dict[str, set[str]] = {c: set() for c in SECTIONS.values()}
    for v in variables:
        declared.setdefault(v.get("causality", "local"), set()).add(v.get("name"))
    listed = documented()
    for causality in declared:
        assert listed.get(causality, set()) == declared[causality], (
            causality,
            "missing from docs/INTERFACE.md:",
            sorted(declared[causality] - listed.get(causality, set())),
            "not in the model description:",
            sorted(listed.get(causality, set()) - declared[causality]),
        )
    assert sum(map(len, declared.values())) == 542


# A stated default is a figure with an optional unit (degrees stand for the radians of the model description), a
# multiple of pi, true/false, or "empty"; a cell without a digit ("the paper's gains", "the test path") states none.
FIGURE = re.compile(r"(?P<num>[-+]?\d+(?:\.\d+)?)(?: ?(?P<unit>m|s|N|kg|m/s2|degrees))?")
PI = re.compile(r"(?P<k>\d+)? ?pi(?:/(?P<d>\d+))?")


def cells(line: str) -> list[str]:
    return [c.strip() for c in re.split(r"(?<!\\)\|", line)[1:-1]]


def stated(cell: str) -> list[tuple[object, float, str]] | None:
    """The values a default cell states, each with the tolerance its digits imply and as written; None when it states
    no figure. "the paper's LAUV (18 kg, 9.81, ...)" is the list in its parentheses; "1 (rk4)" is 1, the name aside."""
    if m := re.fullmatch(r"[^\d(]*\((.*)\)", cell):
        cell = m[1]
    cell = re.sub(r"\s*\([^)]*\)", "", cell)
    if cell in ("true", "false", "empty"):
        return [({"true": True, "false": False, "empty": ""}[cell], 0.0, cell)]
    if not re.search(r"\d|\bpi\b", cell):
        return None
    values = []
    for item in cell.split(", "):
        if m := PI.fullmatch(item):
            values.append((int(m["k"] or 1) * math.pi / int(m["d"] or 1), 1e-12, item))
        elif m := FIGURE.fullmatch(item):
            # "0.701" stands for 0.7008...; "24" is 24: a figure rounds at its last digit, a whole number not at all.
            decimals = len(m["num"].partition(".")[2])
            scale = math.pi / 180 if m["unit"] == "degrees" else 1.0
            rounding = 0.5 * 10.0**-decimals if decimals else 0.0
            values.append((float(m["num"]) * scale, rounding * scale + 1e-12, item))
        else:
            raise AssertionError(f"docs/INTERFACE.md: default {cell!r}: {item!r} is not a figure this test reads")
    return values


def documented_defaults() -> dict[str, tuple[object, float, str]]:
    """name -> (the default docs/INTERFACE.md states, its tolerance, as written): the Parameters table's default
    column (one value for every name of its row, or one per name in order) and a section title's "start X"."""
    defaults: dict[str, tuple[object, float, str]] = {}
    column = start = None
    for line in (ROOT / "docs" / "INTERFACE.md").read_text().splitlines():
        if line.startswith("## "):
            column, m = None, re.search(r"\bstart ([^,)]+)", line)
            start = stated(m[1]) if m else None
        elif line.startswith("| name |"):
            column = cells(line).index("default") if "default" in cells(line) else None
        elif line.startswith("| `"):
            row = cells(line)
            names = re.findall(r"`([^`]+)`", row[0])
            values = stated(row[column]) if column is not None else start
            if values is None:
                continue
            assert len(values) in (1, len(names)), (names, [v[2] for v in values], "one for all, or one per name")
            for name, value in zip(names, values * len(names) if len(values) == 1 else values, strict=True):
                defaults[name] = value
    return defaults


def test_every_default_the_interface_document_states_is_the_start_value():
    read = {"Real": float, "Integer": int, "Boolean": lambda t: t == "true", "String": str}
    starts = {
        v.get("name"): read[v[0].tag](v[0].get("start"))
        for v in ET.parse(ROOT / "modelDescription" / "modelDescription.xml").getroot().find("ModelVariables")
        if v[0].get("start") is not None
    }
    wrong = []
    defaults = documented_defaults()
    for name, (value, tolerance, written) in defaults.items():
        start = starts.get(name)
        if start is None:
            wrong.append(f"{name}: docs/INTERFACE.md says {written!r}, the model description gives no start value")
        elif start != value if isinstance(value, (bool, str)) else abs(start - value) > tolerance:
            wrong.append(f"{name}: docs/INTERFACE.md says {written!r}, the model description's start is {start!r}")
    assert not wrong, "\n".join(wrong)
    # 87 when written: a cell misread as prose (a header or a grammar this parser lost) would lower it.
    assert len(defaults) >= 87, len(defaults)


def test_no_user_facing_text_points_outside_the_clone():
    texts = [p for p in ROOT.rglob("*.md") if not {".venv", "target", ".git"} & set(p.relative_to(ROOT).parts)]
    assert ROOT / "README.md" in texts
    for path in texts:
        assert "../shared" not in path.read_text(), f"{path.relative_to(ROOT)} points outside the repository"

"""docs/INTERFACE.md, the interface document a clone has, names exactly the variables of the model description, each
in the section of its causality: a variable added, renamed or removed on one side only fails here."""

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


def test_no_user_facing_text_points_outside_the_clone():
    texts = [p for p in ROOT.rglob("*.md") if not {".venv", "target", ".git"} & set(p.relative_to(ROOT).parts)]
    assert ROOT / "README.md" in texts
    for path in texts:
        assert "../shared" not in path.read_text(), f"{path.relative_to(ROOT)} points outside the repository"

"""A second validator beside `fmpy validate`: `fmutool -check` (PyPI fmu-manipulation-toolbox) runs the FMI 2.0
schema and its own semantic checks on the packaged FMU's model description."""

import re
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

FMUTOOL = Path(sys.executable).parent / "fmutool"


def fmutool_check(fmu: Path) -> subprocess.CompletedProcess:
    if not FMUTOOL.exists():
        pytest.fail(f"{FMUTOOL} is missing: install the dev extra (`make venv`)")
    return subprocess.run(
        [str(FMUTOOL), "-input", str(fmu), "-check"], capture_output=True, text=True, timeout=120, check=False
    )


def problems(output: str) -> list[str]:
    return [line for line in output.splitlines() if line.startswith(("ERROR", "WARNING", "CRITICAL"))]


def test_fmutool_check_passes_on_the_packaged_fmu(fmu_path):
    run = fmutool_check(Path(fmu_path))
    output = run.stdout + run.stderr
    assert run.returncode == 0, output
    assert problems(output) == [], output
    assert "This FMU seems to be compliant with FMI-2.0." in output, output
    assert "No semantic error against the FMI-2 standard." in output, output


def test_fmutool_check_flags_a_parameter_declared_continuous(fmu_path, tmp_path):
    """The same FMU with one parameter made `continuous` (schema-valid, illegal in FMI 2.0) must fail, so that the
    test above cannot pass on a check that looks at nothing."""
    broken = tmp_path / "broken.fmu"
    with zipfile.ZipFile(fmu_path) as src, zipfile.ZipFile(broken, "w", zipfile.ZIP_DEFLATED) as dst:
        for item in src.infolist():
            data = src.read(item)
            if item.filename == "modelDescription.xml":
                text, n = re.subn(
                    r'(<ScalarVariable name="internal_step"[^>]*variability=")fixed"', r'\1continuous"', data.decode()
                )
                assert n == 1, "internal_step is no longer a fixed parameter: pick another one"
                data = text.encode()
            dst.writestr(item, data)
    run = fmutool_check(broken)
    output = run.stdout + run.stderr
    assert run.returncode != 0, output
    assert any("internal_step" in line for line in problems(output)), output

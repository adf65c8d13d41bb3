"""FMUGym's route (examples/fmugym/auv_plant.py), run in FMUGym's own environment (`make venv-fmugym`: FMUGym 0.2
pins gymnasium below 0.30): its `random_vars` randomize the vehicle's coefficients per episode, the FMU holds the
drawn values, and the drawn vehicles fly differently."""

import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
PYTHON = ROOT / ".venv-fmugym" / "bin" / "python"


def test_fmugym_randomizes_the_vehicle_through_its_random_vars(fmu_path):
    if not PYTHON.is_file():
        pytest.fail(f"{PYTHON} is missing: run `make venv-fmugym` (make test does)")
    script = ROOT / "examples" / "fmugym" / "auv_plant.py"
    run = subprocess.run(
        [str(PYTHON), str(script), fmu_path, "--episodes", "3", "--seconds", "40"],
        capture_output=True,
        text=True,
        cwd=ROOT,
    )
    assert run.returncode == 0, run.stdout + run.stderr
    lines = run.stdout.splitlines()
    assert lines[0] == "FMUGym randomizes 28 vehicle coefficients (the robust suite's mismatch-30 groups)"
    rows = [line.split() for line in lines[2:]]
    assert [r[0] for r in rows] == ["0", "1", "2"]
    masses = [float(r[1]) for r in rows]
    errors = [float(r[3]) for r in rows]
    assert len(set(masses)) == 3 and all(18.0 / 1.3 <= m <= 18.0 * 1.3 for m in masses)
    assert len(set(errors)) == 3 and all(0 < e < 5 for e in errors)
    probe = "import gymnasium, importlib.metadata as m; print(gymnasium.__version__, m.version('fmugym'))"
    version = subprocess.run([str(PYTHON), "-c", probe], capture_output=True, text=True).stdout.split()
    assert version == ["0.29.1", "0.2.0"]

"""The package's layers (docs/ARCHITECTURE.md): import-linter's contracts hold, they fail on an upward import or a
backend imported by the core, and the core runs in an environment that holds only the package's own dependencies."""

import os
import shutil
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

# new virtual environments with the core dependencies alone (34 s, measured): make test's, not make check's
pytestmark = pytest.mark.slow

PYTHON = Path(__file__).resolve().parents[1]
ROOT = PYTHON.parent
PYPROJECT = PYTHON / "pyproject.toml"
LINT_IMPORTS = Path(sys.executable).with_name("lint-imports")
CONTRACTS = {c["id"]: c for c in tomllib.loads(PYPROJECT.read_text())["tool"]["importlinter"]["contracts"]}
CORE = CONTRACTS["core"]["source_modules"]


def lint_imports(folder: Path, config: Path) -> subprocess.CompletedProcess:
    """lint-imports on the package found in `folder` (it puts the working folder first on the path)."""
    env = dict(os.environ, PYTHONPATH=str(folder))
    return subprocess.run(
        [str(LINT_IMPORTS), "--no-cache", str(config)], cwd=folder, env=env, capture_output=True, text=True
    )


def test_the_contracts_hold():
    done = lint_imports(PYTHON, PYPROJECT)
    assert done.returncode == 0, done.stdout + done.stderr
    assert f"Contracts: {len(CONTRACTS)} kept, 0 broken." in done.stdout


@pytest.mark.parametrize(
    ("module", "line", "broken"),
    [
        # the basics import the training layer: upside down
        ("basics/files.py", "from auv_fmu_gym.training import run", "Each layer imports only from the layers below it"),
        # the policy file dispatching over a backend (as export.py once did)
        ("export/policy.py", "from auv_fmu_gym.training import rllib", "Each layer imports only from the layers below"),
        # a core module that reaches torch through a training module
        ("envs/rewards.py", "from auv_fmu_gym.training import torch_layers", "The core imports no training"),
        # Ray outside the RLlib backend and the sweeps
        ("evaluation/seeds.py", "import ray", "Ray is imported only by the RLlib backend"),
        # within training: the backend-neutral run importing a backend
        ("training/run.py", "from auv_fmu_gym.training import sb3", "Within training"),
    ],
)
def test_a_contract_fails_on_an_import_against_it(tmp_path, module, line, broken):
    package = tmp_path / "auv_fmu_gym"
    shutil.copytree(PYTHON / "auv_fmu_gym", package, ignore=shutil.ignore_patterns("__pycache__"))
    path = package / module
    # Inside a function, where such imports used to hide: import-linter counts them as well.
    path.write_text(path.read_text() + f"\n\ndef _against_the_layers():\n    {line}\n")
    done = lint_imports(tmp_path, PYPROJECT)
    assert done.returncode != 0, done.stdout
    # The contract named broken (an upward import from the core may break others too).
    assert broken in done.stdout.split("Broken contracts")[1], done.stdout


def core_modules() -> list[str]:
    """Every module of the core packages and modules the core contract names."""
    found = []
    for name in CORE:
        path = PYTHON / Path(*name.split("."))
        if path.is_dir():
            found += [
                ".".join(p.relative_to(PYTHON).with_suffix("").parts).removesuffix(".__init__")
                for p in sorted(path.rglob("*.py"))
            ]
        else:
            found.append(name)
    return found


@pytest.fixture(scope="module")
def core_env(tmp_path_factory):
    """A new virtual environment holding the locked core dependencies (the demo lock: FMPy, Gymnasium, numpy and
    what they pull in) and the package itself, editable, with nothing else."""
    venv = tmp_path_factory.mktemp("core") / "venv"
    subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True)
    python = venv / "bin" / "python"
    pip = [str(python), "-m", "pip", "install", "--quiet", "--disable-pip-version-check"]
    locks = PYTHON / "locks"
    subprocess.run([*pip, "--require-hashes", "-r", locks / "demo.txt", "-r", locks / "build-system.txt"], check=True)
    subprocess.run([*pip, "--no-deps", "--no-build-isolation", "-e", str(PYTHON)], check=True)
    return venv


def test_the_core_runs_with_the_core_dependencies_alone(core_env, fmu_path):
    python = core_env / "bin" / "python"
    modules = core_modules()
    assert {"auv_fmu_gym.basics.agents", "auv_fmu_gym.envs.environments", "auv_fmu_gym.export.policy"} <= set(modules)
    script = f"""
import importlib, importlib.util, sys
absent = [m for m in {CONTRACTS["core"]["forbidden_modules"]!r} if importlib.util.find_spec(m) is not None]
assert not absent, f"the core environment holds {{absent}}"
for name in {modules!r}:
    importlib.import_module(name)
import gymnasium as gym
import auv_fmu_gym
env = gym.make("auv_fmu/CrossTrack-v0", fmu={fmu_path!r})
obs, info = env.reset(seed=3)
for _ in range(20):
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
env.close()
print(len({modules!r}), "core modules imported; CrossTrack stepped, e =", round(info["e"], 3))
"""
    done = subprocess.run([str(python), "-c", script], capture_output=True, text=True, cwd=ROOT)
    assert done.returncode == 0, done.stderr
    assert "core modules imported; CrossTrack stepped" in done.stdout
    helped = subprocess.run([str(core_env / "bin" / "auv-fmu-gym"), "--help"], capture_output=True, text=True)
    assert helped.returncode == 0, helped.stderr
    assert helped.stdout.startswith("usage: auv-fmu-gym")

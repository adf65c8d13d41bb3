"""python/locks/ against python/pyproject.toml: every extra's lock pins what the extra asks for, with hashes, and agrees
with dev.txt on every version, so that installing extras one after another (make demo, then make test) never changes
a version. A failure here means `make lock` was not run after pyproject.toml changed."""

import re
import tomllib
from pathlib import Path

import pytest

PYTHON = Path(__file__).resolve().parents[1]
PROJECT = tomllib.loads((PYTHON / "pyproject.toml").read_text())["project"]
EXTRAS = {name: deps for name, deps in PROJECT["optional-dependencies"].items() if name != "dev"}
# Tools the Makefile runs rather than imports: their lock holds them alone, without the package's dependencies
TOOLS = {"build", "wheel"}


def canonical(name: str) -> str:
    return re.sub(r"[-_.]+", "-", name).lower()


def pins(lock: Path) -> dict[str, str]:
    """name -> version of every requirement in a lock; each must carry at least one hash."""
    text = lock.read_text()
    found = dict(re.findall(r"^([A-Za-z0-9][A-Za-z0-9._-]*)(?:\[[^\]]*\])?==(\S+)", text, re.M))
    blocks = re.split(r"^(?=[A-Za-z0-9])", text, flags=re.M)
    for block in blocks:
        if "==" in block.split("\n")[0]:
            assert "--hash=sha256:" in block, f"{lock.name}: no hash for {block.split()[0]}"
    return {canonical(k): v for k, v in found.items()}


def wanted(requirement: str) -> tuple[str, str]:
    match = re.fullmatch(r"([A-Za-z0-9._-]+)(?:\[[^\]]*\])?==(\S+)", requirement)
    assert match, f"pyproject.toml pins every extra's requirement exactly: {requirement}"
    return canonical(match[1]), match[2]


@pytest.mark.parametrize("extra", sorted(EXTRAS))
def test_each_extras_lock_pins_what_it_asks_for(extra):
    locked = pins(PYTHON / "locks" / f"{extra}.txt")
    for requirement in EXTRAS[extra]:
        name, version = wanted(requirement)
        assert locked.get(name) == version, f"{extra}.txt has {name} {locked.get(name)}, pyproject.toml {version}"
    for base in PROJECT["dependencies"]:
        assert (canonical(base) in locked) != (extra in TOOLS), f"{extra}.txt and the package's dependency {base}"


def test_every_lock_agrees_with_dev():
    dev = pins(PYTHON / "locks" / "dev.txt")
    for requirement in PROJECT["optional-dependencies"]["dev"]:
        if not requirement.startswith(PROJECT["name"]):
            name, version = wanted(requirement)
            assert dev.get(name) == version
    for extra in EXTRAS:
        for name, version in pins(PYTHON / "locks" / f"{extra}.txt").items():
            assert dev.get(name) == version, f"{extra}.txt pins {name} {version}, dev.txt {dev.get(name)}"


def test_the_demo_installs_no_training_or_evaluation_stack():
    demo = set(pins(PYTHON / "locks" / "demo.txt")) | set(pins(PYTHON / "locks" / "build.txt"))
    heavy = {"torch", "ray", "stable-baselines3", "libcosimpy", "ecospy", "onnx", "onnxruntime", "optuna", "rliable"}
    heavy |= {"pandas", "matplotlib", "tensorboard"}
    assert not demo & heavy

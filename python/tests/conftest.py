"""Shared fixtures: the real FMU (from $AUV_FMU or target/fmu/auv_fmu.fmu, built by `make fmu`)."""

import pytest

from auv_fmu_gym.fmu import find_fmu, load_model


@pytest.fixture(scope="session")
def fmu_path() -> str:
    return str(find_fmu())


@pytest.fixture(scope="session")
def model(fmu_path):
    return load_model(fmu_path)

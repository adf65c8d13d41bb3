"""Shared fixtures: the real FMU (from $AUV_FMU or target/fmu/auv_fmu.fmu, built by `make fmu`)."""

import os

import pytest

from auv_fmu_gym.fmu import find_fmu, load_model


@pytest.fixture(scope="session")
def fmu_path() -> str:
    return str(find_fmu())


@pytest.fixture(scope="session")
def model(fmu_path):
    return load_model(fmu_path)


@pytest.fixture(scope="session")
def tiny_e2e_model(fmu_path):
    """A briefly trained end-to-end (PathFollowing) PPO model without VecNormalize, for export tests."""
    from auv_fmu_gym.train import build_model, make_vec_env

    preset = {
        "ppo": {"n_steps": 32, "batch_size": 32, "n_epochs": 1},
        "policy": {"pi": [64, 64], "vf": [64, 64], "activation": "tanh", "log_std_init": 0.0},
    }
    venv = make_vec_env("PathFollowing", 1, 0, {"fmu": fmu_path, "max_steps": 100})
    sb3 = build_model("PathFollowing", preset, venv, 0)
    sb3.learn(64)
    venv.close()
    return sb3


@pytest.fixture(scope="module")
def local_ray():
    """A local Ray for a test module: 2 CPUs, so that two env runners at 0.5 CPU and the driver's learner (or two
    one-CPU trials) fit, as on this project's machine."""
    import ray

    os.environ.setdefault("RAY_USAGE_STATS_ENABLED", "0")  # nothing to report to from a test
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    yield
    ray.shutdown()

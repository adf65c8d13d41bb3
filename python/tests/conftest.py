"""Shared fixtures: the real FMU (from $AUV_FMU or target/fmu/auv_fmu.fmu, built by `make fmu`).

No test reads or writes the home folder (CI runs `make test` with an empty HOME and fails when anything lands in it):
what the libraries under test would keep there lives in this run's own temporary folder, set here before any test
module imports them, for this process and every process it starts.
"""

import atexit
import os
import secrets
import shutil
import tempfile
from pathlib import Path

import pytest

from auv_fmu_gym.fmu import find_fmu, load_model  # FMPy and numpy: none of the libraries set up below

STATE = Path(tempfile.mkdtemp(prefix="auv-fmu-tests-"))
atexit.register(shutil.rmtree, STATE, ignore_errors=True)


def ray_token(path: Path) -> Path:
    """A Ray authentication token (64 hex digits, as `ray get-auth-token --generate` makes), readable only by us."""
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(secrets.token_hex(32))
    path.chmod(0o600)
    return path


os.environ.update(
    {
        # Ray: a local ray.init() with token authentication (on by default) writes ~/.ray/auth_token when no token is
        # found; a token file of our own is found instead. Its session folders go to this run's folder, not /tmp/ray.
        "RAY_AUTH_TOKEN_PATH": str(ray_token(STATE / "ray" / "auth_token")),
        "RAY_TMPDIR": str(STATE / "ray"),
        "RAY_USAGE_STATS_ENABLED": "0",  # nothing to report to from a test
        # matplotlib: its settings folder and font cache (~/.config/matplotlib, ~/.cache/matplotlib)
        "MPLCONFIGDIR": str(STATE / "matplotlib"),
        # the XDG base folders, for what follows them without a setting of its own: onnxruntime keeps a device id
        # in ~/.cache/Microsoft/DeveloperTools/.onnxruntime (seen in CI's empty home)
        "XDG_CACHE_HOME": str(STATE / "cache"),
        "XDG_CONFIG_HOME": str(STATE / "config"),
        "XDG_DATA_HOME": str(STATE / "data"),
        "XDG_STATE_HOME": str(STATE / "state"),
    }
)


# SB3's default logger leaves an empty $TMPDIR/SB3-<date> folder per learn() of a model without a logger of its own
# (training.sb3.silent_logger is ours); what the run added is checked at its end.
SB3_FOLDERS = set(Path(tempfile.gettempdir()).glob("SB3-*"))


def pytest_sessionfinish(session, exitstatus):
    if hasattr(session.config, "workerinput"):  # a pytest-xdist worker: the controller checks once, for all of them
        return
    left = sorted(set(Path(tempfile.gettempdir()).glob("SB3-*")) - SB3_FOLDERS)
    if left:
        reporter = session.config.pluginmanager.get_plugin("terminalreporter")
        reporter.ensure_newline()
        reporter.write_line(
            f"{len(left)} SB3 logger folder(s) left by this run: {', '.join(map(str, left))}; an SB3 model learned "
            "without a logger of its own (set one: training.sb3.silent_logger)",
            red=True,
        )
        session.exitstatus = pytest.ExitCode.TESTS_FAILED


@pytest.fixture(scope="session")
def fmu_path() -> str:
    return str(find_fmu())


@pytest.fixture(scope="session")
def model(fmu_path):
    return load_model(fmu_path)


@pytest.fixture(scope="session")
def tiny_e2e_model(fmu_path):
    """A briefly trained end-to-end (PathFollowing) PPO model without VecNormalize, for export tests."""
    from auv_fmu_gym.training.sb3 import build_model, make_vec_env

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

    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    yield
    ray.shutdown()

"""The wheel of `make wheel`, installed as a user would: into a new virtual environment in a temporary folder, the
repository neither on sys.path nor the working directory, nothing of the checkout in the environment's variables.
Then every registered environment through gym.make and Gymnasium's checker (and its first step on the bundled
FMI 3.0 FMU equal to the 2.0 one's), the bundled runtime and policies on the validation split, `auv-fmu-gym eval`,
FMPy on the bundled FMUs (2.0 and 3.0) by their resource paths, and with `[train]` a short training run.
Besides: the wheel's metadata (twine), its platform tag (auditwheel) and contents (check-wheel-contents), and the
bundled files byte for byte those of the checkout.

`make test` builds the wheel first and names it in $AUV_WHEEL; the versions installed are those of
python/locks/dev.txt (as constraints, from pip's cache or PyPI). The `[train]` install finds torch and its CUDA
libraries already there, linked from .venv (`link_torch`): the same locked wheels, not unpacked a second time."""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys
import time
import zipfile
from pathlib import Path

import pytest

from auv_fmu_gym.basics.registry import ENV_IDS

# new virtual environments and pip installs of the wheel (80 s, measured): make test's, not make check's
pytestmark = pytest.mark.slow

ROOT = Path(__file__).resolve().parents[2]
WHEEL = os.environ.get("AUV_WHEEL")
needs_wheel = pytest.mark.skipif(not WHEEL, reason="$AUV_WHEEL unset (make test builds the wheel and sets it)")
BUNDLE = "auv_fmu_gym/_bundled"
TOOLS = Path(sys.executable).parent  # twine, auditwheel, check-wheel-contents (the wheel extra, in .venv)


def wheel() -> Path:
    path = Path(WHEEL).resolve()
    assert path.is_file(), f"$AUV_WHEEL = {WHEEL}: no such file (make wheel)"
    return path


def user_env(home: Path) -> dict[str, str]:
    """The environment of a user's shell: none of the checkout's variables, an empty home."""
    env = {k: v for k, v in os.environ.items() if not k.startswith(("AUV_", "PYTHON", "VIRTUAL_ENV"))}
    env["HOME"] = str(home)
    return env


def run(args, cwd: Path, env: dict[str, str], timeout: float = 900) -> subprocess.CompletedProcess:
    done = subprocess.run([str(a) for a in args], cwd=cwd, env=env, capture_output=True, text=True, timeout=timeout)
    assert done.returncode == 0, f"{' '.join(map(str, args))}: exit {done.returncode}\n{done.stdout}\n{done.stderr}"
    return done


@pytest.fixture(scope="module")
def installed(tmp_path_factory):
    """(venv, folder, env): the wheel installed in a new environment, with the seconds pip took."""
    folder = tmp_path_factory.mktemp("user")
    (folder / "home").mkdir()
    env = user_env(folder / "home")
    env["PIP_DISABLE_PIP_VERSION_CHECK"] = "1"
    # pip's cache: where the checkout's installs left it (the empty home has none)
    env["PIP_CACHE_DIR"] = os.environ.get("PIP_CACHE_DIR") or str(Path.home() / ".cache" / "pip")
    pins = re.findall(r"^([A-Za-z0-9][A-Za-z0-9._-]*==\S+)", (ROOT / "python/locks/dev.txt").read_text(), re.M)
    (folder / "constraints.txt").write_text("\n".join(pins) + "\n")
    run([sys.executable, "-m", "venv", folder / "venv"], folder, env)
    started = time.time()
    # --no-compile: no bytecode for the thousands of modules of torch and the rest (Python compiles what it imports);
    # what is tested is what pip installs, in a fraction of the time.
    run(
        [folder / "venv/bin/pip", "install", "--quiet", "--no-compile", wheel(), "-c", folder / "constraints.txt"],
        folder,
        env,
    )
    env["INSTALL_SECONDS"] = f"{time.time() - started:.1f}"
    return folder / "venv", folder, env


@needs_wheel
def test_the_metadata_the_tag_and_the_contents_pass_the_standard_checks():
    run([TOOLS / "twine", "check", "--strict", wheel()], ROOT, dict(os.environ))
    shown = run([TOOLS / "auditwheel", "show", wheel()], ROOT, dict(os.environ)).stdout
    assert "manylinux_2_17_x86_64" in " ".join(shown.split()), shown
    assert wheel().name.endswith("-cp311-abi3-manylinux_2_17_x86_64.whl")
    # W009 (more than one top-level package) is by design: the native extension is the module auv_fmu_native beside
    # auv_fmu_gym, the same module a checkout installs on its own (make native); every other check stays on.
    run([TOOLS / "check-wheel-contents", "--ignore", "W009", wheel()], ROOT, dict(os.environ))
    with zipfile.ZipFile(wheel()) as z:
        tops = sorted({n.split("/")[0] for n in z.namelist() if not n.split("/")[0].endswith(".dist-info")})
    assert tops == ["auv_fmu_gym", "auv_fmu_native"], tops


@needs_wheel
def test_the_bundle_holds_the_checkouts_files_byte_for_byte():
    fmu = Path(os.environ.get("AUV_FMU", ROOT / "target/fmu/auv_fmu.fmu"))
    fmu3 = Path(os.environ.get("AUV_FMU3", ROOT / "target/fmu3/auv_fmu.fmu"))
    with zipfile.ZipFile(wheel()) as z:
        names = set(z.namelist())
        assert z.read(f"{BUNDLE}/fmu/auv_fmu.fmu") == fmu.read_bytes()
        assert z.read(f"{BUNDLE}/fmu3/auv_fmu.fmu") == fmu3.read_bytes()  # the FMI 3.0 form (make fmu3)
        agents = ("cross_track", "vertical_track", "path_following", "residual_rudder", "residual_elevator")
        for policy in (*agents, "law_cross_track", "law_vertical_track"):
            assert z.read(f"{BUNDLE}/policies/{policy}.json") == (ROOT / "policies" / f"{policy}.json").read_bytes()
            assert f"{BUNDLE}/agents/{policy}.fmu" in names
            agent3 = ROOT / "target" / "agents3" / f"{policy}.fmu"  # the FMI 3.0 form (make agents3)
            assert z.read(f"{BUNDLE}/agents3/{policy}.fmu") == agent3.read_bytes()
        for gains in ("pid_tuned", "pid_robust", "colav_classical", "colav_field", "colav_detour"):
            assert z.read(f"{BUNDLE}/policies/{gains}.json") == (ROOT / "policies" / f"{gains}.json").read_bytes()
        for config in ("ppo.toml", "scenarios.toml"):
            assert z.read(f"{BUNDLE}/configs/{config}") == (ROOT / "configs" / config).read_bytes()
        binary = z.getinfo(f"{BUNDLE}/bin/auv-policy-run")
        assert (binary.external_attr >> 16) & 0o111, "the runtime must keep its executable bit"
        assert not [n for n in names if "__pycache__" in n or n.endswith(".pyc")]


@needs_wheel
def test_every_environment_makes_and_checks_outside_a_checkout(installed):
    venv, folder, env = installed
    script = """
import json, sys
import gymnasium as gym
from gymnasium.utils.env_checker import check_env
import auv_fmu_gym
from auv_fmu_gym.basics.files import bundle, checkout
from auv_fmu_gym.basics.registry import ENV_IDS
from auv_fmu_gym.fmu.driver import find_fmu
assert checkout() is None and bundle() is not None, (checkout(), bundle())
out = {"package": auv_fmu_gym.__file__, "fmu": str(find_fmu()), "fmu3": str(find_fmu(version=3)), "path": sys.path,
       "checked": []}
for env_id in ENV_IDS.values():
    env = gym.make(env_id)
    check_env(env.unwrapped, skip_render_check=True)
    obs, info = env.reset(seed=1)
    action = env.action_space.sample()
    obs, reward, terminated, truncated, info = env.step(action)
    env.close()
    # the bundled native extension (auv_fmu_native): the same first step, bitwise
    vec = gym.make_vec(env_id, 1, vectorization_mode="vector_entry_point")
    vec.reset(seed=1)
    vobs, vreward, *_ = vec.step(action[None])
    vec.close()
    assert vobs[0].tobytes() == obs.tobytes() and float(vreward[0]).hex() == float(reward).hex(), env_id
    # the bundled FMI 3.0 FMU: the same reset and first step, bitwise
    env3 = gym.make(env_id, fmu=out["fmu3"])
    obs3, _ = env3.reset(seed=1)
    obs3, reward3, *_ = env3.step(action)
    env3.close()
    assert obs3.tobytes() == obs.tobytes() and float(reward3).hex() == float(reward).hex(), env_id
    out["checked"].append(env_id)
print(json.dumps(out))
"""
    done = run([venv / "bin/python", "-c", script], folder, env)
    out = json.loads(done.stdout.strip().splitlines()[-1])
    assert out["checked"] == list(ENV_IDS.values())  # every registered environment, in the registry's order
    assert out["package"].startswith(str(venv)), out["package"]
    assert out["fmu"].startswith(str(venv)) and out["fmu"].endswith(f"{BUNDLE}/fmu/auv_fmu.fmu"), out["fmu"]
    assert out["fmu3"].startswith(str(venv)) and out["fmu3"].endswith(f"{BUNDLE}/fmu3/auv_fmu.fmu"), out["fmu3"]
    assert not [p for p in out["path"] if p and Path(p).resolve().is_relative_to(ROOT)], out["path"]


@needs_wheel
def test_the_bundled_runtime_flies_the_bundled_pair_on_the_validation_split(installed):
    venv, folder, env = installed
    pair = "pair=policies/cross_track.json+policies/vertical_track.json"
    args = [venv / "bin/auv-policy-run", "suite", "--split", "validation", "--controller", "pid", "--controller", pair]
    done = run([*args, "--threads", "2", "--json", folder / "validation.json"], folder, env)
    document = json.loads((folder / "validation.json").read_text())
    assert document["suite"]["name"] == "standard" and document["split"] == "validation"
    assert document["suite"]["file"].endswith(f"{BUNDLE}/configs/scenarios.toml"), document["suite"]
    assert document["fmu"]["file"].endswith(f"{BUNDLE}/fmu/auv_fmu.fmu")
    flown = {r["controller"] for r in document["rows"] if r.get("error") is None}
    assert flown == {"pid", "pair"}, done.stdout
    assert all(
        f.endswith(f"{BUNDLE}/policies/cross_track.json") or f.endswith("vertical_track.json")
        for c in document["controllers"]
        if c["label"] == "pair"
        for f in c["files"]
    )


@needs_wheel
def test_auv_fmu_gym_eval_and_fmpy_use_the_bundled_files(installed):
    venv, folder, env = installed
    pair = "pair=policies/cross_track.json+policies/vertical_track.json"
    done = run(
        [
            venv / "bin/auv-fmu-gym",
            "eval",
            "--controller",
            "pid",
            "--controller",
            pair,
            "--split",
            "validation",
            "--condition",
            "random-calm",
            "--limit",
            "3",
            "--json",
            folder / "eval.json",
        ],
        folder,
        env,
    )
    rows = json.loads((folder / "eval.json").read_text())["rows"]
    assert len(rows) == 6 and all(r.get("error") is None for r in rows), done.stdout
    script = """
import sys
from importlib.resources import as_file, files
from fmpy import simulate_fmu
from fmpy.validation import validate_fmu
with as_file(files("auv_fmu_gym") / "_bundled" / sys.argv[1] / "auv_fmu.fmu") as fmu:
    problems = validate_fmu(str(fmu))
    assert not problems, problems
    result = simulate_fmu(str(fmu), stop_time=10.0, output_interval=0.1, step_size=0.1, output=["x", "u_r"])
print(len(result), float(result["u_r"][-1]).hex(), float(result["x"][-1]).hex())
"""
    # from rest on the autopilots: 10 s at 0.1 s, the surge PI near its 1.5 m/s setpoint, moving north; the FMI 3.0
    # FMU (fmu3/) validates too and flies the same, bitwise
    flown = {}
    for folder_name in ("fmu", "fmu3"):
        flown[folder_name] = run([venv / "bin/python", "-c", script, folder_name], folder, env).stdout.split()
    steps, u, x = flown["fmu"]
    u, x = float.fromhex(u), float.fromhex(x)
    assert int(steps) == 101 and 1.3 < u < 1.7 and 5.0 < x < 20.0, (steps, u, x)
    assert flown["fmu3"] == flown["fmu"], flown


# torch's own distribution and the CUDA libraries and compiler it pulls (about 3.5 GB, 89 s of unpacking from pip's
# cache on this machine, most of the [train] install).
LINKED = re.compile(r"(torch|triton|nvidia-.*|cuda-.*)")


def link_torch(venv: Path, folder: Path) -> list[str]:
    """Make .venv's torch and its CUDA distributions (the versions of python/locks/dev.txt, the same wheels pip would
    unpack) visible to `venv` through a path file: a folder of links to their files and metadata, after the
    environment's own site-packages on sys.path. pip then finds them installed and installs the rest of `[train]`
    (Stable-Baselines3, TensorBoard, torch's pure-Python dependencies) from the wheel's metadata as before."""
    import importlib.metadata as metadata

    links = folder / "linked"
    links.mkdir()
    names = []
    for dist in metadata.distributions():
        name = dist.metadata["Name"].lower()
        if not LINKED.fullmatch(name) or not dist.files:
            continue
        names.append(name)
        for top in {f.parts[0] for f in dist.files if f.parts[0] != ".."}:
            source = Path(dist.locate_file(top))
            if source.exists() and not (links / top).exists():
                (links / top).symlink_to(source)
    assert "torch" in names, "torch is not installed in .venv (make venv)"
    (site,) = (venv / "lib").glob("python3.*/site-packages")
    (site / "linked-torch.pth").write_text(f"{links}\n")
    return names


@needs_wheel
def test_with_train_a_short_training_run(installed):
    venv, folder, env = installed
    linked = link_torch(venv, folder)
    started = time.time()
    run(
        [venv / "bin/pip", "install", "--quiet", "--no-compile", f"{wheel()}[train]", "-c", folder / "constraints.txt"],
        folder,
        env,
    )
    seconds = time.time() - started
    run(
        [
            venv / "bin/auv-fmu-gym",
            "train",
            "ct",
            "--preset",
            "fast",
            "--timesteps",
            "2048",
            "--out",
            folder / "run",
            "--no-progress",
        ],
        folder,
        dict(env, AUV_VECTOR="native"),  # on the bundled native vector environment
    )
    run_json = json.loads((folder / "run" / "run.json").read_text())
    assert run_json["timesteps"] >= 2048
    # what the environment installed itself, and that torch is the linked one
    where = run(
        [venv / "bin/python", "-c", "import stable_baselines3 as sb3, torch; print(sb3.__file__, torch.__file__)"],
        folder,
        env,
    ).stdout.split()
    assert where[0].startswith(str(venv)), where
    assert where[1].startswith(str(folder / "linked")), where
    print(
        f"\nwheel {wheel().stat().st_size / 1e6:.1f} MB; install {env['INSTALL_SECONDS']} s; "
        f"[train] {seconds:.0f} s beside {len(linked)} linked distributions"
    )


def test_data_file_prefers_the_checkout_then_maps_target_paths_into_the_bundle(tmp_path, monkeypatch):
    """The one mapping from a checkout's names to a wheel's (no wheel needed: a fake bundle and no checkout)."""
    from auv_fmu_gym.basics import files

    assert files.data_file("configs/ppo.toml") == ROOT / "configs/ppo.toml"  # this checkout
    bundle = tmp_path / "_bundled"
    bundled = (
        "configs/ppo.toml",
        "fmu/auv_fmu.fmu",
        "fmu3/auv_fmu.fmu",
        "bin/auv-policy-run",
        "agents/cross_track.fmu",
        "agents3/cross_track.fmu",
    )
    for relative in bundled:
        (bundle / relative).parent.mkdir(parents=True, exist_ok=True)
        (bundle / relative).write_text("x")
    monkeypatch.setattr(files, "checkout", lambda: None)
    monkeypatch.setattr(files, "bundle", lambda: bundle)
    assert files.data_file("configs/ppo.toml") == bundle / "configs/ppo.toml"
    assert files.data_file("target/fmu/auv_fmu.fmu") == bundle / "fmu/auv_fmu.fmu"
    assert files.data_file("target/fmu3/auv_fmu.fmu") == bundle / "fmu3/auv_fmu.fmu"
    assert files.data_file("target/release/auv-policy-run") == bundle / "bin/auv-policy-run"
    assert files.data_file("target/agents/cross_track.fmu") == bundle / "agents/cross_track.fmu"
    assert files.data_file("target/agents3/cross_track.fmu") == bundle / "agents3/cross_track.fmu"
    # absent from both: the checkout's name, for the message
    assert files.data_file("policies/missing.json").name == "missing.json"
    assert not files.data_file("policies/missing.json").is_relative_to(bundle)

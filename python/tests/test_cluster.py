"""The README's cluster recipe, run: a head (`ray start --head`) and a second node (`ray start --address`), two
nodes of one CPU each on this machine, and the same commands pointed at them with `--address`: an RLlib run whose
two env runners (one CPU each) land on different nodes, and a two-trial sweep. Ray addresses its nodes by the
machine's own IP (it replaces 127.0.0.1 by it); nothing but this machine is contacted."""

import contextlib
import json
import os
import re
import signal
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pytest
from test_rllib import TINY

pytest.importorskip("ray")

BIN = Path(sys.executable).parent
# Ray reports usage statistics from clusters started by `ray start` unless told not to.
ENV = dict(os.environ, RAY_USAGE_STATS_ENABLED="0")


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def start_node(args: list[str], log: Path) -> subprocess.Popen:
    """`ray start ARGS --block` in a session of its own: every process of the node (Ray's workers set their own
    process groups, but stay in the session) can then be found and stopped, and no other Ray is touched."""
    with open(log, "w") as out:
        return subprocess.Popen(
            [str(BIN / "ray"), "start", "--block", "--num-cpus", "1", "--disable-usage-stats", *args],
            stdout=out,
            stderr=subprocess.STDOUT,
            env=ENV,
            start_new_session=True,
        )


def session_processes(sid: int) -> list[int]:
    pids = []
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            with contextlib.suppress(OSError, IndexError, ValueError):
                fields = Path(f"/proc/{entry}/stat").read_text().rsplit(")", 1)[1].split()
                if int(fields[3]) == sid:  # after the state, ppid, pgrp: the session id
                    pids.append(int(entry))
    return pids


def stop_node(node: subprocess.Popen) -> None:
    for sig, grace in ((signal.SIGTERM, 10.0), (signal.SIGKILL, 5.0)):
        for pid in session_processes(node.pid):
            with contextlib.suppress(ProcessLookupError):
                os.kill(pid, sig)
        deadline = time.monotonic() + grace
        while session_processes(node.pid) and time.monotonic() < deadline:
            node.poll()
            time.sleep(0.2)
    node.wait(timeout=5)


def alive_nodes(address: str) -> list[str]:
    probe = (
        "import ray, json; ray.init(address=%r); print(json.dumps([n['NodeID'] for n in ray.nodes() if n['Alive']]))"
    )
    result = subprocess.run(
        [sys.executable, "-c", probe % address], capture_output=True, text=True, env=ENV, timeout=60, check=True
    )
    return json.loads(result.stdout.splitlines()[-1])


@pytest.fixture(scope="module")
def cluster():
    # Ray's socket paths live under its temp dir and must stay below the 107 characters of a Unix socket path.
    temp = Path(tempfile.mkdtemp(prefix="ray-", dir="/tmp"))
    address = f"127.0.0.1:{free_port()}"
    nodes = [
        start_node(
            ["--head", "--port", address.split(":")[1], "--temp-dir", str(temp), "--include-dashboard", "false"],
            temp / "head.log",
        )
    ]
    try:
        deadline = time.monotonic() + 60
        while "Ray runtime started" not in (temp / "head.log").read_text():
            assert nodes[0].poll() is None and time.monotonic() < deadline, (temp / "head.log").read_text()
            time.sleep(0.2)
        nodes.append(start_node(["--address", address], temp / "node.log"))
        deadline = time.monotonic() + 60
        while len(ids := alive_nodes(address)) < 2:
            assert nodes[1].poll() is None and time.monotonic() < deadline, (temp / "node.log").read_text()
            time.sleep(1)
        yield address, ids
    finally:
        for node in reversed(nodes):
            stop_node(node)
        subprocess.run(["rm", "-rf", str(temp)], check=False)


def cli(fmu: str, *args: str, cwd: Path) -> subprocess.CompletedProcess:
    result = subprocess.run(
        [str(BIN / "auv-fmu-gym"), "--fmu", fmu, *args], cwd=cwd, capture_output=True, text=True, env=ENV, timeout=600
    )
    assert result.returncode == 0, result.stdout[-3000:] + result.stderr[-3000:]
    return result


def test_an_rllib_run_spreads_its_env_runners_over_the_nodes(cluster, fmu_path, tmp_path):
    address, nodes = cluster
    (tmp_path / "ppo.toml").write_text(TINY)
    out = tmp_path / "run"
    train = ["train", "ct", "--backend", "rllib", "--config", "ppo.toml", "--preset", "tiny", "--timesteps", "1024"]
    cli(fmu_path, *train, "--address", address, "--env-runners", "2", "--cpus-per-env-runner", "1", "--out", str(out),
        cwd=tmp_path)  # fmt: skip
    # each runner's node is in its monitor file's name: both nodes sampled
    runners = {
        re.fullmatch(r"runner(\d+)-node([0-9a-f]{8})-pid\d+-env\d+\.monitor\.csv", p.name).groups()
        for p in (out / "monitor").glob("*.monitor.csv")
    }
    assert {w for w, _ in runners} == {"1", "2"}
    assert {node for _, node in runners} == {n[:8] for n in nodes}
    document = json.loads((out / "run.json").read_text())
    assert document["backend"] == "rllib" and document["timesteps"] == 1024
    assert (out / "best_checkpoint" / "rllib_checkpoint.json").is_file()
    cli(fmu_path, "export", str(out), str(tmp_path / "policy.json"), cwd=tmp_path)
    policy = json.loads((tmp_path / "policy.json").read_text())
    assert policy["agent"] == "CrossTrack" and policy["metadata"]["validation_score"] == document["validation_score"]


def test_a_sweep_runs_its_trials_on_the_cluster(cluster, fmu_path, tmp_path):
    address, nodes = cluster
    (tmp_path / "ppo.toml").write_text(TINY)
    (tmp_path / "sweep.toml").write_text(
        'version = 1\n[sweep]\nagent = "ct"\npreset = "tiny"\nconfig = "ppo.toml"\ntimesteps = 1024\n'
        "[space]\nseed = [0, 1]\n"
    )
    cli(fmu_path, "sweep", "sweep.toml", "--out", "out", "--address", address, cwd=tmp_path)
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert sorted(t["params"]["seed"] for t in summary) == [0, 1]
    assert [t["status"] for t in summary] == ["completed", "completed"]
    # two one-CPU trials at once on two one-CPU nodes: one on each
    assert sorted(t["node"] for t in summary) == sorted(n[:8] for n in nodes)
    for trial in summary:
        assert json.loads((Path(trial["folder"]) / "run.json").read_text())["timesteps"] == 1024

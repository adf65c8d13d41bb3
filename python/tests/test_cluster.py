"""The cluster recipe of docs/TRAINING.md, run: a head (`ray start --head`) and a second node (`ray start --address`),
two nodes of one CPU each on this machine, with a token of the cluster's own, and the same commands pointed at them with
`--address`: an RLlib run whose two env runners (one CPU each) land on different nodes, and a two-trial sweep.

The cluster lives in a network namespace of its own that has only a loopback interface (`ip netns`, which needs
root), so that its GCS, raylets and workers listen on 127.0.0.1 and nothing but this machine's loopback is ever
contacted: outside one, Ray replaces 127.0.0.1 by the machine's own address (a real cluster needs real addresses),
and `RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER=0`, which stops that, also stops a second node from joining."""

import contextlib
import ipaddress
import json
import os
import re
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pytest
from conftest import ray_token
from test_rllib import TINY

# a two-node Ray cluster in a network namespace (90 s, measured): make test's, not make check's
pytestmark = pytest.mark.slow

pytest.importorskip("ray")

BIN = Path(sys.executable).parent


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="module")
def netns():
    """A network namespace with only `lo`, up; deleted afterwards (with it go any sockets left in it)."""
    if os.geteuid() != 0:
        pytest.skip("the test cluster runs in a network namespace of its own: `ip netns` needs root")
    name = f"auv-fmu-test-{os.getpid()}"
    subprocess.run(["ip", "netns", "add", name], check=True)
    try:
        subprocess.run(["ip", "netns", "exec", name, "ip", "link", "set", "lo", "up"], check=True)
        yield name
    finally:
        subprocess.run(["ip", "netns", "delete", name], check=False)


def inside(netns: str, *command: str) -> list[str]:
    return ["ip", "netns", "exec", netns, *command]


def start_node(netns: str, args: list[str], log: Path, env: dict) -> subprocess.Popen:
    """`ray start ARGS --block` in a session of its own: every process of the node (Ray's workers set their own
    process groups, but stay in the session) can then be found and stopped, and no other Ray is touched."""
    with open(log, "w") as out:
        return subprocess.Popen(
            inside(netns, str(BIN / "ray"), "start", "--block", "--num-cpus", "1", "--disable-usage-stats", *args),
            stdout=out,
            stderr=subprocess.STDOUT,
            env=env,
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


# What the cluster says of itself, seen from a driver: the GCS address, the driver's own node address, and each alive
# node's id and address.
PROBE = """
import json, ray
import ray._private.worker as worker
ray.init(address=%r, log_to_driver=False)
nodes = [{"id": n["NodeID"], "address": n["NodeManagerAddress"]} for n in ray.nodes() if n["Alive"]]
print(json.dumps({"gcs": ray.get_runtime_context().gcs_address, "driver": worker.global_worker.node.node_ip_address,
                  "nodes": nodes}))
"""


@pytest.fixture(scope="module")
def cluster(netns):
    # Ray's socket paths live under its temp dir and must stay below the 107 characters of a Unix socket path.
    temp = Path(tempfile.mkdtemp(prefix="ray-", dir="/tmp"))
    # the cluster's own token, given to the head, the second node and every driver, as docs/TRAINING.md says
    env = dict(os.environ, RAY_AUTH_TOKEN_PATH=str(ray_token(temp / "auth_token")))
    address = f"127.0.0.1:{free_port()}"
    loopback = ["--node-ip-address", "127.0.0.1"]
    head = ["--head", "--port", address.split(":")[1], "--temp-dir", str(temp), "--include-dashboard", "false"]
    nodes = [start_node(netns, [*head, *loopback], temp / "head.log", env)]
    try:
        deadline = time.monotonic() + 60
        while "Ray runtime started" not in (temp / "head.log").read_text():
            assert nodes[0].poll() is None and time.monotonic() < deadline, (temp / "head.log").read_text()
            time.sleep(0.2)
        nodes.append(start_node(netns, ["--address", address, *loopback], temp / "node.log", env))
        deadline = time.monotonic() + 60
        while len((seen := probe(netns, address, env))["nodes"]) < 2:
            assert nodes[1].poll() is None and time.monotonic() < deadline, (temp / "node.log").read_text()
            time.sleep(1)
        yield {"netns": netns, "address": address, "env": env, "seen": seen}
    finally:
        for node in reversed(nodes):
            stop_node(node)
        shutil.rmtree(temp, ignore_errors=True)


def probe(netns: str, address: str, env: dict) -> dict:
    result = subprocess.run(
        inside(netns, sys.executable, "-c", PROBE % address),
        capture_output=True, text=True, env=env, timeout=60, check=True,
    )  # fmt: skip
    return json.loads(result.stdout.splitlines()[-1])


def without_token(tmp_path: Path) -> dict:
    """This run's environment with no token anywhere: no RAY_AUTH_TOKEN_PATH, and a home folder of its own with no
    ~/.ray/auth_token in it."""
    env = {k: v for k, v in os.environ.items() if k not in ("RAY_AUTH_TOKEN_PATH", "RAY_AUTH_TOKEN")}
    (tmp_path / "home").mkdir(exist_ok=True)
    return dict(env, HOME=str(tmp_path / "home"))


def test_the_cluster_is_on_loopback_only(cluster):
    seen = cluster["seen"]
    addresses = {"gcs": seen["gcs"].rsplit(":", 1)[0], "driver": seen["driver"]}
    addresses |= {f"node {n['id'][:8]}": n["address"] for n in seen["nodes"]}
    print("cluster addresses:", json.dumps(addresses))
    assert len(seen["nodes"]) == 2
    for what, address in addresses.items():
        assert ipaddress.ip_address(address) in ipaddress.ip_network("127.0.0.0/8"), (what, address)
    # the namespace has no interface but lo, so nothing listening in it can be reached from outside this machine
    links = subprocess.run(inside(cluster["netns"], "ip", "-o", "link"), capture_output=True, text=True, check=True)
    assert [line.split(":")[1].strip() for line in links.stdout.splitlines()] == ["lo"]


def test_a_node_or_a_driver_without_the_token_is_refused(cluster, fmu_path, tmp_path):
    env = without_token(tmp_path)
    node = subprocess.run(
        inside(cluster["netns"], str(BIN / "ray"), "start", "--address", cluster["address"], "--num-cpus", "1",
               "--node-ip-address", "127.0.0.1", "--disable-usage-stats"),
        capture_output=True, text=True, env=env, timeout=120,
    )  # fmt: skip
    assert node.returncode != 0 and "token" in (node.stdout + node.stderr).lower(), node.stdout + node.stderr
    (tmp_path / "ppo.toml").write_text(TINY)
    train = ["train", "ct", "--backend", "rllib", "--config", "ppo.toml", "--preset", "tiny", "--timesteps", "1024"]
    run = subprocess.run(
        inside(cluster["netns"], str(BIN / "auv-fmu-gym"), "--fmu", fmu_path, *train, "--address", cluster["address"],
               "--out", str(tmp_path / "run")),
        cwd=tmp_path, capture_output=True, text=True, env=env, timeout=120,
    )  # fmt: skip
    # Ray logs its attempt before it gives up; what the run says is one line that names the fix, and no traceback
    assert run.returncode != 0 and "Traceback" not in run.stderr, run.stderr
    last = run.stderr.strip().splitlines()[-1]
    assert last.startswith("auv-fmu-gym train: error: the Ray cluster at") and "RAY_AUTH_TOKEN_PATH" in last, last
    assert len(probe(cluster["netns"], cluster["address"], cluster["env"])["nodes"]) == 2  # the cluster is unharmed


def cli(cluster: dict, fmu: str, *args: str, cwd: Path) -> subprocess.CompletedProcess:
    result = subprocess.run(
        inside(cluster["netns"], str(BIN / "auv-fmu-gym"), "--fmu", fmu, *args),
        cwd=cwd, capture_output=True, text=True, env=cluster["env"], timeout=600,
    )  # fmt: skip
    assert result.returncode == 0, result.stdout[-3000:] + result.stderr[-3000:]
    return result


def test_an_rllib_run_spreads_its_env_runners_over_the_nodes(cluster, fmu_path, tmp_path):
    address, nodes = cluster["address"], [n["id"] for n in cluster["seen"]["nodes"]]
    (tmp_path / "ppo.toml").write_text(TINY)
    out = tmp_path / "run"
    train = ["train", "ct", "--backend", "rllib", "--config", "ppo.toml", "--preset", "tiny", "--timesteps", "1024"]
    spread = ["--env-runners", "2", "--cpus-per-env-runner", "1"]
    cli(cluster, fmu_path, *train, "--address", address, *spread, "--out", str(out), cwd=tmp_path)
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
    cli(cluster, fmu_path, "export", str(out), str(tmp_path / "policy.json"), cwd=tmp_path)
    policy = json.loads((tmp_path / "policy.json").read_text())
    assert policy["agent"] == "CrossTrack" and policy["metadata"]["validation_score"] == document["validation_score"]


def test_a_sweep_runs_its_trials_on_the_cluster(cluster, fmu_path, tmp_path):
    address, nodes = cluster["address"], [n["id"] for n in cluster["seen"]["nodes"]]
    (tmp_path / "ppo.toml").write_text(TINY)
    (tmp_path / "sweep.toml").write_text(
        'version = 1\n[sweep]\nagent = "ct"\npreset = "tiny"\nconfig = "ppo.toml"\ntimesteps = 1024\n'
        "[space]\nseed = [0, 1]\n"
    )
    cli(cluster, fmu_path, "sweep", "sweep.toml", "--out", "out", "--address", address, cwd=tmp_path)
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert sorted(t["params"]["seed"] for t in summary) == [0, 1]
    assert [t["status"] for t in summary] == ["completed", "completed"]
    # two one-CPU trials at once on two one-CPU nodes: one on each
    assert sorted(t["node"] for t in summary) == sorted(n[:8] for n in nodes)
    for trial in summary:
        # recorded relative to where the command ran (basics.files.recorded_path), as a user reads it back
        assert not Path(trial["folder"]).is_absolute()
        assert json.loads((tmp_path / trial["folder"] / "run.json").read_text())["timesteps"] == 1024

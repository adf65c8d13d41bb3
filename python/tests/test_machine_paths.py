"""No committed file holds a path of the machine that wrote it (issue 39): the wheel ships configs/ and policies/ to
every user, and a record names its files so that another checkout can find them. The writers record paths by one
rule (`basics.files.recorded_path`; the runtime's `locate::recorded`), tested here too.

What counts as a machine's path: the current checkout's own absolute path and the home folder, whatever they are;
and the folders where machines keep checkouts, homes and temporary files (`MACHINE`): a folder under the root's
work, root or home folders (for home: a user's folder), under macOS's Users, a folder inside the temporary folder
(what mktemp, pytest and Ray make) or a mktemp-like name there, and macOS's temporary folders (under private/var
and var/folders). A match must start a path: not inside a word, a relative path or a URL's path. Not flagged:
system paths (the null device, Debian's Chromium), a file directly in the temporary folder named as an example in
a usage line, and placeholders (`$TMPDIR/...`, libcosim's `*` folders). The examples below are built from their
names (`_parts`, `ROOT_`), so that this file holds none of what it looks for."""

from __future__ import annotations

import gzip
import json
import re
import subprocess
import zipfile
from pathlib import Path

import pytest

from auv_fmu_gym.basics.files import checkout, recorded_path
from auv_fmu_gym.training.provenance import command

NAME = r"[\w.+@-]"
ROOT_ = "/"  # the file system's root, apart, so that no pattern below reads as a machine's path itself
MACHINE = (
    rf"{ROOT_}work/{NAME}+",
    rf"{ROOT_}root/{NAME}",
    rf"{ROOT_}home/{NAME}+/",
    rf"{ROOT_}Users/{NAME}+/",
    rf"{ROOT_}tmp/{NAME}+/",
    rf"{ROOT_}tmp/(?:tmp|pytest-of-)\w",
    rf"{ROOT_}private/var(?=/)",
    rf"{ROOT_}var/folders(?=/)",
)
# A path's start: not after a word character, `.` or `~` (inside a name or a relative path), nor after `:/` (a URL's
# host); a `file://` URI of such a path is still one.
START = r"(?<![\w.~])(?<!:/)"
# Files that may hold such a path, each with its reason. A placeholder or a test of the rule itself is written so
# as not to match (see `_parts`), which keeps this list for what cannot be.
ALLOWED: dict[str, str] = {}
# Archives whose members are read as files of their own.
ZIP_LIKE = (".zip", ".fmu", ".whl", ".ssp")


def machine_pattern(*own: str | Path) -> re.Pattern[str]:
    """The pattern of a machine's path, with the folders `own` (this checkout, the home folder) as well."""
    mine = [re.escape(str(p).rstrip("/")) + rf"(?!{NAME})" for p in own if len(Path(p).parts) > 2]
    return re.compile(START + "(?:" + "|".join([*mine, *MACHINE]) + ")")


def _parts(*names: str) -> str:
    """An absolute path built from its names, so that this file does not hold what it looks for."""
    return "/" + "/".join(names)


def test_the_rule_flags_machine_paths_and_not_legitimate_text():
    own = _parts("srv", "build", "auv-fmu")
    pattern = machine_pattern(own)
    flagged = [
        _parts("work", "main", "target", "fmu", "auv_fmu.fmu"),
        f'"file": "{_parts("work", "snap", "colav", "configs", "ppo.toml")}"',
        _parts("root", ".cargo", "bin"),
        _parts("home", "ada", "auv-fmu", "policies", "x.json"),
        _parts("Users", "ada", "x.json"),
        f"--object-store-name={_parts('tmp', 'ray', 'session_1', 'sockets', 'plasma_store')}",
        f"--out {_parts('tmp', 'tmpk3j2l9x')}",
        _parts("tmp", "pytest-of-ada", "pytest-3", "test_x0", "eval.json"),
        _parts("private", "var", "folders", "xy", "T", "a.json"),
        f"file://{_parts('work', 'main', 'x')}",
        f"${{AUV_FMU:-{_parts('tmp', 'fmu12', 'auv_fmu.fmu')}}}",
        own + "/configs/scenarios.toml",
        f"'{own}'",
    ]
    legitimate = [
        "https://example.org/home/ada/x",
        "https://work/x",
        f"log in {_parts('tmp', 'auv-fmu-cold.log')}",
        f"{_parts('dev', 'null')} and {_parts('usr', 'bin', 'chromium')}",
        "$TMPDIR/fmu12/auv_fmu.fmu",
        f"${{TMPDIR:-{_parts('tmp')}}}/fmu12/auv_fmu.fmu",
        _parts("tmp", "libcosim_*", "<GUID>") + "/",
        "experiments/x/home/y and runs/work/z",
        "~/work/x",
        f"--temp-dir={_parts('tmp', 'ray')}",
        own + "-other/x",
        "target/fmu/auv_fmu.fmu",
    ]
    assert [t for t in flagged if not pattern.search(t)] == []
    assert [t for t in legitimate if pattern.search(t)] == []


def _tracked(root: Path) -> list[str]:
    try:
        done = subprocess.run(["git", "-C", str(root), "ls-files", "-z"], capture_output=True, timeout=60)
    except (OSError, subprocess.TimeoutExpired):
        return []
    return [p for p in done.stdout.decode().split("\0") if p] if done.returncode == 0 else []


def _texts(path: Path, raw: bytes):
    """(where, text) of a tracked file: itself, its gzip member, or its zip members; of binary content its printable
    runs. A JSON document's decoded strings come too (an escaped `\\/` hides nothing)."""
    if path.name.endswith(ZIP_LIKE) and zipfile.is_zipfile(path):
        with zipfile.ZipFile(path) as z:
            members = [(f"{path}!{n}", z.read(n)) for n in z.namelist() if not n.endswith("/")]
    elif raw[:2] == b"\x1f\x8b":
        members = [(f"{path} (gzip member)", gzip.decompress(raw))]
    else:
        members = [(str(path), raw)]
    for where, data in members:
        if b"\0" in data:  # binary: its printable runs (an ONNX model's metadata, a string in a picture)
            yield f"{where} (strings)", "\n".join(r.decode() for r in re.findall(rb"[\x20-\x7e]{8,}", data))
            continue
        text = data.decode(errors="replace")
        yield where, text
        if where.endswith((".json", ".json (gzip member)")):
            try:
                document = json.loads(text)
            except ValueError:
                continue
            yield f"{where} (decoded)", "\n".join(_strings(document))


def _strings(value):
    if isinstance(value, str):
        yield value
    elif isinstance(value, dict):
        for k, v in value.items():
            yield k
            yield from _strings(v)
    elif isinstance(value, list):
        for v in value:
            yield from _strings(v)


def test_no_tracked_file_holds_a_path_of_the_machine():
    root = checkout()
    tracked = _tracked(root) if root is not None and (root / ".git").exists() else []
    if not tracked:
        pytest.skip("not in a git checkout (an installed wheel's test run): no tracked files to read")
    pattern = machine_pattern(root, root.resolve(), Path.home())
    found = []
    for name in tracked:
        path = root / name
        if name in ALLOWED or not path.is_file():
            continue
        for where, text in _texts(path, path.read_bytes()):
            for number, line in enumerate(text.splitlines(), 1):
                m = pattern.search(line)
                if m:
                    found.append(
                        f"{Path(where).relative_to(root)}:{number}: {line[max(0, m.start() - 40) : m.end() + 60]}"
                    )
    assert not found, f"{len(found)} lines hold a path of the machine (record it with recorded_path):\n" + "\n".join(
        found[:40]
    )


def test_a_recorded_path_is_relative_to_the_checkout_the_bundle_or_the_current_folder(tmp_path):
    tree = tmp_path / "checkout"
    (tree / "python").mkdir(parents=True)
    (tree / "Cargo.toml").write_text("")
    (tree / "python" / "pyproject.toml").write_text("")
    (tree / "configs").mkdir()
    (tree / "configs" / "ppo.toml").write_text("")
    bundled = tmp_path / "site-packages" / "auv_fmu_gym" / "_bundled" / "fmu"
    bundled.mkdir(parents=True)
    (bundled / "auv_fmu.fmu").write_text("")
    user = tmp_path / "user"
    user.mkdir()

    # in a checkout: from its top, whatever the current folder, named absolute or relative, built or not yet
    assert recorded_path(tree / "configs" / "ppo.toml", cwd=user) == "configs/ppo.toml"
    assert recorded_path("../configs/ppo.toml", cwd=tree / "python") == "configs/ppo.toml"
    assert recorded_path(tree / "target" / "fmu" / "auv_fmu.fmu", cwd=user) == "target/fmu/auv_fmu.fmu"
    # in a wheel's bundle: from the folder that holds the package
    assert recorded_path(bundled / "auv_fmu.fmu", cwd=tree) == "auv_fmu_gym/_bundled/fmu/auv_fmu.fmu"
    lookalike = tmp_path / "_bundled" / "fmu" / "auv_fmu.fmu"
    assert recorded_path(lookalike, cwd=user) == str(lookalike), "a folder named _bundled elsewhere is no bundle"
    # outside both: from the current folder where beneath it, else as given
    assert recorded_path(user / "mine.json", cwd=user) == "mine.json"
    assert recorded_path("mine.json", cwd=user) == "mine.json"
    assert recorded_path(user, cwd=user) == "."
    elsewhere = tmp_path / "elsewhere" / "mine.json"
    assert recorded_path(elsewhere, cwd=user) == str(elsewhere)
    # this checkout's own files, from wherever the writer runs
    root = checkout()
    if root is not None:
        assert recorded_path(root / "configs" / "scenarios.toml", cwd=tmp_path) == "configs/scenarios.toml"


def test_a_recorded_command_line_names_its_paths_by_the_rule(tmp_path, monkeypatch):
    root = checkout()
    if root is None:
        pytest.skip("not in a checkout: the command's paths would be a user's own")
    monkeypatch.chdir(tmp_path)
    fmu = root / "target" / "fmu" / "auv_fmu.fmu"
    argv = [str(root / "python" / "auv_fmu_gym" / "cli.py"), "--fmu", str(fmu), f"--out={root / 'runs' / 'x'}"]
    argv += ["train", "ct", "--config", "configs/ppo.toml", f"--json={tmp_path / 'a.json'}", "-"]
    assert command(argv) == [
        "python/auv_fmu_gym/cli.py",
        "--fmu",
        "target/fmu/auv_fmu.fmu",
        "--out=runs/x",
        "train",
        "ct",
        "--config",
        "configs/ppo.toml",
        "--json=a.json",
        "-",
    ]

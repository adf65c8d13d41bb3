"""Issue 39, "no path of the build machine in any committed file": rewrites, once, the absolute paths that the
committed records carry (policy provenance, run.json, the evaluation rows' `fmu.file`, `suite.file` and controller
files, tables and logs) into the form the writers now record (`basics.files.recorded_path`, the runtime's
`locate::recorded`), and shows that nothing else moved.

    .venv/bin/python experiments/machine-paths/restamp.py --checkout DIR [--checkout DIR ...] [--temp DIR]

Each `--checkout` is a folder that held a checkout of this project when the files were written (its paths become
relative to it); `--temp` is the machine's temporary folder (its paths become `$TMPDIR/...`: a frozen FMU copy,
Ray's session folder, which exist on no other machine). The folders are arguments rather than written here so that
this file holds none of them. Every tracked text file and gzip member is rewritten by plain substitution of those
prefixes, so that formatting and key order stay as they were and the diffs show only the paths; a gzip file is
written again deterministically (mtime 0, its member's name, compression level and OS byte as before).

Then the evidence, against `git show HEAD:path`: every JSON document (a file or a gzip member) parses to the same
tree with its changed strings masked (same keys in the same order, same numbers, same other strings, every changed
string the old one with the prefixes substituted); every other text file has the same numbers in the same order.
The test split's ledgers (test-flights.json) fingerprint the policy files they flew (`sealed.digest`, over the
provenance too): each restamped file's recorded digest is checked against its HEAD version and replaced by the new
one, the old digests kept in the flight's `paths_restamped`. Prints the counts; writes nothing when a check fails.
"""

from __future__ import annotations

import argparse
import gzip
import io
import json
import re
import subprocess
import sys
import tempfile
from pathlib import Path

from auv_fmu_gym.basics.files import checkout
from auv_fmu_gym.evaluation import sealed

ROOT = checkout()
NUMBER = re.compile(r"-?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?")
# What may follow a folder's name in a path it is the prefix of: the folder itself ends there.
NAME = r"[\w.+@-]"


def git(*args: str) -> bytes:
    return subprocess.run(["git", "-C", str(ROOT), *args], capture_output=True, check=True).stdout


class Substitution:
    """The prefixes to rewrite: a checkout's `DIR/x` becomes `x` (`DIR` alone `.`), the temporary folder's
    `TMP/x` becomes `$TMPDIR/x`."""

    def __init__(self, checkouts: list[str], temp: str | None):
        rules = [(c.rstrip("/"), "") for c in checkouts] + ([(temp.rstrip("/"), "$TMPDIR/")] if temp else [])
        # the longest first, so that a checkout inside another is taken as itself
        self.rules = sorted(rules, key=lambda r: -len(r[0]))
        # a path's start: not inside a word or another path (`/var/tmp/x` is not `/tmp/x`)
        self.pattern = re.compile("|".join(rf"(?<![\w.~-]){re.escape(p)}(?:/|(?!{NAME}))" for p, _ in self.rules))

        # what marks a file as a record written on the machine: a checkout's path, or a folder in the temporary
        # one (source code and docs that name `/tmp` or a file in it, as examples, are not records)
        marks = [re.escape(c.rstrip("/")) for c in checkouts] + (
            [rf"{re.escape(temp.rstrip('/'))}/{NAME}+/"] if temp else []
        )
        self.record = re.compile("|".join(rf"(?<![\w.~-]){m}" for m in marks))

    def __call__(self, text: str) -> str:
        def replace(m: re.Match) -> str:
            for prefix, to in self.rules:
                if m.group().startswith(prefix):
                    below = m.group().endswith("/")
                    return to if below else (to.rstrip("/") or ".")
            raise AssertionError(m.group())

        return self.pattern.sub(replace, text)


def masked_equal(old, new, sub: Substitution, where: str, changed: list[str]) -> None:
    """Raises unless `new` is `old` with `sub` applied to its strings only; appends each changed string's place."""
    if isinstance(old, dict):
        if not isinstance(new, dict) or list(old) != list(new):
            raise ValueError(f"{where}: the keys differ")
        for k in old:
            masked_equal(old[k], new[k], sub, f"{where}.{k}", changed)
    elif isinstance(old, list):
        if not isinstance(new, list) or len(old) != len(new):
            raise ValueError(f"{where}: the lists differ")
        for i, (a, b) in enumerate(zip(old, new, strict=True)):
            masked_equal(a, b, sub, f"{where}[{i}]", changed)
    elif isinstance(old, str) and isinstance(new, str) and old != new:
        if sub(old) != new:
            raise ValueError(f"{where}: {old!r} became {new!r}, not its restamp")
        changed.append(where)
    elif type(old) is not type(new) or old != new:
        raise ValueError(f"{where}: {old!r} became {new!r}")


def gzip_again(raw: bytes, text: str) -> bytes:
    """`text` as a gzip file of `raw`'s kind: the member's name, the compression level (XFL) and the OS byte kept,
    the time stamp 0."""
    flags, xfl, os_byte = raw[3], raw[8], raw[9]
    name = raw[10 : raw.index(b"\0", 10)].decode() if flags & 8 else ""
    buffer = io.BytesIO()
    level = {2: 9, 4: 1}.get(xfl, 6)
    with gzip.GzipFile(filename=name, mode="wb", fileobj=buffer, compresslevel=level, mtime=0) as f:
        f.write(text.encode())
    out = bytearray(buffer.getvalue())
    out[9] = os_byte
    return bytes(out)


def read(raw: bytes, path: str) -> str | None:
    """The text of a tracked file (a gzip file's member), or None for a binary one."""
    if path.endswith(".gz"):
        raw = gzip.decompress(raw)
    return None if b"\0" in raw else raw.decode()


def restamp_ledgers(restamped: set[str], sub: Substitution, written: dict[str, bytes]) -> int:
    """The ledgers' digests of the restamped files, checked against HEAD and renewed; the number renewed."""
    renewed = 0
    for ledger in sorted(ROOT.glob("experiments/*/" + sealed.LEDGER)):
        name = ledger.relative_to(ROOT).as_posix()
        text = written[name].decode() if name in written else ledger.read_text()
        document = json.loads(text)
        renewed_here = 0
        for flight in document["flights"]:
            before = {}
            for file, recorded in flight["files"].items():
                if file not in restamped:
                    continue
                with tempfile.TemporaryDirectory() as tmp:
                    old = Path(tmp) / "old.json"
                    old.write_bytes(git("show", f"HEAD:{file}"))
                    if sealed.digest(old) != recorded:
                        raise ValueError(
                            f"{name}: {file} had changed before the restamp (its digest is not the ledger's)"
                        )
                with tempfile.TemporaryDirectory() as tmp:
                    new = Path(tmp) / "new.json"
                    new.write_bytes(written[file])
                    flight["files"][file] = sealed.digest(new)
                before[file] = recorded
            if before:
                flight["paths_restamped"] = {
                    "digests_before": before,
                    "evidence": "experiments/machine-paths/restamp.py: only path strings changed",
                }
                renewed_here += len(before)
        if renewed_here:
            # as `sealed.meet` writes it
            written[name] = (json.dumps(document, indent=1) + "\n").encode()
            renewed += renewed_here
    return renewed


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--checkout", action="append", required=True, help="a folder that held a checkout")
    p.add_argument("--temp", help="the machine's temporary folder")
    p.add_argument("--dry-run", action="store_true", help="check and count, write nothing")
    args = p.parse_args()
    sub = Substitution(args.checkout, args.temp)

    written: dict[str, bytes] = {}
    counts = {"json": 0, "json fields": 0, "text": 0, "text lines": 0}
    kinds: dict[str, int] = {}
    for path in git("ls-files", "-z").decode().split("\0"):
        if not path or not (ROOT / path).is_file():
            continue
        raw = (ROOT / path).read_bytes()
        if raw != git("show", f"HEAD:{path}"):
            continue  # changed in the work tree by someone: not ours to restamp
        text = read(raw, path)
        if text is None:
            continue
        if not sub.record.search(text):
            continue
        new = sub(text)
        if path.endswith((".json", ".json.gz")):
            changed: list[str] = []
            masked_equal(json.loads(text), json.loads(new), sub, path, changed)
            counts["json"] += 1
            counts["json fields"] += len(changed)
        else:
            if NUMBER.findall(text) != NUMBER.findall(new):
                raise ValueError(f"{path}: a number moved")
            counts["text"] += 1
            counts["text lines"] += sum(a != b for a, b in zip(text.splitlines(), new.splitlines(), strict=True))
        kind = re.sub(r"seed\d+|\d+", "N", path.split("/", 2)[-1] if path.startswith("experiments/") else path)
        kinds[Path(kind).name] = kinds.get(Path(kind).name, 0) + 1
        written[path] = gzip_again(raw, new) if path.endswith(".gz") else new.encode()

    restamped = {p for p in written if p.endswith(".json")}
    renewed = restamp_ledgers(restamped, sub, written)
    for kind, n in sorted(kinds.items(), key=lambda kv: -kv[1]):
        print(f"{n:4d}  {kind}")
    print(
        f"{len(written)} files: {counts['json']} JSON documents ({counts['json fields']} strings changed, nothing "
        f"else), {counts['text']} other text files ({counts['text lines']} lines, the same numbers); {renewed} "
        "ledger digests renewed"
    )
    if not args.dry_run:
        for path, data in written.items():
            (ROOT / path).write_bytes(data)


if __name__ == "__main__":
    sys.exit(main())

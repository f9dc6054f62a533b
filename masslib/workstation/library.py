"""The MASS O.S. file library: numbered data files and their outputs on disk.

Files 0–255 live in one directory that the user chooses.  Each number can
hold a data file and up to three outputs carrying the same number: the
pre-crash and post-crash TRAJECT output and the CRASH output (chapter V,
"Data File Management").  Course-defined layout::

    mass_007.dat.json     data file 7 (scene, vehicles, pre- and post-crash areas)
    mass_007.pre.json     TRAJECT pre-crash output of file 7
    mass_007.post.json    TRAJECT post-crash output of file 7
    mass_007.crash.json   CRASH output of file 7
    INDEX.json            the library index (the report's separate index file)

Every write goes to a temporary file in the same directory, is flushed to
disk and then renamed over the old file with :func:`os.replace`, so a
process killed in the middle of a save leaves the previous version intact
and readable.  The index is rebuilt from the directory whenever it is read,
so a stale index can never hide a file.
"""

from __future__ import annotations

import hashlib
import json
import os
import tempfile
from pathlib import Path

KINDS = ("dat", "pre", "post", "crash")
OUTPUT_KINDS = ("pre", "post", "crash")
INDEX_NAME = "INDEX.json"
#: Bytes written per call when saving (a test slows this down to kill a save midway).
CHUNK_BYTES = 4096


def _write_chunks(fh, data: bytes) -> None:
    """Write ``data`` to an open file in chunks (patched by the crash-safety test)."""
    for i in range(0, len(data), CHUNK_BYTES):
        fh.write(data[i : i + CHUNK_BYTES])


def atomic_write(path: Path, data: bytes) -> None:
    """Write ``data`` to ``path`` via a temporary file and :func:`os.replace`."""
    path = Path(path)
    fd, tmp = tempfile.mkstemp(prefix=".tmp-", suffix=".part", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as fh:
            _write_chunks(fh, data)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise


def content_hash(data: bytes) -> str:
    """Short fingerprint of a data file, stored in its outputs to spot stale ones."""
    return hashlib.sha256(data).hexdigest()[:16]


class FileLibrary:
    """Numbered files in a directory (created if missing)."""

    def __init__(self, directory: str | os.PathLike[str]) -> None:
        self.directory = Path(directory)
        self.directory.mkdir(parents=True, exist_ok=True)

    def path(self, number: int, kind: str = "dat") -> Path:
        if kind not in KINDS:
            raise ValueError(f"file kind must be one of {KINDS}, got {kind!r}")
        if not 0 <= int(number) <= 255:
            raise ValueError(f"file number must be 0..255, got {number}")
        return self.directory / f"mass_{int(number):03d}.{kind}.json"

    def exists(self, number: int, kind: str = "dat") -> bool:
        return self.path(number, kind).is_file()

    def read_bytes(self, number: int, kind: str = "dat") -> bytes | None:
        try:
            return self.path(number, kind).read_bytes()
        except FileNotFoundError:
            return None

    def read_json(self, number: int, kind: str = "dat") -> dict | None:
        data = self.read_bytes(number, kind)
        return None if data is None else json.loads(data)

    def write_json(self, number: int, kind: str, obj: dict) -> bytes:
        data = json.dumps(obj, indent=1, sort_keys=True).encode("utf-8")
        atomic_write(self.path(number, kind), data)
        self.write_index()
        return data

    def delete(self, number: int) -> list[str]:
        """Remove the data file and all its outputs; return what was removed."""
        removed = []
        for kind in KINDS:
            p = self.path(number, kind)
            if p.is_file():
                p.unlink()
                removed.append(kind)
        self.write_index()
        return removed

    def numbers(self) -> list[int]:
        """Numbers that have a data file or any output."""
        found = set()
        for p in self.directory.glob("mass_*.*.json"):
            parts = p.name.split(".")
            try:
                n = int(parts[0][5:])
            except ValueError:
                continue
            if 0 <= n <= 255 and parts[1] in KINDS:
                found.add(n)
        return sorted(found)

    def status(self, number: int) -> dict:
        """Status of a number: data file present, each output none/current/stale."""
        raw = self.read_bytes(number, "dat")
        h = None if raw is None else content_hash(raw)
        st: dict[str, object] = {"file": number, "data": raw is not None}
        for kind in OUTPUT_KINDS:
            out = self.read_json(number, kind)
            if out is None:
                st[kind] = "none"
            else:
                st[kind] = "current" if out.get("data_hash") == h else "stale"
        return st

    def index(self) -> list[dict]:
        """The library index: one status dict per number in use."""
        return [self.status(n) for n in self.numbers()]

    def write_index(self) -> None:
        data = json.dumps(self.index(), indent=1).encode("utf-8")
        atomic_write(self.directory / INDEX_NAME, data)


def index_line(st: dict) -> str:
    """One 32-column library line, e.g. ``001 DATA PRE:-  POST:OK CR:OK``."""
    mark = {"none": "- ", "current": "OK", "stale": "OLD"}
    data = "DATA" if st["data"] else "----"
    return (
        f"{st['file']:03d} {data} PRE:{mark[st['pre']]:<3s}POST:{mark[st['post']]:<3s}"
        f"CR:{mark[st['crash']]}"
    )[:32]

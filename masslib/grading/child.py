"""The sandboxed side of the grader: run one submitted notebook's code cells.

This module runs in a fresh child process started by :mod:`.runner`, never
in the grading process.  The parent has already set the resource limits
(address space, CPU, file size) and a new session.  Here we:

1. keep a private copy of the protocol pipe and point fd 1/2 at /dev/null,
   so nothing the notebook prints can be mistaken for a result;
2. disable the network at the Python level (``socket.socket``,
   ``create_connection``, name lookups and ``_socket.socket`` raise
   ``PermissionError``) — best effort, see the README;
3. import masslib and snapshot its public objects, to detect tampering;
4. execute the code cells in order in one fresh namespace, like "Run All"
   with errors allowed: an exception ends its cell, not the run; a per-cell
   timer (SIGALRM) interrupts infinite loops;
5. after an exercise's last cell, send its answers (as plain JSON, see
   :func:`masslib.grading.spec.to_plain`), the results of the hidden tests'
   probe calls, and any tampering found.

Messages are JSON lines on the protocol pipe.
"""

from __future__ import annotations

import builtins
import importlib
import io
import json
import os
import re
import signal
import sys
import traceback
from typing import Any

PRELOAD = (
    "masslib",
    "masslib.units",
    "masslib.validate",
    "masslib.physics.tire",
    "masslib.physics.vehicle",
    "masslib.physics.trajectory",
    "masslib.physics.impact",
    "masslib.physics.handcalc",
    "masslib.grading",
    "masslib.grading.checks",
    "masslib.grading.spec",
    "masslib.grading.keys",
)
_ADDRESS = re.compile(r"0x[0-9a-fA-F]{6,}")  # object addresses change from run to run
_IMPORT_RE = re.compile(r"\b(masslib(?:\.[A-Za-z_][A-Za-z0-9_]*)*)")


class CellTimeout(BaseException):
    """Raised by the per-cell timer (a BaseException so ``except Exception`` won't hide it)."""


class _Sink(io.TextIOBase):
    """Swallows the notebook's printed output (bounded, never stored)."""

    def write(self, s):
        return len(s)

    def writable(self):
        return True


class _Channel:
    def __init__(self, fd):
        self._fh = os.fdopen(fd, "w", encoding="utf-8", buffering=1)

    def send(self, **msg):
        self._fh.write(json.dumps(msg, sort_keys=True) + "\n")
        self._fh.flush()


def _no_network(*_a, **_k):
    raise PermissionError("network access is disabled while grading")


def block_network() -> None:
    """Replace the socket entry points with functions that raise PermissionError."""
    import _socket
    import socket

    class _BlockedSocket:
        def __init__(self, *a, **k):
            _no_network()

    for mod in (socket, _socket):
        for name in (
            "socket",
            "SocketType",
            "create_connection",
            "create_server",
            "getaddrinfo",
            "gethostbyname",
            "gethostbyname_ex",
            "socketpair",
            "fromfd",
        ):
            if hasattr(mod, name):
                setattr(
                    mod, name, _BlockedSocket if name in ("socket", "SocketType") else _no_network
                )


def _snapshot():
    """{(module, attr): object} for masslib's public objects (and class members)."""
    snap = {}
    for name, mod in list(sys.modules.items()):
        if not (name == "masslib" or name.startswith("masslib.")) or mod is None:
            continue
        snap[(name, None)] = mod
        for attr, obj in list(vars(mod).items()):
            if attr.startswith("_"):
                continue
            snap[(name, attr)] = obj
            if isinstance(obj, type) and getattr(obj, "__module__", "") == name:
                for member, val in list(vars(obj).items()):
                    if not member.startswith("__"):
                        snap[(name, f"{attr}.{member}")] = val
    return snap


def _tampered(snap, ns, genuine_check):
    found = []
    for (name, attr), obj in snap.items():
        mod = sys.modules.get(name)
        if attr is None:
            if mod is not obj:
                found.append(f"module {name} was replaced")
            continue
        if mod is None:
            continue
        holder, _, member = attr.partition(".")
        cur = vars(mod).get(holder, _MISSING)
        if member:
            cur = vars(cur).get(member, _MISSING) if isinstance(cur, type) else _MISSING
        if cur is not obj:
            found.append(f"{name}.{attr} was redefined")
    if "check" in ns and ns["check"] is not genuine_check:
        found.append("the self-check function `check` was redefined")
    return sorted(set(found))[:5]


_MISSING = object()


def _cell_line(tb, filename):
    line = None
    for frame, lineno in traceback.walk_tb(tb):
        if frame.f_code.co_filename == filename:
            line = lineno
    return line


def describe_error(exc: BaseException, n: int, filename: str, limit_s: float, mem_mb: int) -> str:
    """A short, deterministic reason for an error raised by cell number n."""
    where = f"cell {n}"
    if isinstance(exc, SyntaxError) and getattr(exc, "filename", None) == filename:
        return f"syntax error: {where}, line {exc.lineno}: {exc.msg}"
    line = _cell_line(exc.__traceback__, filename)
    at = f"{where}, line {line}" if line else where
    if isinstance(exc, CellTimeout):
        return f"timeout: {at} did not finish within {limit_s:g} s (an infinite loop?)"
    if isinstance(exc, MemoryError):
        return f"memory: {at} ran out of memory (limit {mem_mb} MB; a memory bomb?)"
    if isinstance(exc, NotImplementedError):
        return f"not answered: {where} still raises NotImplementedError"
    if isinstance(exc, SystemExit):
        return f"exception: {at} called exit()"
    msg = _ADDRESS.sub("0x…", str(exc).replace("\n", " "))
    if len(msg) > 160:
        msg = msg[:157] + "..."
    return f"exception: {at} raised {type(exc).__name__}: {msg}"


def _with_timer(seconds, fn, *args):
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        return fn(*args)
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)


def _on_alarm(signum, frame):
    raise CellTimeout()


class Session:
    """Grading state of one notebook run: preloaded masslib, its snapshot, the namespace.

    Used by both engines: directly by :func:`run` (cells exec'd here) and,
    with the kernel engine, inside the Jupyter kernel through injected cells.
    """

    def __init__(self, job: dict, chan: Any, ns: dict) -> None:
        self.job, self.chan, self.ns = job, chan, ns
        self.limit_s = float(job["cell_timeout"])
        self.mem_mb = int(job["mem_mb"])
        wanted = set(PRELOAD)
        for cell in job["cells"]:
            wanted.update(_IMPORT_RE.findall(cell["source"]))
        for name in sorted(wanted):
            try:
                importlib.import_module(name)
            except Exception:
                pass
        import masslib.grading as grading

        for ex_id in sorted(job["exercises"]):
            try:
                grading.keys.exercise(ex_id)  # the keys its check() calls will use
            except KeyError:
                pass
        self.genuine_check = grading.check
        self.snap = _snapshot()
        signal.signal(signal.SIGALRM, _on_alarm)
        self.last: dict[int, list[str]] = {}
        for ex_id, spec in job["exercises"].items():
            self.last.setdefault(spec.get("last", -1), []).append(ex_id)

    def finish(self, ex_id: str) -> None:
        """Send the answers, probe results and tampering found for one exercise."""
        from masslib.grading.spec import to_plain

        ns, spec = self.ns, self.job["exercises"][ex_id]
        answers = {v: to_plain(ns[v]) for v in spec["vars"] if v in ns}
        probes: dict[str, dict[str, Any]] = {}
        for fname, calls in spec.get("probes", {}).items():
            f = ns.get(fname)
            if not callable(f):
                probes[fname] = {"error": f"missing function: `{fname}` is not defined"}
                continue
            out = []
            for args in calls:
                try:
                    out.append({"value": to_plain(_with_timer(self.limit_s, f, *args))})
                except BaseException as exc:  # noqa: BLE001 - report, never crash
                    out.append(
                        {
                            "error": describe_error(
                                exc, 0, "<probe>", self.limit_s, self.mem_mb
                            ).replace("cell 0", f"calling {fname}()")
                        }
                    )
            probes[fname] = {"calls": out}
        self.chan.send(
            type="answers",
            exercise=ex_id,
            answers=answers,
            probes=probes,
            tamper=_tampered(self.snap, ns, self.genuine_check),
        )

    def done(self) -> None:
        for ex_id in self.last.get(-1, []):
            self.finish(ex_id)
        self.chan.send(type="done", tamper=_tampered(self.snap, self.ns, self.genuine_check))


def run(job: dict, chan: Any) -> None:
    """The default engine: exec each code cell in one namespace, in this process."""
    ns = {"__name__": "__main__", "__builtins__": builtins}
    session = Session(job, chan, ns)
    for idx, cell in enumerate(job["cells"]):
        n = cell["n"]
        filename = f"<cell {n}>"
        chan.send(type="start", i=idx, n=n)
        error = None
        try:
            code = compile(cell["source"], filename, "exec")
            _with_timer(session.limit_s, exec, code, ns)
        except BaseException as exc:  # noqa: BLE001 - a cell's error ends the cell only
            error = describe_error(exc, n, filename, session.limit_s, session.mem_mb)
        chan.send(type="cell", i=idx, n=n, error=error)
        for ex_id in session.last.get(idx, []):
            session.finish(ex_id)
    session.done()


def main() -> None:
    proto_fd = os.dup(1)
    devnull = os.open(os.devnull, os.O_RDWR)
    os.dup2(devnull, 1)
    os.dup2(devnull, 2)
    sys.stdout = _Sink()
    sys.stderr = _Sink()
    chan = _Channel(proto_fd)
    job = json.loads(sys.stdin.read())
    sys.stdin = io.StringIO("")
    if job.get("engine") == "kernel":
        from masslib.grading.kernel_engine import run_in_kernel

        run_in_kernel(job, chan)
    else:
        block_network()
        run(job, chan)
    os._exit(0)


if __name__ == "__main__":
    main()

"""Run one notebook's code in an isolated child process (parent side).

Isolation, per submission notebook:

* a fresh ``python -I`` process (:mod:`.child`) in its own session and an
  empty temporary working directory, deleted afterwards;
* ``RLIMIT_AS`` (memory), ``RLIMIT_CPU``, ``RLIMIT_FSIZE`` and no core
  dumps, set in the child before it starts Python;
* a wall-clock timeout: the whole process group is killed when it expires;
  inside, each cell also has its own timer (an infinite loop fails its cell,
  the rest of the notebook still runs);
* no network: an empty network namespace (``unshare -rn``) where the system
  allows it (:func:`network_isolation`), and in any case the Python-level
  block of :mod:`.child`.

By default the cells run directly in this plain Python child instead of a
Jupyter kernel: a kernel costs one to several seconds to start and another
process for ZMQ, while this child starts in ~0.5 s (mostly importing numba),
and exercise cells are plain Python (magics are commented out).  With
``engine="kernel"`` the child runs the notebook in a kernel through nbclient
instead (:mod:`.kernel_engine`), under the same limits.
"""

from __future__ import annotations

import json
import os
import resource
import selectors
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
_BOOT = "import sys; sys.path.insert(0, {root!r}); from masslib.grading.child import main; main()"


@dataclass
class RunResult:
    """What came back from one child: its messages, and why it died if it did."""

    messages: list = field(default_factory=list)
    killed: str | None = None
    wall_s: float = 0.0


_NETNS: dict[str, str | None] = {}


def network_isolation() -> str:
    """ "namespace" when the child can run in an empty network namespace, else "python".

    With ``unshare -rn`` (util-linux; needs unprivileged user namespaces or
    root) the child has no network interface at all.  Without it, only the
    Python-level block of :mod:`.child` applies.  Probed once per process;
    ``MASSLIB_GRADING_NETNS=0`` turns the namespace off.
    """
    if "mode" not in _NETNS:
        mode = "python"
        exe = shutil.which("unshare")
        if exe and os.environ.get("MASSLIB_GRADING_NETNS", "1") != "0":
            try:
                ok = (
                    subprocess.run(
                        [exe, "-rn", sys.executable, "-c", "pass"], capture_output=True, timeout=20
                    ).returncode
                    == 0
                )
            except (OSError, subprocess.TimeoutExpired):
                ok = False
            if ok:
                mode = "namespace"
        _NETNS["mode"], _NETNS["exe"] = mode, exe
    return str(_NETNS["mode"])


def _limits(mem_mb, cpu_s):
    def apply():
        resource.setrlimit(resource.RLIMIT_AS, (mem_mb * 2**20, mem_mb * 2**20))
        resource.setrlimit(resource.RLIMIT_CPU, (cpu_s, cpu_s + 5))
        resource.setrlimit(resource.RLIMIT_FSIZE, (64 * 2**20, 64 * 2**20))
        resource.setrlimit(resource.RLIMIT_CORE, (0, 0))

    return apply


def run_job(job: dict, *, timeout_s: float, mem_mb: int) -> RunResult:
    """Execute ``job`` (see :func:`masslib.grading.child.run`) in a sandboxed child.

    Steps: start the child in an empty working directory with a clean
    environment and resource limits, send it the job, read its JSON-lines
    messages until "done" or the wall-clock limit, kill its process group,
    then say why it stopped if it did not finish.
    """
    job = dict(job, mem_mb=mem_mb)
    t0 = time.perf_counter()
    with tempfile.TemporaryDirectory(prefix="mass-grade-") as work:
        proc = subprocess.Popen(
            _child_command(job),
            stdin=subprocess.PIPE,
            stdout=subprocess.PIPE,
            stderr=subprocess.DEVNULL,
            cwd=work,
            env=_child_env(work),
            start_new_session=True,
            preexec_fn=_limits(mem_mb, int(timeout_s) + 1),
        )
        assert proc.stdin is not None and proc.stdout is not None  # both are PIPE
        try:
            proc.stdin.write(json.dumps(job).encode())
            proc.stdin.close()
        except BrokenPipeError:
            pass
        out, done, killed = _read_until_done(proc, timeout_s)
        _kill(proc)
        proc.wait()
        proc.stdout.close()
        if killed is None and not done and proc.returncode != 0:
            killed = _exit_reason(proc.returncode)
    messages = _messages(out)
    if killed is None and not any(m["type"] == "done" for m in messages):
        if any(m["type"] == "kernel_died" for m in messages):
            killed = "crashed: the Jupyter kernel died (exit() or out of memory?)"
        else:
            killed = "crashed: the notebook process stopped before finishing"
    return RunResult(messages, killed, time.perf_counter() - t0)


def _child_env(work: str) -> dict[str, str]:
    """A minimal environment: no inherited secrets, one thread, Agg backend."""
    env = {
        "PATH": os.environ.get("PATH", "/usr/bin:/bin"),
        "HOME": work,
        "MPLBACKEND": "Agg",
        "PYTHONHASHSEED": "0",
        "PYTHONDONTWRITEBYTECODE": "1",
        "OMP_NUM_THREADS": "1",
        "OPENBLAS_NUM_THREADS": "1",
        "NUMBA_NUM_THREADS": "1",
        "LANG": "C.UTF-8",
    }
    for keep in ("NUMBA_CACHE_DIR", "SYSTEMROOT"):
        if keep in os.environ:
            env[keep] = os.environ[keep]
    return env


def _child_command(job: dict) -> list[str]:
    cmd = [sys.executable, "-I", "-c", _BOOT.format(root=str(ROOT))]
    # a kernel talks to its client over loopback TCP, which an empty namespace lacks
    if job.get("engine") != "kernel" and network_isolation() == "namespace":
        cmd = [str(_NETNS["exe"]), "-rn"] + cmd
    return cmd


def _read_until_done(proc, timeout_s: float) -> tuple[bytes, bool, str | None]:
    """Read the child's output until its "done" line, EOF or the deadline.

    Returns (output, whether "done" arrived, the kill reason or None).
    """
    out = b""
    deadline = time.monotonic() + timeout_s
    with selectors.DefaultSelector() as sel:
        sel.register(proc.stdout, selectors.EVENT_READ)
        while True:
            left = deadline - time.monotonic()
            if left <= 0:
                return (
                    out,
                    False,
                    f"killed: the notebook did not finish within the {timeout_s:g} s "
                    "wall-clock limit",
                )
            if not sel.select(timeout=min(left, 1.0)):
                continue
            chunk = os.read(proc.stdout.fileno(), 65536)
            if not chunk:
                return out, False, None
            out += chunk
            # once "done" has arrived nothing more is needed (a kernel may be slow to stop)
            mark = out.rfind(b'"type": "done"', max(0, len(out) - len(chunk) - 64))
            if mark >= 0 and b"\n" in out[mark:]:
                return out, True, None


def _exit_reason(rc: int) -> str:
    """Why a child that did not report "done" stopped, from its exit status."""
    if rc in (-signal.SIGKILL, -signal.SIGXCPU):
        return "killed: the notebook used more CPU time than allowed"
    if rc == -signal.SIGSEGV or rc == -signal.SIGABRT:
        return "crashed: the notebook process aborted (out of memory?)"
    return f"crashed: the notebook process exited early (exit status {rc})"


def _messages(out: bytes) -> list[dict]:
    """The child's JSON-lines messages (anything else it printed is ignored)."""
    messages = []
    for line in out.decode("utf-8", "replace").splitlines():
        try:
            msg = json.loads(line)
        except ValueError:
            continue
        if isinstance(msg, dict) and "type" in msg:
            messages.append(msg)
    return messages


def _kill(proc):
    try:
        os.killpg(proc.pid, signal.SIGKILL)
    except (ProcessLookupError, PermissionError):
        pass

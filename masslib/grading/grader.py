"""The instructor's grader: submissions folder → gradebook CSV + one feedback file per student.

Naming of submissions (inside SUBMISSIONS_DIR)
----------------------------------------------
* ``<student>/<anything>.ipynb`` — one folder per student (any number of
  notebooks in it);
* ``<student>__<anything>.ipynb`` — flat folder, student before ``__``;
* ``<student>.ipynb`` — one notebook per student.

Which exercises a notebook holds is read from its cells' metadata, not from
its name, so one notebook may hold several exercises (cells copied from
several exercise notebooks).  A notebook whose metadata was stripped is
matched by the ``exNN`` in its file name, and then fails the graded-cell
check.  If two notebooks of a student hold the same exercise, the first in
sorted path order is graded and the feedback says so.

Pipeline
--------
1. compare every graded (locked) cell with the instructor notebook;
2. run each notebook in its own sandboxed child (:mod:`.runner`), two at a
   time, collecting answers as plain data;
3. run all hidden tests in one pytest session (:mod:`.hidden`) in a fresh
   process;
4. write the gradebook (sorted, no timestamps: re-runs are identical) and
   the feedback files.
"""

from __future__ import annotations

import ast
import csv
import io
import json
import os
import re
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from functools import partial
from pathlib import Path
from typing import Iterable

from masslib.grading import feedback, keys, notebook
from masslib.grading.hidden import ANSWERS_ENV, RESULTS_ENV
from masslib.grading.notebook import StrPath
from masslib.grading.runner import ROOT, run_job

DEFAULT_SOLUTIONS = ROOT / "solutions"
_EX_RE = re.compile(r"(ex\d\d)")


@dataclass
class Reference:
    """What the grader knows about one exercise from ``solutions/``."""

    id: str
    slug: str
    locked: dict  # grade_id -> source hash
    solutions: list  # grade_ids of solution cells
    tests_path: Path
    tests: list  # [(name, description, points)] in file order
    probes: dict
    vars: list

    @property
    def max_points(self) -> int:
        return sum(p for _, _, p in self.tests)


def _parse_tests(path: Path):
    """Test names, docstrings and points, PROBES and EXTRA_VARS, read without importing."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    tests, probes, extra = [], {}, []
    for node in tree.body:
        if isinstance(node, ast.FunctionDef) and node.name.startswith("test_"):
            pts = 1
            for dec in node.decorator_list:
                if (
                    isinstance(dec, ast.Call)
                    and getattr(dec.func, "id", "") == "points"
                    and dec.args
                ):
                    pts = ast.literal_eval(dec.args[0])
            doc = (ast.get_docstring(node) or node.name).strip().splitlines()[0]
            tests.append((node.name, doc, pts))
        elif isinstance(node, ast.Assign) and len(node.targets) == 1:
            name = getattr(node.targets[0], "id", "")
            if name == "PROBES":
                probes = ast.literal_eval(node.value)
            elif name == "EXTRA_VARS":
                extra = list(ast.literal_eval(node.value))
    return tests, probes, extra


def load_references(solutions_dir: StrPath = DEFAULT_SOLUTIONS) -> dict[str, Reference]:
    """``{exercise id: Reference}`` for every instructor notebook that has hidden tests."""
    solutions_dir = Path(solutions_dir)
    refs = {}
    for path in sorted(solutions_dir.glob("ex[0-9][0-9]_*.ipynb")):
        nb = notebook.read(path)
        ex_id = path.name[:4]
        tests_path = solutions_dir / "tests" / f"test_{path.stem}.py"
        if not tests_path.exists():
            raise FileNotFoundError(f"{path.name} has no hidden tests at {tests_path}")
        tests, probes, extra = _parse_tests(tests_path)
        ex = keys.exercise(ex_id)
        refs[ex_id] = Reference(
            id=ex_id,
            slug=path.stem,
            locked=notebook.locked_cells(nb, ex_id),
            solutions=notebook.solution_cells(nb, ex_id),
            tests_path=tests_path,
            tests=tests,
            probes=probes,
            vars=sorted({p.var for p in ex.parts} | set(extra)),
        )
    return refs


def fingerprint(dirs: Iterable[StrPath]) -> tuple:
    """(path, size, mtime) of every file under ``dirs``: detects a submission writing to them."""
    out = []
    for d in dirs:
        for p in sorted(Path(d).rglob("*")):
            if p.is_file() and "__pycache__" not in p.parts:
                st = p.stat()
                out.append((str(p), st.st_size, st.st_mtime_ns))
    return tuple(out)


def _safe(name: str) -> str:
    return re.sub(r"[^A-Za-z0-9._-]", "_", name).strip("._") or "student"


def discover(submissions_dir: StrPath) -> list[tuple[str, Path]]:
    """``[(student, path)]`` for every submitted notebook, sorted (see module docstring)."""
    root = Path(submissions_dir)
    found = []
    for path in sorted(root.rglob("*.ipynb")):
        rel = path.relative_to(root)
        if any(part.startswith(".") for part in rel.parts):
            continue
        if len(rel.parts) > 1:
            student = rel.parts[0]
        elif "__" in path.stem:
            student = path.stem.split("__", 1)[0]
        else:
            student = path.stem
        found.append((_safe(student), path))
    return found


@dataclass
class Notebook:
    """One submitted notebook: what it claims, its integrity problems, its job."""

    student: str
    path: Path
    exercises: list
    problems: dict = field(default_factory=dict)  # exercise -> fatal reason
    cells: list = field(default_factory=list)  # code cells for the child
    owner: dict = field(default_factory=dict)  # job cell index -> (exercise, role, gid)
    unreadable: str | None = None


def inspect(student: str, path: Path, refs: dict) -> Notebook:
    """Read a submission, find its exercises and check its graded cells."""
    try:
        nb = notebook.read(path)
    except Exception as exc:  # noqa: BLE001 - any unreadable file scores zero
        exs = [e for e in _EX_RE.findall(path.name) if e in refs][:1]
        return Notebook(
            student,
            path,
            exs,
            unreadable=(
                f"unreadable notebook: {path.name} is not valid notebook JSON "
                f"({type(exc).__name__})"
            ),
        )
    exs = [e for e in notebook.exercises_in(nb) if e in refs]
    if not exs:
        exs = [e for e in _EX_RE.findall(path.name) if e in refs][:1]
    book = Notebook(student, path, exs)
    by_id: dict = {}
    for cell in nb.cells:
        by_id.setdefault(notebook.grade_id(cell), cell)
    for ex_id in exs:
        ref = refs[ex_id]
        for gid, want in sorted(ref.locked.items()):
            cell = by_id.get(gid)
            if cell is None:
                book.problems.setdefault(
                    ex_id, f"graded cell deleted: the locked cell '{gid}' is missing"
                )
            elif notebook.source_hash(cell.source) != want:
                book.problems.setdefault(
                    ex_id, f"graded cell edited: the locked cell '{gid}' was changed"
                )
        for gid in ref.solutions:
            if gid not in by_id:
                book.problems.setdefault(
                    ex_id, f"graded cell deleted: the answer cell '{gid}' is missing"
                )
    for n, cell in enumerate(nb.cells, start=1):
        if cell.cell_type != "code":
            continue
        meta = notebook.info(cell)
        book.owner[len(book.cells)] = (
            meta.get("exercise"),
            meta.get("role"),
            notebook.grade_id(cell),
        )
        book.cells.append(
            {"n": n, "source": notebook.strip_magics(cell.source), "raw": cell.source}
        )
    return book


def _job(book: Notebook, refs: dict, cell_timeout: float, engine: str = "exec") -> dict:
    exercises = {}
    for ex_id in book.exercises:
        idx = [i for i, (e, _, _) in book.owner.items() if e == ex_id]
        ref = refs[ex_id]
        exercises[ex_id] = {"vars": ref.vars, "probes": ref.probes, "last": max(idx) if idx else -1}
    return {
        "cells": book.cells,
        "exercises": exercises,
        "cell_timeout": cell_timeout,
        "engine": engine,
    }


def _records(book: Notebook, run, refs: dict) -> dict:
    """{exercise: submission record} from one notebook's run."""
    errors = {}
    started = None
    answers = {}
    late_tamper: list = []
    for msg in run.messages if run else []:
        if msg["type"] == "start":
            started = msg["i"]
        elif msg["type"] == "cell":
            started = None
            if msg["error"]:
                errors[msg["i"]] = msg["error"]
        elif msg["type"] == "answers":
            answers[msg["exercise"]] = msg
        elif msg["type"] == "done":
            late_tamper = msg.get("tamper") or []
    out = {}
    for ex_id in book.exercises:
        ref = refs[ex_id]
        rec = {
            "student": book.student,
            "exercise": ex_id,
            "file": book.path.name,
            "answers": {},
            "missing": {},
            "probes": {},
            "fatal": None,
            "cell_errors": [],
        }
        own = [i for i, (e, _, _) in book.owner.items() if e == ex_id]
        rec["cell_errors"] = [
            errors[i]
            for i in sorted(errors)
            if (i in own and book.owner[i][1] != "check") or book.owner[i][0] is None
        ]
        if book.unreadable:
            rec["fatal"] = book.unreadable
        elif ex_id in book.problems:
            rec["fatal"] = book.problems[ex_id]
        elif ex_id not in answers:
            hung = ""
            if started is not None and started in book.owner:
                hung = f" (in cell {book.cells[started]['n']})"
            rec["fatal"] = (run.killed or "crashed: no answers came back") + hung
        else:
            msg = answers[ex_id]
            tamper = sorted(set(msg.get("tamper") or []) | set(late_tamper))
            if tamper:
                rec["fatal"] = "tampering: " + "; ".join(tamper)
            rec["answers"] = msg["answers"]
            rec["probes"] = msg["probes"]
            sol_errors = [errors[i] for i in own if i in errors and book.owner[i][1] == "solution"]
            by_gid = {book.owner[i][2]: errors[i] for i in own if i in errors}
            part_of = {p.var: p.id for p in keys.exercise(ex_id).parts}
            for var in ref.vars:
                if var in rec["answers"]:
                    continue
                cause = by_gid.get(part_of.get(var)) or (sol_errors or [None])[0]
                rec["missing"][var] = f"missing answer: `{var}` is not defined" + (
                    f" ({cause})" if cause else ""
                )
        out[ex_id] = rec
    return out


def _run_hidden(records: list, refs: dict) -> list:
    """Run every hidden test file once, in a fresh pytest process; return result rows."""
    with tempfile.TemporaryDirectory(prefix="mass-hidden-") as tmp:
        ans = Path(tmp, "answers.json")
        res = Path(tmp, "results.json")
        Path(tmp, "pytest.ini").write_text("[pytest]\n", encoding="utf-8")
        ans.write_text(json.dumps(records, sort_keys=True), encoding="utf-8")
        used = sorted({r["exercise"] for r in records})
        files = [str(refs[e].tests_path) for e in used]
        if not files:
            return []
        env = {k: v for k, v in os.environ.items() if k not in ("PYTEST_ADDOPTS", "PYTEST_PLUGINS")}
        env.update(
            {
                ANSWERS_ENV: str(ans),
                RESULTS_ENV: str(res),
                "PYTEST_DISABLE_PLUGIN_AUTOLOAD": "1",
                "PYTHONPATH": str(ROOT) + os.pathsep + os.environ.get("PYTHONPATH", ""),
            }
        )
        cmd = [
            sys.executable,
            "-m",
            "pytest",
            "-q",
            "--tb=no",
            "-p",
            "no:cacheprovider",
            "-p",
            "masslib.grading.hidden",
            "-c",
            str(Path(tmp, "pytest.ini")),
            "--rootdir",
            tmp,
            "--import-mode=importlib",
            *files,
        ]
        proc = subprocess.run(cmd, cwd=tmp, env=env, capture_output=True, text=True)
        if proc.returncode not in (0, 1) or not res.exists():
            raise RuntimeError(
                "hidden tests could not run (exit status "
                f"{proc.returncode}):\n{proc.stdout[-3000:]}\n{proc.stderr[-3000:]}"
            )
        return json.loads(res.read_text(encoding="utf-8"))


@dataclass
class Gradebook:
    """Result of a grading run."""

    exercises: list  # ordered Reference list
    students: list
    points: dict  # (student, exercise) -> points
    details: dict  # (student, exercise) -> {"record":…, "tests":[…]}
    wall_s: dict  # notebook path -> seconds (for the benchmark)

    def csv_text(self) -> str:
        buf = io.StringIO()
        w = csv.writer(buf, lineterminator="\n")
        w.writerow(["student"] + [r.slug for r in self.exercises] + ["total"])
        w.writerow(
            ["(max)"]
            + [r.max_points for r in self.exercises]
            + [sum(r.max_points for r in self.exercises)]
        )
        for s in self.students:
            pts = [self.points.get((s, r.id), 0) for r in self.exercises]
            w.writerow([s] + pts + [sum(pts)])
        return buf.getvalue()


#: Address-space limit per engine, MB: a Jupyter kernel (ZMQ, threads, IPython) needs more
#: virtual memory than a plain child before the notebook allocates anything.
DEFAULT_MEM_MB = {"exec": 1024, "kernel": 2048}


def grade(
    submissions_dir: StrPath,
    *,
    solutions_dir: StrPath = DEFAULT_SOLUTIONS,
    timeout_s: float = 60.0,
    cell_timeout_s: float = 10.0,
    mem_mb: int | None = None,
    workers: int = 2,
    guard_dirs: Iterable[StrPath] | None = None,
    engine: str = "exec",
) -> Gradebook:
    """Grade every notebook in ``submissions_dir``; see the module docstring.

    ``guard_dirs`` (default: the masslib package and ``solutions_dir``) are
    fingerprinted before and after each submission runs; if a submission
    changed them the run stops with RuntimeError, since the hidden tests
    import masslib from disk.  ``mem_mb`` defaults to :data:`DEFAULT_MEM_MB` for the
    engine.  ``engine`` is "exec" (cells run by a plain
    Python child, the default) or "kernel" (a Jupyter kernel via nbclient,
    :mod:`.kernel_engine`).
    """
    if engine not in ("exec", "kernel"):
        raise ValueError(f"engine must be 'exec' or 'kernel', got {engine!r}")
    mem_mb = DEFAULT_MEM_MB[engine] if mem_mb is None else int(mem_mb)
    refs = load_references(solutions_dir)
    books = [inspect(s, p, refs) for s, p in discover(submissions_dir)]
    guarded = [ROOT / "masslib", Path(solutions_dir)] if guard_dirs is None else list(guard_dirs)
    job = partial(_job, refs=refs, cell_timeout=cell_timeout_s, engine=engine)
    runs = _run_guarded(books, job, guarded, timeout_s=timeout_s, mem_mb=mem_mb, workers=workers)
    records, notes = _collect_records(books, runs, refs)
    results = _run_hidden([records[k] for k in sorted(records)], refs)
    by_key: dict[tuple[str, str], list[dict]] = {}
    for row in results:
        by_key.setdefault((row["student"], row["exercise"]), []).append(row)
    students = sorted({b.student for b in books})
    points, details = _score(students, refs, records, by_key, notes)
    wall = {str(b.path): (r.wall_s if r else 0.0) for b, r in zip(books, runs)}
    return Gradebook(list(refs.values()), students, points, details, wall)


def _run_guarded(books, job, guarded, *, timeout_s, mem_mb, workers) -> list:
    """Run each gradable notebook in its child; stop if the guarded dirs changed."""
    before = fingerprint(guarded)
    suspects: list[tuple[str, str]] = []

    def execute(book):
        if book.unreadable or not book.exercises or all(e in book.problems for e in book.exercises):
            return None
        run = run_job(job(book), timeout_s=timeout_s, mem_mb=mem_mb)
        if not suspects:
            now = fingerprint(guarded)
            if now != before:
                changed = sorted(set(now) ^ set(before))
                suspects.append((str(book.path), changed[0][0] if changed else "?"))
        return run

    with ThreadPoolExecutor(max_workers=max(1, workers)) as pool:
        runs = list(pool.map(execute, books))
    if suspects:
        raise RuntimeError(
            "masslib or solutions/ changed on disk while submissions ran; the hidden tests can "
            f"no longer be trusted. {suspects[0][1]} changed; first noticed after "
            f"{suspects[0][0]} (or the notebook running beside it). Restore the files "
            "(git status) and grade again."
        )
    return runs


def _collect_records(books, runs, refs) -> tuple[dict, dict]:
    """One submission record per (student, exercise): the first notebook holding it wins."""
    records: dict[tuple[str, str], dict] = {}
    notes: dict[tuple[str, str], list[str]] = {}
    for book, run in zip(books, runs):
        for ex_id, rec in _records(book, run, refs).items():
            key = (book.student, ex_id)
            if key in records:
                notes.setdefault(key, []).append(
                    f"{book.path.name} also holds {ex_id}; graded {records[key]['file']}"
                )
                continue
            records[key] = rec
    return records, notes


def _score(students, refs, records, by_key, notes) -> tuple[dict, dict]:
    """Points and per-test details for every student and exercise."""
    points, details = {}, {}
    for s in students:
        for ex_id, ref in refs.items():
            rec = records.get((s, ex_id))
            rows = {r["test"]: r for r in by_key.get((s, ex_id), [])}
            tests = []
            for name, desc, pts in ref.tests:
                row = rows.get(name)
                if rec is None:
                    tests.append((desc, 0, pts, "not submitted"))
                elif row is None:
                    tests.append((desc, 0, pts, rec.get("fatal") or "not run"))
                else:
                    tests.append((desc, pts if row["passed"] else 0, pts, row["reason"]))
            points[(s, ex_id)] = sum(t[1] for t in tests)
            details[(s, ex_id)] = {
                "record": rec,
                "tests": tests,
                "notes": notes.get((s, ex_id), []),
            }
    return points, details


def problem_summary(book: Gradebook) -> list:
    """One line per kind of problem that zeroed an exercise (timeouts, edits, …), with counts."""
    counts: dict[str, int] = {}
    for det in book.details.values():
        rec = det["record"]
        if rec and rec.get("fatal"):
            kind = rec["fatal"].split(":", 1)[0]
            counts[kind] = counts.get(kind, 0) + 1
    return [f"{n} exercise submission(s) zeroed by {kind}" for kind, n in sorted(counts.items())]


def write(book: Gradebook, out_csv: StrPath, feedback_dir: StrPath | None = None) -> Path:
    """Write the gradebook CSV and the feedback files (atomically); return the feedback dir."""
    out_csv = Path(out_csv)
    feedback_dir = Path(feedback_dir) if feedback_dir else out_csv.parent / "feedback"
    feedback_dir.mkdir(parents=True, exist_ok=True)
    feedback.atomic_write(out_csv, book.csv_text())
    for s in book.students:
        feedback.atomic_write(feedback_dir / f"{s}.txt", feedback.student_text(book, s))
    return feedback_dir

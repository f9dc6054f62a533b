"""``python -m masslib grading <command>`` (or ``python -m masslib.grading``): grade, build, bundle.

grade SUBMISSIONS_DIR --out gradebook.csv [--feedback DIR] [--timeout S]
      [--cell-timeout S] [--memory-mb MB] [--workers N] [--solutions DIR]
      [--engine exec|kernel]
    Grade every submitted notebook; write the gradebook and one feedback
    file per student (default: feedback/ beside the CSV).
build [--check]
    Regenerate exercises/ from solutions/ (``--check``: only report drift,
    exit 1 if any).
bundle --out course-student.zip
    The student hand-out: lessons, student exercises, the library.
"""

from __future__ import annotations

import argparse
import sys

from masslib.grading.runner import ROOT


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(
        prog="python -m masslib.grading", description="graded exercises: grader, builder, bundle"
    )
    sub = p.add_subparsers(dest="cmd", required=True)
    g = sub.add_parser("grade", help="grade a folder of submitted notebooks")
    g.add_argument("submissions")
    g.add_argument("--out", required=True, help="gradebook CSV to write")
    g.add_argument("--feedback", default=None, help="folder for feedback files")
    g.add_argument("--solutions", default=str(ROOT / "solutions"))
    g.add_argument("--timeout", type=float, default=60.0, help="wall clock per notebook, s")
    g.add_argument("--cell-timeout", type=float, default=10.0, help="per cell, s")
    g.add_argument(
        "--memory-mb",
        type=int,
        default=None,
        help="address-space limit, MB (default 1024; 2048 with --engine kernel)",
    )
    g.add_argument("--workers", type=int, default=2)
    g.add_argument(
        "--engine",
        choices=("exec", "kernel"),
        default="exec",
        help="exec: cells run in a plain Python child (fast, default); "
        "kernel: a Jupyter kernel via nbclient (for IPython-specific notebooks)",
    )
    b = sub.add_parser("build", help="regenerate exercises/ from solutions/")
    b.add_argument("--check", action="store_true", help="only report drift")
    u = sub.add_parser("bundle", help="write the student zip")
    u.add_argument("--out", required=True)
    args = p.parse_args(argv)

    if args.cmd == "grade":
        from pathlib import Path

        from masslib.grading import grader

        if not Path(args.submissions).is_dir():
            print(
                f"error: {args.submissions} is not a folder of submitted notebooks", file=sys.stderr
            )
            return 2
        book = grader.grade(
            args.submissions,
            solutions_dir=args.solutions,
            timeout_s=args.timeout,
            cell_timeout_s=args.cell_timeout,
            mem_mb=args.memory_mb,
            workers=args.workers,
            engine=args.engine,
        )
        fb = grader.write(book, args.out, args.feedback)
        print(
            f"graded {len(book.students)} students on {len(book.exercises)} exercises: "
            f"{args.out}, feedback in {fb}"
        )
        for line in grader.problem_summary(book):
            print("  " + line)
        return 0
    if args.cmd == "build":
        from masslib.grading.build import build

        changed = build(ROOT / "solutions", ROOT / "exercises", check_only=args.check)
        for name in changed:
            print(("out of date: " if args.check else "wrote: ") + name)
        return 1 if (args.check and changed) else 0
    if args.cmd == "bundle":
        from masslib.grading.bundle import write_bundle

        names = write_bundle(args.out)
        print(f"wrote {args.out} ({len(names)} files)")
        return 0
    return 2


if __name__ == "__main__":
    sys.exit(main())

"""Command line: ``python -m masslib <command> [options]``.

Commands
--------
broadside    the report's broadside case, report values beside masslib's
skidtest     the emulated June 1982 skid-test series (chapter VI)
workstation  replay a MASS workstation session (chapter V)
grading      graded exercises: grade, build, bundle (also python -m masslib.grading)
warm         compile the TRAJECT kernels once (the README's start command runs it)

Each command is one module of this package with a ``main(argv) -> int``.
"""

from __future__ import annotations

import importlib
import sys

COMMANDS = {
    "broadside": ("masslib.cli.broadside", "the report's broadside case (Tables 5-5 … 5-10)"),
    "skidtest": ("masslib.cli.skidtest", "emulated skid tests, Table 6-2 style (chapter VI)"),
    "workstation": ("masslib.cli.workstation", "replay a workstation session (chapter V)"),
    "grading": ("masslib.cli.grading", "graded exercises: grade, build, bundle"),
    "warm": ("masslib.cli.warm", "compile the TRAJECT kernels once, ahead of the first lesson"),
}


def main(argv: list[str] | None = None) -> int:
    """Dispatch ``argv[0]`` to its command module; print the list of commands otherwise."""
    argv = list(sys.argv[1:] if argv is None else argv)
    if not argv or argv[0] in ("-h", "--help") or argv[0] not in COMMANDS:
        print(__doc__.strip().split("\n\nEach command")[0])
        if argv and argv[0] not in ("-h", "--help"):
            print(
                f"\nunknown command {argv[0]!r}; choose one of: {', '.join(COMMANDS)}",
                file=sys.stderr,
            )
            return 2
        return 0
    module = importlib.import_module(COMMANDS[argv[0]][0])
    return int(module.main(argv[1:]) or 0)

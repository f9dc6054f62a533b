"""Command line: ``python -m masslib <command> [options]``.

Commands
--------
broadside    the report's broadside case, report values beside masslib's
skidtest     the emulated June 1982 skid-test series (chapter VI)
workstation  replay a MASS workstation session (chapter V)
grading      graded exercises: grade, build, bundle (also python -m masslib.grading)
"""
from __future__ import annotations

import importlib
import sys

COMMANDS = {
    "broadside": ("masslib.examples.broadside_cli", "the report's broadside case (Tables 5-5 … 5-10)"),
    "skidtest": ("masslib.skid_cli", "emulated skid tests, Table 6-2 style (chapter VI)"),
    "workstation": ("masslib.workstation_cli", "replay a workstation session (chapter V)"),
    "grading": ("masslib.grading.__main__", "graded exercises: grade, build, bundle"),
}


def main(argv=None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    if not argv or argv[0] in ("-h", "--help") or argv[0] not in COMMANDS:
        print(__doc__.strip())
        if argv and argv[0] not in ("-h", "--help"):
            print(f"\nunknown command {argv[0]!r}; choose one of: {', '.join(COMMANDS)}",
                  file=sys.stderr)
            return 2
        return 0
    module = importlib.import_module(COMMANDS[argv[0]][0])
    return int(module.main(argv[1:]) or 0)


if __name__ == "__main__":
    sys.exit(main())

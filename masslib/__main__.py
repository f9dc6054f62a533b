"""``python -m masslib <command>``: see :mod:`masslib.cli`."""

import sys

from masslib.cli import main

if __name__ == "__main__":
    sys.exit(main())

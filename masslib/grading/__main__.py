"""``python -m masslib.grading``: the same as ``python -m masslib grading``.

See :mod:`masslib.cli.grading`.
"""

import sys

from masslib.cli.grading import main

if __name__ == "__main__":
    sys.exit(main())

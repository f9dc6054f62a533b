"""Strip outputs and execution counts from notebooks before committing.

Usage: python tools/nbclean.py course/lessons/*.ipynb
"""

import sys

import nbformat


def clean(path):
    nb = nbformat.read(path, as_version=4)
    for cell in nb.cells:
        if cell.cell_type == "code":
            cell.outputs = []
            cell.execution_count = None
        cell.metadata.pop("execution", None)
    nbformat.write(nb, path)


if __name__ == "__main__":
    for p in sys.argv[1:]:
        clean(p)

"""Exercise keys: one module per exercise, ``exNN_name.py``, each defining ``EXERCISE``.

A key holds the numbers given to the trainee and the rules that derive the
accepted answers from ``masslib``; it stores no answer.  :func:`registry`
finds every key module in this package.
"""
from __future__ import annotations

import importlib
import pkgutil
import re

_NAME = re.compile(r"^(ex\d\d)_[a-z0-9_]+$")
_CACHE = {}


def registry() -> dict:
    """All exercises, ``{"ex01": Exercise, …}``, in id order.

    A key module whose library part is not importable yet is skipped, so
    the registry always loads.
    """
    if not _CACHE:
        found = {}
        for info in sorted(pkgutil.iter_modules(__path__), key=lambda m: m.name):
            if not _NAME.match(info.name):
                continue
            try:
                mod = importlib.import_module(f"{__name__}.{info.name}")
            except ImportError:
                continue
            ex = mod.EXERCISE
            found[ex.id] = ex
        _CACHE.update(sorted(found.items()))
    return dict(_CACHE)


def exercise(exercise_id: str):
    """The :class:`~masslib.grading.spec.Exercise` with this id (``"ex05"``)."""
    reg = registry()
    if exercise_id not in reg:
        raise KeyError(f"no exercise {exercise_id!r}; known: {', '.join(reg)}")
    return reg[exercise_id]


def find_part(part_id: str):
    """(exercise, part) for a check id such as ``"ex05b"``."""
    m = re.match(r"^(ex\d\d)", part_id)
    if not m:
        raise KeyError(part_id)
    ex = exercise(m.group(1))
    return ex, ex.part(part_id)

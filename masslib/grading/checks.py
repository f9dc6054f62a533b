"""The trainee's self-check: ``check("ex05a", answer)`` inside an exercise notebook.

It judges the answer against the exercise key with the same rules as the
grader's hidden tests and prints one line: correct, wrong with a hint, or
wrong type/form.  It never prints the expected value.  It needs nothing but
``masslib``: the expected value is derived from the library each time.
"""

from __future__ import annotations

from typing import Any

from masslib.grading import keys
from masslib.grading.spec import Verdict, judge


def evaluate(part_id: str, answer: Any) -> Verdict:
    """Judge ``answer`` for the check id ``part_id`` and return the :class:`Verdict`.

    ``part_id`` is a part id such as ``"ex05a"``; an exercise id (``"ex12"``)
    is accepted when that exercise has a single part.
    """
    try:
        if isinstance(part_id, str) and len(part_id) == 4:
            ex = keys.exercise(part_id)
            if len(ex.parts) != 1:
                ids = ", ".join(p.id for p in ex.parts)
                return Verdict(
                    part_id, "type", f"{part_id} has several parts; check each one: {ids}"
                )
            part = ex.parts[0]
        else:
            ex, part = keys.find_part(part_id)
    except (KeyError, TypeError):
        return Verdict(
            str(part_id),
            "type",
            f"unknown check id {part_id!r}; copy the id from the check cell below the question",
        )
    return judge(part, ex.data, answer)


def check(part_id: str, answer: Any) -> None:
    """Print immediate feedback on ``answer`` for the check id ``part_id``.

    Parameters
    ----------
    part_id : str
        The id printed in the exercise, e.g. ``"ex05a"``.
    answer
        Your value, in the unit the question asks for.

    Examples
    --------
    >>> check("ex12a", 11.0)          # doctest: +SKIP
    ex12a: not within the tolerance ... Hint: ...
    """
    verdict = evaluate(part_id, answer)
    mark = {"correct": "✔", "wrong": "✘", "type": "✘", "missing": "✘"}[verdict.status]
    print(f"{mark} {verdict.message}")

"""Hidden tests for ex09_restitution (The two restitution definitions).

Run by the grader (python -m masslib.grading grade), never shipped to trainees.
Each test is worth @points(n); its docstring is what the feedback shows.
"""

from masslib.grading.hidden import expect_part, points

EXERCISE = "ex09"


@points(2)
def test_ex09a(submission):
    """(a) restitution from scalar speeds, as in Table 5-10 (no unit)"""
    expect_part(submission, "ex09a")


@points(2)
def test_ex09b(submission):
    """(b) restitution along the impulse direction (no unit)"""
    expect_part(submission, "ex09b")


@points(1)
def test_ex09c(submission):
    """(c) which definition is the usual one ("speeds" or "impulse")"""
    expect_part(submission, "ex09c")

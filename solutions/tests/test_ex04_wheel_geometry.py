"""Hidden tests for ex04_wheel_geometry (Normal loads and wheel geometry).

Run by the grader (python -m masslib.grading grade), never shipped to trainees.
Each test is worth @points(n); its docstring is what the feedback shows.
"""

from masslib.grading.hidden import expect_part, points

EXERCISE = "ex04"


@points(1)
def test_ex04a(submission):
    """(a) normal load on one front wheel in lbf (eq 3-10)"""
    expect_part(submission, "ex04a")


@points(1)
def test_ex04b(submission):
    """(b) normal load on one rear wheel in lbf (eq 3-11)"""
    expect_part(submission, "ex04b")


@points(1)
def test_ex04c(submission):
    """(c) front-wheel radius r_f from the c.g. in inches"""
    expect_part(submission, "ex04c")


@points(2)
def test_ex04d(submission):
    """(d) angle φ_3 of the right rear wheel in degrees (eq 3-3)"""
    expect_part(submission, "ex04d")


@points(1)
def test_ex04e(submission):
    """(e) radius r_4 of the left rear wheel in inches (eq 3-2)"""
    expect_part(submission, "ex04e")

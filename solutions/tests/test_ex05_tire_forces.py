"""Hidden tests for ex05_tire_forces (Slip angle and lateral tire force).

Run by the grader (python -m masslib.grading grade), never shipped to trainees.
Each test is worth @points(n); its docstring is what the feedback shows.
"""

from masslib.grading.hidden import expect_part, points

EXERCISE = "ex05"


@points(2)
def test_ex05a(submission):
    """(a) slip angle α in degrees (eqs 3-14, 3-15)"""
    expect_part(submission, "ex05a")


@points(1)
def test_ex05b(submission):
    """(b) speed-adjusted friction μ_s (eq 3-12, no unit)"""
    expect_part(submission, "ex05b")


@points(1)
def test_ex05c(submission):
    """(c) non-dimensional slip β (eq 3-21, no unit)"""
    expect_part(submission, "ex05c")


@points(2)
def test_ex05d(submission):
    """(d) lateral force F_L in lbf, positive toward the wheel's left (eq 3-22 corrected)"""
    expect_part(submission, "ex05d")

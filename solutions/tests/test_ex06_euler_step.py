"""Hidden tests for ex06_euler_step (One Euler step of eq 3-8 by hand, checked against TRAJECT).

Run by the grader (python -m masslib.grading grade), never shipped to trainees.
Each test is worth @points(n); its docstring is what the feedback shows.
"""

from masslib.grading.hidden import expect_part, points

EXERCISE = "ex06"


@points(1)
def test_ex06a(submission):
    """(a) x acceleration of the c.g. at t = 0 in ft/s²"""
    expect_part(submission, "ex06a")


@points(1)
def test_ex06b(submission):
    """(b) y acceleration of the c.g. at t = 0 in ft/s²"""
    expect_part(submission, "ex06b")


@points(1)
def test_ex06c(submission):
    """(c) x velocity u after one Euler step, ft/s"""
    expect_part(submission, "ex06c")


@points(1)
def test_ex06d(submission):
    """(d) x position after one Euler step, ft"""
    expect_part(submission, "ex06d")


@points(2)
def test_ex06e(submission):
    """(e) TRAJECT's x at t = Δt minus your Euler x, in ft"""
    expect_part(submission, "ex06e")

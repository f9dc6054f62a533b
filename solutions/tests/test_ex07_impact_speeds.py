"""Hidden tests for ex07_impact_speeds (Impact speeds by hand (eq 4-11)).

Run by the grader (python -m masslib.grading grade), never shipped to trainees.
Each test is worth @points(n); its docstring is what the feedback shows.
"""

from masslib.grading.hidden import expect_part, points

EXERCISE = "ex07"


@points(2)
def test_ex07a(submission):
    """(a) impact speed of vehicle 1 in mph"""
    expect_part(submission, "ex07a")


@points(2)
def test_ex07b(submission):
    """(b) impact speed of vehicle 2 in mph"""
    expect_part(submission, "ex07b")


@points(1)
def test_ex07c(submission):
    """(c) magnitude of the force impulse |F̂| in lbf·s (eq 4-12)"""
    expect_part(submission, "ex07c")


@points(1)
def test_ex07d(submission):
    """(d) moment arm h_1 of the impulse on vehicle 1 in inches (eq 4-13)"""
    expect_part(submission, "ex07d")

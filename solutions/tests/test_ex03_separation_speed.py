"""Hidden tests for ex03_separation_speed (Separation speed with only the front wheels locked).

Run by the grader (python -m masslib.grading grade), never shipped to trainees.
Each test is worth @points(n); its docstring is what the feedback shows.
"""

from masslib.grading.hidden import expect_part, points

EXERCISE = "ex03"


@points(2)
def test_ex03a(submission):
    """(a) drag factor of the slide (no unit)"""
    expect_part(submission, "ex03a")


@points(2)
def test_ex03b(submission):
    """(b) separation speed in mph (eq 5-1)"""
    expect_part(submission, "ex03b")


@points(1)
def test_ex03c(submission):
    """(c) the all-wheels-sliding estimate in mph, as in the chapter V worksheet"""
    expect_part(submission, "ex03c")

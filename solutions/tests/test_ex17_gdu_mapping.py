"""Hidden tests for ex17_gdu_mapping (GDU world-to-screen mapping).

Run by the grader (python -m masslib.grading grade), never shipped to trainees.
Each test is worth @points(n); its docstring is what the feedback shows.
"""
from masslib.grading.hidden import expect_part, points

EXERCISE = "ex17"


@points(1)
def test_ex17a(submission):
    """(a) image units per scene foot"""
    expect_part(submission, "ex17a")


@points(1)
def test_ex17b(submission):
    """(b) image units (U, V) of the c.g."""
    expect_part(submission, "ex17b")


@points(2)
def test_ex17c(submission):
    """(c) pixel (px, py) at ×1, impact point fixed (centre U, V = 1000, 750), as 2 ints"""
    expect_part(submission, "ex17c")


@points(2)
def test_ex17d(submission):
    """(d) pixel (px, py) at ×2 with the impact point at the centre, as 2 ints"""
    expect_part(submission, "ex17d")

"""Hidden tests for ex17_gdu_mapping (GDU world-to-screen mapping).

Run by the grader (python -m masslib.grading grade), never shipped to trainees.
Each test is worth @points(n); its docstring is what the feedback shows.
"""

from masslib.devices.workstation import gdu
from masslib.grading.hidden import expect_part, expect_probe, points

EXERCISE = "ex17"
# hidden calls of the trainee's pixel(u, v, cu, cv, mag): corners, a negative offset, x4
PROBES = {
    "pixel": [
        (0.0, 0.0, 1000.0, 750.0, 1),
        (1999.0, 1499.0, 1000.0, 750.0, 1),
        (812.5, 640.3, 735.0, 328.0, 4),
        (400.0, 1200.0, 580.0, 410.0, 2),
    ]
}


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


@points(2)
def test_ex17_pixel_function(submission):
    """(c) pixel() maps other image points correctly"""
    expected = []
    for u, v, cu, cv, mag in PROBES["pixel"]:
        px, py = gdu.to_screen(u, v, cu, cv, mag)
        expected.append((int(px), int(py)))
    expect_probe(submission, "pixel", expected, what="pixel")

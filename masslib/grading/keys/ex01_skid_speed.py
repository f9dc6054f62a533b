"""Key for ex01: drag factor from a test skid and skid-to-stop speed (eqs 6-1, 6-2).

Case (invented for the exercise): a pickup truck skidded to a stop on a
dry concrete road leaving 112 ft of marks from all four wheels.  A police
car skidded on the same stretch from 30 mph and stopped in 44.5 ft.
Either skid constant is accepted: 29.94 (exact, g = 32.2 ft/s²) or the
rounded 30 of eq 6-2.
"""

from masslib.grading.spec import Accepted, Exercise, Hint, Part
from masslib.physics import handcalc
from masslib.units import (
    FT_S_PER_MPH,
    G_FT_S2,
    IN_PER_FT,
    SKID_CONSTANT_EXACT,
    SKID_CONSTANT_REPORT,
)

DATA = {
    "test_speed_mph": 30.0,
    "test_skid_ft": 44.5,
    "skid_ft": 112.0,
    "other_skid_ft": 150.0,
    "other_drag_factor": 0.55,
}
BOTH = (
    (SKID_CONSTANT_EXACT, "the exact constant 29.94"),
    (SKID_CONSTANT_REPORT, "the report's rounded 30"),
)


def _f(d, c=SKID_CONSTANT_EXACT):
    return handcalc.drag_factor_from_skid(d["test_speed_mph"], d["test_skid_ft"], constant=c)


def _drag(d):
    return [Accepted(_f(d, c), note) for c, note in BOTH]


def _speed(d):
    return [
        Accepted(handcalc.skid_speed_mph(d["skid_ft"], _f(d, c), constant=c), note)
        for c, note in BOTH
    ]


def _other(d):
    return [
        Accepted(
            handcalc.skid_speed_mph(d["other_skid_ft"], d["other_drag_factor"], constant=c), note
        )
        for c, note in BOTH
    ]


CONST15 = (
    "It looks like you used 15 as the constant. The constant is 2g/(22/15)² ≈ 29.94 "
    "(eq 6-2 rounds it to 30): where did the factor 2 go?"
)
FT_S = (
    "Your value looks like a speed in ft/s. The question asks for mph: divide ft/s by "
    "22/15 (1 mph = 1.4667 ft/s)."
)
INCHES = "Your value matches a distance in inches. The skid formula takes the distance in feet."
NO_SQRT = "Your value looks like the speed squared: eq 6-2 takes a square root."

EXERCISE = Exercise(
    id="ex01",
    name="skid_speed",
    title="Skid-to-stop speed and drag factor",
    lesson="hand calculations (eqs 6-1, 6-2)",
    competency="skid-to-stop speed and drag factor",
    data=DATA,
    parts=(
        Part(
            "ex01a",
            "drag_factor",
            "drag factor of the test skid (in g, no unit)",
            "",
            _drag,
            rel_tol=0.005,
            hints=(
                Hint(lambda d: 2 * _f(d), CONST15),
                Hint(
                    lambda d: d["test_speed_mph"] / (SKID_CONSTANT_EXACT * d["test_skid_ft"]),
                    "Eq 6-1 uses the speed squared: f = S²/(C·d).",
                ),
                Hint(lambda d: _f(d) / IN_PER_FT, INCHES),
                Hint(
                    lambda d: d["test_speed_mph"] ** 2 / (2 * G_FT_S2 * d["test_skid_ft"]),
                    "You put mph into a formula in ft/s (v²/2gd). Convert 30 mph to ft/s "
                    "first, or use the mph form f = S²/(29.94·d).",
                ),
            ),
        ),
        Part(
            "ex01b",
            "speed_mph",
            "skid-to-stop speed of the pickup in mph",
            "mph",
            _speed,
            rel_tol=0.005,
            hints=(
                Hint(lambda d: _speed(d)[0].value / 2**0.5, CONST15),
                Hint(lambda d: _speed(d)[0].value * FT_S_PER_MPH, FT_S),
                Hint(lambda d: _speed(d)[0].value ** 2, NO_SQRT),
                Hint(lambda d: _speed(d)[0].value * IN_PER_FT**0.5, INCHES),
                Hint(
                    lambda d: handcalc.skid_speed_mph(d["skid_ft"], 0.7),
                    "Use the drag factor measured by the test skid, not a textbook value.",
                ),
            ),
            generic_hint="Use the drag factor from part a with eq 6-2, S = √(C·d·f).",
        ),
        Part(
            "ex01c",
            "other_speed_mph",
            "speed from skid_speed(150, 0.55) in mph",
            "mph",
            _other,
            rel_tol=0.005,
            hints=(
                Hint(lambda d: _other(d)[0].value / 2**0.5, CONST15),
                Hint(lambda d: _other(d)[0].value * FT_S_PER_MPH, FT_S),
                Hint(lambda d: _other(d)[0].value ** 2, NO_SQRT),
            ),
            generic_hint="Check the argument order: skid_speed(distance_ft, drag_factor).",
        ),
    ),
)

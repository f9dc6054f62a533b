"""Key for ex11: combining speeds: a skid that ends in an impact (energies add, speeds don't).

Case (invented): a car skidded 85 ft (drag factor 0.72) and then struck a
pole at an estimated 22 mph.
"""

from masslib.grading.spec import Exercise, Hint, Part
from masslib.physics import handcalc
from masslib.units import FT_S_PER_MPH

DATA = {
    "skid_ft": 85.0,
    "drag_factor": 0.72,
    "impact_speed_mph": 22.0,
    "start_speed_mph": 50.0,
    "partial_skid_ft": 40.0,
}


def _skid(d):
    return handcalc.skid_speed_mph(d["skid_ft"], d["drag_factor"])


LINEAR = "Speeds do not add: kinetic energies (speeds squared) do. S = √(S₁² + S₂²)."

EXERCISE = Exercise(
    id="ex11",
    name="combined_speed",
    title="Combined speeds",
    lesson="hand calculations",
    competency="combined speeds",
    data=DATA,
    parts=(
        Part(
            "ex11a",
            "skid_only_mph",
            "speed the skid alone accounts for, mph",
            "mph",
            _skid,
            rel_tol=0.005,
            hints=(Hint(lambda d: _skid(d) * FT_S_PER_MPH, "That looks like ft/s; give mph."),),
        ),
        Part(
            "ex11b",
            "initial_speed_mph",
            "speed at the start of the skid, mph",
            "mph",
            lambda d: handcalc.combined_speed_mph(_skid(d), d["impact_speed_mph"]),
            rel_tol=0.005,
            hints=(
                Hint(lambda d: _skid(d) + d["impact_speed_mph"], LINEAR),
                Hint(_skid, "The car was still moving at impact: include the 22 mph."),
            ),
        ),
        Part(
            "ex11c",
            "speed_after_40ft_mph",
            "speed left after skidding 40 ft from 50 mph at the same drag factor, mph",
            "mph",
            lambda d: handcalc.speed_after_skid_mph(
                d["start_speed_mph"], d["partial_skid_ft"], d["drag_factor"]
            ),
            rel_tol=0.005,
            hints=(
                Hint(
                    lambda d: (
                        d["start_speed_mph"]
                        - handcalc.skid_speed_mph(d["partial_skid_ft"], d["drag_factor"])
                    ),
                    "Speeds do not subtract: S = √(S₀² − C·d·f).",
                ),
            ),
        ),
    ),
)

"""Key for ex09: the two definitions of the coefficient of restitution.

Case: the intersection collision of ``_impact_case`` with separation
velocities 26 mph at 25° and 32 mph at 10°.  Definition 1 is the one that
reproduces the report's Table 5-10 (scalar speeds, (V2τ − V1τ)/(V1o − V2o));
definition 2 is the usual one, along the impulse direction.
"""

from masslib.grading.keys import _impact_case as case
from masslib.grading.spec import Exercise, Hint, Part

DATA = dict(case.CASE, post_speed_mph=(26.0, 32.0), post_direction_deg=(25.0, 10.0))


def _r(d):
    return case.crash(d)


def _inverted(d):
    e = _r(d).restitution_report
    return 1.0 / e


EXERCISE = Exercise(
    id="ex09",
    name="restitution",
    title="The two restitution definitions",
    lesson="CRASH (eqs 4-11 … 4-13, Table 5-10)",
    competency="the two restitution definitions",
    data=DATA,
    parts=(
        Part(
            "ex09a",
            "e_speeds",
            "restitution from scalar speeds, as in Table 5-10 (no unit)",
            "",
            lambda d: _r(d).restitution_report,
            abs_tol=0.005,
            hints=(
                Hint(
                    lambda d: _r(d).restitution_normal,
                    "That is the impulse-direction definition (part b); this part asks for "
                    "the report's scalar-speed version.",
                ),
                Hint(_inverted, "Upside down: separation speeds go on top, approach speeds below."),
                Hint(
                    lambda d: -_r(d).restitution_report,
                    "Sign: (V2τ − V1τ)/(V1o − V2o) with the speeds in this order.",
                ),
            ),
        ),
        Part(
            "ex09b",
            "e_normal",
            "restitution along the impulse direction (no unit)",
            "",
            lambda d: _r(d).restitution_normal,
            abs_tol=0.005,
            hints=(
                Hint(
                    lambda d: _r(d).restitution_report,
                    "That is the scalar-speed definition of part a. Project the relative c.g. "
                    "velocity on the impulse direction, after and before impact.",
                ),
                Hint(
                    lambda d: -_r(d).restitution_normal,
                    "Sign: e = −(separating component)/(approaching component), positive for "
                    "bodies that move apart.",
                ),
                Hint(lambda d: 1.0 / _r(d).restitution_normal, "Upside down: after over before."),
            ),
        ),
        Part(
            "ex09c",
            "usual_definition",
            'which definition is the usual one: "speeds" or "impulse"',
            "",
            lambda d: "impulse",
            kind="choice",
            choices=("speeds", "impulse"),
            hints=(
                Hint(
                    lambda d: "speeds",
                    "Scalar speeds ignore directions: two cars moving "
                    "side by side at different speeds would show restitution without "
                    "touching.",
                ),
            ),
        ),
    ),
)

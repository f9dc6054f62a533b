"""Accepted input ranges: the one place each limit of masslib is typed.

Every public entry point checks its physical inputs against one of these
ranges through :func:`masslib.validate.within`, so the error a trainee
sees always names the parameter, its unit and the same range.  Ranges
specific to one emulated device (an ADC voltage, a tape sample rate) stay
beside that device.

The bounds are generous on purpose: they refuse what cannot be a road
vehicle or a scene (a 1,000 mph car, a friction coefficient of 5) without
refusing unusual but real cases.
"""

from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass(frozen=True)
class Range:
    """An accepted interval ``[lo, hi]`` in ``unit``; an open end excludes its bound."""

    lo: float
    hi: float
    unit: str
    lo_open: bool = False
    hi_open: bool = False

    def text(self) -> str:
        """The interval as the error messages print it, e.g. ``[0, 200] mph``."""
        left = "(" if self.lo_open else "["
        right = ")" if self.hi_open else "]"
        unit = f" {self.unit}" if self.unit else ""
        return f"{left}{self.lo:g}, {self.hi:g}{right}{unit}"


#: Vehicle c.g. speed, mph: TRAJECT, CRASH and the hand calculations.
SPEED_MPH = Range(0.0, 200.0, "mph")
#: Yaw rate, deg/s (three turns a second is beyond any car's spin).
YAW_RATE_DEG_S = Range(-1080.0, 1080.0, "deg/s")
#: Tire–road friction coefficient μ (and a drag factor in g).
MU = Range(0.0, 2.0, "")
DRAG_FACTOR_G = Range(0.0, 2.0, "g")
#: Velocity coefficient C_μ of eq 3-12, s/in (the report suggests −0.0003 … −0.0005).
C_MU_S_PER_IN = Range(-0.01, 0.0, "s/in")
#: Tractive effort, percent of full lock-up: −100 locked … +100 spinning.
TRACTIVE_EFFORT_PCT = Range(-100.0, 100.0, "%")
#: Wheel steer angle, deg.
STEER_DEG = Range(-90.0, 90.0, "deg")
#: A position in the scene frame, ft.
SCENE_POSITION_FT = Range(-10000.0, 10000.0, "ft")
#: A skid, slide or path length for the hand calculations, ft.
SKID_DISTANCE_FT = Range(0.0, 2000.0, "ft")
#: Final time of a pre-crash TRAJECT run, s.
T_END_S = Range(0.0, 600.0, "s", lo_open=True)
#: A post-crash run that has not stopped after this long is reported as not stopped, s.
MAX_SLIDE_TIME_S = 60.0
#: The largest integration step, s, and the fewest steps a motion must be cut into.
MAX_DT_S = 0.1
MIN_STEPS_IN_MOTION = 20
#: The smallest integration step, s: below it RK4's truncation error is far under
#: rounding and a run only costs time and memory (the report uses 0.01 s).
MIN_DT_S = 1e-4
#: The most steps one TRAJECT run may take (t_end_s / dt_s, or 60 s / dt_s to rest).
MAX_STEPS = 1_000_000
#: Vehicle mass, lbf·s²/in (500 lbf·s²/in is a 193,000 lbf truck).
MASS_LBF_S2_IN = Range(0.0, 500.0, "lbf·s²/in", lo_open=True)
#: Yaw moment of inertia, lbf·s²·in.
YAW_INERTIA_LBF_S2_IN = Range(0.0, 1e8, "lbf·s²·in", lo_open=True)
#: Anything, no bound (for ``within`` calls that only need finiteness and a unit).
UNBOUNDED = Range(-math.inf, math.inf, "")

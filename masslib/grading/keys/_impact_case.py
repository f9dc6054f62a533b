"""Shared helpers for the impact exercises (ex07, ex09, ex10): an invented intersection case.

Vehicle 1, a 3650 lbf sedan (205 in long, 76 in wide), heading 0°; vehicle
2, a 2480 lbf compact (176 in long, 68 in wide), heading 95°.  Yaw
inertias are the uniform-box estimate m(L² + W²)/12 (an assumption, as in
the lessons).
"""

from masslib.physics import impact
from masslib.physics.vehicle import box_yaw_inertia
from masslib.units import weight_to_mass


def masses(d: dict) -> tuple[float, float]:
    return (weight_to_mass(d["weight_lbf"][0]), weight_to_mass(d["weight_lbf"][1]))


def inertias(d: dict) -> tuple[float, float]:
    m = masses(d)
    return (
        box_yaw_inertia(m[0], d["length_in"][0], d["width_in"][0]),
        box_yaw_inertia(m[1], d["length_in"][1], d["width_in"][1]),
    )


def crash(
    d: dict,
    *,
    post_speed_mph: tuple[float, float] | None = None,
    weights_as_mass: bool = False,
    heading_deg: tuple[float, float] | None = None,
) -> impact.ImpactResult:
    """CRASH (masslib.physics.impact.solve_impact) for the case in ``d``."""
    m = tuple(d["weight_lbf"]) if weights_as_mass else masses(d)
    return impact.solve_impact(
        mass=m,
        yaw_inertia=inertias(d),
        post_speed_mph=tuple(d["post_speed_mph"]) if post_speed_mph is None else post_speed_mph,
        post_direction_deg=tuple(d["post_direction_deg"]),
        post_yaw_rate_deg_s=tuple(d["post_yaw_rate_deg_s"]),
        heading_deg=tuple(d["heading_deg"]) if heading_deg is None else heading_deg,
    )


CASE = {
    "weight_lbf": (3650.0, 2480.0),
    "length_in": (205.0, 176.0),
    "width_in": (76.0, 68.0),
    "heading_deg": (0.0, 95.0),
    "post_yaw_rate_deg_s": (35.0, -80.0),
}

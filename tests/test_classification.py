"""General CRASH solver over variable classifications (Tables 4-1 ... 4-3)."""

import pytest

from masslib.cases import broadside
from masslib.physics.classification import (
    ANGULAR_ONLY,
    TABLE_4_3_UNKNOWN,
    VARIABLES,
    UnsolvableClassification,
    analyze,
    solve_classification,
    table_4_3_known,
)


@pytest.fixture(scope="module")
def known():
    c = broadside()
    return table_4_3_known(
        mass=(c.chevrolet.mass, c.ford.mass),
        yaw_inertia=(c.chevrolet.yaw_inertia, c.ford.yaw_inertia),
        post_speed_mph=c.post_speed_mph,
        post_direction_deg=c.scene.post_direction_deg,
        post_yaw_rate_deg_s=c.post_yaw_rate_deg_s,
        heading_deg=c.scene.heading_deg,
    )


def test_twenty_variables_in_table_4_1():
    assert len(VARIABLES) == 20


def test_table_4_3_classification_equals_explicit_solution(known):
    expl = broadside().crash()
    s = solve_classification(known, TABLE_4_3_UNKNOWN)
    assert s["V1_pre"] == pytest.approx(expl.impact_speed_mph[0], rel=1e-9)
    assert s["V2_pre"] == pytest.approx(expl.impact_speed_mph[1], rel=1e-9)
    assert s["h1"] == pytest.approx(expl.moment_arm_in[0], rel=1e-9)
    assert s["h2"] == pytest.approx(expl.moment_arm_in[1], rel=1e-9)
    assert (s["Fx"], s["Fy"]) == pytest.approx(expl.impulse_components_lbf_s, rel=1e-9)
    assert "linear" in s.method and "directly" in s.method
    assert len(s.roots) == 1


def test_table_4_2_momentum_only(known):
    k = {n: v for n, v in known.items() if n not in ANGULAR_ONLY}
    s = solve_classification(k, ("V1_pre", "V2_pre", "Fx", "Fy"), angular=False)
    assert s["V1_pre"] == pytest.approx(68.2, abs=0.01)


def test_unknown_heading_is_nonlinear_with_two_roots(known):
    k = {n: v for n, v in known.items() if n not in ANGULAR_ONLY}
    k.pop("theta2_pre")
    k["V2_pre"] = 4.78
    s = solve_classification(k, ("V1_pre", "theta2_pre", "Fx", "Fy"), angular=False)
    assert "non-linear" in s.method
    assert any(r["theta2_pre"] == pytest.approx(182.0, abs=0.05) for r in s.roots)
    assert len(s.roots) == 2 and s.notes


def test_known_impulse_direction_polar_form(known):
    expl = broadside().crash()
    k = {n: v for n, v in known.items() if n not in ANGULAR_ONLY and n != "theta1_pre"}
    k["zeta"] = expl.impulse_direction_deg
    s = solve_classification(k, ("V1_pre", "V2_pre", "F", "theta1_pre"), angular=False)
    assert s["V1_pre"] == pytest.approx(68.2, abs=0.01)
    assert s["theta1_pre"] == pytest.approx(90.0, abs=0.01)
    assert s["F"] == pytest.approx(expl.impulse_lbf_s, rel=1e-6)


def test_underdetermined_is_explained(known):
    k = dict(known)
    k.pop("omega1_pre")
    c = analyze(k, TABLE_4_3_UNKNOWN + ("omega1_pre",))
    assert c.status == "underdetermined" and "Ω_jo = 0" in c.explanation
    with pytest.raises(UnsolvableClassification, match="7 unknowns but only 6 equations"):
        solve_classification(k, TABLE_4_3_UNKNOWN + ("omega1_pre",))


def test_overdetermined_is_explained(known):
    k = dict(known)
    k["h1"], k["h2"] = -1.23, 2.34
    with pytest.raises(ValueError, match="over-determine"):
        solve_classification(k, ("V1_pre", "V2_pre", "Fx", "Fy"))


def test_structurally_singular_angular_equation(known):
    # six unknowns, but vehicle 1 has three in its own momentum equations
    k = dict(known)
    for n in ("u1_post", "v1_post"):
        k.pop(n)
    k["h1"], k["h2"] = -1.23, 2.34
    c = analyze(k, ("V1_pre", "u1_post", "v1_post", "V2_pre", "Fx", "Fy"))
    assert c.status == "structurally singular"


def test_near_collinear_classification_is_singular(known):
    k = {n: v for n, v in known.items() if n not in ANGULAR_ONLY}
    k["theta2_pre"] = 90.4
    with pytest.raises(UnsolvableClassification, match="same line"):
        solve_classification(k, ("V1_pre", "V2_pre", "Fx", "Fy"), angular=False)


def test_unclassified_or_misspelled_variables_are_rejected(known):
    k = dict(known)
    k.pop("m1")
    with pytest.raises(ValueError, match="missing: m1"):
        analyze(k, TABLE_4_3_UNKNOWN)
    with pytest.raises(ValueError, match="unknown variable name 'V3_pre'"):
        analyze(known, ("V3_pre",))
    with pytest.raises(ValueError, match="m1"):
        analyze({**known, "m1": -2.0}, TABLE_4_3_UNKNOWN)


def test_table_listing_names_classes(known):
    c = analyze(known, TABLE_4_3_UNKNOWN)
    text = c.table()
    assert "most certain" in text and "definite unknown" in text and "solvable" in text

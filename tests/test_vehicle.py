"""Vehicle geometry and loads: eqs 3-1 ... 3-4, 3-10, 3-11, Table 5-5."""

import math

import numpy as np
import pytest

from masslib.cases import REPORT, broadside
from masslib.physics.vehicle import Vehicle, box_yaw_inertia, load_corrected_cornering_stiffness


def chev(**kw):
    d = dict(
        name="c",
        mass=9.96,
        a_in=58.1,
        b_in=60.7,
        tread_in=60.0,
        front_bumper_in=97.3,
        rear_bumper_in=115.9,
        width_in=79.6,
    )
    d.update(kw)
    return Vehicle.from_mass(**d)


def test_quarter_weight_loads_chapter_v():
    # chapter V cornering-stiffness step 2: 9.96*386.4/4 = 962 lbf, 9.64*386.4/4 = 931 lbf
    case = broadside()
    assert case.chevrolet.quarter_weight_lbf == pytest.approx(962.0, abs=0.5)
    assert case.ford.quarter_weight_lbf == pytest.approx(931.0, abs=0.5)


def test_static_loads_eqs_3_10_3_11_sum_to_weight_and_balance_moments():
    v = chev()
    w1, w2, w3, w4 = v.normal_loads_lbf
    assert w1 == w2 and w3 == w4
    assert w1 + w2 + w3 + w4 == pytest.approx(v.weight_lbf)
    assert (w1 + w2) * v.a_in == pytest.approx((w3 + w4) * v.b_in)


def test_cornering_stiffness_corrections_chapter_v():
    cs = REPORT["cornering_stiffness"]
    f, c = load_corrected_cornering_stiffness(127.5, 167.0, 155.0)
    assert f == pytest.approx(0.928, abs=5e-4)
    assert c == pytest.approx(118.33, abs=0.02)  # report: .928 * 127.5 = 118.33
    # report: .931 * 144 = 134.0 (its factor is a slip: 154/165 = 0.933, see errata)
    assert cs["ford"]["factor_printed"] * cs["ford"]["table_lbf_per_deg"] == pytest.approx(
        134.0, abs=0.1
    )
    f2, c2 = load_corrected_cornering_stiffness(144.0, 165.0, 154.0)
    assert f2 == pytest.approx(0.933, abs=5e-4)
    assert broadside().ford.cornering_stiffness_lbf_per_deg == (134.0,) * 4


def test_weight_constructor_divides_by_386_4():
    v = Vehicle.from_weight(
        name="w",
        weight_lbf=3864.0,
        a_in=50,
        b_in=60,
        tread_in=60,
        front_bumper_in=90,
        rear_bumper_in=100,
        width_in=70,
    )
    assert v.mass == pytest.approx(10.0)
    assert v.yaw_inertia == pytest.approx(box_yaw_inertia(10.0, 190.0, 70.0))
    assert "estimated" in v.yaw_inertia_source


@pytest.mark.parametrize("psi", [0.0, 4.0, -7.0])
def test_rear_wheel_polar_eqs_3_2_to_3_4_match_positions(psi):
    v = chev(rear_steer_deg=psi)
    r, phi = v.wheel_polar()
    pos = v.wheel_positions_in()
    # eq 3-1 geometry: RF at r_f(cos(-φ_f), sin(-φ_f)); RR at -r_3(cos φ_3, sin φ_3)
    assert pos[0] == pytest.approx([r[0] * math.cos(phi[0]), -r[0] * math.sin(phi[0])])
    assert pos[2] == pytest.approx([-r[2] * math.cos(phi[2]), -r[2] * math.sin(phi[2])])
    assert pos[3] == pytest.approx([-r[3] * math.cos(phi[3]), r[3] * math.sin(phi[3])])
    half = v.tread_in / 2
    p = math.radians(psi)
    assert math.tan(phi[2]) == pytest.approx(half * math.cos(p) / (v.b_in - half * math.sin(p)))
    assert math.tan(phi[3]) == pytest.approx(half * math.cos(p) / (v.b_in + half * math.sin(p)))
    # the rear axle keeps its length when rotated
    assert np.hypot(*(pos[2] - pos[3])) == pytest.approx(v.tread_in)


def test_outline_has_vehicle_dimensions():
    v = chev()
    o = v.outline_ft(10.0, 5.0, 90.0)
    assert np.hypot(*(o[0] - o[3])) == pytest.approx(v.length_in / 12)
    assert np.hypot(*(o[0] - o[1])) == pytest.approx(v.width_in / 12)


@pytest.mark.parametrize(
    "kw, word",
    [
        (dict(mass=0.0), "mass"),
        (dict(mass=-3.0), "mass"),
        (dict(tread_in=0.0), "tread_in"),
        (dict(a_in=float("inf")), "a_in"),
        (dict(b_in=float("nan")), "b_in"),
        (dict(yaw_inertia=-1.0), "yaw_inertia"),
        (dict(yaw_inertia=0.0), "yaw_inertia"),
        (dict(cornering_stiffness_lbf_per_deg=(100, 100, 0, 100)), "cornering_stiffness"),
        (dict(rear_steer_deg=60), "rear_steer_deg"),
    ],
)
def test_bad_vehicle_data_is_rejected_with_name_and_unit(kw, word):
    with pytest.raises(ValueError, match=word) as e:
        chev(**kw)
    assert "range" in str(e.value) or "finite" in str(e.value)


def test_replaced_copy_does_not_share_wheel_geometry():
    import dataclasses

    case = broadside()
    before = case.simulate(1).rest_heading_deg
    bent = dataclasses.replace(case.ford, rear_steer_deg=4.0)
    assert not np.allclose(bent.wheel_positions_in(), case.ford.wheel_positions_in())
    assert case.simulate(1).rest_heading_deg == before

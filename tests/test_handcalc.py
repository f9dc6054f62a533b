"""Hand calculations: eq 5-1, eqs 6-1/6-2, weighted friction."""

import pytest

from masslib import units
from masslib.cases import broadside
from masslib.physics import handcalc
from masslib.validate import InputError


def test_eq_5_1_chevrolet_and_ford():
    chev, ford = broadside().hand_calculation()
    assert chev == pytest.approx(44.0, abs=0.05)  # eq 5-1: 64.6 ft/s = 44.0 mph
    assert ford == pytest.approx(42.3, abs=0.05)  # eq 5-1: 62 ft/s = 42.3 mph
    assert units.mph_to_ft_s(chev) == pytest.approx(64.6, abs=0.05)


def test_weighted_friction_two_thirds_asphalt():
    assert handcalc.weighted_friction((0.75, 0.45), (2, 1)) == pytest.approx(0.65)
    assert handcalc.weighted_friction((0.75, 0.45), (61.3, 30.7)) == pytest.approx(0.65, abs=1e-3)


def test_skid_constant_conventions():
    assert units.SKID_CONSTANT_EXACT == pytest.approx(29.94, abs=0.005)  # errata eq 6-2
    s30 = handcalc.skid_speed_mph(100, 0.7, constant=30)
    s = handcalc.skid_speed_mph(100, 0.7)
    assert s30 == pytest.approx((30 * 70) ** 0.5)
    assert s / s30 == pytest.approx((29.94 / 30) ** 0.5, abs=1e-4)
    # the exact constant agrees with v²/(2 f g)
    d = handcalc.stopping_distance_ft(s, 0.7)
    assert d == pytest.approx(100.0, rel=1e-12)
    assert handcalc.drag_factor_from_skid(s, 100) == pytest.approx(0.7)


def test_drag_factor_from_skid_is_the_skid_labs_mu_from_skid():
    from masslib.skidlab import analysis

    assert analysis.mu_from_skid is handcalc.drag_factor_from_skid
    # the inverse of skid_speed_mph over the same distances, 0 … 2000 ft
    s = handcalc.skid_speed_mph(2000, 0.5)
    assert handcalc.drag_factor_from_skid(s, 2000) == pytest.approx(0.5)
    with pytest.raises(InputError, match=r"distance_ft.*2000"):
        handcalc.drag_factor_from_skid(s, 2000.5)


def test_combined_and_remaining_speed():
    assert handcalc.combined_speed_mph(30, 40) == pytest.approx(50)
    s0 = handcalc.combined_speed_mph(handcalc.skid_speed_mph(65, 0.7), 15)
    assert handcalc.speed_after_skid_mph(s0, 65, 0.7) == pytest.approx(15)
    assert handcalc.speed_after_skid_mph(10, 200, 0.7) == 0.0


@pytest.mark.parametrize(
    "call, word",
    [
        (lambda: handcalc.skid_speed_mph(-5, 0.7), "distance_ft"),
        (lambda: handcalc.skid_speed_mph(50, 3), "drag_factor"),
        (lambda: handcalc.skid_speed_mph(50, 0.7, constant=15), "constant"),
        (lambda: handcalc.separation_speed_mph(float("nan"), 50), "mu"),
        (lambda: handcalc.weighted_friction((0.7,), (1, 2)), "same number"),
        (lambda: handcalc.weighted_friction((0.7, 0.4), (0, 0)), "distances_ft"),
        (lambda: handcalc.drag_factor_from_skid(30, 0), "distance_ft"),
    ],
)
def test_bad_hand_input(call, word):
    with pytest.raises(ValueError, match=word):
        call()

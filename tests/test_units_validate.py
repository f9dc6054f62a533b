"""The unit module and the input checks every module relies on."""

import math

import pytest
from hypothesis import given
from hypothesis import strategies as st

from masslib import units, validate


def test_constants():
    assert units.IN_S_PER_MPH == pytest.approx(17.6)
    assert units.FT_S_PER_MPH == pytest.approx(22 / 15)
    assert units.G_IN_S2 == 386.4  # chapter V weight-to-mass factor
    assert units.weight_to_mass(386.4) == pytest.approx(1.0)


@given(st.floats(-1e6, 1e6))
def test_round_trips(x):
    assert units.in_s_to_mph(units.mph_to_in_s(x)) == pytest.approx(x, abs=1e-9)
    assert units.rad_to_deg(units.deg_to_rad(x)) == pytest.approx(x, abs=1e-6)
    assert units.in_to_ft(units.ft_to_in(x)) == pytest.approx(x)


def test_messages_name_parameter_unit_and_range():
    with pytest.raises(validate.InputError, match=r"mu = 3 .*accepted range \[0, 2\]"):
        validate.in_range("mu", 3.0, "", 0, 2)
    with pytest.raises(ValueError, match=r"dt_s = 0 s is outside the accepted range \(0, 0.1\] s"):
        validate.in_range("dt_s", 0.0, "s", 0.0, 0.1, lo_open=True)
    with pytest.raises(ValueError, match="not finite"):
        validate.finite("x_ft", math.nan, "ft")
    with pytest.raises(ValueError, match="must be a number"):
        validate.finite("x_ft", "abc", "ft")
    assert validate.per_wheel("mu", 0.5, "", 0, 2) == (0.5,) * 4
    with pytest.raises(ValueError, match="4 values"):
        validate.per_wheel("mu", (0.5, 0.4), "", 0, 2)


def test_array_range_test_agrees_with_the_scalar_check():
    # validate.inside is the array form of within's test (batch, Monte Carlo, CRASH use it)
    import numpy as np

    from masslib import limits, validate

    for limit in (limits.SPEED_MPH, limits.MASS_LBF_S2_IN, limits.T_END_S):
        xs = np.array([-1.0, 0.0, 1e-9, 50.0, 200.0, 200.5, 500.0, 600.0, np.nan, np.inf])
        mask = validate.inside(xs, limit)
        for x, ok in zip(xs, mask):
            try:
                validate.within("x", x, limit)
                scalar_ok = True
            except validate.InputError:
                scalar_ok = False
            assert bool(ok) == scalar_ok, (limit, x)


def test_within_all_names_the_first_bad_element_and_the_range():
    import numpy as np
    import pytest

    from masslib import limits, validate

    ok = validate.within_all("speed_mph", [10, 20.5], limits.SPEED_MPH)
    assert isinstance(ok, np.ndarray) and ok.tolist() == [10.0, 20.5]
    with pytest.raises(
        validate.InputError, match=r"variant 2: speed_mph = 250 mph .*\[0, 200\] mph"
    ):
        validate.within_all("speed_mph", [10, 20, 250, np.nan], limits.SPEED_MPH)

"""Lesson 03 tire panels: controls redraw the picture; read-outs follow masslib.physics.tire."""

import math

import pytest

from masslib.interactive.tire import (
    DEFAULT_LOAD_LBF,
    build_friction_circle,
    build_lateral_curve,
    saturation_slip_deg,
    wheel_forces,
)
from masslib.physics import tire


def test_wheel_forces_returns_the_requested_slip_angle_eq_3_14():
    for a in (-40.0, -5.0, 0.0, 3.0, 25.0):
        assert wheel_forces(a, 0.0, 0.75)[2] == pytest.approx(a, abs=1e-9)


def test_locked_wheel_readout_shows_full_mu_w():
    panel = build_friction_circle()
    before = panel.png()
    panel.controls["tractive_effort_pct"].value = -100.0
    assert panel.png() != before
    fmax = 0.75 * DEFAULT_LOAD_LBF  # 721.5 lbf
    assert "locked wheel" in panel.readout.value
    assert f"|F| = {fmax:.0f} lbf" in panel.readout.value


def test_slip_slider_changes_lateral_force_as_tire_forces():
    panel = build_friction_circle(tractive_effort_pct=0.0, slip_angle_deg=2.0)
    before = panel.png()
    panel.controls["slip_angle_deg"].value = 8.0
    assert panel.png() != before
    fc, fl, _ = tire.tire_forces(
        528.0 * math.cos(math.radians(-8.0)),
        528.0 * math.sin(math.radians(-8.0)),
        0.0,
        DEFAULT_LOAD_LBF,
        0.75,
        0.0,
        118.33,
        0.0,
    )
    assert fc == 0.0
    assert f"F_L = {fl:.0f} lbf" in panel.readout.value


def test_braking_limit_is_mu_w_cos_alpha():
    panel = build_friction_circle(tractive_effort_pct=-95.0, slip_angle_deg=30.0, mu=0.8)
    limit = 0.8 * DEFAULT_LOAD_LBF * math.cos(math.radians(30.0))  # 666.5 lbf
    assert f"braking limit μW·cos α = {limit:.0f} lbf" in panel.readout.value
    fc = wheel_forces(30.0, -95.0, 0.8)[0]
    assert fc == pytest.approx(-limit)  # 95 % of μW is above the limit: clipped


def test_spinning_wheel_has_no_lateral_force():
    panel = build_friction_circle()
    panel.set(tractive_effort_pct=100.0, slip_angle_deg=10.0)
    assert "F_L = 0 lbf" in panel.readout.value


def test_lateral_curve_braking_lowers_the_curve():
    panel = build_lateral_curve()
    free = panel.readout.value
    before = panel.png()
    panel.controls["tractive_effort_pct"].value = -60.0
    assert panel.png() != before
    f5 = wheel_forces(5.0, -60.0, 0.75)[1]
    assert f"|F_L| = {f5:.0f} lbf with effort -60 %" in panel.readout.value
    assert f5 < wheel_forces(5.0, 0.0, 0.75)[1]
    assert panel.readout.value != free


def test_saturation_slip_is_three_times_remaining_over_c_eq_3_21():
    # β = C α / √((μW)² − F_C²) = 3
    a = saturation_slip_deg(0.75, 962.0, 0.0, 118.33)
    assert a == pytest.approx(3 * 721.5 / 118.33)
    assert tire.lateral_force_ratio(118.33 * a / 721.5) == pytest.approx(1.0)

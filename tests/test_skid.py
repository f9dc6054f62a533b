"""Skid-test analysis (chapter VI): recalibration, integration, site curves, μ(V).

All accelerometer data here is synthetic (the emulator of
masslib.devices.skid_logger.accelerometer), so the truth is known.
"""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from masslib.devices.skid_logger import accel_physics as phys
from masslib.devices.skid_logger.accelerometer import SITE_ONE, SITE_TWO, LoggerUnit, SkidRun
from masslib.physics import handcalc
from masslib.physics.tire import FrictionCurve
from masslib.skidlab import analysis as skid
from masslib.skidlab import record, signal, site
from masslib.skidlab.record import RamImageError
from masslib.units import G_FT_S2
from masslib.validate import InputError

SITE_TWO_RUNS = [(40.55, 2.80), (43.45, 2.62), (44.6, 2.37)]


def field_test(site, speed, volts, seed, **bounce):
    u = LoggerUnit(seed=seed, one_g_volts=volts)
    img = u.field_test(SkidRun(site, speed, seed=seed + 50, **bounce))
    return img, u.truth


@pytest.fixture(scope="module")
def site_two():
    out = []
    for k, (v, volts) in enumerate(SITE_TWO_RUNS):
        img, truth = field_test(SITE_TWO, v, volts, 10 + k, bounce_drop_prob=0.08, bounce_blanks=4)
        out.append((skid.analyze_ram_image(img, skid_length_ft=truth.skid_mark_ft), truth))
    return out


# --- formulas ------------------------------------------------------------


def test_eq_6_2_mu_from_skid_length():
    assert skid.mu_from_skid(30, 40, constant=30) == pytest.approx(0.75)  # eq 6-2 as printed
    assert skid.mu_from_skid(30, 40) == pytest.approx(900 / (29.94 * 40), rel=1e-3)
    # eq 6-1 in ft/s gives the same number
    v = 30 * 22 / 15
    assert skid.mu_from_skid(30, 40) == pytest.approx(v * v / (2 * G_FT_S2 * 40))
    with pytest.raises(InputError, match="distance_ft"):
        skid.mu_from_skid(30, 0)
    # one function with the hand calculation, so one domain: skids up to 2000 ft
    assert skid.mu_from_skid is handcalc.drag_factor_from_skid
    with pytest.raises(InputError, match=r"distance_ft.*ft.*2000"):
        skid.mu_from_skid(30, 2500)


def test_mu_from_calibration_bytes():
    assert skid.mu_series([0x0A, 0x6C, 0xCD], 0x0A, 0xCD) == pytest.approx([0.0, 98 / 195, 1.0])
    with pytest.raises(InputError, match="one_g"):
        skid.mu_series([1], 0x20, 0x20)


def test_eq_6_12_filter():
    assert signal.filter_alpha_exact() == pytest.approx(0.005 / 0.105)  # errata: not 1/20
    assert signal.FILTER_ALPHA_REPORT == 0.05
    step = signal.first_order_filter(np.r_[0.0, np.ones(60)])
    n = np.arange(61)
    assert step == pytest.approx(np.where(n == 0, 0.0, 1 - 0.95**n))
    assert signal.first_order_filter([3.0, 3.0]) == pytest.approx([3.0, 3.0])  # starts at X(0)
    assert signal.first_order_filter([]).size == 0
    with pytest.raises(InputError, match="alpha"):
        signal.first_order_filter([1.0], alpha=0.0)
    # the analysis module re-exports the same objects
    assert skid.first_order_filter is signal.first_order_filter
    assert skid.filter_alpha_exact is signal.filter_alpha_exact


def test_moving_average_is_centred():
    assert signal.moving_average([0.0, 3.0, 0.0, 3.0, 0.0], 3) == pytest.approx(
        [1.5, 1.0, 2.0, 1.0, 1.5]
    )
    with pytest.raises(InputError, match="samples"):
        signal.moving_average([1.0, 2.0], 0)


def test_fifth_wheel_factor_in_analysis():
    assert record.fifth_wheel_speed_mph(10.3426) == pytest.approx(1.0, abs=1e-5)
    assert record.fifth_wheel_speed_mph(413.7) == pytest.approx(40.0, abs=1e-3)
    assert isinstance(record.fifth_wheel_speed_mph(413.7), float)
    assert record.fifth_wheel_speed_mph([0.0, 103.426]) == pytest.approx([0.0, 10.0], abs=1e-4)
    assert skid.fifth_wheel_speed_mph is record.fifth_wheel_speed_mph
    for bad in (-1.0, float("nan"), [1.0, float("inf")]):
        with pytest.raises(InputError, match="pulses_per_s"):
            record.fifth_wheel_speed_mph(bad)


# --- one test --------------------------------------------------------------


def test_recalibration_recovers_true_onset_speed(site_two):
    for a, truth in site_two:
        assert abs(a.onset_speed_mph.mid - truth.onset_speed_mph) <= 0.5
        assert a.onset_speed_mph.low >= a.recorded_speed_mph - 1e-9
        assert a.onset_speed_mph.high <= a.recorded_speed_mph + 0.99 + 1e-9


def test_double_integration_recovers_stopping_distance(site_two):
    for a, truth in site_two:
        assert a.distance_ft == pytest.approx(truth.stopping_distance_ft, rel=0.02)
        lo, hi = a.distance_range_ft
        assert lo <= a.distance_ft <= hi


def test_one_g_range_is_exactly_the_bytes_that_fit(site_two):
    a, _ = site_two[0]
    z = a.zero_g
    area = np.sum(a.mu_t[: a.stop_index + 100]) * (a.one_g_exact - z)

    def speed(one):  # the rectangle rule is close enough to tell the band's edges apart
        return area * 0.005 * G_FT_S2 / (one - z) * 15 / 22

    lo, hi = a.one_g_range
    assert lo <= hi
    for c in range(lo, hi + 1):
        assert a.recorded_speed_mph - 0.05 <= speed(c) <= a.recorded_speed_mph + 1.04
    assert speed(lo - 1) > a.recorded_speed_mph + 0.99 - 0.05
    assert speed(hi + 1) < a.recorded_speed_mph + 0.05


def test_field_calibration_underestimates_speed(site_two):
    # the dynamic gain error (damper C, k = 0.86): integral of the raw data too low
    for a, truth in site_two:
        assert a.onset_speed_initial_mph < a.recorded_speed_mph
        assert a.one_g_range.high < a.initial_one_g
        assert a.onset_speed_initial_mph / truth.onset_speed_mph == pytest.approx(0.86, abs=0.03)


def test_energy_cross_integration_matches_single_integral(site_two):
    # eqs 6-13, 6-14
    for a, _ in site_two:
        assert a.energy_speed_mph == pytest.approx(a.single_speed_mph, abs=0.01)


def test_filtered_data_lags(site_two):
    # eq 6-12 delays the deceleration by about (1 − α)/α samples, so the car seems
    # to keep its speed longer: extra distance ≈ V0·0.095 s
    for a, _ in site_two:
        lag_s = (1 - a.filter_alpha) / a.filter_alpha * 0.005
        extra = a.distance_filtered_ft - a.distance_ft
        assert extra == pytest.approx(a.single_speed_mph * 22 / 15 * lag_s, rel=0.15)


def test_fifth_wheel_lost_pulses_detected(site_two):
    for a, truth in site_two:
        assert a.wheel_distance_ft < a.distance_ft
        assert a.lost_pulses_estimate == pytest.approx(truth.lost_pulses, abs=12)
        assert a.lost_pulse_gaps
        assert a.wheel_energy_speed_mph.high < a.onset_speed_mph.low  # Table 6-2 row 7


def test_no_lost_pulses_without_bounce():
    img, truth = field_test(SITE_ONE, 35.4, 4.0, 3)
    a = skid.analyze_ram_image(img)
    assert a.lost_pulse_gaps == [] and a.lost_pulses_estimate == 0.0
    assert a.wheel_distance_ft == pytest.approx(truth.stopping_distance_ft, abs=0.3)


def test_table_6_2_row_layout(site_two):
    a, _ = site_two[0]
    rows = a.table()
    assert [r[0][:2] for r in rows] == ["1.", "2.", "3.", "4.", "5.", "6.", "7.", "8."]
    assert rows[0][1] == "40 MPH" and rows[1][1] == f"{a.initial_one_g:02X}"
    assert rows[2][1] == f"{a.one_g_range.high:02X} - {a.one_g_range.low:02X}"
    text = site.format_results_table([x for x, _ in site_two], "SITE TWO (synthetic)")
    assert "Calibration Range Adjust" in text and text.count("MPH") >= 9


def test_speed_override_and_incomplete_skid():
    img, _ = field_test(SITE_ONE, 40.5, 4.0, 4)
    a = skid.analyze_ram_image(img, recorded_speed_mph=41)
    assert a.recorded_speed_mph == 41 and a.onset_speed_mph.low >= 41
    slick = phys.Surface("slick", "synthetic μ 0.5", mu_base=0.5)
    img, _ = field_test(slick, 62.0, 4.0, 5)
    a = skid.analyze_ram_image(img)
    assert not a.complete and any("outlasted" in w for w in a.warnings)


def test_analysis_as_dict_is_json_ready(site_two):
    import json

    d = site_two[0][0].as_dict()
    assert json.loads(json.dumps(d))["one_g_range"] == list(site_two[0][0].one_g_range)


# --- site: curve, Fig. 6-33, μ(V) -------------------------------------------


def true_distance_to_stop(surface, v_mph):
    v = np.linspace(1e-3, v_mph * 22 / 15, 3000)
    return float(np.trapezoid(v / (surface.mu(v * 15 / 22) * G_FT_S2), v))


def test_site_curve_follows_the_surface(site_two):
    curve = site.site_curve([a for a, _ in site_two])
    assert curve.max_tested_mph == pytest.approx(max(a.speed_mph_t[0] for a, _ in site_two))
    assert np.all(np.diff(curve.distance_ft) >= 0)
    for v in (15.0, 30.0):
        assert curve.distance_at(v)[0] == pytest.approx(
            true_distance_to_stop(SITE_TWO, v), rel=0.04
        )


def test_fig_6_33_estimate_and_extrapolation_flag(site_two):
    curve = site.site_curve([a for a, _ in site_two])
    est = site.estimate_onset_speed(curve, 65.0, 15.0)
    assert not est.extrapolated
    assert est.total_distance_ft == pytest.approx(est.impact_distance_ft + 65.0)
    assert curve.distance_at(est.speed_mph)[0] == pytest.approx(est.total_distance_ft, abs=0.5)
    far = site.estimate_onset_speed(curve, 200.0, 20.0)
    assert far.extrapolated and far.speed_mph > curve.max_tested_mph
    assert "EXTRAPOLATED" in far.text()


def test_measured_friction_curve_for_traject(site_two):
    curve = site.measured_friction_curve([a for a, _ in site_two])
    assert isinstance(curve, FrictionCurve)
    assert curve.source == "measured (synthetic skid tests)"
    for v in (8.0, 20.0, 35.0):
        assert curve(v) == pytest.approx(SITE_TWO.mu(v), abs=0.04)
    assert curve(5.0) > curve(40.0) + 0.1  # rises at low speed on the polished site


def test_measured_curve_drives_traject(site_two):
    trajectory = pytest.importorskip("masslib.physics.trajectory")
    vehicle_mod = pytest.importorskip("masslib.physics.vehicle")
    curve = site.measured_friction_curve([a for a, _ in site_two])
    car = vehicle_mod.Vehicle.from_weight(
        name="test car (synthetic)",
        weight_lbf=4000,
        a_in=55.0,
        b_in=59.0,
        tread_in=62.0,
        front_bumper_in=100.0,
        rear_bumper_in=110.0,
        width_in=78.0,
        cornering_stiffness_lbf_per_deg=(150,) * 4,
    )
    traj = trajectory.simulate(
        car, speed_mph=30.0, heading_deg=0.0, tractive_effort_pct=(-100,) * 4, mu=curve
    )
    assert traj.stopped
    assert traj.distance_ft == pytest.approx(true_distance_to_stop(SITE_TWO, 30.0), rel=0.06)


# --- fuzzing -------------------------------------------------------------------


@pytest.fixture(scope="module")
def good_image():
    return field_test(SITE_TWO, 30.5, 3.0, 7)[0]


@settings(max_examples=40, deadline=None)
@given(data=st.data())
def test_fuzz_analysis_raises_only_documented_errors(good_image, data):
    kind = data.draw(st.sampled_from(["random", "flips", "cut"]))
    if kind == "random":
        blob = data.draw(st.binary(min_size=0, max_size=3100))
    elif kind == "flips":
        blob = bytearray(good_image)
        for pos in data.draw(st.lists(st.integers(0, 3009), max_size=20)):
            blob[pos] ^= 1 << data.draw(st.integers(0, 7))
        blob = bytes(blob)
    else:
        blob = good_image[: data.draw(st.integers(0, 3010))]
    try:
        a = skid.analyze_ram_image(blob)
    except (RamImageError, InputError):
        return
    assert math.isfinite(a.distance_ft) and a.mu_t.size == 1000


# --- lesson widgets -------------------------------------------------------------


def test_recalibration_panel_reacts():
    from masslib.cases.skidtest import skid_site_two
    from masslib.interactive.skid import recalibration_panel

    s = skid_site_two()
    p = recalibration_panel(s)
    before = p.png()
    assert "outside" in p.readout.value  # field calibration misses the band
    lo, hi = s.tests[0].analysis.one_g_range
    p.set(one_g=lo)
    assert p.png() != before and "inside" in p.readout.value
    p.set(test=2, filtered=True, alpha=0.1)
    assert "test 2" in p.figure.axes[0].get_title()


def test_site_estimate_panel_reacts():
    from masslib.interactive.skid import site_estimate_panel

    p = site_estimate_panel()
    before, text = p.png(), p.readout.value
    p.set(skid_length_ft=240.0)
    assert p.png() != before and "EXTRAPOLATED" in p.readout.value
    assert "EXTRAPOLATED" not in text


def test_record_without_valid_one_g_still_recalibrates():
    img = bytearray(field_test(SITE_TWO, 35.5, 3.0, 8)[0])
    img[2] = 0x05  # one g below zero g (e.g. EX run without CAL)
    a = skid.analyze_ram_image(bytes(img))
    assert a.mu_t_initial is None and a.onset_speed_initial_mph is None
    assert any("one g" in w for w in a.warnings)
    assert 35.0 <= a.onset_speed_mph.low <= a.onset_speed_mph.high <= 35.99
    with pytest.raises(InputError, match="recorded_speed_mph"):
        skid.analyze_ram_image(bytes(img), recorded_speed_mph=0)


def test_keypad_panel_presses_keys():
    from masslib.interactive.skid import keypad_panel

    p = keypad_panel(seed=3)
    blank = p.png()
    assert p.unit.display == "8000FB"
    p.buttons["CAL"].click()
    assert p.unit.display.startswith("8002") and p.png() != blank
    p.controls["site"].value = "one"
    p.controls["speed_mph"].value = 30.5
    p.buttons["EX"].click()
    assert p.unit.display_log[-1] == "   030" and p.unit.truth.surface.name == "site one"
    for k in "8001":
        p.buttons[k].click()
    assert p.unit.display == f"8001{p.unit.read(0x8001):02X}"
    assert "8001" in p.log.value

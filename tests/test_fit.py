"""Automatic fitting (issue 7): broadside from a cold start, synthetic recovery, bad input."""

import math

import numpy as np
import pytest

from masslib.cases import broadside
from masslib.physics import trajectory
from masslib.physics.vehicle import Vehicle
from masslib.studies import fit
from masslib.studies.fit import RestMeasurement, SeparationState

CAR = Vehicle.from_mass(
    name="synthetic car",
    mass=9.96,
    a_in=58.1,
    b_in=60.7,
    tread_in=60.0,
    front_bumper_in=97.3,
    rear_bumper_in=115.9,
    width_in=79.6,
    cornering_stiffness_lbf_per_deg=118.33,
)


@pytest.fixture(scope="module")
def broadside_fit():
    return fit.fit_broadside()


def test_broadside_cold_start_reaches_scene_rest_positions(broadside_fit):
    # cold start: eq 5-1 hand-calculation speeds 44.0 and 42.3 mph
    case = broadside()
    start = fit.cold_start(case)
    assert start[0].speed_mph == pytest.approx(44.0, abs=0.1)
    assert start[1].speed_mph == pytest.approx(42.3, abs=0.1)
    best = broadside_fit.best
    for j in (0, 1):
        miss = math.hypot(
            best.rest_ft[j][0] - case.scene.rest_ft[j][0],
            best.rest_ft[j][1] - case.scene.rest_ft[j][1],
        )
        assert miss < 1.0
        assert abs(best.rest_heading_deg[j] - case.scene.rest_heading_deg[j]) < 2.0


def test_broadside_verdict_ford_rear_wheels_must_be_locked(broadside_fit):
    r = broadside_fit
    assert r.decided and not r.poor
    assert r.best.label == "Ford rear wheels locked"
    assert r.fits["Ford rear wheels locked"].good
    assert not r.fits["Ford rear wheels free"].good
    assert "'Ford rear wheels locked' must hold" in r.verdict


def test_broadside_fit_chains_into_crash_near_table_5_10(broadside_fit):
    # Table 5-9 separation (30, 40 mph; -11, 25 deg/s) and Table 5-10 impact speeds (68.2, 4.78)
    best = broadside_fit.best
    assert best.separation[0].speed_mph == pytest.approx(30.0, abs=0.2)
    assert best.separation[1].speed_mph == pytest.approx(40.0, abs=0.2)
    assert best.separation[0].yaw_rate_deg_s == pytest.approx(-11.0, abs=1.0)
    assert best.separation[1].yaw_rate_deg_s == pytest.approx(25.0, abs=1.0)
    v = broadside_fit.impact.impact_speed_mph
    assert v[0] == pytest.approx(68.2, abs=0.3)
    assert v[1] == pytest.approx(4.78, abs=0.3)


def test_fit_records_its_iterations(broadside_fit):
    its = broadside_fit.iterations
    assert len(its) >= 5
    assert [it.number for it in its] == list(range(1, len(its) + 1))
    assert its[0].separation[0].speed_mph == pytest.approx(44.0, abs=0.1)
    assert its[-1].cost < 1e-2 * its[0].cost
    assert len(its[0].rest_ft) == 2
    # every TRAJECT run is counted: 2 per evaluation, 2 + 6 per finite-difference Jacobian
    best = broadside_fit.best
    assert best.runs == 2 * len(its) + 8 * best.njev


def test_zero_yaw_cold_start_lands_on_the_other_branch():
    # rest positions alone admit a second separation state; the impact-point condition
    # shows it up (larger residual), and CRASH then gives a very different Ford speed
    case = broadside()
    r = fit.fit_broadside(
        start=fit.cold_start(case, yaw="zero"),
        hypotheses={"locked": fit.FORD_REAR_HYPOTHESES["Ford rear wheels locked"]},
    )
    assert max(r.best.miss_ft) < 1.0
    assert r.best.max_sigma > 0.5
    assert r.impact.impact_speed_mph[1] < 3.0


def synthetic_case(truth, *, te, mu=0.7, zones=None, sigma_ft=0.3, sigma_heading_deg=1.0):
    run = dict(
        vehicle=CAR,
        heading_deg=10.0,
        x_ft=0.0,
        y_ft=0.0,
        tractive_effort_pct=te,
        mu=mu,
        c_mu=-0.0002,
        zones=zones,
    )
    tr = trajectory.simulate(
        **run, speed_mph=truth[0], velocity_direction_deg=truth[1], yaw_rate_deg_s=truth[2]
    )
    meas = RestMeasurement(
        tr.rest_position_ft, tr.rest_heading_deg, sigma_ft, sigma_heading_deg, source="synthetic"
    )
    return run, meas, tr


def test_synthetic_recovery_locked_slide():
    # synthetic: all wheels locked, moderate spin; start far off
    truth = (38.0, 25.0, 30.0)
    run, meas, _ = synthetic_case(truth, te=-100.0)
    r = fit.fit_separation([run], [meas], [(50.0, 10.0, 0.0)])
    assert r.decided and not r.poor
    got = r.best.separation[0].as_tuple()
    assert got[0] == pytest.approx(truth[0], abs=0.3)
    assert got[1] == pytest.approx(truth[1], abs=0.5)
    assert max(r.best.miss_ft) < 0.05


def test_synthetic_recovery_picks_the_right_wheel_hypothesis():
    # synthetic: front wheels locked, rears free, a grass zone; the fit must reject
    # the "all free" hypothesis and recover the speed
    grass = trajectory.Zone(boundary_ft=((-50.0, 30.0), (100.0, 30.0)), mu=0.4, name="grass")
    truth = (35.0, 15.0, -20.0)
    run, meas, _ = synthetic_case(truth, te=(-100, -100, 0, 0), zones=[grass])
    hyp = {
        "front wheels locked": [{"tractive_effort_pct": (-100, -100, 0, 0)}],
        "no wheel locked": [{"tractive_effort_pct": (0, 0, 0, 0)}],
    }
    r = fit.fit_separation([run], [meas], [(45.0, 20.0, 0.0)], hypotheses=hyp)
    assert r.decided and r.best.label == "front wheels locked"
    assert not r.fits["no wheel locked"].good
    assert r.best.separation[0].speed_mph == pytest.approx(truth[0], abs=0.5)


def test_synthetic_case_the_data_cannot_decide():
    # synthetic: a straight slide, no spin.  Four wheels locked at 30 mph or only the
    # fronts locked at a lower speed (half the braking) stop at the same place and heading.
    truth = (30.0, 10.0, 0.0)
    run, meas, _ = synthetic_case(truth, te=-100.0)
    hyp = {
        "all four locked": [{"tractive_effort_pct": -100.0}],
        "front wheels locked": [{"tractive_effort_pct": (-100, -100, 0, 0)}],
    }
    r = fit.fit_separation([run], [meas], [(35.0, 12.0, 0.0)], hypotheses=hyp)
    assert not r.decided and not r.poor
    assert "cannot decide" in r.verdict
    assert "'all four locked'" in r.verdict and "'front wheels locked'" in r.verdict
    a = r.fits["all four locked"].separation[0].speed_mph
    b = r.fits["front wheels locked"].separation[0].speed_mph
    assert a == pytest.approx(30.0, abs=0.3) and b < a - 3.0  # less braking, lower speed


def test_impossible_rest_position_is_a_flagged_poor_fit():
    # 3000 ft from the separation point: beyond any slide from 150 mph at mu 0.7
    run = dict(vehicle=CAR, heading_deg=0.0, x_ft=0.0, y_ft=0.0, tractive_effort_pct=-100.0, mu=0.7)
    meas = RestMeasurement((3000.0, 0.0), 0.0, 1.0, 2.0)
    r = fit.fit_separation([run], [meas], [(40.0, 0.0, 0.0)])
    assert r.poor and not r.best.good
    assert "no separation state reproduces" in r.verdict
    assert "at its bound" in r.verdict


def test_conflicting_constraints():
    case = broadside()
    # crossed bounds: a clear error
    with pytest.raises(ValueError, match="lower bound must be below"):
        fit.fit_broadside(bounds={"speed_mph": (60.0, 50.0)})
    # a start outside the bounds
    with pytest.raises(ValueError, match="outside the bounds"):
        fit.fit_broadside(bounds={"speed_mph": (50.0, 60.0)})
    # bounds that exclude every solution: flagged as a poor fit
    start = [
        SeparationState(55.0, s.velocity_direction_deg, s.yaw_rate_deg_s)
        for s in fit.cold_start(case)
    ]
    r = fit.fit_broadside(
        start=start,
        bounds={"speed_mph": (50.0, 60.0)},
        hypotheses={"locked": fit.FORD_REAR_HYPOTHESES["Ford rear wheels locked"]},
    )
    assert r.poor and "POOR FIT" in str(r)
    # an impact point 30 ft to the side of the impulse line conflicts with the rest positions
    r = fit.fit_broadside(
        hypotheses={"locked": fit.FORD_REAR_HYPOTHESES["Ford rear wheels locked"]},
        impact_point_ft=(30.0, 0.0),
    )
    assert r.poor


@pytest.mark.parametrize(
    "kw, word",
    [
        (dict(rest_ft=(1.0, float("nan")), rest_heading_deg=0.0), "rest_ft"),
        (dict(rest_ft=(1.0, 2.0), rest_heading_deg=0.0, sigma_ft=0.0), "sigma_ft"),
        (dict(rest_ft=(1.0, 2.0), rest_heading_deg=0.0, sigma_heading_deg=-1.0), "sigma_heading"),
        (dict(rest_ft=5.0, rest_heading_deg=0.0), "rest_ft"),
    ],
)
def test_bad_measurements_raise(kw, word):
    with pytest.raises(ValueError, match=word):
        RestMeasurement(**kw)


def test_bad_call_raises():
    run = dict(vehicle=CAR, heading_deg=0.0, x_ft=0.0, y_ft=0.0)
    meas = RestMeasurement((50.0, 0.0), 0.0)
    with pytest.raises(ValueError, match="speed_mph"):
        fit.fit_separation([dict(run, speed_mph=30.0)], [meas], [(30.0, 0.0, 0.0)])
    with pytest.raises(ValueError, match="one entry per vehicle"):
        fit.fit_separation([run], [meas, meas], [(30.0, 0.0, 0.0)])
    with pytest.raises(ValueError, match="impact_point_ft"):
        fit.fit_separation([run], [meas], [(30.0, 0.0, 0.0)], impact_point_ft=(0.0, 0.0))
    assert np.isfinite(
        fit.fit_separation(
            [dict(run, tractive_effort_pct=-100.0)], [meas], [(30.0, 0.0, 0.0)]
        ).best.max_sigma
    )

"""Monte Carlo ranges (issue 7): reproducible with a seed, sensible, and bad input rejected."""

import numpy as np
import pytest

from masslib.studies import uncertainty as u


@pytest.fixture(scope="module")
def chain():
    return u.build_chain()


@pytest.fixture(scope="module")
def study(chain):
    return u.run_study(n=120, seed=42, chain=chain)


def test_same_seed_same_ranges(chain, study):
    again = u.run_study(n=120, seed=42, chain=chain, tornado=False)
    np.testing.assert_array_equal(study.impact_speed_mph, again.impact_speed_mph)
    assert study.ranges == again.ranges
    other = u.run_study(n=120, seed=43, chain=chain, tornado=False)
    assert not np.array_equal(other.impact_speed_mph, study.impact_speed_mph)


def test_nominal_inputs_reproduce_table_5_10(chain):
    # every distribution collapsed to its nominal value: Table 5-10 impact speeds 68.2 and 4.78
    d = {k: u.Normal(v, 0.0) for k, v in chain.nominal_inputs.items()}
    res = u.run_study(d, n=2, seed=0, chain=chain, tornado=False)
    assert res.valid.all()
    np.testing.assert_allclose(res.impact_speed_mph[0], (68.2, 4.78), atol=0.05)
    assert np.nanmax(res.miss_ft) < 0.1


def test_ranges_bracket_the_nominal_speeds(study):
    assert study.valid.mean() > 0.9 and study.reliable
    lo, mid, hi = study.range_mph(0)
    assert lo < 68.2 < hi and hi - lo < 15.0
    lo, mid, hi = study.range_mph(1)
    assert lo < 4.78 < hi
    text = str(study)
    assert "5-95 % range" in text and "seed 42" in text


def test_rest_position_uncertainty_moves_the_separation_state(chain):
    # only the Chevrolet's rest y varies: the Chevrolet's separation speed must follow it
    d = {k: u.Normal(v, 0.0) for k, v in chain.nominal_inputs.items()}
    d["rest_y_1_ft"] = u.Uniform(73.9, 77.9)
    res = u.run_study(d, n=40, seed=1, chain=chain, tornado=False)
    corr = np.corrcoef(res.samples["rest_y_1_ft"], res.separation[:, 0, 0])[0, 1]
    assert corr > 0.95
    assert np.nanmax(res.miss_ft) < 0.5


def test_tornado_ranks_asphalt_friction_high_for_the_chevrolet(study):
    rows = study.tornado["rows"]
    names = [r[0] for r in rows]
    assert set(names) == set(u.INPUTS)
    swing = {r[0]: abs(r[4][0] - r[3][0]) for r in rows}
    assert swing["mu_asphalt"] > swing["cornering_stiffness_1"]
    assert max(swing, key=swing.get) in names[:1]
    assert list(study.rank_correlations(0))[0] in u.INPUTS


def test_convergence_and_plots(study):
    n, r = study.convergence([20, 60, 120])
    assert list(n) == [20, 60, 120] and r.shape == (3, 2, 3)
    assert np.all(r[:, :, 0] <= r[:, :, 2])
    ax = u.plot_tornado(study, vehicle=0)
    assert "mph" in ax.get_xlabel()
    ax = u.plot_convergence(study)
    assert ax.get_xlabel() == "number of samples"


def test_skid_test_values_are_resampled(chain):
    d = u.broadside_inputs(mu_asphalt=[0.71, 0.74, 0.78])
    s = u.draw(d, 50, 3)
    assert set(np.round(s["mu_asphalt"], 6)) <= {0.71, 0.74, 0.78}


@pytest.mark.parametrize(
    "change, word",
    [
        (dict(mu_asphalt=u.Uniform(-0.1, 0.8)), "negative friction"),
        (dict(mu_grass=u.Normal(0.1, 0.1)), "negative friction"),
        (dict(mu_grass=[0.45, -0.2, 0.5]), "negative friction"),
        (dict(c_mu=u.Uniform(-0.0002, 0.0001)), "c_mu"),
        (dict(weight_1_lbf=u.Uniform(0.0, 100.0)), "weight_1_lbf"),
    ],
)
def test_impossible_distributions_raise(change, word):
    d = u.broadside_inputs(**change)
    with pytest.raises(ValueError, match=word):
        u.draw(d, 10, 0)


def test_bad_arguments_raise():
    with pytest.raises(ValueError, match="unknown input"):
        u.broadside_inputs(mu_ice=0.1)
    with pytest.raises(ValueError, match="hi must not be below lo"):
        u.Uniform(1.0, 0.5)
    with pytest.raises(ValueError, match="missing"):
        u.run_study({"mu_asphalt": 0.75}, n=5)
    with pytest.raises(ValueError, match="Resample"):
        u.Resample(())


def test_left_out_samples_are_reported(chain):
    # wide friction ranges push some samples into the non-linear tails
    d = u.broadside_inputs(mu_asphalt=u.Uniform(0.6, 0.9), mu_grass=u.Uniform(0.3, 0.6))
    res = u.run_study(d, n=150, seed=3, chain=chain, tornado=False)
    assert res.passes.min() >= 1 and res.passes.max() <= 3
    assert (~res.valid).mean() > 0.1
    assert "WARNING" in str(res) and "left out" in str(res) and "NOT reliable" in str(res)
    assert not res.reliable
    assert res.excluded_shift()[0][0] in ("mu_grass", "mu_asphalt")

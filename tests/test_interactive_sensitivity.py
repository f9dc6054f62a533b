"""Lesson 11 panel: what-if sliders rerun the forward chain and redraw."""

import pytest

from masslib.interactive.sensitivity import build_sensitivity_panel, what_if


@pytest.fixture(scope="module")
def panel():
    return build_sensitivity_panel()


def test_starts_at_the_nominal_case(panel):
    v, sep, miss = panel.last
    # Table 5-10: 68.2 and 4.78 mph
    assert v[0] == pytest.approx(68.2, abs=0.05) and v[1] == pytest.approx(4.78, abs=0.05)
    assert "Chevrolet 68.2 mph" in panel.readout.value


def test_more_asphalt_friction_raises_the_chevrolet_speed(panel):
    before = panel.png()
    panel.controls["mu_asphalt"].value = 0.85
    assert panel.png() != before
    v, sep, miss = panel.last
    assert v[0] > 68.2 + 1.0
    assert sep[0, 0] > 30.5
    assert f"Chevrolet {v[0]:.1f} mph" in panel.readout.value
    assert max(miss) < 1.0
    panel.set(mu_asphalt=0.75)
    assert panel.last[0][0] == pytest.approx(68.2, abs=0.05)


def test_moving_the_ford_rest_position_moves_its_separation_speed(panel):
    panel.set(rest_y_2_ft=panel.chain.nominal_inputs["rest_y_2_ft"] + 2.0)
    v, sep, miss = panel.last
    assert sep[1, 0] > 40.2
    panel.set(rest_y_2_ft=panel.chain.nominal_inputs["rest_y_2_ft"])


def test_what_if_rejects_unknown_or_negative_inputs(panel):
    with pytest.raises(ValueError, match="unknown input"):
        what_if(panel.chain, mu_ice=0.2)
    with pytest.raises(ValueError, match="negative friction"):
        what_if(panel.chain, mu_grass=-0.1)

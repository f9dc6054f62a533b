"""Lesson 06 panel: the broadside post-crash iteration redraws and reruns CRASH."""

import pytest

from masslib.interactive.broadside import build_broadside_panel, rest_miss_ft


@pytest.fixture(scope="module")
def panel():
    return build_broadside_panel()


def test_starts_at_hand_calculation_with_free_ford(panel):
    t1, t2, res = panel.last
    assert panel.values["v1_mph"] == 44.0 and panel.values["v2_mph"] == 42.3
    # free-rolling Ford never stops (errata: Ford rear wheels)
    assert not t2.stopped
    assert "still moving" in panel.readout.value
    # Chevrolet from 44 mph overshoots the scene rest position by far
    assert rest_miss_ft(panel.case, t1, 0) > 50.0


def test_final_reconstruction_matches_rest_and_table_5_10(panel):
    before = panel.png()
    panel.set(v1_mph=30.0, w1_deg_s=-11.0, v2_mph=40.0, w2_deg_s=25.0, ford_rear_locked=True)
    assert panel.png() != before
    t1, t2, res = panel.last
    assert t1.stopped and t2.stopped
    # the scene rest positions are where the Table 5-9 inputs stop (reconstructed scene)
    assert rest_miss_ft(panel.case, t1, 0) < 0.5 and rest_miss_ft(panel.case, t2, 1) < 0.5
    # Table 5-10: 68.2 and 4.78 mph
    assert res.impact_speed_mph[0] == pytest.approx(68.2, abs=0.05)
    assert res.impact_speed_mph[1] == pytest.approx(4.78, abs=0.05)
    assert "Chevrolet 68.2 mph" in panel.readout.value


def test_single_slider_change_redraws(panel):
    panel.set(v1_mph=30.0, w1_deg_s=-11.0, v2_mph=40.0, w2_deg_s=25.0, ford_rear_locked=True)
    n, before = panel.updates, panel.png()
    panel.controls["v1_mph"].value = 35.0
    assert panel.updates == n + 1 and panel.png() != before
    assert rest_miss_ft(panel.case, panel.last[0], 0) > 20.0
    panel.controls["ford_rear_locked"].value = False
    assert not panel.last[1].stopped

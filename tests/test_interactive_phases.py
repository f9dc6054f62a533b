"""Lesson 01 phases panel: sliders rerun TRAJECT and CRASH; the read-out follows masslib."""

import pytest
from matplotlib.figure import Figure

from masslib.cases import broadside
from masslib.interactive.phases import build_phases_panel, draw_scene, run_phases


@pytest.fixture(scope="module")
def case():
    return broadside()


@pytest.fixture(scope="module")
def panel(case):
    return build_phases_panel(case=case)


def test_final_reconstruction_reproduces_table_5_10(panel):
    # Table 5-9 separation speeds 30/40 mph -> Table 5-10 impact speeds 68.2/4.78 mph
    panel.set(chevrolet_speed_mph=30.0, ford_speed_mph=40.0, ford_rear_locked=True)
    assert "Chevrolet 68.2 mph, Ford 4.8 mph" in panel.readout.value
    assert panel.readout.value.count("0.0 ft from the reconstructed rest position") == 2


def test_speed_slider_redraws_and_changes_impact_speed(panel, case):
    panel.set(chevrolet_speed_mph=30.0, ford_speed_mph=40.0, ford_rear_locked=True)
    before = panel.png()
    panel.controls["chevrolet_speed_mph"].value = 44.0
    assert panel.png() != before
    _, res = run_phases(case, 44.0, 40.0, True)
    assert f"Chevrolet {res.impact_speed_mph[0]:.1f} mph" in panel.readout.value
    assert res.impact_speed_mph[0] > 75.0  # faster separation -> faster impact


def test_free_ford_rear_wheels_do_not_stop_the_ford(panel):
    # chapter V: with the Ford's rear wheels free it does not stop anywhere near 92 ft
    panel.set(chevrolet_speed_mph=30.0, ford_speed_mph=40.0, ford_rear_locked=False)
    assert "still moving after 60 s" in panel.readout.value


def test_draw_scene_without_trajectories(case):
    fig = Figure()
    ax = fig.subplots()
    draw_scene(ax, case)
    assert "reconstructed" in ax.get_title()

"""Lesson 05 panel: the interactive classification table (Tables 4-1 … 4-3)."""

import pytest

from masslib.interactive.impact import PRESETS, build_classification_panel, momentum_vectors


@pytest.fixture(scope="module")
def panel():
    return build_classification_panel()


def test_table_4_3_default_solves_broadside(panel):
    # Table 5-10: 68.2 and 4.78 mph from the Table 4-3 classification
    assert panel.status == "solvable"
    assert panel.result["V1_pre"] == pytest.approx(68.2, abs=0.01)
    assert panel.result["V2_pre"] == pytest.approx(4.78, abs=0.01)
    assert "68.2" in panel.readout.value and "solvable" in panel.readout.value


def test_marking_one_more_unknown_explains_and_redraws(panel):
    panel.apply_preset("Table 4-3 (the report's choice)")
    before, n = panel.png(), panel.updates
    panel.controls["omega1_pre_mark"].value = "unknown"
    assert panel.updates == n + 1 and panel.png() != before
    assert panel.status == "underdetermined" and panel.result is None
    assert "7 unknowns" in panel.readout.value
    panel.controls["omega1_pre_mark"].value = "known"
    assert panel.status == "solvable"


def test_presets(panel):
    panel.preset.value = "Table 4-2 (linear momentum only)"
    assert panel.status == "solvable" and panel.result.classification.n_equations == 4
    assert panel.result["V1_pre"] == pytest.approx(68.2, abs=0.01)
    panel.preset.value = "Unknown Ford heading θ₂o, known V₂o (non-linear)"
    headings = sorted(round(r["theta2_pre"]) for r in panel.result.roots)
    assert headings == [178, 182]
    assert "Several solutions" in panel.readout.value
    panel.preset.value = "Near-collinear approach (θ₂o = 91°)"
    assert panel.status == "singular" and "sin(θ2o − θ1o)" in panel.readout.value


def test_value_change_changes_solution(panel):
    panel.apply_preset("Table 4-3 (the report's choice)")
    before = panel.png()
    panel.controls["u1_post_value"].value = 5.0
    assert panel.png() != before
    assert panel.result["V1_pre"] != pytest.approx(68.2, abs=0.05)


def test_bad_value_is_reported_not_raised(panel):
    panel.apply_preset("Table 4-3 (the report's choice)")
    panel.controls["m1_value"].value = -1.0
    assert panel.status == "input error" and "m1" in panel.readout.value
    panel.apply_preset("Table 4-3 (the report's choice)")
    assert panel.status == "solvable"


def test_momentum_triangle_closes(panel):
    panel.apply_preset("Table 4-3 (the report's choice)")
    p = momentum_vectors(panel.result.values)
    # eq 4-6: m1 V1o - F = m1 V1t  and  m2 V2o + F = m2 V2t
    assert p["p1o"] - p["F"] == pytest.approx(p["p1t"], abs=1e-6)
    assert abs(sum(p["F"] ** 2) ** 0.5 - 6720.6) < 1.0
    assert set(PRESETS) >= {"Table 4-3 (the report's choice)"}

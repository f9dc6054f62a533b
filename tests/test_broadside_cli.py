"""python -m masslib broadside: report beside masslib, and its JSON form."""

import json
import subprocess
import sys

import pytest


@pytest.fixture(scope="module")
def data():
    out = subprocess.run(
        [sys.executable, "-m", "masslib", "broadside", "--json"],
        capture_output=True,
        text=True,
        check=True,
    ).stdout
    return json.loads(out)


def test_json_keys_and_values(data):
    for key in (
        "impact_speed_mph",
        "impulse_lbf_s",
        "moment_arm_in",
        "restitution_report",
        "post_direction_deg",
        "slide_ft",
        "rest_position_ft",
        "eq_5_1_mph",
    ):
        assert key in data
    assert data["impact_speed_mph"][0] == pytest.approx(68.2, abs=0.05)
    assert data["impact_speed_mph"][1] == pytest.approx(4.78, abs=0.01)
    assert data["eq_5_1_mph"] == pytest.approx([44.0, 42.3], abs=0.05)
    assert data["slide_ft"][0] == pytest.approx(86.4, abs=3)
    assert data["slide_ft"][1] == pytest.approx(92.0, abs=3)
    assert len(data["rest_position_ft"]) == 2


def test_table_output_shows_report_and_smac():
    out = subprocess.run(
        [sys.executable, "-m", "masslib", "broadside"], capture_output=True, text=True, check=True
    ).stdout
    assert "68.80" in out and "9.00" in out  # SMAC (chapter V)
    assert "6721.40" in out and "reconstructed" in out


def test_unknown_command_fails():
    r = subprocess.run(
        [sys.executable, "-m", "masslib", "nonsense"], capture_output=True, text=True
    )
    assert r.returncode == 2 and "unknown command" in r.stderr

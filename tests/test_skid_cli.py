"""``python -m masslib skidtest``: the emulated June 1982 series (synthetic)."""

import json
import subprocess
import sys

import pytest

from masslib.cases import skidtest
from masslib.cli import skidtest as skid_cli


def test_json_is_a_list_of_one_object_per_site_two_test(capsys):
    assert skid_cli.main(["--json"]) == 0
    tests = json.loads(capsys.readouterr().out)
    assert isinstance(tests, list) and len(tests) == 3
    assert [t["test"] for t in tests] == [1, 2, 3]
    for t in tests:
        assert t["site"] == "two" and "synthetic" in t["data"]
        assert t["truth"]["label"] == "synthetic"
        lo, hi = t["onset_speed_mph"]
        assert t["recorded_speed_mph"] <= lo <= hi <= t["recorded_speed_mph"] + 0.99
        assert abs((lo + hi) / 2 - t["truth"]["onset_speed_mph"]) <= 0.5
        assert t["distance_ft"] == pytest.approx(t["truth"]["stopping_distance_ft"], rel=0.02)
    assert [t["recorded_speed_mph"] for t in tests] == [40, 43, 44]  # as Table 6-2 row 1


def test_table_output(capsys):
    assert skid_cli.main([]) == 0
    out = capsys.readouterr().out
    assert "SITE TWO" in out and "synthetic" in out
    for row in (
        "1. Initial Velocity",
        "3. Calibration Range Adjust",
        "7. Initial Velocity Using 5th-Wheel Energy",
        "8. Calculated Distance",
    ):
        assert row in out
    assert "Fig. 6-33" in out and "mph" in out


def test_site_one(capsys):
    assert skid_cli.main(["--site", "one", "--json"]) == 0
    tests = json.loads(capsys.readouterr().out)
    assert [t["initial_one_g"] for t in tests][0] == 0xCD  # Table 6-3 test 1 calibration


def test_session_shape():
    s = skidtest.skid_site_two()
    assert len(s.tests) == 3 and s.tests[0].date == "June 18, 1982"
    assert s.friction.source == "measured (synthetic skid tests)"
    assert s.estimate(65.0, 15.0).speed_mph > 15.0
    assert skidtest.skid_site_one().tests[0].date == "June 17, 1982"


def test_module_entry_point():
    out = subprocess.run(
        [sys.executable, "-m", "masslib", "skidtest", "--json"],
        capture_output=True,
        text=True,
        check=True,
    ).stdout
    assert len(json.loads(out)) == 3

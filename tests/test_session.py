"""The scripted chapter V broadside session, end to end.

Expected packets are written by hand from Table 5-1 (course-defined layout,
see course/errata.md) and the broadside inputs of Tables 5-5 to 5-9;
the final CRASH screen is checked against Table 5-10.
"""

import io
import json
from contextlib import redirect_stdout

import pytest

from masslib.cases.session import broadside_session
from masslib.cli import workstation as workstation_cli


@pytest.fixture(scope="module")
def session(tmp_path_factory):
    return broadside_session(tmp_path_factory.mktemp("lib"))


# (packet, where the value comes from)
EXPECTED_PACKETS = [
    ("43 01", "new file 1"),
    ("3D", "post-crash mode"),
    ("35 14", "image area A = 20 in"),
    ("34 0A", "scale 10 ft/in"),
    ("32 02 00", "two vehicles"),
    ("30 10 27", "final time 10 s x 1000"),
    ("2F 0A 00", "time step 0.01 s x 1000"),
    ("20 10 27 AC 0D", "impact point X' = 100 ft, Y' = 35 ft (x 100)"),
    ("28 01 45 02", "Table 5-5: Chevrolet c.g. to front axle 58.1 in"),
    ("27 01 5F 02", "Table 5-5: Chevrolet c.g. to rear axle 60.7 in"),
    ("25 01 E4 03", "Table 5-5: Chevrolet mass 9.96"),
    ("24 01 CD 03", "Table 5-5: Chevrolet front bumper 97.3 in"),
    ("22 01 1C 03", "Table 5-5: Chevrolet width 79.6 in"),
    ("28 02 1A 02", "Table 5-5: Ford c.g. to front axle 53.8 in"),
    ("25 02 C4 03", "Table 5-5: Ford mass 9.64"),
    ("23 02 29 04", "Table 5-5: Ford rear bumper 106.5 in"),
    ("07 01 01 39 2E 39 2E 39 2E 39 2E", "Chevrolet cornering stiffness 118.33 lbf/deg"),
    ("07 02 01 58 34 58 34 58 34 58 34", "Ford cornering stiffness 134.0 lbf/deg"),
    ("11 01 01 EC FF 00 00 00 00 00 00", "Table 5-5: Chevrolet steering -20, 0 (+2 unused)"),
    ("11 02 01 05 00 00 00 00 00 00 00", "Table 5-5: Ford steering 5, 0"),
    ("0D 01 01 18 FC 18 FC 00 00 00 00", "Table 5-6: Chevrolet front wheels locked"),
    ("0D 02 01 00 00 00 00 00 00 00 00", "Table 5-6: Ford free to roll"),
    ("09 01 01 4B 00 4B 00 4B 00 4B 00", "Table 5-7: asphalt 0.75"),
    ("0E 02 02", "Ford: two friction zones"),
    ("09 02 02 2D 00 2D 00 2D 00 2D 00", "Table 5-7: grass 0.45, Ford zone 2"),
    ("08 02 02 EC FF", "Table 5-7: velocity correction -0.0002 s/in"),
    ("1E 01 5A 00", "Chevrolet heading 90 deg (Table 5-10)"),
    ("1E 02 4E FF", "Ford heading 182 deg = -178 (Table 5-10)"),
    ("1D 01 56 00", "Chevrolet separation direction 86 deg (reconstructed 85.9)"),
    ("1D 02 64 00", "Ford separation direction 100 deg (reconstructed 100.1)"),
    ("1C 01 B8 01", "eq 5-1: Chevrolet 44.0 mph"),
    ("1C 02 A7 01", "eq 5-1: Ford 42.3 mph"),
    ("1B 01 9C FF", "initial yaw-rate guess -10 deg/s"),
    ("41 01", "save file 1"),
    ("39", "execute post-crash"),
    ("1C 01 2C 01", "Table 5-9: Chevrolet 30.0 mph"),
    ("1C 02 90 01", "Table 5-9: Ford 40.0 mph"),
    ("1B 01 92 FF", "Table 5-9: Chevrolet -11.0 deg/s"),
    ("1B 02 FA 00", "Table 5-9: Ford 25.0 deg/s"),
    ("0D 02 01 00 00 00 00 18 FC 18 FC", "iteration: Ford rear wheels -100 %"),
    ("3A", "execute crash"),
]


@pytest.mark.parametrize("packet,why", EXPECTED_PACKETS)
def test_session_packets_byte_exact(session, packet, why):
    assert packet in session.packets, why


def test_packet_order_follows_the_walk_through(session):
    p = session.packets
    first_position = next(i for i, x in enumerate(p) if x.startswith("1F 01"))
    order = [p.index(x) for x in ("43 01", "35 14", "34 0A", "20 10 27 AC 0D")] + [first_position]
    assert order == sorted(order)  # image area, scale, impact point before positions
    assert p[-1] == "3A" and p.count("39") == 3 and p.count("41 01") == 5


def test_beeps_short_buzz_no_mistakes(session):
    assert session.beeps.count("long") == 0
    assert session.beeps.count("buzz") == len(session.drawing.background_in) == 4
    assert not [r for r in session.workstation.os.responses if not r.ok]


def screen_values(lines):
    vals = {}
    for line in lines:
        parts = line.split()
        nums = []
        for tok in parts:
            try:
                nums.append(float(tok))
            except ValueError:
                pass
        label = " ".join(t for t in parts if not t.replace(".", "").replace("-", "").isdigit())
        if nums:
            vals.setdefault(label, nums)
    return vals


def test_crash_screen_shows_table_5_10(session):
    screen = session.crash_screen
    assert screen[0].startswith("CRASH OUTPUT") and all(len(s) <= 32 for s in screen)
    v = screen_values(screen)
    v1, v2 = v["IMPACT MPH"]
    assert v1 == pytest.approx(68.2, abs=1.0)  # Table 5-10
    assert v2 == pytest.approx(4.78, abs=1.0)  # Table 5-10
    assert v["IMPACT DIR DEG"] == [90.0, 182.0]  # Table 5-10
    assert v["IMPULSE LB-SEC"][0] == pytest.approx(6721.4, rel=0.02)  # Table 5-10
    assert v["RESTITUTION"][0] == pytest.approx(0.158, abs=0.003)  # Table 5-10, report definition
    h1, h2 = v["MOMENT ARM IN"]
    assert h1 == pytest.approx(-1.23, abs=0.05) and h2 == pytest.approx(2.34, abs=0.05)
    assert session.crash["impact_speed_mph"][0] == pytest.approx(v1, abs=0.01)


def test_iteration_brings_the_ford_to_its_rest_position(session):
    first, it1, it2 = session.rest_positions_ft
    rest = [(7.8, 75.9), (-13.6, 94.3)]  # reconstructed scene rest positions
    dist = lambda a, b: ((a[0] - b[0]) ** 2 + (a[1] - b[1]) ** 2) ** 0.5  # noqa: E731
    assert dist(it2[1], rest[1]) < 1.5 and dist(it2[0], rest[0]) < 1.5
    assert dist(it1[1], rest[1]) > 50  # free rear wheels: nowhere near (errata)
    assert dist(first[0], rest[0]) > 50  # the eq 5-1 speed overshoots


def test_library_at_the_end(session):
    assert session.files == [
        {"file": 1, "data": True, "pre": "none", "post": "current", "crash": "current"}
    ]


def test_cli_json(tmp_path):
    buf = io.StringIO()
    with redirect_stdout(buf):
        assert (
            workstation_cli.main(["--replay", "broadside", "--json", "--library", str(tmp_path)])
            == 0
        )
    out = json.loads(buf.getvalue())
    assert set(out) >= {"packets", "beeps", "crash", "files"}
    assert "28 01 45 02" in out["packets"] and out["files"][0]["file"] == 1
    assert out["crash"]["impulse_lbf_s"] == pytest.approx(6721.4, rel=0.02)
    assert (tmp_path / "mass_001.crash.json").is_file()


def test_pre_crash_area_execute_and_combined_display(session, tmp_path):
    import shutil

    from masslib.workstation import MassOS

    lib = tmp_path / "lib"
    shutil.copytree(session.workstation.os.library.directory, lib)
    os_ = MassOS(lib)
    assert os_.old(1).ok and os_.pre_crash_mode().ok
    os_.command(0x30, 1000)  # final time 1 s (x 1000)
    os_.command(0x2F, 10)
    for v, (x, y, heading, speed) in ((1, (0, -5000, 90, 700)), (2, (3000, 0, -178, 100))):
        os_.command(0x1F, x, y, vehicle=v)
        os_.command(0x1E, heading, vehicle=v)
        os_.command(0x1C, speed, vehicle=v)
        os_.command(0x09, 75, 75, 75, 75, vehicle=v, zone=1)
    os_.save(1)
    assert os_.save(1).message == "FILE 001 SAVED"
    r = os_.execute_pre_crash()
    assert r.ok, r.message
    pre = os_.load_output(1, "pre")
    assert pre["tracks"][0]["t_s"][-1] == pytest.approx(1.0)
    assert os_.library.status(1) == {
        "file": 1,
        "data": True,
        "pre": "current",
        "post": "stale",
        "crash": "stale",
    }
    g = os_.gdu
    g.special("PR")
    assert g.state == "SHOW" and g.playback.kind == "pre"
    g.special("E")
    assert g.playback.kind == "combined"
    longest = lambda out: max(len(tr["t_s"]) for tr in out["tracks"])  # noqa: E731
    assert g.playback.n_frames == longest(pre) + longest(os_.load_output(1, "post"))


# ---------------------------------------------------------------- notebook front ends
def test_tablet_panel_click_becomes_a_pick(tmp_path):
    from matplotlib.backend_bases import MouseEvent

    from masslib.cases.session import broadside_drawing
    from masslib.devices.workstation import tablet as tb
    from masslib.interactive.workstation import TabletPanel
    from masslib.workstation import Workstation

    panel = TabletPanel(Workstation(tmp_path), broadside_drawing())
    before = panel.image.value
    canvas = panel.figure.canvas
    for cell in (0x43, "4", "ENTER"):
        x, y = panel.ax.transData.transform(tb.cell_centre_in(cell))
        canvas.callbacks.process(
            "button_press_event", MouseEvent("button_press_event", canvas, x, y, button=1)
        )
    assert [p.hex(" ").upper() for p in panel.ws.packets] == ["43 04"]
    assert "43 04" in panel.log.value and panel.image.value != before


def test_gdu_player_play_and_buttons(session):
    from masslib.interactive.workstation import GDUPlayer

    g = session.workstation.gdu
    g.special("PO")
    player = GDUPlayer(g, zoom=1)
    first = player.image.value
    player.play.value = 100
    assert g.frame == 100 and player.image.value != first
    player.buttons["X4"].click()
    assert g.mag == 4
    player.buttons["^S freeze"].click()
    player.play.value = 150
    assert g.frame == 100 and "FROZEN" in player.status.value
    player.buttons["^Q resume"].click()
    player.buttons["^C end"].click()
    player.special_text.value = "C"
    player.special_button.click()
    assert g.screen_text()[0].startswith("CRASH OUTPUT")

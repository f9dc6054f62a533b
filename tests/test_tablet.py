"""Tablet surface, report formats and controller (chapter V, Table 5-1).

Packet layouts are the course-defined reconstruction of Table 5-1
(see course/errata.md); the expected bytes below are written by hand
from that table, not produced by the code under test.
"""

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from masslib.devices.workstation import tablet as tb
from masslib.devices.workstation.tablet_controller import (
    COMMANDS,
    TabletController,
    hexbytes,
    unpack_values,
)


def make():
    return TabletController()


def kinds(ctl):
    return [b.kind for b in ctl.beeps]


def command(ctl, code, *numbers):
    ctl.press(code)
    for n in numbers:
        ctl.enter_number(n)


def scene_setup(ctl, area_pick=(20.0, 10.0), scale=10, impact=(10.0, 5.0)):
    ctl.press(0x35)
    ctl.pick(*area_pick)
    command(ctl, 0x34, scale)
    ctl.press(0x20)
    ctl.pick(*impact)


# ---------------------------------------------------------------- surface
def test_graphic_area_is_20_by_17_inches():
    assert tb.classify(0.0, 0.0).kind == "graphic"
    assert tb.classify(20.0, 17.0).kind == "graphic"
    assert tb.classify(21.0, 5.0).kind == "margin"
    assert tb.classify(22.5, 5.0).kind == "outside"
    assert tb.classify(5.0, 17.2).kind == "outside"


def test_menu_cells_and_gaps():
    for cell in (0x43, "ENTER", "7", 0x07, "TERM-BG", "ZONE2"):
        x, y = tb.cell_centre_in(cell)
        assert tb.classify(x, y) == tb.Region("menu", cell, x, y)
    x, y = tb.cell_centre_in(0x43)
    assert tb.classify(x + 0.45, y).kind == "gap"


def test_resolution_is_0_005_inch_per_count():
    r = tb.Tablet().press(10.0, 5.0)
    assert (r.x_count, r.y_count) == (2000, 1000)
    assert tb.Tablet().press(30.0, -1.0) == tb.PointReport(4400, 0, 1)


def test_ascii_report_format():
    r = tb.PointReport(123, 4400, 1)
    assert tb.encode_ascii(r) == b"0123,4400,1\r\n"
    assert tb.decode_ascii(b"0123,4400,1\r\n") == ([r], 0)


def test_ascii_drops_damaged_lines():
    good = tb.encode_ascii(tb.PointReport(5, 6, 1))
    reports, dropped = tb.decode_ascii(b"012,4400,1\r\n" + good + b"0x23,0001,1\r\n")
    assert reports == [tb.PointReport(5, 6, 1)] and dropped == 2


def test_binary_report_format():
    r = tb.PointReport(4400, 129, 1)
    data = tb.encode_binary(r)
    assert data == bytes([0x99, 4400 & 0x7F, 4400 >> 7, 1, 1])
    assert tb.decode_binary(b"\x05" + data) == ([r], 1)


@settings(max_examples=60, deadline=None)
@given(st.integers(0, 4400), st.integers(0, 4400), st.sampled_from([0, 1, 9]))
def test_report_formats_round_trip(x, y, f):
    r = tb.PointReport(x, y, f)
    assert tb.decode_ascii(tb.encode_ascii(r))[0] == [r]
    assert tb.decode_binary(tb.encode_binary(r))[0] == [r]


@settings(max_examples=60, deadline=None)
@given(st.binary(max_size=80))
def test_decoders_never_raise_on_noise(data):
    for decode in (tb.decode_ascii, tb.decode_binary):
        reports, _ = decode(data)
        assert all(0 <= r.x_count <= 4400 and 0 <= r.y_count <= 4400 for r in reports)


# ---------------------------------------------------------------- Table 5-1 packets
# Device notes §2.1 worked example, broadside vehicle 1 (Tables 5-5 to 5-7).
BROADSIDE_NUMERIC = [
    ((0x43, 1), "43 01"),  # new file 1
    ((0x32, 2), "32 02 00"),  # two vehicles
    ((0x28, 581), "28 01 45 02"),  # c.g. to front axle 58.1 in (Table 5-5)
    ((0x25, 996), "25 01 E4 03"),  # mass 9.96 lbf s^2/in (Table 5-5)
    (
        (0x07, 11833, 11833, 11833, 11833),
        "07 01 01 39 2E 39 2E 39 2E 39 2E",
    ),  # cornering stiffness 118.33 lbf/deg
    (
        (0x0D, -1000, -1000, 0, 0),
        "0D 01 01 18 FC 18 FC 00 00 00 00",
    ),  # tractive effort, front locked (Table 5-6)
    ((0x09, 75, 75, 75, 75), "09 01 01 4B 00 4B 00 4B 00 4B 00"),  # friction 0.75 (Table 5-7)
    ((0x08, -20), "08 01 01 EC FF"),  # velocity correction -0.0002 s/in (Table 5-7)
    ((0x1C, 440), "1C 01 B8 01"),  # initial velocity 44.0 mph (eq 5-1)
    ((0x1B, -100), "1B 01 9C FF"),  # initial yaw rate -10 deg/s
]


@pytest.mark.parametrize("entry,expected", BROADSIDE_NUMERIC)
def test_table_5_1_numeric_packets_byte_exact(entry, expected):
    ctl = make()
    command(ctl, *entry)
    assert [hexbytes(p) for p in ctl.packets] == [expected]
    assert set(kinds(ctl)) == {"short"}


def test_background_point_and_buzz():
    ctl = make()
    ctl.press(0x35)
    ctl.pick(20.0, 3.0)  # A = 20
    ctl.press(0x2D)
    ctl.pick(5.0, 3.0)  # U = 5*2000/20 = 500, V = 300
    ctl.press("TERM-BG")
    assert [hexbytes(p) for p in ctl.packets] == ["35 14", "2D F4 01 2C 01", "2C"]
    assert kinds(ctl)[-1] == "buzz"


def test_positions_relative_to_impact_point():
    ctl = make()
    scene_setup(ctl)  # A 20, 10 ft/in, impact at (10, 5) in
    command(ctl, "VEH2")
    ctl.press(0x1F)
    ctl.pick(11.5, 4.0)  # +15 ft, -10 ft
    # 20h: X' = 100*10*10 = 10000 = 2710h, Y' = 5000 = 1388h
    assert hexbytes(ctl.packets[2]) == "20 10 27 88 13"
    assert hexbytes(ctl.packets[3]) == "1F 02 DC 05 18 FC"


def test_direction_from_two_picks():
    ctl = make()
    scene_setup(ctl)
    ctl.press(0x1E)
    ctl.pick(10.0, 5.0)
    ctl.pick(10.0 + math.cos(math.radians(182)), 5.0 + math.sin(math.radians(182)))
    assert hexbytes(ctl.packets[-1]) == "1E 01 4E FF"  # -178 deg == 182 deg


def test_zone_boundary_packet_has_vehicle_and_zone():
    ctl = make()
    scene_setup(ctl)
    command(ctl, "VEH2")
    ctl.press(0x0A)
    ctl.pick(9.0, 5.0)
    ctl.pick(9.0, 7.0)
    # x1 = -1000, y1 = 0, x2 = -1000, y2 = 2000
    assert hexbytes(ctl.packets[-1]) == "0A 02 01 18 FC 00 00 18 FC D0 07"


# ---------------------------------------------------------------- errors and beeps
def test_positions_need_area_scale_and_impact_first():
    ctl = make()
    ctl.press(0x1F)
    assert kinds(ctl) == ["long"] and ctl.packets == []
    ctl.press(0x35)
    ctl.pick(20, 1)
    ctl.press(0x1F)
    assert kinds(ctl)[-1] == "long" and "scale" in ctl.messages[-1]
    command(ctl, 0x34, 10)
    ctl.press(0x1F)
    assert "impact point" in ctl.messages[-1]


def test_out_of_range_value_long_beep_and_reset():
    ctl = make()
    command(ctl, 0x32, 3)  # Table 5-1: 1..2 vehicles
    assert kinds(ctl)[-1] == "long" and ctl.packets == [] and ctl.state == "IDLE"
    command(ctl, 0x34, 0)  # scale 0 ft/in is meaningless
    assert kinds(ctl)[-1] == "long"
    command(ctl, 0x41, 256)
    assert kinds(ctl)[-1] == "long" and ctl.packets == []


def test_int16_overflow_rejected():
    ctl = make()
    command(ctl, 0x28, 40000)
    assert kinds(ctl)[-1] == "long" and ctl.packets == []


def test_sixth_digit_clears_but_keeps_waiting():
    ctl = make()
    ctl.press(0x28)
    for d in "123456":
        ctl.press(d)
    assert kinds(ctl)[-1] == "long" and ctl.state == "NUM"
    ctl.enter_number(581)
    assert hexbytes(ctl.packets[-1]) == "28 01 45 02"


def test_clear_restarts_number():
    ctl = make()
    ctl.press(0x28)
    ctl.press("9")
    ctl.press("CLEAR")
    ctl.enter_number(581)
    assert hexbytes(ctl.packets[-1]) == "28 01 45 02"


def test_new_command_mid_command_aborts_both():
    ctl = make()
    ctl.press(0x0D)
    ctl.enter_number(-1000)
    ctl.press(0x28)
    assert kinds(ctl)[-1] == "long" and ctl.state == "IDLE" and ctl.packets == []


def test_keypad_without_command_and_stray_pick():
    ctl = make()
    ctl.press("5")
    x, y = tb.cell_centre_in(0x43)
    ctl.pick(x + 0.47, y)
    ctl.pick(5.0, 5.0)  # graphic pick with no command
    assert kinds(ctl) == ["long", "long", "long"] and ctl.packets == []


def test_receive_ascii_stream():
    ctl = make()
    t = tb.Tablet()
    data = b"".join(tb.encode_ascii(t.press_cell(c)) for c in (0x43, "1", "ENTER"))
    ctl.receive(b"garbage\r\n" + data)
    assert [hexbytes(p) for p in ctl.packets] == ["43 01"]


# ---------------------------------------------------------------- fuzzing
CELLS = [c for row in tb.MENU_ROWS for c in row]
picks = st.one_of(
    st.sampled_from(CELLS).map(lambda c: ("cell", c)),
    st.tuples(st.floats(-1, 23), st.floats(-1, 22)).map(lambda p: ("pt", p)),
)


@settings(max_examples=120, deadline=None)
@given(st.lists(picks, max_size=40))
def test_random_picks_give_only_valid_packets(seq):
    ctl = make()
    for kind, what in seq:
        if kind == "cell":
            ctl.press(what)
        else:
            ctl.pick(*what)
    assert {b.kind for b in ctl.beeps} <= {"short", "long", "buzz"}
    for p in ctl.packets:
        spec = COMMANDS[p[0]]
        assert len(p) == 1 + spec.payload_len
        vehicle, zone, values = unpack_values(spec, p[1:])
        assert vehicle in ((1, 2) if "v" in spec.prefix else (0,))
        assert zone in ((1, 2) if "z" in spec.prefix else (0,))
        assert all(spec.lo <= v <= spec.hi for v in values)


def test_command_names_cover_table_5_1_once():
    from masslib.devices.workstation.tablet_controller import Cmd

    assert {int(c) for c in Cmd} == set(COMMANDS)
    assert len({int(c) for c in Cmd}) == len(Cmd)  # no alias: one name per byte
    # a few by hand from Table 5-1 and the two course-defined codes
    assert (Cmd.NEW_FILE, Cmd.OLD_FILE, Cmd.SAVE_FILE) == (0x43, 0x44, 0x41)
    assert (Cmd.BACKGROUND_POINT, Cmd.END_POLYLINE, Cmd.TERMINATE) == (0x2D, 0x2C, 0x3F)
    assert all(type(spec.code) is int for spec in COMMANDS.values())

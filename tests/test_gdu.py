"""Graphics Display Unit: framebuffer, lines, modes and key commands.

Layout and mapping are course-defined (Color Computer 256 × 192 two-colour
memory layout; a 4:3 mapping); key bytes follow Tables 5-3/5-4 with
'V' = 56h and CR = 0Dh (course/errata.md, last section).
"""

import io

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from matplotlib import image as mpimg

from masslib.devices.workstation import gdu_screen as scr
from masslib.devices.workstation.gdu import GDU, Playback, to_screen


# ---------------------------------------------------------------- framebuffer
def test_memory_layout_bit7_is_leftmost():
    fb = scr.Framebuffer()
    fb.plot(0, 0)
    fb.plot(9, 1)
    fb.plot(255, 191)
    fb.plot(300, 5)  # off screen: dropped
    assert fb.fb[0, 0] == 0x80 and fb.fb[1, 1] == 0x40 and fb.fb[191, 31] == 0x01
    assert len(fb.tobytes()) == 6144 and fb.count() == 3
    fb.plot(9, 1, "xor")
    fb.plot(0, 0, "clear")
    assert fb.count() == 1


OCTANTS = [
    (20, 7),
    (7, 20),
    (-7, 20),
    (-20, 7),
    (-20, -7),
    (-7, -20),
    (7, -20),
    (20, -7),
    (13, 13),
    (-13, 13),
    (0, 9),
    (9, 0),
    (0, 0),
]


@pytest.mark.parametrize("dx,dy", OCTANTS)
def test_bresenham_pixel_count_every_octant(dx, dy):
    fb = scr.Framebuffer()
    n = fb.line(100, 100, 100 + dx, 100 + dy)
    assert n == max(abs(dx), abs(dy)) + 1 == fb.count()
    pts = scr.bresenham(100, 100, 100 + dx, 100 + dy)
    assert pts[0] == (100, 100) and pts[-1] == (100 + dx, 100 + dy)
    steps = {(b[0] - a[0], b[1] - a[1]) for a, b in zip(pts, pts[1:])}
    assert all(max(abs(sx), abs(sy)) == 1 for sx, sy in steps)


coords = st.integers(-60, 320)


@settings(max_examples=150, deadline=None)
@given(st.lists(st.tuples(coords, coords, coords, coords), min_size=1, max_size=5))
def test_vectorised_lines_match_reference(segments):
    xs, ys = scr.segment_pixels(segments)
    ref = [p for s in segments for p in scr.bresenham(*s)]
    assert list(zip(xs.tolist(), ys.tolist())) == ref
    canvas = scr.Canvas()
    canvas.draw_segments(segments)
    fb = scr.Framebuffer()
    for s in segments:
        fb.line(*s)
    assert np.array_equal(canvas.framebuffer().fb, fb.fb)


def test_png_decodes_to_the_picture():
    fb = scr.Framebuffer()
    fb.line(0, 0, 255, 191)
    img = mpimg.imread(io.BytesIO(fb.png(zoom=3)), format="png")
    assert img.shape[:2] == (576, 768)
    lit = img[..., 1] > 0.5
    assert lit.sum() == fb.count() * 9


def test_text_screen_32_by_16():
    pix = scr.text_pixels(["A"])
    assert pix.shape == (192, 256)
    assert pix[:12, :8].sum() > 0 and pix[:12, 8:].sum() == 0
    assert np.array_equal(scr.text_pixels(["mass"]), scr.text_pixels(["MASS"]))


# ---------------------------------------------------------------- a synthetic playback
def synthetic(n=50):
    """Synthetic two-vehicle run, A = 20 in, 10 ft/in, impact at (100, 50) ft."""
    t = np.arange(n) * 0.01
    x1 = 30.0 * t * 10
    track = lambda x, y, h: {
        "t_s": t.tolist(),
        "x_ft": list(x),
        "y_ft": list(y),
        "heading_deg": [h] * n,
        "speed_mph": [30.0] * n,
        "yaw_rate_deg_s": [0.0] * n,
        "accel_ft_s2": [-20.0] * n,
        "yaw_accel_deg_s2": [0.0] * n,
    }
    out = {
        "kind": "post",
        "file": 3,
        "scene": {
            "image_area_in": 20,
            "scale_ft_per_in": 10,
            "impact_ft": [100.0, 50.0],
            "background": [[[0, 300], [2000, 300]], [[1000, 0], [1000, 1500]]],
        },
        "vehicles": [(97.3, 115.9, 79.6), (91.2, 106.5, 74.0)],
        "tracks": [track(x1, np.zeros(n), 90.0), track(np.zeros(n), -x1, 182.0)],
    }
    return out


class Source:
    def __init__(self, files):
        self.files = files  # number -> {"post":..., "crash":...}

    def file_exists(self, n):
        return n in self.files

    def load_output(self, n, kind):
        return self.files.get(n, {}).get(kind)

    def library_entries(self):
        return [f"{n:03d} DATA OK" for n in sorted(self.files)]

    def data_file_lines(self, n):
        return [f"LINE {i}" for i in range(30)]


def gdu_with_post():
    src = Source({3: {"post": synthetic(), "crash": {"lines": ["CRASH OUTPUT", "68.2 4.78"]}}})
    g = GDU(source=src)
    g.special("F3")
    g.special("PO")
    return g


def impact_px(g):
    pb = g.playback
    u, v = pb.to_units(0.0, 0.0)
    return to_screen(u, v, *g.centre(), g.mag)


def test_impact_fixed_x1_mapping():
    g = gdu_with_post()
    assert g.state == "SHOW"
    # U = 100 ft * 2000/(20*10) = 1000, V = 500; px = 128, py = 191 - (floor(-250*.128) + 96)
    px, py = impact_px(g)
    assert (int(px), int(py)) == (128, 191 - (-32 + 96))
    pix = g.graphic_pixels()
    assert pix[int(py), int(px)]  # the impact cross
    assert pix[191 - (int(np.floor(-450 * 0.128)) + 96), 10]  # background line V = 300


def test_magnification_centres_on_impact_and_scales():
    g = gdu_with_post()
    g.step(40)
    pb = g.playback
    u, v = pb.to_units(pb.x_ft[0, g.frame], 0.0)
    x1 = to_screen(u, v, *g.centre(), 1)[0]
    g.keys("X2")
    assert g.mag == 2 and tuple(int(c) for c in impact_px(g)) == (128, 95)
    x2 = to_screen(u, v, *g.centre(), 2)[0]
    g.keys("X4")
    x4 = to_screen(u, v, *g.centre(), 4)[0]
    # distance from the impact point doubles with each step of magnification
    assert abs((x4 - 128) - 2 * (x2 - 128)) <= 1 and x1 != x2


def test_vehicle_fixed_keeps_vehicle_at_centre():
    g = gdu_with_post()
    g.keys(b"\x56\x31")  # 'V' '1' (Table 5-3, corrected 56h)
    assert g.view == "V1"
    first = g.graphic_pixels()
    g.step(30)
    later = g.graphic_pixels()
    assert not np.array_equal(first, later)  # the background moved
    pb = g.playback
    u, v = pb.to_units(pb.x_ft[0, g.frame], pb.y_ft[0, g.frame])
    assert tuple(int(c) for c in to_screen(u, v, *g.centre(), 1)) == (128, 95)
    g.keys("O")
    assert g.view == "O"


def test_w_key_is_not_v():
    g = gdu_with_post()
    g.keys("W1")
    assert g.view == "O"


def test_bad_key_after_v_rings_bell():
    g = gdu_with_post()
    g.keys("V3")
    assert g.bells == 1 and g.view == "O"
    g.keys("2")
    assert g.view == "V2"


def test_freeze_resume_terminate():
    g = gdu_with_post()
    g.step(5)
    g.keys(b"\x13")
    g.step(5)
    assert g.frame == 5
    g.keys(b"\x11")
    g.step(5)
    assert g.frame == 10
    g.keys(b"\x03")
    assert g.state == "CONSOLE" and g.playback is None


def test_alpha_mode_lists_per_step_values():
    g = gdu_with_post()
    g.keys("A")
    g.step(3)
    text = g.screen_text()
    assert text[0].startswith("F003 POST") and len(text) == 2 + 2 * 4
    assert all(len(line) <= 32 for line in text)
    g.keys("G")
    assert g.screen_text() is None


def test_special_command_errors():
    g = GDU(source=Source({}))
    g.special("PO")
    assert g.console[-1] == "NO FILE SELECTED"
    g.special("F256")
    assert g.console[-1] == "?FILE NUMBER"
    g.special("FX")
    assert g.console[-1] == "?FILE NUMBER"
    g.special("F7")
    assert g.console[-1] == "FILE 007 NOT FOUND"
    g.special("Q")
    assert g.console[-1] == "?CMD"


def test_missing_outputs_get_messages():
    g = GDU(source=Source({1: {}}))
    g.special("F1")
    for line, msg in (
        ("PO", "NO POST-CRASH OUTPUT"),
        ("PR", "NO PRE-CRASH OUTPUT"),
        ("C", "NO CRASH OUTPUT"),
        ("E", "NO PRE-CRASH OUTPUT"),
    ):
        g.special(line)
        assert g.console[-1] == msg


def test_cancel_backspace_and_length_limit():
    g = gdu_with_post()
    g.keys(b"\x02PX\x18")  # CAN drops the line
    assert g.state == "SHOW"
    g.keys(b"\x02ABCDEFGHI")  # ninth character rings the bell
    assert g.bells == 1
    g.keys(b"\x02CQ\x08\x0d")  # BS removes Q, CR runs C
    assert g.screen_text() == ["CRASH OUTPUT", "68.2 4.78"]


def test_library_three_per_page():
    g = GDU(source=Source({n: {} for n in range(7)}))
    g.special("L")
    assert g.state == "PAGING" and g.screen_text() == [
        "FILE LIBRARY",
        "000 DATA OK",
        "001 DATA OK",
        "002 DATA OK",
    ]
    g.keys(" ")
    assert g.screen_text()[1] == "003 DATA OK"
    g.keys(" ")
    g.keys(" ")
    assert g.state == "CONSOLE"


def test_data_file_paged_until_etx():
    g = GDU(source=Source({2: {}}))
    g.special("F2")
    g.special("D")
    page = g.screen_text()
    assert page[0] == "DATA FILE 002" and page[-1] == "ANY KEY / ^C ENDS" and len(page) == 16
    g.keys(b"\x03")
    assert g.state == "CONSOLE"


def test_report_2to1_blanks_the_top_quarter():
    g = gdu_with_post()
    g.report_2to1 = True
    assert not g.graphic_pixels()[:64].any()


def test_render_png_is_4_to_3():
    g = gdu_with_post()
    img = mpimg.imread(io.BytesIO(g.png(zoom=3)), format="png")
    assert img.shape[:2] == (576, 768)


# ---------------------------------------------------------------- Tektronix 4006-1 stand-in
from masslib.devices.workstation import tek4006 as tek  # noqa: E402


def test_tek_address_example_from_the_spec():
    # devices.md §4: (0, 0) then (1023, 779)
    assert (
        tek.encode_polyline([(0, 0), (1023, 779)]).hex(" ").upper() == "1D 20 60 20 40 38 6B 3F 5F"
    )


def test_tek_short_forms():
    assert tek.encode_address(5, 0, last=(3, 0)) == bytes([0x40 | 5])  # only Lo X
    assert tek.encode_address(40, 0, last=(3, 0)) == bytes([0x60, 0x21, 0x48])  # Hi X needs Lo Y


@settings(max_examples=60, deadline=None)
@given(st.lists(st.tuples(st.integers(0, 1023), st.integers(0, 779)), min_size=2, max_size=6))
def test_tek_terminal_decodes_what_is_encoded(points):
    term = tek.TekTerminal()
    term.feed(tek.encode_polyline(points))
    assert term.vectors == len(points) - 1
    for x, y in points:
        assert term.screen[779 - y, x]


def test_tek_storage_tube_keeps_trails_until_erase():
    pb = Playback.from_output(synthetic())
    trails = tek.TekInterpreter(pb, mode="trails")
    trails.run(every=10)
    redraw = tek.TekInterpreter(pb, mode="redraw")
    redraw.run(every=10)
    assert trails.term.screen.sum() > redraw.term.screen.sum()
    trails.term.feed(bytes([tek.ESC, tek.FF]))
    assert trails.term.screen.sum() == 0


def test_tek_keys_table_5_8():
    pb = Playback.from_output(synthetic())
    t = tek.TekInterpreter(pb)
    t.key(0x13)
    t.step()
    assert t.frame == 0
    t.key(0x11)
    t.key(ord("A"))
    t.step()
    assert t.term.text[-2].startswith("T   0.00")
    t.key(ord("X"))  # no magnification on the 4006: ignored
    t.key(0x03)
    assert not t.step() and "END OF DISPLAY" in t.term.text


def test_vehicle_corners_match_vehicle_outline():
    from masslib.cases import broadside
    from masslib.devices.workstation.gdu import vehicle_corners_ft

    v = broadside().ford
    mine = vehicle_corners_ft(v.front_bumper_in, v.rear_bumper_in, v.width_in, 3.0, -2.0, 182.0)
    ref = v.outline_ft(3.0, -2.0, 182.0)
    assert sorted(map(tuple, np.round(mine, 9))) == sorted(map(tuple, np.round(ref, 9)))


# ---------------------------------------------------------------- key names
def test_key_names_are_the_table_bytes():
    from masslib.devices.workstation import gdu as g

    # written by hand from Tables 5-3/5-4 (V = 56h and CR = 0Dh, corrected)
    expected = {
        "STX": 0x02,
        "ETX": 0x03,
        "BS": 0x08,
        "CR": 0x0D,
        "DC1": 0x11,
        "DC3": 0x13,
        "CAN": 0x18,
        "IMPACT_FIXED": ord("O"),
        "VEHICLE_FIXED": 0x56,
        "MAGNIFY": ord("X"),
        "ALPHANUMERIC": ord("A"),
        "GRAPHIC": ord("G"),
    }
    for name, code in expected.items():
        assert g.Key[name] == code, name
    for name in ("STX", "ETX", "BS", "CR", "CAN", "DC1", "DC3"):
        assert getattr(g, name) == bytes([expected[name]]), name

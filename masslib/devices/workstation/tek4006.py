"""Tektronix 4006-1 stand-in display (chapter V, Table 5-8).

Before the GDU existed, the report's authors showed TRAJECT output through a
software interpreter driving a Tektronix 4006-1 storage-tube terminal, with
a subset of the display keys (Table 5-8: control-S, control-Q, control-C,
``A``, ``G``, control-B).  This module emulates both ends:

* :class:`TekTerminal` — the terminal: alpha mode by default; GS (1Dh)
  enters graph mode, where 4-byte addresses (Hi Y, Lo Y, Hi X, Lo X; short
  forms allowed) draw vectors on a 1024 × 780 screen with the origin at the
  lower left; US (1Fh) returns to alpha; ESC FF erases.  A storage tube
  keeps everything drawn until a full erase (no selective erase).
* :class:`TekInterpreter` — the host-side interpreter: turns a GDU
  :class:`~masslib.devices.workstation.gdu.Playback` into that byte stream, one step at
  a time, in mode ``"trails"`` (background once, then each step's outlines
  accumulate: the period look) or ``"redraw"`` (erase and redraw each step).

Course-defined: the view is fixed (impact point, ×1; the keys O, V and X are
ignored as the 4006 subset had none), and a GDU pixel (px, py) maps to
``tek_x = 4·px``, ``tek_y = 4·(191 − py)`` (device notes §4).
"""

from __future__ import annotations

from typing import Iterable

import numpy as np
from numpy.typing import ArrayLike

from masslib.devices.workstation import gdu as gdu_mod
from masslib.devices.workstation import gdu_screen as scr
from masslib.devices.workstation.gdu import Key

GS, US, ESC, FF, BEL = 0x1D, 0x1F, 0x1B, 0x0C, 0x07
TEK_W, TEK_H = 1024, 780


def encode_address(x: int, y: int, last: tuple | None = None) -> bytes:
    """One graph-mode address, in short form when ``last`` (previous x, y) is given.

    Hi Y only if changed; Lo Y if changed or Hi X is sent; Hi X only if
    changed; Lo X always (it triggers the move or draw).
    """
    if not (0 <= x < 1024 and 0 <= y < 1024):
        raise ValueError(f"Tektronix address ({x}, {y}) outside 0..1023")
    hy, ly, hx, lx = 0x20 | (y >> 5), 0x60 | (y & 0x1F), 0x20 | (x >> 5), 0x40 | (x & 0x1F)
    if last is None:
        return bytes((hy, ly, hx, lx))
    px, py = last
    out = bytearray()
    send_hx = (x >> 5) != (px >> 5)
    if (y >> 5) != (py >> 5):
        out.append(hy)
    if (y & 0x1F) != (py & 0x1F) or send_hx:
        out.append(ly)
    if send_hx:
        out.append(hx)
    out.append(lx)
    return bytes(out)


def encode_polyline(points: np.ndarray | Iterable[tuple[int, int]]) -> bytes:
    """GS, a dark move to the first point, then draws to the others."""
    out, last = bytearray([GS]), None
    for x, y in points:
        out += encode_address(int(x), int(y), last)
        last = (int(x), int(y))
    return bytes(out)


class TekTerminal:
    """The 4006-1 terminal: storage tube, alpha and graph modes."""

    def __init__(self):
        self.screen = np.zeros((TEK_H, TEK_W), bool)  # row 0 = top
        self.text: list[str] = [""]
        self.mode = "alpha"
        self.bells = 0
        self.vectors = 0
        self._esc = False
        self._reset_address()

    def _reset_address(self):
        self._hy = self._ly = self._hx = 0
        self._prev_low_y = False
        self._pos = None
        self._dark = True

    def erase(self) -> None:
        self.screen[:] = False
        self.text = [""]

    def feed(self, data: bytes) -> None:
        for b in bytes(data):
            self._byte(b)

    def _byte(self, b: int) -> None:
        if self._esc:
            self._esc = False
            if b == FF:
                self.erase()
                self.mode = "alpha"
            return
        if b == ESC:
            self._esc = True
        elif b == GS:
            self.mode = "graph"
            self._dark = True
            self._prev_low_y = False
        elif b == US:
            self.mode = "alpha"
        elif b == BEL:
            self.bells += 1
        elif self.mode == "graph":
            self._graph_byte(b)
        elif b == 0x0A:
            self.text.append("")
        elif 0x20 <= b <= 0x7E:
            self.text[-1] += chr(b)

    def _graph_byte(self, b: int) -> None:
        tag = b & 0x60
        if tag == 0x20:  # Hi X right after Lo Y, else Hi Y
            if self._prev_low_y:
                self._hx = b & 0x1F
            else:
                self._hy = b & 0x1F
            self._prev_low_y = False
        elif tag == 0x60:
            self._ly = b & 0x1F
            self._prev_low_y = True
        elif tag == 0x40:
            x = (self._hx << 5) | (b & 0x1F)
            y = (self._hy << 5) | self._ly
            if not self._dark and self._pos is not None:
                self._draw(self._pos, (x, y))
            self._pos, self._dark, self._prev_low_y = (x, y), False, False
        # control bytes in graph mode are ignored (course-defined)

    def _draw(self, p, q) -> None:
        xs, ys = scr.segment_pixels([[p[0], p[1], q[0], q[1]]])
        ok = (xs >= 0) & (xs < TEK_W) & (ys >= 0) & (ys < TEK_H)
        self.screen[TEK_H - 1 - ys[ok], xs[ok]] = True
        self.vectors += 1


def gdu_to_tek(px: ArrayLike, py: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
    """GDU pixel → Tektronix address (course-defined mapping)."""
    return 4 * np.asarray(px), 4 * (191 - np.asarray(py))


class TekInterpreter:
    """Host-side interpreter showing a playback on a :class:`TekTerminal`.

    Parameters
    ----------
    playback : Playback
    terminal : TekTerminal, optional
    mode : str
        ``"trails"`` (default) or ``"redraw"``.
    """

    def __init__(
        self, playback: gdu_mod.Playback, terminal: TekTerminal | None = None, mode: str = "trails"
    ):
        if mode not in ("trails", "redraw"):
            raise ValueError(f"mode must be 'trails' or 'redraw', got {mode!r}")
        self.pb = playback
        self.term = terminal or TekTerminal()
        self.mode = mode
        self.frame = 0
        self.frozen = False
        self.alpha = False
        self.done = False
        self.stream = bytearray()
        self._send(bytes([ESC, FF]) + self._background())

    def _send(self, data: bytes) -> None:
        self.stream += data
        self.term.feed(data)

    def _to_tek(self, u, v):
        px, py = gdu_mod.to_screen(u, v, 1000.0, 750.0, 1)
        x, y = gdu_to_tek(px, py)
        keep = (x >= 0) & (x < 1024) & (y >= 0) & (y < TEK_H)
        return np.column_stack([x, y]), keep

    def _background(self) -> bytes:
        out = bytearray()
        for poly in self.pb.background:
            pts, keep = self._to_tek(poly[:, 0], poly[:, 1])
            if keep.all():
                out += encode_polyline(pts)
        return bytes(out)

    def _vehicles(self) -> bytes:
        out = bytearray()
        pb, j = self.pb, self.frame
        for i, (f, r, w) in enumerate(pb.vehicles):
            c = gdu_mod.vehicle_corners_ft(
                f, r, w, pb.x_ft[i, j], pb.y_ft[i, j], pb.heading_deg[i, j]
            )
            u, v = pb.to_units(c[:, 0], c[:, 1])
            pts, keep = self._to_tek(u, v)
            if keep.all():
                out += encode_polyline(np.vstack([pts, pts[:1]]))
        return bytes(out)

    def _alpha_step(self) -> bytes:
        pb, j = self.pb, self.frame
        line = f"T {pb.t_s[j]:6.2f}" + "".join(
            f"  V{i + 1} {pb.speed_mph[i, j]:6.1f} MPH {pb.yaw_rate_deg_s[i, j]:7.1f} D/S"
            for i in range(len(pb.vehicles))
        )
        return bytes([US]) + line.encode("ascii") + b"\r\n"

    def key(self, b: int) -> None:
        """Table 5-8 keys: ^S freeze, ^Q resume, ^C end, A, G (O, V, X ignored)."""
        if b == Key.DC3:
            self.frozen = True
        elif b == Key.DC1:
            self.frozen = False
        elif b == Key.ETX:
            self.done = True
            self._send(bytes([US]) + b"\r\nEND OF DISPLAY\r\n")
        elif b in (Key.ALPHANUMERIC, ord("a")):
            self.alpha = True
        elif b in (Key.GRAPHIC, ord("g")):
            self.alpha = False

    def step(self) -> bool:
        """Send one time step; False at the end (or when terminated)."""
        if self.done:
            return False
        if self.frozen:
            return True
        if self.alpha:
            self._send(self._alpha_step())
        elif self.mode == "redraw":
            self._send(bytes([ESC, FF]) + self._background() + self._vehicles())
        else:
            self._send(self._vehicles())
        if self.frame >= self.pb.n_frames - 1:
            self.done = True
            return False
        self.frame += 1
        return True

    def run(self, every: int = 1) -> None:
        """Play to the end, drawing every ``every``-th step."""
        while not self.done:
            if self.frame % every == 0 or self.frame == self.pb.n_frames - 1:
                if not self.step():
                    break
            else:
                self.frame += 1

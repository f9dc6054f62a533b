"""The GDU's screen: a 256 × 192 one-bit framebuffer, lines, text and PNG.

The Graphics Display Unit of chapter V is a TRS-80 Color Computer showing a
single-colour 256 × 192 picture.  We store that picture exactly as the
Color Computer's video memory holds it in its 256 × 192 two-colour mode
(device notes §3.1–3.2): 192 rows of 32 bytes, row 0 at the top, the
leftmost pixel of each byte in bit 7, a set bit meaning "foreground".
``Framebuffer.tobytes()`` is therefore the 6144-byte memory image.

Lines use the integer Bresenham algorithm with both end points drawn and
``max(|dx|, |dy|) + 1`` pixels.  :func:`bresenham` is the step-by-step
reference; :func:`segment_pixels` computes the same pixels for many
segments at once with numpy (its closed form, minor offset =
``floor((2·minor·i + major) / (2·major))``, follows from the error
recurrence and is checked against the reference in the tests).

Text uses the 32 × 16 character layout of the Color Computer's text
screen (8 × 12 pixel cells) with a plain 5 × 7 dot-matrix font drawn for
this course (upper case, digits and the punctuation MASS prints; lower
case folds to upper).
"""

from __future__ import annotations

import struct
import zlib
from typing import Sequence

import numpy as np
from numpy.typing import ArrayLike

WIDTH, HEIGHT = 256, 192
ROW_BYTES = WIDTH // 8
TEXT_COLS, TEXT_ROWS = 32, 16
CELL_W, CELL_H = 8, 12

#: Approximate colours (device notes §3.1): CSS 0 green, CSS 1 buff, on black.
GREEN = (25, 194, 14)
BUFF = (188, 200, 205)
BLACK = (17, 17, 17)


def bresenham(x0: int, y0: int, x1: int, y1: int) -> list[tuple[int, int]]:
    """Pixels of the line from (x0, y0) to (x1, y1), both ends included.

    The all-octant integer form of device notes §3.2: ``err = dx − |dy|``,
    ``e2 = 2·err``; step x when ``e2 ≥ −|dy|``, step y when ``e2 ≤ dx``.
    """
    dx, dy = abs(x1 - x0), abs(y1 - y0)
    sx = 1 if x1 >= x0 else -1
    sy = 1 if y1 >= y0 else -1
    err = dx - dy
    x, y, out = x0, y0, []
    while True:
        out.append((x, y))
        if x == x1 and y == y1:
            return out
        e2 = 2 * err
        if e2 >= -dy:
            err -= dy
            x += sx
        if e2 <= dx:
            err += dx
            y += sy


def segment_pixels(segments: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
    """All pixels of many segments at once, identical to :func:`bresenham`.

    Parameters
    ----------
    segments : array_like of int, shape (n, 4)
        Rows ``x0, y0, x1, y1``.

    Returns
    -------
    xs, ys : ndarray of int64
        Pixel coordinates (duplicates where segments share pixels).
    """
    s = np.asarray(segments, dtype=np.int64).reshape(-1, 4)
    if len(s) == 0:
        return np.zeros(0, np.int64), np.zeros(0, np.int64)
    x0, y0, x1, y1 = s.T
    dx, dy = np.abs(x1 - x0), np.abs(y1 - y0)
    sx = np.where(x1 >= x0, 1, -1)
    sy = np.where(y1 >= y0, 1, -1)
    major = np.maximum(dx, dy)
    minor = np.minimum(dx, dy)
    counts = major + 1
    seg = np.repeat(np.arange(len(s)), counts)
    starts = np.cumsum(counts) - counts
    i = np.arange(counts.sum()) - starts[seg]
    maj, mnr = major[seg], minor[seg]
    safe = np.maximum(maj, 1)
    k = (2 * mnr * i + maj) // (2 * safe)
    xmajor = (dx >= dy)[seg]
    step_x = np.where(xmajor, i, k)
    step_y = np.where(xmajor, k, i)
    return x0[seg] + sx[seg] * step_x, y0[seg] + sy[seg] * step_y


def polyline_segments(points: ArrayLike, closed: bool = False) -> np.ndarray:
    """Segments (n, 4) joining consecutive integer points."""
    p = np.asarray(points, dtype=np.int64).reshape(-1, 2)
    if closed and len(p) > 1:
        p = np.vstack([p, p[:1]])
    if len(p) < 2:
        return np.zeros((0, 4), np.int64)
    return np.hstack([p[:-1], p[1:]])


class Framebuffer:
    """The 6144-byte picture: ``fb`` is ``uint8`` (192, 32), bit 7 leftmost.

    Pixel (x, y) with y downward lives in byte ``fb[y, x >> 3]`` under mask
    ``0x80 >> (x & 7)``.  Off-screen pixels are dropped.
    """

    def __init__(self, fb: np.ndarray | None = None):
        self.fb = np.zeros((HEIGHT, ROW_BYTES), np.uint8) if fb is None else fb

    @classmethod
    def from_pixels(cls, pix: np.ndarray) -> "Framebuffer":
        """Pack a (192, 256) boolean picture."""
        return cls(np.packbits(np.asarray(pix, bool), axis=1))

    def pixels(self) -> np.ndarray:
        """Unpack to a (192, 256) boolean picture."""
        return np.unpackbits(self.fb, axis=1).astype(bool)

    def tobytes(self) -> bytes:
        """The Color Computer memory image, 6144 bytes."""
        return self.fb.tobytes()

    def get(self, x: int, y: int) -> bool:
        if 0 <= x < WIDTH and 0 <= y < HEIGHT:
            return bool(self.fb[y, x >> 3] & (0x80 >> (x & 7)))
        return False

    def plot(self, x: int, y: int, op: str = "set") -> None:
        """Set, clear or XOR one pixel (``op`` ``"set"``, ``"clear"``, ``"xor"``)."""
        if not (0 <= x < WIDTH and 0 <= y < HEIGHT):
            return
        m = 0x80 >> (x & 7)
        if op == "set":
            self.fb[y, x >> 3] |= m
        elif op == "clear":
            self.fb[y, x >> 3] &= ~m & 0xFF
        else:
            self.fb[y, x >> 3] ^= m

    def line(self, x0: int, y0: int, x1: int, y1: int, op: str = "set") -> int:
        """Draw a Bresenham line pixel by pixel; return the number of pixels."""
        pts = bresenham(x0, y0, x1, y1)
        for x, y in pts:
            self.plot(x, y, op)
        return len(pts)

    def count(self) -> int:
        """Number of foreground pixels."""
        return int(np.unpackbits(self.fb).sum())

    def png(self, zoom: int = 1, css: int = 0) -> bytes:
        """The picture as PNG bytes (1-bit palette; ``zoom`` repeats pixels)."""
        fg = GREEN if css == 0 else BUFF
        if zoom == 1:
            rows = self.fb
        else:
            pix = np.repeat(np.repeat(self.pixels(), zoom, axis=0), zoom, axis=1)
            rows = np.packbits(pix, axis=1)
        return png_1bit(rows, rows.shape[1] * 8, (BLACK, fg))


def png_1bit(rows: np.ndarray, width: int, palette: Sequence[Sequence[int]]) -> bytes:
    """Minimal PNG writer for packed 1-bit rows (colour type 3, palette)."""
    h = rows.shape[0]
    raw = np.hstack([np.zeros((h, 1), np.uint8), rows.astype(np.uint8)]).tobytes()

    def chunk(tag: bytes, data: bytes) -> bytes:
        return (
            struct.pack(">I", len(data))
            + tag
            + data
            + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF)
        )

    ihdr = struct.pack(">IIBBBBB", width, h, 1, 3, 0, 0, 0)
    plte = bytes(c for rgb in palette for c in rgb)
    return (
        b"\x89PNG\r\n\x1a\n"
        + chunk(b"IHDR", ihdr)
        + chunk(b"PLTE", plte)
        + chunk(b"IDAT", zlib.compress(raw, 6))
        + chunk(b"IEND", b"")
    )


class Canvas:
    """A boolean (192, 256) drawing surface with vectorised line drawing."""

    def __init__(self, pix: np.ndarray | None = None):
        self.pix = np.zeros((HEIGHT, WIDTH), bool) if pix is None else pix

    def draw_segments(self, segments: ArrayLike, op: str = "set") -> None:
        """Draw segments; ``op="xor"`` toggles each distinct pixel once."""
        xs, ys = segment_pixels(segments)
        ok = (xs >= 0) & (xs < WIDTH) & (ys >= 0) & (ys < HEIGHT)
        xs, ys = xs[ok], ys[ok]
        if op == "set":
            self.pix[ys, xs] = True
        else:
            scratch = np.zeros_like(self.pix)
            scratch[ys, xs] = True
            self.pix ^= scratch

    def framebuffer(self) -> Framebuffer:
        return Framebuffer.from_pixels(self.pix)


# ----------------------------------------------------------------------------- font
# 5 × 7 glyphs, one string per glyph: seven rows of five cells, '#' = dot.
_GLYPHS = {
    " ": "..... ..... ..... ..... ..... ..... .....",
    "0": ".###. #...# #..## #.#.# ##..# #...# .###.",
    "1": "..#.. .##.. ..#.. ..#.. ..#.. ..#.. .###.",
    "2": ".###. #...# ....# ...#. ..#.. .#... #####",
    "3": "####. ....# ....# .###. ....# ....# ####.",
    "4": "...#. ..##. .#.#. #..#. ##### ...#. ...#.",
    "5": "##### #.... ####. ....# ....# #...# .###.",
    "6": "..##. .#... #.... ####. #...# #...# .###.",
    "7": "##### ....# ...#. ..#.. .#... .#... .#...",
    "8": ".###. #...# #...# .###. #...# #...# .###.",
    "9": ".###. #...# #...# .#### ....# ...#. .##..",
    "A": ".###. #...# #...# ##### #...# #...# #...#",
    "B": "####. #...# #...# ####. #...# #...# ####.",
    "C": ".###. #...# #.... #.... #.... #...# .###.",
    "D": "####. #...# #...# #...# #...# #...# ####.",
    "E": "##### #.... #.... ####. #.... #.... #####",
    "F": "##### #.... #.... ####. #.... #.... #....",
    "G": ".###. #...# #.... #.### #...# #...# .####",
    "H": "#...# #...# #...# ##### #...# #...# #...#",
    "I": ".###. ..#.. ..#.. ..#.. ..#.. ..#.. .###.",
    "J": "..### ...#. ...#. ...#. ...#. #..#. .##..",
    "K": "#...# #..#. #.#.. ##... #.#.. #..#. #...#",
    "L": "#.... #.... #.... #.... #.... #.... #####",
    "M": "#...# ##.## #.#.# #.#.# #...# #...# #...#",
    "N": "#...# ##..# #.#.# #..## #...# #...# #...#",
    "O": ".###. #...# #...# #...# #...# #...# .###.",
    "P": "####. #...# #...# ####. #.... #.... #....",
    "Q": ".###. #...# #...# #...# #.#.# #..#. .##.#",
    "R": "####. #...# #...# ####. #.#.. #..#. #...#",
    "S": ".#### #.... #.... .###. ....# ....# ####.",
    "T": "##### ..#.. ..#.. ..#.. ..#.. ..#.. ..#..",
    "U": "#...# #...# #...# #...# #...# #...# .###.",
    "V": "#...# #...# #...# #...# #...# .#.#. ..#..",
    "W": "#...# #...# #...# #.#.# #.#.# #.#.# .#.#.",
    "X": "#...# #...# .#.#. ..#.. .#.#. #...# #...#",
    "Y": "#...# #...# .#.#. ..#.. ..#.. ..#.. ..#..",
    "Z": "##### ....# ...#. ..#.. .#... #.... #####",
    ".": "..... ..... ..... ..... ..... .##.. .##..",
    ",": "..... ..... ..... ..... .##.. ..#.. .#...",
    ":": "..... .##.. .##.. ..... .##.. .##.. .....",
    "-": "..... ..... ..... ##### ..... ..... .....",
    "+": "..... ..#.. ..#.. ##### ..#.. ..#.. .....",
    "=": "..... ..... ##### ..... ##### ..... .....",
    "/": "....# ....# ...#. ..#.. .#... #.... #....",
    "(": "...#. ..#.. .#... .#... .#... ..#.. ...#.",
    ")": ".#... ..#.. ...#. ...#. ...#. ..#.. .#...",
    "?": ".###. #...# ....# ...#. ..#.. ..... ..#..",
    "!": "..#.. ..#.. ..#.. ..#.. ..#.. ..... ..#..",
    "%": "##..# ##..# ...#. ..#.. .#... #..## #..##",
    "*": "..... ..#.. #.#.# .###. #.#.# ..#.. .....",
    "^": "..#.. .#.#. #...# ..... ..... ..... .....",
    "#": ".#.#. .#.#. ##### .#.#. ##### .#.#. .#.#.",
    "'": "..#.. ..#.. .#... ..... ..... ..... .....",
    "<": "...#. ..#.. .#... #.... .#... ..#.. ...#.",
    ">": ".#... ..#.. ...#. ....# ...#. ..#.. .#...",
    "_": "..... ..... ..... ..... ..... ..... #####",
    "[": ".###. .#... .#... .#... .#... .#... .###.",
    "]": ".###. ...#. ...#. ...#. ...#. ...#. .###.",
}


def _build_font() -> np.ndarray:
    """Glyph cells (128, 12, 8) indexed by ASCII code; unknown codes blank."""
    font = np.zeros((128, CELL_H, CELL_W), bool)
    for ch, pattern in _GLYPHS.items():
        rows = pattern.split()
        cell = np.array([[c == "#" for c in r] for r in rows], bool)
        font[ord(ch), 2:9, 1:6] = cell
    for lower in range(ord("a"), ord("z") + 1):
        font[lower] = font[lower - 32]
    return font


FONT = _build_font()


def text_pixels(lines: Sequence[str]) -> np.ndarray:
    """Render up to 16 lines of up to 32 characters into a (192, 256) picture."""
    codes = np.full((TEXT_ROWS, TEXT_COLS), 32, np.int64)
    for r, line in enumerate(list(lines)[:TEXT_ROWS]):
        b = str(line)[:TEXT_COLS].encode("ascii", "replace")
        codes[r, : len(b)] = np.frombuffer(b, np.uint8) & 0x7F
    cells = FONT[codes]  # (16, 32, 12, 8)
    return cells.transpose(0, 2, 1, 3).reshape(HEIGHT, WIDTH)

"""Notebook front ends for the emulated MASS workstation (lessons 07 and 08).

:class:`TabletPanel` shows the scale drawing taped on the tablet with the
menu strip above it.  A mouse click on the figure becomes a stylus pick
(through matplotlib's ``mpl_connect``), so with ``%matplotlib widget``
(ipympl) a trainee digitizes the drawing by clicking; scripted picks
(:meth:`TabletPanel.pick`, :meth:`TabletPanel.press`) do the same from code,
which is how the lessons run headless.  Every packet and beep is listed
underneath.

:class:`GDUPlayer` shows the GDU screen as a PNG in an ``ipywidgets.Image``
driven by a ``Play`` widget (one frame per integration step), with buttons
for the Table 5-3 keys and a line for STX special commands.
"""

from __future__ import annotations

import html
import io
from typing import TYPE_CHECKING

import ipywidgets as widgets
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from masslib.devices.workstation import gdu as gdu_mod
from masslib.devices.workstation import tablet as tb
from masslib.devices.workstation.tablet_controller import COMMANDS, hexbytes

if TYPE_CHECKING:
    from masslib.workstation import Workstation
    from masslib.workstation.drawing import ScaleDrawing

GDU_KEYS = (
    ("O", b"O", "impact point fixed"),
    ("V1", b"V1", "vehicle 1 fixed"),
    ("V2", b"V2", "vehicle 2 fixed"),
    ("X1", b"X1", "magnification 1"),
    ("X2", b"X2", "magnification 2"),
    ("X4", b"X4", "magnification 4"),
    ("A", b"A", "alphanumeric"),
    ("G", b"G", "graphic"),
    ("^S freeze", gdu_mod.DC3, "DC3 freeze"),
    ("^Q resume", gdu_mod.DC1, "DC1 resume"),
    ("^C end", gdu_mod.ETX, "ETX terminate"),
)


def describe_packet(packet: bytes) -> str:
    """A one-line description of a Table 5-1 packet."""
    spec = COMMANDS.get(packet[0])
    return spec.name if spec else "?"


class TabletPanel:
    """The tablet with its drawing, wired to a :class:`~masslib.workstation.Workstation`.

    Parameters
    ----------
    workstation : Workstation
    drawing : ScaleDrawing
        What is taped on the tablet (e.g. ``broadside_drawing()``).
    live : bool
        Use a pyplot figure (so that with ``%matplotlib widget`` it is a live
        ipympl canvas that takes mouse clicks) instead of a PNG image.
    """

    def __init__(self, workstation: Workstation, drawing: ScaleDrawing, live: bool = False) -> None:
        self.ws = workstation
        self.drawing = drawing
        if live:
            import matplotlib.pyplot as plt

            self.figure = plt.figure(figsize=(7.5, 7.5))
        else:
            self.figure = Figure(figsize=(7.5, 7.5), dpi=80)
            FigureCanvasAgg(self.figure)
        self.ax = self.figure.add_subplot()
        drawing.plot(self.ax, menu=True)
        (self._marks,) = self.ax.plot([], [], "r.", ms=5)
        self._picks: list = []
        self.live = live
        self.image = widgets.Image(format="png")
        self.log = widgets.HTML()
        self.figure.canvas.mpl_connect("button_press_event", self._on_click)
        view = self.figure.canvas if live else self.image
        self.widget = widgets.VBox([view, self.log])
        self.refresh()

    # ------------------------------------------------------------------ input
    def _on_click(self, event) -> None:
        if event.inaxes is not self.ax or event.xdata is None:
            return
        self.pick(float(event.xdata), float(event.ydata))

    def pick(self, x_in: float, y_in: float) -> None:
        """A stylus pick at tablet inches (what a click does)."""
        self._picks.append((x_in, y_in))
        self.ws.controller.pick(x_in, y_in)
        self.refresh()

    def press(self, cell: tb.Cell) -> None:
        """Pick a menu cell by its command byte or name ("ENTER", "VEH2" …)."""
        self.pick(*tb.cell_centre_in(cell))

    def type_number(self, value: int) -> None:
        """Pick the digits of ``value`` and ENTER (MINUS for a negative number)."""
        for d in str(abs(int(value))):
            self.press(d)
        self.press("MINUS" if value < 0 else "ENTER")

    # ------------------------------------------------------------------ output
    def refresh(self) -> None:
        if self._picks:
            xs, ys = zip(*self._picks[-30:])
            self._marks.set_data(xs, ys)
        if self.live:
            self.figure.canvas.draw_idle()
        else:
            buf = io.BytesIO()
            self.figure.savefig(buf, format="png")
            self.image.value = buf.getvalue()
        rows = "".join(
            f"<tr><td><code>{hexbytes(p)}</code></td><td>{html.escape(describe_packet(p))}"
            f"</td></tr>"
            for p in self.ws.packets[-8:]
        )
        beeps = " ".join(b.kind for b in self.ws.beeps[-12:])
        last = self.ws.controller.messages[-1:] + [r.message for r in self.ws.os.responses[-1:]]
        self.log.value = (
            f"<b>last packets</b><table>{rows}</table>"
            f"<b>beeps</b> (latest last): {html.escape(beeps)}<br>"
            f"<b>messages</b>: {html.escape(' | '.join(last))}"
        )

    def png(self) -> bytes:
        buf = io.BytesIO()
        self.figure.savefig(buf, format="png")
        return buf.getvalue()

    def _ipython_display_(self):
        from IPython.display import display

        display(self.widget)


class GDUPlayer:
    """The GDU screen in a notebook: Play/slider for time, buttons for keys.

    Parameters
    ----------
    gdu : GDU
        Showing a playback (after ``gdu.special("PO")``) or any screen.
    zoom : int
        Pixel repetition for the PNG (3 → 768 × 576).
    """

    def __init__(self, gdu: gdu_mod.GDU, zoom: int = 3) -> None:
        self.gdu = gdu
        self.zoom = zoom
        self.image = widgets.Image(format="png", width=256 * zoom)
        n = gdu.playback.n_frames if gdu.playback is not None else 1
        self.play = widgets.Play(value=0, min=0, max=n - 1, step=1, interval=10, description="play")
        self.slider = widgets.IntSlider(value=0, min=0, max=n - 1, description="step")
        widgets.jslink((self.play, "value"), (self.slider, "value"))
        self.slider.observe(self._on_frame, names="value")
        self.play.observe(self._on_frame, names="value")
        self.buttons = {}
        for label, keys, tip in GDU_KEYS:
            b = widgets.Button(description=label, tooltip=tip, layout=widgets.Layout(width="auto"))
            b.on_click(lambda _b, k=keys: self.send(k))
            self.buttons[label] = b
        self.special_text = widgets.Text(
            placeholder="PO, PR, E, L, F1, C, D", description="^B line"
        )
        self.special_button = widgets.Button(description="send + CR")
        self.special_button.on_click(lambda _b: self.special(self.special_text.value))
        self.status = widgets.HTML()
        self.widget = widgets.VBox(
            [
                self.image,
                widgets.HBox([self.play, self.slider]),
                widgets.HBox(list(self.buttons.values())),
                widgets.HBox([self.special_text, self.special_button]),
                self.status,
            ]
        )
        self.refresh()

    def _on_frame(self, change) -> None:
        g = self.gdu
        if g.playback is None or g.frozen:
            return
        g.frame = min(int(change["new"]), g.playback.n_frames - 1)
        self.refresh()

    def send(self, keys: bytes) -> None:
        """Send key bytes to the GDU and redraw (freeze also pauses the Play)."""
        self.gdu.keys(keys)
        if keys == b"\x13":
            self.play.playing = False
        self.refresh()

    def special(self, line: str) -> None:
        """Type ^B, the line and CR; a new playback resets the time controls."""
        self.gdu.special(line)
        if self.gdu.playback is not None:
            n = self.gdu.playback.n_frames
            for w in (self.play, self.slider):
                w.max = n - 1
                w.value = self.gdu.frame
        self.refresh()

    def refresh(self) -> None:
        g = self.gdu
        self.image.value = g.png(zoom=self.zoom)
        t = "" if g.playback is None else f"t = {g.playback.t_s[g.frame]:.2f} s, "
        self.status.value = (
            f"{t}view {g.view}, x{g.mag}, "
            f"{'alphanumeric' if g.alpha else 'graphic'}, "
            f"{'FROZEN' if g.frozen else 'running'}, state {g.state}"
        )

    def _ipython_display_(self):
        from IPython.display import display

        display(self.widget)

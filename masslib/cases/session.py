"""The chapter V workstation session for the broadside case, replayed.

:func:`broadside_session` does what the report's "Input of Data to MASS"
walk-through describes, as stylus picks on a generated scale drawing and
keystrokes on the GDU keyboard:

1. new file 1, post-crash data mode, image area, scale, vehicles, times and
   the road edges as background lines (ending each with the buzz);
2. the impact point, then for each vehicle its Table 5-5 geometry and mass,
   cornering stiffness (118.33 and 134.0 lbf/deg), steering, tractive
   effort (Table 5-6) and friction (Table 5-7; the Ford gets a second,
   grass zone beyond the zone boundary);
3. initial conditions from the drawing (c.g. picks and 1 in direction
   picks) with the eq 5-1 hand-calculation speeds, 44.0 and 42.3 mph;
4. save, execute post-crash and watch the animation (^B PO CR);
5. iterate: separation speeds and yaw rates of Table 5-9, then the Ford's
   rear wheels locked (−100 %, the final reconstruction), each time saving
   (twice: the file exists) and executing post-crash;
6. execute crash and show the CRASH screen (^B C CR): Table 5-10.

The drawing and the scene are **reconstructed** (Fig. 5-5 is missing);
the initial yaw-rate guess for the Ford (0) and the integration times are
**course-defined** choices.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from masslib.workstation import Workstation
from masslib.workstation.drawing import ScaleDrawing, scene_drawing


def broadside_drawing(
    case=None, scale_ft_per_in: float = 10.0, impact_in: tuple = (10.0, 3.5)
) -> ScaleDrawing:
    """The reconstructed broadside scale drawing (Fig. 5-5 is missing from the report)."""
    if case is None:
        from masslib.cases import broadside

        case = broadside()
    return scene_drawing(case.scene, scale_ft_per_in, impact_in)


CTRL_B, CTRL_C, CR = b"\x02", b"\x03", b"\x0d"


@dataclass
class Step:
    """One step of the walk-through: a title and its actions.

    Actions: ``("press", cell)``, ``("pick", (x_in, y_in))``,
    ``("number", value)``, ``("keys", bytes)`` (GDU keyboard) and
    ``("play",)`` (run the GDU animation to its end).
    """

    title: str
    actions: list


def _num(code, *values):
    return [("press", code), *[("number", v) for v in values]]


def session_steps(drawing: ScaleDrawing, case) -> list[Step]:
    """The walk-through as a list of :class:`Step` (see the module docstring)."""
    ch, fo = case.chevrolet, case.ford
    cs = (
        round(ch.cornering_stiffness_lbf_per_deg[0] * 100),
        round(fo.cornering_stiffness_lbf_per_deg[0] * 100),
    )
    steps = [
        Step("new file 1", _num(0x43, 1)),
        Step("post-crash data mode", [("press", 0x3D)]),
        Step(
            "image area: right edge of the 20 in square",
            [("press", 0x35), ("pick", drawing.image_area_pick_in)],
        ),
        Step("scale 10 ft/in", _num(0x34, round(drawing.scale_ft_per_in))),
        Step("two vehicles", _num(0x32, 2)),
        Step(
            "times: 0 s, 10 s, step 0.01 s (x 1000)",
            _num(0x31, 0) + _num(0x30, 10000) + _num(0x2F, 10),
        ),
    ]
    for k, line in enumerate(drawing.background_in):
        steps.append(
            Step(
                f"background line {k + 1}",
                [("press", 0x2D)] + [("pick", p) for p in line] + [("press", "TERM-BG")],
            )
        )
    steps.append(Step("impact point", [("press", 0x20), ("pick", drawing.impact_in)]))
    for i, v in enumerate((ch, fo)):
        veh = f"VEH{i + 1}"
        geo = [("press", veh)]
        for code, val in (
            (0x28, v.a_in),
            (0x27, v.b_in),
            (0x26, v.tread_in),
            (0x24, v.front_bumper_in),
            (0x23, v.rear_bumper_in),
            (0x22, v.width_in),
        ):
            geo += _num(code, round(val * 10))
        geo += _num(0x25, round(v.mass * 100))
        steps.append(Step(f"vehicle {i + 1} geometry and mass (Table 5-5, x 10 / x 100)", geo))
        steps.append(
            Step(
                f"vehicle {i + 1} cornering stiffness (x 100) and rear steering",
                _num(0x07, *[cs[i]] * 4) + _num(0x12, 0),
            )
        )
        steer = [round(s) for s in case.steer_deg[i]]
        te = [round(t * 10) for t in case.initial_tractive_effort_pct[i]]
        mu = round(case.mu_asphalt * 100)
        cmu = round(case.c_mu * 1e5)
        zone = (
            [("press", "ZONE1")]
            + _num(0x14, 1)
            + _num(0x11, *steer)
            + _num(0x0F, 1)
            + _num(0x0D, *te)
        )
        if i == 0:
            zone += _num(0x0E, 1) + _num(0x09, *[mu] * 4) + _num(0x08, cmu)
            steps.append(Step("vehicle 1 zone data (Tables 5-5 to 5-7)", zone))
        else:
            (x0, y0), (x1, y1) = drawing.boundary_in
            b1 = (x0 + 0.25 * (x1 - x0), y0 + 0.25 * (y1 - y0))
            b2 = (x0 + 0.75 * (x1 - x0), y0 + 0.75 * (y1 - y0))
            zone += _num(0x0E, 2) + _num(0x09, *[mu] * 4) + _num(0x08, cmu)
            zone += [("press", 0x0A), ("pick", b1), ("pick", b2), ("press", "ZONE2")]
            zone += _num(0x09, *[round(case.mu_grass * 100)] * 4) + _num(0x08, cmu)
            steps.append(Step("vehicle 2 zone data: asphalt zone 1, grass zone 2", zone))
    guesses = ((440, -100), (423, 0))  # eq 5-1 speeds (mph x 10); yaw-rate guesses (x 10)
    for i in range(2):
        cg, rest = drawing.cg_in[i], drawing.rest_in[i]
        acts = [
            ("press", f"VEH{i + 1}"),
            ("press", 0x1F),
            ("pick", cg),
            ("press", 0x1E),
            ("pick", cg),
            ("pick", drawing.along(i, "heading")),
            ("press", 0x1D),
            ("pick", cg),
            ("pick", drawing.along(i, "velocity")),
        ]
        acts += _num(0x1C, guesses[i][0]) + _num(0x1B, guesses[i][1])
        acts += [
            ("press", 0x19),
            ("pick", rest),
            ("press", 0x18),
            ("pick", rest),
            ("pick", drawing.along(i, "rest")),
        ]
        steps.append(Step(f"vehicle {i + 1} initial and final conditions", acts))
    show = [("keys", CTRL_B + b"PO" + CR), ("play",), ("keys", CTRL_C)]
    steps += [
        Step("save file 1", _num(0x41, 1)),
        Step("execute post-crash and watch", [("press", 0x39), *show]),
        Step(
            "iteration 1: separation speeds and yaw rates of Table 5-9",
            [("press", "VEH1")]
            + _num(0x1C, 300)
            + _num(0x1B, -110)
            + [("press", "VEH2")]
            + _num(0x1C, 400)
            + _num(0x1B, 250)
            + _num(0x41, 1)
            + _num(0x41, 1)
            + [("press", 0x39), *show],
        ),
        Step(
            "iteration 2: Ford rear wheels locked (-100 %)",
            [("press", "VEH2"), ("press", "ZONE1")]
            + _num(0x0D, 0, 0, -1000, -1000)
            + _num(0x41, 1)
            + _num(0x41, 1)
            + [("press", 0x39), *show],
        ),
        Step(
            "execute crash and read the CRASH screen",
            [("press", 0x3A), ("keys", CTRL_B + b"C" + CR)],
        ),
    ]
    return steps


def run_step(ws: Workstation, step: Step, render_every: int = 0) -> list:
    """Carry out one step on a workstation; return PNG frames if asked to render."""
    frames = []
    c = ws.controller
    for act in step.actions:
        kind = act[0]
        if kind == "press":
            c.press(act[1])
        elif kind == "pick":
            c.pick(*act[1])
        elif kind == "number":
            c.enter_number(act[1])
        elif kind == "keys":
            ws.gdu.keys(act[1])
        elif kind == "play":
            while True:
                if render_every and ws.gdu.frame % render_every == 0:
                    frames.append(ws.gdu.png(zoom=1))
                if not ws.gdu.step():
                    break
    return frames


@dataclass
class SessionResult:
    """What the session produced."""

    workstation: Workstation
    drawing: ScaleDrawing
    steps: list
    packets: list = field(default_factory=list)
    beeps: list = field(default_factory=list)
    crash_screen: list = field(default_factory=list)
    crash: dict = field(default_factory=dict)
    files: list = field(default_factory=list)
    rest_positions_ft: list = field(default_factory=list)

    def to_json(self) -> dict:
        return {
            "packets": self.packets,
            "beeps": self.beeps,
            "crash": self.crash,
            "crash_screen": self.crash_screen,
            "files": self.files,
            "rest_positions_ft": self.rest_positions_ft,
        }


def broadside_session(library_dir=None, case=None) -> SessionResult:
    """Replay the chapter V broadside session; see the module docstring.

    Parameters
    ----------
    library_dir : path-like, optional
        Where the MASS file library lives (a temporary directory by default).
    case : BroadsideCase, optional
        Defaults to :func:`masslib.cases.broadside`.
    """
    from masslib.cases import broadside
    from masslib.devices.workstation.tablet_controller import hexbytes

    case = case or broadside()
    drawing = broadside_drawing(case)
    ws = Workstation(library_dir)
    steps = session_steps(drawing, case)
    rests = []
    for step in steps:
        run_step(ws, step)
        if "execute post-crash" in step.title or step.title.startswith("iteration"):
            out = ws.os.load_output(1, "post")
            rests.append([tr["rest_position_ft"] for tr in out["tracks"]])
    crash_out = ws.os.load_output(1, "crash") or {}
    screen = ws.gdu.screen_text() or []
    return SessionResult(
        workstation=ws,
        drawing=drawing,
        steps=steps,
        packets=[hexbytes(p) for p in ws.packets],
        beeps=ws.beep_kinds(),
        crash_screen=screen,
        crash=crash_out.get("values", {}),
        files=ws.os.files(),
        rest_positions_ft=rests,
    )

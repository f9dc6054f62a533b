"""The MASS data file: what the Table 5-1 packets fill in.

A data file has a pre-crash and a post-crash area (chapter V); the data-mode
commands 3Eh/3Dh choose which one the following packets edit.  Which values
belong to an area and which are shared is not stated in the report; the
course-defined split used here:

* shared: image area, scale, number of vehicles, impact point, background
  graphics, and each vehicle's geometry, mass and cornering stiffness;
* per area: the three times, the initial and final conditions of each
  vehicle, zone counts and boundaries, and the per-zone steering, tractive
  effort, friction and velocity correction.

Values are stored exactly as they arrive, as the scaled integers of
Table 5-1 (lengths in × 10, mass × 100, …); :mod:`masslib.workstation.execute`
converts them to report units when a module runs.
"""

from __future__ import annotations

import copy
import json

from masslib.devices.workstation.tablet_controller import COMMANDS, NEEDS_IMPACT, Cmd

#: command byte -> (scope, field name).  Scopes: scene, vehicle (shared),
#: area, area_vehicle, area_zone (edited in the current data mode).
FIELDS: dict[int, tuple[str, str]] = {
    Cmd.IMAGE_AREA: ("scene", "image_area_in"),
    Cmd.SCALE: ("scene", "scale_ft_per_in"),
    Cmd.N_VEHICLES: ("scene", "n_vehicles"),
    Cmd.IMPACT_POINT: ("scene", "impact_ft100"),
    Cmd.CG_TO_FRONT_AXLE: ("vehicle", "a_in10"),
    Cmd.CG_TO_REAR_AXLE: ("vehicle", "b_in10"),
    Cmd.TREAD: ("vehicle", "tread_in10"),
    Cmd.MASS: ("vehicle", "mass100"),
    Cmd.CG_TO_FRONT_BUMPER: ("vehicle", "front_bumper_in10"),
    Cmd.CG_TO_REAR_BUMPER: ("vehicle", "rear_bumper_in10"),
    Cmd.WIDTH: ("vehicle", "width_in10"),
    Cmd.CORNERING_STIFFNESS: ("vehicle", "cornering_stiffness100"),
    Cmd.INITIAL_TIME: ("area", "t0_ms"),
    Cmd.FINAL_TIME: ("area", "t1_ms"),
    Cmd.TIME_STEP: ("area", "dt_ms"),
    Cmd.INITIAL_POSITION: ("area_vehicle", "pos0_ft100"),
    Cmd.INITIAL_DIRECTION: ("area_vehicle", "dir0_deg"),
    Cmd.INITIAL_VELOCITY_DIRECTION: ("area_vehicle", "vdir0_deg"),
    Cmd.INITIAL_VELOCITY: ("area_vehicle", "v0_mph10"),
    Cmd.INITIAL_YAW_RATE: ("area_vehicle", "yaw0_deg_s10"),
    Cmd.FINAL_POSITION: ("area_vehicle", "pos1_ft100"),
    Cmd.FINAL_DIRECTION: ("area_vehicle", "dir1_deg"),
    Cmd.N_STEER_ZONES: ("area_vehicle", "n_steer_zones"),
    Cmd.N_TRACTIVE_ZONES: ("area_vehicle", "n_tractive_zones"),
    Cmd.N_FRICTION_ZONES: ("area_vehicle", "n_friction_zones"),
    Cmd.STEER_BOUNDARY: ("area_vehicle", "steer_boundary_ft100"),
    Cmd.TRACTIVE_BOUNDARY: ("area_vehicle", "tractive_boundary_ft100"),
    Cmd.FRICTION_BOUNDARY: ("area_vehicle", "friction_boundary_ft100"),
    Cmd.REAR_STEER: ("area_zone", "rear_steer_deg"),
    Cmd.FRONT_STEER: ("area_zone", "steer_deg"),
    Cmd.TRACTIVE_EFFORT: ("area_zone", "tractive_pct10"),
    Cmd.FRICTION: ("area_zone", "mu100"),
    Cmd.VELOCITY_CORRECTION: ("area_zone", "c_mu_1e5"),
}
FORMAT = "masslib-workstation-datafile-1"


def _empty_area() -> dict:
    return {"times": {}, "vehicles": {"1": {"zones": {}}, "2": {"zones": {}}}}


class DataFile:
    """An editable data file held in memory (nothing is on disk until save)."""

    def __init__(self, content: dict | None = None):
        self.content = content or {
            "format": FORMAT,
            "scene": {"background": []},
            "vehicles": {"1": {}, "2": {}},
            "areas": {"pre": _empty_area(), "post": _empty_area()},
        }
        self._open_polyline = False

    @classmethod
    def from_bytes(cls, data: bytes) -> "DataFile":
        content = json.loads(data)
        if content.get("format") != FORMAT:
            raise ValueError("not a MASS workstation data file")
        return cls(content)

    def to_bytes(self) -> bytes:
        return json.dumps(self.content, indent=1, sort_keys=True).encode("utf-8")

    def copy(self) -> "DataFile":
        return DataFile(copy.deepcopy(self.content))

    @property
    def scene(self) -> dict:
        return self.content["scene"]

    def area(self, mode: str) -> dict:
        return self.content["areas"][mode]

    # ------------------------------------------------------------------ editing
    def end_polyline(self) -> None:
        """The next background point starts a new polyline (2Ch, or any other packet)."""
        self._open_polyline = False

    def add_background_point(self, u: int, v: int) -> None:
        bg = self.scene["background"]
        if not self._open_polyline:
            bg.append([])
            self._open_polyline = True
        bg[-1].append([u, v])

    def apply(self, code: int, vehicle: int, zone: int, values: list, mode: str | None) -> str:
        """Store one packet's values; return '' or the reason it is refused.

        The caller has already checked the packet's length and ranges.
        """
        scope, name = FIELDS[code]
        spec = COMMANDS[code]
        value = values[0] if spec.nvalues == 1 else list(values)
        sc = self.scene
        n_veh = sc.get("n_vehicles")
        if vehicle and n_veh is not None and vehicle > n_veh:
            return f"VEHICLE {vehicle} BUT ONLY {n_veh} VEHICLE(S)"
        if code in NEEDS_IMPACT and "impact_ft100" not in sc:
            return "IMPACT POINT (20H) NEEDED FIRST"
        if code == Cmd.N_VEHICLES and n_veh is not None and values[0] < n_veh:
            for v in range(values[0] + 1, 3):
                self.content["vehicles"][str(v)] = {}
        if scope == "scene":
            sc[name] = value
            return ""
        if scope == "vehicle":
            self.content["vehicles"][str(vehicle)][name] = value
            return ""
        if mode is None:
            return "SELECT PRE/POST-CRASH MODE FIRST"
        area = self.area(mode)
        if scope == "area":
            area["times"][name] = value
        elif scope == "area_vehicle":
            area["vehicles"][str(vehicle)][name] = value
        else:
            area["vehicles"][str(vehicle)]["zones"].setdefault(str(zone), {})[name] = value
        return ""

    # ------------------------------------------------------------------ display
    def lines(self) -> list[str]:
        """The file as short text lines for the GDU's paged display (D)."""
        out = []
        sc = self.scene
        for key in ("image_area_in", "scale_ft_per_in", "n_vehicles", "impact_ft100"):
            if key in sc:
                out.append(f"{key.upper()} {_fmt(sc[key])}")
        out.append(f"BACKGROUND {len(sc['background'])} LINES")
        for v in ("1", "2"):
            for key, val in sorted(self.content["vehicles"][v].items()):
                out.append(f"V{v} {key.upper()} {_fmt(val)}")
        for mode in ("pre", "post"):
            area = self.area(mode)
            out.append(f"-- {mode.upper()}-CRASH AREA --")
            for key, val in sorted(area["times"].items()):
                out.append(f"{key.upper()} {_fmt(val)}")
            for v in ("1", "2"):
                av = area["vehicles"][v]
                for key, val in sorted(av.items()):
                    if key != "zones":
                        out.append(f"V{v} {key.upper()} {_fmt(val)}")
                for z, zd in sorted(av["zones"].items()):
                    for key, val in sorted(zd.items()):
                        out.append(f"V{v}Z{z} {key.upper()} {_fmt(val)}")
        return [line[:32] for line in out]


def _fmt(v) -> str:
    return " ".join(str(x) for x in v) if isinstance(v, list) else str(v)

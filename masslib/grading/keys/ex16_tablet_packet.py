"""Key for ex16: encoding tablet packets (Table 5-1) and tablet counts.

Case (invented): entries for a new reconstruction.  Packets are built by
:func:`masslib.devices.workstation.tablet_controller.pack_values` (command byte, vehicle
and zone bytes where Table 5-1 has them, two-byte values least significant
byte first, two's complement for negatives).
"""

from masslib.devices.workstation import tablet
from masslib.devices.workstation.tablet_controller import COMMANDS, pack_values, round_half_away
from masslib.grading.spec import Exercise, Hint, Part

DATA = {
    "speed_mph": 44.5,
    "vehicle": 1,
    "c_mu_s_per_in": -0.0003,
    "c_mu_vehicle": 2,
    "c_mu_zone": 1,
    "pick_x_in": 7.25,
}


def _velocity(d, scale=10, order="<"):
    v = round_half_away(d["speed_mph"] * scale)
    lo, hi = v & 0xFF, (v >> 8) & 0xFF
    body = [lo, hi] if order == "<" else [hi, lo]
    return [0x1C, d["vehicle"]] + body


def _packet_velocity(d):
    return list(
        pack_values(COMMANDS[0x1C], [round_half_away(d["speed_mph"] * 10)], vehicle=d["vehicle"])
    )


def _packet_cmu(d):
    return list(
        pack_values(
            COMMANDS[0x08],
            [round_half_away(d["c_mu_s_per_in"] * 1e5)],
            vehicle=d["c_mu_vehicle"],
            zone=d["c_mu_zone"],
        )
    )


EXERCISE = Exercise(
    id="ex16",
    name="tablet_packet",
    title="Encoding a tablet packet",
    lesson="the MASS workstation: tablet (chapter V)",
    competency="encoding a tablet packet",
    data=DATA,
    parts=(
        Part(
            "ex16a",
            "velocity_packet",
            "the 1Ch packet for vehicle 1 at 44.5 mph, as 4 ints",
            "bytes",
            _packet_velocity,
            kind="vector",
            length=4,
            hints=(
                Hint(
                    lambda d: _velocity(d, order=">"),
                    "Byte order: two-byte numbers go least significant byte first (Table 5-1 "
                    "note 4).",
                ),
                Hint(lambda d: _velocity(d, scale=1), "Table 5-1 takes the velocity in mph × 10."),
            ),
        ),
        Part(
            "ex16b",
            "c_mu_packet",
            "the 08h packet for vehicle 2, zone 1, C_μ = −0.0003 s/in, as 5 ints",
            "bytes",
            _packet_cmu,
            kind="vector",
            length=5,
            hints=(
                Hint(
                    lambda d: [0x08, 2, 1, 30, 0x80],
                    "Negative numbers are two's complement (−30 = FFE2h), not sign and magnitude.",
                ),
                Hint(lambda d: [0x08, 2, 1, 0xFF, 0xE2], "Least significant byte first."),
                Hint(
                    lambda d: [0x08, 2, 1, 0xFD, 0xFF], "Table 5-1 scales C_μ by 10⁵ (s/in × 10⁵)."
                ),
            ),
        ),
        Part(
            "ex16c",
            "pick_x_count",
            "the tablet x count of a pick 7.25 in from the origin (int)",
            "counts",
            lambda d: tablet.in_to_count(d["pick_x_in"]),
            kind="integer",
            hints=(
                Hint(
                    lambda d: round(d["pick_x_in"] * 100),
                    "The resolution is 200 counts per inch (0.005 in per count).",
                ),
            ),
        ),
    ),
)

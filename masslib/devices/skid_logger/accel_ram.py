"""The logger's RAM layout (Fig. 6-12) and the laboratory's view of it.

The 8085 unit keeps a whole skid test in 3010 consecutive bytes starting at
8000h; the tape dump sends exactly that range.  Offsets below are from the
FBh start flag (address 8000h):

=========  ===========  ==================================================
offset     address      contents
=========  ===========  ==================================================
0          8000h        FBh start-of-data flag (set by RESET)
1          8001h        zero-g ADC reading (CAL)
2          8002h        one-g ADC reading (CAL)
3–1002     8003h–83EAh  1000 accelerometer bytes, one every 5 ms
1003       83EBh        FFh divider flag (set by RESET)
1004–3003  83ECh–8BBBh  1000 fifth-wheel counter values, u16 LSB first
3004–3005  8BBCh–8BBDh  speed at the brake signal, BCD (course-defined)
3006–3007  8BBEh–8BBFh  the same speed in binary (course-defined)
3008–3009  8BC0h–8BC1h  FF FF end flags (set by RESET)
=========  ===========  ==================================================

The fifth-wheel cells hold the raw latched value of 8253 counter 1, which
counts down from 0000h; the pulses since the brake signal are
``(-raw) & FFFFh`` (devices.md §5.3, course-defined order).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from masslib.devices.skid_logger.tape_errors import (
    BadDividerFlagError,
    BadEndFlagsError,
    NoStartFlagError,
    WrongLengthError,
)

RAM_BASE = 0x8000
RAM_SIZE = 0x1000
START_FLAG = 0xFB
DIVIDER_FLAG = 0xFF
END_FLAG = 0xFF
N_SAMPLES = 1000
#: Sampling interval of EX, s (Chapter VI: 1000 samples in 5 s).
SAMPLE_INTERVAL_S = 0.005

OFF_ZERO_G = 1
OFF_ONE_G = 2
OFF_ACCEL = 3
OFF_DIVIDER = OFF_ACCEL + N_SAMPLES  # 1003
OFF_WHEEL = OFF_DIVIDER + 1  # 1004
OFF_SPEED_BCD = OFF_WHEEL + 2 * N_SAMPLES  # 3004
OFF_SPEED_HEX = OFF_SPEED_BCD + 2  # 3006
OFF_END = OFF_SPEED_HEX + 2  # 3008
#: Bytes in a dump, 8000h … 8BC1h inclusive.
DUMP_LENGTH = OFF_END + 2  # 3010

# Addresses of the pointer cells written by RESET (Fig. 6-12).
ADDR_DG_START = 0x8FD8
ADDR_TAPE_START = 0x8FDC
ADDR_TAPE_STOP = 0x8FDE
ADDR_STACK = 0x8FE0


def bcd_encode(value: int) -> int:
    """A non-negative integer below 10000 as packed BCD (e.g. 40 → 40h)."""
    if not 0 <= value < 10000:
        raise ValueError(f"BCD value {value} outside 0 … 9999")
    out, shift = 0, 0
    while True:
        out |= (value % 10) << shift
        value //= 10
        shift += 4
        if value == 0:
            return out


def bcd_decode(word: int):
    """Packed BCD → int, or None if a nibble is not a decimal digit."""
    out, mult = 0, 1
    for _ in range(4):
        d = word & 0xF
        if d > 9:
            return None
        out += d * mult
        mult *= 10
        word >>= 4
    return out


def build_dump(zero_g: int, one_g: int, accel, wheel_raw, speed_mph: int) -> bytes:
    """Assemble the 3010-byte Fig. 6-12 image from its parts.

    Parameters
    ----------
    zero_g, one_g : int
        Calibration bytes, 0 … 255.
    accel : sequence of int
        1000 ADC bytes.
    wheel_raw : sequence of int
        1000 raw counter-1 values, 0 … FFFFh.
    speed_mph : int
        Speed shown on the display at the brake signal, 0 … 9999.
    """
    accel = np.asarray(accel, dtype=np.int64)
    wheel_raw = np.asarray(wheel_raw, dtype=np.int64)
    if accel.shape != (N_SAMPLES,) or wheel_raw.shape != (N_SAMPLES,):
        raise ValueError("accel and wheel_raw must each hold 1000 samples")
    out = bytearray(DUMP_LENGTH)
    out[0] = START_FLAG
    out[OFF_ZERO_G] = zero_g & 0xFF
    out[OFF_ONE_G] = one_g & 0xFF
    out[OFF_ACCEL:OFF_DIVIDER] = (accel & 0xFF).astype(np.uint8).tobytes()
    out[OFF_DIVIDER] = DIVIDER_FLAG
    out[OFF_WHEEL:OFF_SPEED_BCD] = (wheel_raw & 0xFFFF).astype("<u2").tobytes()
    out[OFF_SPEED_BCD : OFF_SPEED_BCD + 2] = bcd_encode(int(speed_mph)).to_bytes(2, "little")
    out[OFF_SPEED_HEX : OFF_SPEED_HEX + 2] = int(speed_mph).to_bytes(2, "little")
    out[OFF_END : OFF_END + 2] = bytes((END_FLAG, END_FLAG))
    return bytes(out)


@dataclass(frozen=True)
class SkidTestRecord:
    """One skid test as the laboratory reads it from tape.

    Attributes
    ----------
    zero_g, one_g : int
        Calibration bytes from 8001h/8002h.
    accel : numpy.ndarray of uint8
        The 1000 accelerometer samples, 5 ms apart, first at the brake signal.
    wheel_raw : numpy.ndarray of uint16
        Raw latched fifth-wheel counter values.
    wheel_pulses : numpy.ndarray of int
        Pulses since the brake signal, ``(-raw) & FFFFh``.
    speed_mph : int
        Fifth-wheel speed displayed at the brake signal (truncated, mph): the
        binary field 8BBEh, or the BCD field 8BBCh if the binary one is zero.
    warnings : tuple of str
        What the reader noticed but could live with (skipped bytes, extra
        bytes, saturation, a skid outlasting the record, bad BCD).
    source : str
        Where the data came from ("synthetic: …" for emulator output).
    """

    zero_g: int
    one_g: int
    accel: np.ndarray
    wheel_raw: np.ndarray
    wheel_pulses: np.ndarray
    speed_mph: int
    warnings: tuple = field(default=())
    source: str = "tape"

    @property
    def t_s(self) -> np.ndarray:
        """Sample times from the brake signal, s."""
        return np.arange(N_SAMPLES) * SAMPLE_INTERVAL_S

    @property
    def calibrated(self) -> bool:
        """True if one g lies above zero g (μ is computable)."""
        return self.one_g > self.zero_g


def parse_ram_image(data: bytes, *, source: str = "tape") -> SkidTestRecord:
    """Check and unpack a Fig. 6-12 image (the lab reader, devices.md §6.6).

    Reading starts at the first FBh byte, as the report's reader did; bytes
    before it are skipped with a warning.

    Parameters
    ----------
    data : bytes
        Bytes as decoded from tape (or read from the unit's RAM at 8000h).
    source : str
        Label carried into the record.

    Returns
    -------
    SkidTestRecord

    Raises
    ------
    NoStartFlagError
        No FBh byte at all.
    BadDividerFlagError
        Offset 1003 is not FFh (bytes lost or inserted before it).
    WrongLengthError
        Fewer than 3010 bytes from the flag.
    BadEndFlagsError
        Offsets 3008–3009 are not FF FF.
    """
    data = bytes(data)
    warnings = []
    start = data.find(bytes((START_FLAG,)))
    if start < 0:
        raise NoStartFlagError(
            f"no FBh start-of-data flag in {len(data)} decoded byte(s); is this a skid-test tape?"
        )
    if start > 0:
        warnings.append(f"skipped {start} byte(s) before the FBh start flag")
    img = data[start:]
    if len(img) > OFF_DIVIDER and img[OFF_DIVIDER] != DIVIDER_FLAG:
        raise BadDividerFlagError(
            f"bad divider flag: offset 1003 (83EBh) holds {img[OFF_DIVIDER]:02X}h, "
            "not FFh; bytes were lost or inserted among the accelerometer samples"
        )
    if len(img) < DUMP_LENGTH:
        raise WrongLengthError(
            f"wrong length: {len(img)} byte(s) from the FBh flag, a dump has {DUMP_LENGTH}; "
            "the dump is short"
        )
    if img[OFF_END] != END_FLAG or img[OFF_END + 1] != END_FLAG:
        raise BadEndFlagsError(
            f"bad end flags: offsets 3008–3009 (8BC0h–8BC1h) hold "
            f"{img[OFF_END]:02X}h {img[OFF_END + 1]:02X}h, not FF FF"
        )
    if len(img) > DUMP_LENGTH:
        warnings.append(f"ignored {len(img) - DUMP_LENGTH} byte(s) after the end flags")
    zero_g, one_g = img[OFF_ZERO_G], img[OFF_ONE_G]
    accel = np.frombuffer(img, dtype=np.uint8, count=N_SAMPLES, offset=OFF_ACCEL).copy()
    raw = np.frombuffer(img, dtype="<u2", count=N_SAMPLES, offset=OFF_WHEEL).astype(np.uint16)
    pulses = (-raw.astype(np.int64)) & 0xFFFF
    up = raw.astype(np.int64)
    if np.any(np.diff(pulses) < 0) and np.all(np.diff(up) >= 0) and up[-1] > up[0]:
        pulses = up - up[0]
        warnings.append(
            "fifth-wheel cells hold counts going up, not the 8253's down-counter "
            "values; read them as pulse counts"
        )
    speed_hex = int.from_bytes(img[OFF_SPEED_HEX : OFF_SPEED_HEX + 2], "little")
    speed_bcd = bcd_decode(int.from_bytes(img[OFF_SPEED_BCD : OFF_SPEED_BCD + 2], "little"))
    speed = speed_hex
    if speed_bcd is None:
        warnings.append("speed field 8BBCh is not valid BCD; using the binary field 8BBEh")
    elif speed_bcd != speed_hex:
        if speed_hex == 0:
            speed = speed_bcd
        warnings.append(
            f"speed fields disagree (BCD {speed_bcd}, binary {speed_hex} mph); "
            f"using {'the BCD' if speed_hex == 0 else 'the binary'} field"
        )
    if one_g <= zero_g:
        warnings.append(
            f"one g ({one_g:02X}h) is not above zero g ({zero_g:02X}h): "
            "μ cannot be computed without a recalibration"
        )
    n_sat = int(np.count_nonzero((accel == 0) | (accel == 0xFF)))
    if n_sat:
        warnings.append(f"{n_sat} accelerometer sample(s) at 00h/FFh: ADC saturated")
    if np.any(np.diff(pulses) < 0):
        warnings.append("fifth-wheel count decreases somewhere: counter values inconsistent")
    if pulses[-1] > pulses[-21]:
        warnings.append(
            "fifth wheel still turning in the last 100 ms: the skid outlasted the 5 s record"
        )
    return SkidTestRecord(
        zero_g=zero_g,
        one_g=one_g,
        accel=accel,
        wheel_raw=raw,
        wheel_pulses=pulses,
        speed_mph=speed,
        warnings=tuple(warnings),
        source=source,
    )

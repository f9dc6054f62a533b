"""Errors raised while reading a skid-test cassette (devices.md §6.6).

Every fault of the tape or of the RAM image on it has its own exception,
so a trainee (or a test) can tell *what* went wrong, and none of them ever
lets garbage through as data.  All derive from :class:`TapeError`, itself a
:class:`ValueError`.

The cassette faults are defined here, beside the tape reader.  The base
class and the faults of the RAM image belong to the laboratory's data
format and are defined in :mod:`masslib.skidlab.record`; they are imported
here (the very same classes), so ``except tape_errors.RamImageError`` and
``except masslib.skidlab.record.RamImageError`` catch the same thing.

=========================  =================================================
exception                  raised when
=========================  =================================================
``UnsupportedWavError``    the file is not a PCM WAV we can read (not RIFF,
                           sample width other than 8/16 bit, fs < 8 kHz)
``NoLeaderError``          no carrier, or no mark run of at least ~1 s
``FramingError``           one or more stop slots were not mark; carries
                           the byte offsets and the bytes as decoded
``TruncatedTapeError``     the recording ends, or the carrier drops out,
                           inside a frame; carries the bytes before it
``NoStartFlagError``       no FBh start-of-data flag anywhere (skidlab)
``BadDividerFlagError``    offset 1003 from the FBh flag is not FFh (skidlab)
``BadEndFlagsError``       offsets 3008–3009 are not FF FF (skidlab)
``WrongLengthError``       fewer than 3010 bytes from the FBh flag (skidlab)
=========================  =================================================
"""

from __future__ import annotations

from collections.abc import Iterable

from masslib.skidlab.record import (
    BadDividerFlagError,
    BadEndFlagsError,
    NoStartFlagError,
    RamImageError,
    TapeError,
    WrongLengthError,
)


class UnsupportedWavError(TapeError):
    """The file cannot be read as a mono/first-channel 8- or 16-bit PCM WAV."""


class NoLeaderError(TapeError):
    """No carrier, or no mark (2400 Hz) run long enough to be a leader."""


class FramingError(TapeError):
    """Stop slots that were not mark.

    Attributes
    ----------
    offsets : list of int
        Byte offsets (0-based, from the first decoded byte) of the bad frames.
    data : bytes
        Everything decoded, bad frames included (their bytes are kept, so a
        trainee can look at them, but they must not be trusted).
    """

    def __init__(self, offsets: Iterable[int], data: bytes) -> None:
        self.offsets = list(offsets)
        self.data = bytes(data)
        shown = ", ".join(str(o) for o in self.offsets[:10])
        more = f" and {len(self.offsets) - 10} more" if len(self.offsets) > 10 else ""
        super().__init__(
            f"framing error: stop bit not mark in {len(self.offsets)} byte(s) at offset(s) "
            f"{shown}{more} of {len(self.data)} decoded"
        )


class TruncatedTapeError(TapeError):
    """The recording ended, or its carrier dropped out, in the middle of a byte.

    Attributes
    ----------
    offset : int
        Offset of the byte that was cut (it is dropped).
    data : bytes
        The complete bytes decoded before it.
    """

    def __init__(self, offset: int, data: bytes, why: str = "recording ends") -> None:
        self.offset = int(offset)
        self.data = bytes(data)
        super().__init__(
            f"truncated tape: {why} inside the frame of byte {self.offset}; "
            f"{len(self.data)} complete byte(s) before it"
        )


__all__ = [
    "TapeError",
    "UnsupportedWavError",
    "NoLeaderError",
    "FramingError",
    "TruncatedTapeError",
    "RamImageError",
    "NoStartFlagError",
    "BadDividerFlagError",
    "BadEndFlagsError",
    "WrongLengthError",
]

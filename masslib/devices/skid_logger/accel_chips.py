"""The logger's peripheral chips at register level (devices.md §5.3, §5.6).

Just enough of the Intel 8253 timer and 8279 keyboard/display controller
for the unit's routines to talk to them as the 8085 program would:

* :class:`Pit8253` at C000h–C003h: control word ``SC1 SC0 RL1 RL0 M2 M1 M0
  BCD``; RL 00 latches, 01 LSB only, 10 MSB only, 11 LSB then MSB; a count
  of 0 means 65536.  Mode 3 (square wave) gives counter 0's tones; mode 2
  (rate generator) with count 0000h makes counter 1 a free-running down
  counter of fifth-wheel pulses, read after a latch command (40h).
* :class:`Kbd8279` at E000h (data) / E001h (command): commands by their top
  three bits (000 mode set, 001 prescaler, 010 read FIFO, 100 write display
  RAM with auto-increment in bit 4, 110 clear); an 8-key FIFO with status
  (count in bits 0–2, full bit 3, underrun bit 4, overrun bit 5) and 16
  bytes of display RAM holding seven-segment patterns.

Behaviour the logger does not use (modes 0, 1, 4, 5, BCD counting, gate
control, the 8279's sensor matrix and scan modes) is accepted but not
modelled.  The 8253 is rated below the unit's 3.072 MHz clock (devices.md
§5.3); that is not modelled either.
"""

from __future__ import annotations


class _Counter:
    def __init__(self):
        self.mode = 0
        self.rl = 3
        self.reload = 0x10000
        self.value = 0x10000
        self.latched = None
        self._low_pending = None
        self._read_msb_next = False

    def program(self, rl: int, mode: int) -> None:
        self.rl, self.mode = rl, mode
        self._low_pending = None
        self._read_msb_next = False

    def write(self, byte: int) -> None:
        if self.rl == 1:
            self._load(byte)
        elif self.rl == 2:
            self._load(byte << 8)
        elif self._low_pending is None:
            self._low_pending = byte
        else:
            self._load(self._low_pending | (byte << 8))
            self._low_pending = None

    def _load(self, count: int) -> None:
        self.reload = count or 0x10000
        self.value = self.reload

    def read(self) -> int:
        source = self.latched if self.latched is not None else self.value & 0xFFFF
        if self.rl == 1:
            self.latched = None
            return source & 0xFF
        if self.rl == 2:
            self.latched = None
            return source >> 8
        if not self._read_msb_next:
            self._read_msb_next = True
            return source & 0xFF
        self._read_msb_next = False
        self.latched = None
        return source >> 8

    def clock(self, n: int) -> None:
        """Apply ``n`` input clocks (counting down, reloading at the end)."""
        if n <= 0:
            return
        v = self.value - n
        if self.mode in (2, 3):
            v %= self.reload
            self.value = v if v else self.reload
        else:
            self.value = v % 0x10000


class Pit8253:
    """Three 16-bit down counters; ``write(port, byte)``, ``read(port)``, ports 0–3."""

    CLOCK_HZ = 3_072_000

    def __init__(self):
        self.counters = [_Counter() for _ in range(3)]

    def write(self, port: int, byte: int) -> None:
        byte &= 0xFF
        if port == 3:
            sc, rl, mode = byte >> 6, (byte >> 4) & 3, (byte >> 1) & 7
            if sc == 3:
                return  # illegal on the 8253
            c = self.counters[sc]
            if rl == 0:
                c.latched = c.value & 0xFFFF
            else:
                c.program(rl, mode if mode < 6 else mode - 4)
        elif 0 <= port <= 2:
            self.counters[port].write(byte)

    def read(self, port: int) -> int:
        if 0 <= port <= 2:
            return self.counters[port].read()
        return 0xFF

    def frequency_hz(self, counter: int, clock_hz: float = CLOCK_HZ) -> float:
        """Output frequency of a mode-2/3 counter: clock ÷ count."""
        return clock_hz / self.counters[counter].reload


#: 8279 key codes of the logger's keys (course-defined, devices.md §5.6).
KEY_CODES = {
    **{f"{d:X}": d for d in range(16)},
    "CAL": 0x10,
    "EX": 0x11,
    "TD": 0x12,
    "DG": 0x13,
    "EM": 0x14,
    "SM": 0x15,
}


class Kbd8279:
    """Keyboard FIFO and display RAM; ``write(port, byte)``, ``read(port)``, ports 0–1."""

    def __init__(self):
        self.mode = None
        self.prescaler = None
        self.display_ram = [0] * 16
        self.fifo = []
        self.underrun = self.overrun = False
        self._addr = 0
        self._auto = False

    def write(self, port: int, byte: int) -> None:
        byte &= 0xFF
        if port == 1:
            cmd = byte >> 5
            if cmd == 0:
                self.mode = byte & 0x1F
            elif cmd == 1:
                self.prescaler = byte & 0x1F
            elif cmd == 4:
                self._addr, self._auto = byte & 0x0F, bool(byte & 0x10)
            elif cmd == 6:
                self.display_ram = [0] * 16
                self.fifo.clear()
                self.underrun = self.overrun = False
        elif port == 0:
            self.display_ram[self._addr] = byte
            if self._auto:
                self._addr = (self._addr + 1) & 0x0F

    def read(self, port: int) -> int:
        if port == 1:
            return (
                (len(self.fifo) & 7)
                | (0x08 if len(self.fifo) >= 8 else 0)
                | (0x10 if self.underrun else 0)
                | (0x20 if self.overrun else 0)
            )
        if not self.fifo:
            self.underrun = True
            return 0xFF
        return self.fifo.pop(0)

    def key(self, code: int) -> None:
        """A key closure: queue its code (lost, with overrun, if the FIFO is full)."""
        if len(self.fifo) >= 8:
            self.overrun = True
        else:
            self.fifo.append(code & 0xFF)

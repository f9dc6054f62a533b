"""Benchmark of the skid-test lab (issue 3): tape decoding and one test's analysis.

Run: ``python benchmarks/bench_skid.py``.  Prints

* the KCS decode speed on the full 3010-byte dump (about 2 minutes of
  audio, 48 kHz, +4 % speed, 1 % wow at 0.5 Hz, 6 dB SNR), as a multiple
  of real time (target ≥ 50×), and whether it decoded exactly;
* the time of the whole analysis of one test (parse, recalibrate,
  integrate, cross-checks; target < 50 ms).
"""

from __future__ import annotations

import os
import sys
import tempfile
import time

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), ".."))

from masslib.devices.skid_logger import tape  # noqa: E402
from masslib.devices.skid_logger.accelerometer import SITE_TWO, LoggerUnit, SkidRun  # noqa: E402
from masslib.skidlab import analysis as skid  # noqa: E402


def best_of(fn, n):
    times = []
    for _ in range(n):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return min(times), float(np.median(times)), out


def main() -> int:
    unit = LoggerUnit(seed=1, one_g_volts=2.8)
    ram = unit.field_test(SkidRun(SITE_TWO, 40.55, seed=2, bounce_drop_prob=0.08, bounce_blanks=4))
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "dump.wav")
        t0 = time.perf_counter()
        tape.encode_wav(ram, path)
        t_enc = time.perf_counter() - t0
        x, fs = tape.read_wav(path)
        tape.write_wav(
            0.5 * tape.tape_channel(x, fs, speed=1.04, wow=(0.01, 0.5), snr_db=6.0, seed=3),
            path,
            sample_rate=fs,
        )
        audio_s = tape.read_wav(path)[0].size / fs
        best, med, out = best_of(lambda: tape.decode_wav(path), 3)
    print(
        f"encode {len(ram)}-byte dump: {t_enc:.2f} s for "
        f"{tape.tape_duration_s(len(ram)):.1f} s of tape"
    )
    print(
        f"decode {audio_s:.1f} s of audio (+4 % speed, 1 % wow, 6 dB SNR): best {best:.3f} s, "
        f"median {med:.3f} s -> {audio_s / best:.0f}x real time (target >= 50x); "
        f"exact: {out == ram}"
    )
    skid.analyze_ram_image(ram)  # warm up
    best, med, a = best_of(lambda: skid.analyze_ram_image(ram, skid_length_ft=97.8), 50)
    print(
        f"analysis of one test: best {1000 * best:.2f} ms, median {1000 * med:.2f} ms "
        f"(target < 50 ms); onset {a.onset_speed_mph.low:.2f}-{a.onset_speed_mph.high:.2f} "
        f"mph, distance {a.distance_ft:.1f} ft"
    )
    best, med, _ = best_of(
        lambda: LoggerUnit(seed=1, one_g_volts=2.8).field_test(
            SkidRun(SITE_TWO, 40.55, seed=2, bounce_drop_prob=0.08, bounce_blanks=4)
        ),
        5,
    )
    print(f"emulating one field test (RESET, CAL, EX): median {1000 * med:.1f} ms")
    return 0


if __name__ == "__main__":
    sys.exit(main())

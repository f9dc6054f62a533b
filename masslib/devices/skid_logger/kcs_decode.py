"""A self-clocking Kansas City Standard decoder (devices.md §6.4, design A).

The decoder never trusts the clock of the recording.  It measures the
length of every half-cycle of the tone and *counts* them: a mark
(2400 Hz) half-cycle is 1/16 of a bit, a space (1200 Hz) half-cycle 1/8.
Bit boundaries are where the count says they are, whatever the tape speed
was, so a constant speed error, a slow drift or wow only changes the
half-cycle lengths, not the count.  Only the mark/space decision depends
on timing, and it has a factor of two to play with.

Steps, all vectorised with numpy:

1. Remove DC; FFT band-pass 900–3300 Hz with cosine skirts (600 Hz and
   4400 Hz): keeps both tones (with ±5 % speed error) and drops most hiss.
2. Schmitt trigger at ±0.15 of the RMS level; each confirmed swing is
   placed at the last true zero crossing before it, with linear
   sub-sample interpolation.
3. Drop glitches (half-cycles shorter than 0.4 of a mark half-cycle) and
   mark half-cycles whose peak is far below the carrier level as "no
   carrier".
4. Classify half-cycles as mark or space with a threshold at the geometric
   mean of the two nominal lengths, refined by a two-means step.
5. Leader: the first stretch of ≥ 0.9 s with no run of two space
   half-cycles and no loss of carrier.  Frames: from each start edge (a
   space run after mark), eleven one-bit slots by count; each slot votes by
   how much of it is mark.  Start slot must be space, stop slots mark.
   A loss of carrier inside a frame or between two frames, or a recording
   that ends inside a frame, is a truncation: bytes were lost.

The only Python-level loop runs once per byte.
"""

from __future__ import annotations

import math
import wave
from bisect import bisect_left
from dataclasses import dataclass, field

import numpy as np
from scipy import fft as sfft

from masslib.devices.skid_logger.tape_errors import (
    NoLeaderError,
    TruncatedTapeError,
    UnsupportedWavError,
)

MARK_HZ = 2400.0
SPACE_HZ = 1200.0
BAUD = 300.0
#: Shortest mark run accepted as a leader, s (the standard's 1 s less 10 %).
MIN_LEADER_S = 0.9
#: Leader length below which a warning is given, s (course: 5 s).
NOMINAL_LEADER_S = 5.0


@dataclass
class DecodeResult:
    """What :func:`decode_samples` found on a tape.

    Attributes
    ----------
    data : bytes
        Decoded bytes, frames with framing errors included.
    framing_errors : list of int
        Offsets of bytes whose stop slots were not mark.
    speed_ratio : float
        Playback speed estimated from the leader (1.0 = nominal).
    leader_s : float
        Length of the leader, s of recording.
    warnings : list of str
    """

    data: bytes
    framing_errors: list = field(default_factory=list)
    speed_ratio: float = 1.0
    leader_s: float = 0.0
    warnings: list = field(default_factory=list)


def read_wav(path):
    """Read a PCM WAV as float samples (first channel) and its rate.

    Returns
    -------
    (numpy.ndarray, int)
        Samples scaled to about [−1, 1], and the sample rate in Hz.

    Raises
    ------
    UnsupportedWavError
        Not a readable RIFF/WAVE PCM file, a sample width other than 8 or 16
        bits, or a sample rate below 8 kHz.
    """
    try:
        with wave.open(str(path), "rb") as w:
            nch, width, fs, nframes = (
                w.getnchannels(),
                w.getsampwidth(),
                w.getframerate(),
                w.getnframes(),
            )
            raw = w.readframes(nframes)
    except (FileNotFoundError, IsADirectoryError, PermissionError):
        raise
    except Exception as exc:  # wave raises wave.Error, EOFError, struct.error, RuntimeError…
        raise UnsupportedWavError(f"cannot read {path!s} as a PCM WAV file: {exc}") from None
    if width not in (1, 2):
        raise UnsupportedWavError(
            f"{path!s}: {8 * width}-bit samples; the reader takes 8- or 16-bit PCM"
        )
    if fs < 8000:
        raise UnsupportedWavError(f"{path!s}: sample rate {fs} Hz; the reader needs ≥ 8000 Hz")
    if nch < 1:
        raise UnsupportedWavError(f"{path!s}: no channels")
    usable = (len(raw) // (width * nch)) * width * nch
    if width == 1:
        x = (np.frombuffer(raw[:usable], dtype=np.uint8).astype(np.float32) - 128.0) / 128.0
    else:
        x = np.frombuffer(raw[:usable], dtype="<i2").astype(np.float32) / 32768.0
    return x[::nch].copy() if nch > 1 else x, int(fs)


def _bandpass(x: np.ndarray, fs: float) -> np.ndarray:
    n = x.size
    nfft = sfft.next_fast_len(n, real=True)
    spec = sfft.rfft(x, nfft)
    f = np.arange(spec.size) * (fs / nfft)
    lo0, lo1, hi0, hi1 = 600.0, 900.0, 3300.0, 4400.0
    gain = np.zeros(f.size, dtype=np.float32)
    rise = (f > lo0) & (f < lo1)
    gain[rise] = 0.5 - 0.5 * np.cos(np.pi * (f[rise] - lo0) / (lo1 - lo0))
    gain[(f >= lo1) & (f <= hi0)] = 1.0
    fall = (f > hi0) & (f < hi1)
    gain[fall] = 0.5 + 0.5 * np.cos(np.pi * (f[fall] - hi0) / (hi1 - hi0))
    spec *= gain
    return sfft.irfft(spec, nfft)[:n]


def _crossings(y: np.ndarray) -> np.ndarray:
    """Times (in samples) of Schmitt-confirmed zero crossings of ``y``."""
    rms = float(np.sqrt(np.mean(y.astype(np.float64) ** 2)))
    if not rms > 0.0:
        return np.zeros(0)
    h = 0.15 * rms
    state = np.zeros(y.size, dtype=np.int8)
    state[y > h] = 1
    state[y < -h] = -1
    idx = np.flatnonzero(state)
    if idx.size < 2:
        return np.zeros(0)
    sv = state[idx]
    change = np.flatnonzero(sv[1:] != sv[:-1]) + 1
    confirm = idx[change]  # first sample beyond the opposite threshold
    pos = y >= 0
    zc = np.flatnonzero(pos[1:] != pos[:-1])  # sign change between zc and zc+1
    k = np.searchsorted(zc, confirm) - 1
    k = k[k >= 0]
    j = zc[k]
    y0 = y[j].astype(np.float64)
    y1 = y[j + 1].astype(np.float64)
    with np.errstate(invalid="ignore", divide="ignore"):
        frac = np.where(y0 != y1, y0 / (y0 - y1), 0.5)
    return np.unique(j + np.clip(frac, 0.0, 1.0))


def decode_samples(samples, sample_rate) -> DecodeResult:
    """Decode KCS tones given as an array of samples.

    Parameters
    ----------
    samples : array_like
        The recording (any scale; polarity does not matter).
    sample_rate : float
        Hz, ≥ 8000.

    Returns
    -------
    DecodeResult

    Raises
    ------
    NoLeaderError
        No carrier, or no mark run of ≥ 0.9 s.
    TruncatedTapeError
        The recording ends, or the carrier drops out, inside a frame.
    UnsupportedWavError
        ``sample_rate`` below 8000 Hz.
    """
    fs = float(sample_rate)
    if not fs >= 8000.0 or not math.isfinite(fs):
        raise UnsupportedWavError(f"sample rate {sample_rate} Hz; the decoder needs ≥ 8000 Hz")
    x = np.asarray(samples, dtype=np.float32).ravel()
    if x.size < int(MIN_LEADER_S * fs) or not np.all(np.isfinite(x[:: max(1, x.size // 4096)])):
        if x.size >= int(MIN_LEADER_S * fs) and not np.all(np.isfinite(x)):
            raise UnsupportedWavError("samples contain NaN or infinity")
        raise NoLeaderError(f"recording of {x.size / fs:.2f} s is too short to hold a leader")
    if not np.all(np.isfinite(x)):
        raise UnsupportedWavError("samples contain NaN or infinity")
    x = x - np.float32(x.mean())
    y = _bandpass(x, fs)
    tc = _crossings(y)
    if tc.size < 100:
        raise NoLeaderError("no carrier: the recording holds no KCS tones")

    # Glitches: a spurious pair of crossings inside one half-cycle.
    mark_half = fs / (2.0 * MARK_HZ)
    space_half = fs / (2.0 * SPACE_HZ)
    d = np.diff(tc)
    glitch = np.flatnonzero(d < 0.4 * mark_half)
    if glitch.size:
        keep = np.ones(tc.size, dtype=bool)
        keep[glitch] = False
        keep[glitch + 1] = False
        keep[0] = keep[-1] = True
        tc = tc[keep]
        d = np.diff(tc)
    if d.size < 100:
        raise NoLeaderError("no carrier: the recording holds no KCS tones")

    # Carrier check: RMS level per one-bit window against the typical level;
    # long silences (no crossings for 2.5 space half-cycles) count too.
    win = max(int(fs / BAUD), 1)
    nwin = max(y.size // win, 1)
    rms_w = np.sqrt(np.mean(np.square(y[: nwin * win].reshape(nwin, -1), dtype=np.float64), axis=1))
    loud = rms_w[rms_w > 0.2 * rms_w.max()]
    ref = float(np.median(loud)) if loud.size else 0.0
    weak_win = rms_w < 0.4 * ref
    wi = np.minimum((tc[:-1] // win).astype(np.int64), nwin - 1)
    weak = weak_win[wi] | (d > 2.5 * space_half)

    # Mark/space with a two-means refinement of the threshold.
    thr = math.sqrt(mark_half * space_half)
    for _ in range(2):
        m, s = d[(d < thr) & ~weak], d[(d >= thr) & ~weak]
        if m.size == 0 or s.size == 0:
            break
        thr = math.sqrt(float(np.median(m)) * float(np.median(s)))
    is_space = (d >= thr) & ~weak
    is_mark = (d < thr) & ~weak

    # Leader: ≥ 0.9 s of mark, without a pair of consecutive space
    # half-cycles and without a loss of carrier.
    pair = np.flatnonzero(is_space[:-1] & is_space[1:])
    run_starts = pair[np.concatenate([[True], np.diff(pair) > 1])] if pair.size else pair
    events = np.union1d(run_starts, np.flatnonzero(weak))
    edges_t = np.concatenate([[tc[0]], tc[events], [tc[-1]]])
    lengths = np.diff(edges_t) / fs
    long_runs = np.flatnonzero(lengths >= MIN_LEADER_S)
    leader_idx = None
    for r in long_runs:
        h0 = 0 if r == 0 else events[r - 1] + 1
        h1 = events[r] if r < events.size else d.size
        seg_mark = is_mark[h0:h1]
        if seg_mark.size and seg_mark.mean() > 0.9:
            leader_idx = (h0, h1)
            break
    if leader_idx is None:
        raise NoLeaderError("no leader: no stretch of ≥ 0.9 s of mark tone before the data")
    h0, h1 = leader_idx
    leader_s = float((tc[h1] - tc[h0]) / fs)
    med_mark = float(np.median(d[h0:h1][is_mark[h0:h1]]))
    speed = mark_half / med_mark
    warnings = []
    if leader_s < NOMINAL_LEADER_S / speed - 0.05:
        warnings.append(f"leader only {leader_s:.2f} s (the unit writes ≥ 5 s)")
    if abs(speed - 1.0) > 0.055:
        warnings.append(f"tape speed {100 * (speed - 1):+.1f} % off nominal (beyond ±5 %)")

    # Count positions in bit units; mark measure prefix; weak prefix.
    w = np.where(is_space, 1.0 / 8.0, 1.0 / 16.0)
    w[weak] = d[weak] / (16.0 * mark_half / speed)
    P = np.concatenate([[0.0], np.cumsum(w)])
    M = np.concatenate([[0.0], np.cumsum(w * is_mark)])
    W = np.concatenate([[0], np.cumsum(weak)])
    H = d.size
    p_end = float(P[-1])

    # Frame starts: space half-cycle pairs that follow a mark half-cycle.
    prev_mark = np.concatenate([[False], is_mark[:-1]])
    cand = np.flatnonzero(is_space[:-1] & is_space[1:] & prev_mark[:-1])
    cand = cand[cand >= h1 - 1]
    cand_pos = P[cand].tolist()

    def mark_measure(xs):
        h = np.clip(np.searchsorted(P, xs, side="right") - 1, 0, H - 1)
        return M[h] + np.clip(xs - P[h], 0.0, w[h]) * is_mark[h]

    slots = np.arange(12, dtype=np.float64)
    data = bytearray()
    framing = []
    search = P[max(h1 - 1, 0)]
    k = bisect_left(cand_pos, search)
    prev_end = h1  # half-cycle index where the leader or the previous frame ended
    while k < len(cand_pos):
        p0 = cand_pos[k]
        if p0 + 10.5 > p_end:
            raise TruncatedTapeError(len(data), bytes(data), "the recording ends")
        hs, he = cand[k], min(np.searchsorted(P, p0 + 11.0), H)
        if W[he] - W[hs] > 0:
            raise TruncatedTapeError(len(data), bytes(data), "the carrier drops out")
        if W[hs] - W[prev_end] > 0:
            raise TruncatedTapeError(
                len(data), bytes(data), "the carrier drops out (whole bytes may be lost)"
            )
        frac = np.diff(mark_measure(p0 + slots))
        frac[10] = frac[10] / max(min(1.0, p_end - p0 - 10.0), 1e-9)
        if frac[0] >= 0.5:  # not a start bit after all
            k = bisect_left(cand_pos, p0 + 0.5, lo=k + 1)
            continue
        bits = frac[1:9] > 0.5
        data.append(int(np.dot(bits, 1 << np.arange(8))))
        if not (frac[9] > 0.5 and frac[10] > 0.5):
            framing.append(len(data) - 1)
        prev_end = he
        search = p0 + 9.5
        k = bisect_left(cand_pos, search, lo=k + 1)
    # A start bit in the last frame-length of the recording that never became a
    # byte: the recording ends inside that frame.
    late = pair[(P[pair] >= search) & (P[pair] > p_end - 11.0)]
    if late.size and (data or leader_idx is not None):
        raise TruncatedTapeError(len(data), bytes(data), "the recording ends")
    if not data and h0 > 0 and run_starts.size and run_starts[0] < h0:
        raise NoLeaderError(
            "no leader: tones with data come before the first ≥ 0.9 s "
            "of mark, and nothing decodes after it"
        )
    return DecodeResult(bytes(data), framing, speed, leader_s, warnings)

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


@dataclass
class _HalfCycles:
    """The recording as a sequence of half-cycles (steps 1–4 of the module notes).

    ``tc`` holds the crossing times (samples), ``d`` the half-cycle lengths
    between them; ``is_mark``, ``is_space`` and ``weak`` classify each
    half-cycle (``weak``: no carrier there).
    """

    tc: np.ndarray
    d: np.ndarray
    is_mark: np.ndarray
    is_space: np.ndarray
    weak: np.ndarray


@dataclass
class _Leader:
    """Where the leader is (half-cycle indices h0 … h1) and what it tells."""

    h0: int
    h1: int
    seconds: float
    speed: float
    pair: np.ndarray  # first half-cycle of every pair of consecutive spaces
    run_starts: np.ndarray  # first pair of each run of such pairs


def _samples_to_decode(samples, sample_rate) -> tuple[float, np.ndarray]:
    """Check the rate and the samples; return them as (Hz, float32 array)."""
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
    return fs, x


def _crossing_times(x: np.ndarray, fs: float) -> tuple[np.ndarray, np.ndarray]:
    """Steps 1–3a: band-pass, zero crossings without glitches; returns (y, tc)."""
    x = x - np.float32(x.mean())
    y = _bandpass(x, fs)
    tc = _crossings(y)
    if tc.size < 100:
        raise NoLeaderError("no carrier: the recording holds no KCS tones")
    # Glitches: a spurious pair of crossings inside one half-cycle.
    mark_half = fs / (2.0 * MARK_HZ)
    glitch = np.flatnonzero(np.diff(tc) < 0.4 * mark_half)
    if glitch.size:
        keep = np.ones(tc.size, dtype=bool)
        keep[glitch] = False
        keep[glitch + 1] = False
        keep[0] = keep[-1] = True
        tc = tc[keep]
    if tc.size - 1 < 100:
        raise NoLeaderError("no carrier: the recording holds no KCS tones")
    return y, tc


def _no_carrier(y: np.ndarray, tc: np.ndarray, d: np.ndarray, fs: float) -> np.ndarray:
    """Step 3b: half-cycles without carrier.

    RMS level per one-bit window against the typical level; long silences
    (no crossings for 2.5 space half-cycles) count too.
    """
    space_half = fs / (2.0 * SPACE_HZ)
    win = max(int(fs / BAUD), 1)
    nwin = max(y.size // win, 1)
    rms_w = np.sqrt(np.mean(np.square(y[: nwin * win].reshape(nwin, -1), dtype=np.float64), axis=1))
    loud = rms_w[rms_w > 0.2 * rms_w.max()]
    ref = float(np.median(loud)) if loud.size else 0.0
    weak_win = rms_w < 0.4 * ref
    wi = np.minimum((tc[:-1] // win).astype(np.int64), nwin - 1)
    return weak_win[wi] | (d > 2.5 * space_half)


def _half_cycles(x: np.ndarray, fs: float) -> _HalfCycles:
    """Steps 1–4: from samples to classified half-cycles."""
    y, tc = _crossing_times(x, fs)
    d = np.diff(tc)
    weak = _no_carrier(y, tc, d, fs)
    # Mark/space with a two-means refinement of the threshold.
    thr = math.sqrt((fs / (2.0 * MARK_HZ)) * (fs / (2.0 * SPACE_HZ)))
    for _ in range(2):
        m, s = d[(d < thr) & ~weak], d[(d >= thr) & ~weak]
        if m.size == 0 or s.size == 0:
            break
        thr = math.sqrt(float(np.median(m)) * float(np.median(s)))
    return _HalfCycles(tc, d, (d < thr) & ~weak, (d >= thr) & ~weak, weak)


def _find_leader(hc: _HalfCycles, fs: float) -> _Leader:
    """Step 5a: the first ≥ 0.9 s of mark with no space pair and no carrier loss."""
    pair = np.flatnonzero(hc.is_space[:-1] & hc.is_space[1:])
    run_starts = pair[np.concatenate([[True], np.diff(pair) > 1])] if pair.size else pair
    events = np.union1d(run_starts, np.flatnonzero(hc.weak))
    edges_t = np.concatenate([[hc.tc[0]], hc.tc[events], [hc.tc[-1]]])
    lengths = np.diff(edges_t) / fs
    for r in np.flatnonzero(lengths >= MIN_LEADER_S):
        h0 = 0 if r == 0 else events[r - 1] + 1
        h1 = events[r] if r < events.size else hc.d.size
        seg_mark = hc.is_mark[h0:h1]
        if seg_mark.size and seg_mark.mean() > 0.9:
            break
    else:
        raise NoLeaderError("no leader: no stretch of ≥ 0.9 s of mark tone before the data")
    seconds = float((hc.tc[h1] - hc.tc[h0]) / fs)
    med_mark = float(np.median(hc.d[h0:h1][hc.is_mark[h0:h1]]))
    speed = fs / (2.0 * MARK_HZ) / med_mark
    return _Leader(h0, h1, seconds, speed, pair, run_starts)


def _leader_warnings(leader: _Leader) -> list:
    """Warnings about a short leader or a tape speed beyond ±5 %."""
    warnings = []
    if leader.seconds < NOMINAL_LEADER_S / leader.speed - 0.05:
        warnings.append(f"leader only {leader.seconds:.2f} s (the unit writes ≥ 5 s)")
    if abs(leader.speed - 1.0) > 0.055:
        warnings.append(f"tape speed {100 * (leader.speed - 1):+.1f} % off nominal (beyond ±5 %)")
    return warnings


class _BitClock:
    """Step 5b: half-cycle positions counted in bit units, with prefix sums.

    ``P[h]`` is where half-cycle ``h`` starts (bits), ``M`` the mark measure
    before it, ``W`` the number of carrier-less half-cycles before it.
    """

    def __init__(self, hc: _HalfCycles, leader: _Leader, fs: float):
        mark_half = fs / (2.0 * MARK_HZ)
        w = np.where(hc.is_space, 1.0 / 8.0, 1.0 / 16.0)
        w[hc.weak] = hc.d[hc.weak] / (16.0 * mark_half / leader.speed)
        self.w, self.is_mark = w, hc.is_mark
        self.P = np.concatenate([[0.0], np.cumsum(w)])
        self.M = np.concatenate([[0.0], np.cumsum(w * hc.is_mark)])
        self.W = np.concatenate([[0], np.cumsum(hc.weak)])
        self.H = hc.d.size
        self.end = float(self.P[-1])

    def mark_measure(self, xs: np.ndarray) -> np.ndarray:
        """How much mark there is before each position ``xs`` (bit units)."""
        h = np.clip(np.searchsorted(self.P, xs, side="right") - 1, 0, self.H - 1)
        return self.M[h] + np.clip(xs - self.P[h], 0.0, self.w[h]) * self.is_mark[h]


def _read_frames(hc: _HalfCycles, leader: _Leader, clock: _BitClock):
    """Step 5c: every frame after the leader; returns (data, framing, search).

    ``search`` is the bit position from which the next start bit would have
    been looked for.
    """
    h1 = leader.h1
    P, W, H, p_end = clock.P, clock.W, clock.H, clock.end
    # Frame starts: space half-cycle pairs that follow a mark half-cycle.
    prev_mark = np.concatenate([[False], hc.is_mark[:-1]])
    cand = np.flatnonzero(hc.is_space[:-1] & hc.is_space[1:] & prev_mark[:-1])
    cand = cand[cand >= h1 - 1]
    cand_pos = P[cand].tolist()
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
        frac = np.diff(clock.mark_measure(p0 + slots))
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
    return data, framing, search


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
    fs, x = _samples_to_decode(samples, sample_rate)
    hc = _half_cycles(x, fs)
    leader = _find_leader(hc, fs)
    warnings = _leader_warnings(leader)
    clock = _BitClock(hc, leader, fs)
    data, framing, search = _read_frames(hc, leader, clock)
    # A start bit in the last frame-length of the recording that never became a
    # byte: the recording ends inside that frame.
    pair = leader.pair
    if np.any((clock.P[pair] >= search) & (clock.P[pair] > clock.end - 11.0)):
        raise TruncatedTapeError(len(data), bytes(data), "the recording ends")
    starts = leader.run_starts
    if not data and leader.h0 > 0 and starts.size and starts[0] < leader.h0:
        raise NoLeaderError(
            "no leader: tones with data come before the first ≥ 0.9 s "
            "of mark, and nothing decodes after it"
        )
    return DecodeResult(bytes(data), framing, leader.speed, leader.seconds, warnings)

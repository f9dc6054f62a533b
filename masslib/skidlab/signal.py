"""Smoothing filters for sampled deceleration records (chapter VI).

Nothing here knows about skid tests: the functions take a sequence of
samples and return a smoothed one, so any lab module that reads a sampled
signal (this skid lab, a later crash lab) can use them.

* :func:`first_order_filter`: the report's eq 6-12,
  D(n) = D(n−1) + α·(X(n) − D(n−1)), a one-pole low-pass that lags.
* :func:`filter_alpha_exact`: α = T_s/(T_s + T).  The report prints
  α = 1/20 = 0.05 (:data:`FILTER_ALPHA_REPORT`); with T_s = 5 ms and
  T = 0.1 s the formula gives 0.005/0.105 = 0.0476.  Either way the −3 dB
  point is near 1.6 Hz, not the 10 Hz the text says.
* :func:`moving_average`: a centred average, no lag (for looking, not for
  real-time use).
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt
from scipy import signal as _scipy_signal

from masslib import validate
from masslib.skidlab.record import SAMPLE_INTERVAL_S

#: Eq 6-12 filter constant as the report prints it (1/20).
FILTER_ALPHA_REPORT = 0.05


def filter_alpha_exact(
    sample_interval_s: float = SAMPLE_INTERVAL_S, period_s: float = 0.1
) -> float:
    """The eq 6-12 constant computed from its definition, α = T_s/(T_s + T).

    Parameters
    ----------
    sample_interval_s : float
        Sample interval T_s, s, > 0 (default: the skid logger's 5 ms,
        :data:`masslib.skidlab.record.SAMPLE_INTERVAL_S`).
    period_s : float
        Filter time constant T, s, > 0 (default: the report's 0.1 s).

    Returns
    -------
    float
        0.005/0.105 = 0.0476 for the report's values.
    """
    ts = validate.positive("sample_interval_s", sample_interval_s, "s")
    t = validate.positive("period_s", period_s, "s")
    return ts / (ts + t)


def first_order_filter(x: npt.ArrayLike, alpha: float = FILTER_ALPHA_REPORT) -> np.ndarray:
    """Eq 6-12: D(n) = D(n−1) + α·(X(n) − D(n−1)), starting at D(0) = X(0).

    Parameters
    ----------
    x : array_like
        Unfiltered samples X(n).
    alpha : float
        Filter constant in (0, 1]; 0.05 as printed, 0.0476 exact.

    Returns
    -------
    numpy.ndarray
        D(n), the same length as ``x`` (empty for an empty input).

    Raises
    ------
    masslib.validate.InputError
        ``alpha`` outside (0, 1].
    """
    a = validate.in_range("alpha", alpha, "", 0.0, 1.0, lo_open=True)
    samples = np.asarray(x, dtype=float)
    if samples.size == 0:
        return samples.copy()
    y, _ = _scipy_signal.lfilter([a], [1.0, a - 1.0], samples, zi=[(1.0 - a) * samples[0]])
    return np.asarray(y)


def moving_average(x: npt.ArrayLike, n: int) -> np.ndarray:
    """Centred moving average over ``n`` samples (no lag; the ends use what exists).

    Parameters
    ----------
    x : array_like
        Samples.
    n : int
        Window length, samples, ≥ 1.

    Returns
    -------
    numpy.ndarray
        The averages, the same length as ``x``.

    Raises
    ------
    masslib.validate.InputError
        ``n`` below 1.
    """
    width = int(validate.in_range("n", n, "samples", 1, 1_000_000))
    samples = np.asarray(x, dtype=float)
    kernel = np.ones(width)
    num = np.convolve(samples, kernel, mode="same")
    den = np.convolve(np.ones_like(samples), kernel, mode="same")
    return num / den


__all__ = [
    "FILTER_ALPHA_REPORT",
    "filter_alpha_exact",
    "first_order_filter",
    "moving_average",
]

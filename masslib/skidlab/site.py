"""A test site's distance-vs-speed curve, the Fig. 6-33 estimate, a measured μ(V).

Several skid tests at one site, each analysed by :func:`masslib.skidlab.analysis.analyze_record`,
give the site's characteristics:

* :func:`site_curve`: distance to stop as a function of speed (Fig. 6-32),
  averaged over the tests that reach each speed.
* :func:`estimate_onset_speed`: the Fig. 6-33 procedure.  An accident car
  left ``skid_length_ft`` of marks and hit something at ``impact_speed_mph``.
  Had it skidded on to rest it would have needed the distance the site curve
  gives for the impact speed; add the skid length, read the speed for that
  total distance.  Beyond the fastest test the curve is extended as a
  straight line, and the answer is flagged as an extrapolation.
* :func:`measured_friction_curve`: μ binned by speed over all tests, as a
  :class:`masslib.physics.tire.FrictionCurve` that :func:`masslib.physics.trajectory.simulate`
  accepts as ``mu`` in place of the linear law μ(1 + C_μ|V|) of eq 3-12.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np

from masslib import limits, validate
from masslib.physics.tire import FrictionCurve
from masslib.skidlab.analysis import SkidAnalysis
from masslib.skidlab.signal import moving_average


@dataclass(frozen=True)
class SiteCurve:
    """Distance to stop against speed at one site (Fig. 6-32).

    Attributes
    ----------
    speed_mph : numpy.ndarray
        Increasing speed grid, mph, from 0 to the fastest test.
    distance_ft : numpy.ndarray
        Mean distance to rest from that speed, ft.
    n_tests : numpy.ndarray
        How many tests cover each grid speed.
    max_tested_mph : float
    slope_ft_per_mph : float
        Slope of the straight-line extension (fitted to the top 5 mph).
    label : str
    """

    speed_mph: np.ndarray
    distance_ft: np.ndarray
    n_tests: np.ndarray
    max_tested_mph: float
    slope_ft_per_mph: float
    label: str = ""

    @property
    def max_tested_ft(self) -> float:
        """Distance to rest from the fastest tested speed, ft."""
        return float(self.distance_ft[-1])

    def distance_at(self, speed_mph: float) -> tuple[float, bool]:
        """(distance_ft, extrapolated) for a speed in mph."""
        v = validate.within("speed_mph", speed_mph, limits.SPEED_MPH)
        if v <= self.max_tested_mph:
            return float(np.interp(v, self.speed_mph, self.distance_ft)), False
        return self.max_tested_ft + self.slope_ft_per_mph * (v - self.max_tested_mph), True

    def speed_at(self, distance_ft: float) -> tuple[float, bool]:
        """(speed_mph, extrapolated) for a distance to stop in ft."""
        d = validate.in_range("distance_ft", distance_ft, "ft", 0.0, 5000.0)
        if d <= self.max_tested_ft:
            return float(np.interp(d, self.distance_ft, self.speed_mph)), False
        return self.max_tested_mph + (d - self.max_tested_ft) / self.slope_ft_per_mph, True


def site_curve(
    analyses: Iterable[SkidAnalysis], *, step_mph: float = 0.25, label: str = ""
) -> SiteCurve:
    """Combine several tests at one site into a distance-vs-speed curve.

    Parameters
    ----------
    analyses : sequence of masslib.skidlab.analysis.SkidAnalysis
    step_mph : float
        Grid spacing, mph, 0.01 … 5.
    label : str

    Returns
    -------
    SiteCurve

    Raises
    ------
    masslib.validate.InputError
        No analyses, or ``step_mph`` out of range.
    """
    analyses = list(analyses)
    if not analyses:
        raise validate.InputError("site_curve needs at least one analysed test")
    step = validate.in_range("step_mph", step_mph, "mph", 0.01, 5.0)
    curves = [a.speed_distance() for a in analyses]
    vmax = max(float(v[0]) for v, _ in curves)
    grid = np.arange(0.0, vmax + 1e-9, step)
    if grid[-1] < vmax:
        grid = np.append(grid, vmax)
    total = np.zeros(grid.size)
    count = np.zeros(grid.size)
    for v, d in curves:
        vr, dr = v[::-1], d[::-1]  # speed non-decreasing from the stop
        vu, first = np.unique(vr, return_index=True)
        du = dr[first]
        cover = grid <= vu[-1] + 1e-9
        total[cover] += np.interp(grid[cover], vu, du)
        count[cover] += 1
    dist = np.maximum.accumulate(total / np.maximum(count, 1))
    top = grid >= vmax - 5.0
    slope = float(np.polyfit(grid[top], dist[top], 1)[0]) if top.sum() >= 2 else 0.0
    if not slope > 0.0:
        slope = float(dist[-1] / max(vmax, 1e-9))
    return SiteCurve(grid, dist, count.astype(int), vmax, slope, label)


@dataclass(frozen=True)
class OnsetEstimate:
    """Result of the Fig. 6-33 procedure.

    Attributes
    ----------
    speed_mph : float
        Minimum speed at the start of the skid marks.
    extrapolated : bool
        True if the answer lies beyond the fastest test (straight-line
        extension of the curve).
    impact_distance_ft : float
        Distance the car would still have needed from the impact speed.
    total_distance_ft : float
        That plus the skid length.
    """

    speed_mph: float
    extrapolated: bool
    impact_distance_ft: float
    total_distance_ft: float
    skid_length_ft: float
    impact_speed_mph: float

    def text(self) -> str:
        """The estimate in one sentence, flagged if it is an extrapolation."""
        note = (
            " — EXTRAPOLATED beyond the tested range (straight-line extension)"
            if self.extrapolated
            else ""
        )
        return (
            f"{self.skid_length_ft:g} ft of skid + {self.impact_distance_ft:.1f} ft "
            f"(the skid-to-rest distance from {self.impact_speed_mph:g} mph) = "
            f"{self.total_distance_ft:.1f} ft → at least {self.speed_mph:.1f} mph at the "
            f"start of the skid{note}"
        )


def estimate_onset_speed(
    curve: SiteCurve, skid_length_ft: float, impact_speed_mph: float = 0.0
) -> OnsetEstimate:
    """Fig. 6-33: speed at the start of a skid that ended in an impact.

    Parameters
    ----------
    curve : SiteCurve
    skid_length_ft : float
        Measured skid marks, ft.
    impact_speed_mph : float
        Estimated speed at impact (0 if the car skidded to rest), mph.
    """
    s = validate.positive("skid_length_ft", skid_length_ft, "ft", 2000.0)
    vi = validate.in_range("impact_speed_mph", impact_speed_mph, "mph", 0.0, 150.0)
    d_imp, x1 = curve.distance_at(vi)
    v, x2 = curve.speed_at(d_imp + s)
    return OnsetEstimate(v, x1 or x2, d_imp, d_imp + s, s, vi)


def measured_friction_curve(
    analyses: Iterable[SkidAnalysis],
    *,
    bin_mph: float = 2.5,
    min_speed_mph: float = 2.0,
    skip_s: float = 0.3,
    smooth_samples: int = 10,
    source: str = "measured (synthetic skid tests)",
) -> FrictionCurve:
    """μ(V) from several skid tests, for TRAJECT.

    The unfiltered, recalibrated μ(t) of each test is smoothed with a
    centred 50 ms average (no lag, unlike eq 6-12), paired with the speed at
    the same instant, and averaged in speed bins.  The brake build-up
    (first ``skip_s``) and the last slow metres (below ``min_speed_mph``)
    are left out.

    Returns
    -------
    masslib.physics.tire.FrictionCurve
        Knots at the bin centres; held constant outside them.
    """
    analyses = list(analyses)
    if not analyses:
        raise validate.InputError("measured_friction_curve needs at least one analysed test")
    width = validate.in_range("bin_mph", bin_mph, "mph", 0.25, 20.0)
    speeds, mus = [], []
    for a in analyses:
        mu = moving_average(a.mu_t, smooth_samples)
        sel = (
            (a.t_s >= skip_s)
            & (np.arange(a.t_s.size) <= a.stop_index)
            & (a.speed_mph_t >= min_speed_mph)
        )
        speeds.append(a.speed_mph_t[sel])
        mus.append(mu[sel])
    v = np.concatenate(speeds)
    m = np.concatenate(mus)
    if v.size == 0:
        raise validate.InputError("no skid samples above min_speed_mph to build a μ(V) curve")
    edges = np.arange(min_speed_mph, v.max() + width, width)
    which = np.digitize(v, edges) - 1
    knots_v, knots_mu = [], []
    for b in range(edges.size - 1):
        sel = which == b
        if np.count_nonzero(sel) >= 5:
            knots_v.append(float(v[sel].mean()))
            knots_mu.append(float(np.clip(m[sel].mean(), 0.0, 2.0)))
    return FrictionCurve(tuple(knots_v), tuple(knots_mu), source)


def format_results_table(analyses: Iterable[SkidAnalysis], title: str = "") -> str:
    """A Table 6-2 style text table, one column per test.

    Parameters
    ----------
    analyses : iterable of masslib.skidlab.analysis.SkidAnalysis
    title : str
        First line of the table (omitted if empty).

    Returns
    -------
    str
    """
    analyses = list(analyses)
    rows = [a.table() for a in analyses]
    names = [r[0] for r in rows[0]] if rows else []
    width = max((len(n) for n in names), default=10) + 2
    colw = max([18] + [len(v) + 2 for r in rows for _, v in r])
    head = "Description".ljust(width) + "".join(
        (a.label or f"Test {i + 1}").center(colw) for i, a in enumerate(analyses)
    )
    lines = [title, head, "-" * len(head)] if title else [head, "-" * len(head)]
    for k, name in enumerate(names):
        lines.append(name.ljust(width) + "".join(r[k][1].center(colw) for r in rows))
    return "\n".join(lines)


__all__ = [
    "SiteCurve",
    "site_curve",
    "OnsetEstimate",
    "estimate_onset_speed",
    "measured_friction_curve",
    "format_results_table",
]

"""CRASH: impulse-momentum analysis of the impact phase (chapter IV).

Both vehicles are rigid bodies.  During the short impact a single force
impulse F̂ acts on vehicle 2 and −F̂ on vehicle 1, so linear momentum gives
four equations (eq 4-6) and angular momentum about each c.g. one more per
vehicle (eq 4-10).  Of the twenty variables in them, the investigator
decides which are known; :mod:`masslib.physics.classification` solves any
classification.  This module is the explicit solution of the classification
the report recommends (Table 4-3), eqs 4-11 … 4-13:

* known: masses, yaw inertias, the separation velocities and yaw rates
  (from TRAJECT), the pre-impact directions of travel θ_jo and the
  pre-impact yaw rates Ω_jo (usually zero);
* unknown: the two impact speeds V_jo, the impulse components F̂x, F̂y and
  the two moment arms h_j.

Angles are in degrees at the interface, counter-clockwise from the scene x
axis.  ``heading_deg`` is the direction of travel just before impact (what
Table 5-10 prints as the "impact direction").
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from masslib import limits, validate
from masslib.units import IN_LBF_PER_FT_LBF, RAD_PER_DEG, in_s_to_mph, mph_to_in_s

#: |sin(θ2o − θ1o)| below this makes eq 4-11 useless (near-collinear approach).
COLLINEAR_SIN = 0.02


class SingularImpactError(validate.InputError):
    """The classification cannot be solved for these values (see the message)."""


def _pair(name, value, limit=limits.UNBOUNDED, unit=None):
    unit = limit.unit if unit is None else unit
    limit = limits.Range(limit.lo, limit.hi, unit, limit.lo_open, limit.hi_open)
    try:
        a, b = value
    except (TypeError, ValueError):
        raise validate.InputError(
            f"{name} must be a pair (vehicle 1, vehicle 2) in {unit}, got {value!r}"
        ) from None
    return (validate.within(f"{name}[0]", a, limit), validate.within(f"{name}[1]", b, limit))


@dataclass(frozen=True)
class ImpactResult:
    """The CRASH output for one impact (Table 5-10 layout)."""

    impact_speed_mph: tuple
    heading_deg: tuple
    moment_arm_in: tuple
    delta_v_mph: tuple
    impulse_lbf_s: float
    impulse_components_lbf_s: tuple
    impulse_direction_deg: float
    restitution_report: float
    restitution_normal: float
    energy_loss_ft_lbf: float
    inputs: dict

    def lines(self) -> list:
        """The result as display lines, like the GDU's CRASH screen."""
        v, h, d = self.impact_speed_mph, self.moment_arm_in, self.delta_v_mph
        th = self.heading_deg
        return [
            "CRASH - IMPACT ANALYSIS (eqs 4-11 to 4-13)",
            f"{'':24s}{'VEH 1':>10s}{'VEH 2':>10s}",
            f"{'IMPACT VELOCITY (MPH)':24s}{v[0]:10.2f}{v[1]:10.2f}",
            f"{'IMPACT DIRECTION (DEG)':24s}{th[0]:10.1f}{th[1]:10.1f}",
            f"{'MOMENT ARM (IN)':24s}{h[0]:10.2f}{h[1]:10.2f}",
            f"{'DELTA V (MPH)':24s}{d[0]:10.2f}{d[1]:10.2f}",
            f"{'FORCE IMPULSE (LB-SEC)':24s}{self.impulse_lbf_s:20.1f}",
            f"{'IMPULSE DIRECTION (DEG)':24s}{self.impulse_direction_deg:20.1f}",
            f"{'RESTITUTION (REPORT)':24s}{self.restitution_report:20.3f}",
            f"{'RESTITUTION (NORMAL)':24s}{self.restitution_normal:20.3f}",
            f"{'ENERGY LOSS (FT-LB)':24s}{self.energy_loss_ft_lbf:20.0f}",
        ]

    def __str__(self):
        return "\n".join(self.lines())


def _vec(speed_mph, direction_deg):
    v = mph_to_in_s(speed_mph)
    a = direction_deg * RAD_PER_DEG
    return v * math.cos(a), v * math.sin(a)


def solve_impact(
    *,
    mass,
    yaw_inertia,
    post_speed_mph,
    post_direction_deg,
    post_yaw_rate_deg_s,
    heading_deg,
    pre_yaw_rate_deg_s=(0.0, 0.0),
) -> ImpactResult:
    """Impact speeds from separation conditions: the Table 4-3 solution.

    Parameters
    ----------
    mass : pair of float
        m_j, lbf·s²/in, > 0.
    yaw_inertia : pair of float
        I_zj, lbf·s²·in, > 0.
    post_speed_mph : pair of float
        Separation speeds V_jτ, mph, 0 … 200.
    post_direction_deg : pair of float
        Directions of the separation velocities, deg.
    post_yaw_rate_deg_s : pair of float
        Separation yaw rates Ω_jτ, deg/s.
    heading_deg : pair of float
        Pre-impact directions of travel θ_jo, deg.
    pre_yaw_rate_deg_s : pair of float
        Pre-impact yaw rates Ω_jo, deg/s (Table 4-3 assumes 0).

    Returns
    -------
    ImpactResult
        Impact speeds (eq 4-11), impulse and its direction ζ (eqs 4-11,
        4-12, 4-5), moment arms h_j = I_zj(Ω_jτ − Ω_jo)/|F̂| (eq 4-13 in its
        general form), ΔV of each vehicle, kinetic energy lost, and the
        coefficient of restitution under two definitions:

        ``restitution_report``
            (V2τ − V1τ)/(V1o − V2o) with scalar speeds: the definition that
            gives Table 5-10's 0.158.
        ``restitution_normal``
            minus the ratio of the c.g. relative velocity components along
            the impulse direction after and before impact: the usual
            definition, ≈ 0.146 for the broadside case.

    Raises
    ------
    SingularImpactError
        When sin(θ2o − θ1o) ≈ 0: with near-collinear approach directions,
        linear momentum cannot separate the two speeds.
    """
    m = _pair("mass", mass, limits.MASS_LBF_S2_IN)
    inertia = _pair("yaw_inertia", yaw_inertia, limits.YAW_INERTIA_LBF_S2_IN)
    vt = _pair("post_speed_mph", post_speed_mph, limits.SPEED_MPH)
    dt = _pair("post_direction_deg", post_direction_deg, unit="deg")
    wt = _pair("post_yaw_rate_deg_s", post_yaw_rate_deg_s, limits.YAW_RATE_DEG_S)
    th = _pair("heading_deg", heading_deg, unit="deg")
    wo = _pair("pre_yaw_rate_deg_s", pre_yaw_rate_deg_s, limits.YAW_RATE_DEG_S)

    u1t, v1t = _vec(vt[0], dt[0])
    u2t, v2t = _vec(vt[1], dt[1])
    t1, t2 = th[0] * RAD_PER_DEG, th[1] * RAD_PER_DEG
    s21 = math.sin(t2 - t1)
    if abs(s21) < COLLINEAR_SIN:
        raise SingularImpactError(
            f"heading_deg = ({th[0]:g}, {th[1]:g}) deg: the approach directions are nearly "
            f"collinear (sin(θ2o − θ1o) = {s21:.4f}, need |sin| ≥ {COLLINEAR_SIN}). Eq 4-11 "
            f"divides by this: linear momentum alone cannot separate the two impact speeds. "
            f"Classify one impact speed as known, or use another relation (e.g. energy)."
        )
    # total momentum after impact equals total momentum before (eq 4-6 summed)
    px = m[0] * u1t + m[1] * u2t
    py = m[0] * v1t + m[1] * v2t
    # eq 4-11, written symmetrically (Cramer's rule on the summed eqs 4-6)
    v1o = (px * math.sin(t2) - py * math.cos(t2)) / (m[0] * s21)
    v2o = (py * math.cos(t1) - px * math.sin(t1)) / (m[1] * s21)
    u1o, w1o = v1o * math.cos(t1), v1o * math.sin(t1)
    u2o, w2o = v2o * math.cos(t2), v2o * math.sin(t2)
    fx = m[1] * (u2t - u2o)  # impulse on vehicle 2, eq 4-11
    fy = m[1] * (v2t - w2o)
    f = math.hypot(fx, fy)  # eq 4-12
    zeta = math.degrees(math.atan2(fy, fx))  # eq 4-5
    if f > 0.0:
        h = tuple(inertia[j] * (wt[j] - wo[j]) * RAD_PER_DEG / f for j in range(2))  # eq 4-13
    else:
        h = (math.nan, math.nan)
    dv = (
        in_s_to_mph(math.hypot(u1t - u1o, v1t - w1o)),
        in_s_to_mph(math.hypot(u2t - u2o, v2t - w2o)),
    )
    ke_before = 0.5 * (m[0] * v1o**2 + m[1] * v2o**2) + 0.5 * sum(
        inertia[j] * (wo[j] * RAD_PER_DEG) ** 2 for j in range(2)
    )
    ke_after = 0.5 * (m[0] * (u1t**2 + v1t**2) + m[1] * (u2t**2 + v2t**2)) + 0.5 * sum(
        inertia[j] * (wt[j] * RAD_PER_DEG) ** 2 for j in range(2)
    )
    s1o, s2o = in_s_to_mph(v1o), in_s_to_mph(v2o)
    e_report = (vt[1] - vt[0]) / (s1o - s2o) if s1o != s2o else math.nan
    if f > 0.0:
        nx, ny = fx / f, fy / f
        closing = (u2o - u1o) * nx + (w2o - w1o) * ny
        separating = (u2t - u1t) * nx + (v2t - v1t) * ny
        e_normal = -separating / closing if closing != 0.0 else math.nan
    else:
        e_normal = math.nan
    return ImpactResult(
        impact_speed_mph=(s1o, s2o),
        heading_deg=th,
        moment_arm_in=h,
        delta_v_mph=dv,
        impulse_lbf_s=f,
        impulse_components_lbf_s=(fx, fy),
        impulse_direction_deg=zeta,
        restitution_report=e_report,
        restitution_normal=e_normal,
        energy_loss_ft_lbf=(ke_before - ke_after) / IN_LBF_PER_FT_LBF,
        inputs=dict(
            mass=m,
            yaw_inertia=inertia,
            post_speed_mph=vt,
            post_direction_deg=dt,
            post_yaw_rate_deg_s=wt,
            heading_deg=th,
            pre_yaw_rate_deg_s=wo,
        ),
    )


def recover_post_directions(*, mass, impact_speed_mph, heading_deg, post_speed_mph):
    """Separation directions consistent with known speeds before and after.

    Used to rebuild the broadside scene: the report prints the separation
    speeds (Table 5-9) and the impact speeds and directions (Table 5-10)
    but not the separation directions (they were on the lost scale
    drawing).  Conservation of linear momentum (eq 4-6 summed over both
    vehicles) fixes them up to a mirror ambiguity.

    Returns
    -------
    list of (direction_1_deg, direction_2_deg, impulse_lbf_s)
        Every solution, with the impulse each implies; compare it with a
        published impulse to pick the right one.
    """
    m = _pair("mass", mass, limits.MASS_LBF_S2_IN)
    vo = _pair("impact_speed_mph", impact_speed_mph, limits.SPEED_MPH)
    th = _pair("heading_deg", heading_deg, unit="deg")
    vt = _pair(
        "post_speed_mph",
        post_speed_mph,
        limits.Range(0.0, limits.SPEED_MPH.hi, "mph", lo_open=True),
    )
    p = [m[0] * c + m[1] * d for c, d in zip(_vec(vo[0], th[0]), _vec(vo[1], th[1]))]
    a = m[0] * mph_to_in_s(vt[0])
    b = m[1] * mph_to_in_s(vt[1])
    pm = math.hypot(*p)
    # |P − b e(φ2)| = a  →  cos(φ2 − ψ) = (P² + b² − a²) / (2 P b), ψ = direction of P
    c = (pm**2 + b**2 - a**2) / (2.0 * pm * b)
    if abs(c) > 1.0:
        raise SingularImpactError(
            "post_speed_mph: no separation directions conserve momentum with these speeds"
        )
    psi = math.atan2(p[1], p[0])
    out = []
    for sgn in (1.0, -1.0):
        phi2 = psi + sgn * math.acos(c)
        q = (p[0] - b * math.cos(phi2), p[1] - b * math.sin(phi2))
        phi1 = math.atan2(q[1], q[0])
        u2o, w2o = _vec(vo[1], th[1])
        imp = m[1] * math.hypot(
            mph_to_in_s(vt[1]) * math.cos(phi2) - u2o, mph_to_in_s(vt[1]) * math.sin(phi2) - w2o
        )
        out.append((math.degrees(phi1) % 360.0, math.degrees(phi2) % 360.0, imp))
    return out


@dataclass(frozen=True)
class ImpactArrays:
    """CRASH for N impacts at once: every field an array over the N impacts.

    The fields mean what the same-named fields of :class:`ImpactResult`
    mean; pairs have shape (N, 2) (vehicle 1, vehicle 2), single values
    shape (N,).  ``ok`` marks the impacts that could be solved; the others
    (inputs outside their ranges, near-collinear approach) hold NaN.
    """

    impact_speed_mph: np.ndarray
    moment_arm_in: np.ndarray
    delta_v_mph: np.ndarray
    impulse_lbf_s: np.ndarray
    impulse_components_lbf_s: np.ndarray
    impulse_direction_deg: np.ndarray
    restitution_report: np.ndarray
    restitution_normal: np.ndarray
    energy_loss_ft_lbf: np.ndarray
    ok: np.ndarray

    def __len__(self) -> int:
        return int(self.ok.shape[0])


def _pairs(name, value, n, limit):
    """An (n, 2) float array of ``value`` and the mask of rows inside ``limit``."""
    try:
        a = np.broadcast_to(np.asarray(value, dtype=float), (n, 2))
    except ValueError:
        raise validate.InputError(
            f"{name} must be a pair (vehicle 1, vehicle 2) or an (N, 2) array in {limit.unit}, "
            f"got shape {np.shape(value)}"
        ) from None
    return a, validate.inside(a, limit).all(axis=1)


def _first_bad(name, a, good, limit):
    k = int(np.flatnonzero(~good)[0])
    raise validate.InputError(
        f"{name}[{k}] = ({a[k, 0]:g}, {a[k, 1]:g}) {limit.unit}: outside the accepted range "
        f"{limit.text()} (or not finite)"
    )


def solve_impact_many(
    *,
    mass,
    yaw_inertia,
    post_speed_mph,
    post_direction_deg,
    post_yaw_rate_deg_s,
    heading_deg,
    pre_yaw_rate_deg_s=(0.0, 0.0),
    invalid: str = "raise",
) -> ImpactArrays:
    """:func:`solve_impact` for N impacts at once (numpy arrays, no Python loop).

    The same formulas as :func:`solve_impact` (eqs 4-6, 4-11 … 4-13) applied
    to whole arrays; used by the Monte Carlo study, which needs one CRASH
    solution per sample.

    Parameters
    ----------
    mass, yaw_inertia, post_speed_mph, post_direction_deg, post_yaw_rate_deg_s, heading_deg,
    pre_yaw_rate_deg_s
        As for :func:`solve_impact`, each either one pair (the same for every
        impact) or an (N, 2) array, in the same units (lbf·s²/in,
        lbf·s²·in, mph, deg, deg/s).
    invalid : {"raise", "nan"}
        ``"raise"``: an input outside its range, or a near-collinear
        approach, raises :class:`~masslib.validate.InputError` (or
        :class:`SingularImpactError`) naming the first bad impact.
        ``"nan"``: those impacts get NaN results and ``ok`` False.

    Returns
    -------
    ImpactArrays
    """
    if invalid not in ("raise", "nan"):
        raise validate.InputError(f"invalid = {invalid!r}: give 'raise' or 'nan'")
    args = (mass, yaw_inertia, post_speed_mph, post_direction_deg, post_yaw_rate_deg_s)
    n = max(
        int(np.asarray(v).shape[0]) if np.ndim(v) == 2 else 1
        for v in (*args, heading_deg, pre_yaw_rate_deg_s)
    )
    deg = limits.Range(-math.inf, math.inf, "deg")
    checks = (
        ("mass", mass, limits.MASS_LBF_S2_IN),
        ("yaw_inertia", yaw_inertia, limits.YAW_INERTIA_LBF_S2_IN),
        ("post_speed_mph", post_speed_mph, limits.SPEED_MPH),
        ("post_direction_deg", post_direction_deg, deg),
        ("post_yaw_rate_deg_s", post_yaw_rate_deg_s, limits.YAW_RATE_DEG_S),
        ("heading_deg", heading_deg, deg),
        ("pre_yaw_rate_deg_s", pre_yaw_rate_deg_s, limits.YAW_RATE_DEG_S),
    )
    arrays = []
    ok = np.ones(n, dtype=bool)
    for name, value, limit in checks:
        a, good = _pairs(name, value, n, limit)
        if invalid == "raise" and not good.all():
            _first_bad(name, a, good, limit)
        arrays.append(a)
        ok &= good
    m, inertia, vt, dt, wt, th, wo = arrays
    vin = mph_to_in_s(vt)
    at = dt * RAD_PER_DEG
    t = th * RAD_PER_DEG
    # a sample already marked invalid may hold inf or NaN: no warning for it
    with np.errstate(invalid="ignore"):
        ut, vtt = vin * np.cos(at), vin * np.sin(at)
        s21 = np.sin(t[:, 1] - t[:, 0])
    collinear = np.abs(s21) < COLLINEAR_SIN
    if invalid == "raise" and collinear.any():
        k = int(np.flatnonzero(collinear)[0])
        raise SingularImpactError(
            f"heading_deg[{k}] = ({th[k, 0]:g}, {th[k, 1]:g}) deg: the approach directions are "
            f"nearly collinear (sin(θ2o − θ1o) = {s21[k]:.4f}, need |sin| ≥ {COLLINEAR_SIN})"
        )
    ok &= ~collinear
    s21 = np.where(ok, s21, 1.0)
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        # total momentum after impact = total momentum before (eq 4-6 summed)
        px = m[:, 0] * ut[:, 0] + m[:, 1] * ut[:, 1]
        py = m[:, 0] * vtt[:, 0] + m[:, 1] * vtt[:, 1]
        c1, s1, c2, s2 = np.cos(t[:, 0]), np.sin(t[:, 0]), np.cos(t[:, 1]), np.sin(t[:, 1])
        v1o = (px * s2 - py * c2) / (m[:, 0] * s21)  # eq 4-11
        v2o = (py * c1 - px * s1) / (m[:, 1] * s21)
        u1o, w1o, u2o, w2o = v1o * c1, v1o * s1, v2o * c2, v2o * s2
        fx = m[:, 1] * (ut[:, 1] - u2o)  # impulse on vehicle 2
        fy = m[:, 1] * (vtt[:, 1] - w2o)
        f = np.hypot(fx, fy)  # eq 4-12
        zeta = np.degrees(np.arctan2(fy, fx))  # eq 4-5
        fpos = f > 0.0
        fsafe = np.where(fpos, f, 1.0)
        h = inertia * (wt - wo) * RAD_PER_DEG / fsafe[:, None]  # eq 4-13
        h[~fpos] = np.nan
        dv = np.column_stack(
            [
                in_s_to_mph(np.hypot(ut[:, 0] - u1o, vtt[:, 0] - w1o)),
                in_s_to_mph(np.hypot(ut[:, 1] - u2o, vtt[:, 1] - w2o)),
            ]
        )
        ke_before = 0.5 * (m[:, 0] * v1o**2 + m[:, 1] * v2o**2) + 0.5 * np.sum(
            inertia * (wo * RAD_PER_DEG) ** 2, axis=1
        )
        ke_after = 0.5 * np.sum(m * (ut**2 + vtt**2), axis=1) + 0.5 * np.sum(
            inertia * (wt * RAD_PER_DEG) ** 2, axis=1
        )
        s1o, s2o = in_s_to_mph(v1o), in_s_to_mph(v2o)
        e_report = np.where(s1o != s2o, (vt[:, 1] - vt[:, 0]) / (s1o - s2o), np.nan)
        nx, ny = fx / fsafe, fy / fsafe
        closing = (u2o - u1o) * nx + (w2o - w1o) * ny
        separating = (ut[:, 1] - ut[:, 0]) * nx + (vtt[:, 1] - vtt[:, 0]) * ny
        e_normal = np.where(fpos & (closing != 0.0), -separating / closing, np.nan)
    out = dict(
        impact_speed_mph=np.column_stack([s1o, s2o]),
        moment_arm_in=h,
        delta_v_mph=dv,
        impulse_lbf_s=f,
        impulse_components_lbf_s=np.column_stack([fx, fy]),
        impulse_direction_deg=zeta,
        restitution_report=e_report,
        restitution_normal=e_normal,
        energy_loss_ft_lbf=(ke_before - ke_after) / IN_LBF_PER_FT_LBF,
    )
    for v in out.values():
        v[~ok] = np.nan
    return ImpactArrays(ok=ok, **out)

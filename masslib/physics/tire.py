"""The MASS tire model: a friction circle with speed-dependent friction.

Chapter III of the report, eqs 3-12 … 3-22, with the corrections listed in
``shared/notes/errata.md``.

Sign conventions (used by every function here and by TRAJECT)
-------------------------------------------------------------
* Angles are counter-clockwise positive, measured from the ground x axis.
* The *wheel heading* is the vehicle heading plus the wheel's steer angle
  (eq 3-14 writes it θ + ψ_i).
* ``circumferential_lbf`` (F_C) is positive **forward** along the wheel
  heading.  Braking gives a force opposing the wheel's forward motion.
* ``lateral_lbf`` (F_L) is positive toward the wheel's **left** (90°
  counter-clockwise from its heading).  With the slip angle of eq 3-14,
  α = θ + ψ − γ, this makes the linear law of eq 3-16, F_L = C·α, hold with
  its printed sign for a wheel rolling forwards.  F_L always opposes the
  lateral sliding velocity; for a wheel moving backwards that means the
  opposite sign relation to α (the report's warning under eq 3-17).
  Eqs 3-5 and 3-6 of the report count F_L positive to the *right*; read
  their F_L as the negative of ours.
* ``slip_angle_rad`` is eq 3-14, brought into [−π/2, π/2] by adding or
  subtracting π (the report's bound), so a wheel rolling backwards has a
  small slip angle, not one near π.

The model, in words
-------------------
1. Friction falls with wheel speed: μ_s = μ(1 + C_μ|V_w|) (eq 3-12), with
   C_μ ≤ 0 in s/in and |V_w| in in/s; μ_s is clamped at zero for very high
   speeds.  A measured curve (:class:`FrictionCurve`) can replace the
   linear law.
2. Tractive effort is given in percent of full lock-up: −100 % is a locked
   wheel, +100 % a spinning one.  The requested circumferential force is
   (effort/100)·μ_s·W.
3. Driving is limited by the full circle radius μ_s·W; at that limit the
   wheel spins and the lateral force vanishes.  Braking is limited by
   μ_s·W·cos α (friction circle, Fig. 3-6).  A fully locked wheel slides:
   its whole force μ_s·W points against its velocity.
4. The lateral force follows eq 3-22, corrected: with the non-dimensional
   slip β = C·α / √((μ_s W)² − F_C²) (eq 3-21), the force is
   √((μ_s W)² − F_C²) · (β − β|β|/3 + β³/27) for |β| < 3 and saturates at the
   remaining friction beyond (eq 3-19).  The printed ``+ β³`` has lost its
   /27: only the /27 form reaches 1 with zero slope at β = 3.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import numba
import numpy as np

from masslib import limits, validate
from masslib.units import RAD_PER_DEG, in_s_to_mph, mph_to_in_s

#: β at which the lateral force saturates (eq 3-20: the line C·α/3).
BETA_SATURATION = 3.0


def lateral_force_ratio(beta):
    """Lateral force as a fraction of the available friction, F_L/F_max.

    Eq 3-22 with the errata correction (the cubic term is β³/27)::

        f(β) = β − β|β|/3 + β³/27      for |β| < 3
        f(β) = sign(β)                 for |β| ≥ 3

    Parameters
    ----------
    beta : float or array_like
        Non-dimensional slip angle of eq 3-21, C·α / √((μW)² − F_C²).

    Returns
    -------
    float or numpy.ndarray
        F_L / F_max, odd in β, in [−1, 1]; f(3) = 1 and f′(3) = 0.
    """
    b = np.asarray(beta, dtype=float)
    cubic = b - b * np.abs(b) / 3.0 + b**3 / 27.0
    out = np.where(np.abs(b) < BETA_SATURATION, cubic, np.sign(b))
    return out if out.ndim else float(out)


def lateral_force_ratio_printed(beta):
    """Eq 3-22 exactly as the text extraction prints it (β − β|β|/3 + β³).

    For teaching only: plot it beside :func:`lateral_force_ratio` to see why
    the printed form cannot be right (it does not level off at β = 3).
    """
    b = np.asarray(beta, dtype=float)
    out = np.where(np.abs(b) < BETA_SATURATION, b - b * np.abs(b) / 3.0 + b**3, np.sign(b))
    return out if out.ndim else float(out)


@dataclass(frozen=True)
class FrictionCurve:
    """A tabulated friction law μ_s(V), for example from skid tests.

    Replaces the linear law μ(1 + C_μ|V|) of eq 3-12.  Between knots the
    coefficient is interpolated linearly; outside the tabulated range it is
    held at the end values.

    Parameters
    ----------
    speed_mph : sequence of float
        Strictly increasing wheel speeds, mph, each in [0, 200].
    mu : sequence of float
        Speed-adjusted friction coefficient at each speed, each in [0, 2].
    source : str
        Where the curve comes from ("measured", "synthetic", …), shown in
        explanations.
    """

    speed_mph: tuple
    mu: tuple
    source: str = "tabulated"

    def __post_init__(self):
        v = tuple(validate.within("speed_mph", s, limits.SPEED_MPH) for s in self.speed_mph)
        m = tuple(validate.within("mu", x, limits.MU) for x in self.mu)
        if len(v) < 1 or len(v) != len(m):
            raise validate.InputError(
                f"FrictionCurve needs as many mu values as speeds (at least 1); "
                f"got {len(v)} speeds and {len(m)} mu values"
            )
        if any(b <= a for a, b in zip(v, v[1:])):
            raise validate.InputError("FrictionCurve speed_mph must be strictly increasing")
        object.__setattr__(self, "speed_mph", v)
        object.__setattr__(self, "mu", m)

    def __call__(self, speed_mph):
        """μ_s at the given wheel speed(s) in mph."""
        return np.interp(speed_mph, self.speed_mph, self.mu)

    @classmethod
    def linear(cls, mu: float, c_mu_s_per_in: float) -> "FrictionCurve":
        """The report's law μ(1 + C_μ|V|), clamped at zero, as a table."""
        mu = validate.within("mu", mu, limits.MU)
        c = validate.within("c_mu", c_mu_s_per_in, limits.C_MU_S_PER_IN)
        if c == 0.0:
            return cls((0.0,), (mu,), "linear law of eq 3-12")
        v_zero_mph = min(in_s_to_mph(-1.0 / c), 200.0)
        return cls(
            (0.0, v_zero_mph),
            (mu, mu * (1.0 + c * mph_to_in_s(v_zero_mph))),
            "linear law of eq 3-12",
        )

    def knots_in_s(self):
        """(speeds in in/s, μ values) as numpy arrays, for the integrator."""
        return mph_to_in_s(np.asarray(self.speed_mph)), np.asarray(self.mu)


@numba.njit(cache=True)
def friction_table_mu(v_in_s, knots_v, knots_mu, n):
    """μ_s at wheel speed ``v_in_s`` from the first ``n`` knots of a table."""
    if n == 1 or v_in_s <= knots_v[0]:
        return knots_mu[0]
    if v_in_s >= knots_v[n - 1]:
        return knots_mu[n - 1]
    for k in range(1, n):
        if v_in_s <= knots_v[k]:
            f = (v_in_s - knots_v[k - 1]) / (knots_v[k] - knots_v[k - 1])
            return knots_mu[k - 1] + f * (knots_mu[k] - knots_mu[k - 1])
    return knots_mu[n - 1]


@numba.njit(cache=True)
def tire_core(vx, vy, heading, load, mu_s, c_rad, te_pct):
    """One wheel's forces; the compiled kernel behind :func:`tire_forces`.

    All inputs in internal units: in/s, rad, lbf, speed-adjusted μ_s,
    cornering stiffness in lbf/rad, tractive effort in percent.

    Returns (F_C, F_L, α, Fx, Fy): circumferential and lateral force in the
    wheel frame, slip angle, and the force resolved on the ground axes.
    """
    ch = math.cos(heading)
    sh = math.sin(heading)
    v_c = vx * ch + vy * sh  # forward component of the contact-patch velocity
    v_l = -vx * sh + vy * ch  # leftward component
    if v_c != 0.0:
        alpha = -math.atan(v_l / v_c)  # eq 3-14 reduced to |α| ≤ π/2
    elif v_l > 0.0:
        alpha = -0.5 * math.pi
    elif v_l < 0.0:
        alpha = 0.5 * math.pi
    else:
        alpha = 0.0
    fmax = mu_s * load
    speed = math.sqrt(vx * vx + vy * vy)
    if fmax <= 0.0:
        return 0.0, 0.0, alpha, 0.0, 0.0
    if te_pct <= -100.0:
        # Locked wheel: a full slide, μ_s·W straight against the velocity.
        if speed == 0.0:
            return 0.0, 0.0, alpha, 0.0, 0.0
        fx = -fmax * vx / speed
        fy = -fmax * vy / speed
        return fx * ch + fy * sh, -fx * sh + fy * ch, alpha, fx, fy
    if te_pct >= 100.0:
        # Spinning wheel: the whole circle goes to traction, F_L → 0.
        return fmax, 0.0, alpha, fmax * ch, fmax * sh
    request = abs(te_pct) / 100.0 * fmax
    if te_pct > 0.0:
        fc = request  # driving: forward whatever the motion (limit μW)
    elif te_pct < 0.0:
        limit = fmax * math.cos(alpha)  # braking limit μW cos α
        mag = request if request < limit else limit
        if v_c > 0.0:
            fc = -mag
        elif v_c < 0.0:
            fc = mag
        else:
            fc = 0.0
    else:
        fc = 0.0
    remaining_sq = fmax * fmax - fc * fc
    remaining = math.sqrt(remaining_sq) if remaining_sq > 0.0 else 0.0
    if remaining > 0.0 and v_l != 0.0:
        beta = c_rad * abs(alpha) / remaining  # eq 3-21, magnitude
        if beta < 3.0:
            ratio = beta - beta * beta / 3.0 + beta * beta * beta / 27.0  # eq 3-22 corrected
        else:
            ratio = 1.0  # eq 3-19: full slide
        # The lateral force opposes the lateral velocity whatever the sign of
        # α: a wheel moving backwards has the α-to-force sign reversed.
        fl = -remaining * ratio if v_l > 0.0 else remaining * ratio
    else:
        fl = 0.0
    return fc, fl, alpha, fc * ch - fl * sh, fc * sh + fl * ch


class TireForces(NamedTuple):
    """Result of :func:`tire_forces` (see the module docstring for signs)."""

    circumferential_lbf: float
    lateral_lbf: float
    slip_angle_rad: float


def speed_adjusted_mu(mu, c_mu_s_per_in, wheel_speed_in_s):
    """Eq 3-12: μ_s = μ(1 + C_μ|V_w|), clamped at zero.

    Parameters
    ----------
    mu : float
        Friction coefficient at zero speed, 0 … 2.
    c_mu_s_per_in : float
        Velocity coefficient C_μ in s/in, ≤ 0 (the report suggests
        −0.0003 … −0.0005; the broadside case uses −0.0002).
    wheel_speed_in_s : float or array_like
        |V_w| in in/s.
    """
    return np.maximum(0.0, mu * (1.0 + c_mu_s_per_in * np.abs(wheel_speed_in_s)))


def tire_forces(
    vx_in_s,
    vy_in_s,
    wheel_heading_rad,
    normal_load_lbf,
    mu,
    c_mu_s_per_in,
    cornering_stiffness_lbf_per_deg,
    tractive_effort_pct,
) -> TireForces:
    """Forces on one tire from its contact-patch velocity (eqs 3-12 … 3-22).

    Parameters
    ----------
    vx_in_s, vy_in_s : float
        Contact-patch velocity on the ground axes, in/s (eq 3-1).
    wheel_heading_rad : float
        Vehicle heading plus the wheel's steer angle, rad.
    normal_load_lbf : float
        Normal load W on the tire, lbf, > 0 (eqs 3-10, 3-11).
    mu : float
        Static friction coefficient μ, 0 … 2.
    c_mu_s_per_in : float
        Velocity coefficient C_μ, s/in, −0.01 … 0.
    cornering_stiffness_lbf_per_deg : float
        Cornering stiffness C at zero slip (eq 3-17), lbf/deg, > 0.
    tractive_effort_pct : float
        Percent of full lock-up, −100 (locked) … +100 (spinning).

    Returns
    -------
    TireForces
        ``(circumferential_lbf, lateral_lbf, slip_angle_rad)``:
        F_C positive forward along the wheel heading, F_L positive to the
        wheel's left, α per eq 3-14 in [−π/2, π/2].  The resultant never
        exceeds μ_s·W.
    """
    vx = validate.finite("vx_in_s", vx_in_s, "in/s")
    vy = validate.finite("vy_in_s", vy_in_s, "in/s")
    hd = validate.finite("wheel_heading_rad", wheel_heading_rad, "rad")
    w = validate.positive("normal_load_lbf", normal_load_lbf, "lbf")
    m = validate.within("mu", mu, limits.MU)
    c = validate.within("c_mu_s_per_in", c_mu_s_per_in, limits.C_MU_S_PER_IN)
    cs = validate.positive(
        "cornering_stiffness_lbf_per_deg", cornering_stiffness_lbf_per_deg, "lbf/deg"
    )
    te = validate.within("tractive_effort_pct", tractive_effort_pct, limits.TRACTIVE_EFFORT_PCT)
    mu_s = float(speed_adjusted_mu(m, c, math.hypot(vx, vy)))
    fc, fl, alpha, _, _ = tire_core(vx, vy, hd, w, mu_s, cs / RAD_PER_DEG, te)
    return TireForces(fc, fl, alpha)

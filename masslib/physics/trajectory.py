"""TRAJECT: integrate one vehicle's plane motion before or after impact.

Chapter III of the report.  The vehicle is a rigid body with three degrees
of freedom (x, y, heading); the only forces are the four tire forces of
:mod:`masslib.physics.tire`.  The state equation is eq 3-8, summed as eqs 3-5,
3-6 (forces) and 3-7/3-9 (yaw moment); it is integrated with the classical
fourth-order Runge–Kutta method at a fixed step (0.01 s by default, as the
report recommends in chapter V).

Post-crash runs (``t_end_s=None``) go until the vehicle is at rest; pre-crash
runs stop at ``t_end_s``, where the speed is in general not zero.

Zones
-----
MASS let each vehicle cross one straight boundary into a second zone with
its own steering, tractive effort and friction (chapter V).  Here any number
of :class:`Zone` objects may be given.  Each wheel takes the values of the
zone its contact patch is in, so a car straddling the asphalt/grass edge has
two wheels on each surface.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from masslib import limits, validate
from masslib.physics import _kernels as _engine
from masslib.physics.tire import FrictionCurve, linear_law_knots_mph
from masslib.physics.vehicle import Vehicle
from masslib.units import G_IN_S2, IN_PER_FT, RAD_PER_DEG, ft_to_in, in_s_to_mph, mph_to_in_s

#: Step and slide-time limits (their one home is :mod:`masslib.limits`).
MAX_SLIDE_TIME_S = limits.MAX_SLIDE_TIME_S
MIN_STEPS_IN_MOTION = limits.MIN_STEPS_IN_MOTION
MAX_DT_S = limits.MAX_DT_S
MIN_DT_S = limits.MIN_DT_S
MAX_STEPS = limits.MAX_STEPS


@dataclass(frozen=True)
class Zone:
    """A region beyond a straight boundary with its own wheel inputs.

    Parameters
    ----------
    boundary_ft : ((x1, y1), (x2, y2))
        Two points on the boundary line, ft, in the scene frame.
    mu, c_mu, steer_deg, tractive_effort_pct
        Values for wheels beyond the line (scalar for all wheels or one per
        wheel; ``mu`` may be a :class:`~masslib.physics.tire.FrictionCurve`).
        ``None`` keeps the value of the starting zone.
    name : str
        Label, e.g. ``"grass median"``.
    """

    boundary_ft: tuple
    mu: object = None
    c_mu: object = None
    steer_deg: object = None
    tractive_effort_pct: object = None
    name: str = "zone"


@dataclass
class Trajectory:
    """The output of one TRAJECT run, in investigator units.

    Arrays are sampled at every integration step.  Per-wheel arrays have
    shape (N, 4) in the order RF, LF, RR, LR; wheel forces follow the sign
    conventions of :mod:`masslib.physics.tire`.
    """

    vehicle: Vehicle
    t_s: np.ndarray
    x_ft: np.ndarray
    y_ft: np.ndarray
    heading_deg: np.ndarray
    speed_mph: np.ndarray
    velocity_direction_deg: np.ndarray
    yaw_rate_deg_s: np.ndarray
    ax_ft_s2: np.ndarray
    ay_ft_s2: np.ndarray
    yaw_accel_deg_s2: np.ndarray
    wheel_fc_lbf: np.ndarray
    wheel_fl_lbf: np.ndarray
    slip_angle_deg: np.ndarray
    wheel_zone: np.ndarray
    dt_s: float
    stopped: bool
    end_reason: str

    @property
    def distance_ft(self) -> float:
        """Length of the c.g. path, ft."""
        return float(np.sum(np.hypot(np.diff(self.x_ft), np.diff(self.y_ft))))

    @property
    def rest_time_s(self) -> float:
        """Time of the last sample: the rest time for a post-crash run."""
        return float(self.t_s[-1])

    @property
    def rest_position_ft(self) -> tuple:
        return (float(self.x_ft[-1]), float(self.y_ft[-1]))

    @property
    def rest_heading_deg(self) -> float:
        return float(self.heading_deg[-1])

    @property
    def final_speed_mph(self) -> float:
        return float(self.speed_mph[-1])

    def kinetic_energy_ft_lbf(self) -> np.ndarray:
        """Translational plus rotational kinetic energy at each sample, ft·lbf."""
        v = mph_to_in_s(self.speed_mph)
        om = self.yaw_rate_deg_s * RAD_PER_DEG
        return (0.5 * self.vehicle.mass * v**2 + 0.5 * self.vehicle.yaw_inertia * om**2) / IN_PER_FT

    def summary(self) -> str:
        x, y = self.rest_position_ft
        state = "at rest" if self.stopped else f"NOT at rest ({self.end_reason})"
        return (
            f"{self.vehicle.name}: {state} after {self.rest_time_s:.2f} s at "
            f"({x:.1f}, {y:.1f}) ft, heading {self.rest_heading_deg:.1f} deg, "
            f"path {self.distance_ft:.1f} ft"
        )


def _linear_knots_in_s(mu: float, c_mu: float) -> tuple:
    """Knots (in/s, μ) of eq 3-12's linear law, as :meth:`FrictionCurve.linear` tabulates it."""
    speeds, mus = linear_law_knots_mph(mu, c_mu)
    return tuple(mph_to_in_s(v) for v in speeds), mus


def _friction_tables(mu, c_mu, name):
    """Per-wheel friction laws → list of 4 (speeds in/s, μ) knot sequences."""
    if isinstance(mu, FrictionCurve):
        cm = validate.per_wheel_within(
            f"{name}c_mu", c_mu if c_mu is not None else 0.0, limits.C_MU_S_PER_IN
        )
        if any(c != 0.0 for c in cm):
            raise validate.InputError(
                f"{name}c_mu must be 0 s/in when mu is a FrictionCurve (the curve already "
                f"holds the speed dependence); accepted range [0, 0] s/in"
            )
        return [mu.knots_in_s()] * 4
    if isinstance(mu, (list, tuple)) and any(isinstance(m, FrictionCurve) for m in mu):
        if len(mu) != 4:
            raise validate.InputError(f"{name}mu needs 4 values (RF, LF, RR, LR), got {len(mu)}")
        return [
            m.knots_in_s()
            if isinstance(m, FrictionCurve)
            else FrictionCurve.linear(m, c_mu or 0.0).knots_in_s()
            for m in mu
        ]
    mus = validate.per_wheel_within(f"{name}mu", mu, limits.MU)
    cms = validate.per_wheel_within(
        f"{name}c_mu", 0.0 if c_mu is None else c_mu, limits.C_MU_S_PER_IN
    )
    if mus[1:] == mus[:-1] and cms[1:] == cms[:-1]:
        return [_linear_knots_in_s(mus[0], cms[0])] * 4
    return [_linear_knots_in_s(m, c) for m, c in zip(mus, cms)]


def _boundary(tag: str, boundary_ft, x0_in: float, y0_in: float) -> tuple:
    """A zone's boundary line in inches and the side of it that is *not* the start's."""
    (x1, y1), (x2, y2) = boundary_ft
    p = [ft_to_in(validate.finite(f"{tag}boundary_ft", q, "ft")) for q in (x1, y1, x2, y2)]
    if math.hypot(p[2] - p[0], p[3] - p[1]) < 1e-6:
        raise validate.InputError(
            f"{tag}boundary_ft: the two points coincide; give two "
            f"distinct points (ft) on the boundary line"
        )
    cross = (p[2] - p[0]) * (y0_in - p[1]) - (p[3] - p[1]) * (x0_in - p[0])
    if cross == 0.0:
        raise validate.InputError(
            f"{tag}boundary_ft passes through the start position; "
            f"the start c.g. must lie on one side of it"
        )
    return ((p[0], p[1]), (p[2], p[3])), -math.copysign(1.0, cross)


def _zone_arrays(vehicle, base, zones, x0_in, y0_in):
    """Build the [zone, wheel] parameter arrays for the engine."""
    all_zones = [base] + list(zones)
    steer, te, tables = [], [], []
    rear = vehicle.rear_steer_deg
    lines, sides = [], []
    prev = None
    for k, z in enumerate(all_zones):
        tag = "" if k == 0 else f"zones[{k - 1}]."
        if k > 0:
            line, side = _boundary(tag, z.boundary_ft, x0_in, y0_in)
            lines.append(line)
            sides.append(side)
        sd = z["steer_deg"] if k == 0 else z.steer_deg
        st = (
            prev[0]
            if sd is None
            else validate.per_wheel_within(f"{tag}steer_deg", sd, limits.STEER_DEG)
        )
        td = z["tractive_effort_pct"] if k == 0 else z.tractive_effort_pct
        tr = (
            prev[1]
            if td is None
            else validate.per_wheel_within(
                f"{tag}tractive_effort_pct", td, limits.TRACTIVE_EFFORT_PCT
            )
        )
        zm = z["mu"] if k == 0 else z.mu
        zc = z["c_mu"] if k == 0 else z.c_mu
        if zm is None and zc is None:
            tab = prev[2]
        else:
            zmu = zm if zm is not None else base["mu"]
            if zc is None:
                zc = None if isinstance(zmu, FrictionCurve) else base["c_mu"]
            tab = _friction_tables(zmu, zc, tag)
        prev = (st, tr, tab)
        # front wheels steer as given; the rear wheels also carry the rear-axle
        # rotation for damage (eqs 3-2 ... 3-4)
        steer.append((st[0], st[1], st[2] + rear, st[3] + rear))
        te.append(tr)
        tables.append(tab)
    # knot tables padded with zeros to the longest (the padding is never read); built
    # as flat lists, which numpy converts much faster than nested ones
    nz = len(tables)
    K = max(len(v) for tab in tables for v, _ in tab)
    pad = [0.0] * K
    flat_v: list = []
    flat_mu: list = []
    counts = []
    for tab in tables:
        for v, m in tab:
            flat_v.extend(v)
            flat_v.extend(pad[len(v) :])
            flat_mu.extend(m)
            flat_mu.extend(pad[len(m) :])
            counts.append(len(v))
    kv = np.array(flat_v, dtype=float).reshape(nz, 4, K)
    kmu = np.array(flat_mu, dtype=float).reshape(nz, 4, K)
    nk = np.array(counts, dtype=np.int64).reshape(nz, 4)
    st = np.array([x for row in steer for x in row], dtype=float).reshape(nz, 4)
    tr = np.array([x for row in te for x in row], dtype=float).reshape(nz, 4)
    zl, zs = _engine.pack_lines(lines, sides)
    return st * RAD_PER_DEG, tr, kv, kmu, nk, zl, zs


def _larger(a, b):
    """``max(a, b)``, elementwise when ``a`` is an array (neither holds a NaN here)."""
    return np.maximum(a, b) if isinstance(a, np.ndarray) else max(a, b)


def _smaller(a, b):
    """``min(a, b)``, elementwise when ``b`` is an array (neither holds a NaN here)."""
    return np.minimum(a, b) if isinstance(b, np.ndarray) else min(a, b)


def _motion_s(speed_in_s, mu_max):
    """How long a run to rest must be resolved for: a full-friction stop, at least 0.2 s.

    Parameters
    ----------
    speed_in_s : float or ndarray
        Initial c.g. speed, in/s.
    mu_max : float or ndarray
        Largest friction coefficient in the run's tables; 0.05 at least is used.

    Returns
    -------
    float or ndarray
        Seconds; an array (one value per element) when ``speed_in_s`` is one.
    """
    return _larger(speed_in_s / (_larger(mu_max, 0.05) * G_IN_S2), 0.2)


def _dt_bounds(motion_s, t_end: float) -> tuple:
    """Accepted step range ``(dt_min, dt_max)``, s, for a motion and a final time.

    The step must cut the motion into ``MIN_STEPS_IN_MOTION`` steps at least,
    be no longer than ``MAX_DT_S``, no shorter than ``MIN_DT_S`` and leave at
    most ``MAX_STEPS`` steps up to ``t_end``.  ``motion_s`` may be an array
    (``dt_max`` is then one too).
    """
    dt_max = _smaller(MAX_DT_S, motion_s / MIN_STEPS_IN_MOTION)
    dt_min = max(MIN_DT_S, t_end / MAX_STEPS)
    return dt_min, dt_max


def _step(dt_s, motion_s: float, t_end: float) -> float:
    """Check the step against the motion: at least MIN_DT_S, 20 steps, MAX_STEPS at most."""
    dt_min, dt_max = _dt_bounds(motion_s, t_end)
    if dt_min > dt_max:
        raise validate.InputError(
            f"t_end_s = {t_end:g} s is too short to cut into {MIN_STEPS_IN_MOTION} steps of at "
            f"least dt_s = {MIN_DT_S:g} s; accepted range "
            f"[{MIN_STEPS_IN_MOTION * MIN_DT_S:g}, {limits.T_END_S.hi:g}] s"
        )
    return validate.in_range("dt_s", dt_s, "s (for this motion)", dt_min, dt_max)


def prepare(
    vehicle: Vehicle,
    *,
    speed_mph: float,
    heading_deg: float,
    velocity_direction_deg: float | None = None,
    yaw_rate_deg_s: float = 0.0,
    x_ft: float = 0.0,
    y_ft: float = 0.0,
    steer_deg: object = (0, 0, 0, 0),
    tractive_effort_pct: object = (0, 0, 0, 0),
    mu: object = 0.75,
    c_mu: object = 0.0,
    zones: list | None = None,
    dt_s: float = 0.01,
    t_end_s: float | None = None,
) -> dict:
    """Check every input and build the engine's arguments (see :func:`simulate`).

    Returns
    -------
    dict
        The arguments of :func:`masslib.physics._kernels.integrate` in
        internal units (``s0``, ``mass``, …, ``max_steps``; the zone count is
        ``steer.shape[0]``) and ``rows``, the history rows to start with.
    """
    if not isinstance(vehicle, Vehicle):
        raise validate.InputError(
            f"vehicle must be a masslib.physics.vehicle.Vehicle, got {type(vehicle).__name__}"
        )
    v0 = validate.within("speed_mph", speed_mph, limits.SPEED_MPH)
    hd = validate.finite("heading_deg", heading_deg, "deg")
    vd = (
        hd
        if velocity_direction_deg is None
        else validate.finite("velocity_direction_deg", velocity_direction_deg, "deg")
    )
    yr = validate.within("yaw_rate_deg_s", yaw_rate_deg_s, limits.YAW_RATE_DEG_S)
    x0 = ft_to_in(validate.within("x_ft", x_ft, limits.SCENE_POSITION_FT))
    y0 = ft_to_in(validate.within("y_ft", y_ft, limits.SCENE_POSITION_FT))
    zones = list(zones or [])
    for k, z in enumerate(zones):
        if not isinstance(z, Zone):
            raise validate.InputError(
                f"zones[{k}] must be a masslib.physics.trajectory.Zone, got {type(z).__name__}"
            )
    base = {
        "steer_deg": steer_deg,
        "tractive_effort_pct": tractive_effort_pct,
        "mu": mu,
        "c_mu": c_mu,
    }
    steer, te, kv, kmu, nk, zlines, zside = _zone_arrays(vehicle, base, zones, x0, y0)
    to_rest = t_end_s is None
    vin = mph_to_in_s(v0)
    if to_rest:
        t_end = MAX_SLIDE_TIME_S
        motion_s = _motion_s(vin, max(kmu.ravel().tolist()))
    else:
        t_end = validate.within("t_end_s", t_end_s, limits.T_END_S)
        motion_s = t_end
    dt = _step(dt_s, motion_s, t_end)
    vrad = vd * RAD_PER_DEG
    s0 = np.array(
        [x0, y0, hd * RAD_PER_DEG, vin * math.cos(vrad), vin * math.sin(vrad), yr * RAD_PER_DEG]
    )
    c_rad = np.array(vehicle.cornering_stiffness_lbf_per_deg) / RAD_PER_DEG
    pos = vehicle.wheel_positions_in()
    max_steps = int(math.ceil(t_end / dt - 1e-9))
    # history rows to start with: the whole run when its length is known, else
    # the time of a full-friction stop with a margin (the buffers double when full)
    rows = max_steps + 1 if not to_rest else min(max_steps + 1, int(2.0 * motion_s / dt) + 32)
    return dict(
        s0=s0,
        mass=float(vehicle.mass),
        inertia=float(vehicle.yaw_inertia),
        px=np.ascontiguousarray(pos[:, 0]),
        py=np.ascontiguousarray(pos[:, 1]),
        loads=np.array(vehicle.normal_loads_lbf),
        c_rad=c_rad,
        steer=steer,
        te=te,
        kv=kv,
        kmu=kmu,
        nk=nk,
        zlines=zlines,
        zside=zside,
        dt=dt,
        t_end=t_end,
        to_rest=to_rest,
        max_steps=max_steps,
        rows=rows,
    )


def run_engine(args: dict) -> tuple:
    """Integrate the arguments of :func:`prepare` with histories: ``(t, S, D, W, code)``."""
    t, S, D, W, _, code, _, _ = _engine.run_single(args)
    return t, S, D, W, code


def simulate(
    vehicle: Vehicle,
    *,
    speed_mph: float,
    heading_deg: float,
    velocity_direction_deg: float | None = None,
    yaw_rate_deg_s: float = 0.0,
    x_ft: float = 0.0,
    y_ft: float = 0.0,
    steer_deg: object = (0, 0, 0, 0),
    tractive_effort_pct: object = (0, 0, 0, 0),
    mu: object = 0.75,
    c_mu: object = 0.0,
    zones: list | None = None,
    dt_s: float = 0.01,
    t_end_s: float | None = None,
) -> Trajectory:
    """Run TRAJECT for one vehicle (eq 3-8, RK4 at a fixed step).

    Parameters
    ----------
    vehicle : Vehicle
    speed_mph : float
        Initial c.g. speed, 0 … 200 mph.
    heading_deg : float
        Initial heading θ (direction the car faces), deg, counter-clockwise
        from the scene x axis.
    velocity_direction_deg : float, optional
        Direction of the c.g. velocity, deg; defaults to the heading.
    yaw_rate_deg_s : float
        Initial yaw rate Ω, deg/s, counter-clockwise positive.
    x_ft, y_ft : float
        Initial c.g. position, ft.
    steer_deg : float or 4 floats
        Steer angle ψ of each wheel (RF, LF, RR, LR), deg; the rear-axle
        rotation of the vehicle is added to the rear wheels.
    tractive_effort_pct : float or 4 floats
        Percent of full lock-up per wheel, −100 (locked) … +100 (spinning).
    mu : float, 4 floats, or FrictionCurve
        Friction coefficient(s), 0 … 2, or a tabulated μ_s(V) law.
    c_mu : float or 4 floats
        Velocity coefficient of eq 3-12, s/in, −0.01 … 0.
    zones : list of Zone, optional
        Regions beyond straight boundaries with other inputs.
    dt_s : float
        Integration step, s: at least ``limits.MIN_DT_S`` (1e-4 s), at most
        0.1 s, small enough to leave at least 20 steps of motion, and large
        enough that the run takes at most ``limits.MAX_STEPS`` (1,000,000)
        steps.
    t_end_s : float, optional
        Stop at this time (pre-crash analysis).  ``None`` runs to rest
        (post-crash), at most 60 s.

    Returns
    -------
    Trajectory
    """
    args = prepare(
        vehicle,
        speed_mph=speed_mph,
        heading_deg=heading_deg,
        velocity_direction_deg=velocity_direction_deg,
        yaw_rate_deg_s=yaw_rate_deg_s,
        x_ft=x_ft,
        y_ft=y_ft,
        steer_deg=steer_deg,
        tractive_effort_pct=tractive_effort_pct,
        mu=mu,
        c_mu=c_mu,
        zones=zones,
        dt_s=dt_s,
        t_end_s=t_end_s,
    )
    t, S, D, W, code = run_engine(args)
    return _trajectory(vehicle, t, S, D, W, args["dt"], code)


_REASONS = {
    _engine.CODE_REST: "at rest",
    _engine.CODE_T_END: "final time reached",
    _engine.CODE_T_MAX: f"still moving after {MAX_SLIDE_TIME_S:g} s",
}


def _trajectory(vehicle, t, S, D, W, dt, code) -> Trajectory:
    """A Trajectory in investigator units from the engine's histories (internal units)."""
    speed = np.hypot(S[:, 3], S[:, 4])
    vdir = np.degrees(np.arctan2(S[:, 4], S[:, 3]))
    vdir[speed == 0.0] = np.nan
    return Trajectory(
        vehicle=vehicle,
        t_s=t,
        x_ft=S[:, 0] / IN_PER_FT,
        y_ft=S[:, 1] / IN_PER_FT,
        heading_deg=np.degrees(S[:, 2]),
        speed_mph=in_s_to_mph(speed),
        velocity_direction_deg=vdir,
        yaw_rate_deg_s=np.degrees(S[:, 5]),
        ax_ft_s2=D[:, 3] / IN_PER_FT,
        ay_ft_s2=D[:, 4] / IN_PER_FT,
        yaw_accel_deg_s2=np.degrees(D[:, 5]),
        wheel_fc_lbf=W[:, :, 0].copy(),
        wheel_fl_lbf=W[:, :, 1].copy(),
        slip_angle_deg=np.degrees(W[:, :, 2]),
        wheel_zone=W[:, :, 3].astype(int),
        dt_s=dt,
        stopped=code == _engine.CODE_REST,
        end_reason=_REASONS[int(code)],
    )

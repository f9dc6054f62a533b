"""Batch TRAJECT: many variants of a post-crash (or pre-crash) run at once.

Issue 7, part 1.  The fit (:mod:`masslib.studies.fit`) and the Monte Carlo study
(:mod:`masslib.studies.uncertainty`) need thousands of TRAJECT runs that differ in
a few inputs.  This module integrates N variants together.

How it is built
---------------
* Each variant's inputs go through :func:`masslib.physics.trajectory.prepare`, so
  checking, unit conversion, zones (per-wheel, eq 3-12 friction tables) and
  the wheel-order conventions are exactly those of a single run.
* :func:`stack` pads and stacks the N argument sets into numpy arrays with
  the variant as the first axis: ``s0`` (N, 6), ``mass`` (N,), ``loads``
  (N, 4), ``steer`` (N, Z, 4), ``kv``/``kmu`` (N, Z, 4, K), …
* :func:`run` integrates them with a **numba-compiled loop over the batch**
  (``numba.prange``, so both cores work), not with numpy vectorisation over
  the (N,) axis: each variant stops at its own rest time, so a numpy
  version must keep masking finished variants through a branch-heavy tire
  model, and it was slower.  Each variant applies the same RK4 step and the
  same rest rules as :func:`masslib.physics._kernels.integrate`: the partial last
  step at constant acceleration when the c.g. would stop inside the step,
  the stop on a yaw reversal while nearly at rest, the speed/yaw
  thresholds, the 60 s cap.  Only the histories are not stored (unless
  asked for).
* Two kernels for the state equation (eq 3-8): ``kernel="engine"`` calls
  the single-run engine's own compiled ``_engine.rhs`` and is bit-for-bit
  identical to :func:`masslib.physics.trajectory.simulate`; ``kernel="fast"``
  is :func:`_rhs_fast`, the same formulas with the steer-angle
  trigonometry precomputed and the slip-angle arctangent skipped where it
  is not used (locked and spinning wheels), three to four times faster.
  The fast kernel agrees with the engine to rounding (1e-12 or better) on
  ordinary slides; a run that creeps to a stop at walking pace under
  positive tractive effort can end one step earlier or later (the rest
  rule's decision then hangs on the last bit), which is why ``"engine"``
  is the default.  The fit and the Monte Carlo study use ``"fast"``.

The batch kernel is cached by numba like the single-run engine and calls
``_engine.rhs``, ``_engine.wheel_zone`` and ``tire.friction_table_mu``:
numba does not notice edits to those callees, so after changing one delete
``masslib/__pycache__/*.nbi`` and ``*.nbc`` (and keep :func:`_rhs_fast` in
step with ``tire.tire_core``; tests/test_batch.py compares them).

Results agree with :func:`masslib.physics.trajectory.simulate` to rounding
(tests/test_batch.py checks 1e-9 relative).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numba
import numpy as np

from masslib import limits, validate
from masslib.physics import _kernels as _engine
from masslib.physics import trajectory
from masslib.physics.tire import friction_table_mu
from masslib.units import IN_PER_FT, in_s_to_mph, mph_to_in_s

#: Names of the inputs a variant may change (those of :func:`masslib.physics.trajectory.simulate`).
VARIANT_KEYS = (
    "vehicle",
    "speed_mph",
    "heading_deg",
    "velocity_direction_deg",
    "yaw_rate_deg_s",
    "x_ft",
    "y_ft",
    "steer_deg",
    "tractive_effort_pct",
    "mu",
    "c_mu",
    "zones",
    "dt_s",
    "t_end_s",
)

_STACK_KEYS = (
    "s0",
    "mass",
    "inertia",
    "px",
    "py",
    "loads",
    "c_rad",
    "steer",
    "te",
    "kv",
    "kmu",
    "nk",
    "zlines",
    "zside",
    "nz",
    "dt",
    "t_end",
    "to_rest",
    "max_steps",
)


@dataclass
class BatchInputs:
    """Stacked engine arguments of N variants (internal units, see :func:`stack`)."""

    arrays: dict

    def __len__(self):
        return int(self.arrays["s0"].shape[0])

    def with_separation(self, *, speed_mph=None, velocity_direction_deg=None, yaw_rate_deg_s=None):
        """A copy with new initial speeds, velocity directions and yaw rates.

        Each argument is a scalar or an (N,) array; ``None`` keeps the
        current value.  Positions, headings and everything else stay.  Used
        by the uncertainty study to re-aim many variants without rebuilding
        them.  Values are checked like :func:`masslib.physics.trajectory.prepare`.
        """
        s0 = self.arrays["s0"].copy()
        n = len(self)
        v_old = np.hypot(s0[:, 3], s0[:, 4])
        d_old = np.arctan2(s0[:, 4], s0[:, 3])
        if speed_mph is None:
            vin = v_old
        else:
            sp = np.broadcast_to(np.asarray(speed_mph, dtype=float), (n,))
            lim = limits.SPEED_MPH
            bad = ~np.isfinite(sp) | (sp < lim.lo) | (sp > lim.hi)
            if bad.any():
                raise validate.InputError(
                    f"speed_mph = {sp[bad][0]!r} mph (variant {int(np.flatnonzero(bad)[0])}) is "
                    f"outside the accepted range {lim.text()}"
                )
            vin = mph_to_in_s(sp)
        if velocity_direction_deg is None:
            d = d_old
        else:
            dd = np.broadcast_to(np.asarray(velocity_direction_deg, dtype=float), (n,))
            if not np.all(np.isfinite(dd)):
                raise validate.InputError("velocity_direction_deg must be finite (deg)")
            d = np.radians(dd)
        if yaw_rate_deg_s is not None:
            yr = np.broadcast_to(np.asarray(yaw_rate_deg_s, dtype=float), (n,))
            lim = limits.YAW_RATE_DEG_S
            bad = ~np.isfinite(yr) | (yr < lim.lo) | (yr > lim.hi)
            if bad.any():
                raise validate.InputError(
                    f"yaw_rate_deg_s = {yr[bad][0]!r} deg/s is outside the accepted range "
                    f"{lim.text()}"
                )
            s0[:, 5] = np.radians(yr)
        s0[:, 3] = vin * np.cos(d)
        s0[:, 4] = vin * np.sin(d)
        out = dict(self.arrays)
        out["s0"] = s0
        return BatchInputs(out)


@dataclass
class BatchResult:
    """End states of N runs, investigator units; arrays of shape (N,) or (N, 2).

    Attributes
    ----------
    rest_position_ft : (N, 2) array
        c.g. position at the end of each run, ft.
    rest_heading_deg : (N,) array
    distance_ft : (N,) array
        Length of each c.g. path, ft.
    rest_time_s : (N,) array
        Time of each run's last sample, s.
    stopped : (N,) bool array
        True where the run ended at rest.
    final_speed_mph, final_yaw_rate_deg_s : (N,) arrays
        Zero for runs that stopped.
    code : (N,) int array
        ``_engine.CODE_REST``, ``CODE_T_END`` or ``CODE_T_MAX``.
    n_samples : (N,) int array
        Number of samples the single-run engine would store.
    trajectories : list of Trajectory or None
        Full histories, when :func:`run` was called with ``histories=True``.
    """

    rest_position_ft: np.ndarray
    rest_heading_deg: np.ndarray
    distance_ft: np.ndarray
    rest_time_s: np.ndarray
    stopped: np.ndarray
    final_speed_mph: np.ndarray
    final_yaw_rate_deg_s: np.ndarray
    code: np.ndarray
    n_samples: np.ndarray
    trajectories: list = None

    def __len__(self):
        return int(self.rest_heading_deg.shape[0])


def stack(arg_sets) -> BatchInputs:
    """Stack engine arguments from :func:`masslib.physics.trajectory.prepare` into (N, …) arrays.

    Zone tables are padded to the largest zone count Z and knot count K of
    the batch; padding is never read (the zone count ``nz`` and knot counts
    ``nk`` of each variant bound the loops).
    """
    arg_sets = list(arg_sets)
    if not arg_sets:
        raise validate.InputError("a batch needs at least one variant (got 0)")
    n = len(arg_sets)
    zmax = max(a["steer"].shape[0] for a in arg_sets)
    kmax = max(a["kv"].shape[2] for a in arg_sets)
    out = {
        "s0": np.array([a["s0"] for a in arg_sets], dtype=float),
        "mass": np.array([a["mass"] for a in arg_sets], dtype=float),
        "inertia": np.array([a["inertia"] for a in arg_sets], dtype=float),
        "px": np.array([a["px"] for a in arg_sets], dtype=float),
        "py": np.array([a["py"] for a in arg_sets], dtype=float),
        "loads": np.array([a["loads"] for a in arg_sets], dtype=float),
        "c_rad": np.array([a["c_rad"] for a in arg_sets], dtype=float),
        "steer": np.zeros((n, zmax, 4)),
        "te": np.zeros((n, zmax, 4)),
        "kv": np.zeros((n, zmax, 4, kmax)),
        "kmu": np.zeros((n, zmax, 4, kmax)),
        "nk": np.ones((n, zmax, 4), dtype=np.int64),
        "zlines": np.zeros((n, zmax, 4)),
        "zside": np.zeros((n, zmax)),
        "nz": np.array([a["steer"].shape[0] for a in arg_sets], dtype=np.int64),
        "dt": np.array([a["dt"] for a in arg_sets], dtype=float),
        "t_end": np.array([a["t_end"] for a in arg_sets], dtype=float),
        "to_rest": np.array([a["to_rest"] for a in arg_sets], dtype=np.bool_),
        "max_steps": np.array([a["max_steps"] for a in arg_sets], dtype=np.int64),
    }
    for j, a in enumerate(arg_sets):
        z, k = a["steer"].shape[0], a["kv"].shape[2]
        out["steer"][j, :z] = a["steer"]
        out["te"][j, :z] = a["te"]
        out["kv"][j, :z, :, :k] = a["kv"]
        out["kmu"][j, :z, :, :k] = a["kmu"]
        out["nk"][j, :z] = a["nk"]
        out["zlines"][j, :z] = a["zlines"]
        out["zside"][j, :z] = a["zside"]
    return BatchInputs(out)


def prepare_batch(vehicle, variants, **common) -> BatchInputs:
    """Check and stack N variants.

    Parameters
    ----------
    vehicle : Vehicle or None
        The vehicle of every variant (a variant may override it with its
        own ``"vehicle"`` entry).
    variants : int or sequence of dict
        Either N identical variants, or one dict per variant of keyword
        arguments of :func:`masslib.physics.trajectory.simulate` (keys in
        :data:`VARIANT_KEYS`) that override ``common``.
    **common
        Inputs shared by every variant, as for :func:`masslib.physics.trajectory.simulate`.
    """
    if isinstance(variants, (int, np.integer)):
        n = int(variants)
        if n < 1:
            raise validate.InputError(f"variants = {n}: need at least 1 variant")
        variants = [{}] * n
    sets = []
    for j, var in enumerate(variants):
        kw = dict(common)
        kw.update(var)
        bad = set(kw) - set(VARIANT_KEYS)
        if bad:
            raise validate.InputError(
                f"variant {j}: unknown input(s) {sorted(bad)}; accepted "
                f"names are {', '.join(VARIANT_KEYS)}"
            )
        veh = kw.pop("vehicle", vehicle)
        try:
            sets.append(trajectory.prepare(veh, **kw))
        except validate.InputError as e:
            raise validate.InputError(f"variant {j}: {e}") from None
    return stack(sets)


@numba.njit(cache=True)
def _rhs_fast(
    state, mass, inertia, px, py, loads, c_rad, cpsi, spsi, te, kv, kmu, nk, zlines, zside, nz
):
    """Eq 3-8 as in ``_engine.rhs`` with the tire model of ``tire.tire_core`` inlined.

    Same formulas and branches; faster because the steer angles' sines and
    cosines are precomputed, cos/sin(θ + ψ) come from the angle-addition
    formulas, and the slip angle's arctangent is evaluated only for wheels
    that need it (not for locked or spinning wheels).  Agrees with the
    engine to rounding (tests/test_batch.py).
    """
    u, v, om = state[3], state[4], state[5]
    c = math.cos(state[2])
    s = math.sin(state[2])
    fx_sum = 0.0
    fy_sum = 0.0
    moment = 0.0
    for i in range(4):
        rx = c * px[i] - s * py[i]
        ry = s * px[i] + c * py[i]
        z = _engine.wheel_zone(i, state[0], state[1], c, s, px, py, zlines, zside, nz)
        vx = u - om * ry
        vy = v + om * rx
        speed = math.sqrt(vx * vx + vy * vy)
        mu_s = friction_table_mu(speed, kv[z, i], kmu[z, i], nk[z, i])
        cp = cpsi[z, i]
        sp = spsi[z, i]
        ch = c * cp - s * sp
        sh = s * cp + c * sp
        fmax = mu_s * loads[i]
        tep = te[z, i]
        fc = 0.0
        fl = 0.0
        fx = 0.0
        fy = 0.0
        if fmax <= 0.0:
            pass
        elif tep <= -100.0:
            if speed > 0.0:
                fx = -fmax * vx / speed
                fy = -fmax * vy / speed
                fc = fx * ch + fy * sh
                fl = -fx * sh + fy * ch
        elif tep >= 100.0:
            fc = fmax
            fx = fmax * ch
            fy = fmax * sh
        else:
            v_c = vx * ch + vy * sh
            v_l = -vx * sh + vy * ch
            if v_c != 0.0:
                alpha = -math.atan(v_l / v_c)
            elif v_l > 0.0:
                alpha = -0.5 * math.pi
            elif v_l < 0.0:
                alpha = 0.5 * math.pi
            else:
                alpha = 0.0
            request = abs(tep) / 100.0 * fmax
            if tep > 0.0:
                fc = request
            elif tep < 0.0:
                limit = fmax * math.cos(alpha)
                mag = request if request < limit else limit
                if v_c > 0.0:
                    fc = -mag
                elif v_c < 0.0:
                    fc = mag
            remaining_sq = fmax * fmax - fc * fc
            remaining = math.sqrt(remaining_sq) if remaining_sq > 0.0 else 0.0
            if remaining > 0.0 and v_l != 0.0:
                beta = c_rad[i] * abs(alpha) / remaining
                if beta < 3.0:
                    ratio = beta - beta * beta / 3.0 + beta * beta * beta / 27.0
                else:
                    ratio = 1.0
                fl = -remaining * ratio if v_l > 0.0 else remaining * ratio
            fx = fc * ch - fl * sh
            fy = fc * sh + fl * ch
        fx_sum += fx
        fy_sum += fy
        moment += px[i] * (fc * sp + fl * cp) - py[i] * (fc * cp - fl * sp)
    return u, v, om, fx_sum / mass, fy_sum / mass, moment / inertia


@numba.njit(cache=True)
def _rhs(
    fast,
    state,
    mass,
    inertia,
    px,
    py,
    loads,
    c_rad,
    steer,
    cpsi,
    spsi,
    te,
    kv,
    kmu,
    nk,
    zlines,
    zside,
    nz,
    scratch,
):
    if fast:
        return _rhs_fast(
            state,
            mass,
            inertia,
            px,
            py,
            loads,
            c_rad,
            cpsi,
            spsi,
            te,
            kv,
            kmu,
            nk,
            zlines,
            zside,
            nz,
        )
    return _engine.rhs(
        state,
        mass,
        inertia,
        px,
        py,
        loads,
        c_rad,
        steer,
        te,
        kv,
        kmu,
        nk,
        zlines,
        zside,
        nz,
        scratch,
    )


@numba.njit(cache=True)
def _integrate_end(
    fast,
    s0,
    mass,
    inertia,
    px,
    py,
    loads,
    c_rad,
    steer,
    cpsi,
    spsi,
    te,
    kv,
    kmu,
    nk,
    zlines,
    zside,
    nz,
    dt,
    t_end,
    to_rest,
    max_steps,
    out,
):
    """One variant: the loop of ``_engine.integrate`` keeping only the end state.

    The rest rules are the engine's own (``_engine.rest_before_step`` and
    ``_engine.rest_after_step``), so a batch run stops exactly where a single
    run does.

    ``out`` receives x, y, θ, u, v, Ω, time, path length (ft), code, samples.
    """
    tmp = np.empty(6)
    k1 = np.empty(6)
    k2 = np.empty(6)
    k3 = np.empty(6)
    k4 = np.empty(6)
    scratch = np.empty((4, 4))
    cur = s0.copy()
    time = 0.0
    code = _engine.CODE_T_MAX
    dist = 0.0
    n = 0
    for n in range(max_steps + 1):
        d = _rhs(
            fast,
            cur,
            mass,
            inertia,
            px,
            py,
            loads,
            c_rad,
            steer,
            cpsi,
            spsi,
            te,
            kv,
            kmu,
            nk,
            zlines,
            zside,
            nz,
            scratch,
        )
        for j in range(6):
            k1[j] = d[j]
        if not to_rest and time >= t_end - 1e-12:
            code = _engine.CODE_T_END
            break
        if n == max_steps:
            break
        h = dt
        if not to_rest and time + h > t_end:
            h = t_end - time
        speed = math.sqrt(cur[3] * cur[3] + cur[4] * cur[4])
        x_prev = cur[0] / IN_PER_FT
        y_prev = cur[1] / IN_PER_FT
        if to_rest:
            status, hs = _engine.rest_before_step(cur, k1, h)
            if status == 1:
                code = _engine.CODE_REST
                break
            if status == 2:
                time += hs
                n += 1
                dist += math.hypot(cur[0] / IN_PER_FT - x_prev, cur[1] / IN_PER_FT - y_prev)
                code = _engine.CODE_REST
                break
        om_before = cur[5]
        for j in range(6):
            tmp[j] = cur[j] + 0.5 * h * k1[j]
        d = _rhs(
            fast,
            tmp,
            mass,
            inertia,
            px,
            py,
            loads,
            c_rad,
            steer,
            cpsi,
            spsi,
            te,
            kv,
            kmu,
            nk,
            zlines,
            zside,
            nz,
            scratch,
        )
        for j in range(6):
            k2[j] = d[j]
            tmp[j] = cur[j] + 0.5 * h * k2[j]
        d = _rhs(
            fast,
            tmp,
            mass,
            inertia,
            px,
            py,
            loads,
            c_rad,
            steer,
            cpsi,
            spsi,
            te,
            kv,
            kmu,
            nk,
            zlines,
            zside,
            nz,
            scratch,
        )
        for j in range(6):
            k3[j] = d[j]
            tmp[j] = cur[j] + h * k3[j]
        d = _rhs(
            fast,
            tmp,
            mass,
            inertia,
            px,
            py,
            loads,
            c_rad,
            steer,
            cpsi,
            spsi,
            te,
            kv,
            kmu,
            nk,
            zlines,
            zside,
            nz,
            scratch,
        )
        for j in range(6):
            k4[j] = d[j]
            cur[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j])
        time += h
        dist += math.hypot(cur[0] / IN_PER_FT - x_prev, cur[1] / IN_PER_FT - y_prev)
        if to_rest and _engine.rest_after_step(cur, speed, om_before):
            n += 1
            code = _engine.CODE_REST
            break
    for j in range(6):
        out[j] = cur[j]
    out[6] = time
    out[7] = dist
    out[8] = code
    out[9] = n + 1


@numba.njit(parallel=True, cache=True)
def _run_batch(
    fast,
    s0,
    mass,
    inertia,
    px,
    py,
    loads,
    c_rad,
    steer,
    te,
    kv,
    kmu,
    nk,
    zlines,
    zside,
    nz,
    dt,
    t_end,
    to_rest,
    max_steps,
    out,
):
    cpsi = np.cos(steer)
    spsi = np.sin(steer)
    for j in numba.prange(s0.shape[0]):
        z = nz[j]
        _integrate_end(
            fast,
            s0[j],
            mass[j],
            inertia[j],
            px[j],
            py[j],
            loads[j],
            c_rad[j],
            steer[j, :z],
            cpsi[j, :z],
            spsi[j, :z],
            te[j, :z],
            kv[j, :z],
            kmu[j, :z],
            nk[j, :z],
            zlines[j, :z],
            zside[j, :z],
            z,
            dt[j],
            t_end[j],
            to_rest[j],
            max_steps[j],
            out[j],
        )


def run(inputs: BatchInputs, *, histories: bool = False, kernel: str = "engine") -> BatchResult:
    """Integrate every variant of ``inputs`` to its own end (rest, final time or 60 s).

    Parameters
    ----------
    inputs : BatchInputs
        From :func:`prepare_batch` or :func:`stack`.
    histories : bool
        Also return the full :class:`~masslib.physics.trajectory.Trajectory` of each
        variant (runs the single-run engine per variant; slower, for plots).
        Called through :func:`simulate_batch` the trajectories carry their
        vehicles; called directly, ``Trajectory.vehicle`` is a stand-in
        holding only the mass and yaw inertia (enough for the energy).
    kernel : {"fast", "engine"}
        ``"engine"`` calls the single-run engine's own compiled state
        equation (``_engine.rhs``) and is bit-for-bit identical to
        :func:`masslib.physics.trajectory.simulate` (default); ``"fast"`` uses the
        equivalent :func:`_rhs_fast`, three to four times faster, equal to
        rounding (see the module docstring for the one exception).
    """
    if kernel not in ("fast", "engine"):
        raise validate.InputError(f"kernel = {kernel!r}: give 'fast' or 'engine'")
    a = inputs.arrays
    n = len(inputs)
    out = np.empty((n, 10))
    _run_batch(kernel == "fast", *(a[k] for k in _STACK_KEYS), out)
    speed = np.hypot(out[:, 3], out[:, 4])
    code = out[:, 8].astype(np.int64)
    res = BatchResult(
        rest_position_ft=out[:, 0:2] / IN_PER_FT,
        rest_heading_deg=np.degrees(out[:, 2]),
        distance_ft=out[:, 7].copy(),
        rest_time_s=out[:, 6].copy(),
        stopped=code == _engine.CODE_REST,
        final_speed_mph=in_s_to_mph(speed),
        final_yaw_rate_deg_s=np.degrees(out[:, 5]),
        code=code,
        n_samples=out[:, 9].astype(np.int64),
    )
    if histories:
        res.trajectories = [_history(a, j) for j in range(n)]
    return res


def _history(a, j):
    z = int(a["nz"][j])
    t, S, D, W, _, code = _engine.integrate(
        a["s0"][j],
        a["mass"][j],
        a["inertia"][j],
        a["px"][j],
        a["py"][j],
        a["loads"][j],
        a["c_rad"][j],
        a["steer"][j, :z].copy(),
        a["te"][j, :z].copy(),
        a["kv"][j, :z].copy(),
        a["kmu"][j, :z].copy(),
        a["nk"][j, :z].copy(),
        a["zlines"][j, :z].copy(),
        a["zside"][j, :z].copy(),
        a["dt"][j],
        a["t_end"][j],
        bool(a["to_rest"][j]),
        int(a["max_steps"][j]),
    )
    return trajectory._trajectory(
        _VehicleStub(a["mass"][j], a["inertia"][j]), t, S, D, W, a["dt"][j], code
    )


class _VehicleStub:
    """Mass properties only: what Trajectory needs for its energy method."""

    def __init__(self, mass, inertia):
        self.mass = float(mass)
        self.yaw_inertia = float(inertia)
        self.name = "batch variant"


def simulate_batch(
    vehicle, variants, *, histories: bool = False, kernel: str = "engine", **common
) -> BatchResult:
    """Run N TRAJECT variants at once (see :func:`prepare_batch` for the arguments).

    Examples
    --------
    >>> from masslib.cases import broadside
    >>> case = broadside()
    >>> x, y = case.scene.separation_ft[0]
    >>> res = simulate_batch(case.chevrolet, [{"speed_mph": s} for s in (28.0, 30.0, 32.0)],
    ...                      heading_deg=90.0, velocity_direction_deg=85.9, x_ft=x, y_ft=y,
    ...                      yaw_rate_deg_s=-11.0, steer_deg=(-20, 0, 0, 0),
    ...                      tractive_effort_pct=(-100, -100, 0, 0), mu=0.75, c_mu=-0.0002)
    >>> bool(res.distance_ft[0] < res.distance_ft[2])
    True
    """
    res = run(prepare_batch(vehicle, variants, **common), histories=histories, kernel=kernel)
    if histories:
        vs = variants if not isinstance(variants, (int, np.integer)) else [{}] * len(res)
        for tr, var in zip(res.trajectories, vs):
            tr.vehicle = var.get("vehicle", vehicle)
    return res


__all__ = [
    "BatchInputs",
    "BatchResult",
    "VARIANT_KEYS",
    "prepare_batch",
    "run",
    "simulate_batch",
    "stack",
]

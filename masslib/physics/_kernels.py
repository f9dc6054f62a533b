"""Compiled kernels of TRAJECT: the state equation (eq 3-8) and RK4.

Everything here works in internal units (in, s, lbf, rad) on plain numpy
arrays so numba can compile it; :mod:`masslib.physics.trajectory` is the readable
front door that checks inputs and converts units.

State vector (eq 3-8): ``[x, y, θ, u, v, Ω]`` — c.g. position (in), heading
(rad), c.g. velocity on the ground axes (in/s) and yaw rate (rad/s).

Per-wheel parameters are indexed ``[zone, wheel]``; zone 0 is the zone
containing the start position, zone k ≥ 1 applies to a wheel whose contact
patch lies on the far side of boundary line k (the last such line wins).
"""

from __future__ import annotations

import math

import numba
import numpy as np

from masslib.physics.tire import friction_table_mu, tire_core

# Rest detection: the slide is over when the c.g. would stop within the next
# step while the yaw rate is below this, or when both are this small.
REST_YAW_RAD_S = 2.0 * math.pi / 180.0
REST_SPEED_IN_S = 0.5
CODE_RUNNING, CODE_REST, CODE_T_END, CODE_T_MAX = 0, 1, 2, 3


@numba.njit(cache=True)
def wheel_zone(i, x, y, c, s, px, py, zlines, zside, nz):
    """Zone index of wheel ``i`` for a c.g. at (x, y) with heading cos/sin (c, s)."""
    wx = x + c * px[i] - s * py[i]
    wy = y + s * px[i] + c * py[i]
    z = 0
    for k in range(1, nz):
        cross = (zlines[k, 2] - zlines[k, 0]) * (wy - zlines[k, 1]) - (
            zlines[k, 3] - zlines[k, 1]
        ) * (wx - zlines[k, 0])
        if cross * zside[k] > 0.0:
            z = k
    return z


@numba.njit(cache=True)
def rhs(
    state, mass, inertia, px, py, loads, c_rad, steer, te, kv, kmu, nk, zlines, zside, nz, wheel_out
):
    """Time derivative of the state (eq 3-8); fills ``wheel_out[i] = (F_C, F_L, α, zone)``.

    Forces are summed on the ground axes (eqs 3-5, 3-6); the yaw moment is
    summed from the body-frame components of eq 3-9, F′x (forward) and F′y
    (left), as M = Σ (x′_i F′y_i − y′_i F′x_i).
    """
    x, y, th, u, v, om = state[0], state[1], state[2], state[3], state[4], state[5]
    c = math.cos(th)
    s = math.sin(th)
    fx_sum = 0.0
    fy_sum = 0.0
    moment = 0.0
    for i in range(4):
        rx = c * px[i] - s * py[i]
        ry = s * px[i] + c * py[i]
        z = wheel_zone(i, x, y, c, s, px, py, zlines, zside, nz)
        vx = u - om * ry  # eq 3-1: c.g. velocity plus Ω × r
        vy = v + om * rx
        speed = math.sqrt(vx * vx + vy * vy)
        mu_s = friction_table_mu(speed, kv[z, i], kmu[z, i], nk[z, i])  # eq 3-12
        psi = steer[z, i]
        fc, fl, alpha, fx, fy = tire_core(vx, vy, th + psi, loads[i], mu_s, c_rad[i], te[z, i])
        fx_sum += fx
        fy_sum += fy
        fxb = fc * math.cos(psi) - fl * math.sin(psi)  # eq 3-9, body forward
        fyb = fc * math.sin(psi) + fl * math.cos(psi)  # eq 3-9, body left
        moment += px[i] * fyb - py[i] * fxb
        wheel_out[i, 0] = fc
        wheel_out[i, 1] = fl
        wheel_out[i, 2] = alpha
        wheel_out[i, 3] = z
    return u, v, om, fx_sum / mass, fy_sum / mass, moment / inertia


@numba.njit(cache=True)
def rest_before_step(cur, k1, h):
    """The rest rules checked before a step of length ``h`` (``k1`` = derivative at ``cur``).

    Returns ``(status, hs)``: 0 — take the step; 1 — at rest already (speed
    and yaw rate below the thresholds); 2 — the c.g. would stop inside the
    step while barely turning: ``cur`` is moved to the stop at constant
    acceleration (exact for a Coulomb slide), its velocities set to zero,
    and the time to the stop ``hs`` returned.  Shared by :func:`integrate`
    and the batch kernel of :mod:`masslib.studies.batch`, so both stop alike.
    """
    speed = math.sqrt(cur[3] * cur[3] + cur[4] * cur[4])
    if speed < REST_SPEED_IN_S and abs(cur[5]) < REST_YAW_RAD_S:
        return 1, 0.0
    if speed > 0.0:
        a_along = (k1[3] * cur[3] + k1[4] * cur[4]) / speed
        if a_along < 0.0 and speed + a_along * h <= 0.0 and abs(cur[5]) < REST_YAW_RAD_S:
            hs = -speed / a_along
            for j in range(3):
                cur[j] += k1[j] * hs + 0.5 * k1[j + 3] * hs * hs
            cur[3] = 0.0
            cur[4] = 0.0
            cur[5] = 0.0
            return 2, hs
    return 0, 0.0


@numba.njit(cache=True)
def rest_after_step(cur, speed_before, yaw_rate_before):
    """The rest rule checked after a step: spinning nearly in place, the yaw rate reversed.

    Returns True, with the velocities in ``cur`` set to zero, when the c.g.
    speed before the step was under five times the rest threshold and the
    yaw rate changed sign during it.
    """
    if speed_before < 5.0 * REST_SPEED_IN_S and cur[5] * yaw_rate_before < 0.0:
        cur[3] = 0.0
        cur[4] = 0.0
        cur[5] = 0.0
        return True
    return False


@numba.njit(cache=True)
def integrate(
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
    dt,
    t_end,
    to_rest,
    max_steps,
):
    """Fixed-step RK4 from ``s0``.

    Runs until rest (``to_rest``), until ``t_end`` (the last step is
    shortened to land on it exactly), or for ``max_steps`` steps.

    Returns
    -------
    t, states, derivs, wheels, n, code
        Arrays with ``n`` valid rows; ``code`` is CODE_REST, CODE_T_END or
        CODE_T_MAX.
    """
    nz = zlines.shape[0]
    t = np.empty(max_steps + 1)
    S = np.empty((max_steps + 1, 6))
    D = np.zeros((max_steps + 1, 6))
    W = np.zeros((max_steps + 1, 4, 4))
    tmp = np.empty(6)
    k1 = np.empty(6)
    k2 = np.empty(6)
    k3 = np.empty(6)
    k4 = np.empty(6)
    scratch = np.empty((4, 4))
    cur = s0.copy()
    time = 0.0
    code = CODE_T_MAX
    n = 0
    for n in range(max_steps + 1):
        t[n] = time
        S[n] = cur
        d = rhs(
            cur,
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
            W[n],
        )
        for j in range(6):
            k1[j] = d[j]
            D[n, j] = d[j]
        if not to_rest and time >= t_end - 1e-12:
            code = CODE_T_END
            break
        if n == max_steps:
            break
        h = dt
        if not to_rest and time + h > t_end:
            h = t_end - time
        speed = math.sqrt(cur[3] * cur[3] + cur[4] * cur[4])
        if to_rest:
            status, hs = rest_before_step(cur, k1, h)
            if status == 1:
                code = CODE_REST
                break
            if status == 2:
                time += hs
                n += 1
                t[n] = time
                S[n] = cur
                for j in range(6):
                    D[n, j] = 0.0
                for i in range(4):
                    W[n, i, 3] = W[n - 1, i, 3]
                code = CODE_REST
                break
        for j in range(6):
            tmp[j] = cur[j] + 0.5 * h * k1[j]
        d = rhs(
            tmp,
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
        for j in range(6):
            k2[j] = d[j]
            tmp[j] = cur[j] + 0.5 * h * k2[j]
        d = rhs(
            tmp,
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
        for j in range(6):
            k3[j] = d[j]
            tmp[j] = cur[j] + h * k3[j]
        d = rhs(
            tmp,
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
        for j in range(6):
            k4[j] = d[j]
            cur[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j])
        time += h
        if to_rest and rest_after_step(cur, speed, S[n, 5]):
            n += 1
            t[n] = time
            S[n] = cur
            for i in range(4):
                W[n, i, 3] = W[n - 1, i, 3]
            code = CODE_REST
            break
    return t[: n + 1], S[: n + 1], D[: n + 1], W[: n + 1], n + 1, code


def pack_lines(lines_in, sides):
    """Zone boundary lines as an (nz, 4) array with a dummy row 0."""
    nz = len(lines_in) + 1
    z = np.zeros((nz, 4))
    side = np.zeros(nz)
    for k, ((x1, y1), (x2, y2)) in enumerate(lines_in, start=1):
        z[k] = (x1, y1, x2, y2)
        side[k] = sides[k - 1]
    return z, side

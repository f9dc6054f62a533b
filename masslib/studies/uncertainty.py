"""Monte Carlo ranges of the impact speeds (issue 7, part 3).

A court asks "how fast, give or take what?".  This module pushes stated
input uncertainties through the reconstruction and reports 5–95 % ranges of
the impact speeds, which inputs matter most, and how the ranges settle as
the number of samples grows.

The forward chain (no optimiser inside the loop)
------------------------------------------------
For every sample k:

1. Draw the inputs: friction per surface μ, the velocity coefficient C_μ
   (eq 3-12), the vehicle weights, the pre-impact headings, the measured
   rest positions and headings, the cornering stiffnesses.
2. **Batch TRAJECT** (:mod:`masslib.studies.batch`, fast kernel) runs both
   vehicles with the sample's vehicle and road data from the separation
   state found in step 3, giving rest positions r_k.
3. **Re-aim: a linearised re-fit.**  Rest positions are data, not inputs
   of TRAJECT, so a changed rest position must become a changed separation
   state.  The residuals are those of the automatic fit
   (:func:`masslib.studies.fit.fit_broadside`): each vehicle's rest x, y and
   heading minus the sample's measured ones over their uncertainties
   (0.5 ft, 2 deg), and the impact-point condition (the CRASH impulse line
   through the impact point, 3 in on each moment arm, eq 4-13).  With J the
   8×6 Jacobian of these residuals with respect to the six separation
   parameters, and K their derivatives with respect to the physical inputs
   (both at the nominal state by central differences, computed once), the
   first guess is s₁ = s_nominal − J⁺ (K δinputs + R δrest) (J⁺ the
   pseudo-inverse, R the rest-position rows): the fit, linearised.  The
   rest positions alone leave the Chevrolet's yaw rate and direction
   nearly undetermined; the impact-point rows fix that.
   Batch TRAJECT runs every sample from s₁.  Samples whose runs land within
   ``accept_ft`` (0.25 ft) of their rest positions are done; the others get
   Gauss–Newton steps (with the nominal J) from their exact residuals, each
   followed by a run, until they land (at most three passes).  A few
   per cent of the samples, far out in the tails where the slide's
   response is strongly non-linear (chiefly the Ford with high asphalt and
   low grass friction), still miss by more than ``max_miss_ft``; they are
   left out of the ranges and *reported*: :meth:`StudyResult.lines` names
   the inputs in which they differ most, so the reader can judge the bias.
   ``miss_ft`` is the distance of the final run's rest position from the
   sample's.
4. **CRASH** (:func:`masslib.physics.impact.solve_impact`, eqs 4-11 … 4-13) with
   the sample's masses, yaw inertias (scaled with the weight: the
   uniform-box estimate is proportional to mass) and headings.

Every random number comes from ``numpy.random.default_rng(seed)``, drawn
in a fixed order, so a study is reproducible from its seed.

Distributions: :class:`Uniform`, :class:`Normal`, :class:`Resample` (an
array of measured values, e.g. μ from skid tests, drawn with replacement).
Friction that could be negative, weights or stiffnesses that could be
non-positive, a positive C_μ: each is a clear :class:`~masslib.validate.InputError`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from masslib import validate
from masslib.physics import impact, trajectory
from masslib.studies import batch
from masslib.units import RAD_PER_DEG, in_s_to_mph, mph_to_in_s, weight_to_mass


@dataclass(frozen=True)
class Uniform:
    """Uniform between ``lo`` and ``hi``."""

    lo: float
    hi: float

    def __post_init__(self):
        lo = validate.finite("Uniform.lo", self.lo)
        hi = validate.finite("Uniform.hi", self.hi)
        if hi < lo:
            raise validate.InputError(f"Uniform({lo:g}, {hi:g}): hi must not be below lo")

    @property
    def nominal(self):
        return 0.5 * (self.lo + self.hi)

    def sample(self, rng, n):
        return rng.uniform(self.lo, self.hi, n)

    def bounds(self):
        return self.lo, self.hi

    def percentile(self, q):
        return self.lo + q / 100.0 * (self.hi - self.lo)


@dataclass(frozen=True)
class Normal:
    """Normal with mean ``mean`` and standard deviation ``sd``."""

    mean: float
    sd: float

    def __post_init__(self):
        validate.finite("Normal.mean", self.mean)
        validate.in_range("Normal.sd", self.sd, "", 0.0, math.inf)

    @property
    def nominal(self):
        return self.mean

    def sample(self, rng, n):
        return rng.normal(self.mean, self.sd, n)

    def bounds(self):
        """Mean ± 5 sd: the range practically reached (beyond it: 6 in 10 million)."""
        return self.mean - 5.0 * self.sd, self.mean + 5.0 * self.sd

    def percentile(self, q):
        from scipy.stats import norm

        return float(norm.ppf(q / 100.0, self.mean, self.sd))


@dataclass(frozen=True)
class Resample:
    """Draw with replacement from measured values (e.g. μ from several skid tests)."""

    values: tuple
    source: str = "skid tests"

    def __post_init__(self):
        v = np.asarray(self.values, dtype=float).ravel()
        if v.size == 0 or not np.all(np.isfinite(v)):
            raise validate.InputError("Resample.values: give at least one finite measured value")
        object.__setattr__(self, "values", tuple(float(x) for x in v))

    @property
    def nominal(self):
        return float(np.mean(self.values))

    def sample(self, rng, n):
        return rng.choice(np.asarray(self.values), n, replace=True)

    def bounds(self):
        return min(self.values), max(self.values)

    def percentile(self, q):
        return float(np.percentile(self.values, q))


def _as_distribution(name, d):
    if isinstance(d, (Uniform, Normal, Resample)):
        return d
    if isinstance(d, (int, float)):
        return Normal(float(d), 0.0)
    if isinstance(d, (list, tuple, np.ndarray)):
        return Resample(tuple(np.asarray(d, dtype=float).ravel()))
    raise validate.InputError(
        f"{name}: give a Uniform, Normal, Resample, a number or a list of "
        f"measured values, got {type(d).__name__}"
    )


#: Inputs of the broadside study: name → (unit, lower limit, upper limit, what it is).
INPUTS = {
    "mu_asphalt": ("", 0.0, 2.0, "friction coefficient on asphalt (Table 5-7)"),
    "mu_grass": ("", 0.0, 2.0, "friction coefficient on the grass median (Table 5-7)"),
    "c_mu": ("s/in", -0.01, 0.0, "velocity coefficient C_mu of eq 3-12 (Table 5-7)"),
    "weight_1_lbf": ("lbf", 0.0, 1e5, "Chevrolet weight"),
    "weight_2_lbf": ("lbf", 0.0, 1e5, "Ford weight"),
    "heading_1_deg": ("deg", -1e4, 1e4, "Chevrolet heading / direction of travel at impact"),
    "heading_2_deg": ("deg", -1e4, 1e4, "Ford heading / direction of travel at impact"),
    "rest_x_1_ft": ("ft", -1e4, 1e4, "Chevrolet rest position x"),
    "rest_y_1_ft": ("ft", -1e4, 1e4, "Chevrolet rest position y"),
    "rest_heading_1_deg": ("deg", -1e4, 1e4, "Chevrolet rest heading"),
    "rest_x_2_ft": ("ft", -1e4, 1e4, "Ford rest position x"),
    "rest_y_2_ft": ("ft", -1e4, 1e4, "Ford rest position y"),
    "rest_heading_2_deg": ("deg", -1e4, 1e4, "Ford rest heading"),
    "cornering_stiffness_1": ("lbf/deg", 0.0, 5000.0, "Chevrolet cornering stiffness, all wheels"),
    "cornering_stiffness_2": ("lbf/deg", 0.0, 5000.0, "Ford cornering stiffness, all wheels"),
}
_OPEN_LOW = {"weight_1_lbf", "weight_2_lbf", "cornering_stiffness_1", "cornering_stiffness_2"}


def broadside_inputs(case=None, **changes):
    """Default (assumed) input distributions for the broadside study.

    The report states no uncertainties; these are typical investigator
    allowances and are labelled *assumed*: μ asphalt uniform 0.70 … 0.80,
    μ grass uniform 0.40 … 0.50, C_μ uniform −0.0003 … −0.0001 s/in,
    weights normal ±2 %, headings normal ±1 deg, rest positions normal
    ±0.5 ft, rest headings ±2 deg, cornering stiffness normal ±10 %.
    Keyword arguments replace entries (``mu_asphalt=[0.72, 0.76, 0.79]``
    resamples skid-test values).
    """
    from masslib.cases import broadside

    case = broadside() if case is None else case
    sc = case.scene
    d = {
        "mu_asphalt": Uniform(0.70, 0.80),
        "mu_grass": Uniform(0.40, 0.50),
        "c_mu": Uniform(-0.0003, -0.0001),
        "weight_1_lbf": Normal(case.chevrolet.weight_lbf, 0.02 * case.chevrolet.weight_lbf),
        "weight_2_lbf": Normal(case.ford.weight_lbf, 0.02 * case.ford.weight_lbf),
        "heading_1_deg": Normal(sc.heading_deg[0], 1.0),
        "heading_2_deg": Normal(sc.heading_deg[1], 1.0),
        "cornering_stiffness_1": Normal(
            case.chevrolet.cornering_stiffness_lbf_per_deg[0],
            0.1 * case.chevrolet.cornering_stiffness_lbf_per_deg[0],
        ),
        "cornering_stiffness_2": Normal(
            case.ford.cornering_stiffness_lbf_per_deg[0],
            0.1 * case.ford.cornering_stiffness_lbf_per_deg[0],
        ),
    }
    for j in (0, 1):
        d[f"rest_x_{j + 1}_ft"] = Normal(sc.rest_ft[j][0], 0.5)
        d[f"rest_y_{j + 1}_ft"] = Normal(sc.rest_ft[j][1], 0.5)
        d[f"rest_heading_{j + 1}_deg"] = Normal(sc.rest_heading_deg[j], 2.0)
    for k, v in changes.items():
        if k not in INPUTS:
            raise validate.InputError(f"unknown input {k!r}; accepted: {', '.join(INPUTS)}")
        d[k] = _as_distribution(k, v)
    return d


def _check_values(name, x):
    unit, lo, hi, what = INPUTS[name]
    bad = ~np.isfinite(x) | (x < lo) | (x > hi)
    if name in _OPEN_LOW:
        bad |= x <= lo
    if bad.any():
        k = int(np.count_nonzero(bad))
        sign = (
            "negative friction"
            if name.startswith("mu_") and np.any(x < 0)
            else "values outside the accepted range"
        )
        raise validate.InputError(
            f"{name} ({what}): {k} of {x.size} values give {sign}; accepted range "
            f"{'(' if name in _OPEN_LOW else '['}{lo:g}, {hi:g}]{' ' + unit if unit else ''}. "
            f"Narrow or truncate "
            f"the distribution."
        )


def _check_distribution(name, dist):
    """Reject a distribution that can produce impossible values (before sampling)."""
    unit, lo, hi, what = INPUTS[name]
    a, b = dist.bounds()
    low_bad = a <= lo if name in _OPEN_LOW else a < lo
    if low_bad or b > hi:
        kind = (
            "negative friction"
            if name.startswith("mu_") and a < 0
            else "values outside the accepted range"
        )
        raise validate.InputError(
            f"{name} ({what}): the distribution {dist!r} allows {kind}; accepted range "
            f"{'(' if name in _OPEN_LOW else '['}{lo:g}, {hi:g}]{' ' + unit if unit else ''}. "
            f"(A normal distribution "
            f"counts as reaching mean ± 5 sd.)  Narrow it, or use Uniform or Resample."
        )


#: Weights of the linearised re-fit (as in :func:`masslib.studies.fit.fit_broadside`).
SIGMA_REST_FT = 0.5
SIGMA_REST_HEADING_DEG = 2.0
SIGMA_MOMENT_ARM_IN = 3.0


@dataclass
class Chain:
    """The broadside forward chain: nominal separation state, Jacobian, templates.

    ``jacobian`` is the (8, 6) derivative of the normalised fit residuals
    (rest x, y, heading of each vehicle over their uncertainties, then the
    two impact-point moment-arm conditions) with respect to the six
    separation parameters (speed, direction, yaw rate of each vehicle);
    ``pinv`` its pseudo-inverse, which turns a residual into the
    least-squares correction of the separation state.
    """

    case: object
    separation: np.ndarray  # (2, 3): speed mph, direction deg, yaw deg/s
    jacobian: np.ndarray  # (8, 6)
    pinv: np.ndarray  # (6, 8)
    templates: list
    nominal_rest: np.ndarray  # (2, 3)
    nominal_inputs: dict = None
    input_jacobian: np.ndarray = None  # (8, len(PHYSICAL)): residuals w.r.t. physical inputs


def _runs(case):
    from masslib.studies.fit import broadside_runs

    return broadside_runs(case)


_W = np.array([SIGMA_REST_FT, SIGMA_REST_FT, SIGMA_REST_HEADING_DEG])


def _arm_residuals(case, sep, m, inertia, heading):
    """Normalised impact-point residuals (h_CRASH − h_drawing)/σ for one parameter set."""
    from masslib.studies.fit import moment_arms_through_point

    try:
        imp = impact.solve_impact(
            mass=m,
            yaw_inertia=inertia,
            post_speed_mph=(sep[0, 0], sep[1, 0]),
            post_direction_deg=(sep[0, 1], sep[1, 1]),
            post_yaw_rate_deg_s=(sep[0, 2], sep[1, 2]),
            heading_deg=heading,
        )
    except validate.InputError:
        return np.full(2, np.nan), None
    if not imp.impulse_lbf_s > 0.0:
        return np.full(2, np.nan), imp
    geo = moment_arms_through_point(imp, case.scene.separation_ft, case.scene.impact_point_ft)
    return (np.array(imp.moment_arm_in) - np.array(geo)) / SIGMA_MOMENT_ARM_IN, imp


def build_chain(case=None, separation=None, steps=(0.1, 0.1, 0.5)) -> Chain:
    """Nominal state and the residual Jacobian by central differences (batch TRAJECT)."""
    from masslib.cases import broadside

    case = broadside() if case is None else case
    if separation is None:
        separation = np.array(
            [
                [
                    case.post_speed_mph[j],
                    case.scene.post_direction_deg[j],
                    case.post_yaw_rate_deg_s[j],
                ]
                for j in (0, 1)
            ]
        )
    separation = np.asarray(separation, dtype=float).reshape(2, 3)
    runs = _runs(case)
    variants = []
    for j in (0, 1):
        for sgn, q in [(0, 0)] + [(s, q) for q in range(3) for s in (1, -1)]:
            p = separation[j].copy()
            if sgn:
                p[q] += sgn * steps[q]
            variants.append(
                dict(runs[j], speed_mph=p[0], velocity_direction_deg=p[1], yaw_rate_deg_s=p[2])
            )
    res = batch.simulate_batch(None, variants, kernel="fast")
    out = np.column_stack([res.rest_position_ft, res.rest_heading_deg]).reshape(2, 7, 3)
    m = (case.chevrolet.mass, case.ford.mass)
    inertia = (case.chevrolet.yaw_inertia, case.ford.yaw_inertia)
    J = np.zeros((8, 6))
    for j in (0, 1):
        for q in range(3):
            J[3 * j : 3 * j + 3, 3 * j + q] = (
                (out[j, 1 + 2 * q] - out[j, 2 + 2 * q]) / (2 * steps[q]) / _W
            )
            hi, lo = separation.copy(), separation.copy()
            hi[j, q] += steps[q]
            lo[j, q] -= steps[q]
            J[6:, 3 * j + q] = (
                _arm_residuals(case, hi, m, inertia, case.scene.heading_deg)[0]
                - _arm_residuals(case, lo, m, inertia, case.scene.heading_deg)[0]
            ) / (2 * steps[q])
    templates = []
    for j in (0, 1):
        kw = dict(runs[j])
        veh = kw.pop("vehicle")
        templates.append(
            trajectory.prepare(
                veh,
                speed_mph=separation[j, 0],
                velocity_direction_deg=separation[j, 1],
                yaw_rate_deg_s=separation[j, 2],
                **kw,
            )
        )
    chain = Chain(case, separation, J, np.linalg.pinv(J), templates, out[:, 0, :])
    chain.nominal_inputs = _nominal_inputs(case)
    chain.input_jacobian = _input_jacobian(chain)
    return chain


#: Inputs that act on the physics (the rest positions are data: they enter the residuals).
PHYSICAL = (
    "mu_asphalt",
    "mu_grass",
    "c_mu",
    "weight_1_lbf",
    "weight_2_lbf",
    "heading_1_deg",
    "heading_2_deg",
    "cornering_stiffness_1",
    "cornering_stiffness_2",
)
_REST = (
    "rest_x_1_ft",
    "rest_y_1_ft",
    "rest_heading_1_deg",
    "rest_x_2_ft",
    "rest_y_2_ft",
    "rest_heading_2_deg",
)


def _nominal_inputs(case):
    nom = {
        "mu_asphalt": case.mu_asphalt,
        "mu_grass": case.mu_grass,
        "c_mu": case.c_mu,
        "weight_1_lbf": case.chevrolet.weight_lbf,
        "weight_2_lbf": case.ford.weight_lbf,
        "heading_1_deg": case.scene.heading_deg[0],
        "heading_2_deg": case.scene.heading_deg[1],
        "cornering_stiffness_1": case.chevrolet.cornering_stiffness_lbf_per_deg[0],
        "cornering_stiffness_2": case.ford.cornering_stiffness_lbf_per_deg[0],
    }
    for j in (0, 1):
        nom[f"rest_x_{j + 1}_ft"] = case.scene.rest_ft[j][0]
        nom[f"rest_y_{j + 1}_ft"] = case.scene.rest_ft[j][1]
        nom[f"rest_heading_{j + 1}_deg"] = case.scene.rest_heading_deg[j]
    return nom


_STEPS = {
    "mu_asphalt": 0.005,
    "mu_grass": 0.005,
    "c_mu": 1e-5,
    "weight_1_lbf": 20.0,
    "weight_2_lbf": 20.0,
    "heading_1_deg": 0.2,
    "heading_2_deg": 0.2,
    "cornering_stiffness_1": 2.0,
    "cornering_stiffness_2": 2.0,
}


def _input_jacobian(chain):
    """∂(residuals)/∂(physical inputs) at the nominal state, central differences."""
    nom = chain.nominal_inputs
    cols = {k: [] for k in nom}
    for name in PHYSICAL:
        for sgn in (1.0, -1.0):
            for k in nom:
                cols[k].append(nom[k] + (sgn * _STEPS[name] if k == name else 0.0))
    s = {k: np.array(v, dtype=float) for k, v in cols.items()}
    sep = np.repeat(chain.separation[None], len(s["c_mu"]), axis=0)
    r = _residuals(chain, s, sep)[0]
    return np.column_stack(
        [(r[2 * i] - r[2 * i + 1]) / (2 * _STEPS[name]) for i, name in enumerate(PHYSICAL)]
    )


def _batch_inputs(chain, j, s, n):
    """Stacked inputs of vehicle j for n samples ``s`` (dict of arrays)."""
    t = chain.templates[j]
    case = chain.case
    veh = case.vehicles[j]
    a = {
        k: np.repeat(np.asarray(t[k])[None], n, axis=0)
        for k in (
            "s0",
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
        )
    }
    ratio = weight_to_mass(s[f"weight_{j + 1}_lbf"]) / veh.mass
    a["mass"] = veh.mass * ratio
    a["inertia"] = veh.yaw_inertia * ratio
    a["loads"] = a["loads"] * ratio[:, None]
    cs0 = veh.cornering_stiffness_lbf_per_deg[0]
    a["c_rad"] = a["c_rad"] * (s[f"cornering_stiffness_{j + 1}"] / cs0)[:, None]
    # friction tables of eq 3-12 per zone: zone 0 asphalt, zone 1 (Ford) grass
    c = s["c_mu"]
    v_zero = np.where(
        c < 0.0,
        mph_to_in_s(np.minimum(in_s_to_mph(-1.0 / np.where(c < 0, c, -1.0)), 200.0)),
        mph_to_in_s(200.0),
    )
    nz = a["steer"].shape[1]
    kv = np.zeros((n, nz, 4, 2))
    kmu = np.zeros((n, nz, 4, 2))
    for z in range(nz):
        mu = s["mu_asphalt"] if z == 0 else s["mu_grass"]
        kv[:, z, :, 1] = v_zero[:, None]
        kmu[:, z, :, 0] = mu[:, None]
        kmu[:, z, :, 1] = (mu * (1.0 + c * v_zero))[:, None]
    a["kv"], a["kmu"] = kv, kmu
    a["nk"] = np.full((n, nz, 4), 2, dtype=np.int64)
    a["s0"][:, 2] = s[f"heading_{j + 1}_deg"] * RAD_PER_DEG
    a["nz"] = np.full(n, nz, dtype=np.int64)
    for k in ("dt", "t_end"):
        a[k] = np.full(n, float(t[k]))
    a["to_rest"] = np.full(n, bool(t["to_rest"]))
    a["max_steps"] = np.full(n, int(t["max_steps"]), dtype=np.int64)
    return batch.BatchInputs(a)


def _rest(res):
    return np.column_stack([res.rest_position_ft, res.rest_heading_deg])


def _mass_props(chain, s):
    c = chain.case
    m1 = weight_to_mass(s["weight_1_lbf"])
    m2 = weight_to_mass(s["weight_2_lbf"])
    return (m1, m2), (
        c.chevrolet.yaw_inertia * m1 / c.chevrolet.mass,
        c.ford.yaw_inertia * m2 / c.ford.mass,
    )


def _residuals(chain, s, sep, inputs=None):
    """Fit residuals (n, 8) of samples ``s`` started from separation states ``sep`` (n, 2, 3).

    Returns (residuals, stopped (n, 2), rest (n, 2, 3), impact speeds (n, 2), inputs).
    """
    n = sep.shape[0]
    (m1, m2), (i1, i2) = _mass_props(chain, s)
    h1, h2 = s["heading_1_deg"], s["heading_2_deg"]
    resid = np.empty((n, 8))
    stopped = np.empty((n, 2), dtype=bool)
    rest = np.empty((n, 2, 3))
    if inputs is None:
        inputs = [_batch_inputs(chain, j, s, n) for j in (0, 1)]
    for j in (0, 1):
        inp = inputs[j].with_separation(
            speed_mph=sep[:, j, 0], velocity_direction_deg=sep[:, j, 1], yaw_rate_deg_s=sep[:, j, 2]
        )
        r = batch.run(inp, kernel="fast")
        mj = np.column_stack(
            [s[f"rest_x_{j + 1}_ft"], s[f"rest_y_{j + 1}_ft"], s[f"rest_heading_{j + 1}_deg"]]
        )
        rest[:, j] = _rest(r)
        d = rest[:, j] - mj
        d[:, 2] = (d[:, 2] + 180.0) % 360.0 - 180.0
        resid[:, 3 * j : 3 * j + 3] = d / _W
        stopped[:, j] = r.stopped
    v = np.full((n, 2), np.nan)
    for k in range(n):
        resid[k, 6:], imp = _arm_residuals(
            chain.case, sep[k], (m1[k], m2[k]), (i1[k], i2[k]), (h1[k], h2[k])
        )
        if imp is not None:
            v[k] = imp.impact_speed_mph
    return resid, stopped, rest, v, inputs


def _clip(sep):
    sep[:, :, 0] = np.clip(sep[:, :, 0], 0.0, 200.0)
    sep[:, :, 2] = np.clip(sep[:, :, 2], -1080.0, 1080.0)
    return sep


def _take(s, inputs, idx):
    """Samples ``idx`` of a sample dict and of the per-vehicle batch inputs."""
    sub = {k: v[idx] for k, v in s.items()}
    subin = [batch.BatchInputs({k: v[idx] for k, v in inp.arrays.items()}) for inp in inputs]
    return sub, subin


def forward(chain, s, *, check=True, accept_ft=0.25, max_passes=3):
    """The chain for sample arrays ``s`` (dict name → (n,) array).

    1. linear prediction s₁ of the separation state from the input
       deviations (``chain.input_jacobian`` and the rest-position rows);
    2. one batch TRAJECT pass of both cars from s₁; its CRASH gives the
       impact speeds of every sample whose runs land within ``accept_ft``
       of the sample's rest positions;
    3. the other samples get a Gauss–Newton correction from their exact
       residuals, s₂ = s₁ − J⁺ r(s₁), and a further pass at s₂; this is
       repeated for the samples still off, up to ``max_passes`` passes in
       all.  The last pass of each sample gives ``miss_ft`` and, through
       CRASH, its impact speeds.  Without ``check`` every sample gets one
       correction and CRASH runs on s₂ unverified (``miss_ft`` NaN).

    Returns
    -------
    dict with ``impact_speed_mph`` (n, 2), ``separation`` (n, 2, 3),
    ``miss_ft`` (n, 2), ``stopped`` (n, 2), ``crash_ok`` (n,),
    ``passes`` (n,) number of TRAJECT passes each sample needed
    """
    n = len(next(iter(s.values())))
    nom = chain.nominal_inputs
    dphys = np.column_stack([s[k] - nom[k] for k in PHYSICAL])
    drest = np.column_stack([s[k] - nom[k] for k in _REST])
    r_lin = dphys @ chain.input_jacobian.T
    r_lin[:, :6] -= drest / np.tile(_W, 2)
    sep = _clip(chain.separation[None] - (chain.pinv @ r_lin.T).T.reshape(n, 2, 3))
    r1, stopped, rest1, v, inputs = _residuals(chain, s, sep)
    miss = np.column_stack(
        [
            np.hypot(
                rest1[:, j, 0] - s[f"rest_x_{j + 1}_ft"], rest1[:, j, 1] - s[f"rest_y_{j + 1}_ft"]
            )
            for j in (0, 1)
        ]
    )
    passes = np.ones(n, dtype=np.int64)
    if not check:
        sep = _clip(sep - (chain.pinv @ np.nan_to_num(r1).T).T.reshape(n, 2, 3))
        (m1, m2), (i1, i2) = _mass_props(chain, s)
        miss[:] = np.nan
        for k in range(n):
            imp = _arm_residuals(
                chain.case,
                sep[k],
                (m1[k], m2[k]),
                (i1[k], i2[k]),
                (s["heading_1_deg"][k], s["heading_2_deg"][k]),
            )[1]
            v[k] = imp.impact_speed_mph if imp is not None else (np.nan, np.nan)
    else:
        r = r1
        idx = np.flatnonzero(~(stopped.all(axis=1) & (miss.max(axis=1) <= accept_ft)))
        r = r[idx]
        while idx.size and passes[idx[0]] < max_passes:
            sub, subin = _take(s, inputs, idx)
            step = (chain.pinv @ np.nan_to_num(r).T).T
            sep[idx] = _clip(sep[idx] - step.reshape(-1, 2, 3))
            r, st2, rest2, v2, _ = _residuals(chain, sub, sep[idx], subin)
            stopped[idx] = st2
            v[idx] = v2
            for j in (0, 1):
                miss[idx, j] = np.hypot(
                    rest2[:, j, 0] - sub[f"rest_x_{j + 1}_ft"],
                    rest2[:, j, 1] - sub[f"rest_y_{j + 1}_ft"],
                )
            passes[idx] += 1
            keep = ~(st2.all(axis=1) & (miss[idx].max(axis=1) <= accept_ft))
            idx, r = idx[keep], r[keep]
    ok = ~np.isnan(v).any(axis=1)
    return dict(
        impact_speed_mph=v,
        separation=sep,
        miss_ft=miss,
        stopped=stopped,
        crash_ok=ok,
        passes=passes,
    )


@dataclass
class StudyResult:
    """A Monte Carlo study: samples, outputs and summaries.

    Attributes
    ----------
    samples : dict of name → (n,) array
        The drawn inputs.
    impact_speed_mph : (n, 2) array
        CRASH impact speeds per sample (NaN where the chain failed).
    valid : (n,) bool array
        Runs stopped, CRASH solved, and (with the check) the re-aimed run
        lands within ``max_miss_ft`` of the sample's rest position.
    ranges : dict
        Per vehicle: (5 %, 50 %, 95 %) impact speeds over valid samples, mph.
    seed : int
    """

    samples: dict
    distributions: dict
    impact_speed_mph: np.ndarray
    separation: np.ndarray
    miss_ft: np.ndarray
    valid: np.ndarray
    seed: int
    chain: Chain = field(repr=False, default=None)
    tornado: dict = None
    passes: np.ndarray = None

    @property
    def n(self):
        return int(self.valid.size)

    def range_mph(self, vehicle, lo=5.0, hi=95.0, n=None):
        """(lo %, median, hi %) of a vehicle's impact speed over the first ``n`` valid samples."""
        v = self.impact_speed_mph[: (self.n if n is None else n), vehicle]
        v = v[self.valid[: v.size]]
        return tuple(float(x) for x in np.percentile(v, [lo, 50.0, hi]))

    @property
    def ranges(self):
        return {j: self.range_mph(j) for j in (0, 1)}

    def convergence(self, counts=None):
        """5 %, 50 % and 95 % points over the first n samples, for growing n.

        Returns (counts, array of shape (len(counts), 2 vehicles, 3)).
        """
        if counts is None:
            counts = np.unique(np.geomspace(50, self.n, 12).astype(int))
        counts = [int(c) for c in counts if 2 <= c <= self.n]
        out = np.array([[self.range_mph(j, n=c) for j in (0, 1)] for c in counts])
        return np.array(counts), out

    def rank_correlations(self, vehicle):
        """Spearman rank correlation of each varied input with the impact speed."""
        from scipy.stats import spearmanr

        v = self.impact_speed_mph[self.valid, vehicle]
        out = {}
        for k, x in self.samples.items():
            x = x[self.valid]
            out[k] = float(spearmanr(x, v).statistic) if np.ptp(x) > 0 else 0.0
        return dict(sorted(out.items(), key=lambda kv: -abs(kv[1])))

    def lines(self):
        out = [
            f"Monte Carlo study: {self.n} samples, seed {self.seed}, {int(self.valid.sum())} valid"
        ]
        for j, name in ((0, "Chevrolet (veh 1)"), (1, "Ford (veh 2)")):
            lo, mid, hi = self.range_mph(j)
            out.append(
                f"  {name}: impact speed {mid:.1f} mph, 5-95 % range {lo:.1f} … {hi:.1f} mph"
            )
        bad = ~self.valid
        if bad.any():
            out.append(
                f"  WARNING: {int(bad.sum())} samples ({100 * bad.mean():.1f} %) left out "
                f"of the ranges (the re-aimed runs did not land within 1 ft of the rest "
                f"positions, or did not stop); they differ most in "
                + "; ".join(
                    f"{k} (mean {a:.4g} vs {b:.4g})" for k, a, b in self.excluded_shift()[:2]
                )
            )
            if bad.mean() > 0.1:
                out.append(
                    "  POOR: more than 10 % of the samples were left out: the linearised "
                    "re-fit is not adequate for input spreads this wide, and the ranges "
                    "above are NOT reliable (narrow the inputs, or fit each case with "
                    "masslib.studies.fit)"
                )
        return out

    @property
    def reliable(self):
        """False when more than 10 % of the samples had to be left out."""
        return bool((~self.valid).mean() <= 0.1)

    def excluded_shift(self):
        """Inputs sorted by how much the left-out samples differ from the valid ones.

        Returns a list of (name, mean over left-out, mean over valid), largest
        standardised difference first.
        """
        bad = ~self.valid
        if not bad.any() or not self.valid.any():
            return []
        rows = []
        for k, x in self.samples.items():
            sd = float(np.std(x))
            if sd > 0:
                a, b = float(x[bad].mean()), float(x[self.valid].mean())
                rows.append((abs(a - b) / sd, k, a, b))
        return [(k, a, b) for _, k, a, b in sorted(rows, reverse=True)]

    def __str__(self):
        return "\n".join(self.lines())


def draw(distributions, n, seed):
    """Samples of every input (fixed order of :data:`INPUTS`), checked."""
    n = int(validate.in_range("n", n, "samples", 1, 1e7))
    rng = np.random.default_rng(seed)
    out = {}
    for name in INPUTS:
        d = _as_distribution(name, distributions[name])
        _check_distribution(name, d)
        x = np.asarray(d.sample(rng, n), dtype=float)
        _check_values(name, x)
        out[name] = x
    return out


def run_study(
    distributions=None,
    n=1000,
    seed=0,
    *,
    case=None,
    check=True,
    max_miss_ft=1.0,
    tornado=True,
    chain=None,
) -> StudyResult:
    """Monte Carlo through batch TRAJECT and CRASH for the broadside case.

    Parameters
    ----------
    distributions : dict, optional
        Name → distribution for every name of :data:`INPUTS`; default
        :func:`broadside_inputs`.
    n : int
        Number of samples.
    seed : int
        Seed of ``numpy.random.default_rng``; same seed, same result.
    check : bool
        Verify every sample by a run from its final separation state (the
        default); without it every sample gets the Gauss–Newton step and
        CRASH runs on it unverified.
    max_miss_ft : float
        Samples whose re-aimed rest position misses by more are invalid.
    tornado : bool
        Also compute the one-at-a-time swings (:func:`tornado_data`).
    """
    from masslib.cases import broadside

    case = broadside() if case is None else case
    dists = broadside_inputs(case) if distributions is None else dict(distributions)
    missing = [k for k in INPUTS if k not in dists]
    if missing:
        raise validate.InputError(f"distributions: missing {missing}")
    chain = build_chain(case) if chain is None else chain
    s = draw(dists, n, seed)
    out = forward(chain, s, check=check)
    valid = out["crash_ok"] & out["stopped"].all(axis=1)
    if check:
        valid &= np.nan_to_num(out["miss_ft"], nan=np.inf).max(axis=1) <= max_miss_ft
    res = StudyResult(
        samples=s,
        distributions=dists,
        impact_speed_mph=out["impact_speed_mph"],
        separation=out["separation"],
        miss_ft=out["miss_ft"],
        valid=valid,
        seed=seed,
        chain=chain,
        passes=out["passes"],
    )
    if tornado:
        res.tornado = tornado_data(chain, dists)
    return res


def tornado_data(chain, distributions, lo=5.0, hi=95.0):
    """One-at-a-time swings: each input at its 5th and 95th percentile, others nominal.

    Returns
    -------
    dict
        ``nominal`` (2,) impact speeds, and ``rows``: list of (name, low
        value, high value, (2,) speeds at low, (2,) speeds at high), sorted
        by the larger of the two vehicles' swings, largest first.
    """
    names = list(INPUTS)
    dists = {k: _as_distribution(k, distributions[k]) for k in names}
    nominal = {k: dists[k].nominal for k in names}
    cols = {k: [nominal[k]] for k in names}
    for name in names:
        for q in (lo, hi):
            for k in names:
                cols[k].append(dists[name].percentile(q) if k == name else nominal[k])
    s = {k: np.array(v, dtype=float) for k, v in cols.items()}
    for k, x in s.items():
        _check_values(k, x)
    out = forward(chain, s, check=False)
    v = out["impact_speed_mph"]
    rows = []
    for i, name in enumerate(names):
        a, b = v[1 + 2 * i], v[2 + 2 * i]
        rows.append((name, float(s[name][1 + 2 * i]), float(s[name][2 + 2 * i]), a, b))
    rows.sort(key=lambda r: -np.nanmax(np.abs(r[4] - r[3])))
    return {"nominal": v[0], "rows": rows, "percentiles": (lo, hi)}


def plot_tornado(result, vehicle=0, ax=None, top=8):
    """Tornado plot of the one-at-a-time swings of one vehicle's impact speed."""
    import matplotlib.pyplot as plt

    if ax is None:
        ax = plt.figure(figsize=(7, 4)).add_subplot()
    t = result.tornado if isinstance(result, StudyResult) else result
    nom = float(t["nominal"][vehicle])
    rows = sorted(t["rows"], key=lambda r: -abs(r[4][vehicle] - r[3][vehicle]))[:top][::-1]
    for y, (name, _a, _b, va, vb) in enumerate(rows):
        lo_v, hi_v = va[vehicle], vb[vehicle]
        ax.barh(
            y,
            lo_v - nom,
            left=nom,
            color="tab:blue",
            label=f"input at {t['percentiles'][0]:g} %" if y == 0 else None,
        )
        ax.barh(
            y,
            hi_v - nom,
            left=nom,
            color="tab:orange",
            label=f"input at {t['percentiles'][1]:g} %" if y == 0 else None,
        )
    ax.set_yticks(range(len(rows)), [r[0] for r in rows])
    ax.axvline(nom, color="k", lw=0.8)
    ax.set_xlabel(f"impact speed of vehicle {vehicle + 1} (mph)")
    ax.set_title(f"Sensitivity (tornado), vehicle {vehicle + 1}: nominal {nom:.1f} mph")
    ax.legend(loc="lower right", fontsize=8)
    return ax


def plot_convergence(result, ax=None, counts=None):
    """5 %, 50 % and 95 % impact speeds against the number of samples."""
    import matplotlib.pyplot as plt

    if ax is None:
        ax = plt.figure(figsize=(7, 4)).add_subplot()
    n, r = result.convergence(counts)
    for j, color in ((0, "tab:blue"), (1, "tab:red")):
        for q, style in ((0, "--"), (1, "-"), (2, "--")):
            ax.plot(
                n,
                r[:, j, q],
                style,
                color=color,
                label=(f"vehicle {j + 1}: 5 %, median, 95 %" if q == 1 else None),
            )
    ax.set_xscale("log")
    ax.set_xlabel("number of samples")
    ax.set_ylabel("impact speed (mph)")
    ax.set_title("Convergence of the Monte Carlo ranges")
    ax.legend(fontsize=8)
    return ax


__all__ = [
    "Uniform",
    "Normal",
    "Resample",
    "INPUTS",
    "broadside_inputs",
    "build_chain",
    "forward",
    "draw",
    "run_study",
    "StudyResult",
    "tornado_data",
    "plot_tornado",
    "plot_convergence",
    "Chain",
]

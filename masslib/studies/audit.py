"""An audit trail: results that can explain themselves (issue 7, part 4).

A number in a reconstruction report must be traceable: which formula,
which inputs, where each input came from, which constants.  The existing
functions keep returning plain floats and :class:`~masslib.physics.impact.ImpactResult`
(other code relies on that); this module adds *explained* variants:

* :class:`Explained` — a ``float`` subclass (use it anywhere a float goes)
  with :meth:`Explained.explain` and :attr:`Explained.inputs`;
* ``explained_*`` wrappers for the hand calculations of
  :mod:`masslib.physics.handcalc` (eqs 5-1, 6-1, 6-2) and for
  :func:`masslib.skidlab.analysis.mu_from_skid`;
* :func:`explain_impact` for a CRASH result (eqs 4-11 … 4-13),
  :func:`explain_skid_analysis` for a skid test, :func:`explain_onset_estimate`
  for the Fig. 6-33 procedure, and :func:`explain_broadside` for the whole
  chapter V chain (optionally with a :mod:`masslib.studies.fit` result).

Sources
-------
Every input carries a source.  The first word is one of :data:`SOURCES`
("measured", "assumed", "reconstructed", "fitted", "computed"); anything
after a colon is detail, e.g. ``"measured: Table 5-5"``.
"""

from __future__ import annotations

from dataclasses import dataclass

from masslib import validate
from masslib.physics import handcalc
from masslib.units import (
    FT_S_PER_MPH,
    G_FT_S2,
    G_IN_S2,
    IN_S_PER_MPH,
    SKID_CONSTANT_EXACT,
    SKID_CONSTANT_REPORT,
)

#: Accepted first words of a source.
SOURCES = ("measured", "assumed", "reconstructed", "fitted", "computed")

#: Constants as they are shown in explanations: name → (value, unit, note).
CONSTANTS = {
    "g": (G_FT_S2, "ft/s²", f"= {G_IN_S2} in/s², the report's value (chapter V)"),
    "mph": (FT_S_PER_MPH, "ft/s", f"1 mph = 22/15 ft/s = {IN_S_PER_MPH} in/s"),
    "skid constant": (
        SKID_CONSTANT_EXACT,
        "mph²/(ft·g)",
        f"2g/(22/15)² = {SKID_CONSTANT_EXACT:.2f}; eq 6-2 prints the rounded "
        f"{SKID_CONSTANT_REPORT:g}",
    ),
}


def _source(name, source):
    if not isinstance(source, str) or not source.strip():
        raise validate.InputError(
            f"source of {name} must be a text starting with one of {', '.join(SOURCES)}"
        )
    head = source.split(":", 1)[0].strip().split()[0].lower()
    if head not in SOURCES:
        raise validate.InputError(
            f"source of {name} = {source!r}: start it with one of "
            f"{', '.join(SOURCES)} (detail may follow a colon)"
        )
    return source


@dataclass(frozen=True)
class Input:
    """One input of an explained result."""

    name: str
    value: object
    unit: str
    source: str

    def line(self) -> str:
        if isinstance(self.value, float):
            v = f"{self.value:.6g}"
        elif isinstance(self.value, (tuple, list)):
            v = ", ".join(f"{x:.6g}" if isinstance(x, float) else str(x) for x in self.value)
        else:
            v = str(self.value)
        return f"  {self.name:28s} {v:>18s} {self.unit or '-':10s} {self.source}"


def _constants_lines(names):
    out = []
    for n in names:
        if n in CONSTANTS:
            v, unit, note = CONSTANTS[n]
            out.append(f"  {n} = {v:.6g} {unit} ({note})")
        else:
            out.append(f"  {n}")
    return out


class Explained(float):
    """A float that knows how it was computed.

    Attributes
    ----------
    quantity, unit : str
    formula : str
        The formula in words/symbols.
    equation : str
        Report equation number(s), e.g. "eq 5-1".
    inputs : tuple of Input
    constants : tuple of str
        Keys of :data:`CONSTANTS` (or free text) used.
    notes : tuple of str
    """

    def __new__(cls, value, *, quantity, unit, formula, equation, inputs, constants=(), notes=()):
        obj = super().__new__(cls, value)
        obj.quantity = quantity
        obj.unit = unit
        obj.formula = formula
        obj.equation = equation
        obj.inputs = tuple(inputs)
        obj.constants = tuple(constants)
        obj.notes = tuple(notes)
        return obj

    def explain(self) -> str:
        """Formula, result, every input with unit and source, constants."""
        lines = [
            f"{self.quantity} ({self.equation}): {self.formula}",
            f"  = {float(self):.4g} {self.unit}",
            "Inputs:",
        ]
        lines += _tail_lines(self.inputs, self.constants, self.notes)
        return "\n".join(lines)

    def __reduce__(self):
        return (float, (float(self),))


def _tail_lines(inputs, constants, notes):
    """The part every explanation shares: inputs, constants, notes."""
    lines = [i.line() for i in inputs]
    if constants:
        lines.append("Constants:")
        lines += _constants_lines(constants)
    return lines + [f"Note: {n}" for n in notes]


def _inp(name, value, unit, sources, default):
    return Input(name, value, unit, _source(name, (sources or {}).get(name, default)))


def _constant_name(constant):
    return (
        "the rounded constant 30 of eq 6-2" if constant == SKID_CONSTANT_REPORT else "skid constant"
    )


def explained_skid_speed(
    distance_ft, drag_factor, *, constant=SKID_CONSTANT_EXACT, sources=None
) -> Explained:
    """:func:`masslib.physics.handcalc.skid_speed_mph` (eq 6-2, S = √(C·d·f)) with its explanation.

    ``sources`` maps input names ("distance_ft", "drag_factor", "constant")
    to source texts; defaults: distance measured, drag factor assumed.
    """
    v = handcalc.skid_speed_mph(distance_ft, drag_factor, constant=constant)
    return Explained(
        v,
        quantity="Speed at the start of a skid to rest",
        unit="mph",
        formula="S = sqrt(C · d · f)",
        equation="eq 6-2",
        inputs=[
            _inp("distance_ft", float(distance_ft), "ft", sources, "measured"),
            _inp("drag_factor", float(drag_factor), "g", sources, "assumed"),
            _inp("constant", float(constant), "mph²/(ft·g)", sources, "assumed: convention"),
        ],
        constants=("skid constant", "g"),
        notes=(
            f"C = {constant:g}: "
            + (
                "the report's rounded value"
                if constant == SKID_CONSTANT_REPORT
                else "2g/(22/15)² with g = 32.2 ft/s²"
            )
            + "; the two conventions differ by 0.1 % in speed.",
        ),
    )


def explained_drag_factor(
    speed_mph, distance_ft, *, constant=SKID_CONSTANT_EXACT, sources=None
) -> Explained:
    """:func:`masslib.physics.handcalc.drag_factor_from_skid` (eq 6-1, f = S²/(C·d)) explained."""
    f = handcalc.drag_factor_from_skid(speed_mph, distance_ft, constant=constant)
    return Explained(
        f,
        quantity="Drag factor from a test skid",
        unit="g",
        formula="f = S² / (C · d)",
        equation="eq 6-1 (eq 6-2 solved for f)",
        inputs=[
            _inp("speed_mph", float(speed_mph), "mph", sources, "measured"),
            _inp("distance_ft", float(distance_ft), "ft", sources, "measured"),
            _inp("constant", float(constant), "mph²/(ft·g)", sources, "assumed: convention"),
        ],
        constants=("skid constant", "g"),
    )


def explained_mu_from_skid(
    speed_mph, length_ft, *, constant=SKID_CONSTANT_EXACT, sources=None
) -> Explained:
    """:func:`masslib.skidlab.analysis.mu_from_skid` (eqs 6-1/6-2, μ = v²/(C·s)) explained."""
    from masslib.skidlab.analysis import mu_from_skid

    mu = mu_from_skid(speed_mph, length_ft, constant=constant)
    return Explained(
        mu,
        quantity="Average friction of a skid test",
        unit="",
        formula="mu = v² / (C · s)",
        equation="eqs 6-1, 6-2",
        inputs=[
            _inp("speed_mph", float(speed_mph), "mph", sources, "measured: fifth wheel"),
            _inp("length_ft", float(length_ft), "ft", sources, "measured"),
            _inp("constant", float(constant), "mph²/(ft·g)", sources, "assumed: convention"),
        ],
        constants=("skid constant", "g"),
    )


def explained_separation_speed(
    mu, distance_ft, final_speed_mph=0.0, *, sources=None, g_ft_s2=G_FT_S2
) -> Explained:
    """:func:`masslib.physics.handcalc.separation_speed_mph` (eq 5-1) explained."""
    v = handcalc.separation_speed_mph(mu, distance_ft, final_speed_mph, g_ft_s2=g_ft_s2)
    return Explained(
        v,
        quantity="Speed at the start of a post-impact slide",
        unit="mph",
        formula="V_I = sqrt(2 · mu · g · d + V_F²)  (worked in ft/s)",
        equation="eq 5-1",
        inputs=[
            _inp("mu", float(mu), "", sources, "assumed"),
            _inp("distance_ft", float(distance_ft), "ft", sources, "measured"),
            _inp(
                "final_speed_mph", float(final_speed_mph), "mph", sources, "assumed: slide to rest"
            ),
            _inp("g_ft_s2", float(g_ft_s2), "ft/s²", sources, "assumed: report value"),
        ],
        constants=("g", "mph"),
        notes=(
            "every wheel is taken to slide at full friction over the whole "
            "distance: an upper bound when some wheels rolled",
        ),
    )


def explained_weighted_friction(mus, distances_ft, *, sources=None) -> Explained:
    """:func:`masslib.physics.handcalc.weighted_friction` (chapter V, Ford slide) explained."""
    m = handcalc.weighted_friction(mus, distances_ft)
    return Explained(
        m,
        quantity="Friction averaged over surfaces",
        unit="",
        formula="mu_bar = Σ mu_k d_k / Σ d_k",
        equation="chapter V hand calculation",
        inputs=[
            _inp("mus", tuple(float(x) for x in mus), "", sources, "assumed"),
            _inp("distances_ft", tuple(float(x) for x in distances_ft), "ft", sources, "measured"),
        ],
    )


def explained_combined_speed(*speeds_mph, sources=None) -> Explained:
    """:func:`masslib.physics.handcalc.combined_speed_mph` explained."""
    v = handcalc.combined_speed_mph(*speeds_mph)
    return Explained(
        v,
        quantity="Combined speed of successive phases",
        unit="mph",
        formula="S = sqrt(S_1² + S_2² + …)",
        equation="eq 6-2 applied per phase",
        inputs=[
            _inp(f"speeds_mph[{k}]", float(s), "mph", sources, "computed")
            for k, s in enumerate(speeds_mph)
        ],
    )


@dataclass
class Explanation:
    """A structured result (not a single float) with its audit trail."""

    title: str
    equation: str
    results: list  # of (name, value, unit)
    inputs: tuple
    constants: tuple = ()
    notes: tuple = ()
    result: object = None

    def explain(self) -> str:
        lines = [f"{self.title} ({self.equation})", "Results:"]
        for name, value, unit in self.results:
            v = (
                ", ".join(f"{x:.4g}" for x in value)
                if isinstance(value, (tuple, list))
                else f"{value:.4g}"
                if isinstance(value, float)
                else str(value)
            )
            lines.append(f"  {name:28s} {v:>18s} {unit}")
        lines.append("Inputs:")
        lines += _tail_lines(self.inputs, self.constants, self.notes)
        return "\n".join(lines)

    def __str__(self):
        return self.explain()


_IMPACT_INPUTS = (
    ("mass", "lbf·s²/in", "measured"),
    ("yaw_inertia", "lbf·s²·in", "assumed: uniform-box estimate"),
    ("post_speed_mph", "mph", "reconstructed: TRAJECT"),
    ("post_direction_deg", "deg", "reconstructed: scale drawing"),
    ("post_yaw_rate_deg_s", "deg/s", "reconstructed: TRAJECT"),
    ("heading_deg", "deg", "reconstructed: scale drawing"),
    ("pre_yaw_rate_deg_s", "deg/s", "assumed: Table 4-3"),
)


def explain_impact(result, sources=None) -> Explanation:
    """Explain a CRASH :class:`~masslib.physics.impact.ImpactResult` (eqs 4-11 … 4-13).

    ``sources`` maps the input names of :func:`masslib.physics.impact.solve_impact`
    (``mass``, ``yaw_inertia``, ``post_speed_mph``, ``post_direction_deg``,
    ``post_yaw_rate_deg_s``, ``heading_deg``, ``pre_yaw_rate_deg_s``) to
    source texts.
    """
    inputs = [
        _inp(name, tuple(result.inputs[name]), unit, sources, default)
        for name, unit, default in _IMPACT_INPUTS
    ]
    return Explanation(
        title="CRASH impact analysis, Table 4-3 classification",
        equation="eqs 4-6, 4-10 → solution eqs 4-11 (speeds, impulse), 4-12 (|F|), 4-5 "
        "(direction), 4-13 (moment arms h_j = I_zj (Ω_jτ − Ω_jo) / |F|)",
        results=[
            ("impact_speed_mph", tuple(result.impact_speed_mph), "mph"),
            ("moment_arm_in", tuple(result.moment_arm_in), "in"),
            ("delta_v_mph", tuple(result.delta_v_mph), "mph"),
            ("impulse_lbf_s", float(result.impulse_lbf_s), "lbf·s"),
            ("impulse_direction_deg", float(result.impulse_direction_deg), "deg"),
            ("restitution_report", float(result.restitution_report), ""),
            ("restitution_normal", float(result.restitution_normal), ""),
            ("energy_loss_ft_lbf", float(result.energy_loss_ft_lbf), "ft·lbf"),
        ],
        inputs=tuple(inputs),
        constants=("mph",),
        notes=(
            "restitution_report is (V2τ − V1τ)/(V1o − V2o) in scalar speeds (Table 5-10's "
            "definition); restitution_normal uses the components along the impulse",
        ),
        result=result,
    )


def explain_skid_analysis(analysis, sources=None) -> Explanation:
    """Explain a :class:`masslib.skidlab.analysis.SkidAnalysis` (chapter VI laboratory analysis)."""
    a = analysis
    inputs = (
        _inp(
            "recorded_speed_mph",
            float(a.recorded_speed_mph),
            "mph",
            sources,
            "measured: fifth-wheel display (truncated: true = shown + 0 … 0.99 mph)",
        ),
        _inp("zero_g", int(a.zero_g), "ADC counts", sources, "measured: field calibration"),
        _inp(
            "initial_one_g",
            int(a.initial_one_g),
            "ADC counts",
            sources,
            "measured: field calibration",
        ),
        _inp(
            "filter_alpha",
            float(a.filter_alpha),
            "",
            sources,
            "assumed: eq 6-12 constant (report 0.05, exact 0.0476)",
        ),
        _inp(
            "skid_length_ft",
            a.skid_length_ft if a.skid_length_ft is not None else "none",
            "ft",
            sources,
            "measured",
        ),
        _inp("source", a.source, "", sources, "measured: record medium"),
    )
    return Explanation(
        title=f"Skid-test analysis {a.label or ''}".strip(),
        equation="eq 6-11 (mu from the bytes), one-g recalibration (Tables 6-2, 6-3), Simpson "
        "integration for speed and distance, eqs 6-13/6-14 (energy check), eq 6-12 "
        "(filter)",
        results=[
            ("one_g_exact", float(a.one_g_exact), "ADC counts"),
            ("one_g_range", (a.one_g_range.low, a.one_g_range.high), "ADC counts"),
            ("onset_speed_mph", (a.onset_speed_mph.low, a.onset_speed_mph.high), "mph"),
            ("distance_ft", float(a.distance_ft), "ft"),
            ("energy_speed_mph", float(a.energy_speed_mph), "mph"),
            ("wheel_distance_ft", float(a.wheel_distance_ft), "ft"),
        ],
        inputs=inputs,
        constants=("g", "mph"),
        notes=tuple(a.warnings),
        result=a,
    )


def explain_onset_estimate(estimate, sources=None) -> Explanation:
    """Explain a Fig. 6-33 :class:`masslib.skidlab.site.OnsetEstimate`."""
    e = estimate
    return Explanation(
        title="Speed at the start of skid marks that end in an impact (Fig. 6-33 procedure)",
        equation="site curve (Fig. 6-32): distance(impact speed) + skid length → speed",
        results=[
            ("speed_mph", float(e.speed_mph), "mph"),
            ("impact_distance_ft", float(e.impact_distance_ft), "ft"),
            ("total_distance_ft", float(e.total_distance_ft), "ft"),
            ("extrapolated", str(bool(e.extrapolated)), ""),
        ],
        inputs=(
            _inp("skid_length_ft", float(e.skid_length_ft), "ft", sources, "measured"),
            _inp("impact_speed_mph", float(e.impact_speed_mph), "mph", sources, "reconstructed"),
        ),
        notes=(("EXTRAPOLATED beyond the fastest test",) if e.extrapolated else ()),
        result=e,
    )


def explain_broadside(case=None, fit_result=None) -> list:
    """The chapter V chain, every number explained.

    Returns a list of explained results: the two eq 5-1 hand calculations,
    the Ford's weighted friction, and CRASH on the Table 5-9 separation
    state (sources "reconstructed") or, with ``fit_result`` from
    :func:`masslib.studies.fit.fit_broadside`, on the fitted state (sources "fitted").
    """
    from masslib.cases import REPORT, broadside
    from masslib.physics.impact import solve_impact

    case = broadside() if case is None else case
    e = REPORT["eq_5_1"]
    mu_f = explained_weighted_friction(
        e["ford"]["mus"],
        e["ford"]["fractions"],
        sources={
            "mus": "measured: Table 5-7 (asphalt, grass)",
            "distances_ft": "reconstructed: fractions 2/3, 1/3 of the slide, only the ratio "
            "matters (chapter V)",
        },
    )
    chev = explained_separation_speed(
        e["chevrolet"]["mu"],
        e["chevrolet"]["distance_ft"],
        sources={
            "mu": "measured: Table 5-7 asphalt",
            "distance_ft": "reconstructed: slide length, chapter V",
        },
    )
    ford = explained_separation_speed(
        float(mu_f),
        e["ford"]["distance_ft"],
        sources={
            "mu": "computed: weighted friction",
            "distance_ft": "reconstructed: slide length, chapter V",
        },
    )
    if fit_result is None:
        res = case.crash()
        kind = "reconstructed: Table 5-9 (the report's manual TRAJECT loop)"
    else:
        sep = fit_result.best.separation
        res = solve_impact(
            mass=(case.chevrolet.mass, case.ford.mass),
            yaw_inertia=(case.chevrolet.yaw_inertia, case.ford.yaw_inertia),
            post_speed_mph=tuple(s.speed_mph for s in sep),
            post_direction_deg=tuple(s.velocity_direction_deg for s in sep),
            post_yaw_rate_deg_s=tuple(s.yaw_rate_deg_s for s in sep),
            heading_deg=case.scene.heading_deg,
        )
        kind = f"fitted: masslib.studies.fit, hypothesis '{fit_result.best.label}'"
    crash = explain_impact(
        res,
        sources={
            "mass": "measured: Table 5-5",
            "yaw_inertia": "assumed: uniform-box estimate m(L²+W²)/12 (not in the report)",
            "post_speed_mph": kind,
            "post_direction_deg": (
                kind
                if fit_result is not None
                else "reconstructed: recovered from Tables 5-9 and 5-10"
            ),
            "post_yaw_rate_deg_s": kind,
            "heading_deg": "reconstructed: Table 5-10 (drawing frame)",
            "pre_yaw_rate_deg_s": "assumed: no yaw before impact (Table 4-3)",
        },
    )
    return [chev, mu_f, ford, crash]


__all__ = [
    "Explained",
    "Explanation",
    "Input",
    "SOURCES",
    "CONSTANTS",
    "explained_skid_speed",
    "explained_drag_factor",
    "explained_mu_from_skid",
    "explained_separation_speed",
    "explained_weighted_friction",
    "explained_combined_speed",
    "explain_impact",
    "explain_skid_analysis",
    "explain_onset_estimate",
    "explain_broadside",
]

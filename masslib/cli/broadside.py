"""``python -m masslib broadside [--json]``: the chapter V case, report beside masslib."""

from __future__ import annotations

import argparse
import json
from typing import Sequence

from masslib.cases.broadside import REPORT, BroadsideCase, broadside
from masslib.physics.impact import ImpactResult
from masslib.physics.trajectory import Trajectory


def compute() -> tuple[BroadsideCase, Sequence[Trajectory], ImpactResult]:
    """Run the whole case once and collect what the command prints."""
    case = broadside()
    runs = (case.simulate(0), case.simulate(1))
    crash = case.crash()
    return case, runs, crash


def as_json(case: BroadsideCase, runs: Sequence[Trajectory], crash: ImpactResult) -> dict:
    return {
        "impact_speed_mph": list(crash.impact_speed_mph),
        "impulse_lbf_s": crash.impulse_lbf_s,
        "impulse_direction_deg": crash.impulse_direction_deg,
        "moment_arm_in": list(crash.moment_arm_in),
        "restitution_report": crash.restitution_report,
        "restitution_normal": crash.restitution_normal,
        "post_direction_deg": list(case.scene.post_direction_deg),
        "slide_ft": [r.distance_ft for r in runs],
        "rest_position_ft": [list(r.rest_position_ft) for r in runs],
        "rest_heading_deg": [r.rest_heading_deg for r in runs],
        "eq_5_1_mph": list(case.hand_calculation()),
        "smac_impact_speed_mph": list(REPORT["smac"]["impact_speed_mph"]),
        "scene": case.scene.label,
    }


def table(case: BroadsideCase, runs: Sequence[Trajectory], crash: ImpactResult) -> str:
    t9, t10, e51 = REPORT["table_5_9"], REPORT["table_5_10"], REPORT["eq_5_1"]
    hand = case.hand_calculation()
    rows = [
        (
            "Table 5-9: separation speed (mph)",
            t9["speed_mph"],
            tuple(float(r.speed_mph[0]) for r in runs),
        ),
        (
            "Table 5-9: separation yaw rate (deg/s)",
            t9["yaw_rate_deg_s"],
            tuple(float(r.yaw_rate_deg_s[0]) for r in runs),
        ),
        ("Table 5-10: impact speed (mph)", t10["impact_speed_mph"], crash.impact_speed_mph),
        ("Table 5-10: impact direction (deg)", t10["heading_deg"], crash.heading_deg),
        ("Table 5-10: moment arm (in) [box I_z]", t10["moment_arm_in"], crash.moment_arm_in),
        (
            "Table 5-10: force impulse (lbf·s)",
            (t10["impulse_lbf_s"], None),
            (crash.impulse_lbf_s, None),
        ),
        (
            "Table 5-10: restitution (report def.)",
            (t10["restitution"], None),
            (crash.restitution_report, None),
        ),
        ("  restitution along the impulse", (None, None), (crash.restitution_normal, None)),
        (
            "Eq 5-1 hand calculation (mph)",
            (e51["chevrolet"]["speed_mph"], e51["ford"]["speed_mph"]),
            hand,
        ),
        (
            "Slide length (ft), hand calc vs TRAJECT",
            (e51["chevrolet"]["distance_ft"], e51["ford"]["distance_ft"]),
            tuple(r.distance_ft for r in runs),
        ),
        (
            "SMAC impact speed (mph) vs CRASH",
            REPORT["smac"]["impact_speed_mph"],
            crash.impact_speed_mph,
        ),
    ]

    def cell(v):
        if v is None:
            return " " * 9
        return f"{v:9.3f}" if abs(v) < 1.0 else f"{v:9.2f}"

    out = [
        "Broadside case (chapter V): report value | masslib value",
        f"{'':42s}{'Chevrolet':>20s}{'Ford':>20s}",
        f"{'':42s}{'report':>9s} {'masslib':>9s} {'report':>9s} {'masslib':>9s}",
    ]
    for name, rep, ours in rows:
        out.append(f"{name:42s}{cell(rep[0])} {cell(ours[0])} {cell(rep[1])} {cell(ours[1])}")
    out.append("")
    for r in runs:
        out.append(r.summary())
    out.append(f"Scene: {case.scene.label}. Yaw inertias: {case.chevrolet.yaw_inertia_source}.")
    return "\n".join(out)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(
        prog="python -m masslib broadside",
        description="The report's broadside case: report beside masslib.",
    )
    p.add_argument("--json", action="store_true", help="print one JSON object")
    a = p.parse_args(argv)
    case, runs, crash = compute()
    print(json.dumps(as_json(case, runs, crash), indent=2) if a.json else table(case, runs, crash))
    return 0

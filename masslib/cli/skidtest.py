"""``python -m masslib skidtest [--json] [--site one|two]``: emulated June 1982 skid tests.

Without ``--json``: a Table 6-2 style results table for the site (two by
default), the report's printed figures beneath it for comparison, the
Fig. 6-33 example on the synthetic site curve and the measured μ(V).

With ``--json``: a JSON **list** with one object per test (printed as one
document), each holding the analysis summary
(:meth:`masslib.skidlab.analysis.SkidAnalysis.as_dict`) plus the emulator's truth, all
labelled synthetic.
"""

from __future__ import annotations

import argparse
import json
from typing import Any


def _test_json(test) -> dict:
    out = {
        "test": test.number,
        "site": test.site,
        "date": test.date,
        "data": "synthetic (emulated field test)",
    }
    out.update(test.analysis.as_dict())
    tr = test.truth
    out["truth"] = {
        "onset_speed_mph": tr.onset_speed_mph,
        "stopping_distance_ft": round(tr.stopping_distance_ft, 2),
        "skid_mark_ft": round(tr.skid_mark_ft, 2),
        "lost_pulses": tr.lost_pulses,
        "label": tr.label,
    }
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m masslib skidtest", description=__doc__.splitlines()[0]
    )
    parser.add_argument(
        "--json", action="store_true", help="print a JSON list, one object per test"
    )
    parser.add_argument(
        "--site",
        choices=("one", "two"),
        default="two",
        help="test site (default: two, June 18 1982)",
    )
    parser.add_argument("--seed", type=int, default=1982, help="emulator seed")
    args = parser.parse_args(argv)

    from masslib.cases.skidtest import (
        REPORT_TABLE_6_2,
        REPORT_TABLE_6_3,
        skid_site_one,
        skid_site_two,
    )

    session = (skid_site_two if args.site == "two" else skid_site_one)(args.seed)
    if args.json:
        print(json.dumps([_test_json(t) for t in session.tests], indent=1))
        return 0
    print(session.table())
    report: dict[str, Any] = REPORT_TABLE_6_2 if args.site == "two" else REPORT_TABLE_6_3
    table = "6-2" if args.site == "two" else "6-3"
    print(f"\nThe report's Table {table}, as printed (some entries garbled, see errata):")
    print(
        "  calibration "
        + ", ".join(report["initial_calibration"])
        + "; range "
        + ", ".join(report["calibration_range"])
        + "; double integration "
        + ", ".join(f"{a}-{b} FT" for a, b in report["double_integration_ft"])
    )
    est = session.estimate(65.0, 15.0)
    print("\nFig. 6-33 example on this synthetic site curve:\n  " + est.text())
    fc = session.friction
    print("\nMeasured μ(V) [" + fc.source + "]:")
    print("  " + "  ".join(f"{v:4.1f} mph {m:.3f}" for v, m in zip(fc.speed_mph, fc.mu)))
    return 0

"""Benchmark: the broadside fit from a cold start (issue 7).  Target <= 2 s.

Cold start: the eq 5-1 hand-calculation speeds (44.0 and 42.3 mph) aimed at
the reconstructed rest positions, yaw rates putting the impulse through the
impact point; hypotheses: the Ford's rear wheels locked or free.

Run: ``python benchmarks/bench_fit.py``.  Prints the figures; not a test.
"""

import math
import os
import time

from masslib.cases import broadside
from masslib.cases.broadside_studies import fit_broadside


def main():
    case = broadside()
    fit_broadside(case)  # compile / load the numba cache
    times = []
    c0 = time.process_time()
    for _ in range(3):
        t0 = time.perf_counter()
        res = fit_broadside(case)
        times.append(time.perf_counter() - t0)
    cpu = (time.process_time() - c0) / 3
    best = res.best
    print(
        f"broadside fit from a cold start (2 hypotheses): best of 3 {min(times):.2f} s, "
        f"mean {sum(times) / 3:.2f} s ({'OK' if min(times) <= 2.0 else 'TOO SLOW'} vs 2 s); "
        f"CPU {cpu:.2f} s per fit"
    )
    for label, f in res.fits.items():
        print(
            f"  {label:26s} model evaluations {f.nfev:3d}, Jacobians {f.njev:3d}, "
            f"TRAJECT runs {f.runs:4d}, largest residual {f.max_sigma:7.2f} sigma"
        )
    for j in (0, 1):
        miss = math.hypot(
            best.rest_ft[j][0] - case.scene.rest_ft[j][0],
            best.rest_ft[j][1] - case.scene.rest_ft[j][1],
        )
        print(
            f"  vehicle {j + 1}: rest-position error {miss:.3f} ft, heading error "
            f"{best.rest_heading_deg[j] - case.scene.rest_heading_deg[j]:+.3f} deg"
        )
    v = res.impact.impact_speed_mph
    print(f"  chained CRASH: impact speeds {v[0]:.2f} and {v[1]:.2f} mph (Table 5-10: 68.2, 4.78)")
    print(f"  verdict: {res.verdict}")
    print("  (a consistency check: the scene's rest positions are where the Table 5-9 runs stop)")
    print(f"  (load average {os.getloadavg()[0]:.2f} on {os.cpu_count()} cores)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

"""Benchmark: a 10,000-sample Monte Carlo study of the broadside (issue 7).  Target <= 20 s.

Forward chain per sample: linear prediction of the separation state, one
batch TRAJECT pass of both cars; samples landing more than 0.25 ft from
their rest positions get a Gauss-Newton correction and a second
(verifying) pass; CRASH.  Inputs: masslib.studies.uncertainty.broadside_inputs()
(assumed allowances: mu per surface, C_mu, weights, headings, rest
positions and headings, cornering stiffness).

Run: ``python benchmarks/bench_uncertainty.py [N]``.  Prints the figures; not a test.
"""

import os
import sys
import time

from masslib.studies import uncertainty as u


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    n = int(argv[0]) if argv else 10000
    u.run_study(n=20, seed=0)  # compile / load the numba cache
    t0, c0 = time.perf_counter(), time.process_time()
    res = u.run_study(n=n, seed=2026)
    total = time.perf_counter() - t0
    cpu = time.process_time() - c0
    runs = 2 * int(res.passes.sum())
    print(
        f"uncertainty study: {n} samples (seed 2026) in {total:.2f} s "
        f"({'OK' if (n >= 10000 and total <= 20.0) else 'check'} vs 10,000 in <= 20 s), "
        f"{runs} TRAJECT runs + {runs // 2} CRASH solutions "
        f"({int((res.passes == 2).sum())} samples needed the second pass)"
    )
    for line in res.lines()[1:]:
        print(line)
    print(
        f"  valid samples {int(res.valid.sum())}/{n}; TRAJECT passes per sample: "
        f"{dict(enumerate(res.passes.tolist().count(k) for k in range(4)))}"
    )
    top = ", ".join(r[0] for r in res.tornado["rows"][:4])
    print(f"  largest one-at-a-time swings: {top}")
    print(
        f"  CPU time {cpu:.2f} s (all threads); on an otherwise idle machine the wall time is "
        f"about CPU time / 2 threads + the serial part, i.e. between {cpu / 2:.1f} and "
        f"{cpu:.1f} s"
    )
    print(f"  (load average {os.getloadavg()[0]:.2f} on {os.cpu_count()} cores)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

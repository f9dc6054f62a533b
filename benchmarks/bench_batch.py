"""Benchmark: batch TRAJECT against a loop over the single-run engine (issue 7).

Target: >= 10,000 vehicle runs of a broadside-like slide in <= 10 s on the
2-core machine.  The variants are the broadside Ford's post-crash slide
(Table 5-9 inputs, rear wheels locked, grass zone) with the separation
speed, direction and yaw rate and the friction spread at random (seeded).

Run: ``python benchmarks/bench_batch.py [N]``.  Prints the figures; not a test.
"""

import os
import sys
import time

import numpy as np

from masslib.cases import broadside
from masslib.studies import batch


def variants(n, seed=1):
    case = broadside()
    rng = np.random.default_rng(seed)
    out = []
    for k in range(n):
        i = k % 2
        x, y = case.scene.separation_ft[i]
        out.append(
            dict(
                vehicle=case.vehicles[i],
                speed_mph=case.post_speed_mph[i] * rng.uniform(0.85, 1.15),
                heading_deg=case.scene.heading_deg[i],
                velocity_direction_deg=case.scene.post_direction_deg[i] + rng.normal(0, 3),
                yaw_rate_deg_s=case.post_yaw_rate_deg_s[i] + rng.normal(0, 5),
                x_ft=x,
                y_ft=y,
                steer_deg=case.steer_deg[i],
                tractive_effort_pct=case.tractive_effort_pct[i],
                mu=case.mu_asphalt * rng.uniform(0.9, 1.1),
                c_mu=case.c_mu,
                zones=case.zones(i),
            )
        )
    return case, out


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    n = int(argv[0]) if argv else 10000
    case, var = variants(n)
    batch.simulate_batch(None, var[:4])  # compile / load the numba cache
    batch.simulate_batch(None, var[:4], kernel="fast")
    print(f"batch TRAJECT: {n} runs (broadside Chevrolet/Ford slides, seeded spread)")
    t0 = time.perf_counter()
    inputs = batch.prepare_batch(None, var)
    t1 = time.perf_counter()
    prep = t1 - t0
    print(f"  prepare (checks + stacking, shared by both kernels) {prep:6.2f} s")
    totals = {}
    for kernel in ("engine", "fast"):
        t1, c1 = time.perf_counter(), time.process_time()
        res = batch.run(inputs, kernel=kernel)
        t2, c2 = time.perf_counter(), time.process_time()
        total = prep + t2 - t1
        totals[kernel] = total
        print(
            f"  kernel={kernel!r:9s} integrate {t2 - t1:6.2f} s, total {total:6.2f} s  ->  "
            f"{n / total:8.0f} runs/s "
            f"({'OK' if (n >= 10000 and total <= 10.0) else 'check'} vs >= 10,000 runs in "
            f"<= 10 s); stopped {int(res.stopped.sum())}/{n}; integrate CPU {c2 - c1:.2f} s "
            f"(all threads)"
        )
    m = min(n, 1000)
    t3, c3 = time.perf_counter(), time.process_time()
    for v in var[:m]:
        v = dict(v)
        veh = v.pop("vehicle")
        from masslib.physics.trajectory import simulate

        simulate(veh, **v)
    t4, c4 = time.perf_counter(), time.process_time()
    single = (t4 - t3) / m
    print(
        f"  loop over masslib.physics.trajectory.simulate: {m} runs in {t4 - t3:.2f} s  ->  "
        f"{1.0 / single:8.0f} runs/s (CPU {1e3 * (c4 - c3) / m:.2f} ms per run)"
    )
    for kernel, total in totals.items():
        print(
            f"  speed-up of the batch (kernel={kernel!r}) over the single-run loop: "
            f"{single * n / total:5.1f}x"
        )
    print(
        f"  (numba threads: {batch.numba.get_num_threads()}; load average "
        f"{os.getloadavg()[0]:.2f} on {os.cpu_count()} cores)"
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

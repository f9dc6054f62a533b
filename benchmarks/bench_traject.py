"""Benchmark TRAJECT and the broadside chain; compare with pycrash if installed.

Run:  python benchmarks/bench_traject.py      (pycrash optional: pip install pycrash)

Prints medians over repeated runs, wall time beside CPU time
(``time.process_time``) and the load average: the machine is shared and
noisy, so CPU time is the steadier figure, and the comparison with pycrash
is run in this same process and quoted as a ratio.

Targets: one post-crash run (``cases.broadside().simulate(0)``, i.e.
``trajectory.simulate`` with input checking and building the Trajectory)
<= 0.3 ms (issue 13; issue 2 asked <= 5 ms); the whole broadside (two
slides plus CRASH) <= 20 ms; >= 1000x pycrash.
"""

from __future__ import annotations

import contextlib
import io
import os
import statistics
import time
import warnings

from masslib.cases import broadside
from masslib.physics.trajectory import simulate
from masslib.physics.vehicle import Vehicle


def median_times(fn, repeat, inner=1):
    """Median (wall, CPU) seconds per call over ``repeat`` batches of ``inner`` calls."""
    walls, cpus = [], []
    for _ in range(repeat):
        t0, c0 = time.perf_counter(), time.process_time()
        for _ in range(inner):
            fn()
        walls.append((time.perf_counter() - t0) / inner)
        cpus.append((time.process_time() - c0) / inner)
    return statistics.median(walls), statistics.median(cpus)


def load() -> str:
    one, five, _ = os.getloadavg()
    return f"load average {one:.2f} (5 min {five:.2f}) on {os.cpu_count()} cores"


def pycrash_locked_stop(speed_mph=30.0, dt=0.01):
    """A comparable 30 mph four-wheel locked stop in pycrash (SingleMotion)."""
    import numpy as np
    import pandas as pd

    with contextlib.redirect_stdout(io.StringIO()):
        from pycrash.kinematics import SingleMotion
        from pycrash.vehicle import Vehicle as PcVehicle

    v = PcVehicle("bench")
    spec = dict(
        year=2000,
        weight=3849.0,
        steer_ratio=16.0,
        init_x_pos=0.0,
        init_y_pos=0.0,
        head_angle=0.0,
        width=79.6 / 12,
        length=213.2 / 12,
        hcg=1.8,
        lcgf=58.1 / 12,
        lcgr=60.7 / 12,
        wb=118.8 / 12,
        track=5.0,
        f_hang=3.3,
        r_hang=4.6,
        tire_d=2.2,
        tire_w=0.6,
        izz=3582.0,
        fwd=0,
        rwd=1,
        awd=0,
        vx_initial=speed_mph,
        vy_initial=0.0,
        omega_z=0.0,
        brake=0.0,
    )
    for k, val in spec.items():
        setattr(v, k, val)
    t = list(np.arange(0, 2.0 + dt, dt))
    v.driver_input = pd.DataFrame(
        {"t": t, "throttle": [0.0] * len(t), "brake": [1.0] * len(t), "steer": [0.0] * len(t)}
    )
    with contextlib.redirect_stdout(io.StringIO()), warnings.catch_warnings():
        warnings.simplefilter("ignore")
        sim = SingleMotion("bench", v, {"dt_motion": dt, "mu_max": 0.75, "alpha_max": 0.174533})
    return sim


def _line(label, wc, target=""):
    wall, cpu = wc
    return f"{label}: median wall {wall * 1e3:.3f} ms, CPU {cpu * 1e3:.3f} ms{target}"


def main():
    case = broadside()
    case.simulate(0)  # compile (or load the numba cache) before timing
    case.simulate(1)
    print(f"bench_traject ({load()})")
    run = case.simulate(0)
    t_one = median_times(lambda: case.simulate(0), 31, 20)
    t_ford = median_times(lambda: case.simulate(1), 31, 20)

    def whole():
        a, b = case.simulate(0), case.simulate(1)
        case.crash((a, b))

    t_whole = median_times(whole, 21, 10)
    car = Vehicle.from_mass(
        name="bench",
        mass=9.96,
        a_in=58.1,
        b_in=60.7,
        tread_in=60.0,
        front_bumper_in=97.3,
        rear_bumper_in=115.9,
        width_in=79.6,
    )

    def ours_stop():
        return simulate(
            car, speed_mph=30.0, heading_deg=0.0, tractive_effort_pct=-100, mu=0.75, dt_s=0.01
        )

    ours_stop()
    t_ours_stop = median_times(ours_stop, 31, 20)
    print(
        _line(
            f"post-crash run, Chevrolet ({run.rest_time_s:.2f} s simulated, {len(run.t_s)} "
            f"samples at dt = 0.01 s)",
            t_one,
            f"  (target <= 0.3 ms: {'met' if t_one[1] <= 3e-4 else 'NOT met'} on CPU time)",
        )
    )
    print(_line("post-crash run, Ford (grass zone)", t_ford))
    print(_line("whole broadside (2 slides + CRASH)", t_whole, "  (target <= 20 ms)"))
    print(_line("30 mph locked stop, masslib", t_ours_stop))
    print(f"({load()})")
    try:
        import pycrash  # noqa: F401
    except ImportError:
        print("pycrash not installed: pip install pycrash to run the side-by-side comparison")
        return
    t_pc = median_times(pycrash_locked_stop, 3)
    m = pycrash_locked_stop().veh.model
    d_pc = float((m.Vx.values * 0.01).sum())
    print(
        f"stopping distance: masslib {ours_stop().distance_ft:.2f} ft, pycrash {d_pc:.2f} ft "
        f"(closed form v^2/(2 mu g) = 40.08 ft)"
    )
    print(
        _line(
            f"30 mph locked stop, pycrash {getattr(pycrash, '__version__', '')} "
            f"(2 s simulated at dt = 0.01 s)",
            t_pc,
        )
    )
    print(
        f"ratio pycrash / masslib: wall {t_pc[0] / t_ours_stop[0]:,.0f}x, "
        f"CPU {t_pc[1] / t_ours_stop[1]:,.0f}x  (target >= 1000x)"
    )


if __name__ == "__main__":
    main()

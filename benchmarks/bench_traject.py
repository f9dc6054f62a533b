"""Benchmark TRAJECT and the broadside chain; compare with pycrash if installed.

Run:  python benchmarks/bench_traject.py      (pycrash optional: pip install pycrash)

Prints medians over repeated runs. The machine is shared and noisy, so the
comparison with pycrash is run in this same process and quoted as a ratio.
Targets (issue 2): one 3-4 s post-crash run at dt = 0.01 s, median <= 5 ms;
the whole broadside (two slides plus CRASH) <= 20 ms; >= 1000x pycrash.
"""

from __future__ import annotations

import contextlib
import io
import statistics
import time
import warnings

from masslib.cases import broadside
from masslib.physics.trajectory import simulate
from masslib.physics.vehicle import Vehicle


def median_time(fn, repeat):
    ts = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        ts.append(time.perf_counter() - t0)
    return statistics.median(ts)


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


def main():
    case = broadside()
    case.simulate(0)  # compile (or load the numba cache) before timing
    t_one = median_time(lambda: case.simulate(0), 200)
    run = case.simulate(0)
    t_ford = median_time(lambda: case.simulate(1), 200)

    def whole():
        a, b = case.simulate(0), case.simulate(1)
        case.crash((a, b))

    t_whole = median_time(whole, 100)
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
    t_ours_stop = median_time(ours_stop, 200)
    print(
        f"post-crash run, Chevrolet ({run.rest_time_s:.2f} s simulated, {len(run.t_s)} steps "
        f"at dt = 0.01 s): median {t_one * 1e3:.3f} ms  (target <= 5 ms)"
    )
    print(f"post-crash run, Ford: median {t_ford * 1e3:.3f} ms")
    print(f"whole broadside (2 slides + CRASH): median {t_whole * 1e3:.3f} ms  (target <= 20 ms)")
    print(f"30 mph locked stop, masslib: median {t_ours_stop * 1e3:.3f} ms")
    try:
        import pycrash  # noqa: F401
    except ImportError:
        print("pycrash not installed: pip install pycrash to run the side-by-side comparison")
        return
    t_pc = median_time(pycrash_locked_stop, 3)
    m = pycrash_locked_stop().veh.model
    d_pc = float((m.Vx.values * 0.01).sum())
    print(
        f"stopping distance: masslib {ours_stop().distance_ft:.2f} ft, pycrash {d_pc:.2f} ft "
        f"(closed form v^2/(2 mu g) = 40.08 ft)"
    )
    print(
        f"30 mph locked stop, pycrash {getattr(pycrash, '__version__', '')}: median "
        f"{t_pc * 1e3:.1f} ms (2 s simulated at dt = 0.01 s)"
    )
    print(f"ratio pycrash / masslib: {t_pc / t_ours_stop:,.0f}x  (target >= 1000x)")


if __name__ == "__main__":
    main()

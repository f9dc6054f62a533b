"""Benchmark: GDU frame rendering for the broadside animation (issue 4).

Target: one frame ≤ 2 ms, so the post-crash animation can be shown at the
integration rate (100 frames per simulated second, dt = 0.01 s) in real time.

Run: ``python benchmarks/bench_gdu.py``.  Prints the figures; not a test.
"""

import time

from masslib.cases.session import broadside_session


def bench(gdu, label, repeat=3):
    n = gdu.playback.n_frames
    best = []
    for _ in range(repeat):
        gdu.frame = 0
        t0 = time.perf_counter()
        for j in range(n):
            gdu.frame = j
            gdu.render()
        best.append((time.perf_counter() - t0) / n)
    per = min(best)
    sim_s = gdu.playback.t_s[-1] - gdu.playback.t_s[0]
    print(
        f"{label:28s} {n:4d} frames  {per * 1e3:6.3f} ms/frame  "
        f"(animation {sim_s:.2f} s simulated, rendered in {per * n:.3f} s; "
        f"{'OK' if per <= 2e-3 else 'TOO SLOW'} vs 2 ms)"
    )
    return per


def main():
    res = broadside_session()
    g = res.workstation.gdu
    g.special("PO")
    figures = {}
    for keys, label in (
        (b"OX1G", "impact fixed, x1, graphic"),
        (b"X4", "impact fixed, x4, graphic"),
        (b"V1X1", "vehicle 1 fixed, x1"),
        (b"V2X2", "vehicle 2 fixed, x2"),
        (b"A", "alphanumeric"),
    ):
        g.keys(keys)
        figures[label] = bench(g, label)
    g.keys(b"GOX1")
    t0 = time.perf_counter()
    for j in range(100):
        g.frame = j
        g.png(zoom=3)
    print(f"{'render + PNG 768x576':28s} {(time.perf_counter() - t0) / 100 * 1e3:6.3f} ms/frame")
    print(
        f"worst mode: {max(figures.values()) * 1e3:.3f} ms/frame "
        f"(budget 10 ms of real time per 0.01 s step)"
    )


if __name__ == "__main__":
    main()

"""Benchmark: a 10,000-sample Monte Carlo study of the broadside (issue 7).  Target <= 2 s.

Forward chain per sample (masslib.studies.uncertainty): re-aim of the
separation state on the chain's surrogate of each car's rest position,
one batch TRAJECT pass of both cars to verify it, further passes only for
the cars that landed more than 0.25 ft from where the re-aim predicted;
vectorised CRASH.  Inputs: masslib.cases.broadside_studies.broadside_inputs()
(assumed allowances: mu per surface, C_mu, weights, headings, rest
positions and headings, cornering stiffness).

``--lesson11`` instead times the study cells of lesson 11 the way the
lesson runs them (cell 6: the chain and eight what-ifs; cell 10: a
2,000-sample study with its tornado), in this fresh process.

Run: ``python benchmarks/bench_uncertainty.py [N | --lesson11]``.  Prints the
figures; not a test.  Wall time on the shared 2-core machine is noisy: the
CPU time and the load average are printed beside it.
"""

import os
import sys
import time

import numpy as np

from masslib.cases.broadside_studies import broadside_chain, broadside_inputs
from masslib.interactive.sensitivity import what_if
from masslib.studies import uncertainty as u


class Clock:
    """Wall and CPU (all threads) time of a block."""

    def __enter__(self):
        self.t0, self.c0 = time.perf_counter(), time.process_time()
        return self

    def __exit__(self, *exc):
        self.wall = time.perf_counter() - self.t0
        self.cpu = time.process_time() - self.c0

    def __str__(self):
        return f"{self.wall:.2f} s wall, {self.cpu:.2f} s CPU"


def load():
    return f"load average {os.getloadavg()[0]:.2f} on {os.cpu_count()} cores"


def lesson11():
    with Clock() as first:
        from masslib.cases import broadside

        case = broadside()
        chain = broadside_chain(case)
        nom = chain.nominal_inputs
        for ch in (
            {},
            {"mu_asphalt": 0.70},
            {"mu_asphalt": 0.80},
            {"mu_grass": 0.40},
            {"mu_grass": 0.50},
            {"c_mu": -0.0004},
            {"heading_1_deg": 91.0},
            {"rest_y_2_ft": nom["rest_y_2_ft"] + 1.0},
        ):
            what_if(chain, **ch)
    with Clock() as study_clock:
        study = u.run_study(chain, broadside_inputs(case), n=2000, seed=11)
    print(f"lesson 11, cell 6 (chain + 8 what-ifs, first numba call in the process): {first}")
    print(f"lesson 11, cell 10 (2,000-sample study + tornado): {study_clock}")
    print(f"  {study.traject_runs} car runs, passes {np.bincount(study.passes)[1:].tolist()}")
    print(f"  ({load()})")
    return 0


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if argv and argv[0] == "--lesson11":
        return lesson11()
    n = int(argv[0]) if argv else 10000
    with Clock() as build:
        chain = broadside_chain()
    u.run_study(chain, broadside_inputs(), n=20, seed=0)  # compile / load the numba cache
    with Clock() as c:
        res = u.run_study(chain, broadside_inputs(), n=n, seed=2026)
    ok = n >= 10000 and c.wall <= 2.0
    print(
        f"uncertainty study: {n} samples (seed 2026) in {c} "
        f"({'OK' if ok else 'check'} vs 10,000 in <= 2 s); chain built once in {build} "
        f"({chain.build_runs} TRAJECT runs)"
    )
    print(
        f"  {res.traject_runs} car runs of batch TRAJECT ({res.traject_runs / n:.2f} per sample; "
        f"2 is the least a verified sample needs) + {n} vectorised CRASH solutions"
    )
    for line in res.lines()[1:]:
        print(line)
    print(
        f"  valid samples {int(res.valid.sum())}/{n}; TRAJECT passes per sample: "
        f"{dict(enumerate(np.bincount(res.passes, minlength=4).tolist()))}"
    )
    top = ", ".join(r[0] for r in res.tornado["rows"][:4])
    print(f"  largest one-at-a-time swings: {top}")
    with Clock() as t:
        u.forward(chain, u.draw(chain, broadside_inputs(), n, 2026), max_passes=1)
    print(f"  one pass alone (re-aim + {2 * n} runs + CRASH): {t}")
    print(f"  ({load()})")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

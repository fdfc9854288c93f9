"""Benchmark of the F.A.S.T. 3.2b friction solvers and the friction table, in one run.

Prints, measured in this run: seconds per sled evaluation (front + rear runner,
``friction.fast.sled_mu``) of the ``reference`` and ``fast`` solvers and their ratio;
the time per runner of the tabulated friction called from numba code (as the simulator
calls it) and from Python; and the largest relative deviation of ``fast`` from
``reference`` in mu over the sample points the reference was timed on.

Usage::

    .venv/bin/python scripts/bench_friction.py [--reference-points N] [--json]

Targets (issue 2): fast <= 1 ms per sled evaluation on one core, >= 5000x faster than
the reference; table <= 2 us per runner.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time

import numpy as np
from numba import njit

from friction import fast
from friction.table import RunnerFrictionTable, table_kernel

#: Sample points (ice temperature [C], speed [m/s]) with the thesis' standard sled,
#: spread over the temperatures and speeds of the listing's loops (p. 201).
SAMPLE = ((-2.0, 31.0), (-10.0, 21.0), (-6.0, 3.5), (-14.0, 41.0), (-22.0, 11.0), (-18.0, 1.0))


@njit(cache=True)
def _table_loop(args, loads, speeds, temp):
    """Sum of the table's forces over many runner evaluations (keeps the loop honest)."""
    total = 0.0
    for i in range(loads.shape[0]):
        p, s = table_kernel(*args, loads[i], speeds[i], temp)
        total += p + s
    return total


def _time_per_call(fn, n: int) -> float:
    fn()  # warm up (compilation, caches)
    t0 = time.perf_counter()
    for _ in range(n):
        fn()
    return (time.perf_counter() - t0) / n


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument(
        "--reference-points",
        type=int,
        default=3,
        help="sample points timed with the reference (seconds each)",
    )
    parser.add_argument("--fast-calls", type=int, default=2000)
    parser.add_argument("--json", action="store_true", help="print the figures as JSON")
    args = parser.parse_args(argv)

    points = SAMPLE[: max(1, min(args.reference_points, len(SAMPLE)))]

    # Reference: one call per point (seconds each). Warm-up first: a full thesis-grid run
    # of a light sled compiles (or loads from cache) the kernel, so no timed call compiles.
    fast.sled_mu(-10.0, 1.0, 50.0, 50.0, solver="reference")
    ref_times, deviations = [], []
    for t_i, v in points:
        t0 = time.perf_counter()
        ref = fast.sled_mu(t_i, v, solver="reference")
        ref_times.append(time.perf_counter() - t0)
        fa = fast.sled_mu(t_i, v, solver="fast")
        deviations.append(fa.mu / ref.mu - 1.0)
    t_ref = float(np.mean(ref_times))

    t_fast = _time_per_call(lambda: fast.sled_mu(-6.0, 26.0, solver="fast"), args.fast_calls)

    table = RunnerFrictionTable.build()
    n = 200_000
    rng = np.random.default_rng(0)
    loads = np.exp(rng.uniform(math.log(300.0), math.log(3000.0), n))
    speeds = rng.uniform(1.0, 45.0, n)
    kargs = table.kernel_args()
    _table_loop(kargs, loads[:10], speeds[:10], -6.0)
    t0 = time.perf_counter()
    _table_loop(kargs, loads, speeds, -6.0)
    t_table_numba = (time.perf_counter() - t0) / n
    t_table_py = _time_per_call(lambda: table.resistance(900.0, 26.0, -6.0), 20_000)
    table_err = table.max_relative_error(n_points=200)

    worst = max(deviations, key=abs)
    figures = {
        "reference_s_per_sled": t_ref,
        "fast_s_per_sled": t_fast,
        "speedup": t_ref / t_fast,
        "table_s_per_runner_numba": t_table_numba,
        "table_s_per_runner_python": t_table_py,
        "max_rel_deviation_fast_vs_reference": worst,
        "reference_points": [list(p) for p in points],
        "deviations": deviations,
        "table_max_rel_error_vs_fast": table_err,
    }
    if args.json:
        print(json.dumps(figures, indent=2))
        return 0
    print(f"reference solver : {t_ref:10.3f} s per sled evaluation (mean of {len(points)} points)")
    print(
        f"fast solver      : {t_fast * 1e6:10.1f} us per sled evaluation ({args.fast_calls} calls)"
    )
    print(f"speed-up         : {t_ref / t_fast:10.0f} x   (targets: >= 5000 x, fast <= 1000 us)")
    print(f"table, numba     : {t_table_numba * 1e9:10.0f} ns per runner   (target <= 2000 ns)")
    print(f"table, Python    : {t_table_py * 1e6:10.2f} us per runner (table.resistance)")
    print("fast vs reference, mu (standard sled):")
    for (t_i, v), dev in zip(points, deviations, strict=True):
        print(f"  T = {t_i:6.1f} C, v = {v:5.1f} m/s : {dev * 100:+.3f} %")
    print(f"largest deviation: {worst * 100:+.3f} %")
    print(
        "table vs fast    : max rel. error plough {plough:.2e}, shear {shear:.2e}, "
        "resistance {resistance:.2e} (200 random points)".format(**table_err)
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())

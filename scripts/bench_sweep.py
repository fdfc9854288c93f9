"""Speedup of a sweep on 2 local workers over 1, measured in one run.

    python scripts/bench_sweep.py [--variant 3.2b] [--solver fast] [--points 200]

The sweep is ``--points`` (default 200) points: 10 ice temperatures (-2..-20 C) times
speeds spread over 2..40 m/s. Each pool is started and warmed up (every worker imports
the model and loads its numba kernels) before timing, so the ratio measures the sweep,
not process start-up; each pool is timed best of ``--repeats``, with one chunk per
worker. Both tables must be identical. Target: >= 1.7x on 2 free cores.
"""

from __future__ import annotations

import argparse
import math
import multiprocessing
import time
from concurrent.futures import ProcessPoolExecutor, wait

from friction.sweep import evaluate_point, run_sweep


def _warm(params: dict) -> None:
    evaluate_point(params)
    time.sleep(0.3)  # keep this worker busy so the next warm-up task goes to another


def spec_for(points: int, variant: str, solver: str | None) -> dict:
    temps = [-2.0 - 2.0 * i for i in range(10)]
    n_speeds = max(1, math.ceil(points / len(temps)))
    speeds = [round(2.0 + 38.0 * i / max(1, n_speeds - 1), 6) for i in range(n_speeds)]
    spec = {"variant": [variant]}
    if solver and variant != "1.5":
        spec["solver"] = [solver]
    spec["ice_temp_c"] = temps
    spec["speed_m_s"] = speeds
    return spec


def timed(spec: dict, workers: int, repeats: int):
    ctx = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(max_workers=workers, mp_context=ctx) as pool:
        first = {k: v[0] for k, v in spec.items()}
        wait([pool.submit(_warm, first) for _ in range(workers)])
        n = math.prod(len(v) for v in spec.values())
        best = math.inf
        for _ in range(repeats):  # best of N: the machine is shared, noise only adds time
            t0 = time.perf_counter()
            # One chunk per worker: the least inter-process traffic for a short sweep.
            table = run_sweep(spec, executor=pool, workers=workers, chunk_size=-(-n // workers))
            best = min(best, time.perf_counter() - t0)
        return best, table


def main(argv=None) -> float:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--variant", default="3.2b")
    parser.add_argument("--solver", default="fast")
    parser.add_argument("--points", type=int, default=200)
    parser.add_argument("--repeats", type=int, default=5, help="best of N timings per pool")
    args = parser.parse_args(argv)
    spec = spec_for(args.points, args.variant, args.solver)
    n = math.prod(len(v) for v in spec.values())
    t1, table1 = timed(spec, 1, args.repeats)
    t2, table2 = timed(spec, 2, args.repeats)
    if not table1.equals(table2):
        raise SystemExit("tables differ between 1 and 2 workers")
    speedup = t1 / t2
    print(f"sweep: {n} points, variant {args.variant}, solver {args.solver}")
    print(f"1 worker : {t1:8.3f} s ({1e3 * t1 / n:.2f} ms/point)")
    print(f"2 workers: {t2:8.3f} s")
    print(f"speedup 2 over 1: {speedup:.2f}x (target >= 1.7x on 2 cores); tables identical")
    return speedup


if __name__ == "__main__":
    main()

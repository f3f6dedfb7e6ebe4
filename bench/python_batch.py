"""The Python module's batch calls against the loop of single calls, per configuration.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_batch.py [M]

2D uam-mid through random poses in general position, 3 times each: the same work as the C++
benchmark solve-evaluate (bench/bench_eval.cpp), whose per-case time it is compared with in
docs/performance.md. Each figure is the fastest of 5 runs (a shared VM only ever slows a run).
"""

import sys
import time

import numpy as np

import uam


def poses(m, rng):
    unit = np.vstack([np.zeros(2), np.eye(2)])
    p0 = unit + 0.3 * rng.standard_normal((m, 3, 2))

    def moved(spread):
        a = np.eye(2) + spread * rng.standard_normal((m, 2, 2))
        return np.einsum("mpk,mjk->mpj", p0, a) + rng.standard_normal((m, 1, 2))

    return np.stack([p0, moved(0.3), moved(0.6)], axis=1)


def fastest(work, runs=5):
    best = float("inf")
    for _ in range(runs):
        start = time.perf_counter()
        work()
        best = min(best, time.perf_counter() - start)
    return best


def main():
    m = int(sys.argv[1]) if len(sys.argv) > 1 else 20000
    batch = poses(m, np.random.default_rng(1))
    times = np.array([0.25, 0.5, 0.75])
    loop_m = min(m, 2000)

    def loop():
        for i in range(loop_m):
            try:
                uam.solve("uam-mid", batch[i]).vertices(times)
            except uam.Error:
                pass

    rows = [
        ("vertices_many, 1 thread", fastest(lambda: uam.vertices_many("uam-mid", batch, times, threads=1)) / m),
        ("vertices_many, all cores", fastest(lambda: uam.vertices_many("uam-mid", batch, times)) / m),
        ("solve_many, all cores", fastest(lambda: uam.solve_many("uam-mid", batch)) / m),
        ("loop of uam.solve + vertices", fastest(loop) / loop_m),
    ]
    print(f"uam {uam.__version__}, {m} 2D uam-mid configurations, 3 times each")
    for name, seconds in rows:
        print(f"{name:32s} {seconds * 1e6:8.2f} us per configuration")


if __name__ == "__main__":
    main()

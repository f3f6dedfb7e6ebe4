"""The Python module's batch calls against the C++ loop and the loop of single calls.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_batch.py [M] [UAM_BENCH]

M 2D uam-mid configurations (default 20000, at most bench/inputs.hpp's kPythonBatchSize; the C++
loop always cycles through all 20000), 3 times each, the same poses as the C++ benchmark python-batch-loop (bench/bench_eval.cpp): the Weyl
sequence of python_batch_poses (bench/inputs.hpp), computed here in the same doubles. The C++
loop is timed by running UAM_BENCH (default build/uam_bench) in this run, so that the ratio
compares the same minutes of this shared VM. Each Python figure is the fastest of 5 runs (a
shared VM only ever slows a run). Prints a table and the target (issue 32): vertices_many on one
thread within 1.5x of the C++ loop.
"""

import json
import pathlib
import subprocess
import sys
import time

import numpy as np

import uam

PHI = 0.6180339887498949
TARGET = 1.5


def weyl(m):
    """v_e = 2 frac(e phi) - 1 for e = 18 i + 1 .. 18 i + 18, one row per configuration i."""
    x = np.arange(1, 18 * m + 1, dtype=np.float64).reshape(m, 18) * PHI
    return 2.0 * (x - np.floor(x)) - 1.0


def poses(m):
    v = weyl(m)
    unit = np.vstack([np.zeros(2), np.eye(2)])
    p0 = unit + 0.3 * v[:, 0:6].reshape(m, 3, 2)

    def moved(base, spread):
        a = np.eye(2) + spread * v[:, base:base + 4].reshape(m, 2, 2)
        return np.einsum("mpk,mjk->mpj", p0, a) + v[:, None, base + 4:base + 6]

    return np.stack([p0, moved(6, 0.3), moved(12, 0.6)], axis=1)


def fastest(work, runs=5):
    best = float("inf")
    for _ in range(runs):
        start = time.perf_counter()
        work()
        best = min(best, time.perf_counter() - start)
    return best


def cpp_loop(binary):
    """Seconds per configuration of python-batch-loop (the fastest of 3 repetitions), and the
    fraction of its configurations with a motion."""
    out = subprocess.run(
        [binary, "--benchmark_filter=^python-batch-loop$", "--benchmark_min_time=0.3",
         "--benchmark_repetitions=3", "--benchmark_format=json"],
        check=True, capture_output=True, text=True).stdout
    runs = [b for b in json.loads(out)["benchmarks"] if b.get("run_type") == "iteration"]
    scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}
    best = min(runs, key=lambda b: b["cpu_time"] * scale[b["time_unit"]])
    return best["cpu_time"] * scale[best["time_unit"]], best["solved"]


def main():
    m = int(sys.argv[1]) if len(sys.argv) > 1 else 20000
    if not 1 <= m <= 20000:
        sys.exit("M must be in 1..20000 (bench/inputs.hpp, kPythonBatchSize)")
    root = pathlib.Path(__file__).resolve().parent.parent
    binary = sys.argv[2] if len(sys.argv) > 2 else str(root / "build" / "uam_bench")
    batch = poses(m)
    times = np.array([0.25, 0.5, 0.75])
    loop_m = min(m, 2000)

    def loop():
        for i in range(loop_m):
            try:
                uam.solve("uam-mid", batch[i]).vertices(times)
            except uam.Error:
                pass

    status, _ = uam.vertices_many("uam-mid", batch, times, threads=1)
    one_thread = fastest(lambda: uam.vertices_many("uam-mid", batch, times, threads=1)) / m
    cpp, cpp_solved = cpp_loop(binary)
    rows = [
        ("C++ loop (python-batch-loop)", cpp),
        ("vertices_many, 1 thread", one_thread),
        ("vertices_many, all cores", fastest(lambda: uam.vertices_many("uam-mid", batch, times)) / m),
        ("solve_many, all cores", fastest(lambda: uam.solve_many("uam-mid", batch)) / m),
        ("loop of uam.solve + vertices", fastest(loop) / loop_m),
    ]
    exists = int(np.count_nonzero(status == 0))
    print(f"uam {uam.__version__}, {m} 2D uam-mid configurations, 3 times each; with a motion: "
          f"{exists / m:.1%} here, {cpp_solved:.1%} of the C++ loop's {20000}")
    for name, seconds in rows:
        print(f"{name:32s} {seconds * 1e6:8.2f} us per configuration")
    ratio = one_thread / cpp
    print(f"vertices_many, 1 thread / C++ loop: {ratio:.2f}x "
          f"(target <= {TARGET}x: {'met' if ratio <= TARGET else 'not met'})")


if __name__ == "__main__":
    main()

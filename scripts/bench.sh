#!/usr/bin/env bash
# Runs the Google Benchmark suites and turns the JSON into the ratio table of
# docs/performance.md. Usage: scripts/bench.sh [MIN_TIME_SECONDS [REPETITIONS]]
# (defaults 0.2 and 3). Repetitions run in random interleaved order and the table takes each
# benchmark's fastest: on a shared VM whose speed drifts by up to 2x from minute to minute, the
# ratios of one pass can compare a fast minute with a slow one.
# Writes results/bench.json and results/performance-table.md (with the Python module's batch
# against the C++ loop, bench/python_batch.py, where the module is built). CI runs it with a tiny minimum
# time only to keep every benchmark compiling and running; timings are never asserted.
set -euo pipefail
cd "$(dirname "$0")/.."
min_time=${1:-0.2}
repetitions=${2:-3}
scripts/build.sh
mkdir -p results
./build/uam_bench --benchmark_min_time="$min_time" --benchmark_repetitions="$repetitions" \
  --benchmark_enable_random_interleaving=true --benchmark_out=results/bench.json.tmp \
  --benchmark_out_format=json
mv results/bench.json.tmp results/bench.json
./build/uam_bench_report results/bench.json > results/performance-table.md.tmp
# The Python module's target (vertices_many within 1.5x of the C++ loop), timed against the
# C++ loop in the same minutes (bench/python_batch.py runs its benchmark itself).
if compgen -G "build/python/uam*.so" >/dev/null; then
  {
    printf '\n## Python (bench/python_batch.py)\n\n```\n'
    PYTHONPATH=build/python /usr/bin/python3 bench/python_batch.py
    printf '```\n'
  } >> results/performance-table.md.tmp
fi
mv results/performance-table.md.tmp results/performance-table.md
cat results/performance-table.md

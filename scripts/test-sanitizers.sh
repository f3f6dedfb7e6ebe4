#!/usr/bin/env bash
# Builds everything with AddressSanitizer + UndefinedBehaviorSanitizer into build-sanitize/
# (scripts/configure-sanitized.sh) and runs every test suite there (but the full default runs
# of the drivers, labelled "long": the small gtest cases drive the same code); any finding
# aborts its test.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/configure-sanitized.sh
cmake --build build-sanitize -j"$(nproc)"
# The sampled suites run on fewer configurations here (testing/seed.hpp: their default counts
# are for statistics, which the plain build's run already gives; here every code path counts).
# Sized so that the sanitized tests take about 10 minutes on 2 cores (docs/building.md); each
# still runs every method, dimension and family it has in the plain run.
UAM_SPLINE_SAMPLES=4 UAM_KEY_TIME_SAMPLES=100 UAM_KEY_TIME_FIT_SAMPLES=30 UAM_PLAIN_READER_LINES=100 \
UAM_PROPERTY_CONFIGURATIONS=1 UAM_HIGH_PRECISION_SAMPLES=30 UAM_VIEWER_REQUESTS=3 UAM_VIEWER_TRIALS=1 \
UAM_COMPARISON_TRIALS=10 UAM_SHARD_STRESS_CONFIGURATIONS=60 UAM_HIGH_PRECISION_REGIME_SAMPLES=8 \
UAM_BRANCH_SAMPLES=20 UAM_BRANCH_KEY_TIME_SAMPLES=1 UAM_BRANCH_CERES_CONFIGURATIONS=8 \
UAM_SPECTRUM_SAMPLES=20 UAM_CROSSCHECK_PER_REGIME=1 UAM_ENGINE_PROBLEMS=12 UAM_ORDER_N_FOUR_POSE_CASES=8 \
UAM_ORDER_N_REST_CASES=10 \
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  LSAN_OPTIONS=suppressions="$PWD/tests/lsan-suppressions.txt" \
  ctest --test-dir build-sanitize --output-on-failure -j"$(nproc)" --label-exclude long

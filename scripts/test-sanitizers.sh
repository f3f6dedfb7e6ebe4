#!/usr/bin/env bash
# Builds everything with AddressSanitizer + UndefinedBehaviorSanitizer into build-asan/ and runs
# every test suite there (but the full default runs of the drivers, labelled "long": the small
# gtest cases drive the same code); any finding aborts its test.
set -euo pipefail
cd "$(dirname "$0")/.."
# -O1 -g1: line tables are all a sanitizer report needs, and the build (which dominates this
# script's time) is lighter than at RelWithDebInfo's -O2 -g.
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
  -DUAM_WERROR=ON -DUAM_SANITIZE=ON -DUAM_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build build-asan -j"$(nproc)"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  LSAN_OPTIONS=suppressions="$PWD/tests/lsan-suppressions.txt" \
  ctest --test-dir build-asan --output-on-failure -j"$(nproc)" --label-exclude long

#!/usr/bin/env bash
# Configures build-sanitize/: every target with AddressSanitizer + UndefinedBehaviorSanitizer,
# warnings as errors, and with clang the libFuzzer targets as well. scripts/test-sanitizers.sh
# and scripts/fuzz.sh both build in it, so CI compiles the instrumented libraries once.
# Usage: scripts/configure-sanitized.sh   (run from anywhere; quiet but for a missing clang)
set -euo pipefail
cd "$(dirname "$0")/.."
cxx=$(command -v clang++-14 || command -v clang++ || true)
options=()
if [ -n "$cxx" ]; then
  options+=(-DCMAKE_CXX_COMPILER="$cxx" -DUAM_BUILD_FUZZERS=ON)
else
  echo "configure-sanitized: no clang++ (scripts/install-deps.sh installs clang-14): g++, no fuzzers" >&2
fi
# -O1: the build dominates the sanitizer and fuzz phases, and -O1 keeps the instrumented code
# fast enough to run (line tables, -g1, are all a report needs: CMakeLists.txt).
# Ninja where installed, as scripts/build.sh (a build-sanitize/ made with make keeps make).
if command -v ninja >/dev/null && ! grep -qs "^CMAKE_GENERATOR:INTERNAL=Unix Makefiles" build-sanitize/CMakeCache.txt; then
  options+=(-G Ninja)
fi
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -DNDEBUG" -DUAM_WERROR=ON -DUAM_SANITIZE=ON \
  -DUAM_BUILD_BENCHMARKS=OFF "${options[@]}" >/dev/null

#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan + UBSan) into build-sanitize/ and runs each for
# SECONDS (default 60) on a scratch copy of its seed corpus (tests/fuzz/corpus/<target>).
# Usage: scripts/fuzz.sh [SECONDS]
# Environment: UAM_FUZZ_SEED and UAM_FUZZ_RUNS make a run reproducible (a fixed seed and number
# of inputs; SECONDS then only caps it), as CI uses it.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
# The sanitized build of scripts/test-sanitizers.sh (nothing to rebuild after it).
command -v clang++-14 >/dev/null || command -v clang++ >/dev/null ||
  { echo "fuzz: libFuzzer needs clang++ (scripts/install-deps.sh installs clang-14)"; exit 1; }
scripts/configure-sanitized.sh
cmake --build build-sanitize -j"$(nproc)" --target eval_line_fuzzer solver_doubles_fuzzer output_writer_fuzzer command_line_fuzzer
for target in eval_line solver_doubles output_writer command_line; do
  work=$(mktemp -d)
  cp tests/fuzz/corpus/$target/* "$work/"
  # The writers touch the file system (~2000 inputs a second) and the command line prints its
  # help and errors: at most a minute of each.
  budget=$seconds
  case "$target" in output_writer | command_line) [ "$budget" -gt 60 ] && budget=60 ;; esac
  echo "fuzz: $target for ${budget}s"
  log="build-sanitize/$target.log"
  status=0
  extra=()
  [ -n "${UAM_FUZZ_SEED:-}" ] && extra+=("-seed=$UAM_FUZZ_SEED")
  [ -n "${UAM_FUZZ_RUNS:-}" ] && extra+=("-runs=$UAM_FUZZ_RUNS")
  ./build-sanitize/tests/fuzz/${target}_fuzzer -max_total_time="$budget" -print_final_stats=1 "${extra[@]}" \
    -rss_limit_mb=4096 -artifact_prefix="build-sanitize/$target-" "$work" >"$log" 2>&1 || status=$?
  grep -E "^(#[0-9]+ +DONE|Done |stat::number_of_executed_units|==[0-9]+==ERROR|SUMMARY|artifact_prefix|Test unit written)" "$log" || true
  rm -rf "$work"
  if [ "$status" -ne 0 ]; then
    echo "fuzz: $target FAILED (exit $status); the log is $log, the input build-sanitize/$target-crash-*"
    tail -n 40 "$log"
    exit 1
  fi
done
echo "fuzz: all targets ran ${seconds}s without a finding"

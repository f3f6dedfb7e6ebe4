#!/usr/bin/env bash
# Configures and builds uam (Release, warnings as errors) into build/: every target, or only the
# named ones (and what they need).
# Usage: scripts/build.sh [TARGET ...] [-DOPTION=VALUE ...]
#   scripts/build.sh uam     the command alone, as scripts/run-default.sh needs it
# Ninja when it is installed (scripts/install-deps.sh installs it): unlike make it compiles a
# library's files while the libraries it links are still being built (docs/building.md); a
# build/ configured earlier with another generator keeps it. ccache is used when it is
# installed (CMakeLists.txt, UAM_CCACHE), never required.
set -euo pipefail
cd "$(dirname "$0")/.."
targets=()
options=()
for arg in "$@"; do
  case "$arg" in
    -D*) options+=("$arg") ;;
    *) targets+=(--target "$arg") ;;
  esac
done
generator=()
if command -v ninja >/dev/null && ! grep -qs "^CMAKE_GENERATOR:INTERNAL=Unix Makefiles" build/CMakeCache.txt; then
  generator=(-G Ninja)
fi
cmake -S . -B build "${generator[@]}" -DCMAKE_BUILD_TYPE=Release -DUAM_WERROR=ON "${options[@]}" >/dev/null
cmake --build build -j"$(nproc)" "${targets[@]}"

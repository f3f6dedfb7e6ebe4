#!/usr/bin/env bash
# The doors are thin: python/ and viewer/ include only the public headers (<uam/...>), their own
# files and third-party headers; eval/ (the `uam eval` contract) none of the solver, comparison,
# reference or experiment internals. Every method then reaches all three by one change to the
# engine (include/uam/engine.hpp). Prints each offending include and fails.
# Usage: tests/check_door_includes.sh SOURCE_DIR
set -euo pipefail
cd "$1"
status=0
for door in python viewer; do
  # A quoted include must name a file of the door itself.
  if grep -nE '^\s*#\s*include\s+"' "$door"/*.cpp "$door"/*.hpp 2>/dev/null |
       grep -vE "#\s*include\s+\"$door/"; then
    echo "check_door_includes: $door/ includes project files other than its own" >&2
    status=1
  fi
done
if grep -nE '^\s*#\s*include\s+"(solver|comparison|reference|experiments|analysis)/' eval/*.cpp eval/*.hpp; then
  echo "check_door_includes: eval/ reaches past the engine" >&2
  status=1
fi
[ "$status" -eq 0 ] && echo "check_door_includes: python/, viewer/ and eval/ go through the public API"
exit "$status"

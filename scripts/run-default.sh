#!/usr/bin/env bash
# Sets up (Debian packages), builds the `uam` command (only what it needs: scripts/test.sh
# builds the tests, benchmarks and Python module), and runs the default experiment into
# results/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh uam
./build/uam experiments --out results

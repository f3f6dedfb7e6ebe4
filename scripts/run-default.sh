#!/usr/bin/env bash
# Sets up (Debian packages), builds, and runs the default experiment into results/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
./build/uam experiments --out results

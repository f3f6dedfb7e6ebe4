#!/usr/bin/env bash
# Installs the Debian packages uam builds against (idempotent, apt only).
# Usage: scripts/install-deps.sh   (as root, or with sudo available)
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  ninja-build        # the build tool (scripts/build.sh): compiles past library boundaries
  libeigen3-dev      # fixed-size linear algebra (solver), MatrixFunctions (reference)
  libboost-dev       # Boost.Odeint (reference ODE integration, header-only)
  libceres-dev       # least-squares reference fit
  libgtest-dev       # tests
  libbenchmark-dev   # bench
  nlohmann-json3-dev # JSON Lines I/O of `uam eval`
  libcli11-dev       # command line of `uam`
  libmpfr-dev libmpfrc++-dev  # high-precision reference (mpreal with Eigen)
  libcairo2-dev      # PNG figures
  pybind11-dev python3-dev python3-numpy  # the Python module (python/)
  python3-pytest python3-matplotlib       # its tests and examples/notebook.py
  clang-14 libclang-rt-14-dev  # libFuzzer targets (scripts/fuzz.sh)
  libcpp-httplib-dev  # `uam view`'s HTTP server (viewer/)
  doxygen             # the API reference of the public headers (docs/api)
  chromium chromium-driver python3-selenium  # the viewer's page tests (tests/browser)
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"

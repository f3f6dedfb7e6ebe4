#!/usr/bin/env bash
# Installs the Debian packages uam builds against (idempotent), and with npm the page-side
# packages its animation tests load (tests/animate/package-lock.json).
# Usage: scripts/install-deps.sh   (as root, or with sudo available)
set -euo pipefail
cd "$(dirname "$0")/.."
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
  libpugixml-dev libtinyobjloader-dev libassimp-dev  # shapes: SVG, OBJ and PLY (shape/)
  libtinygltf-dev     # `uam animate`'s .glb (animate/)
  ffmpeg              # `uam animate`'s .gif and .mp4, and ffprobe for their tests
  nodejs              # npm: the glTF validator and three.js of tests/animate
  blender             # opens the .glb as an animation (tests/animate/blender-probe.py)
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
else
  echo "install-deps: installing ${missing[*]}"
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
# Debian's nodejs comes without npm (NodeSource's has its own, which Debian's npm would
# conflict with): Debian's npm only where there is none.
if ! command -v npm >/dev/null; then
  $SUDO apt-get install -y -qq --no-install-recommends npm
fi
# The page-side packages of the animation tests, as package-lock.json pins them (npm ci: the
# exact versions and hashes; again only when the lock file has changed).
lock=tests/animate/package-lock.json
stamp=tests/animate/node_modules/.uam-lock
if ! cmp -s "$lock" "$stamp" 2>/dev/null; then
  echo "install-deps: npm ci in tests/animate"
  (cd tests/animate && npm ci --no-audit --no-fund --loglevel=error)
  cp "$lock" "$stamp"
fi

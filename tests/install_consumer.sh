#!/usr/bin/env bash
# Installs the build tree into a fresh prefix, then builds examples/ against the installed
# package alone (find_package(uam CONFIG REQUIRED), target uam::uam) and runs it.
# Usage: tests/install_consumer.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1 source=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" >/dev/null
test -f "$work/prefix/include/uam/uam.hpp"
test -x "$work/prefix/bin/uam"
"$work/prefix/bin/uam" --help >/dev/null
# Only the public headers are installed: no solver internals.
public='uam/(uam|engine|measures|eval|shape|version)\.hpp$'
if find "$work/prefix/include" -name '*.hpp' | grep -Ev "$public" | grep -q .; then
  echo "install_consumer: internal headers were installed:" >&2
  find "$work/prefix/include" -name '*.hpp' | grep -Ev "$public" >&2
  exit 1
fi
# The Python module, where it was built, imports from the prefix's dist-packages alone.
module=$(find "$work/prefix" -name 'uam.cpython-*.so' | head -n 1)
if [ -n "$module" ]; then
  test -f "$(dirname "$module")/uam.pyi"  # the type stubs beside it
  python=$(command -v /usr/bin/python3 || command -v python3)
  (cd "$work" && PYTHONPATH="$(dirname "$module")" "$python" -c \
     "import uam; assert uam.__file__.startswith('$work'), uam.__file__; print('python module', uam.__version__)")
fi
# Copied out of the source tree, so that nothing but the prefix can be found.
cp -r "$source/examples" "$work/examples"
cmake -S "$work/examples" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" \
      -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/build" >/dev/null
"$work/build/uam_mid_vertices"
"$work/build/engine_tour"

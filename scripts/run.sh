#!/usr/bin/env bash
# scripts/run.sh — the main job: installs the missing Debian packages (scripts/deps.sh build),
# configures a Release build in build/ with Ninja, builds only the showcase (and the library it
# links), renders the showcase scene headless and prints the path of the PNG.
# Usage: scripts/run.sh [extra cmake configure arguments]
#   BUILD_DIR (default build) chooses the build directory; the image is $BUILD_DIR/showcase.png.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BUILD_DIR:-$root/build}"
export CMAKE_BUILD_PARALLEL_LEVEL="${CMAKE_BUILD_PARALLEL_LEVEL:-2}"

"$root/scripts/deps.sh" build

# A fresh build directory gets Ninja and no tests: the test packages (GoogleTest, Debian's OSMesa)
# are scripts/test.sh's business. An existing build directory keeps its generator and options.
cfg=(-DCMAKE_BUILD_TYPE=Release)
if [ ! -f "$build/CMakeCache.txt" ]; then
  cfg+=(-G Ninja -DGL_COMPAT_BUILD_TESTS=OFF)
fi
cmake -S "$root" -B "$build" "${cfg[@]}" "$@" >/dev/null
cmake --build "$build" --target gl_compat_showcase

png="$build/showcase.png"
"$build/apps/gl_compat_showcase" "$png" >/dev/null
echo "showcase: $png"

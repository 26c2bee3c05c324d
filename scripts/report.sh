#!/usr/bin/env bash
# scripts/report.sh — builds gl_compat and runs the conformance suite with the two second opinions
# (softpipe; llvmpipe with GALLIVM_PERF=no_aos_sampling) beside the gating reference (llvmpipe as
# shipped, against our llvmpipe profile), then prints the path of the HTML report.
# Usage: scripts/report.sh [extra conf_runner arguments, e.g. --only NAME[,NAME]]
#   BUILD_DIR (default build) chooses the build directory; the report lands in $BUILD_DIR/conformance.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BUILD_DIR:-$root/build}"
cmake -S "$root" -B "$build" -G Ninja >/dev/null
cmake --build "$build"
conf="$build/conformance"
status=0
"$conf/conf_runner" \
  --ours "$conf/conf_ours" --ref "$conf/conf_ref" --out "$conf" \
  --ours-env GL_COMPAT_PROFILE=llvmpipe \
  --tolerances "$root/conformance/tolerances.txt" \
  --xfail "$root/conformance/expected_failures.txt" \
  --opinion softpipe:GALLIUM_DRIVER=softpipe \
  --opinion noaos:GALLIVM_PERF=no_aos_sampling \
  --opinion ours-exact:GL_COMPAT_PROFILE=exact \
  "$@" || status=$?
echo "$conf/report.html"
exit "$status"

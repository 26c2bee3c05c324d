#!/usr/bin/env bash
# scripts/test.sh — every test, the way CI runs it (.ci/run):
#   1. scripts/deps.sh test (installs the missing Debian packages, including the reference OSMesa);
#   2. Release build in build/ (Ninja) and its whole CTest suite: unit, conformance (against
#      Debian's OSMesa llvmpipe; with the GLUT demos' frames, conformance/programs/programs.txt),
#      install, headers, bench smoke;
#   3. lean sanitizer build in build-asan/ (ASan + UBSan, RelWithDebInfo: library, unit tests, our
#      conformance side) and its CTest suite: unit, conformance_ours_sanitized, headers.
# Every step runs even if an earlier one failed (a tree whose build failed skips its tests); the
# exit status is non-zero if anything failed, and the last line is the summary.
# Usage: scripts/test.sh [extra cmake configure arguments, given to both builds]
#   CMAKE_BUILD_PARALLEL_LEVEL / CTEST_PARALLEL_LEVEL default to 2 (the CI machine has 2 cores).
set -uo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
export CMAKE_BUILD_PARALLEL_LEVEL="${CMAKE_BUILD_PARALLEL_LEVEL:-2}"
export CTEST_PARALLEL_LEVEL="${CTEST_PARALLEL_LEVEL:-2}"
export CTEST_OUTPUT_ON_FAILURE=1
# Sanitizers: stop at the first report, with a stack; leaks fail the test. User settings win
# (later options override earlier ones).
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:check_initialization_order=1${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
export LSAN_OPTIONS="${LSAN_OPTIONS:-}"

start=$SECONDS
total_passed=0
total_failed=0
summary=()
failed=0
fmt() { printf '%dm%02ds' $(($1 / 60)) $(($1 % 60)); }

# step NAME COMMAND... : runs it, records ok/FAILED and the time.
step() {
  local name=$1 t0=$SECONDS rc=0
  shift
  echo "=== test.sh: $name"
  "$@" || rc=$?
  if ((rc == 0)); then
    summary+=("$name ok ($(fmt $((SECONDS - t0))))")
  else
    summary+=("$name FAILED rc=$rc ($(fmt $((SECONDS - t0))))")
    failed=1
  fi
  return "$rc"
}

# tree NAME DIR CONFIGURE-ARGS... : configure, build, ctest (the ctest count goes in the summary).
tree() {
  local name=$1 dir=$2
  shift 2
  local gen=()
  [ -f "$dir/CMakeCache.txt" ] || gen=(-G Ninja)
  step "$name configure" cmake -S "$root" -B "$dir" "${gen[@]}" "$@" || return
  step "$name build" cmake --build "$dir" || return
  local log="$dir/ctest.log"
  step "$name ctest" bash -c 'ctest --test-dir "$1" --output-on-failure 2>&1 | tee "$2"; exit "${PIPESTATUS[0]}"' \
    _ "$dir" "$log"
  local counts
  counts=$(grep -Eo '[0-9]+% tests passed, [0-9]+ tests? failed out of [0-9]+' "$log" | tail -1)
  [ -n "$counts" ] && summary[-1]+=" [$counts]"
  if [[ $counts =~ ([0-9]+)\ tests?\ failed\ out\ of\ ([0-9]+) ]]; then
    total_failed=$((total_failed + BASH_REMATCH[1]))
    total_passed=$((total_passed + BASH_REMATCH[2] - BASH_REMATCH[1]))
  fi
  local t
  while read -r t; do summary+=("    failed: $t"); done \
    < <(sed -n '/The following tests FAILED:/,/^[^[:space:]]/s/^[[:space:]]\+[0-9]\+ - //p' "$log")
  return 0
}

if step deps "$root/scripts/deps.sh" test; then
  tree release "$root/build" -DCMAKE_BUILD_TYPE=Release -DGL_COMPAT_BUILD_TESTS=ON \
    -DGL_COMPAT_SANITIZE=OFF -DGL_COMPAT_LEAN=OFF "$@"
  tree asan "$root/build-asan" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGL_COMPAT_BUILD_TESTS=ON \
    -DGL_COMPAT_SANITIZE=ON -DGL_COMPAT_LEAN=ON "$@"
fi

echo
for s in "${summary[@]}"; do echo "  $s"; done
if ((failed)); then
  echo "test.sh: FAILED after $(fmt $((SECONDS - start)))"
  # The closing count line, as CI reads it (ctest tests of both builds).
  echo "test.sh: $total_passed passed, $total_failed failed"
  exit 1
fi
echo "test.sh: all passed in $(fmt $((SECONDS - start)))"
echo "test.sh: $total_passed passed, $total_failed failed"

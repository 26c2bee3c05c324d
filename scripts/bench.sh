#!/usr/bin/env bash
# scripts/bench.sh — the documented way to benchmark gl_compat against llvmpipe and softpipe:
# installs what the bench needs, makes a Release build in build/ with Ninja, runs the `bench`
# target (bench/run_bench.py) and prints where the results are.
# Usage: scripts/bench.sh [extra cmake configure arguments]
# Timings are only comparable within one run: the machine's noise moves them all (DESIGN.md).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$root/build"
"$root/scripts/deps.sh" bench
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release "$@"
cmake --build "$build"
cmake --build "$build" --target bench
echo "bench: results in $build/bench/results.md (and results.json)"

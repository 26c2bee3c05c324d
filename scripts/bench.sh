#!/usr/bin/env bash
# scripts/bench.sh — the documented way to benchmark gl_compat against llvmpipe and softpipe, in
# time and in error against each scene's ground truth: installs what the bench needs
# (scripts/deps.sh bench, with python3-matplotlib for the plots), configures a Release build with
# Ninja in $BUILD_DIR (default build/), and runs the `bench` target (bench/run_bench.py), which
# builds only bench_ours, bench_ref and bench_truth, prints progress as it goes and leaves
# results.json, results.md and the PNG plots in $BUILD_DIR/bench/.
# Usage: [BUILD_DIR=dir] scripts/bench.sh [extra cmake configure arguments]
# Extra run_bench.py options go through BENCH_ARGS, e.g. BENCH_ARGS="--scenes plane --no-scaling".
# Timings are only comparable within one run: the machine's noise moves them all (DESIGN.md).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BUILD_DIR:-$root/build}"
bash "$root/scripts/deps.sh" bench
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release "$@"
if [ -n "${BENCH_ARGS:-}" ]; then
  cmake --build "$build" --target bench_ours bench_ref bench_truth
  # shellcheck disable=SC2086
  python3 "$root/bench/run_bench.py" --ours "$build/bench/bench_ours" --ref "$build/bench/bench_ref" \
    --truth "$build/bench/bench_truth" --out "$build/bench/results.json" $BENCH_ARGS
else
  cmake --build "$build" --target bench
fi
echo "bench: results in $build/bench/results.md (and results.json, *.png)"

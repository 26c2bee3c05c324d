#!/bin/sh
# tests/glut/run_dual_test.sh — ctest glut_dual: GlutDemo rendered headless (3 frames, a key and
# a menu choice) by gl_compat and by the same GLUT built against Debian's OSMesa; each frame pair
# is compared by glut_compare_frames, and the two callback logs must be identical.
# Usage: run_dual_test.sh OURS REF COMPARE WORKDIR
set -u
ours=$1 ref=$2 compare=$3 dir=$4
rm -rf "$dir" && mkdir -p "$dir/ours" "$dir/ref" || exit 1
export GL_COMPAT_HEADLESS=3 GL_COMPAT_CLOCK_MS=16 GL_COMPAT_INPUT='1:key:s;2:menu:7;2:special:up;2:mouse:0,down,10,20'
(cd "$dir/ours" && "$ours" > log.txt 2>&1) || { echo "FAIL: ours"; cat "$dir/ours/log.txt"; exit 1; }
(cd "$dir/ref" && "$ref" > log.txt 2>&1) || { echo "FAIL: reference"; cat "$dir/ref/log.txt"; exit 1; }
cmp "$dir/ours/log.txt" "$dir/ref/log.txt" || { echo "FAIL: callback logs differ"; diff "$dir/ours/log.txt" "$dir/ref/log.txt"; exit 1; }
status=0
for f in frame000.png frame001.png frame002.png; do
  "$compare" "$dir/ours/$f" "$dir/ref/$f" || status=1
done
exit $status

#!/bin/sh
# tests/glut/run_window_test.sh — the window test (ctest glut_window, label window).
# Renders GlutDemo headless (GLUT_DEMO_STATIC: one still frame), then runs it in a real window
# under xvfb-run; the program reads its window back with XGetImage after 300 ms and checks that
# no libGL is mapped; the screenshot must equal the headless frame.
# Usage: run_window_test.sh DEMO COMPARE WORKDIR. Exit 77 (skipped) without xvfb-run.
set -u
demo=$1 compare=$2 dir=$3
if ! command -v xvfb-run >/dev/null 2>&1; then
  echo "SKIP: xvfb-run is not installed (scripts/deps.sh test installs xvfb and xauth)"
  exit 77
fi
rm -rf "$dir" && mkdir -p "$dir" && cd "$dir" || exit 1
GLUT_DEMO_STATIC=1 GL_COMPAT_HEADLESS=1 GL_COMPAT_OUTPUT=headless%03d.png "$demo" > headless.log 2>&1 || {
  echo "FAIL: headless run"; cat headless.log; exit 1; }
env -u GL_COMPAT_HEADLESS GLUT_DEMO_STATIC=1 GLUT_DEMO_SCREENSHOT="$dir/window.ppm" \
  xvfb-run -a -s "-screen 0 640x480x24" "$demo" > window.log 2>&1
rc=$?
cat window.log
[ $rc -eq 0 ] || { echo "FAIL: windowed run exited with $rc"; exit 1; }
grep -q screenshot window.log || { echo "FAIL: no screenshot taken"; exit 1; }
"$compare" window.ppm headless000.png

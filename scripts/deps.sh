#!/usr/bin/env bash
# scripts/deps.sh — installs the Debian 12 packages gl_compat needs, only those missing.
# Usage: scripts/deps.sh [build|test|bench|fonts]   (test, bench and fonts include build;
#        fonts: the X11 fonts src/glut/gen_font_data.py reads to regenerate the GLUT bitmap fonts)
set -euo pipefail
need=(cmake ninja-build g++ pkg-config python3 khronos-api libopenimageio-dev libglm-dev
      libhwy-dev)
case "${1:-build}" in
  test|bench) need+=(libgtest-dev libbenchmark-dev libosmesa6-dev libglu1-mesa-dev) ;;
esac
# GLUT on GLFW (src/glut): GLFW for windows; Xvfb, xauth (xvfb-run) and x11-utils (xwd) for the
# window test (tests/glut).
need+=(libglfw3-dev libx11-dev)
case "${1:-build}" in
  test|bench) need+=(xvfb xauth x11-utils) ;;
esac
case "${1:-build}" in
  bench) need+=(python3-matplotlib) ;;
  fonts) need+=(xfonts-base xfonts-75dpi hershey-fonts-data) ;;
esac
missing=()
for p in "${need[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "deps: installing ${missing[*]}" >&2
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}" >/dev/null
fi

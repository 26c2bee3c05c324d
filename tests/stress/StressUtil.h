// tests/stress/StressUtil.h — what the stress tests share beyond tests/unit/GLTestUtil.h: a
// context in a chosen profile with window-coordinate projection, pixel counting, and the exact
// coverage of a triangle given in clip coordinates, in double (2D homogeneous rasterization: the
// same method as bench/Truth.cpp), against which clipped and projected coverage is judged.
#pragma once
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "GLTestUtil.h"

namespace stress {

using Clip = std::array<double, 4>;  // x, y, z, w

// A fresh context, cleared to 0 (colour) and 1 (depth), in `profile`, window-coordinate ortho
// (object x, y = window x, y; z in [-1, 1]), flat shading, no depth test, counters reset.
inline std::unique_ptr<gltest::Context> begin(int w, int h, GLCompatProfile profile) {
  auto ctx = std::make_unique<gltest::Context>(w, h);
  if (!ctx->ok()) return ctx;
  gl_compatSetProfile(profile);
  gltest::windowOrtho(w, h);
  glShadeModel(GL_FLAT);
  glDisable(GL_DEPTH_TEST);
  glClearColor(0, 0, 0, 0);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl_compatResetStats();
  return ctx;
}

inline long long countNonZero(const std::vector<uint32_t>& img) {
  long long n = 0;
  for (uint32_t p : img) n += p != 0;
  return n;
}

// Whether window point (x, y) is covered by the triangle with clip coordinates c[0..2] in a
// w x h viewport: λ = adj(M)·(x, y, 1) with M the homogeneous window coordinates as columns;
// covered where every λ_i has the sign of det M, the point is in front (Σλ_i w_i has that sign
// too) and -1 <= z_ndc <= 1. Degenerate triangles cover nothing.
inline bool covers(const Clip c[3], int w, int h, double x, double y) {
  double X[3], Y[3], W[3];
  for (int i = 0; i < 3; ++i) {
    X[i] = (c[i][0] + c[i][3]) * 0.5 * w;
    Y[i] = (c[i][1] + c[i][3]) * 0.5 * h;
    W[i] = c[i][3];
  }
  const double a[3][3] = {{Y[1] * W[2] - Y[2] * W[1], X[2] * W[1] - X[1] * W[2], X[1] * Y[2] - X[2] * Y[1]},
                          {Y[2] * W[0] - Y[0] * W[2], X[0] * W[2] - X[2] * W[0], X[2] * Y[0] - X[0] * Y[2]},
                          {Y[0] * W[1] - Y[1] * W[0], X[1] * W[0] - X[0] * W[1], X[0] * Y[1] - X[1] * Y[0]}};
  const double det = X[0] * a[0][0] + X[1] * a[1][0] + X[2] * a[2][0];
  if (!(std::fabs(det) > 0)) return false;
  const double sg = det > 0 ? 1 : -1;
  double l[3];
  for (int i = 0; i < 3; ++i) {
    l[i] = sg * (a[i][0] * x + a[i][1] * y + a[i][2]);
    if (l[i] < 0) return false;
  }
  const double ws = l[0] * W[0] + l[1] * W[1] + l[2] * W[2];
  if (!(ws > 0)) return false;
  const double zn = (l[0] * c[0][2] + l[1] * c[1][2] + l[2] * c[2][2]) / ws;
  return zn >= -1 && zn <= 1;
}

// A pixel whose coverage by `covers` changes within ±d of its centre (edges pass within the
// snapping slack): either answer is right there.
inline bool ambiguous(const Clip c[3], int w, int h, int px, int py, double d = 1.0 / 64) {
  const bool centre = covers(c, w, h, px + 0.5, py + 0.5);
  for (int j = -1; j <= 1; ++j)
    for (int i = -1; i <= 1; ++i)
      if (covers(c, w, h, px + 0.5 + i * d, py + 0.5 + j * d) != centre) return true;
  return false;
}

// Pixels of a w x h image whose coverage (non-zero) differs from the exact union of triangles a
// and b; pixels ambiguous for either (an edge within the snapping slack) are skipped.
inline long long unionMismatches(const Clip a[3], const Clip b[3], int w, int h, const std::vector<uint32_t>& img) {
  long long bad = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (ambiguous(a, w, h, x, y) || ambiguous(b, w, h, x, y)) continue;
      const bool want = covers(a, w, h, x + 0.5, y + 0.5) || covers(b, w, h, x + 0.5, y + 0.5);
      bad += want != (img[size_t(y) * size_t(w) + size_t(x)] != 0);
    }
  return bad;
}

// Column-major 4x4 product out = a * b (GL order).
inline void mul(const double a[16], const double b[16], double out[16]) {
  for (int r = 0; r < 4; ++r)
    for (int k = 0; k < 4; ++k) {
      double s = 0;
      for (int j = 0; j < 4; ++j) s += a[j * 4 + r] * b[k * 4 + j];
      out[k * 4 + r] = s;
    }
}
inline Clip apply(const double m[16], double x, double y, double z, double w = 1) {
  Clip o{};
  for (int r = 0; r < 4; ++r) o[size_t(r)] = m[r] * x + m[4 + r] * y + m[8 + r] * z + m[12 + r] * w;
  return o;
}
// glFrustum's matrix (GL 1.5 §2.11.2), in double.
inline void frustum(double l, double r, double b, double t, double n, double f, double m[16]) {
  for (int i = 0; i < 16; ++i) m[i] = 0;
  m[0] = 2 * n / (r - l), m[5] = 2 * n / (t - b), m[8] = (r + l) / (r - l), m[9] = (t + b) / (t - b);
  m[10] = -(f + n) / (f - n), m[11] = -1, m[14] = -2 * f * n / (f - n);
}

}  // namespace stress

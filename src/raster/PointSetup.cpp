// src/raster/PointSetup.cpp — aliased points (/work/briefs/lines_points_findings.md §6.1, 6.2b,
// 6.3), measured pixel-exact on the reference: the square is built on the 1/256 lattice with
// edges on pixel boundaries (legacy rule) or at the snapped real size (sprites), and drawn by
// rasterQuad with constant planes.
#include "raster/PointSetup.h"

#include <cmath>

#include "raster/QuadSetup.h"

namespace gl_compat {
namespace {

inline int iround(float f) { return f >= 0.0f ? int(f + 0.5f) : int(f - 0.5f); }  // util_iround

inline Plane constant(float v) {
  Plane p;
  p.c = v;
  return p;
}

}  // namespace

float pointSizeFor(const PointParams& pp, float d) {
  float s = pp.size;
  if (pp.attenuate) {
    const float q = d * (pp.atten[2] * d + pp.atten[1]) + pp.atten[0];
    s = s * (1.0f / std::sqrt(q));
  }
  // MAX with the minimum, then MIN with the maximum (the reference's order; NaN ends as max).
  s = s > pp.sizeMin ? s : pp.sizeMin;
  s = s < pp.sizeMax ? s : pp.sizeMax;
  return s;
}

void rasterPoint(const RasterState& rs, const PointParams& pp, const WinVertex& v, float size) {
  if (!(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z))) return;
  if (!(std::fabs(v.x) < 1e6f && std::fabs(v.y) < 1e6f)) return;
  if (!(size > 0.0f)) size = 0.0f;
  if (size > 255.0f) size = 255.0f;  // ALIASED_POINT_SIZE_RANGE
  const float yd = rs.key.llvmpipeNumerics ? v.y : float(rs.fb->height) - v.y;
  QuadSetup q;
  int64_t x0, y0, x1, y1;  // corners, y down
  if (!pp.sprite) {
    // Legacy rule: integer size, nearest with halves down; no half-pixel offset, and the −1 is
    // the bottom-left tie rule in y down (findings §6.1).
    const int X = iround(256.0f * v.x), Y = iround(256.0f * yd) - 1;
    int fw = (iround(256.0f * size) + 127) & ~255;
    if (fw < 256) fw = 256;
    const int s = fw >> 8;
    int bx, by;
    if (s == 1) {
      bx = X >> 8;
      by = Y >> 8;
    } else if (s & 1) {
      bx = (X >> 8) - (s - 1) / 2;
      by = (Y >> 8) - (s - 1) / 2;
    } else {
      bx = ((X + 128) >> 8) - s / 2;
      by = ((Y + 128) >> 8) - s / 2;
    }
    // Edges half a pixel outside the covered centres: no ties.
    x0 = int64_t(bx) * 256 - 128;
    y0 = int64_t(by) * 256 - 128;
    x1 = x0 + int64_t(s) * 256;
    y1 = y0 + int64_t(s) * 256;
  } else {
    // Sprites: a square of the real size; covered iff x0 <= 256 px < x1 and y0 < 256 row <= y1,
    // which is the triangle tie rule on these edges (findings §6.2b).
    int fw = iround(256.0f * size);
    if (fw < 256) fw = 256;
    x0 = iround(256.0f * (v.x - 0.5f)) - fw / 2;
    y0 = iround(256.0f * (yd - 0.5f)) - fw / 2;
    x1 = x0 + fw;
    y1 = y0 + fw;
  }
  q.X[0] = x0, q.Y[0] = y0;
  q.X[1] = x1, q.Y[1] = y0;
  q.X[2] = x1, q.Y[2] = y1;
  q.X[3] = x0, q.Y[3] = y1;
  // Constant attributes (the vertex's values, z straight to the depth format).
  const RasterKey& key = rs.key;
  q.perspective = false;
  q.z = constant(v.z);
  for (int c = 0; c < 4; ++c) {
    q.col[c] = constant(v.color[c]);
    q.flat[c] = v.color[c];
  }
  for (int c = 0; c < 3; ++c) {
    q.spec[c] = constant(v.spec[c]);
    q.flatSpec[c] = v.spec[c];
  }
  q.fog = constant(v.fogc);
  for (unsigned m = key.texUnits; m; m &= m - 1) {
    const int u = __builtin_ctz(m);
    if (pp.sprite && ((pp.coordReplace >> u) & 1u)) {
      // s = 0.5 + (px + 0.5 − x)/size, t = 0.5 + (row + 0.5 − yd)/size with the origin upper left,
      // 1 − t lower left (findings §6.2b; the bits of the reference's planes were not measured).
      const float sz = size < 1.0f ? 1.0f : size, inv = 1.0f / sz;
      Plane s, t;
      s.dx = inv;
      s.c = 0.5f + (0.5f - v.x) * inv;
      t.dy = inv;
      t.c = 0.5f + (0.5f - yd) * inv;
      if (pp.lowerLeft) {
        t.dy = -t.dy;
        t.c = 1.0f - t.c;
      }
      q.tex[u][0] = s;
      q.tex[u][1] = t;
      q.tex[u][2] = constant(0.0f);
      q.tex[u][3] = constant(1.0f);
      q.texQ1 |= uint8_t(1u << u);
      continue;
    }
    for (int k = 0; k < 4; ++k) q.tex[u][k] = constant(v.tex[u][k]);
    if (v.tex[u][3] == 1.0f) q.texQ1 |= uint8_t(1u << u);
  }
  rasterQuad(rs, q);
}

}  // namespace gl_compat

// src/raster/PointSetup.cpp — aliased points (/work/briefs/lines_points_findings.md §6.1, 6.2b,
// 6.3), measured pixel-exact on the reference: the square is built on the 1/256 lattice with
// edges on pixel boundaries (legacy rule) or at the snapped real size (sprites), and drawn by
// rasterQuad with constant planes.
#include "raster/PointSetup.h"

#include <algorithm>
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

// One pixel through the fragment pipeline with constant attributes (smooth points and lines).
void pixelQuad(const RasterState& rs, const WinVertex& v, int px, int row, float alpha) {
  QuadSetup q;
  const int64_t x0 = int64_t(px) * 256 - 128, y0 = int64_t(row) * 256 - 128;
  q.X[0] = x0, q.Y[0] = y0;
  q.X[1] = x0 + 256, q.Y[1] = y0;
  q.X[2] = x0 + 256, q.Y[2] = y0 + 256;
  q.X[3] = x0, q.Y[3] = y0 + 256;
  q.z = constant(v.z);
  for (int c = 0; c < 4; ++c) q.col[c] = constant(c == 3 ? alpha : v.color[c]), q.flat[c] = c == 3 ? alpha : v.color[c];
  for (int c = 0; c < 3; ++c) q.spec[c] = constant(v.spec[c]), q.flatSpec[c] = v.spec[c];
  q.fog = constant(v.fogc);
  for (unsigned m = rs.key.texUnits; m; m &= m - 1) {
    const int u = __builtin_ctz(m);
    for (int k = 0; k < 4; ++k) q.tex[u][k] = constant(v.tex[u][k]);
    if (v.tex[u][3] == 1.0f) q.texQ1 |= uint8_t(1u << u);
  }
  rasterQuad(rs, q);
}

namespace {

// GL_POINT_SMOOTH as the reference's aapoint stage draws it (findings §6.2): a square of half
// side r = (size <= 2 ? 1 : size/2) as the triangles (q0,q1,q2), (q0,q2,q3) with the varying
// (s, t) = ±1 at the corners, snapped half to even; a fragment is discarded where s² + t² > 1,
// and inside k = (1 - 1/r)² its alpha is multiplied by (1 - d)/(1 - k). The varying planes are
// llvmpipe's triangle planes (float setup in the order the setup takes the vertices), evaluated
// with fused multiply-adds; each pixel is then drawn on its own with that alpha.
void smoothPoint(const RasterState& rs, const WinVertex& v, float yd, float size) {
  const float r = size <= 2.0f ? 1.0f : 0.5f * size;
  float k = 1.0f / r;
  k = 1.0f - 2.0f * k + k * k;
  const float qx[4] = {v.x - r, v.x + r, v.x + r, v.x - r}, qy[4] = {yd - r, yd - r, yd + r, yd + r};
  const float qs[4] = {-1, 1, 1, -1}, qt[4] = {-1, -1, 1, 1};
  const int H = rs.fb->height;
  static constexpr int kTris[2][3] = {{0, 1, 2}, {0, 2, 3}};
  for (const auto& t : kTris) {
    int64_t X[3], Y[3];
    for (int i = 0; i < 3; ++i) {
      X[i] = int64_t(std::nearbyint((qx[t[i]] - 0.5f) * 256.0f));
      Y[i] = int64_t(H - 1) * 256 - int64_t(std::nearbyint((qy[t[i]] - 0.5f) * 256.0f));  // GL lattice
    }
    const int64_t area = (X[1] - X[0]) * (Y[2] - Y[0]) - (X[2] - X[0]) * (Y[1] - Y[0]);
    if (area == 0) continue;
    const bool ccw = area > 0;
    const int o[3] = {ccw ? t[0] : t[1], ccw ? t[1] : t[0], t[2]};  // the setup's vertex order
    // Float setup (Rasterizer.cpp FloatSetup) on y-down coordinates.
    const float x0c = qx[o[0]] - 0.5f, y0c = qy[o[0]] - 0.5f;
    const float dx01 = qx[o[0]] - qx[o[1]], dy01 = qy[o[0]] - qy[o[1]];
    const float dx20 = qx[o[2]] - qx[o[0]], dy20 = qy[o[2]] - qy[o[0]];
    const float ooa = 1.0f / (dx01 * dy20 - dy01 * dx20);
    const float dx01o = dx01 * ooa, dy01o = dy01 * ooa, dx20o = dx20 * ooa, dy20o = dy20 * ooa;
    auto plane = [&](const float* a) {
      const float d01 = a[o[0]] - a[o[1]], d20 = a[o[2]] - a[o[0]];
      Plane p;
      p.dx = d01 * dy20o - d20 * dy01o;
      p.dy = d20 * dx01o - d01 * dx20o;
      p.c = a[o[0]] - (p.dx * x0c + p.dy * y0c);
      return p;
    };
    const Plane ps = plane(qs), pt = plane(qt);
    // Edges of this triangle (the triangle tie rule), on the GL lattice as rasterTriangle.
    const int ord[3] = {0, ccw ? 1 : 2, ccw ? 2 : 1};
    int64_t A[3], B[3], C[3];
    for (int e = 0; e < 3; ++e) {
      const int a = ord[e], b = ord[(e + 1) % 3];
      const int64_t dx = X[b] - X[a], dy = Y[b] - Y[a];
      const bool inclusive = dy < 0 || (dy == 0 && dx > 0);
      A[e] = -dy * 256, B[e] = dx * 256, C[e] = dy * X[a] - dx * Y[a] + (inclusive ? 0 : -1);
    }
    const int xa = std::max<int>(rs.rect[0], int(std::floor(v.x - r)) - 1), xb = std::min<int>(rs.rect[2], int(std::ceil(v.x + r)) + 1);
    const int ga = std::max<int>(rs.rect[1], H - 1 - int(std::ceil(yd + r)) - 1), gb = std::min<int>(rs.rect[3], H - int(std::floor(yd - r)) + 1);
    for (int gy = ga; gy < gb; ++gy)
      for (int px = xa; px < xb; ++px) {
        bool in = true;
        for (int e = 0; e < 3 && in; ++e) in = A[e] * px + B[e] * gy + C[e] >= 0;
        if (!in) continue;
        const int row = H - 1 - gy;
        const float s = std::fma(ps.dy, float(row), std::fma(ps.dx, float(px), ps.c));
        const float tt = std::fma(pt.dy, float(row), std::fma(pt.dx, float(px), pt.c));
        const float d = s * s + tt * tt;
        if (1.0f < d) continue;  // outside the disc: discarded
        const float cov = (1.0f / (1.0f - k)) * (1.0f - d);
        const float alpha = v.color[3] * ((k >= d) ? cov : 1.0f);
        pixelQuad(rs, v, px, row, alpha > 1.0f ? 1.0f : alpha);
      }
  }
}

}  // namespace

void rasterPoint(const RasterState& rs, const PointParams& pp, const WinVertex& v, float size) {
  if (!(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z))) return;
  if (!(std::fabs(v.x) < 1e6f && std::fabs(v.y) < 1e6f)) return;
  if (pp.smooth) {
    if (!(size > 0.0f)) size = 0.0f;
    if (size > 255.0f) size = 255.0f;
    return smoothPoint(rs, v, rs.key.llvmpipeNumerics ? v.y : float(rs.fb->height) - v.y, size);
  }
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

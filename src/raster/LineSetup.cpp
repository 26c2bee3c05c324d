// src/raster/LineSetup.cpp — aliased lines as llvmpipe's line setup (lp_setup_line) draws them,
// reproduced from the measured rules of /work/briefs/lines_points_findings.md (every pixel of
// thousands of random lines): §1 which pixels (a quad whose ends move by the diamond-exit
// tests), §2 wide lines (the width rounded to an integer, the quad widened along the minor
// axis), §3 attribute planes along the major axis, §4 stipple. Everything is float arithmetic
// in the reference's order on y-down window coordinates; the quad goes to rasterQuad.
#include "raster/LineSetup.h"

#include <algorithm>
#include <cmath>

#include "raster/PointSetup.h"
#include "raster/QuadSetup.h"

namespace gl_compat {
namespace {

// gallium's util_iround on x86-64: (int)(f ± 0.5f) in float, so halves go away from zero
// (findings §0). Lines snap and round their width with it; triangles round half to even.
inline int iround(float f) { return f >= 0.0f ? int(f + 0.5f) : int(f - 0.5f); }
inline int64_t snap(float f) { return iround(f * 256.0f); }
inline float frac(float f) { return f - std::floor(f); }

// Plane of one attribute along the line (findings §3): the value changes along the major axis
// only and is exact at both endpoints' major coordinate.
struct LineGrad {
  float gx, gy, invLen2, x1, y1;
  Plane plane(float a1, float a2) const {
    const float d = a1 - a2;
    Plane p;
    p.dx = d * gx * invLen2;
    p.dy = d * gy * invLen2;
    p.c = a1 - (p.dx * (x1 - 0.5f) + p.dy * (y1 - 0.5f));
    return p;
  }
};

// The window y the setup works in: y down (findings §0). The exact profile's GL y is mirrored.
inline float downY(const RasterState& rs, float y) {
  return rs.key.llvmpipeNumerics ? y : float(rs.fb->height) - y;
}

// GL_LINE_SMOOTH: the draw module's aaline stage (findings §5): a rectangle half a pixel longer
// at each end and hw on each side, as the triangles (q2, q1, q0), (q3, q1, q2) through triangle
// setup (snapped half to even, the setup's vertex order, float planes), with a linear varying
// (u, hw, s, hl) whose coverage cw·cl scales alpha; each covered pixel is drawn on its own.
void smoothLine(const RasterState& rs, const LineParams& lp, const WinVertex& v0, const WinVertex& v1,
                const float* flatColor) {
  const float w = lp.smoothWidth;
  const float hw = w <= 1.0f ? 1.0f : 0.5f * w + 0.5f;
  const float y0 = downY(rs, v0.y), y1 = downY(rs, v1.y);
  const float dx = v1.x - v0.x, dy = y1 - y0;
  const float len = std::sqrt(dx * dx + dy * dy);
  if (!(len > 0.0f)) return;
  const float ca = dx / len, sa = dy / len;
  const float hl = float(0.5 * double(len)) + 0.5f;
  const float tl = 0.5f, tw = hw;
  float qx[4], qy[4];
  qx[0] = v0.x + (-tl * ca - tw * sa), qy[0] = y0 + (-tl * sa + tw * ca);
  qx[1] = v0.x + (-tl * ca - -tw * sa), qy[1] = y0 + (-tl * sa + -tw * ca);
  qx[2] = v1.x + (tl * ca - tw * sa), qy[2] = y1 + (tl * sa + tw * ca);
  qx[3] = v1.x + (tl * ca - -tw * sa), qy[3] = y1 + (tl * sa + -tw * ca);
  const float vu[4] = {-hw, hw, -hw, hw}, vs[4] = {-hl, -hl, hl, hl};
  const WinVertex* src[4] = {&v0, &v0, &v1, &v1};
  const bool smooth = rs.key.smooth;
  const int H = rs.fb->height;
  static constexpr int kTris[2][3] = {{2, 1, 0}, {3, 1, 2}};
  for (const auto& t : kTris) {
    int64_t X[3], Y[3];
    for (int i = 0; i < 3; ++i) {
      X[i] = int64_t(std::nearbyint((qx[t[i]] - 0.5f) * 256.0f));
      Y[i] = int64_t(H - 1) * 256 - int64_t(std::nearbyint((qy[t[i]] - 0.5f) * 256.0f));
    }
    const int64_t area = (X[1] - X[0]) * (Y[2] - Y[0]) - (X[2] - X[0]) * (Y[1] - Y[0]);
    if (area == 0) continue;
    const bool ccw = area > 0;
    const int o[3] = {ccw ? t[0] : t[1], ccw ? t[1] : t[0], t[2]};
    const float x0c = qx[o[0]] - 0.5f, y0c = qy[o[0]] - 0.5f;
    const float dx01 = qx[o[0]] - qx[o[1]], dy01 = qy[o[0]] - qy[o[1]];
    const float dx20 = qx[o[2]] - qx[o[0]], dy20 = qy[o[2]] - qy[o[0]];
    const float ooa = 1.0f / (dx01 * dy20 - dy01 * dx20);
    const float dx01o = dx01 * ooa, dy01o = dy01 * ooa, dx20o = dx20 * ooa, dy20o = dy20 * ooa;
    auto plane = [&](float a0, float a1, float a2) {
      const float d01 = a0 - a1, d20 = a2 - a0;
      Plane p;
      p.dx = d01 * dy20o - d20 * dy01o;
      p.dy = d20 * dx01o - d01 * dx20o;
      p.c = a0 - (p.dx * x0c + p.dy * y0c);
      return p;
    };
    auto attr = [&](auto get) { return plane(get(o[0]), get(o[1]), get(o[2])); };
    const Plane pu = attr([&](int i) { return vu[i]; }), ps = attr([&](int i) { return vs[i]; });
    const Plane pz = attr([&](int i) { return src[i]->z; });
    const Plane pw = attr([&](int i) { return src[i]->oow; });
    Plane pc[4];
    for (int c = 0; c < 4; ++c) pc[c] = attr([&](int i) { return src[i]->color[c] * src[i]->oow; });
    const int ord[3] = {0, ccw ? 1 : 2, ccw ? 2 : 1};
    int64_t A[3], B[3], C[3];
    for (int e = 0; e < 3; ++e) {
      const int a = ord[e], b = ord[(e + 1) % 3];
      const int64_t ddx = X[b] - X[a], ddy = Y[b] - Y[a];
      const bool inclusive = ddy < 0 || (ddy == 0 && ddx > 0);
      A[e] = -ddy * 256, B[e] = ddx * 256, C[e] = ddy * X[a] - ddx * Y[a] + (inclusive ? 0 : -1);
    }
    const int64_t xmin = std::min({X[0], X[1], X[2]}), xmax = std::max({X[0], X[1], X[2]});
    const int64_t ymin = std::min({Y[0], Y[1], Y[2]}), ymax = std::max({Y[0], Y[1], Y[2]});
    const int xa = int(std::max<int64_t>(rs.rect[0], xmin / 256 - 1)), xb = int(std::min<int64_t>(rs.rect[2], xmax / 256 + 2));
    const int ga = int(std::max<int64_t>(rs.rect[1], ymin / 256 - 1)), gb = int(std::min<int64_t>(rs.rect[3], ymax / 256 + 2));
    auto ev = [](const Plane& p, int px, int row) { return std::fma(p.dy, float(row), std::fma(p.dx, float(px), p.c)); };
    auto sat = [](float x) { return x < 0.0f ? 0.0f : x > 1.0f ? 1.0f : x; };
    for (int gy = ga; gy < gb; ++gy)
      for (int px = xa; px < xb; ++px) {
        bool in = true;
        for (int e = 0; e < 3 && in; ++e) in = A[e] * px + B[e] * gy + C[e] >= 0;
        if (!in) continue;
        const int row = H - 1 - gy;
        WinVertex f = v1;
        const float ww = 1.0f / ev(pw, px, row);
        for (int c = 0; c < 4; ++c) f.color[c] = smooth ? ev(pc[c], px, row) * ww : flatColor[c];
        f.z = ev(pz, px, row);
        const float a0 = ev(pu, px, row), a1 = hw, a2 = ev(ps, px, row), a3 = hl;
        const float cw = sat(a1 + -std::fabs(a0));
        const float cl = sat(a3 + -std::fabs(a2)) * std::min(1.0f, (a3 * 2.0f - 1.0f) / a3);
        pixelQuad(rs, f, px, row, f.color[3] * (cw * cl));
      }
  }
}

}  // namespace

void rasterLine(const RasterState& rs, const LineParams& lp, const WinVertex& v1, const WinVertex& v2,
                const float* flatColor, const float* flatSpec) {
  if (!(std::isfinite(v1.x) && std::isfinite(v1.y) && std::isfinite(v1.z) && std::isfinite(v2.x) &&
        std::isfinite(v2.y) && std::isfinite(v2.z)))
    return;
  if (lp.smooth) return smoothLine(rs, lp, v1, v2, flatColor);
  const float x1 = v1.x, y1 = downY(rs, v1.y), x2 = v2.x, y2 = downY(rs, v2.y);
  // Clipping keeps window coordinates within the viewport (at most 2^15 from the origin);
  // anything beyond that did not come through the clipper and is not drawn.
  if (!(std::fabs(x1) < 1e6f && std::fabs(y1) < 1e6f && std::fabs(x2) < 1e6f && std::fabs(y2) < 1e6f)) return;
  const float dx = x1 - x2, dy = y1 - y2;  // first minus second (findings §1.1)
  const float len2 = dx * dx + dy * dy;
  if (len2 == 0.0f) return;
  LineGrad g{0, 0, 1.0f / len2, x1, y1};
  const int64_t fw = int64_t(iround(lp.width < 1.0f ? 1.0f : lp.width)) * 256;
  const float x1d = x1 - std::floor(x1) - 0.5f, y1d0 = y1 - std::floor(y1) - 0.5f;
  float x2d = x2 - std::floor(x2) - 0.5f, y2d = y2 - std::floor(y2) - 0.5f;
  const float y1d = y1d0;
  float xo = 0, yo = 0, xoe = 0, yoe = 0;
  float ax = x1, ay = y1, bx = x2, by = y2;  // rasterized from a to b
  QuadSetup q;
  if (std::fabs(dx) >= std::fabs(dy)) {  // x-major (45° included)
    const float k = dy / dx;
    if (y2d == -0.5f && dy < 0.0f) y2d = 0.5f;
    // Does the segment leave v1's diamond (then v1's pixel is drawn)?
    bool start, end;
    if (std::fabs(x1d) + std::fabs(y1d) < 0.5f) start = true;
    else if ((x1d >= 0) == (-dx >= 0)) start = false;
    else if ((-y1d >= 0) != (dy >= 0)) start = true;
    else {
      const float yi = frac(y1) + x1d * k;
      start = yi < 1.0f && yi > 0.0f;
    }
    // Does it enter v2's diamond (then v2's pixel is not drawn)?
    if (std::fabs(x2d) + std::fabs(y2d) < 0.5f) end = false;
    else if ((x2d >= 0) != (-dx >= 0)) end = false;
    else if ((-y2d >= 0) == (dy >= 0)) end = true;
    else {
      const float yi = frac(y2) + x2d * k;
      end = yi < 1.0f && yi > 0.0f;
    }
    g.gx = dx * (1.0f + k * k);
    g.gy = 0.0f;
    if (dx < 0.0f) {  // v1 left of v2: from v2 to v1
      ax = x2, ay = y2, bx = x1, by = y1;
      if ((x1d <= 0.0f) != start) {
        xoe = -x1d - 0.5f;
        yoe = xoe * k;
      }
      if ((x2d >= 0.0f) != end) {  // >=: measured (the source read has >)
        xo = -x2d - 0.5f;
        yo = xo * k;
      }
    } else {
      if ((x1d > 0.0f) != start) {
        xo = -x1d + 0.5f;
        yo = xo * k;
      }
      if ((x2d <= 0.0f) != end) {
        xoe = -x2d + 0.5f;
        yoe = xoe * k;
      }
    }
    const int64_t X0 = snap(ax + xo - 0.5f), X1 = snap(bx + xoe - 0.5f);
    const int64_t Ya = snap(ay + yo - 0.5f), Yb = snap(by + yoe - 0.5f);
    q.X[0] = X0, q.X[1] = X1, q.X[2] = X1, q.X[3] = X0;
    q.Y[0] = Ya - fw / 2, q.Y[1] = Yb - fw / 2, q.Y[2] = Yb + fw / 2, q.Y[3] = Ya + fw / 2;
  } else {  // y-major
    const float k = dx / dy;
    if (x2d == -0.5f && dx < 0.0f) x2d = 0.5f;
    bool start, end;
    if (std::fabs(x1d) + std::fabs(y1d) < 0.5f) start = true;
    else if ((-y1d >= 0) == (dy >= 0)) start = false;
    else if ((x1d >= 0) != (-dx >= 0)) start = true;
    else {
      const float xi = frac(x1) + y1d * k;
      start = xi < 1.0f && xi > 0.0f;
    }
    if (std::fabs(x2d) + std::fabs(y2d) < 0.5f) end = false;
    else if ((-y2d >= 0) != (dy >= 0)) end = false;
    else if ((x2d >= 0) == (-dx >= 0)) end = true;
    else {
      const float xi = frac(x2) + y2d * k;
      end = xi < 1.0f && xi >= 0.0f;  // <= at 0: measured
    }
    g.gx = 0.0f;
    g.gy = dy * (1.0f + k * k);
    if (dy > 0.0f) {  // v1 below v2 (y down): from v2 to v1
      ax = x2, ay = y2, bx = x1, by = y1;
      if ((y1d >= 0.0f) != start) {
        yoe = -y1d + 0.5f;
        xoe = yoe * k;
      }
      if ((y2d <= 0.0f) != end) {  // <=: measured (the source read has <)
        yo = -y2d + 0.5f;
        xo = yo * k;
      }
    } else {
      if ((y1d < 0.0f) != start) {
        yo = -y1d - 0.5f;
        xo = yo * k;
      }
      if ((y2d >= 0.0f) != end) {
        yoe = -y2d - 0.5f;
        xoe = yoe * k;
      }
    }
    const int64_t Xa = snap(ax + xo - 0.5f), Xb = snap(bx + xoe - 0.5f);
    const int64_t Y0 = snap(ay + yo - 0.5f), Y1 = snap(by + yoe - 0.5f);
    q.X[0] = Xa - fw / 2, q.X[1] = Xb - fw / 2, q.X[2] = Xb + fw / 2, q.X[3] = Xa + fw / 2;
    q.Y[0] = Y0, q.Y[1] = Y1, q.Y[2] = Y1, q.Y[3] = Y0;
  }

  // Attribute planes from the submission order (findings §3); colours, texture coordinates,
  // the secondary colour and the fog coordinate perspective-corrected as for triangles, which
  // with 1/w = 1 at both ends is the affine result bit for bit.
  const RasterKey& key = rs.key;
  const bool colorSum = (key.fragOps & FragOp::kColorSum) != 0, fog = (key.fragOps & FragOp::kFog) != 0;
  const bool interpolates = key.smooth || key.texUnits || fog;
  q.perspective = interpolates && !(v1.oow == 1.0f && v2.oow == 1.0f);
  const bool P = q.perspective;
  auto plane = [&](float a1, float a2) { return P ? g.plane(a1 * v1.oow, a2 * v2.oow) : g.plane(a1, a2); };
  q.z = g.plane(v1.z, v2.z);  // depth is linear in window space
  if (P) q.oow = g.plane(v1.oow, v2.oow);
  if (key.smooth) {
    for (int c = 0; c < 4; ++c) q.col[c] = plane(v1.color[c], v2.color[c]);
    if (colorSum)
      for (int c = 0; c < 3; ++c) q.spec[c] = plane(v1.spec[c], v2.spec[c]);
  } else {
    for (int c = 0; c < 4; ++c) q.flat[c] = flatColor[c];
    if (colorSum && flatSpec)
      for (int c = 0; c < 3; ++c) q.flatSpec[c] = flatSpec[c];
  }
  for (unsigned m = key.texUnits; m; m &= m - 1) {
    const int u = __builtin_ctz(m);
    if (!P && v1.tex[u][3] == 1.0f && v2.tex[u][3] == 1.0f) q.texQ1 |= uint8_t(1u << u);
    for (int k = 0; k < 4; ++k) q.tex[u][k] = plane(v1.tex[u][k], v2.tex[u][k]);
  }
  if (fog) q.fog = plane(v1.fogc, v2.fogc);
  rasterQuad(rs, q);
}

namespace {

// A point of the segment at parameter t, every attribute lerped in float (findings §4).
WinVertex lerpWin(const RasterState& rs, float t, const WinVertex& a, const WinVertex& b) {
  WinVertex d = a;
  auto l = [t](float x, float y) { return x + t * (y - x); };
  d.x = l(a.x, b.x);
  d.y = l(a.y, b.y);
  d.z = l(a.z, b.z);
  d.oow = l(a.oow, b.oow);
  for (int c = 0; c < 4; ++c) d.color[c] = l(a.color[c], b.color[c]);
  for (int c = 0; c < 3; ++c) d.spec[c] = l(a.spec[c], b.spec[c]);
  d.fogc = l(a.fogc, b.fogc);
  for (unsigned m = rs.key.texUnits; m; m &= m - 1) {
    const int u = __builtin_ctz(m);
    for (int k = 0; k < 4; ++k) d.tex[u][k] = l(a.tex[u][k], b.tex[u][k]);
  }
  return d;
}

}  // namespace

void rasterLineStippled(const RasterState& rs, const LineParams& lp, const WinVertex& a, const WinVertex& b,
                        const float* flatColor, const float* flatSpec, bool reset) {
  if (!lp.stipple || !lp.stippleCounter) return rasterLine(rs, lp, a, b, flatColor, flatSpec);
  float& counter = *lp.stippleCounter;
  if (reset) counter = 0.0f;
  // The number of fragments of the line: max(|dx|, |dy|), rounded up (findings §4).
  const float len = std::max(std::fabs(a.x - b.x), std::fabs(a.y - b.y));
  if (!std::isfinite(len) || len > 1e6f) return;
  const int n = int(std::ceil(len));
  const int factor = lp.stippleFactor < 1 ? 1 : lp.stippleFactor;
  auto bit = [&](int i) { return (lp.stipplePattern >> (((int(counter) + i) / factor) & 15)) & 1; };
  auto piece = [&](float t0, float t1) {
    const WinVertex p0 = t0 > 0.0f ? lerpWin(rs, t0, a, b) : a;
    const WinVertex p1 = t1 < 1.0f ? lerpWin(rs, t1, a, b) : b;
    rasterLine(rs, lp, p0, p1, flatColor, flatSpec);  // flat: the segment's provoking colour
  };
  bool on = false;
  int start = 0;
  for (int i = 0; i < n; ++i) {
    const bool v = bit(i) != 0;
    if (v == on) continue;
    if (on) piece(float(start) / len, float(i) / len);
    else start = i;
    on = v;
  }
  if (on && float(start) < len) piece(float(start) / len, 1.0f);
  counter += float(n);  // by ceil(length), not length (measured)
}

}  // namespace gl_compat

// src/state/PixelDraw.cpp — drawPixelSource (state/DrawPixels.h): where a pixel rectangle lands,
// which image pixel each window pixel shows under the pixel zoom, the pixel transfer of each
// kind of group, and the fragments (GL 1.5 §3.6.5, §4.3.3), as the reference does them
// (/work/briefs/pixels_findings.md §3–4, probed bit for bit by pixels_model/):
//  - origin (lroundf(x_r), lroundf(y_r)); the image is the window rectangle x0 = x .. x1 = x +
//    width·zoom_x (float), likewise in y, drawn like a quad: a window pixel is covered when its
//    centre lies in [min, max) after both edges snap to 1/256 pixel, and shows image column
//    floor(((p + 0.5) − x0) / (x1 − x0) · width), clamped (nearest sampling; a negative zoom
//    mirrors) in the exact profile; the llvmpipe profile takes the reference's textured quad
//    (lpQuadMap below), which differs from that only where a centre lies on a boundary;
//  - colour: scale and bias once, then MAP_COLOR (below); the fragments carry the result as
//    their primary colour, the raster z (round-tripped as bitmaps do), the raster texture
//    coordinates and secondary colour, and fog coordinate 0;
//  - depth: z·DEPTH_SCALE + DEPTH_BIAS per fragment (the spec's rule; the reference freezes the
//    first depth draw's values, findings §3.6), the raster colour;
//  - stencil: written directly, through the write mask and the scissor only (§4.3.1 ownership);
//    the llvmpipe profile ignores INDEX_SHIFT/OFFSET and MAP_STENCIL, as the reference does
//    (findings §3.7), the exact profile applies them (§3.6.5).
#include <algorithm>
#include <cmath>
#include <vector>

#include "raster/PixelRect.h"
#include "state/Context.h"
#include "state/DrawPixels.h"

namespace gl_compat {
namespace {

float clampUnit(float v) { return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; }  // NaN -> 0
float unorm8(float v) { return std::nearbyint(clampUnit(v) * 255.0f); }

// An edge at 1/256 pixel, as the reference's rasterizer snaps it (bounded far outside any window).
int64_t snap256(float v) {
  const double d = std::clamp(double(v), -1.0e9, 1.0e9);
  return std::llrint(d * 256.0);
}
int64_t ceilDiv(int64_t a, int64_t b) { return a >= 0 ? (a + b - 1) / b : -((-a) / b); }

// The window pixels [*p0, *p1) of one axis the image covers (clipped to [lo, hi)), and for each
// the image pixel it shows.
void axisMap(int origin, int n, float zoom, int lo, int hi, int* p0, int* p1, std::vector<int>& src) {
  const float e0 = float(origin), e1 = float(origin) + float(n) * zoom;
  const float a = std::min(e0, e1), b = std::max(e0, e1);
  const int64_t first = ceilDiv(snap256(a) - 128, 256), end = ceilDiv(snap256(b) - 128, 256);
  *p0 = int(std::max<int64_t>(first, lo));
  *p1 = int(std::min<int64_t>(end, hi));
  src.clear();
  for (int p = *p0; p < *p1; ++p) {
    const float s = ((float(p) + 0.5f) - e0) / (e1 - e0);
    const float k = std::floor(s * float(n));
    src.push_back(!(k >= 0.0f) ? 0 : k >= float(n - 1) ? n - 1 : int(k));
  }
}

// The llvmpipe profile's image pixel per window pixel (measured on Mesa 22.3.6, 647,773 window
// pixels over 4 framebuffer sizes, 3 image sizes, zooms of both signs from 0.3 to 2.5, every one
// matched). The reference draws the image as a NEAREST-sampled texture on a window-aligned quad
// (GL 1.5 §3.6.5 leaves the choice of image pixel at a zoomed pixel's boundary open), so where a
// pixel centre falls exactly on a boundary the rounding of its pipeline decides:
//  - the corners go to clip space and back: c = v / size · 2 − 1, window = fma(c, ±size/2, size/2)
//    (y downwards, as the reference's buffer);
//  - the quad q0 = (x0, y0), q1 = (x1, y0), q2 = (x1, y1), q3 = (x0, y1) with (s, t) = (0, 0),
//    (1, 0), (1, 1), (0, 1) is split along q1–q3 into A = (q0, q1, q3) and B = (q1, q2, q3); the
//    vertex the setup's plane starts from, and the order of the other two, follow the winding:
//    (q1, q0, q3) and (q2, q1, q3) when the zooms have the same sign, (q3, q0, q1) and
//    (q3, q1, q2) otherwise;
//  - each attribute's plane in float: e = dx01·dy20 − dx20·dy01, dadx = (da01·dy20 − dy01·da20)/e
//    and dady = (da20·dx01 − dx20·da01)/e (as products with 1/e), a0 = a_v0 − (dadx·(x_v0 − ½) +
//    dady·(y_v0 − ½)), evaluated at integer pixel (x, y) as fma(dady, y, fma(dadx, x, a0));
//  - image column floor(s·width), row floor(t·height), clamped (the texture is the image); for
//    glCopyPixels the texture holds the copied rows upside down (t = 1 at y0, row h − 1 − floor);
//  - a pixel centre on the diagonal belongs to the triangle on its +x side (the fill rule's left
//    edge), decided on the vertices snapped to 1/256 pixel.
// On an axis-aligned triangle s's dady and t's dadx are exactly 0 (the differences cancel), so
// each triangle maps columns and rows separately; only the diagonal couples them.
struct LpVertex {
  float x, y, s, t;
};
struct LpPlane {
  float a0, dadx, dady;
};
LpPlane lpPlane(const LpVertex& v0, const LpVertex& v1, const LpVertex& v2, bool t) {
  const float dx01 = v0.x - v1.x, dy01 = v0.y - v1.y, dx20 = v2.x - v0.x, dy20 = v2.y - v0.y;
  const float ooa = 1.0f / (dx01 * dy20 - dx20 * dy01);
  const float a0 = t ? v0.t : v0.s, a1 = t ? v1.t : v1.s, a2 = t ? v2.t : v2.s;
  const float da01 = a0 - a1, da20 = a2 - a0;
  LpPlane p;
  p.dadx = (da01 * dy20 - dy01 * da20) * ooa;
  p.dady = (da20 * dx01 - dx20 * da01) * ooa;
  p.a0 = a0 - (p.dadx * (v0.x - 0.5f) + p.dady * (v0.y - 0.5f));
  return p;
}
int lpTexel(const LpPlane& p, int x, int y, int n) {
  const float a = std::fma(p.dady, float(y), std::fma(p.dadx, float(x), p.a0));
  const float k = std::floor(a * float(n));
  return !(k >= 0.0f) ? 0 : k >= float(n - 1) ? n - 1 : int(k);
}

// Both triangles' column and row maps over pr's rectangle, and which triangle owns a pixel.
struct LpQuad {
  std::vector<int> colA, colB, rowA, rowB;  // per window column / row of the rectangle
  int64_t ex = 0, ey = 0;                   // diagonal q1→q3 edge function, 1/256 px, y down
  __int128 ec = 0;
  bool bPositive = false, tieB = false;
  int fbh = 0;
  bool inB(int x, int yg) const {  // 128-bit: the corners may lie far outside the window
    const __int128 e = __int128(ex) * (int64_t(x) * 256) + __int128(ey) * (int64_t(yg) * 256) + ec;
    return e == 0 ? tieB : (e > 0) == bPositive;
  }
};

void lpQuadMap(int fbw, int fbh, float x0, float x1, float y0, float y1, int w, int h, bool flipT, const PixelRect& pr, LpQuad& m) {
  auto win = [](float v, int size, float sign) {
    const float c = v / float(size) * 2.0f - 1.0f, half = float(size) / 2.0f;
    return std::fma(c, sign * half, half);
  };
  const float wx0 = win(x0, fbw, 1), wx1 = win(x1, fbw, 1), wy0 = win(y0, fbh, -1), wy1 = win(y1, fbh, -1);
  const float tLow = flipT ? 1.0f : 0.0f, tHigh = 1.0f - tLow;
  const LpVertex q0{wx0, wy0, 0, tLow}, q1{wx1, wy0, 1, tLow}, q2{wx1, wy1, 1, tHigh}, q3{wx0, wy1, 0, tHigh};
  const bool same = (x1 > x0) == (y1 > y0);
  const LpVertex* a[3] = {&q1, &q0, &q3};
  const LpVertex* b[3] = {&q2, &q1, &q3};
  if (!same) a[0] = &q3, a[1] = &q0, a[2] = &q1, b[0] = &q3, b[1] = &q1, b[2] = &q2;
  const LpPlane sA = lpPlane(*a[0], *a[1], *a[2], false), tA = lpPlane(*a[0], *a[1], *a[2], true);
  const LpPlane sB = lpPlane(*b[0], *b[1], *b[2], false), tB = lpPlane(*b[0], *b[1], *b[2], true);
  m.fbh = fbh;
  m.colA.clear(), m.colB.clear(), m.rowA.clear(), m.rowB.clear();
  for (int x = pr.x0; x < pr.x1; ++x) {
    m.colA.push_back(lpTexel(sA, x, 0, w));
    m.colB.push_back(lpTexel(sB, x, 0, w));
  }
  for (int y = pr.y0; y < pr.y1; ++y) {
    const int yg = fbh - 1 - y;
    const int ra = lpTexel(tA, 0, yg, h), rb = lpTexel(tB, 0, yg, h);
    m.rowA.push_back(flipT ? h - 1 - ra : ra);
    m.rowB.push_back(flipT ? h - 1 - rb : rb);
  }
  // The diagonal on the snapped vertices: E(p) = (q3 − q1) × (p − q1); B holds q2.
  auto snap = [](float v) { return std::llrint(std::clamp(double(v) - 0.5, -1.0e9, 1.0e9) * 256.0); };
  const int64_t X1 = snap(wx1), Y0 = snap(wy0), X0 = snap(wx0), Y1 = snap(wy1);
  // q1 = (X1, Y0), q3 = (X0, Y1), q2 = (X1, Y1).
  m.ex = -(Y1 - Y0);
  m.ey = X0 - X1;
  m.ec = -(__int128(m.ex) * X1 + __int128(m.ey) * Y0);
  const __int128 e2 = __int128(m.ex) * X1 + __int128(m.ey) * Y1 + m.ec;
  m.bPositive = e2 > 0;
  m.tieB = (m.ex > 0) == m.bPositive;  // dE/dx = ex: B lies on the +x side when they agree
}

// MAP_COLOR's R and G (and, in the exact profile, every component) lookup. llvmpipe: the
// reference's 256-entry unorm8 table, entry t = map[t·size/256], indexed by
// min(floor(clamp(c)·256), 255) (findings §3.5). exact: map[round(clamp(c)·(size − 1))] (§3.6.5).
float mapLookup(const PixelMapTable& m, float v, bool llvmpipe) {
  v = clampUnit(v);
  if (llvmpipe) {
    const int t = std::min(int(std::floor(v * 256.0f)), 255);
    return unorm8(m.v[t * m.size / 256]) / 255.0f;
  }
  const int i = int(std::nearbyint(v * float(m.size - 1)));
  return m.v[std::clamp(i, 0, m.size - 1)];
}

// The colour of image pixel (i, j) after pixel transfer. With MAP_COLOR in the llvmpipe
// profile B and A copy a reference bug (findings §3.5): they are R and G of the image's own
// pixel at (floor(b'·w), floor(a'·h)), clamped, b' and a' after scale and bias; for glCopyPixels
// the row counts from the top (the reference's copy of its y-down framebuffer).
void transferColor(const Context& c, const PixelSource& src, int i, int j, float out[4]) {
  const PixelTransfer& t = c.st.tex.transfer;
  const PixelModeState& pm = c.st.pixelMode;
  const bool lp = c.rasterState.key.llvmpipeNumerics;
  float in[4];
  src.color(i, j, in);
  for (int k = 0; k < 4; ++k) out[k] = in[k] * t.scale[k] + t.bias[k];
  if (!pm.mapColor) return;
  const float b = out[2], a = out[3];
  for (int k = 0; k < (lp ? 2 : 4); ++k) out[k] = mapLookup(c.st.pixelMaps.maps[kMapRtoR + k], out[k], lp);
  if (lp) {
    const float fi = std::floor(b * float(src.w)), fj = std::floor(a * float(src.h));
    const int si = !(fi >= 0.0f) ? 0 : fi >= float(src.w - 1) ? src.w - 1 : int(fi);
    int sj = !(fj >= 0.0f) ? 0 : fj >= float(src.h - 1) ? src.h - 1 : int(fj);
    if (src.rowsFlipped) sj = src.h - 1 - sj;  // glCopyPixels' image (probed: A = 1 − G there)
    float raw[4];
    src.color(si, sj, raw);
    out[2] = raw[0];
    out[3] = raw[1];
  }
}

// A colour index after INDEX_SHIFT/OFFSET (§3.6.5 "Arithmetic on Indices").
int64_t shiftIndex(const PixelModeState& pm, int64_t v) {
  const int s = pm.indexShift;
  if (s > 0) v = s >= 62 ? 0 : int64_t(uint64_t(v) << s);
  else if (s < 0) v = s <= -63 ? (v < 0 ? -1 : 0) : v >> -s;
  return v + pm.indexOffset;
}
// Entry of a power-of-two index map (§3.6.5: the index is masked to the map's size).
float indexMap(const PixelMapTable& m, int64_t v) { return m.v[size_t(v) & size_t(m.size - 1)]; }

}  // namespace

void drawPixelSource(Context& c, const PixelSource& src) {
  if (src.w <= 0 || src.h <= 0) return;
  c.validate();
  const RasterState& rs = c.rasterState;
  const RasterPosState& r = c.rasterPos;
  const PixelModeState& pm = c.st.pixelMode;
  auto origin = [](float v) { return int(std::clamp<long long>(std::llround(std::clamp(v, -1.0e9f, 1.0e9f)), -1000000000LL, 1000000000LL)); };
  const int xw = origin(r.position[0]), yw = origin(r.position[1]);
  PixelRect pr;
  std::vector<int> cols, rows;
  axisMap(xw, src.w, pm.zoomX, rs.rect[0], rs.rect[2], &pr.x0, &pr.x1, cols);
  axisMap(yw, src.h, pm.zoomY, rs.rect[1], rs.rect[3], &pr.y0, &pr.y1, rows);
  if (pr.x0 >= pr.x1 || pr.y0 >= pr.y1) return;
  ++c.stats.draws;
  // llvmpipe profile, colour and depth images: the reference's textured quad decides which image
  // pixel a centre on a zoomed pixel's boundary shows (lpQuadMap above). Each triangle's maps
  // are separable; where they disagree, the image pixel is chosen per window pixel (pixIndex).
  // Stencil images keep the spec's rule: the reference writes them without the quad.
  std::vector<uint32_t> pixIndex;
  LpQuad lq;
  bool perPixel = false;
  if (rs.key.llvmpipeNumerics && src.kind != PixelKind::Stencil) {
    lpQuadMap(c.fb.width, c.fb.height, float(xw), float(xw) + float(src.w) * pm.zoomX, float(yw),
              float(yw) + float(src.h) * pm.zoomY, src.w, src.h, src.rowsFlipped, pr, lq);
    perPixel = lq.colA != lq.colB || lq.rowA != lq.rowB;
    cols = lq.colA;
    rows = lq.rowA;
    if (perPixel) {  // the sub-image below must hold both triangles' pixels
      cols.insert(cols.end(), lq.colB.begin(), lq.colB.end());
      rows.insert(rows.end(), lq.rowB.begin(), lq.rowB.end());
    }
  }
  // The image pixels the window shows: a sub-image, read once (so glCopyPixels reads its whole
  // source before it writes: overlap behaves as a copy, findings §4).
  const auto [cmin, cmax] = std::minmax_element(cols.begin(), cols.end());
  const auto [rmin, rmax] = std::minmax_element(rows.begin(), rows.end());
  const int i0 = *cmin, j0 = *rmin, sw = *cmax - i0 + 1, sh = *rmax - j0 + 1;
  for (int& v : cols) v -= i0;
  for (int& v : rows) v -= j0;
  const size_t count = size_t(sw) * size_t(sh);
  const bool lp = rs.key.llvmpipeNumerics;
  Framebuffer& fb = c.fb;

  if (src.kind == PixelKind::Stencil) {
    if (fb.stencil.empty()) return;
    std::vector<uint8_t> sv(count);
    for (int j = 0; j < sh; ++j)
      for (int i = 0; i < sw; ++i) {
        int64_t v = src.index(i0 + i, j0 + j);
        if (!lp) {  // §3.6.5; the reference skips both (findings §3.7)
          v = shiftIndex(pm, v);
          if (pm.mapStencil) v = int64_t(indexMap(c.st.pixelMaps.maps[kMapStoS], v));
        }
        sv[size_t(j) * size_t(sw) + size_t(i)] = uint8_t(uint64_t(v) & 0xffu);
      }
    const unsigned wm = c.st.stencil.writeMask & 0xffu;
    for (int y = pr.y0; y < pr.y1; ++y)
      for (int x = pr.x0; x < pr.x1; ++x) {
        uint8_t& d = fb.stencil[size_t(y) * size_t(fb.width) + size_t(x)];
        const unsigned v = sv[size_t(rows[size_t(y - pr.y0)]) * size_t(sw) + size_t(cols[size_t(x - pr.x0)])];
        d = uint8_t((d & ~wm) | (v & wm));
      }
    return;
  }

  std::vector<float> rgba, depth;
  if (src.kind == PixelKind::Depth) {
    const PixelTransfer& t = c.st.tex.transfer;
    depth.resize(count);
    for (int j = 0; j < sh; ++j)
      for (int i = 0; i < sw; ++i)
        depth[size_t(j) * size_t(sw) + size_t(i)] = src.depth(i0 + i, j0 + j) * t.depthScale + t.depthBias;
    pr.depth = depth.data();
  } else {
    rgba.resize(count * 4);
    for (int j = 0; j < sh; ++j)
      for (int i = 0; i < sw; ++i) {
        float* o = &rgba[(size_t(j) * size_t(sw) + size_t(i)) * 4];
        if (src.kind == PixelKind::Color) {
          transferColor(c, src, i0 + i, j0 + j, o);
        } else {  // colour indices to RGBA through I_TO_R/G/B/A (§3.6.5 "Index Lookup")
          const int64_t v = shiftIndex(pm, src.index(i0 + i, j0 + j));
          for (int k = 0; k < 4; ++k) o[k] = indexMap(c.st.pixelMaps.maps[kMapItoR + k], v);
        }
      }
    pr.rgba = rgba.data();
  }
  pr.srcCol = cols.data();
  pr.srcRow = rows.data();
  pr.imageWidth = sw;
  if (perPixel) {
    const int rw = pr.x1 - pr.x0, rh = pr.y1 - pr.y0;
    pixIndex.resize(size_t(rw) * size_t(rh));
    for (int y = pr.y0; y < pr.y1; ++y)
      for (int x = pr.x0; x < pr.x1; ++x) {
        const int i = x - pr.x0, j = y - pr.y0;
        const bool b = lq.inB(x, lq.fbh - 1 - y);
        const int col = (b ? lq.colB[size_t(i)] : lq.colA[size_t(i)]) - i0;
        const int row = (b ? lq.rowB[size_t(j)] : lq.rowA[size_t(j)]) - j0;
        pixIndex[size_t(j) * size_t(rw) + size_t(i)] = uint32_t(row) * uint32_t(sw) + uint32_t(col);
      }
    pr.srcIndex = pixIndex.data();
  }
  for (int k = 0; k < 4; ++k) pr.color[k] = clampUnit(r.color[k]);
  for (int k = 0; k < 3; ++k) pr.spec[k] = clampUnit(r.secondaryColor[k]);
  for (int u = 0; u < 8; ++u)
    for (int k = 0; k < 4; ++k) pr.tex[u][k] = r.texCoord[u][k];
  // The raster z as the reference's pipeline returns it (as glBitmap's, findings §2.4).
  pr.z = (r.position[2] * 2.0f - 1.0f) * 0.5f + 0.5f;
  pr.fogCoord = 0.0f;
  shadePixelRect(rs, pr);
}

}  // namespace gl_compat

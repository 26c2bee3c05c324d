// src/state/PixelDraw.cpp — drawPixelSource (state/DrawPixels.h): where a pixel rectangle lands,
// which image pixel each window pixel shows under the pixel zoom, the pixel transfer of each
// kind of group, and the fragments (GL 1.5 §3.6.5, §4.3.3), as the reference does them
// (/work/briefs/pixels_findings.md §3–4, probed bit for bit by pixels_model/):
//  - origin (lroundf(x_r), lroundf(y_r)); the image is the window rectangle x0 = x .. x1 = x +
//    width·zoom_x (float), likewise in y, drawn like a quad: a window pixel is covered when its
//    centre lies in [min, max) after both edges snap to 1/256 pixel, and shows image column
//    floor(((p + 0.5) − x0) / (x1 − x0) · width), clamped (nearest sampling; a negative zoom
//    mirrors). Exact ties of that formula are where llvmpipe's own interpolation may pick the
//    neighbour (findings §3.3: not settled);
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

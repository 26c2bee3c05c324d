// src/raster/PixelRect.cpp — shades PixelRect fragments (raster/PixelRect.h) with the generic
// quad pipeline of raster/FragmentPipeline.h. The pipeline takes a quad's colour from a Setup,
// flat or as planes; a plane cannot hold four arbitrary values, so each quad is shaded in as
// many calls as it has distinct (colour, z) pairs, each call flat with its lanes' colour and a
// constant z plane (dx = dy = 0, which both profiles' plane evaluations return exactly). Texture
// coordinates, secondary colour and fog coordinate are constant planes too: the reference draws
// pixel rectangles as a quad whose other attributes are the raster position's (GL 1.5 §3.6.5;
// /work/briefs/pixels_findings.md §3.4). Everything else — key, uniforms, samplers — is the
// draw's RasterState, so every fragment stage applies as for a triangle.
#include "raster/PixelRect.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "raster/FragmentPipeline.h"

namespace gl_compat {

void shadePixelRect(const RasterState& rs, const PixelRect& r) {
  finishRaster(rs);  // triangles still kept by the binner are older than these fragments
  Framebuffer& fb = *rs.fb;
  const int x0 = std::max(r.x0, rs.rect[0]), x1 = std::min(r.x1, rs.rect[2]);
  const int y0 = std::max(r.y0, rs.rect[1]), y1 = std::min(r.y1, rs.rect[3]);
  if (x0 >= x1 || y0 >= y1) return;

  RasterKey key = rs.key;
  key.smooth = false;       // the colour is given per fragment
  key.perspective = false;  // nothing is interpolated
  Setup s{};
  s.x0 = x0, s.y0 = y0, s.x1 = x1, s.y1 = y1;
  s.fragU = &rs.frag;
  s.texU = &rs.tex;
  s.yFlip = fb.height - 1;
  s.z = Plane{r.z, 0, 0};
  s.oow = Plane{1, 0, 0};
  for (int c = 0; c < 3; ++c) s.flatSpec[c] = r.spec[c];
  s.fog = Plane{r.fogCoord, 0, 0};
  for (unsigned m = key.texUnits; m; m &= m - 1) {
    const int u = __builtin_ctz(m);
    for (int k = 0; k < 4; ++k) s.tex[u][k] = Plane{r.tex[u][k], 0, 0};
    if (r.tex[u][3] == 1.0f) s.texQ1 |= uint8_t(1u << u);
  }
  for (int c = 0; c < 4; ++c) s.flat[c] = r.color[c];

  LocalStats st;
  // Nothing between the colour and its store (no texture, fragment stage, depth test or mask):
  // the pipeline would only convert and write, so do that directly — the same bits as
  // lanes::packUnorm8 (round half to even of clamp01(v)·255, NaN → 0). Photos take this path.
  if (key.texUnits == 0 && key.fragOps == 0 && key.depthFunc == DepthFunc::Off && key.colorWrite == 0xF) {
    auto unorm8 = [](float v) { return uint32_t(std::nearbyint(fragment::clamp01f(v) * 255.0f)); };
    auto pack = [&](const float* c) { return unorm8(c[0]) | unorm8(c[1]) << 8 | unorm8(c[2]) << 16 | unorm8(c[3]) << 24; };
    const uint32_t flat = pack(r.color);
    for (int y = y0; y < y1; ++y) {
      uint32_t* row = fb.color.data() + size_t(y) * size_t(fb.width);
      if (r.srcIndex) {
        const uint32_t* idx = r.srcIndex + size_t(y - r.y0) * size_t(r.x1 - r.x0);
        for (int x = x0; x < x1; ++x) row[x] = r.rgba ? pack(r.rgba + 4 * size_t(idx[x - r.x0])) : flat;
        continue;
      }
      const size_t srcRow = size_t(r.srcRow[y - r.y0]) * size_t(r.imageWidth);
      for (int x = x0; x < x1; ++x)
        row[x] = r.rgba ? pack(r.rgba + 4 * (srcRow + size_t(r.srcCol[x - r.x0]))) : flat;
    }
    const uint64_t n = uint64_t(x1 - x0) * uint64_t(y1 - y0);
    st.fragments = st.written = st.samplesPassed = n;
    st.addTo(*rs.stats);
    rs.totals.fragments += n;
    rs.totals.written += n;
    rs.totals.samplesPassed += n;
    return;
  }
  const fragment::DynamicKey dk{key};
  for (int qy = y0 & ~1; qy < y1; qy += 2) {
    for (int qx = x0 & ~1; qx < x1; qx += 2) {
      unsigned live = 0;
      const float* col[4] = {r.color, r.color, r.color, r.color};
      float z[4] = {r.z, r.z, r.z, r.z};
      for (int i = 0; i < 4; ++i) {
        const int px = qx + (i & 1), py = qy + (i >> 1);
        if (px < x0 || px >= x1 || py < y0 || py >= y1) continue;
        live |= 1u << i;
        const size_t at = r.srcIndex ? size_t(r.srcIndex[size_t(py - r.y0) * size_t(r.x1 - r.x0) + size_t(px - r.x0)])
                                     : size_t(r.srcRow[py - r.y0]) * size_t(r.imageWidth) + size_t(r.srcCol[px - r.x0]);
        if (r.rgba) col[i] = r.rgba + 4 * at;
        if (r.depth) z[i] = r.depth[at];
      }
      // One call per distinct (colour, z) among the live lanes.
      while (live) {
        const int l = __builtin_ctz(live);
        unsigned same = 0;
        for (int i = l; i < 4; ++i)
          if ((live >> i) & 1u && (col[i] == col[l] || std::memcmp(col[i], col[l], 16) == 0) &&
              std::memcmp(&z[i], &z[l], 4) == 0)
            same |= 1u << i;
        for (int c = 0; c < 4; ++c) s.flat[c] = col[l][c];
        s.z.c = z[l];
        fragment::shadeQuad(dk, s, fb, qx, qy, same, st);
        live &= ~same;
      }
    }
  }
  st.addTo(*rs.stats);
  st.addToTotals(rs.totals);
}

}  // namespace gl_compat

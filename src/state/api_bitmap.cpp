// src/state/api_bitmap.cpp — glBitmap (GL 1.5 §3.7). Each 1 bit of the bitmap is a fragment at
// window pixel (x0 + i, y0 + j), x0 = floor((x_r + 0.0001) − x_orig), as the reference places
// it (probed: 2,000 frames, 4,980 calls, every pixel; /work/briefs/pixels_findings.md §2). The
// fragments take the raster colour (clamped), the raster z as the reference round-trips it
// (((z·2 − 1)·0.5 + 0.5), in float), the raster texture coordinates for the whole bitmap and fog
// coordinate 0, and then pass through the whole fragment pipeline: each run of 1 bits in a row is
// drawn as two window-space triangles covering exactly its pixels (their edges lie on pixel
// boundaries, so every fill rule takes the same pixels). Pixel zoom does not apply. The raster
// position then moves by (xmove, ymove) — only when it is valid.
#include <algorithm>
#include <cmath>

#include "state/Context.h"
#include "state/SelectFeedback.h"

using namespace gl_compat;

namespace {

// Bit (i, j) of a GL_BITMAP image under the unpack modes (§3.6.4 for bitmaps): rows of
// ceil(l / 8) bytes aligned to UNPACK_ALIGNMENT, SKIP_ROWS/SKIP_PIXELS, MSB first unless
// UNPACK_LSB_FIRST; the first row in memory is the bottom one.
bool bitAt(const GLubyte* data, int width, const PixelStoreModes& u, int i, int j) {
  const size_t l = size_t(u.rowLength > 0 ? u.rowLength : width);
  const size_t a = size_t(u.alignment);
  const size_t stride = ((l + 7) / 8 + a - 1) / a * a;
  const size_t bit = size_t(u.skipPixels) + size_t(i);
  const GLubyte b = data[(size_t(u.skipRows) + size_t(j)) * stride + (bit >> 3)];
  return u.lsbFirst ? (b >> (bit & 7)) & 1 : (b >> (7 - (bit & 7))) & 1;
}

float clamp01(float v) { return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; }

void drawBitmap(Context& c, int width, int height, float xorig, float yorig, const GLubyte* bits) {
  const RasterPosState& r = c.rasterPos;
  const int x0 = int(std::floor((r.position[0] + 0.0001f) - xorig));
  const int y0 = int(std::floor((r.position[1] + 0.0001f) - yorig));
  // Nothing of the bitmap can reach the framebuffer: skip the draw (no fragments, as the rows
  // outside are dropped anyway).
  if (x0 >= c.fb.width || y0 >= c.fb.height || (long long)x0 + width <= 0 || (long long)y0 + height <= 0) return;
  c.validate();
  RasterState& rs = c.rasterState;
  currentTriangleHook(&rs.hook, &rs.hookUser);
  const bool cullFront = rs.cullFront, cullBack = rs.cullBack, fillOffset = rs.fillOffset;
  const bool polygonStipple = rs.polygonStipple;
  // A bitmap is not a polygon: never culled, offset or polygon-stippled (§3.5, §3.7).
  rs.cullFront = rs.cullBack = false;
  rs.fillOffset = false;
  rs.polygonStipple = false;
  WinVertex v{};
  v.z = ((r.position[2] * 2.0f - 1.0f) * 0.5f + 0.5f);
  v.oow = 1.0f;
  for (int k = 0; k < 4; ++k) v.color[k] = clamp01(r.color[k]);
  for (int k = 0; k < 3; ++k) v.spec[k] = clamp01(r.secondaryColor[k]);
  for (int u = 0; u < 8; ++u)
    for (int k = 0; k < 4; ++k) v.tex[u][k] = r.texCoord[u][k];
  v.fogc = 0.0f;
  const bool yDown = rs.key.llvmpipeNumerics;
  const float H = float(c.fb.height);
  auto corner = [&](float x, float y) {
    WinVertex w = v;
    w.x = x;
    w.y = yDown ? H - y : y;
    return w;
  };
  const PixelStoreModes& u = c.st.unpack;
  // Rows and columns outside the framebuffer are never drawn; keep the loop inside it.
  const int j0 = std::max(0, -y0), j1 = std::min(height, c.fb.height - y0);
  const int i0 = std::max(0, -x0), i1 = std::min(width, c.fb.width - x0);
  for (int j = j0; j < j1; ++j) {
    for (int i = i0; i < i1;) {
      if (!bitAt(bits, width, u, i, j)) {
        ++i;
        continue;
      }
      int e = i + 1;
      while (e < i1 && bitAt(bits, width, u, e, j)) ++e;
      const float xa = float(x0 + i), xb = float(x0 + e), ya = float(y0 + j), yb = float(y0 + j + 1);
      const WinVertex a = corner(xa, ya), b = corner(xb, ya), cc = corner(xb, yb), d = corner(xa, yb);
      rasterTriangle(rs, a, b, cc, v.color, v.spec);
      rasterTriangle(rs, a, cc, d, v.color, v.spec);
      i = e;
    }
  }
  finishRaster(rs);
  rs.cullFront = cullFront;
  rs.cullBack = cullBack;
  rs.fillOffset = fillOffset;
  rs.polygonStipple = polygonStipple;
  ++c.stats.draws;
}

}  // namespace

extern "C" {

GLAPI void GLAPIENTRY glBitmap(GLsizei width, GLsizei height, GLfloat xorig, GLfloat yorig, GLfloat xmove,
                               GLfloat ymove, const GLubyte* bitmap) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  if (width < 0 || height < 0) return ctx->recordError(GL_INVALID_VALUE);
  RasterPosState& r = ctx->rasterPos;
  if (!r.valid) return;  // nothing drawn, and the position does not move
  // Feedback mode reports the bitmap as a token and the raster position; selection mode draws
  // nothing and records no hit (§5.2-5.3, as the reference); both still move the position.
  if (ctx->renderMode == GL_FEEDBACK) selectFeedbackOf(*ctx).rasterPosToken(GL_BITMAP_TOKEN, r);
  else if (ctx->renderMode == GL_RENDER && bitmap && width > 0 && height > 0)
    drawBitmap(*ctx, width, height, xorig, yorig, bitmap);
  r.position[0] += xmove;
  r.position[1] += ymove;
}

}  // extern "C"

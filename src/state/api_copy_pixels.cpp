// src/state/api_copy_pixels.cpp — glCopyPixels (GL 1.5 §4.3.3): the rectangle at (x, y) of the
// framebuffer is read as an image and drawn at the raster position exactly as glDrawPixels draws
// one (state/PixelDraw.cpp): COLOR as RGBA unorm8 (c/255) through scale, bias and MAP_COLOR,
// DEPTH through DEPTH_SCALE/BIAS and the depth test with the raster colour, STENCIL written
// through the write mask. The reference behaves as if the whole source were read before any
// pixel is written (findings §4: heavy overlaps copy exactly); drawPixelSource reads the source
// pixels it needs into a sub-image before drawing, which gives that. Source pixels outside the
// framebuffer are undefined (§4.3.2): they read as 0 here. The llvmpipe profile converts copied
// z24 depth as the reference does (FramebufferPixels::depth).
#include <algorithm>
#include <cmath>

#include "state/Context.h"
#include "state/DrawPixels.h"
#include "state/SelectFeedback.h"

using namespace gl_compat;

namespace {

class FramebufferPixels final : public PixelSource {
 public:
  FramebufferPixels(const Framebuffer& fb, int x, int y, int width, int height, PixelKind k, bool llvmpipe)
      : fb_(fb), x_(x), y_(y), llvmpipe_(llvmpipe) {
    w = width;
    h = height;
    kind = k;
    rowsFlipped = true;
  }
  void color(int i, int j, float out[4]) const override {
    const long long idx = index0(i, j);
    uint32_t word = idx < 0 ? 0u : fb_.color[size_t(idx)];
    for (int k = 0; k < 4; ++k) out[k] = float((word >> (8 * k)) & 0xffu) / 255.0f;
  }
  float depth(int i, int j) const override {
    const long long idx = index0(i, j);
    if (idx < 0) return 0.0f;
    if (fb_.depthBits == 16) return float(fb_.depth16[size_t(idx)]) / 65535.0f;
    const uint32_t k = fb_.depth32[size_t(idx)];
    if (!llvmpipe_) return float(double(k) / 16777215.0);
    // The reference's z24 copy passes twice through its depth texture (a blit into a temporary
    // z24 texture, then the textured quad): each pass reads f = k · fl(1/(2^24 − 1)) in float and
    // writes round(f · (2^24 − 1)). Two passes measured on Mesa 22.3.6 give the copied depth of
    // 20,480 random values exactly (one pass or k/(2^24 − 1) miss up to 2 units in [0.375, 0.5)
    // and [0.75, 1)); the second pass's write is the fragment pipeline's, so this returns the
    // second read.
    const float c = float(1.0 / 16777215.0);
    const long k1 = std::lrint(std::min(float(k) * c, 1.0f) * 16777215.0f);
    return float(k1) * c;
  }
  int64_t index(int i, int j) const override {
    const long long idx = index0(i, j);
    return idx < 0 || fb_.stencil.empty() ? 0 : fb_.stencil[size_t(idx)];
  }

 private:
  // Index of source pixel (i, j) in the buffers, −1 outside the framebuffer.
  long long index0(int i, int j) const {
    const long long px = (long long)x_ + i, py = (long long)y_ + j;
    if (px < 0 || py < 0 || px >= fb_.width || py >= fb_.height) return -1;
    return py * fb_.width + px;
  }
  const Framebuffer& fb_;
  int x_, y_;
  bool llvmpipe_;
};

}  // namespace

extern "C" {

GLAPI void GLAPIENTRY glCopyPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum type) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  if (width < 0 || height < 0) return ctx->recordError(GL_INVALID_VALUE);
  PixelKind kind;
  switch (type) {
    case GL_COLOR: kind = PixelKind::Color; break;
    case GL_DEPTH: kind = PixelKind::Depth; break;
    case GL_STENCIL: kind = PixelKind::Stencil; break;
    default: return ctx->recordError(GL_INVALID_ENUM);
  }
  if (kind == PixelKind::Depth && !ctx->fb.depthBits) return ctx->recordError(GL_INVALID_OPERATION);
  if (kind == PixelKind::Stencil && !ctx->fb.stencilBits) return ctx->recordError(GL_INVALID_OPERATION);
  if (!ctx->rasterPos.valid) return;
  // Feedback reports a COPY_PIXEL_TOKEN with the raster position; selection draws nothing.
  if (ctx->renderMode == GL_FEEDBACK) return selectFeedbackOf(*ctx).rasterPosToken(GL_COPY_PIXEL_TOKEN, ctx->rasterPos);
  if (ctx->renderMode != GL_RENDER || width == 0 || height == 0) return;
  const FramebufferPixels src(ctx->fb, x, y, width, height, kind, ctx->profile == GL_COMPAT_PROFILE_LLVMPIPE);
  drawPixelSource(*ctx, src);
}

}  // extern "C"

// src/state/api_copy_pixels.cpp — glCopyPixels (GL 1.5 §4.3.3): the rectangle at (x, y) of the
// framebuffer is read as an image and drawn at the raster position exactly as glDrawPixels draws
// one (state/PixelDraw.cpp): COLOR as RGBA unorm8 (c/255) through scale, bias and MAP_COLOR,
// DEPTH through DEPTH_SCALE/BIAS and the depth test with the raster colour, STENCIL written
// through the write mask. The reference behaves as if the whole source were read before any
// pixel is written (findings §4: heavy overlaps copy exactly); drawPixelSource reads the source
// pixels it needs into a sub-image before drawing, which gives that. Source pixels outside the
// framebuffer are undefined (§4.3.2): they read as 0 here.
#include <algorithm>

#include "state/Context.h"
#include "state/DrawPixels.h"
#include "state/SelectFeedback.h"

using namespace gl_compat;

namespace {

class FramebufferPixels final : public PixelSource {
 public:
  FramebufferPixels(const Framebuffer& fb, int x, int y, int width, int height, PixelKind k) : fb_(fb), x_(x), y_(y) {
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
    return float(double(fb_.depth32[size_t(idx)]) / 16777215.0);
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
  const FramebufferPixels src(ctx->fb, x, y, width, height, kind);
  drawPixelSource(*ctx, src);
}

}  // extern "C"

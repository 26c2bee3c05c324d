// src/state/api_pixels.cpp — glClear (GL 1.5 §4.2.3): the colour, depth, stencil and
// accumulation buffers inside the scissor box, through the colour, depth and stencil write
// masks.
// glReadPixels is in api_read_pixels.cpp.
#include <algorithm>
#include <cstring>

#include "raster/Numeric.h"
#include "state/Context.h"

using namespace gl_compat;

extern "C" {

GLAPI void GLAPIENTRY glClear(GLbitfield mask) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  const GLbitfield all = GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT;
  if (mask & ~all) return ctx->recordError(GL_INVALID_VALUE);
  if (ctx->renderMode != GL_RENDER) return;  // selection and feedback clear nothing (as Mesa)
  Framebuffer& fb = ctx->fb;
  const GLState& s = ctx->st;
  int x0 = 0, y0 = 0, x1 = fb.width, y1 = fb.height;
  if (s.scissorTest) {  // the clear obeys the scissor (and the masks), nothing else (§4.2.3)
    x0 = std::max(x0, s.scissor[0]);
    y0 = std::max(y0, s.scissor[1]);
    x1 = int(std::min<long long>(x1, (long long)s.scissor[0] + s.scissor[2]));
    y1 = int(std::min<long long>(y1, (long long)s.scissor[1] + s.scissor[3]));
  }
  if (x0 >= x1 || y0 >= y1) return;
  if ((mask & GL_COLOR_BUFFER_BIT) && s.drawBuffer != GL_NONE) {
    const uint8_t c[4] = {toUnorm8(s.clearColor[0]), toUnorm8(s.clearColor[1]), toUnorm8(s.clearColor[2]),
                          toUnorm8(s.clearColor[3])};
    uint32_t value, keep = 0;
    std::memcpy(&value, c, 4);
    uint8_t km[4];
    for (int i = 0; i < 4; ++i) km[i] = s.colorMask[i] ? 0x00 : 0xff;
    std::memcpy(&keep, km, 4);
    for (int y = y0; y < y1; ++y) {
      uint32_t* row = fb.colorRow(y);
      if (!keep) std::fill(row + x0, row + x1, value);
      else if (keep != 0xffffffffu)
        for (int x = x0; x < x1; ++x) row[x] = (row[x] & keep) | (value & ~keep);
    }
  }
  if ((mask & GL_DEPTH_BUFFER_BIT) && fb.depthBits && s.depthMask) {
    const uint32_t z = uint32_t(roundEven(float(s.clearDepth) * float(fb.depthMax())));
    for (int y = y0; y < y1; ++y) {
      const size_t row = size_t(y) * size_t(fb.width);
      if (fb.depthBits == 16) std::fill(fb.depth16.begin() + row + x0, fb.depth16.begin() + row + x1, uint16_t(z));
      else std::fill(fb.depth32.begin() + row + x0, fb.depth32.begin() + row + x1, z);
    }
  }
  if ((mask & GL_STENCIL_BUFFER_BIT) && fb.stencilBits) {
    // Through the stencil write mask (§4.2.3): only the mask's bits take the clear value.
    const uint8_t v = uint8_t(s.clearStencil & 0xff), m = uint8_t(s.stencil.writeMask & 0xffu);
    for (int y = y0; y < y1; ++y) {
      uint8_t* row = fb.stencil.data() + size_t(y) * size_t(fb.width);
      if (m == 0xff) std::fill(row + x0, row + x1, v);
      else if (m)
        for (int x = x0; x < x1; ++x) row[x] = uint8_t((row[x] & ~m) | (v & m));
    }
  }
  if ((mask & GL_ACCUM_BUFFER_BIT) && fb.accumBits) clearAccumBuffer(*ctx);
}

}  // extern "C"

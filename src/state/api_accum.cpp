// src/state/api_accum.cpp — glClearAccum and glAccum (GL 1.5 §4.2.4), and the accumulation
// part of glClear. The arithmetic is the reference's on its snorm16 storage (AccumBuffer.h),
// probed on Mesa 22.3.6 (every op, 10 LOAD values x 8 RETURN values x 1024 components, chains of
// ACCUM, ADD then MULT: all equal):
//   LOAD v:   a = int16(c · (v·32767))           c = the colour buffer's unorm8 / 255, as float;
//   ACCUM v:  a = int16(a + int16(c · (v·32767)))  int16(x) truncates toward zero, and the sum
//   ADD v:    a = int16(a + int16(v · 32767))       wraps to 16 bits (ADD 0.9 then −0.9 on 0.78
//   MULT v:   a = int16(float(a) · v)                 comes back to 0.78: no saturation);
//   RETURN v: colour = unorm8(clamp01(float(a) · (v / 32767))), round half to even;
//   clear:    a = int16(clearValue · 32767).
// Every operation works on the pixels inside the scissor box when the scissor test is on; RETURN
// writes through the colour mask and nothing else of the fragment pipeline.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "raster/Numeric.h"
#include "state/Context.h"

using namespace gl_compat;

namespace {

// float -> int16 as the reference's C conversion does on x86-64 (cvttss2si to 32 bits, then
// the low 16 bits): truncation toward zero, and 0 for values no int32 can hold (and NaN).
int16_t toS16(float x) {
  if (!(std::fabs(x) < 2147483648.0f)) return 0;
  return int16_t(uint16_t(uint32_t(int32_t(x)) & 0xffffu));
}
int16_t wrapS16(int32_t x) { return int16_t(uint16_t(uint32_t(x) & 0xffffu)); }

struct Box {
  int x0, y0, x1, y1;
};

// The framebuffer, cut to the scissor box when the scissor test is on.
Box opBox(const Context& c) {
  Box b{0, 0, c.fb.width, c.fb.height};
  const GLState& s = c.st;
  if (s.scissorTest) {
    b.x0 = std::max(b.x0, s.scissor[0]);
    b.y0 = std::max(b.y0, s.scissor[1]);
    b.x1 = int(std::min<long long>(b.x1, (long long)s.scissor[0] + s.scissor[2]));
    b.y1 = int(std::min<long long>(b.y1, (long long)s.scissor[1] + s.scissor[3]));
  }
  return b;
}

}  // namespace

namespace gl_compat {

// glClear(GL_ACCUM_BUFFER_BIT): called by glClear (api_pixels.cpp) when the context has an
// accumulation buffer.
void clearAccumBuffer(Context& c) {
  AccumBuffer& acc = c.accum;
  acc.fit(c.fb.width, c.fb.height);
  const Box b = opBox(c);
  int16_t v[4];
  for (int k = 0; k < 4; ++k) v[k] = toS16(acc.clearValue[k] * 32767.0f);
  for (int y = b.y0; y < b.y1; ++y)
    for (int x = b.x0; x < b.x1; ++x) std::memcpy(&acc.rgba[(size_t(y) * size_t(acc.width) + size_t(x)) * 4], v, 8);
}

}  // namespace gl_compat

extern "C" {

GLAPI void GLAPIENTRY glClearAccum(GLfloat red, GLfloat green, GLfloat blue, GLfloat alpha) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  const float v[4] = {red, green, blue, alpha};
  for (int k = 0; k < 4; ++k) ctx->accum.clearValue[k] = std::clamp(v[k], -1.0f, 1.0f);  // §4.2.3
}

GLAPI void GLAPIENTRY glAccum(GLenum op, GLfloat value) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  if (op != GL_ACCUM && op != GL_LOAD && op != GL_RETURN && op != GL_MULT && op != GL_ADD)
    return ctx->recordError(GL_INVALID_ENUM);
  if (!ctx->fb.accumBits) return ctx->recordError(GL_INVALID_OPERATION);  // §4.2.4: no buffer
  if (ctx->renderMode != GL_RENDER) return;  // selection and feedback: no buffer changes (as Mesa)
  Framebuffer& fb = ctx->fb;
  AccumBuffer& acc = ctx->accum;
  acc.fit(fb.width, fb.height);
  const Box b = opBox(*ctx);
  const float scale = value * 32767.0f;
  const float back = value / 32767.0f;
  const int16_t bias = toS16(value * 32767.0f);
  const GLboolean* mask = ctx->st.colorMask;
  for (int y = b.y0; y < b.y1; ++y) {
    uint32_t* row = fb.colorRow(y);
    for (int x = b.x0; x < b.x1; ++x) {
      int16_t* a = &acc.rgba[(size_t(y) * size_t(acc.width) + size_t(x)) * 4];
      uint8_t c[4];
      std::memcpy(c, &row[x], 4);
      switch (op) {
        case GL_LOAD:
          for (int k = 0; k < 4; ++k) a[k] = toS16(float(c[k]) / 255.0f * scale);
          break;
        case GL_ACCUM:
          for (int k = 0; k < 4; ++k) a[k] = wrapS16(int32_t(a[k]) + toS16(float(c[k]) / 255.0f * scale));
          break;
        case GL_ADD:
          for (int k = 0; k < 4; ++k) a[k] = wrapS16(int32_t(a[k]) + bias);
          break;
        case GL_MULT:
          for (int k = 0; k < 4; ++k) a[k] = toS16(float(a[k]) * value);
          break;
        case GL_RETURN:
          for (int k = 0; k < 4; ++k)
            if (mask[k]) c[k] = toUnorm8(std::clamp(float(a[k]) * back, 0.0f, 1.0f));
          std::memcpy(&row[x], c, 4);
          break;
        default: break;
      }
    }
  }
}

}  // extern "C"

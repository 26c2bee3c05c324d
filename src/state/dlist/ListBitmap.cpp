// src/state/dlist/ListBitmap.cpp — glBitmap inside a display list (GL 1.5 §5.4): the bitmap is
// unpacked when the list is compiled, under the pixel store state of that moment, and recorded
// tightly (rows of ceil(width / 8) bytes, most significant bit first); replay draws it with the
// default unpack state and restores the application's. Lists of glBitmap calls are how legacy
// programs draw text (glCallLists of one list per character).
#include <algorithm>
#include <cstring>
#include <vector>

#include "generated/ListOps.h"
#include "state/dlist/ListBuilder.h"

namespace gl_compat::dlist {

void compile_glBitmap(ListBuilder& b, GLsizei w, GLsizei h, GLfloat xorig, GLfloat yorig, GLfloat xmove,
                      GLfloat ymove, const GLubyte* bitmap) {
  b.op(Op::glBitmap);
  b.put(w), b.put(h), b.put(xorig), b.put(yorig), b.put(xmove), b.put(ymove);
  Context* ctx = Context::current();
  // Nothing is read for a call the command will reject or that draws nothing (the size is
  // bounded by the framebuffer's largest dimension, so a huge size never allocates much).
  if (!ctx || !bitmap || w <= 0 || h <= 0 || w > kMaxFramebufferDim * 4 || h > kMaxFramebufferDim * 4) {
    b.putArray<uint8_t>(nullptr, 0, 0);
    return;
  }
  const PixelStoreModes& u = ctx->st.unpack;
  const size_t l = size_t(u.rowLength > 0 ? u.rowLength : w);
  const size_t a = size_t(u.alignment);
  const size_t stride = ((l + 7) / 8 + a - 1) / a * a;
  const size_t row = (size_t(w) + 7) / 8;
  std::vector<uint8_t> tight(row * size_t(h), 0);
  for (int j = 0; j < h; ++j) {
    const GLubyte* src = bitmap + (size_t(u.skipRows) + size_t(j)) * stride;
    for (int i = 0; i < w; ++i) {
      const size_t bit = size_t(u.skipPixels) + size_t(i);
      const int v = u.lsbFirst ? (src[bit >> 3] >> (bit & 7)) & 1 : (src[bit >> 3] >> (7 - (bit & 7))) & 1;
      if (v) tight[size_t(j) * row + size_t(i) / 8] |= uint8_t(0x80u >> (i & 7));
    }
  }
  b.putArray<uint8_t>(tight.data(), uint32_t(tight.size()), uint32_t(tight.size()));
}

void replay_glBitmap(ListReader& r, int) {
  const GLsizei w = r.get<GLsizei>(), h = r.get<GLsizei>();
  const GLfloat xo = r.get<GLfloat>(), yo = r.get<GLfloat>(), xm = r.get<GLfloat>(), ym = r.get<GLfloat>();
  const uint8_t* bits = r.getArray<uint8_t>();
  Context* ctx = Context::current();
  if (!ctx) return;
  const PixelStoreModes saved = ctx->st.unpack;
  ctx->st.unpack = PixelStoreModes{};
  ctx->st.unpack.alignment = 1;
  gl_compat_exec_glBitmap(w, h, xo, yo, xm, ym, bits);
  ctx->st.unpack = saved;
}

}  // namespace gl_compat::dlist

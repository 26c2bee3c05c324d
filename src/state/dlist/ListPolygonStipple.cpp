// src/state/dlist/ListPolygonStipple.cpp — glPolygonStipple inside a display list (GL 1.5 §5.4):
// the 32x32 pattern is unpacked when the list is compiled, under the pixel store state of that
// moment (as glPolygonStipple itself unpacks it, §3.5.2), and recorded as 128 tight bytes (rows
// of 4 bytes, most significant bit first); replay sets it under the default unpack state and
// restores the application's.
#include <cstring>

#include "generated/ListOps.h"
#include "state/dlist/ListBuilder.h"

namespace gl_compat::dlist {

void compile_glPolygonStipple(ListBuilder& b, const GLubyte* mask) {
  b.op(Op::glPolygonStipple);
  Context* ctx = Context::current();
  if (!ctx || !mask) {
    b.putArray<uint8_t>(nullptr, 0, 0);
    return;
  }
  const PixelStoreModes& u = ctx->st.unpack;
  const size_t l = size_t(u.rowLength > 0 ? u.rowLength : 32);
  const size_t a = size_t(u.alignment);
  const size_t stride = ((l + 7) / 8 + a - 1) / a * a;
  uint8_t tight[128] = {};
  for (int j = 0; j < 32; ++j) {
    const GLubyte* src = mask + (size_t(u.skipRows) + size_t(j)) * stride;
    for (int i = 0; i < 32; ++i) {
      const size_t bit = size_t(u.skipPixels) + size_t(i);
      const int v = u.lsbFirst ? (src[bit >> 3] >> (bit & 7)) & 1 : (src[bit >> 3] >> (7 - (bit & 7))) & 1;
      if (v) tight[j * 4 + i / 8] |= uint8_t(0x80u >> (i & 7));
    }
  }
  b.putArray<uint8_t>(tight, 128, 128);
}

void replay_glPolygonStipple(ListReader& r, int) {
  const bool whole = r.peekCount() == 128;  // nothing was recorded for a null mask
  const uint8_t* bits = r.getArray<uint8_t>();
  Context* ctx = Context::current();
  if (!ctx || !bits || !whole) return;
  const PixelStoreModes saved = ctx->st.unpack;
  ctx->st.unpack = PixelStoreModes{};
  ctx->st.unpack.alignment = 1;
  gl_compat_exec_glPolygonStipple(bits);
  ctx->st.unpack = saved;
}

}  // namespace gl_compat::dlist

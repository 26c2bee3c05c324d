// src/state/dlist/ListDrawPixels.cpp — glDrawPixels inside a display list (GL 1.5 §5.4): the
// client image is unpacked when the list is compiled, under the pixel store state of that moment,
// and recorded tightly (rows of width groups, bytes already swapped; GL_BITMAP rows of
// ceil(width / 8) bytes, most significant bit first); replay draws it with the default unpack
// state and an alignment of 1, then restores the application's. Pixel transfer, zoom and the
// raster position are not unpacking: they apply at execution, with the state of then.
#include <algorithm>
#include <cstring>
#include <vector>

#include "generated/ListOps.h"
#include "state/DrawPixels.h"
#include "state/dlist/ListBuilder.h"
#include "texture/TextureFormat.h"
#include "texture/Unpack.h"

namespace gl_compat::dlist {
namespace {

// The biggest image a list copies; a larger one is recorded as GL_OUT_OF_MEMORY (§5.4 allows it).
constexpr double kMaxCopiedBytes = double(size_t(1) << 30);

void putBitmap(ListBuilder& b, int w, int h, const PixelStoreModes& u, const uint8_t* bits) {
  const size_t l = size_t(u.rowLength > 0 ? u.rowLength : w), a = size_t(u.alignment);
  const size_t stride = ((l + 7) / 8 + a - 1) / a * a;
  const size_t row = (size_t(w) + 7) / 8;
  std::vector<uint8_t> tight(row * size_t(h), 0);
  for (int j = 0; j < h; ++j) {
    const uint8_t* src = bits + (size_t(u.skipRows) + size_t(j)) * stride;
    for (int i = 0; i < w; ++i) {
      const size_t bit = size_t(u.skipPixels) + size_t(i);
      const int v = u.lsbFirst ? (src[bit >> 3] >> (bit & 7)) & 1 : (src[bit >> 3] >> (7 - (bit & 7))) & 1;
      if (v) tight[size_t(j) * row + size_t(i) / 8] |= uint8_t(0x80u >> (i & 7));
    }
  }
  b.putArray<uint8_t>(tight.data(), tight.size(), tight.size());
}

void putImage(ListBuilder& b, int w, int h, GLenum format, GLenum type, const PixelStoreModes& m, const uint8_t* pixels) {
  // Index, stencil and depth groups have one component (clientLayout counts DEPTH_COMPONENT's).
  const bool oneComponent = format == GL_COLOR_INDEX || format == GL_STENCIL_INDEX || format == GL_DEPTH_COMPONENT;
  const ClientLayout L = clientLayout(m, w, h, oneComponent ? GL_DEPTH_COMPONENT : format, type, false);
  const size_t row = size_t(w) * L.groupBytes;
  std::vector<uint8_t> tight(row * size_t(h));
  const size_t elem = size_t(typeElementBytes(type));
  const bool swap = m.swapBytes && (elem == 2 || elem == 4);
  for (int y = 0; y < h; ++y) {
    const uint8_t* s = pixels + L.firstByte + size_t(y) * L.rowBytes;
    uint8_t* o = tight.data() + size_t(y) * row;
    if (!swap) {
      std::memcpy(o, s, row);
      continue;
    }
    for (size_t i = 0; i < row; i += elem)
      for (size_t k = 0; k < elem; ++k) o[i + k] = s[i + elem - 1 - k];
  }
  b.putArray<uint8_t>(tight.data(), tight.size(), tight.size());
}

}  // namespace

void compile_glDrawPixels(ListBuilder& b, GLsizei w, GLsizei h, GLenum format, GLenum type, const void* pixels) {
  Context* ctx = Context::current();
  // Nothing is read for a call the command will reject or that draws nothing: it raises its
  // error (or draws nothing) when the list executes.
  const bool valid = ctx && pixels && w > 0 && h > 0 && drawPixelsFormatError(*ctx, format, type) == GL_NO_ERROR;
  if (valid) {
    const int n = type == GL_BITMAP || isPackedType(type) || format == GL_COLOR_INDEX || format == GL_STENCIL_INDEX
                      ? 1
                      : formatComponents(format);
    const double bytes = double(w) * double(h) * n * std::max(typeElementBytes(type), 1);
    if (bytes > kMaxCopiedBytes) {
      b.op(Op::Error);
      b.put<GLenum>(GL_OUT_OF_MEMORY);
      return;
    }
  }
  b.op(Op::glDrawPixels);
  b.put(w), b.put(h), b.put(format), b.put(type);
  if (!valid) {
    b.putArray<uint8_t>(static_cast<const uint8_t*>(pixels), 0, 0);
    return;
  }
  const PixelStoreModes& m = ctx->st.unpack;
  const uint8_t* p = static_cast<const uint8_t*>(pixels);
  if (type == GL_BITMAP) putBitmap(b, w, h, m, p);
  else putImage(b, w, h, format, type, m, p);
}

void replay_glDrawPixels(ListReader& r, int) {
  const GLsizei w = r.get<GLsizei>(), h = r.get<GLsizei>();
  const GLenum format = r.get<GLenum>(), type = r.get<GLenum>();
  const uint8_t* pixels = r.getArray<uint8_t>();
  Context* ctx = Context::current();
  if (!ctx) return;
  const PixelStoreModes saved = ctx->st.unpack;
  ctx->st.unpack = PixelStoreModes{};
  ctx->st.unpack.alignment = 1;
  gl_compat_exec_glDrawPixels(w, h, format, type, pixels);
  ctx->st.unpack = saved;
}

}  // namespace gl_compat::dlist

// src/state/dlist/ListPixels.cpp — glTexImage* and glTexSubImage* inside a display list
// (GL 1.5 §5.4): the client's pixels are unpacked when the list is compiled, under the pixel
// store state of that moment, and recorded tightly packed (same format and type, rows of
// width * group bytes, bytes already swapped); replay sets the default unpack state with an
// alignment of 1 around the call and restores the application's. Pixel transfer (glPixelTransfer)
// is not unpacking: it applies at execution, with the state of then.
#include <algorithm>
#include <cstring>

#include "generated/ListOps.h"
#include "state/dlist/ListBuilder.h"
#include "texture/TextureFormat.h"
#include "texture/Unpack.h"

namespace gl_compat::dlist {
namespace {

// The biggest image a list copies; a larger one is recorded as GL_OUT_OF_MEMORY (§5.4 allows it
// while compiling), never read.
constexpr size_t kMaxCopiedBytes = size_t(1) << 30;

// Records the w x h x d client image at `pixels` as a tight copy; nothing is read when the
// arguments are ones the command itself will reject (sizes, format, type), so bad input never
// reads past the application's buffer.
void putImage(ListBuilder& b, int w, int h, int d, GLenum format, GLenum type, const void* pixels, bool threeD) {
  Context* ctx = Context::current();
  const bool valid = ctx && pixels && w > 0 && h > 0 && d > 0 && w <= kMaxTextureSize + 2 &&
                     h <= kMaxTextureSize + 2 && d <= kMax3DTextureSize + 2 &&
                     formatComponents(format) > 0 && typeElementBytes(type) > 0;
  if (!valid) {
    // Null stays null (an image of undefined contents); an invalid call gets no bytes: the
    // command raises its error at execution before reading any.
    b.putArray<uint8_t>(static_cast<const uint8_t*>(pixels), 0, 0);
    return;
  }
  const PixelStoreModes& m = ctx->st.unpack;
  const ClientLayout L = clientLayout(m, w, h, format, type, threeD);
  const size_t row = size_t(w) * L.groupBytes;
  const size_t total = row * size_t(h) * size_t(d);
  const uint8_t* src = static_cast<const uint8_t*>(pixels) + L.firstByte;
  b.put<uint32_t>(uint32_t(total));
  const size_t at = (b.code.size() + 7) & ~size_t(7);
  b.code.resize(at + total);
  uint8_t* dst = b.code.data() + at;
  const size_t elem = size_t(typeElementBytes(type));
  const bool swap = m.swapBytes && (elem == 2 || elem == 4);
  for (int z = 0; z < d; ++z)
    for (int y = 0; y < h; ++y) {
      const uint8_t* s = src + size_t(z) * L.imageBytes + size_t(y) * L.rowBytes;
      uint8_t* o = dst + (size_t(z) * size_t(h) + size_t(y)) * row;
      if (!swap) {
        std::memcpy(o, s, row);
        continue;
      }
      for (size_t i = 0; i < row; i += elem)
        for (size_t k = 0; k < elem; ++k) o[i + k] = s[i + elem - 1 - k];
    }
}

bool tooBig(ListBuilder& b, int w, int h, int d, GLenum format, GLenum type) {
  const int n = isPackedType(type) ? 1 : formatComponents(format);
  const double bytes = double(std::max(w, 0)) * std::max(h, 0) * std::max(d, 0) * n * typeElementBytes(type);
  if (bytes <= double(kMaxCopiedBytes)) return false;
  b.op(Op::Error);
  b.put<GLenum>(GL_OUT_OF_MEMORY);
  return true;
}

// Runs `call` with the unpack state a tight copy needs, then restores the application's.
template <typename F>
void withTightUnpack(F call) {
  Context* ctx = Context::current();
  if (!ctx) return;
  const PixelStoreModes saved = ctx->st.unpack;
  ctx->st.unpack = PixelStoreModes{};
  ctx->st.unpack.alignment = 1;
  call();
  ctx->st.unpack = saved;
}

}  // namespace

void compile_glTexImage1D(ListBuilder& b, GLenum a0, GLint a1, GLint a2, GLsizei a3, GLint a4, GLenum a5, GLenum a6, const void* a7) {
  if (tooBig(b, a3, 1, 1, a5, a6)) return;
  b.op(Op::glTexImage1D);
  b.put(a0), b.put(a1), b.put(a2), b.put(a3), b.put(a4), b.put(a5), b.put(a6);
  putImage(b, a3, 1, 1, a5, a6, a7, false);
}
void replay_glTexImage1D(ListReader& r, int) {
  const GLenum a0 = r.get<GLenum>();
  const GLint a1 = r.get<GLint>(), a2 = r.get<GLint>();
  const GLsizei a3 = r.get<GLsizei>();
  const GLint a4 = r.get<GLint>();
  const GLenum a5 = r.get<GLenum>(), a6 = r.get<GLenum>();
  const uint8_t* px = r.getArray<uint8_t>();
  withTightUnpack([&] { gl_compat_exec_glTexImage1D(a0, a1, a2, a3, a4, a5, a6, px); });
}

void compile_glTexImage2D(ListBuilder& b, GLenum a0, GLint a1, GLint a2, GLsizei a3, GLsizei a4, GLint a5, GLenum a6, GLenum a7, const void* a8) {
  if (tooBig(b, a3, a4, 1, a6, a7)) return;
  b.op(Op::glTexImage2D);
  b.put(a0), b.put(a1), b.put(a2), b.put(a3), b.put(a4), b.put(a5), b.put(a6), b.put(a7);
  putImage(b, a3, a4, 1, a6, a7, a8, false);
}
void replay_glTexImage2D(ListReader& r, int) {
  const GLenum a0 = r.get<GLenum>();
  const GLint a1 = r.get<GLint>(), a2 = r.get<GLint>();
  const GLsizei a3 = r.get<GLsizei>(), a4 = r.get<GLsizei>();
  const GLint a5 = r.get<GLint>();
  const GLenum a6 = r.get<GLenum>(), a7 = r.get<GLenum>();
  const uint8_t* px = r.getArray<uint8_t>();
  withTightUnpack([&] { gl_compat_exec_glTexImage2D(a0, a1, a2, a3, a4, a5, a6, a7, px); });
}

void compile_glTexImage3D(ListBuilder& b, GLenum a0, GLint a1, GLint a2, GLsizei a3, GLsizei a4, GLsizei a5, GLint a6, GLenum a7, GLenum a8, const void* a9) {
  if (tooBig(b, a3, a4, a5, a7, a8)) return;
  b.op(Op::glTexImage3D);
  b.put(a0), b.put(a1), b.put(a2), b.put(a3), b.put(a4), b.put(a5), b.put(a6), b.put(a7), b.put(a8);
  putImage(b, a3, a4, a5, a7, a8, a9, true);
}
void replay_glTexImage3D(ListReader& r, int) {
  const GLenum a0 = r.get<GLenum>();
  const GLint a1 = r.get<GLint>(), a2 = r.get<GLint>();
  const GLsizei a3 = r.get<GLsizei>(), a4 = r.get<GLsizei>(), a5 = r.get<GLsizei>();
  const GLint a6 = r.get<GLint>();
  const GLenum a7 = r.get<GLenum>(), a8 = r.get<GLenum>();
  const uint8_t* px = r.getArray<uint8_t>();
  withTightUnpack([&] { gl_compat_exec_glTexImage3D(a0, a1, a2, a3, a4, a5, a6, a7, a8, px); });
}

void compile_glTexSubImage1D(ListBuilder& b, GLenum a0, GLint a1, GLint a2, GLsizei a3, GLenum a4, GLenum a5, const void* a6) {
  if (tooBig(b, a3, 1, 1, a4, a5)) return;
  b.op(Op::glTexSubImage1D);
  b.put(a0), b.put(a1), b.put(a2), b.put(a3), b.put(a4), b.put(a5);
  putImage(b, a3, 1, 1, a4, a5, a6, false);
}
void replay_glTexSubImage1D(ListReader& r, int) {
  const GLenum a0 = r.get<GLenum>();
  const GLint a1 = r.get<GLint>(), a2 = r.get<GLint>();
  const GLsizei a3 = r.get<GLsizei>();
  const GLenum a4 = r.get<GLenum>(), a5 = r.get<GLenum>();
  const uint8_t* px = r.getArray<uint8_t>();
  withTightUnpack([&] { gl_compat_exec_glTexSubImage1D(a0, a1, a2, a3, a4, a5, px); });
}

void compile_glTexSubImage2D(ListBuilder& b, GLenum a0, GLint a1, GLint a2, GLint a3, GLsizei a4, GLsizei a5, GLenum a6, GLenum a7, const void* a8) {
  if (tooBig(b, a4, a5, 1, a6, a7)) return;
  b.op(Op::glTexSubImage2D);
  b.put(a0), b.put(a1), b.put(a2), b.put(a3), b.put(a4), b.put(a5), b.put(a6), b.put(a7);
  putImage(b, a4, a5, 1, a6, a7, a8, false);
}
void replay_glTexSubImage2D(ListReader& r, int) {
  const GLenum a0 = r.get<GLenum>();
  const GLint a1 = r.get<GLint>(), a2 = r.get<GLint>(), a3 = r.get<GLint>();
  const GLsizei a4 = r.get<GLsizei>(), a5 = r.get<GLsizei>();
  const GLenum a6 = r.get<GLenum>(), a7 = r.get<GLenum>();
  const uint8_t* px = r.getArray<uint8_t>();
  withTightUnpack([&] { gl_compat_exec_glTexSubImage2D(a0, a1, a2, a3, a4, a5, a6, a7, px); });
}

void compile_glTexSubImage3D(ListBuilder& b, GLenum a0, GLint a1, GLint a2, GLint a3, GLint a4, GLsizei a5, GLsizei a6, GLsizei a7, GLenum a8, GLenum a9, const void* a10) {
  if (tooBig(b, a5, a6, a7, a8, a9)) return;
  b.op(Op::glTexSubImage3D);
  b.put(a0), b.put(a1), b.put(a2), b.put(a3), b.put(a4), b.put(a5), b.put(a6), b.put(a7), b.put(a8), b.put(a9);
  putImage(b, a5, a6, a7, a8, a9, a10, true);
}
void replay_glTexSubImage3D(ListReader& r, int) {
  const GLenum a0 = r.get<GLenum>();
  const GLint a1 = r.get<GLint>(), a2 = r.get<GLint>(), a3 = r.get<GLint>(), a4 = r.get<GLint>();
  const GLsizei a5 = r.get<GLsizei>(), a6 = r.get<GLsizei>(), a7 = r.get<GLsizei>();
  const GLenum a8 = r.get<GLenum>(), a9 = r.get<GLenum>();
  const uint8_t* px = r.getArray<uint8_t>();
  withTightUnpack([&] { gl_compat_exec_glTexSubImage3D(a0, a1, a2, a3, a4, a5, a6, a7, a8, a9, px); });
}

}  // namespace gl_compat::dlist

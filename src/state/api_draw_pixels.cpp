// src/state/api_draw_pixels.cpp — glDrawPixels (GL 1.5 §3.6.4) and glPixelZoom (§3.6.5): the
// errors, and the client image read under the unpack modes (ClientPixels) for drawPixelSource
// (state/PixelDraw.cpp). Component conversions are the reference's (findings §3.4): ubyte c/255,
// byte max(c/127, −1), ushort c/65535, short max(c/32767, −1), uint float(c/(2^32 − 1)), int
// likewise, float as is, packed fields of up to 8 bits widened by bit replication (else
// f/(2^b − 1)); formats expand to RGBA as the spec says
// (ALPHA is (0, 0, 0, A), LUMINANCE (L, L, L, 1), RED (R, 0, 0, 1) ...).
#include <GL/glext.h>

#include <array>
#include <cmath>
#include <cstring>

#include "state/Context.h"
#include "state/DrawPixels.h"
#include "state/SelectFeedback.h"
#include "texture/TextureFormat.h"
#include "texture/Unpack.h"

using namespace gl_compat;

namespace gl_compat {

namespace {

uint32_t loadElement(const uint8_t* p, int bytes, bool swap) {
  uint8_t b[4] = {0, 0, 0, 0};
  std::memcpy(b, p, size_t(bytes));
  if (swap && bytes == 2) std::swap(b[0], b[1]);
  if (swap && bytes == 4) { std::swap(b[0], b[3]); std::swap(b[1], b[2]); }
  if (bytes == 1) return b[0];
  if (bytes == 2) { uint16_t v; std::memcpy(&v, b, 2); return v; }
  uint32_t v;
  std::memcpy(&v, b, 4);
  return v;
}

// A normalised component of a non-packed type (findings §3.4).
float normalised(GLenum type, uint32_t e) {
  switch (type) {
    case GL_UNSIGNED_BYTE: return float(e) / 255.0f;
    case GL_BYTE: return std::max(float(int8_t(uint8_t(e))) / 127.0f, -1.0f);
    case GL_UNSIGNED_SHORT: return float(e) / 65535.0f;
    case GL_SHORT: return std::max(float(int16_t(uint16_t(e))) / 32767.0f, -1.0f);
    case GL_UNSIGNED_INT: return float(double(e) / 4294967295.0);
    case GL_INT: return std::max(float(double(int32_t(e)) / 2147483647.0), -1.0f);
    case GL_FLOAT: { float f; std::memcpy(&f, &e, 4); return f; }
    default: return 0.0f;
  }
}

// Which RGBA channel each component of a colour format feeds (4 = luminance: R, G and B).
int formatChannels(GLenum format, int ch[4]) {
  switch (format) {
    case GL_RGBA: ch[0] = 0, ch[1] = 1, ch[2] = 2, ch[3] = 3; return 4;
    case GL_BGRA: ch[0] = 2, ch[1] = 1, ch[2] = 0, ch[3] = 3; return 4;
    case GL_RGB: ch[0] = 0, ch[1] = 1, ch[2] = 2; return 3;
    case GL_BGR: ch[0] = 2, ch[1] = 1, ch[2] = 0; return 3;
    case GL_RED: ch[0] = 0; return 1;
    case GL_GREEN: ch[0] = 1; return 1;
    case GL_BLUE: ch[0] = 2; return 1;
    case GL_ALPHA: ch[0] = 3; return 1;
    case GL_LUMINANCE: ch[0] = 4; return 1;
    case GL_LUMINANCE_ALPHA: ch[0] = 4, ch[1] = 3; return 2;
    default: return 0;
  }
}

// A GL_UNSIGNED_INT depth component as the reference reads it (llvmpipe profile): its image is a
// 32-bit unorm depth texture, whose sampler keeps only the top 23 bits, as the mantissa of a
// float in [1, 2), and rescales: f = (1.m − 1) · fl(2^23 / (2^23 − 1)). Measured on Mesa 22.3.6:
// with the z24 write round(f · (2^24 − 1)) it gives the stored depth of 10,240 random values
// exactly (u / (2^32 − 1), the spec's §2.1.2 conversion, misses 5,750 of them by one unit).
float depthFromUint32Llvmpipe(uint32_t u) {
  const uint32_t bits = (u >> 9) | 0x3f800000u;
  float f;
  std::memcpy(&f, &bits, 4);
  return (f - 1.0f) * float(8388608.0 / 8388607.0);
}

// The client image of glDrawPixels, read in place under the unpack modes (§3.6.4).
class ClientPixels final : public PixelSource {
 public:
  ClientPixels(const PixelStoreModes& m, int width, int height, GLenum format, GLenum type, const void* pixels,
               bool llvmpipe)
      : type_(type), swap_(m.swapBytes != GL_FALSE), lsbFirst_(m.lsbFirst != GL_FALSE), llvmpipe_(llvmpipe) {
    w = width;
    h = height;
    kind = format == GL_DEPTH_COMPONENT ? PixelKind::Depth
           : format == GL_STENCIL_INDEX ? PixelKind::Stencil
           : format == GL_COLOR_INDEX   ? PixelKind::ColorIndex
                                        : PixelKind::Color;
    base_ = static_cast<const uint8_t*>(pixels);
    if (type == GL_BITMAP) {  // §3.6.4 for bitmaps: rows of ceil(l / 8) bytes, aligned
      const size_t l = size_t(m.rowLength > 0 ? m.rowLength : width), a = size_t(m.alignment);
      rowBytes_ = ((l + 7) / 8 + a - 1) / a * a;
      skipBits_ = size_t(m.skipPixels);
      base_ += size_t(m.skipRows) * rowBytes_;
      return;
    }
    // Index and stencil groups have one component, as DEPTH_COMPONENT does.
    const GLenum layoutFormat = kind == PixelKind::Color ? format : GL_DEPTH_COMPONENT;
    const ClientLayout L = clientLayout(m, width, height, layoutFormat, type, false);
    base_ += L.firstByte;
    rowBytes_ = L.rowBytes;
    groupBytes_ = L.groupBytes;
    elemBytes_ = typeElementBytes(type);
    packed_ = packedLayout(type, &pl_);
    n_ = kind == PixelKind::Color ? formatChannels(format, ch_) : 1;
  }

  void color(int i, int j, float out[4]) const override {
    out[0] = out[1] = out[2] = 0.0f;
    out[3] = 1.0f;
    const uint8_t* p = at(i, j);
    float comp[4] = {0, 0, 0, 0};
    if (packed_) {
      const uint32_t e = loadElement(p, elemBytes_, swap_);
      // Fields of up to 8 bits widen to 8 by bit replication, as the reference's texture holds
      // them (probed: 5-bit 3 draws 24, not round(3 · 255 / 31) = 25); wider ones stay exact.
      for (int k = 0; k < pl_.n; ++k) {
        const int bits = pl_.f[k].bits;
        const uint32_t max = (1u << bits) - 1u, x = (e >> pl_.f[k].shift) & max;
        comp[k] = bits <= 8 ? float(unormToUnorm(x, bits, 8)) / 255.0f : float(x) / float(max);
      }
    } else if (type_ == GL_UNSIGNED_BYTE) {  // the common case (photos): one table lookup
      static const auto kUnorm8 = [] {
        std::array<float, 256> t{};
        for (int i = 0; i < 256; ++i) t[size_t(i)] = float(i) / 255.0f;
        return t;
      }();
      for (int k = 0; k < n_; ++k) comp[k] = kUnorm8[p[k]];
    } else {
      for (int k = 0; k < n_; ++k) comp[k] = normalised(type_, loadElement(p + size_t(k) * size_t(elemBytes_), elemBytes_, swap_));
    }
    for (int k = 0; k < n_; ++k) {
      if (ch_[k] == 4) out[0] = out[1] = out[2] = comp[k];
      else out[ch_[k]] = comp[k];
    }
  }
  float depth(int i, int j) const override {
    const uint32_t e = loadElement(at(i, j), elemBytes_, swap_);
    if (llvmpipe_ && type_ == GL_UNSIGNED_INT) return depthFromUint32Llvmpipe(e);
    return normalised(type_, e);
  }
  int64_t index(int i, int j) const override {
    if (type_ == GL_BITMAP) {
      const size_t bit = skipBits_ + size_t(i);
      const uint8_t b = base_[size_t(j) * rowBytes_ + (bit >> 3)];
      return lsbFirst_ ? (b >> (bit & 7)) & 1 : (b >> (7 - (bit & 7))) & 1;
    }
    const uint32_t e = loadElement(at(i, j), elemBytes_, swap_);
    switch (type_) {
      case GL_BYTE: return int8_t(uint8_t(e));
      case GL_SHORT: return int16_t(uint16_t(e));
      case GL_INT: return int32_t(e);
      case GL_FLOAT: {
        float f;
        std::memcpy(&f, &e, 4);
        return std::isfinite(f) ? int64_t(std::clamp(f, -2.0e9f, 2.0e9f)) : 0;
      }
      default: return e;
    }
  }

 private:
  const uint8_t* at(int i, int j) const { return base_ + size_t(j) * rowBytes_ + size_t(i) * groupBytes_; }
  const uint8_t* base_ = nullptr;
  GLenum type_;
  bool swap_, lsbFirst_, llvmpipe_;
  size_t rowBytes_ = 0, groupBytes_ = 0, skipBits_ = 0;
  int elemBytes_ = 1, n_ = 0;
  int ch_[4] = {0, 0, 0, 0};
  bool packed_ = false;
  PackedLayout pl_{};
};

bool knownFormat(GLenum f) {
  switch (f) {
    case GL_COLOR_INDEX: case GL_STENCIL_INDEX: case GL_DEPTH_COMPONENT: case GL_RED: case GL_GREEN:
    case GL_BLUE: case GL_ALPHA: case GL_RGB: case GL_BGR: case GL_RGBA: case GL_BGRA: case GL_LUMINANCE:
    case GL_LUMINANCE_ALPHA: return true;
    default: return false;
  }
}

}  // namespace

// The errors of glDrawPixels' format and type (§3.6.4; the reference's order): unknown enums,
// BITMAP with a format other than an index, a packed type with a format of another size
// (three-component types with RGB only, four with RGBA/BGRA), then the buffers a format needs.
// GL_NO_ERROR when the pair is drawable. Shared with the display-list compiler.
GLenum drawPixelsFormatError(const Context& c, GLenum format, GLenum type) {
  if (!knownFormat(format) || !(isPixelType(type) || type == GL_BITMAP)) return GL_INVALID_ENUM;
  if (type == GL_BITMAP && format != GL_COLOR_INDEX && format != GL_STENCIL_INDEX) return GL_INVALID_ENUM;
  PackedLayout pl;
  if (packedLayout(type, &pl)) {
    const bool ok = pl.n == 3 ? format == GL_RGB : format == GL_RGBA || format == GL_BGRA;
    if (!ok) return GL_INVALID_OPERATION;
  }
  if (format == GL_DEPTH_COMPONENT && !c.fb.depthBits) return GL_INVALID_OPERATION;
  if (format == GL_STENCIL_INDEX && !c.fb.stencilBits) return GL_INVALID_OPERATION;
  return GL_NO_ERROR;
}

}  // namespace gl_compat

extern "C" {

GLAPI void GLAPIENTRY glDrawPixels(GLsizei width, GLsizei height, GLenum format, GLenum type, const GLvoid* pixels) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  if (width < 0 || height < 0) return ctx->recordError(GL_INVALID_VALUE);
  if (const GLenum e = drawPixelsFormatError(*ctx, format, type); e != GL_NO_ERROR) return ctx->recordError(e);
  // An invalid raster position draws nothing (§3.6.4); nor does a null image (no buffer object
  // can be bound for unpacking in GL 1.5 without PBOs: nothing to read).
  if (!ctx->rasterPos.valid) return;
  // Feedback reports a DRAW_PIXEL_TOKEN with the raster position; selection draws nothing
  // (§5.2-5.3, as the reference).
  if (ctx->renderMode == GL_FEEDBACK) return selectFeedbackOf(*ctx).rasterPosToken(GL_DRAW_PIXEL_TOKEN, ctx->rasterPos);
  if (ctx->renderMode != GL_RENDER || !pixels || width == 0 || height == 0) return;
  const ClientPixels src(ctx->st.unpack, width, height, format, type, pixels, ctx->profile == GL_COMPAT_PROFILE_LLVMPIPE);
  drawPixelSource(*ctx, src);
}

GLAPI void GLAPIENTRY glPixelZoom(GLfloat xfactor, GLfloat yfactor) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  ctx->st.pixelMode.zoomX = xfactor;
  ctx->st.pixelMode.zoomY = yfactor;
}

}  // extern "C"

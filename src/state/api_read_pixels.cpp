// src/state/api_read_pixels.cpp — glReadPixels (GL 1.5 §4.3.2): colour in every format and
// type of GL 1.5 (the packed GL 1.2 types included), depth and stencil, under the pack modes
// (alignment, row length, skips, byte swapping) and the pixel transfer scale and bias. Only the
// part of the rectangle inside the framebuffer is written (§4.3.2 leaves the rest undefined;
// the reference leaves it untouched too). MAP_COLOR looks colours up in the R/G/B/A maps.
//
// Colour conversions are the reference's (probed on Mesa 22.3.6, conformance/cases/readpixels.cpp):
//  - RGBA-like formats, identity transfer: from the unorm8 buffer by Mesa's integer rules —
//    widening to 16/32 bits replicates bits, BYTE/SHORT/INT halve, packed fields take
//    unormToUnorm(c, 8, bits), FLOAT is c · (1/255);
//  - LUMINANCE formats, and every format under a scale or bias: in float, f = c · (1/255) ·
//    scale + bias (luminance R + G + B clamped to [0, 1], SPEC_NOTES 0); FLOAT stores f as it is;
//    an unsigned type of b bits stores 0 below 0, 2^b − 1 above 1 and else round-half-even of
//    f · float(2^b − 1) truncated to b bits (so exactly 1.0 reads 0 as UNSIGNED_INT: float(2^32 − 1)
//    is 2^32), a signed one the same with ±(2^(b−1) − 1) and no clamp at 0; a packed field
//    clamps and rounds as packedFieldFromFloat says. LUMINANCE formats clamp every component
//    first.
#include <GL/glext.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "raster/Numeric.h"
#include "state/Context.h"
#include "texture/Unpack.h"

using namespace gl_compat;

namespace {

int componentsOf(GLenum format) {
  switch (format) {
    case GL_RGBA: case GL_BGRA: return 4;
    case GL_RGB: case GL_BGR: return 3;
    case GL_LUMINANCE_ALPHA: return 2;
    case GL_RED: case GL_GREEN: case GL_BLUE: case GL_ALPHA: case GL_LUMINANCE:
    case GL_DEPTH_COMPONENT: case GL_STENCIL_INDEX: return 1;
    default: return 0;
  }
}

bool knownType(GLenum t) {
  PackedLayout pl;
  switch (t) {
    case GL_UNSIGNED_BYTE: case GL_BYTE: case GL_UNSIGNED_SHORT: case GL_SHORT: case GL_UNSIGNED_INT:
    case GL_INT: case GL_FLOAT: case GL_BITMAP: return true;
    default: return packedLayout(t, &pl);
  }
}

// Bytes of one element of a type (a packed type is one element per pixel).
int elementBytes(GLenum type) {
  switch (type) {
    case GL_UNSIGNED_BYTE: case GL_BYTE: case GL_UNSIGNED_BYTE_3_3_2: case GL_UNSIGNED_BYTE_2_3_3_REV: return 1;
    case GL_UNSIGNED_SHORT: case GL_SHORT: case GL_UNSIGNED_SHORT_5_6_5: case GL_UNSIGNED_SHORT_5_6_5_REV:
    case GL_UNSIGNED_SHORT_4_4_4_4: case GL_UNSIGNED_SHORT_4_4_4_4_REV: case GL_UNSIGNED_SHORT_5_5_5_1:
    case GL_UNSIGNED_SHORT_1_5_5_5_REV: return 2;
    default: return 4;
  }
}

// Bytes a pack row occupies (§4.3.2 with §3.6.4's rule): groups of `groupBytes`, elements of
// `elemBytes`, padded to the alignment unless an element is at least that large.
size_t packRowBytes(const PixelStoreModes& p, int width, size_t groupBytes, int elemBytes) {
  const size_t l = size_t(p.rowLength > 0 ? p.rowLength : width);
  const size_t a = size_t(p.alignment);
  const size_t bytes = l * groupBytes;
  return size_t(elemBytes) >= a ? bytes : (bytes + a - 1) / a * a;
}

// Stores the low `bytes` bytes of v, byte-swapped under PACK_SWAP_BYTES.
void storeElement(uint8_t* dst, int bytes, bool swap, uint32_t v) {
  uint8_t b[4];
  if (bytes == 1) b[0] = uint8_t(v);
  else if (bytes == 2) { const uint16_t s = uint16_t(v); std::memcpy(b, &s, 2); }
  else std::memcpy(b, &v, 4);
  if (swap && bytes == 2) std::swap(b[0], b[1]);
  if (swap && bytes == 4) { std::swap(b[0], b[3]); std::swap(b[1], b[2]); }
  std::memcpy(dst, b, size_t(bytes));
}

// A unorm8 colour component into a non-packed type (identity transfer; table 4.7). Unsigned
// widenings replicate bits, which equals rounding c/255 · (2^b − 1); the signed ones halve.
uint32_t colorFromUnorm8(GLenum type, uint8_t c) {
  switch (type) {
    case GL_UNSIGNED_BYTE: return c;
    case GL_BYTE: return uint32_t(c >> 1);
    case GL_UNSIGNED_SHORT: return c * 257u;
    case GL_SHORT: return (c * 257u) >> 1;
    case GL_UNSIGNED_INT: return c * 0x01010101u;
    case GL_INT: return (c * 0x01010101u) >> 1;
    case GL_FLOAT: { const float v = float(c) * (1.0f / 255.0f); uint32_t u; std::memcpy(&u, &v, 4); return u; }
    default: return 0;
  }
}

// Mesa's float -> unorm of `bits` bits (format_utils.h _mesa_float_to_unorm): the product is
// taken in float, rounded half to even, and truncated to the field.
uint32_t floatToUnorm(float f, int bits) {
  const uint32_t max = bits >= 32 ? 0xffffffffu : (1u << bits) - 1u;
  if (!(f >= 0.0f)) return 0;  // negative, NaN
  if (f > 1.0f) return max;
  return uint32_t(uint64_t(int64_t(std::nearbyint(f * float(max)))));
}
// Mesa's float -> snorm (_mesa_float_to_snorm): clamped to ±1, then as above with 2^(b−1) − 1.
uint32_t floatToSnorm(float f, int bits) {
  const int32_t max = int32_t((1u << (bits - 1)) - 1u);
  if (f < -1.0f) return uint32_t(-max);
  if (f > 1.0f) return uint32_t(max);
  if (f != f) return 0;
  return uint32_t(uint64_t(int64_t(std::nearbyint(f * float(max)))));
}

// A float into a packed field of `bits` bits: clamped, then rounded half away from zero — except
// 8-bit fields (UNSIGNED_INT_8_8_8_8*), which the reference converts as unsigned bytes, half to
// even. Probed: 4-bit fields tie half away, 8-bit ones half to even; the 2-, 3-, 5-, 6- and
// 10-bit fields met no tie in the probes, and take the packed rule.
uint32_t packedFieldFromFloat(float f, int bits) {
  if (bits == 8) return floatToUnorm(f, 8);
  const float c = f > 0.0f ? (f < 1.0f ? f : 1.0f) : 0.0f;
  return uint32_t(c * float((1u << bits) - 1u) + 0.5f);
}

// A float colour component into a non-packed type.
uint32_t colorFromFloat(GLenum type, float f) {
  switch (type) {
    case GL_FLOAT: { uint32_t u; std::memcpy(&u, &f, 4); return u; }
    case GL_UNSIGNED_BYTE: return floatToUnorm(f, 8);
    case GL_BYTE: return floatToSnorm(f, 8);
    case GL_UNSIGNED_SHORT: return floatToUnorm(f, 16);
    case GL_SHORT: return floatToSnorm(f, 16);
    case GL_UNSIGNED_INT: return floatToUnorm(f, 32);
    case GL_INT: return floatToSnorm(f, 32);
    default: return 0;
  }
}

// A depth value of `bits` bits into the pack type. Unsigned widenings replicate the high bits
// into the low ones (z24 0x600000 reads 0x60000060 as UNSIGNED_INT, as on the reference).
uint32_t depthOut(GLenum type, uint32_t z, int bits) {
  const uint32_t z32 = bits == 16 ? z * 0x10001u : (z << 8) | (z >> 16);
  switch (type) {
    case GL_UNSIGNED_BYTE: return z32 >> 24;
    case GL_UNSIGNED_SHORT: return z32 >> 16;
    case GL_UNSIGNED_INT: return z32;
    case GL_BYTE: return z32 >> 25;
    case GL_SHORT: return z32 >> 17;
    case GL_INT: return z32 >> 1;
    case GL_FLOAT: {
      const float v = float(double(z) / double(bits == 16 ? 0xffff : 0xffffff));
      uint32_t u;
      std::memcpy(&u, &v, 4);
      return u;
    }
    default: return 0;
  }
}

// A stencil index into the pack type: integers, not normalised (§4.3.2); BYTE keeps the low
// 7 bits, as the reference does (200 reads 72).
uint32_t stencilOut(GLenum type, uint8_t s) {
  if (type == GL_FLOAT) { const float v = float(s); uint32_t u; std::memcpy(&u, &v, 4); return u; }
  return type == GL_BYTE ? s & 0x7fu : s;
}

// The values a colour format reads, from unorm8 R, G, B, A (identity) or floats (transfer).
// Which channel (0..3; 4 = luminance R+G+B) each component of the format reads.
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

// §3.6.4 (Table 3.8): the packed types of 3 components go with RGB only (the reference
// refuses BGR), those of 4 with RGBA and BGRA.
bool packedMatchesFormat(const PackedLayout& pl, GLenum format) {
  if (pl.n == 3) return format == GL_RGB;
  return format == GL_RGBA || format == GL_BGRA;
}

}  // namespace

extern "C" {

GLAPI void GLAPIENTRY glReadPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum format, GLenum type,
                                   GLvoid* pixels) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  const int n = componentsOf(format);
  if (format == GL_COLOR_INDEX && knownType(type)) return ctx->recordError(GL_INVALID_OPERATION);  // RGBA context
  if (!n || !knownType(type)) return ctx->recordError(GL_INVALID_ENUM);
  if (width < 0 || height < 0) return ctx->recordError(GL_INVALID_VALUE);
  Framebuffer& fb = ctx->fb;
  if (format == GL_DEPTH_COMPONENT && !fb.depthBits) return ctx->recordError(GL_INVALID_OPERATION);
  if (format == GL_STENCIL_INDEX && !fb.stencilBits) return ctx->recordError(GL_INVALID_OPERATION);
  PackedLayout pl{};
  const bool packed = packedLayout(type, &pl);
  // BITMAP goes with colour index and stencil formats only; packed types with their formats.
  if (type == GL_BITMAP && format != GL_STENCIL_INDEX) return ctx->recordError(GL_INVALID_ENUM);
  if (packed && !packedMatchesFormat(pl, format)) return ctx->recordError(GL_INVALID_OPERATION);
  if (type == GL_BITMAP) {
    reportMissingOnce("glReadPixels of GL_STENCIL_INDEX as GL_BITMAP");
    return ctx->recordError(GL_INVALID_OPERATION);
  }
  const PixelTransfer& transfer = ctx->st.tex.transfer;
  if (format == GL_DEPTH_COMPONENT && !transfer.depthIdentity()) {
    reportMissingOnce("glReadPixels of depth with GL_DEPTH_SCALE/GL_DEPTH_BIAS");
    return ctx->recordError(GL_INVALID_OPERATION);
  }
  if (!pixels) return;
  const PixelStoreModes& p = ctx->st.pack;
  const bool swap = p.swapBytes != GL_FALSE;
  const int eb = elementBytes(type);
  const size_t groupBytes = size_t(eb) * size_t(packed ? 1 : n);
  const size_t rowBytes = packRowBytes(p, width, groupBytes, eb);
  uint8_t* base = static_cast<uint8_t*>(pixels) + size_t(p.skipRows) * rowBytes + size_t(p.skipPixels) * groupBytes;
  int ch[4] = {0, 0, 0, 0};
  formatChannels(format, ch);
  const bool luminance = format == GL_LUMINANCE || format == GL_LUMINANCE_ALPHA;
  // MAP_COLOR applies to reads too (probed on the reference: an R_TO_R map of one entry 0.5 reads
  // 128 whatever the colour), with the spec's rule map[round(clamp(c) · (size − 1))] on all four
  // components (§3.6.5, §4.3.2), after scale and bias.
  const PixelModeState& pm = ctx->st.pixelMode;
  const bool mapColor = pm.mapColor != GL_FALSE;
  const bool floatPath = format != GL_DEPTH_COMPONENT && format != GL_STENCIL_INDEX &&
                         (luminance || !transfer.colorIdentity() || mapColor);
  // Pixels outside the framebuffer are not written (§4.3.2: their values are undefined).
  const int xa = std::max(x, 0), xb = int(std::min<long long>((long long)x + width, fb.width));
  const int ya = std::max(y, 0), yb = int(std::min<long long>((long long)y + height, fb.height));
  for (int yy = ya; yy < yb; ++yy) {
    uint8_t* row = base + size_t(yy - y) * rowBytes;
    for (int xx = xa; xx < xb; ++xx) {
      const size_t idx = size_t(yy) * size_t(fb.width) + size_t(xx);
      uint8_t* dst = row + size_t(xx - x) * groupBytes;
      if (format == GL_DEPTH_COMPONENT) {
        storeElement(dst, eb, swap, depthOut(type, fb.depthBits == 16 ? fb.depth16[idx] : fb.depth32[idx], fb.depthBits));
        continue;
      }
      if (format == GL_STENCIL_INDEX) {
        storeElement(dst, eb, swap, stencilOut(type, fb.stencil[idx]));
        continue;
      }
      uint8_t c[4];
      std::memcpy(c, &fb.color[idx], 4);
      uint32_t out[4];
      if (floatPath) {
        float f[5];
        for (int k = 0; k < 4; ++k) f[k] = float(c[k]) * (1.0f / 255.0f) * transfer.scale[k] + transfer.bias[k];
        // Luminance formats clamp every component first (the reference clamps the span before
        // it sums R + G + B), FLOAT included.
        auto clamp01 = [](float v) { return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; };
        if (mapColor)
          for (int k = 0; k < 4; ++k) {
            const PixelMapTable& m = ctx->st.pixelMaps.maps[kMapRtoR + k];
            f[k] = m.v[std::clamp(int(std::nearbyint(clamp01(f[k]) * float(m.size - 1))), 0, m.size - 1)];
          }
        if (luminance)
          for (int k = 0; k < 4; ++k) f[k] = clamp01(f[k]);
        f[4] = clamp01(f[0] + f[1] + f[2]);
        for (int i = 0; i < n; ++i)
          out[i] = packed ? packedFieldFromFloat(f[ch[i]], pl.f[i].bits) : colorFromFloat(type, f[ch[i]]);
      } else {
        for (int i = 0; i < n; ++i)
          out[i] = packed ? unormToUnorm(c[ch[i]], 8, pl.f[i].bits) : colorFromUnorm8(type, c[ch[i]]);
      }
      if (packed) {
        uint32_t e = 0;
        for (int i = 0; i < pl.n; ++i) e |= out[i] << pl.f[i].shift;
        storeElement(dst, eb, swap, e);
      } else {
        for (int i = 0; i < n; ++i) storeElement(dst + size_t(i) * size_t(eb), eb, swap, out[i]);
      }
    }
  }
}

}  // extern "C"

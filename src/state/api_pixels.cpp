// src/state/api_pixels.cpp — glClear (GL 1.5 §4.2.3) and glReadPixels (§4.3.2): both work on
// the context's framebuffer, bounded by the scissor (clear) or clipped to the buffer (read).
#include <algorithm>
#include <cstring>

#include "raster/Numeric.h"
#include "state/Context.h"

using namespace gl_compat;

namespace {

// Bytes a pack row occupies, by the rule of §4.3.2 / §3.6.4 (k components, aligned to a).
size_t packRowBytes(const PixelStoreModes& p, int width, int components, int componentSize) {
  const size_t l = size_t(p.rowLength > 0 ? p.rowLength : width);
  const size_t a = size_t(p.alignment);
  const size_t bytes = l * size_t(components) * size_t(componentSize);
  return size_t(componentSize) >= a ? bytes : (bytes + a - 1) / a * a;
}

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
  switch (t) {
    case GL_UNSIGNED_BYTE: case GL_BYTE: case GL_UNSIGNED_SHORT: case GL_SHORT: case GL_UNSIGNED_INT:
    case GL_INT: case GL_FLOAT: case GL_BITMAP: case GL_UNSIGNED_BYTE_3_3_2: case GL_UNSIGNED_BYTE_2_3_3_REV:
    case GL_UNSIGNED_SHORT_5_6_5: case GL_UNSIGNED_SHORT_5_6_5_REV: case GL_UNSIGNED_SHORT_4_4_4_4:
    case GL_UNSIGNED_SHORT_4_4_4_4_REV: case GL_UNSIGNED_SHORT_5_5_5_1: case GL_UNSIGNED_SHORT_1_5_5_5_REV:
    case GL_UNSIGNED_INT_8_8_8_8: case GL_UNSIGNED_INT_8_8_8_8_REV: case GL_UNSIGNED_INT_10_10_10_2:
    case GL_UNSIGNED_INT_2_10_10_10_REV: return true;
    default: return false;
  }
}


int componentBytes(GLenum type) {
  switch (type) {
    case GL_UNSIGNED_BYTE: case GL_BYTE: return 1;
    case GL_UNSIGNED_SHORT: case GL_SHORT: return 2;
    case GL_UNSIGNED_INT: case GL_INT: case GL_FLOAT: return 4;
    default: return 0;  // packed types: not yet
  }
}

// A unorm8 colour component into the pack type (§4.3.2, table 4.7). The unsigned widenings
// replicate bits, which equals rounding c/255 * (2^b - 1); the signed ones halve.
void storeColor(uint8_t* dst, GLenum type, uint8_t c) {
  switch (type) {
    case GL_UNSIGNED_BYTE: *dst = c; break;
    case GL_BYTE: *dst = uint8_t(c >> 1); break;
    case GL_UNSIGNED_SHORT: { const uint16_t v = uint16_t(c * 257u); std::memcpy(dst, &v, 2); break; }
    case GL_SHORT: { const int16_t v = int16_t((c * 257u) >> 1); std::memcpy(dst, &v, 2); break; }
    case GL_UNSIGNED_INT: { const uint32_t v = c * 0x01010101u; std::memcpy(dst, &v, 4); break; }
    case GL_INT: { const int32_t v = int32_t((c * 0x01010101u) >> 1); std::memcpy(dst, &v, 4); break; }
    case GL_FLOAT: { const float v = float(c) / 255.0f; std::memcpy(dst, &v, 4); break; }
    default: break;
  }
}

// A depth value of `bits` bits into the pack type. Unsigned widenings replicate the high bits
// into the low ones (z24 0x600000 reads 0x60000060 as UNSIGNED_INT, as on the reference).
void storeDepth(uint8_t* dst, GLenum type, uint32_t z, int bits) {
  const uint32_t z32 = bits == 16 ? z * 0x10001u : (z << 8) | (z >> 16);
  const double f = double(z) / double(bits == 16 ? 0xffff : 0xffffff);
  switch (type) {
    case GL_UNSIGNED_BYTE: *dst = uint8_t(z32 >> 24); break;
    case GL_UNSIGNED_SHORT: { const uint16_t v = uint16_t(z32 >> 16); std::memcpy(dst, &v, 2); break; }
    case GL_UNSIGNED_INT: std::memcpy(dst, &z32, 4); break;
    case GL_BYTE: *dst = uint8_t(z32 >> 25); break;
    case GL_SHORT: { const int16_t v = int16_t(z32 >> 17); std::memcpy(dst, &v, 2); break; }
    case GL_INT: { const int32_t v = int32_t(z32 >> 1); std::memcpy(dst, &v, 4); break; }
    case GL_FLOAT: { const float v = float(f); std::memcpy(dst, &v, 4); break; }
    default: break;
  }
}

}  // namespace

extern "C" {

GLAPI void GLAPIENTRY glClear(GLbitfield mask) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  const GLbitfield all = GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT;
  if (mask & ~all) return ctx->recordError(GL_INVALID_VALUE);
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
    const uint8_t v = uint8_t(s.clearStencil & 0xff);
    for (int y = y0; y < y1; ++y) {
      const size_t row = size_t(y) * size_t(fb.width);
      std::fill(fb.stencil.begin() + row + x0, fb.stencil.begin() + row + x1, v);
    }
  }
  if ((mask & GL_ACCUM_BUFFER_BIT) && fb.accumBits) clearAccumBuffer(*ctx);
}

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
  if (type == GL_BITMAP) return ctx->recordError(GL_INVALID_ENUM);
  const int csize = componentBytes(type);
  if (format == GL_STENCIL_INDEX || !csize) {
    reportMissingOnce("glReadPixels of stencil or into packed types");
    return ctx->recordError(GL_INVALID_OPERATION);
  }
  if (!pixels) return;
  const PixelStoreModes& p = ctx->st.pack;
  const size_t rowBytes = packRowBytes(p, width, n, csize);
  uint8_t* base = static_cast<uint8_t*>(pixels) + size_t(p.skipRows) * rowBytes +
                  size_t(p.skipPixels) * size_t(n) * size_t(csize);
  // Pixels outside the framebuffer are not written (§4.3.2: their values are undefined).
  const int xa = std::max(x, 0), xb = int(std::min<long long>((long long)x + width, fb.width));
  const int ya = std::max(y, 0), yb = int(std::min<long long>((long long)y + height, fb.height));
  for (int yy = ya; yy < yb; ++yy) {
    uint8_t* row = base + size_t(yy - y) * rowBytes;
    for (int xx = xa; xx < xb; ++xx) {
      const size_t idx = size_t(yy) * size_t(fb.width) + size_t(xx);
      uint8_t* dst = row + size_t(xx - x) * size_t(n) * size_t(csize);
      if (format == GL_DEPTH_COMPONENT) {
        storeDepth(dst, type, fb.depthBits == 16 ? fb.depth16[idx] : fb.depth32[idx], fb.depthBits);
        continue;
      }
      uint8_t c[4];
      std::memcpy(c, &fb.color[idx], 4);
      const uint8_t r = c[0], g = c[1], b = c[2], a = c[3];
      uint8_t v[4];
      switch (format) {
        case GL_RGBA: v[0] = r; v[1] = g; v[2] = b; v[3] = a; break;
        case GL_BGRA: v[0] = b; v[1] = g; v[2] = r; v[3] = a; break;
        case GL_RGB: v[0] = r; v[1] = g; v[2] = b; break;
        case GL_BGR: v[0] = b; v[1] = g; v[2] = r; break;
        case GL_RED: v[0] = r; break;
        case GL_GREEN: v[0] = g; break;
        case GL_BLUE: v[0] = b; break;
        case GL_ALPHA: v[0] = a; break;
        // Luminance reads R+G+B, clamped, as the reference does (SPEC_NOTES 0, §4.3.2).
        case GL_LUMINANCE: v[0] = uint8_t(std::min(255, r + g + b)); break;
        case GL_LUMINANCE_ALPHA: v[0] = uint8_t(std::min(255, r + g + b)); v[1] = a; break;
        default: break;
      }
      for (int k = 0; k < n; ++k) storeColor(dst + k * csize, type, v[k]);
    }
  }
}

}  // extern "C"

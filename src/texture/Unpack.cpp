// src/texture/Unpack.cpp — unpacking client pixels into texture images and packing them back
// (GL 1.5 §3.6.4 and §4.3.2; SPEC_NOTES 4.2/4.3). Every conversion is the reference's, probed
// on Debian's OSMesa (tests/unit/TextureUnpackTest.cpp, conformance/cases/texture_state.cpp).
#include "texture/Unpack.h"

#include "texture/UnpackColorMap.h"

#include <GL/glext.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "raster/Numeric.h"
#include "state/GLState.h"
#include "state/PixelMapState.h"

namespace gl_compat {

namespace {

// Reverses the first `bytes` (1, 2 or 4) bytes of b. Written out because GCC 12 mistakes
// std::reverse on a runtime length for an overflow (-Wstringop-overflow).
inline void reverseBytes(uint8_t b[4], int bytes) {
  if (bytes == 2) std::swap(b[0], b[1]);
  else if (bytes == 4) { std::swap(b[0], b[3]); std::swap(b[1], b[2]); }
}

inline uint32_t maxOf(int bits) { return bits >= 32 ? 0xffffffffu : (1u << bits) - 1u; }

// Which RGBA channel (0..3; 4 = luminance) each component of a client format feeds.
int channelsOf(GLenum format, int ch[4]) {
  switch (format) {
    case GL_RED: ch[0] = 0; return 1;
    case GL_GREEN: ch[0] = 1; return 1;
    case GL_BLUE: ch[0] = 2; return 1;
    case GL_ALPHA: ch[0] = 3; return 1;
    case GL_LUMINANCE: ch[0] = 4; return 1;
    case GL_DEPTH_COMPONENT: ch[0] = 0; return 1;
    case GL_LUMINANCE_ALPHA: ch[0] = 4; ch[1] = 3; return 2;
    case GL_RGB: ch[0] = 0; ch[1] = 1; ch[2] = 2; return 3;
    case GL_BGR: ch[0] = 2; ch[1] = 1; ch[2] = 0; return 3;
    case GL_RGBA: ch[0] = 0; ch[1] = 1; ch[2] = 2; ch[3] = 3; return 4;
    case GL_BGRA: ch[0] = 2; ch[1] = 1; ch[2] = 0; ch[3] = 3; return 4;
    default: return 0;
  }
}

// One source component: its exact value, and for sources of at most 8 bits the unorm8 the
// reference's integer path makes of it (-1 when it takes the float path).
struct Comp {
  double v = 0;
  int u8 = -1;
  bool isFloat = false;
};

uint32_t loadElement(const uint8_t* p, int bytes, bool swap) {
  uint8_t b[4];
  std::memcpy(b, p, size_t(bytes));
  if (swap) reverseBytes(b, bytes);  // SWAP_BYTES: multi-byte elements only (§3.6.4)
  if (bytes == 1) return b[0];
  if (bytes == 2) {
    uint16_t v;
    std::memcpy(&v, b, 2);
    return v;
  }
  uint32_t v;
  std::memcpy(&v, b, 4);
  return v;
}

// Decodes the n components of one pixel at p.
void decodePixel(const uint8_t* p, GLenum type, int n, bool swap, Comp c[4]) {
  PackedLayout pl;
  if (packedLayout(type, &pl)) {
    const uint32_t e = loadElement(p, typeElementBytes(type), swap);
    for (int i = 0; i < pl.n; ++i) {
      const uint32_t x = (e >> pl.f[i].shift) & maxOf(pl.f[i].bits);
      c[i].v = double(x) / double(maxOf(pl.f[i].bits));
      c[i].u8 = pl.f[i].bits <= 8 ? int(unormToUnorm(x, pl.f[i].bits, 8)) : -1;
    }
    return;
  }
  const int s = typeElementBytes(type);
  for (int i = 0; i < n; ++i) {
    const uint32_t e = loadElement(p + size_t(i) * size_t(s), s, swap);
    Comp& k = c[i];
    switch (type) {
      case GL_UNSIGNED_BYTE: k.v = e / 255.0; k.u8 = int(e); break;
      case GL_BYTE: {  // snorm -> unorm: negative is 0, else 7 bits widened (Mesa _mesa_snorm_to_unorm)
        const int x = int8_t(uint8_t(e));
        k.v = x < 0 ? 0.0 : x / 127.0;
        k.u8 = x < 0 ? 0 : int(unormToUnorm(uint32_t(x), 7, 8));
        break;
      }
      case GL_UNSIGNED_SHORT: k.v = e / 65535.0; break;
      case GL_SHORT: { const int x = int16_t(uint16_t(e)); k.v = x < 0 ? 0.0 : x / 32767.0; break; }
      case GL_UNSIGNED_INT: k.v = e / 4294967295.0; break;
      case GL_INT: { const int32_t x = int32_t(e); k.v = x < 0 ? 0.0 : x / 2147483647.0; break; }
      case GL_FLOAT: {
        float f;
        std::memcpy(&f, &e, 4);
        k.v = f;
        k.isFloat = true;
        break;
      }
      default: break;
    }
  }
}

// A component value into b stored bits, returned widened to 8 bits as stored.
uint8_t quantize(const Comp& c, int bits, bool transfer, float scale, float bias) {
  const uint32_t m = maxOf(bits);
  uint32_t q;
  if (!transfer && c.u8 >= 0) {
    q = bits == 8 ? uint32_t(c.u8) : unormToUnorm(uint32_t(c.u8), 8, bits);
  } else if (transfer || c.isFloat) {
    // The float path: scale, bias, clamp (§3.6.5), then round-half-even of the float product.
    float f = float(c.v);
    if (transfer) f = f * scale + bias;
    f = f > 0.0f ? (f < 1.0f ? f : 1.0f) : 0.0f;  // NaN -> 0
    q = uint32_t(roundEven(f * float(m)));
  } else {
    // An exact integer ratio (16/32-bit sources): never a tie, so nearest is unambiguous.
    q = uint32_t(std::nearbyint(std::clamp(c.v, 0.0, 1.0) * double(m)));
  }
  return uint8_t(unormToUnorm(q, bits, 8));
}

// Depth into the stored float: 16 and 24 bits truncate as the reference does (SPEC_NOTES 0:
// 0.5 -> 0x7fffff), 32 bits keep the float.
float quantizeDepth(double z, int bits) {
  z = z > 0.0 ? (z < 1.0 ? z : 1.0) : 0.0;
  if (bits == 32) return float(z);
  const double m = bits == 16 ? 65535.0 : 16777215.0;
  return float(std::trunc(z * m) * (1.0 / m));
}

}  // namespace

bool packedLayout(GLenum type, PackedLayout* out) {
  switch (type) {
    case GL_UNSIGNED_BYTE_3_3_2: *out = {3, {{5, 3}, {2, 3}, {0, 2}}}; return true;
    case GL_UNSIGNED_BYTE_2_3_3_REV: *out = {3, {{0, 3}, {3, 3}, {6, 2}}}; return true;
    case GL_UNSIGNED_SHORT_5_6_5: *out = {3, {{11, 5}, {5, 6}, {0, 5}}}; return true;
    case GL_UNSIGNED_SHORT_5_6_5_REV: *out = {3, {{0, 5}, {5, 6}, {11, 5}}}; return true;
    case GL_UNSIGNED_SHORT_4_4_4_4: *out = {4, {{12, 4}, {8, 4}, {4, 4}, {0, 4}}}; return true;
    case GL_UNSIGNED_SHORT_4_4_4_4_REV: *out = {4, {{0, 4}, {4, 4}, {8, 4}, {12, 4}}}; return true;
    case GL_UNSIGNED_SHORT_5_5_5_1: *out = {4, {{11, 5}, {6, 5}, {1, 5}, {0, 1}}}; return true;
    case GL_UNSIGNED_SHORT_1_5_5_5_REV: *out = {4, {{0, 5}, {5, 5}, {10, 5}, {15, 1}}}; return true;
    case GL_UNSIGNED_INT_8_8_8_8: *out = {4, {{24, 8}, {16, 8}, {8, 8}, {0, 8}}}; return true;
    case GL_UNSIGNED_INT_8_8_8_8_REV: *out = {4, {{0, 8}, {8, 8}, {16, 8}, {24, 8}}}; return true;
    case GL_UNSIGNED_INT_10_10_10_2: *out = {4, {{22, 10}, {12, 10}, {2, 10}, {0, 2}}}; return true;
    case GL_UNSIGNED_INT_2_10_10_10_REV: *out = {4, {{0, 10}, {10, 10}, {20, 10}, {30, 2}}}; return true;
    default: return false;
  }
}

uint32_t unormToUnorm(uint32_t x, int srcBits, int dstBits) {
  if (srcBits == dstBits) return x;
  if (srcBits < dstBits) {  // EXTEND_NORMALIZED_INT: bit replication
    const uint64_t mul = uint64_t(maxOf(dstBits)) / maxOf(srcBits);
    const uint64_t r = dstBits % srcBits ? (x >> (srcBits - dstBits % srcBits)) : 0;
    return uint32_t(uint64_t(x) * mul + r);
  }
  const uint64_t half = (1ull << (srcBits - 1)) - 1;
  return uint32_t((uint64_t(x) * maxOf(dstBits) + half) / maxOf(srcBits));
}

ClientLayout clientLayout(const PixelStoreModes& m, int w, int h, GLenum format, GLenum type, bool threeD) {
  ClientLayout L;
  const bool packed = isPackedType(type);
  const size_t s = size_t(typeElementBytes(type));
  const size_t n = packed ? 1 : size_t(formatComponents(format));
  L.groupBytes = n * s;
  const size_t l = size_t(m.rowLength > 0 ? m.rowLength : w);
  const size_t a = size_t(m.alignment);
  // k = n*l if s >= a, else (a/s) * ceil(s*n*l / a), in components (§3.6.4).
  L.rowBytes = s >= a ? n * l * s : (n * l * s + a - 1) / a * a;
  const size_t rows = size_t(threeD && m.imageHeight > 0 ? m.imageHeight : h);
  L.imageBytes = L.rowBytes * rows;
  L.firstByte = size_t(m.skipPixels) * L.groupBytes + size_t(m.skipRows) * L.rowBytes +
                (threeD ? size_t(m.skipImages) * L.imageBytes : 0);
  return L;
}

namespace {

// MAP_COLOR's lookup of one component (§3.6.5): the index is c · (size − 1) in float, c clamped
// first, rounded half to even as the reference rounds it (probed: (85/255) · 0.5 · 3 = 0.5
// picks entry 0 of a 4-entry map).
float colorMapLookup(const PixelMapTable& m, float c) {
  c = c > 0.0f ? (c < 1.0f ? c : 1.0f) : 0.0f;  // NaN -> 0
  const int i = int(std::nearbyint(c * float(m.size - 1)));
  return m.v[std::clamp(i, 0, m.size - 1)];
}

void unpackWith(const PixelStoreModes& modes, const PixelTransfer& t, const PixelMapTable* maps, GLenum format,
                GLenum type, const void* pixels, int w, int h, int d, TexImage& img, int x0, int y0, int z0,
                bool threeD) {
  const ClientLayout L = clientLayout(modes, w, h, format, type, threeD);
  const uint8_t* base = static_cast<const uint8_t*>(pixels) + L.firstByte;
  const InternalFormat& f = img.fmt;
  int ch[4] = {0, 0, 0, 0};
  const int n = channelsOf(format, ch);
  const bool swap = modes.swapBytes != GL_FALSE;
  const bool transfer = !t.colorIdentity();
  for (int z = 0; z < d; ++z) {
    for (int y = 0; y < h; ++y) {
      const uint8_t* row = base + size_t(z) * L.imageBytes + size_t(y) * L.rowBytes;
      const size_t texel0 = (size_t(z + z0) * size_t(img.height) + size_t(y + y0)) * size_t(img.width) + size_t(x0);
      for (int x = 0; x < w; ++x) {
        Comp c[4];
        decodePixel(row + size_t(x) * L.groupBytes, type, n, swap, c);
        if (f.isDepth()) {
          double z01 = c[0].isFloat ? double(float(c[0].v)) : c[0].v;
          if (!t.depthIdentity()) z01 = double(float(z01) * t.depthScale + t.depthBias);
          img.depthTexels[texel0 + size_t(x)] = quantizeDepth(z01, f.depthBits);
          continue;
        }
        // Conversion to RGBA (§3.6.4): missing R, G, B are 0, missing A is 1; L feeds R, G, B.
        Comp rgba[4];
        rgba[3].v = 1.0;
        rgba[3].u8 = 255;
        rgba[0].u8 = rgba[1].u8 = rgba[2].u8 = 0;
        for (int i = 0; i < n; ++i) {
          if (ch[i] == 4) rgba[0] = rgba[1] = rgba[2] = c[i];
          else rgba[ch[i]] = c[i];
        }
        // Table 3.15: L = R, I = R; then expanded as the sampler returns it (TextureObject.h).
        uint8_t q[4];
        if (maps) {
          // Scale and bias, then the lookup; the mapped value is stored as a float is.
          for (int i = 0; i < 4; ++i) {
            Comp mapped;
            mapped.v = colorMapLookup(maps[i], float(rgba[i].v) * t.scale[i] + t.bias[i]);
            mapped.isFloat = true;
            q[i] = f.bits[i] ? quantize(mapped, f.bits[i], false, 1.0f, 0.0f) : 0;
          }
        } else {
          for (int i = 0; i < 4; ++i)
            q[i] = f.bits[i] ? quantize(rgba[i], f.bits[i], transfer, t.scale[i], t.bias[i]) : 0;
        }
        uint8_t* out = &img.texels[(texel0 + size_t(x)) * 4];
        switch (f.base) {
          case GL_ALPHA: out[0] = out[1] = out[2] = 0; out[3] = q[3]; break;
          case GL_LUMINANCE: out[0] = out[1] = out[2] = q[0]; out[3] = 255; break;
          case GL_LUMINANCE_ALPHA: out[0] = out[1] = out[2] = q[0]; out[3] = q[3]; break;
          case GL_INTENSITY: out[0] = out[1] = out[2] = out[3] = q[0]; break;
          case GL_RGB: out[0] = q[0]; out[1] = q[1]; out[2] = q[2]; out[3] = 255; break;
          default: std::memcpy(out, q, 4); break;
        }
      }
    }
  }
}

}  // namespace

void unpackImage(const PixelStoreModes& modes, const PixelTransfer& t, GLenum format, GLenum type,
                 const void* pixels, int w, int h, int d, TexImage& img, int x0, int y0, int z0, bool threeD) {
  unpackWith(modes, t, nullptr, format, type, pixels, w, h, d, img, x0, y0, z0, threeD);
}

void unpackImageMapped(const PixelStoreModes& modes, const PixelTransfer& t, const PixelMapTable* rgbaMaps,
                       GLenum format, GLenum type, const void* pixels, int w, int h, int d, TexImage& img, int x0,
                       int y0, int z0, bool threeD) {
  unpackWith(modes, t, rgbaMaps, format, type, pixels, w, h, d, img, x0, y0, z0, threeD);
}

void clearImage(TexImage& img) {
  const size_t n = size_t(img.width) * size_t(img.height) * size_t(img.depth);
  if (img.fmt.isDepth()) img.depthTexels.assign(n, 0.0f);
  else img.texels.assign(n * 4, 0);
}

namespace {

void storeElement(uint8_t* p, int bytes, bool swap, uint32_t v) {
  uint8_t b[4];
  if (bytes == 1) b[0] = uint8_t(v);
  else if (bytes == 2) { const uint16_t s = uint16_t(v); std::memcpy(b, &s, 2); }
  else std::memcpy(b, &v, 4);
  if (swap) reverseBytes(b, bytes);
  std::memcpy(p, b, size_t(bytes));
}

// One stored component (q of `bits`, or a float for luminance sums) into a client type.
uint32_t convertOut(GLenum type, uint32_t q, int bits, bool useFloat, float fv) {
  auto fromFloatUnorm = [&](int b) { return uint32_t(roundEven(std::clamp(fv, 0.0f, 1.0f) * float(maxOf(b)))); };
  switch (type) {
    case GL_UNSIGNED_BYTE: return useFloat ? fromFloatUnorm(8) : unormToUnorm(q, bits, 8);
    case GL_BYTE: return useFloat ? fromFloatUnorm(7) : unormToUnorm(q, bits, 7);  // unorm -> snorm
    case GL_UNSIGNED_SHORT: return useFloat ? fromFloatUnorm(16) : unormToUnorm(q, bits, 16);
    case GL_SHORT: return useFloat ? fromFloatUnorm(15) : unormToUnorm(q, bits, 15);
    case GL_UNSIGNED_INT:
      return useFloat ? uint32_t(std::llround(double(std::clamp(fv, 0.0f, 1.0f)) * 4294967295.0)) : unormToUnorm(q, bits, 32);
    case GL_INT:
      return useFloat ? uint32_t(std::llround(double(std::clamp(fv, 0.0f, 1.0f)) * 2147483647.0)) : unormToUnorm(q, bits, 31);
    case GL_FLOAT: {
      const float f = useFloat ? std::clamp(fv, 0.0f, 1.0f) : float(q) * (1.0f / float(maxOf(bits)));
      uint32_t u;
      std::memcpy(&u, &f, 4);
      return u;
    }
    default: return 0;
  }
}

// Depth float into a client type, with the reference's truncating FLOAT_TO_* macros.
uint32_t depthOut(GLenum type, float z) {
  switch (type) {
    case GL_UNSIGNED_BYTE: return uint32_t(int32_t(z * 255.0f));
    case GL_BYTE: return uint32_t((int32_t(255.0f * z) - 1) / 2);
    case GL_UNSIGNED_SHORT: return uint32_t(z * 65535.0f);
    case GL_SHORT: return uint32_t((int32_t(65535.0f * z) - 1) / 2);
    case GL_UNSIGNED_INT: return uint32_t(double(z) * 4294967295.0);
    case GL_INT: return uint32_t(int32_t(2147483647.0 * double(z)));
    case GL_FLOAT: { uint32_t u; std::memcpy(&u, &z, 4); return u; }
    default: return 0;
  }
}

}  // namespace

void packImage(const PixelStoreModes& modes, const TexImage& img, GLenum format, GLenum type, void* pixels,
               bool threeD) {
  const int w = img.width, h = img.height, d = img.depth;
  const ClientLayout L = clientLayout(modes, w, h, format, type, threeD);
  uint8_t* base = static_cast<uint8_t*>(pixels) + L.firstByte;
  int ch[4] = {0, 0, 0, 0};
  const int n = channelsOf(format, ch);
  const bool swap = modes.swapBytes != GL_FALSE;
  const InternalFormat& f = img.fmt;
  const int s = typeElementBytes(type);
  PackedLayout pl;
  const bool packed = packedLayout(type, &pl);
  // Readback representation (the reference's): L and I textures read (L, 0, 0, 1), ALPHA
  // (0, 0, 0, A); the stored bits of each channel, for exact widening.
  int bits[4];
  for (int i = 0; i < 4; ++i) bits[i] = f.bits[i] ? f.bits[i] : 8;
  const bool lumSource = f.base == GL_LUMINANCE || f.base == GL_LUMINANCE_ALPHA || f.base == GL_INTENSITY;
  for (int z = 0; z < d; ++z) {
    for (int y = 0; y < h; ++y) {
      uint8_t* row = base + size_t(z) * L.imageBytes + size_t(y) * L.rowBytes;
      const size_t texel0 = (size_t(z) * size_t(h) + size_t(y)) * size_t(w);
      for (int x = 0; x < w; ++x) {
        uint8_t* dst = row + size_t(x) * L.groupBytes;
        if (f.isDepth()) {
          storeElement(dst, s, swap, depthOut(type, img.depthTexels[texel0 + size_t(x)]));
          continue;
        }
        const uint8_t* t = &img.texels[(texel0 + size_t(x)) * 4];
        uint32_t q[4];
        for (int i = 0; i < 4; ++i) q[i] = unormToUnorm(t[i], 8, bits[i]);
        if (lumSource) q[1] = q[2] = 0;
        if (f.base == GL_ALPHA) q[0] = 0;
        if (f.base == GL_INTENSITY || !f.bits[3]) q[3] = maxOf(bits[3]);
        uint32_t out[4];
        for (int i = 0; i < n; ++i) {
          const int c = ch[i];
          const int outBits = packed ? pl.f[i].bits : 0;
          if (c == 4) {
            // LUMINANCE from an RGB(A) texture is R + G + B, clamped (the reference's pack
            // rule); from L, LA and I textures it is their L (G and B read 0).
            const float lum = float(q[0]) * (1.0f / float(maxOf(bits[0]))) +
                              float(q[1]) * (1.0f / float(maxOf(bits[1]))) +
                              float(q[2]) * (1.0f / float(maxOf(bits[2])));
            if (lumSource) out[i] = packed ? unormToUnorm(q[0], bits[0], outBits) : convertOut(type, q[0], bits[0], false, 0);
            else out[i] = packed ? uint32_t(roundEven(std::min(lum, 1.0f) * float(maxOf(outBits))))
                                 : convertOut(type, 0, 8, true, lum);
          } else {
            out[i] = packed ? unormToUnorm(q[c], bits[c], outBits) : convertOut(type, q[c], bits[c], false, 0);
          }
        }
        if (packed) {
          uint32_t e = 0;
          for (int i = 0; i < pl.n; ++i) e |= out[i] << pl.f[i].shift;
          storeElement(dst, s, swap, e);
        } else {
          for (int i = 0; i < n; ++i) storeElement(dst + size_t(i) * size_t(s), s, swap, out[i]);
        }
      }
    }
  }
}

}  // namespace gl_compat

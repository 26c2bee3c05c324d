// src/glu/GluMipmapPixels.cpp — the pixel-level facts of SGI's GLU mipmap code (GLU 1.3 §3):
// legal formats and types, group sizes, the pixel-store snapshot, x86-64 conversion
// semantics, packed-pixel extract/shove, and the 16-bit working images that gluScaleImage,
// the 1D and bitmap builders and 3D rescaling go through (fill_image / empty_image).
// Facts from Mesa's src/glu/sgi/libutil/mipmap.c (SPEC_NOTES 4.1); the code is our own.
#include <GL/glu.h>

#include <cmath>
#include <cstring>

#include "glu/GluMipmap.h"

namespace gl_compat::glu {

void Span::read(ptrdiff_t off, void* out, size_t bytes) const {
  std::memset(out, 0, bytes);
  if (!p || off < 0 || size_t(off) + bytes > n) return;
  std::memcpy(out, p + off, bytes);
}

StoreModes retrieveStoreModes() {
  StoreModes m;
  glGetIntegerv(GL_UNPACK_ALIGNMENT, &m.unpackAlignment);
  glGetIntegerv(GL_UNPACK_ROW_LENGTH, &m.unpackRowLength);
  glGetIntegerv(GL_UNPACK_SKIP_ROWS, &m.unpackSkipRows);
  glGetIntegerv(GL_UNPACK_SKIP_PIXELS, &m.unpackSkipPixels);
  glGetIntegerv(GL_UNPACK_LSB_FIRST, &m.unpackLsbFirst);
  glGetIntegerv(GL_UNPACK_SWAP_BYTES, &m.unpackSwapBytes);
  glGetIntegerv(GL_UNPACK_SKIP_IMAGES, &m.unpackSkipImages);
  glGetIntegerv(GL_UNPACK_IMAGE_HEIGHT, &m.unpackImageHeight);
  glGetIntegerv(GL_PACK_ALIGNMENT, &m.packAlignment);
  glGetIntegerv(GL_PACK_ROW_LENGTH, &m.packRowLength);
  glGetIntegerv(GL_PACK_SKIP_ROWS, &m.packSkipRows);
  glGetIntegerv(GL_PACK_SKIP_PIXELS, &m.packSkipPixels);
  glGetIntegerv(GL_PACK_LSB_FIRST, &m.packLsbFirst);
  glGetIntegerv(GL_PACK_SWAP_BYTES, &m.packSwapBytes);
  glGetIntegerv(GL_PACK_SKIP_IMAGES, &m.packSkipImages);
  glGetIntegerv(GL_PACK_IMAGE_HEIGHT, &m.packImageHeight);
  // A context that answers nothing (none current) leaves the defaults; alignment 0 would
  // divide by zero below.
  if (m.unpackAlignment <= 0) m.unpackAlignment = 4;
  if (m.packAlignment <= 0) m.packAlignment = 4;
  return m;
}

void restoreUnpackModes(const StoreModes& m, bool threeD) {
  glPixelStorei(GL_UNPACK_ALIGNMENT, m.unpackAlignment);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, m.unpackSkipRows);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, m.unpackSkipPixels);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, m.unpackRowLength);
  glPixelStorei(GL_UNPACK_SWAP_BYTES, m.unpackSwapBytes);
  if (threeD) {
    glPixelStorei(GL_UNPACK_SKIP_IMAGES, m.unpackSkipImages);
    glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, m.unpackImageHeight);
  }
}

bool legalFormat(GLenum f) {
  switch (f) {
    case GL_COLOR_INDEX: case GL_STENCIL_INDEX: case GL_DEPTH_COMPONENT: case GL_RED: case GL_GREEN:
    case GL_BLUE: case GL_ALPHA: case GL_RGB: case GL_RGBA: case GL_LUMINANCE: case GL_LUMINANCE_ALPHA:
    case GL_BGR: case GL_BGRA:
      return true;
    default: return false;
  }
}

bool isPackedType(GLenum t) { return packedComponents(t) != 0; }

bool legalType(GLenum t) {
  switch (t) {
    case GL_BITMAP: case GL_BYTE: case GL_UNSIGNED_BYTE: case GL_SHORT: case GL_UNSIGNED_SHORT: case GL_INT:
    case GL_UNSIGNED_INT: case GL_FLOAT:
      return true;
    default: return isPackedType(t);
  }
}

bool packedTypeMatches(GLenum format, GLenum type) {
  const int n = packedComponents(type);
  if (n == 0) return true;
  if (n == 3) return format == GL_RGB;  // GLU accepts RGB only (not BGR) for 3_3_2 and 5_6_5
  return format == GL_RGBA || format == GL_BGRA;
}

int elementsPerGroup(GLenum format, GLenum type) {
  if (isPackedType(type)) return 1;
  switch (format) {
    case GL_RGB: case GL_BGR: return 3;
    case GL_LUMINANCE_ALPHA: return 2;
    case GL_RGBA: case GL_BGRA: return 4;
    default: return 1;
  }
}

double bytesPerElement(GLenum type) {
  switch (type) {
    case GL_BITMAP: return 1.0 / 8.0;
    case GL_UNSIGNED_BYTE: case GL_BYTE: case GL_UNSIGNED_BYTE_3_3_2: case GL_UNSIGNED_BYTE_2_3_3_REV: return 1;
    case GL_UNSIGNED_SHORT: case GL_SHORT: return 2;
    default: return isPackedType(type) ? packedBytes(type) : 4;
  }
}

bool isIndexFormat(GLenum format) { return format == GL_COLOR_INDEX || format == GL_STENCIL_INDEX; }

long long imageSize(int w, int h, GLenum format, GLenum type) {
  const long long comps = elementsPerGroup(format, type);
  // bytes_per_row is an int in GLU: float * int truncated.
  const long long row = type == GL_BITMAP ? (w + 7) / 8 : (long long)(bytesPerElement(type) * w);
  return row * h * comps;
}

int32_t cvtt32(double v) {
  if (!(v > -2147483649.0 && v < 2147483648.0)) return INT32_MIN;
  return int32_t(v);
}
int64_t cvtt64(double v) {
  if (!(v > -9223372036854775808.0 && v < 9223372036854775808.0)) return INT64_MIN;
  return int64_t(v);
}

// ---- packed pixels --------------------------------------------------------------------------

namespace {
struct PackedField {
  uint8_t shift, bits;
};
struct PackedInfo {
  int n = 0, bytes = 0;
  PackedField f[4]{};
  bool doubleMultiply = false;  // shove233rev and shove565rev multiply by 7.0 / 31.0 (double)
};
PackedInfo packedInfo(GLenum t) {
  switch (t) {
    case GL_UNSIGNED_BYTE_3_3_2: return {3, 1, {{5, 3}, {2, 3}, {0, 2}}, false};
    case GL_UNSIGNED_BYTE_2_3_3_REV: return {3, 1, {{0, 3}, {3, 3}, {6, 2}}, true};
    case GL_UNSIGNED_SHORT_5_6_5: return {3, 2, {{11, 5}, {5, 6}, {0, 5}}, false};
    case GL_UNSIGNED_SHORT_5_6_5_REV: return {3, 2, {{0, 5}, {5, 6}, {11, 5}}, true};
    case GL_UNSIGNED_SHORT_4_4_4_4: return {4, 2, {{12, 4}, {8, 4}, {4, 4}, {0, 4}}, false};
    case GL_UNSIGNED_SHORT_4_4_4_4_REV: return {4, 2, {{0, 4}, {4, 4}, {8, 4}, {12, 4}}, false};
    case GL_UNSIGNED_SHORT_5_5_5_1: return {4, 2, {{11, 5}, {6, 5}, {1, 5}, {0, 1}}, false};
    case GL_UNSIGNED_SHORT_1_5_5_5_REV: return {4, 2, {{0, 5}, {5, 5}, {10, 5}, {15, 1}}, false};
    case GL_UNSIGNED_INT_8_8_8_8: return {4, 4, {{24, 8}, {16, 8}, {8, 8}, {0, 8}}, false};
    case GL_UNSIGNED_INT_8_8_8_8_REV: return {4, 4, {{0, 8}, {8, 8}, {16, 8}, {24, 8}}, false};
    case GL_UNSIGNED_INT_10_10_10_2: return {4, 4, {{22, 10}, {12, 10}, {2, 10}, {0, 2}}, false};
    case GL_UNSIGNED_INT_2_10_10_10_REV: return {4, 4, {{0, 10}, {10, 10}, {20, 10}, {30, 2}}, false};
    default: return {};
  }
}
}  // namespace

int packedComponents(GLenum t) { return packedInfo(t).n; }
int packedBytes(GLenum t) { return packedInfo(t).bytes; }

void extractPacked(GLenum t, uint32_t px, float out[4]) {
  const PackedInfo pi = packedInfo(t);
  for (int i = 0; i < pi.n; ++i) {
    const uint32_t field = (px >> pi.f[i].shift) & ((1u << pi.f[i].bits) - 1u);
    // (float)field / 7.0: the division is in double; a 1-bit alpha is not divided.
    out[i] = pi.f[i].bits == 1 ? float(field) : float(double(float(field)) / double((1u << pi.f[i].bits) - 1u));
  }
}

uint32_t shovePacked(GLenum t, const float c[4]) {
  const PackedInfo pi = packedInfo(t);
  uint32_t v = 0;
  for (int i = 0; i < pi.n; ++i) {
    const uint32_t m = (1u << pi.f[i].bits) - 1u;
    double x;
    if (pi.f[i].bits == 1) x = double(c[i]) + 0.5;
    else if (pi.doubleMultiply) x = double(c[i]) * double(m) + 0.5;
    else x = double(c[i] * float(m)) + 0.5;
    // (GLubyte)/(GLushort)/(GLuint) of the double, then shifted and masked.
    uint32_t q = pi.bytes == 1 ? toU8(x) : pi.bytes == 2 ? toU16(x) : toU32(x);
    v |= (q << pi.f[i].shift) & (m << pi.f[i].shift);
  }
  return v;
}

// ---- 16-bit images ------------------------------------------------------------------------

namespace {
struct Layout {
  long long rowBytes, imageBytes, start;
  int groupBytes, elemBytes, comps;
};
Layout layoutOf(GLint alignment, GLint rowLength, GLint skipRows, GLint skipPixels, GLint skipImages,
                GLint imageHeight, int w, int h, GLenum format, GLenum type, bool threeD) {
  Layout L{};
  L.comps = elementsPerGroup(format, type);
  const long long groupsPerLine = rowLength > 0 ? rowLength : w;
  if (type == GL_BITMAP) {
    L.rowBytes = (groupsPerLine * L.comps + 7) / 8;
    L.elemBytes = 0;
    L.groupBytes = 0;
  } else {
    L.elemBytes = int(bytesPerElement(type));
    L.groupBytes = L.elemBytes * L.comps;
    L.rowBytes = groupsPerLine * L.groupBytes;
  }
  if (const long long pad = L.rowBytes % alignment) L.rowBytes += alignment - pad;
  const long long rowsPerImage = threeD && imageHeight > 0 ? imageHeight : h;
  L.imageBytes = rowsPerImage * L.rowBytes;
  L.start = skipRows * L.rowBytes + (type == GL_BITMAP ? skipPixels * L.comps / 8 : skipPixels * L.groupBytes) +
            (threeD ? skipImages * L.imageBytes : 0);
  return L;
}

uint32_t loadSwapped(const Span& s, long long off, int bytes, bool swap) {
  uint8_t b[4] = {0, 0, 0, 0};
  s.read(off, b, size_t(bytes));
  if (swap) {
    if (bytes == 2) std::swap(b[0], b[1]);
    if (bytes == 4) { std::swap(b[0], b[3]); std::swap(b[1], b[2]); }
  }
  uint32_t v = 0;
  std::memcpy(&v, b, size_t(bytes));
  return v;
}
}  // namespace

void fillImage(const StoreModes& m, int w, int h, int d, GLenum format, GLenum type, Span data, uint16_t* out,
               bool threeD) {
  const Layout L = layoutOf(m.unpackAlignment, m.unpackRowLength, m.unpackSkipRows, m.unpackSkipPixels,
                            m.unpackSkipImages, m.unpackImageHeight, w, h, format, type, threeD);
  const bool index = isIndexFormat(format);
  const long long perLine = (long long)w * L.comps;
  if (type == GL_BITMAP) {
    for (int i = 0; i < h; ++i) {
      long long byte = L.start + i * L.rowBytes;
      int bit = int((m.unpackSkipPixels * L.comps) % 8);
      for (long long j = 0; j < perLine; ++j) {
        const uint8_t v = data.u8(byte);
        const bool set = m.unpackLsbFirst ? (v & (1 << bit)) : (v & (1 << (7 - bit)));
        *out++ = set ? (index ? 1 : 65535) : 0;
        if (++bit == 8) { bit = 0; ++byte; }
      }
    }
    return;
  }
  const bool swap = m.unpackSwapBytes && L.elemBytes > 1;
  for (int z = 0; z < d; ++z) {
    for (int i = 0; i < h; ++i) {
      long long p = L.start + z * L.imageBytes + i * L.rowBytes;
      for (long long j = 0; j < perLine; ++j, p += L.elemBytes) {
        if (isPackedType(type)) {
          // extractXXX reads natively: GLU's swap macros do nothing on little-endian.
          float c[4];
          extractPacked(type, loadSwapped(data, p, packedBytes(type), false), c);
          for (int k = 0; k < packedComponents(type); ++k) *out++ = toU16(double(c[k] * 65535.0f));
          continue;
        }
        switch (type) {
          case GL_UNSIGNED_BYTE: *out++ = index ? data.u8(p) : uint16_t(data.u8(p) * 257); break;
          case GL_BYTE: {
            const int v = int8_t(data.u8(p));
            *out++ = uint16_t(index ? v : v * 516);  // "rough approx", wrapping as GLU's does
            break;
          }
          case GL_UNSIGNED_SHORT: *out++ = uint16_t(loadSwapped(data, p, 2, swap)); break;
          case GL_SHORT: {
            const int v = int16_t(uint16_t(loadSwapped(data, p, 2, swap)));
            *out++ = uint16_t(index ? v : v * 2);
            break;
          }
          case GL_FLOAT: {
            const uint32_t u = loadSwapped(data, p, 4, swap);
            float f;
            std::memcpy(&f, &u, 4);
            *out++ = toU16(double(index ? f : 65535.0f * f));
            break;
          }
          case GL_UNSIGNED_INT: {
            const uint32_t u = loadSwapped(data, p, 4, swap);
            *out++ = uint16_t(index ? u : u >> 16);
            break;
          }
          case GL_INT: {
            const int32_t v = int32_t(loadSwapped(data, p, 4, swap));
            *out++ = uint16_t(index ? v : (v >> 15));
            break;
          }
          default: *out++ = 0; break;
        }
      }
    }
  }
}

void emptyImage(const StoreModes& m, int w, int h, int d, GLenum format, GLenum type, const uint16_t* in,
                uint8_t* out, size_t outBytes, bool threeD) {
  const Layout L = layoutOf(m.packAlignment, m.packRowLength, m.packSkipRows, m.packSkipPixels, m.packSkipImages,
                            m.packImageHeight, w, h, format, type, threeD);
  const bool index = isIndexFormat(format);
  const long long perLine = (long long)w * L.comps;
  auto put = [&](long long off, const void* src, int bytes, bool swap) {
    uint8_t b[4];
    std::memcpy(b, src, size_t(bytes));
    if (swap && bytes == 2) std::swap(b[0], b[1]);
    if (swap && bytes == 4) { std::swap(b[0], b[3]); std::swap(b[1], b[2]); }
    if (off >= 0 && size_t(off) + size_t(bytes) <= outBytes) std::memcpy(out + off, b, size_t(bytes));
  };
  if (type == GL_BITMAP) {
    for (int i = 0; i < h; ++i) {
      long long byte = L.start + i * L.rowBytes;
      int bit = int((m.packSkipPixels * L.comps) % 8);
      for (long long j = 0; j < perLine; ++j) {
        const bool set = index ? (*in & 1) : (*in > 32767);
        ++in;
        if (byte >= 0 && size_t(byte) < outBytes) {
          const uint8_t mask = uint8_t(m.packLsbFirst ? (1 << bit) : (1 << (7 - bit)));
          out[byte] = set ? uint8_t(out[byte] | mask) : uint8_t(out[byte] & ~mask);
        }
        if (++bit == 8) { bit = 0; ++byte; }
      }
    }
    return;
  }
  const bool swap = m.packSwapBytes && L.elemBytes > 1;
  for (int z = 0; z < d; ++z) {
    for (int i = 0; i < h; ++i) {
      long long p = L.start + z * L.imageBytes + i * L.rowBytes;
      for (long long j = 0; j < perLine; ++j, p += L.elemBytes) {
        if (isPackedType(type)) {
          float c[4] = {0, 0, 0, 0};
          for (int k = 0; k < packedComponents(type); ++k) c[k] = float(double(*in++) / 65535.0);
          const uint32_t v = shovePacked(type, c);
          const int bytes = packedBytes(type);
          if (bytes == 1) { const uint8_t b = uint8_t(v); put(p, &b, 1, false); }
          else if (bytes == 2) { const uint16_t s = uint16_t(v); put(p, &s, 2, swap); }
          else put(p, &v, 4, swap);
          continue;
        }
        const uint16_t v = *in++;
        switch (type) {
          case GL_UNSIGNED_BYTE: { const uint8_t b = uint8_t(index ? v : v >> 8); put(p, &b, 1, false); break; }
          case GL_BYTE: { const uint8_t b = uint8_t(index ? v : v >> 9); put(p, &b, 1, false); break; }
          case GL_UNSIGNED_SHORT: put(p, &v, 2, swap); break;
          case GL_SHORT: { const uint16_t s = uint16_t(index ? v : v >> 1); put(p, &s, 2, swap); break; }
          case GL_FLOAT: { const float f = index ? float(v) : float(v) / 65535.0f; put(p, &f, 4, swap); break; }
          case GL_UNSIGNED_INT: { const uint32_t u = index ? v : uint32_t(v) * 65537u; put(p, &u, 4, swap); break; }
          case GL_INT: { const uint32_t u = index ? v : (uint32_t(v) * 65537u) / 2; put(p, &u, 4, swap); break; }
          default: break;
        }
      }
    }
  }
}

}  // namespace gl_compat::glu

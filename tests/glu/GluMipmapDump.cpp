// tests/glu/GluMipmapDump.cpp — one program, built twice (cmake/DualBuild.cmake): against
// gl_compat and against Debian's OSMesa + libGLU. It uploads many images through gluBuild*
// Mipmaps / gluBuild2DMipmapLevels / gluScaleImage and writes every resulting level, read back
// with glGetTexImage, to one file; glu_mipmaps_bytewise (GluMipmapCompare.cpp) then demands
// the two files be byte-identical. Cases: sizes 1x1 .. 640x480 (odd, NPOT, 5x3, 8x2, 3x7),
// RGB/RGBA/LUMINANCE/LUMINANCE_ALPHA/ALPHA, the plain and packed types, UNPACK_ALIGNMENT
// 1/2/4/8, ROW_LENGTH, SKIP_PIXELS, SKIP_ROWS, SWAP_BYTES for 16-bit types, base/max levels,
// gluScaleImage outputs, and the GLU return codes and UNPACK_* state after each call.
//
// Skipped on purpose: uploads where Debian's GLU itself reads uninitialised heap (a resized
// level 0 whose tight rows are not a multiple of UNPACK_ALIGNMENT: SPEC_NOTES 4.1's GLU
// uploads them with the client's alignment still set).
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace {

FILE* out = nullptr;

void record(const std::string& name, int level, int w, int h, const std::vector<uint8_t>& bytes) {
  const uint32_t n = uint32_t(name.size()), sz = uint32_t(bytes.size());
  const int32_t hdr[3] = {level, w, h};
  std::fwrite(&n, 4, 1, out);
  std::fwrite(name.data(), 1, n, out);
  std::fwrite(hdr, 4, 3, out);
  std::fwrite(&sz, 4, 1, out);
  if (sz) std::fwrite(bytes.data(), 1, sz, out);
}
void recordValue(const std::string& name, int value) {
  std::vector<uint8_t> b(4);
  std::memcpy(b.data(), &value, 4);
  record(name, -1, 0, 0, b);
}

uint32_t rngState = 12345;
uint8_t rnd() {
  rngState = rngState * 1664525u + 1013904223u;
  return uint8_t(rngState >> 24);
}

int nearestPow(int v) {
  int i = 1;
  for (;; v >>= 1, i *= 2) {
    if (v == 1) return i;
    if (v == 3) return i * 4;
  }
}

struct Store {
  int alignment = 4, rowLength = 0, skipPixels = 0, skipRows = 0, swap = 0;
};
void applyStore(const Store& s) {
  glPixelStorei(GL_UNPACK_ALIGNMENT, s.alignment);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, s.rowLength);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, s.skipPixels);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, s.skipRows);
  glPixelStorei(GL_UNPACK_SWAP_BYTES, s.swap);
}
void recordStore(const std::string& name) {
  const GLenum p[5] = {GL_UNPACK_ALIGNMENT, GL_UNPACK_ROW_LENGTH, GL_UNPACK_SKIP_PIXELS, GL_UNPACK_SKIP_ROWS,
                       GL_UNPACK_SWAP_BYTES};
  for (int i = 0; i < 5; ++i) {
    GLint v = -1;
    glGetIntegerv(p[i], &v);
    recordValue(name + "/unpack" + std::to_string(i), v);
  }
}

int comps(GLenum format) {
  switch (format) {
    case GL_RGB: case GL_BGR: return 3;
    case GL_RGBA: case GL_BGRA: return 4;
    case GL_LUMINANCE_ALPHA: return 2;
    default: return 1;
  }
}
int typeBytes(GLenum type) {
  switch (type) {
    case GL_UNSIGNED_BYTE: case GL_BYTE: case GL_UNSIGNED_BYTE_3_3_2: return 1;
    case GL_UNSIGNED_SHORT: case GL_SHORT: case GL_UNSIGNED_SHORT_5_6_5: case GL_UNSIGNED_SHORT_4_4_4_4:
    case GL_UNSIGNED_SHORT_5_5_5_1: return 2;
    default: return 4;
  }
}
bool packed(GLenum type) {
  return type == GL_UNSIGNED_BYTE_3_3_2 || type == GL_UNSIGNED_SHORT_5_6_5 || type == GL_UNSIGNED_SHORT_4_4_4_4 ||
         type == GL_UNSIGNED_SHORT_5_5_5_1 || type == GL_UNSIGNED_INT_8_8_8_8_REV;
}

// Client image of w x h (x d) under `s`, random contents (floats in [0, 1]).
std::vector<uint8_t> makeImage(int w, int h, int d, GLenum format, GLenum type, const Store& s) {
  const int group = (packed(type) ? 1 : comps(format)) * typeBytes(type);
  const int perLine = s.rowLength > 0 ? s.rowLength : w;
  int row = perLine * group;
  if (row % s.alignment) row += s.alignment - row % s.alignment;
  const size_t bytes = size_t(row) * size_t(h + s.skipRows) * size_t(d) + size_t(s.skipPixels * group) + 64;
  std::vector<uint8_t> img(bytes);
  if (type == GL_FLOAT) {
    for (size_t i = 0; i + 4 <= bytes; i += 4) {
      const float f = float(rnd()) / 255.0f;
      std::memcpy(&img[i], &f, 4);
    }
  } else {
    for (auto& b : img) b = rnd();
  }
  return img;
}

GLenum internalFor(GLenum format) {
  switch (format) {
    case GL_RGB: case GL_BGR: return GL_RGB8;
    case GL_LUMINANCE: return GL_LUMINANCE8;
    case GL_LUMINANCE_ALPHA: return GL_LUMINANCE8_ALPHA8;
    case GL_ALPHA: return GL_ALPHA8;
    default: return GL_RGBA8;
  }
}

void dumpLevels(const std::string& name, GLenum target) {
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  for (int level = 0; level < 16; ++level) {
    GLint w = 0, h = 0, d = 0;
    glGetTexLevelParameteriv(target, level, GL_TEXTURE_WIDTH, &w);
    glGetTexLevelParameteriv(target, level, GL_TEXTURE_HEIGHT, &h);
    glGetTexLevelParameteriv(target, level, GL_TEXTURE_DEPTH, &d);
    if (w == 0) {
      record(name, level, 0, 0, {});
      continue;
    }
    std::vector<uint8_t> px(size_t(w) * size_t(h) * size_t(d) * 4 + 16, 0xEE);
    glGetTexImage(target, level, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
    px.resize(size_t(w) * size_t(h) * size_t(d) * 4);
    record(name, level, w, h * d, px);
  }
}

// Would the reference GLU read uninitialised memory for this 2D build?
bool referenceReadsGarbage(int w, int h, GLenum format, GLenum type, int alignment) {
  const int nw = nearestPow(w), nh = nearestPow(h);
  if (nw == w && nh == h) return false;
  const int group = (packed(type) ? 1 : comps(format)) * typeBytes(type);
  return nh > 1 && (nw * group) % alignment != 0;
}

int caseCount = 0;

void build2D(int w, int h, GLenum format, GLenum type, const Store& s, bool levels = false, int base = 0, int max = 0) {
  if (!levels && referenceReadsGarbage(w, h, format, type, s.alignment)) return;
  char buf[160];
  std::snprintf(buf, sizeof buf, "2d_%dx%d_f%04x_t%04x_a%d_rl%d_sp%d_sr%d_sw%d%s%d_%d", w, h, format, type, s.alignment,
                s.rowLength, s.skipPixels, s.skipRows, s.swap, levels ? "_levels" : "", base, max);
  const std::string name = buf;
  std::vector<uint8_t> img = makeImage(w, h, 1, format, type, s);
  GLuint tex = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  applyStore(s);
  const GLint rc = levels ? gluBuild2DMipmapLevels(GL_TEXTURE_2D, GLint(internalFor(format)), w, h, format, type, 0, base,
                                                   max, img.data())
                          : gluBuild2DMipmaps(GL_TEXTURE_2D, GLint(internalFor(format)), w, h, format, type, img.data());
  recordValue(name + "/rc", rc);
  recordStore(name);
  applyStore(Store{});
  dumpLevels(name, GL_TEXTURE_2D);
  glDeleteTextures(1, &tex);
  ++caseCount;
}

void build1D(int w, GLenum format, GLenum type) {
  const std::string name = "1d_" + std::to_string(w) + "_" + std::to_string(format) + "_" + std::to_string(type);
  std::vector<uint8_t> img = makeImage(w, 1, 1, format, type, Store{});
  GLuint tex = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_1D, tex);
  recordValue(name + "/rc", gluBuild1DMipmaps(GL_TEXTURE_1D, GLint(internalFor(format)), w, format, type, img.data()));
  recordStore(name);
  dumpLevels(name, GL_TEXTURE_1D);
  glDeleteTextures(1, &tex);
  ++caseCount;
}

void build3D(int w, int h, int d, GLenum format, GLenum type) {
  const std::string name = "3d_" + std::to_string(w) + "x" + std::to_string(h) + "x" + std::to_string(d) + "_" +
                           std::to_string(format) + "_" + std::to_string(type);
  Store s;
  s.alignment = 1;
  std::vector<uint8_t> img = makeImage(w, h, d, format, type, s);
  GLuint tex = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_3D, tex);
  applyStore(s);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  recordValue(name + "/rc", gluBuild3DMipmaps(GL_TEXTURE_3D, GLint(internalFor(format)), w, h, d, format, type, img.data()));
  applyStore(Store{});
  dumpLevels(name, GL_TEXTURE_3D);
  glDeleteTextures(1, &tex);
  ++caseCount;
}

void scale(int wi, int hi, int wo, int ho, GLenum format, GLenum tin, GLenum tout) {
  const std::string name = "scale_" + std::to_string(wi) + "x" + std::to_string(hi) + "_" + std::to_string(wo) + "x" +
                           std::to_string(ho) + "_" + std::to_string(format) + "_" + std::to_string(tin) + "_" +
                           std::to_string(tout);
  Store s;
  s.alignment = 1;
  applyStore(s);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  std::vector<uint8_t> img = makeImage(wi, hi, 1, format, tin, s);
  const size_t outBytes = size_t(wo) * size_t(ho) * size_t(packed(tout) ? 1 : comps(format)) * size_t(typeBytes(tout));
  std::vector<uint8_t> o(outBytes, 0);
  recordValue(name + "/rc", gluScaleImage(format, wi, hi, tin, img.data(), wo, ho, tout, o.data()));
  record(name, 0, wo, ho, o);
  applyStore(Store{});
  ++caseCount;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s OUTFILE\n", argv[0]);
    return 2;
  }
  std::vector<uint8_t> buffer(16 * 16 * 4);
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!ctx || !OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, 16, 16)) return 3;
  out = std::fopen(argv[1], "wb");
  if (!out) return 4;

  const int sizes[][2] = {{1, 1}, {2, 2}, {5, 3}, {8, 2}, {3, 7}, {7, 5}, {13, 11}, {64, 64}, {33, 17},
                          {100, 60}, {1, 9}, {16, 1}, {6, 6}, {12, 40}, {640, 480}};
  const GLenum formats[] = {GL_RGB, GL_RGBA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_ALPHA};
  for (auto& sz : sizes)
    for (GLenum f : formats) build2D(sz[0], sz[1], f, GL_UNSIGNED_BYTE, Store{});
  // Unpack settings, on odd and NPOT images.
  const int smallSizes[][2] = {{5, 3}, {8, 2}, {3, 7}, {16, 16}, {13, 11}};
  for (auto& sz : smallSizes)
    for (GLenum f : {GL_RGB, GL_RGBA, GL_LUMINANCE_ALPHA})
      for (int a : {1, 2, 4, 8}) {
        Store s;
        s.alignment = a;
        build2D(sz[0], sz[1], f, GL_UNSIGNED_BYTE, s);
        s.rowLength = sz[0] + 3;
        build2D(sz[0], sz[1], f, GL_UNSIGNED_BYTE, s);
        s.skipPixels = 2;
        s.skipRows = 1;
        build2D(sz[0], sz[1], f, GL_UNSIGNED_BYTE, s);
      }
  // Other types.
  const GLenum types[] = {GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT, GL_UNSIGNED_INT, GL_INT, GL_FLOAT};
  for (GLenum t : types)
    for (auto& sz : smallSizes) {
      build2D(sz[0], sz[1], GL_RGBA, t, Store{});
      build2D(sz[0], sz[1], GL_LUMINANCE, t, Store{});
    }
  for (GLenum t : {GL_UNSIGNED_SHORT, GL_SHORT})
    for (auto& sz : smallSizes) {
      Store s;
      s.swap = 1;
      build2D(sz[0], sz[1], GL_RGBA, t, s);
    }
  for (auto& sz : smallSizes) {
    build2D(sz[0], sz[1], GL_RGB, GL_UNSIGNED_SHORT_5_6_5, Store{});
    build2D(sz[0], sz[1], GL_RGB, GL_UNSIGNED_BYTE_3_3_2, Store{});
    build2D(sz[0], sz[1], GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, Store{});
    build2D(sz[0], sz[1], GL_RGBA, GL_UNSIGNED_SHORT_5_5_5_1, Store{});
    build2D(sz[0], sz[1], GL_RGBA, GL_UNSIGNED_INT_8_8_8_8_REV, Store{});
  }
  // gluBuild2DMipmapLevels with base/max.
  build2D(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, Store{}, true, 0, 4);
  build2D(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, Store{}, true, 2, 3);
  build2D(32, 8, GL_RGB, GL_UNSIGNED_BYTE, Store{}, true, 1, 5);
  build2D(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, Store{}, true, 3, 2);   // max < base: GLU_INVALID_VALUE
  build2D(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, Store{}, true, 0, 9);   // max beyond the chain
  // Argument errors.
  recordValue("err/width0", gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 0, 4, GL_RGBA, GL_UNSIGNED_BYTE, buffer.data()));
  recordValue("err/format", gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 4, 4, GL_RGBA8, GL_UNSIGNED_BYTE, buffer.data()));
  recordValue("err/type", gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 4, 4, GL_RGBA, GL_RGBA, buffer.data()));
  recordValue("err/stencil", gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 4, 4, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, buffer.data()));
  recordValue("err/packed", gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 4, 4, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, buffer.data()));
  recordValue("err/scaleneg", gluScaleImage(GL_RGBA, -1, 4, GL_UNSIGNED_BYTE, buffer.data(), 2, 2, GL_UNSIGNED_BYTE, buffer.data()));
  recordValue("err/scale0", gluScaleImage(GL_RGBA, 0, 4, GL_UNSIGNED_BYTE, buffer.data(), 2, 2, GL_UNSIGNED_BYTE, buffer.data()));
  recordValue("err/3dbitmap", gluBuild3DMipmaps(GL_TEXTURE_3D, GL_RGBA, 4, 4, 4, GL_COLOR_INDEX, GL_BITMAP, buffer.data()));
  recordValue("ext/yes", gluCheckExtension((const GLubyte*)"GL_b", (const GLubyte*)"GL_a GL_b GL_c"));
  recordValue("ext/prefix", gluCheckExtension((const GLubyte*)"GL_b", (const GLubyte*)"GL_a GL_bc"));
  recordValue("ext/empty", gluCheckExtension((const GLubyte*)"GL_a", (const GLubyte*)""));
  // 1D and 3D.
  for (int w : {1, 5, 8, 13, 100})
    for (GLenum f : {GL_RGB, GL_RGBA, GL_LUMINANCE}) build1D(w, f, GL_UNSIGNED_BYTE);
  build3D(4, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE);
  build3D(5, 3, 6, GL_RGBA, GL_UNSIGNED_BYTE);
  build3D(8, 1, 4, GL_LUMINANCE, GL_UNSIGNED_BYTE);
  build3D(1, 1, 8, GL_RGBA, GL_UNSIGNED_BYTE);
  // gluScaleImage.
  scale(5, 3, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, GL_UNSIGNED_BYTE);
  scale(13, 11, 7, 5, GL_RGB, GL_UNSIGNED_BYTE, GL_UNSIGNED_BYTE);
  scale(8, 8, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, GL_UNSIGNED_BYTE);
  scale(3, 7, 16, 9, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, GL_UNSIGNED_BYTE);
  scale(6, 6, 6, 6, GL_RGBA, GL_UNSIGNED_BYTE, GL_FLOAT);
  scale(9, 4, 4, 9, GL_RGBA, GL_UNSIGNED_SHORT, GL_UNSIGNED_SHORT_4_4_4_4);
  scale(10, 10, 3, 3, GL_RGB, GL_FLOAT, GL_UNSIGNED_BYTE);
  scale(7, 7, 7, 3, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, GL_SHORT);

  recordValue("cases", caseCount);
  std::fclose(out);
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(ctx);
  std::printf("%d cases\n", caseCount);
  return 0;
}

// conformance/cases/tex_images.cpp — texture uploads as the reference stores them: every
// unpack setting (pixel-store), reduced-precision internal formats (reduced-precision),
// sub-image and copy-from-framebuffer updates (teximage-update) and gluBuild2DMipmaps levels
// with distinct contents (mipmap). Each draws a textured quad covering the 64x64 viewport with
// NEAREST filtering, REPLACE and texel-centred coordinates, so what is compared is the upload,
// not the sampling; each also records glGetTexLevelParameter values and a checksum of
// glGetTexImage so the runner compares them exactly.
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "CaseUtil.h"

namespace {

using conf::pixelOrtho;

#ifndef GL_CLAMP_TO_EDGE
#define GL_CLAMP_TO_EDGE 0x812F
#endif
#ifndef GL_TEXTURE_MAX_LEVEL
#define GL_TEXTURE_MAX_LEVEL 0x813D
#define GL_TEXTURE_BASE_LEVEL 0x813C
#endif

// A deterministic byte pattern.
std::vector<uint8_t> pattern(size_t n, uint32_t seed) {
  std::vector<uint8_t> v(n);
  for (size_t i = 0; i < n; ++i) {
    seed = seed * 1664525u + 1013904223u;
    v[i] = uint8_t(seed >> 24);
  }
  return v;
}

GLuint newTexture() {
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  return t;
}

// Records level parameters and an order-sensitive checksum of the level read back as RGBA8.
void recordLevel(const char* key, int level) {
  GLint w = 0, h = 0, f = 0;
  glGetTexLevelParameteriv(GL_TEXTURE_2D, level, GL_TEXTURE_WIDTH, &w);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, level, GL_TEXTURE_HEIGHT, &h);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, level, GL_TEXTURE_INTERNAL_FORMAT, &f);
  const std::string k = key;
  conf::record((k + "_w").c_str(), w);
  conf::record((k + "_h").c_str(), h);
  conf::record((k + "_ifmt").c_str(), f);
  if (w <= 0 || h <= 0) return;
  std::vector<uint8_t> px(size_t(w) * size_t(h) * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetTexImage(GL_TEXTURE_2D, level, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  uint32_t sum = 2166136261u;
  for (uint8_t b : px) sum = (sum ^ b) * 16777619u;
  conf::record((k + "_sum").c_str(), double(sum));
  conf::record((k + "_err").c_str(), glGetError());
}

// The texture over the whole 64x64 viewport, one texel per (64/w) pixels, texel-centred.
void drawTextured(int lod = 0, int w = 0, int h = 0) {
  pixelOrtho(64, 64);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  (void)lod;
  (void)w;
  (void)h;
  glBegin(GL_QUADS);
  glTexCoord2f(0, 0); glVertex2f(0, 0);
  glTexCoord2f(1, 0); glVertex2f(64, 0);
  glTexCoord2f(1, 1); glVertex2f(64, 64);
  glTexCoord2f(0, 1); glVertex2f(0, 64);
  glEnd();
}

// An RGB upload with the given unpack settings of a w x h image drawn from a padded buffer.
void unpackCase(int w, int h, int align, int rowLength, int skipPixels, int skipRows, GLenum format, GLenum type) {
  const int comps = format == GL_RGB ? 3 : format == GL_LUMINANCE_ALPHA ? 2 : format == GL_LUMINANCE ? 1 : 4;
  const int bytes = type == GL_UNSIGNED_SHORT ? 2 : 1;
  const std::vector<uint8_t> buf = pattern(size_t(64 * 64 * 4 * 2), 7u + unsigned(w * 31 + align));
  newTexture();
  glPixelStorei(GL_UNPACK_ALIGNMENT, align);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, rowLength);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, skipPixels);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, skipRows);
  (void)comps;
  (void)bytes;
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, format, type, buf.data());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  recordLevel("level0", 0);
  drawTextured();
}

void reducedCase(GLenum internalFormat) {
  // A 16x16 gradient in R, G, B, A so every quantisation step shows.
  std::vector<uint8_t> px(16 * 16 * 4);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      uint8_t* p = &px[size_t((y * 16 + x) * 4)];
      p[0] = uint8_t(x * 17);
      p[1] = uint8_t(y * 17);
      p[2] = uint8_t((x + y) * 8);
      p[3] = uint8_t(255 - x * 16);
    }
  newTexture();
  glTexImage2D(GL_TEXTURE_2D, 0, GLint(internalFormat), 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  recordLevel("level0", 0);
  GLint bits = 0;
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_RED_SIZE, &bits);
  conf::record("red_bits", bits);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_ALPHA_SIZE, &bits);
  conf::record("alpha_bits", bits);
  drawTextured();
}

// gluBuild2DMipmaps of an image, then the texture drawn from level `level` only (BASE=MAX).
void mipmapCase(int w, int h, GLenum format, int level) {
  const int comps = format == GL_RGB ? 3 : format == GL_LUMINANCE ? 1 : 4;
  const std::vector<uint8_t> img = pattern(size_t(w) * size_t(h) * size_t(comps), unsigned(w * 7 + h));
  newTexture();
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  conf::record("glu_rc", gluBuild2DMipmaps(GL_TEXTURE_2D, comps == 1 ? GL_LUMINANCE8 : comps == 3 ? GL_RGB8 : GL_RGBA8,
                                           w, h, format, GL_UNSIGNED_BYTE, img.data()));
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  for (int l = 0; l < 11; ++l) recordLevel(("level" + std::to_string(l)).c_str(), l);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, level);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, level);
  drawTextured();
}

}  // namespace

// ---- pixel-store -----------------------------------------------------------------------------

CONF_CASE(teximg_unpack_align1_rgb_odd, "pixel-store", 64, 64) { unpackCase(13, 11, 1, 0, 0, 0, GL_RGB, GL_UNSIGNED_BYTE); }
CONF_CASE(teximg_unpack_align8_rgb_odd, "pixel-store", 64, 64) { unpackCase(13, 11, 8, 0, 0, 0, GL_RGB, GL_UNSIGNED_BYTE); }
CONF_CASE(teximg_unpack_align2_la, "pixel-store", 64, 64) { unpackCase(7, 9, 2, 0, 0, 0, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE); }
CONF_CASE(teximg_unpack_rowlength_skips, "pixel-store", 64, 64) { unpackCase(16, 16, 4, 29, 5, 3, GL_RGBA, GL_UNSIGNED_BYTE); }
CONF_CASE(teximg_unpack_skips_lum, "pixel-store", 64, 64) { unpackCase(8, 8, 1, 21, 7, 9, GL_LUMINANCE, GL_UNSIGNED_BYTE); }
CONF_CASE(teximg_unpack_swap_ushort, "pixel-store", 64, 64) {
  glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_TRUE);
  unpackCase(8, 8, 2, 0, 0, 0, GL_RGBA, GL_UNSIGNED_SHORT);
  glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
}
CONF_CASE(teximg_unpack_ushort_rowlength, "pixel-store", 64, 64) { unpackCase(16, 8, 8, 19, 1, 2, GL_RGB, GL_UNSIGNED_SHORT); }

// ---- reduced-precision -------------------------------------------------------------------

CONF_CASE(teximg_reduced_rgba4, "reduced-precision", 64, 64) { reducedCase(GL_RGBA4); }
CONF_CASE(teximg_reduced_rgb5_a1, "reduced-precision", 64, 64) { reducedCase(GL_RGB5_A1); }
CONF_CASE(teximg_reduced_r3_g3_b2, "reduced-precision", 64, 64) { reducedCase(GL_R3_G3_B2); }
CONF_CASE(teximg_reduced_rgb4, "reduced-precision", 64, 64) { reducedCase(GL_RGB4); }
CONF_CASE(teximg_reduced_rgb5, "reduced-precision", 64, 64) { reducedCase(GL_RGB5); }
CONF_CASE(teximg_reduced_rgba2, "reduced-precision", 64, 64) { reducedCase(GL_RGBA2); }

// ---- teximage-update ---------------------------------------------------------------------

CONF_CASE(teximg_subimage_patches, "teximage-update", 64, 64) {
  const std::vector<uint8_t> base = pattern(16 * 16 * 4, 3);
  newTexture();
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, base.data());
  const std::vector<uint8_t> patch = pattern(5 * 3 * 4, 9);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 3, 4, 5, 3, GL_RGBA, GL_UNSIGNED_BYTE, patch.data());
  glTexSubImage2D(GL_TEXTURE_2D, 0, 10, 10, 5, 3, GL_RGB, GL_UNSIGNED_BYTE, patch.data());
  glTexSubImage2D(GL_TEXTURE_2D, 0, 14, 0, 3, 1, GL_RGBA, GL_UNSIGNED_BYTE, patch.data());  // out of range
  conf::record("oob_error", glGetError());
  recordLevel("level0", 0);
  drawTextured();
}
CONF_CASE(teximg_subimage_formats, "teximage-update", 64, 64) {
  newTexture();
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, nullptr);
  const std::vector<uint8_t> p = pattern(8 * 8 * 4, 5);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 8, 4, GL_BGRA, GL_UNSIGNED_BYTE, p.data());
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 4, 8, 4, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, p.data());
  recordLevel("level0", 0);
  drawTextured();
}
CONF_CASE(teximg_copy_from_framebuffer, "teximage-update", 64, 64) {
  pixelOrtho(64, 64);
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0, 0); glVertex2f(0, 0);
  glColor3f(0, 1, 0); glVertex2f(32, 0);
  glColor3f(0, 0, 1); glVertex2f(0, 32);
  glEnd();
  newTexture();
  glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 0, 0, 16, 16, 0);
  conf::record("copy_error", glGetError());
  recordLevel("level0", 0);
  glColor3f(1, 1, 1);
  drawTextured();
}
CONF_CASE(teximg_copy_subimage, "teximage-update", 64, 64) {
  glClearColor(0.25f, 0.5f, 0.75f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  const std::vector<uint8_t> base = pattern(16 * 16 * 4, 11);
  newTexture();
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, base.data());
  glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 4, 4, 10, 10, 8, 6);
  glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 12, 12, 0, 0, 8, 8);  // out of range
  conf::record("oob_error", glGetError());
  recordLevel("level0", 0);
  drawTextured();
}

// ---- mipmap (GLU) ------------------------------------------------------------------------

CONF_CASE(teximg_glu_mipmap_5x3_level1, "mipmap", 64, 64) { mipmapCase(5, 3, GL_RGBA, 1); }
CONF_CASE(teximg_glu_mipmap_640x480_level5, "mipmap", 64, 64) { mipmapCase(640, 480, GL_RGB, 5); }
CONF_CASE(teximg_glu_mipmap_64x64_level2, "mipmap", 64, 64) { mipmapCase(64, 64, GL_LUMINANCE, 2); }
CONF_CASE(teximg_glu_mipmap_8x2_level0, "mipmap", 64, 64) { mipmapCase(8, 2, GL_RGBA, 0); }
CONF_CASE(teximg_glu_mipmap_13x11_level3, "mipmap", 64, 64) { mipmapCase(13, 11, GL_RGB, 3); }

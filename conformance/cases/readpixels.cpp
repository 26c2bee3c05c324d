// conformance/cases/readpixels.cpp — glReadPixels (GL 1.5 §4.3.2) compared value by value: a
// smooth-shaded scene with varying alpha read back in every colour format with every type
// (the packed GL 1.2 types with their formats), under pack alignment, row length, skips and
// byte swapping, with pixel transfer scale and bias (the float path), a rectangle reaching
// outside the framebuffer (only the inside is written), stencil indices in every type, and the
// errors. Each read is recorded as a 32-bit FNV-1a hash of the client bytes plus its first
// values, so a mismatch names the format and type. The image is the scene itself.
#include <cstdint>
#include <cstdio>
#include <vector>

#include "CaseUtil.h"
#include <GL/glext.h>

namespace {

constexpr int W = 24, H = 16;

uint32_t fnv(const std::vector<uint8_t>& b) {
  uint32_t h = 2166136261u;
  for (uint8_t c : b) h = (h ^ c) * 16777619u;
  return h;
}

void scene() {
  conf::pixelOrtho(W, H);
  glBegin(GL_TRIANGLES);
  glColor4f(1, 0.1f, 0.3f, 0.2f), glVertex2f(-2, -3);
  glColor4f(0.2f, 0.9f, 0.1f, 1.0f), glVertex2f(30, 2);
  glColor4f(0.1f, 0.4f, 1.0f, 0.6f), glVertex2f(6, 22);
  glColor4f(0.9f, 0.9f, 0.2f, 0.4f), glVertex2f(24, 16);
  glColor4f(0.5f, 0.0f, 0.7f, 0.9f), glVertex2f(10, 5);
  glColor4f(0.0f, 0.8f, 0.8f, 0.1f), glVertex2f(26, -4);
  glEnd();
}

// Reads x, y, w, h as format/type into a buffer of `bytes` bytes prefilled with 0xCD, records
// its hash and its first four bytes under `key`.
void readRecord(const char* key, int x, int y, int w, int h, GLenum format, GLenum type, size_t bytes) {
  std::vector<uint8_t> buf(bytes, 0xCD);
  glReadPixels(x, y, w, h, format, type, buf.data());
  char k[96];
  std::snprintf(k, sizeof k, "%s_hash", key);
  conf::record(k, fnv(buf));
  std::snprintf(k, sizeof k, "%s_err", key);
  conf::record(k, glGetError());
  for (int i = 0; i < 4 && size_t(i) < bytes; ++i) {
    std::snprintf(k, sizeof k, "%s_b%d", key, i);
    conf::record(k, buf[size_t(i)]);
  }
}

struct TypeInfo {
  GLenum type;
  const char* name;
  int bytes;  // per component (packed: per pixel)
  bool packed;
  int comps;  // packed: components
};
const TypeInfo kTypes[] = {
    {GL_UNSIGNED_BYTE, "ub", 1, false, 0},
    {GL_BYTE, "b", 1, false, 0},
    {GL_UNSIGNED_SHORT, "us", 2, false, 0},
    {GL_SHORT, "s", 2, false, 0},
    {GL_UNSIGNED_INT, "ui", 4, false, 0},
    {GL_INT, "i", 4, false, 0},
    {GL_FLOAT, "f", 4, false, 0},
    {GL_UNSIGNED_BYTE_3_3_2, "332", 1, true, 3},
    {GL_UNSIGNED_BYTE_2_3_3_REV, "233r", 1, true, 3},
    {GL_UNSIGNED_SHORT_5_6_5, "565", 2, true, 3},
    {GL_UNSIGNED_SHORT_5_6_5_REV, "565r", 2, true, 3},
    {GL_UNSIGNED_SHORT_4_4_4_4, "4444", 2, true, 4},
    {GL_UNSIGNED_SHORT_4_4_4_4_REV, "4444r", 2, true, 4},
    {GL_UNSIGNED_SHORT_5_5_5_1, "5551", 2, true, 4},
    {GL_UNSIGNED_SHORT_1_5_5_5_REV, "1555r", 2, true, 4},
    {GL_UNSIGNED_INT_8_8_8_8, "8888", 4, true, 4},
    {GL_UNSIGNED_INT_8_8_8_8_REV, "8888r", 4, true, 4},
    {GL_UNSIGNED_INT_10_10_10_2, "1010102", 4, true, 4},
    {GL_UNSIGNED_INT_2_10_10_10_REV, "2101010r", 4, true, 4},
};
struct FormatInfo {
  GLenum format;
  const char* name;
  int comps;
};
const FormatInfo kFormats[] = {
    {GL_RGBA, "rgba", 4}, {GL_BGRA, "bgra", 4}, {GL_RGB, "rgb", 3},   {GL_BGR, "bgr", 3},
    {GL_RED, "r", 1},     {GL_GREEN, "g", 1},   {GL_BLUE, "b", 1},    {GL_ALPHA, "a", 1},
    {GL_LUMINANCE, "l", 1}, {GL_LUMINANCE_ALPHA, "la", 2},
};

// Every format with every type it goes with (packed types with RGB/BGR or RGBA/BGRA only).
void readAll(const char* prefix) {
  for (const FormatInfo& f : kFormats)
    for (const TypeInfo& t : kTypes) {
      if (t.packed && t.comps != f.comps) continue;
      if (t.packed && f.format != GL_RGB && f.format != GL_BGR && f.format != GL_RGBA && f.format != GL_BGRA) continue;
      char key[64];
      std::snprintf(key, sizeof key, "%s_%s_%s", prefix, f.name, t.name);
      const size_t px = t.packed ? size_t(t.bytes) : size_t(t.bytes) * size_t(f.comps);
      glPixelStorei(GL_PACK_ALIGNMENT, 1);
      readRecord(key, 0, 0, W, H, f.format, t.type, px * W * H);
    }
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
}

}  // namespace

// Every colour format x type, identity transfer: Mesa's integer conversions from unorm8.
CONF_CASE(readpixels_formats_types, "readpixels", W, H) {
  scene();
  readAll("id");
}

// The same through the float path: scale and bias on every channel, some pushing values out
// of [0, 1] (FLOAT keeps them, every other type clamps).
CONF_CASE(readpixels_transfer_scale_bias, "readpixels", W, H) {
  scene();
  glPixelTransferf(GL_RED_SCALE, 0.7f);
  glPixelTransferf(GL_GREEN_BIAS, 0.2f);
  glPixelTransferf(GL_BLUE_SCALE, 1.9f);
  glPixelTransferf(GL_ALPHA_BIAS, -0.3f);
  readAll("xfer");
  glPixelTransferf(GL_RED_SCALE, 1);
  glPixelTransferf(GL_GREEN_BIAS, 0);
  glPixelTransferf(GL_BLUE_SCALE, 1);
  glPixelTransferf(GL_ALPHA_BIAS, 0);
}

// Pack modes: alignment 1, 2, 8 with odd row sizes, ROW_LENGTH, SKIP_PIXELS, SKIP_ROWS,
// SWAP_BYTES on 2- and 4-byte types, and a rectangle partly outside the framebuffer (the bytes
// for outside pixels keep their 0xCD).
CONF_CASE(readpixels_pack_modes, "readpixels", W, H) {
  scene();
  for (int a : {1, 2, 8}) {
    glPixelStorei(GL_PACK_ALIGNMENT, a);
    char key[32];
    std::snprintf(key, sizeof key, "align%d_rgb_ub", a);
    readRecord(key, 3, 2, 7, 5, GL_RGB, GL_UNSIGNED_BYTE, 8 * 5 * 3 + 64);
    std::snprintf(key, sizeof key, "align%d_l_us", a);
    readRecord(key, 1, 1, 5, 3, GL_LUMINANCE, GL_UNSIGNED_SHORT, 16 * 3 + 64);
  }
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glPixelStorei(GL_PACK_ROW_LENGTH, 11);
  glPixelStorei(GL_PACK_SKIP_PIXELS, 2);
  glPixelStorei(GL_PACK_SKIP_ROWS, 3);
  readRecord("rowlen_skips_bgra_ub", 4, 4, 6, 5, GL_BGRA, GL_UNSIGNED_BYTE, 11 * 4 * 9);
  readRecord("rowlen_skips_rgb_565", 4, 4, 6, 5, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, 24 * 9);
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
  glPixelStorei(GL_PACK_SKIP_ROWS, 0);
  glPixelStorei(GL_PACK_SWAP_BYTES, GL_TRUE);
  readRecord("swap_rgba_us", 0, 0, 4, 4, GL_RGBA, GL_UNSIGNED_SHORT, 4 * 4 * 8);
  readRecord("swap_rgba_8888", 0, 0, 4, 4, GL_RGBA, GL_UNSIGNED_INT_8_8_8_8, 4 * 4 * 4);
  readRecord("swap_la_f", 0, 0, 4, 4, GL_LUMINANCE_ALPHA, GL_FLOAT, 4 * 4 * 8);
  glPixelStorei(GL_PACK_SWAP_BYTES, GL_FALSE);
  readRecord("outside_rgba_ub", -3, 12, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE, 8 * 8 * 4);
  readRecord("outside_right_rgb_f", 20, -2, 8, 6, GL_RGB, GL_FLOAT, 8 * 6 * 12);
}

// Stencil indices (set by scissored clears, one through a write mask) in every type; the errors of mismatched
// formats and types, which leave the client memory untouched.
CONF_CASE(readpixels_stencil_errors, "readpixels", W, H) {
  scene();
  glEnable(GL_SCISSOR_TEST);
  const int boxes[4][5] = {{0, 0, 12, 8, 3}, {8, 4, 10, 10, 200}, {16, 0, 8, 16, 255}, {2, 10, 5, 5, 77}};
  for (const auto& b : boxes) {
    glScissor(b[0], b[1], b[2], b[3]);
    glClearStencil(b[4]);
    glClear(GL_STENCIL_BUFFER_BIT);
  }
  // The clear goes through the stencil write mask (§4.2.3): only bits 0x3c take 0xff here.
  glScissor(4, 2, 14, 9);
  glStencilMask(0x3c);
  glClearStencil(0xff);
  glClear(GL_STENCIL_BUFFER_BIT);
  glStencilMask(0xff);
  glDisable(GL_SCISSOR_TEST);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  for (const TypeInfo& t : kTypes) {
    if (t.packed) continue;
    char key[32];
    std::snprintf(key, sizeof key, "stencil_%s", t.name);
    readRecord(key, 0, 0, W, H, GL_STENCIL_INDEX, t.type, size_t(t.bytes) * W * H);
  }
  readRecord("err_565_rgba", 0, 0, 2, 2, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, 64);
  readRecord("err_8888_rgb", 0, 0, 2, 2, GL_RGB, GL_UNSIGNED_INT_8_8_8_8, 64);
  readRecord("err_4444_l", 0, 0, 2, 2, GL_LUMINANCE, GL_UNSIGNED_SHORT_4_4_4_4, 64);
  readRecord("err_bitmap_rgba", 0, 0, 2, 2, GL_RGBA, GL_BITMAP, 64);
  readRecord("err_bad_type", 0, 0, 2, 2, GL_RGBA, 0x1234, 64);
  readRecord("err_negative", 0, 0, -1, 2, GL_RGBA, GL_UNSIGNED_BYTE, 64);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
}

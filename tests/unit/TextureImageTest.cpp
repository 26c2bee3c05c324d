// tests/unit/TextureImageTest.cpp — the texture-image upload path (GL 1.5 §3.8.1–3.8.3,
// §3.8.12, §6.1.4): the error rules of glTexImage*/glTexSubImage*/glCopyTex*/glGetTexImage/
// glTexParameter/glGetTexLevelParameter (nothing changes after an error), GL_OUT_OF_MEMORY for
// sizes that overflow memory, null pixels, round trips through glGetTexImage for formats,
// types and pixel-store settings, reduced-precision storage (SPEC_NOTES 4.3), glPixelTransfer
// scale/bias, proxies, level parameters, and the texture-object rules. Every expectation in
// this file was also run against Debian's OSMesa (Mesa 22.3.6, llvmpipe) by building this very
// file with -lOSMesa -lGLU: they hold there too (see the "probed" notes for measured values).
#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <vector>

#include "GLTestUtil.h"

#ifndef GL_CLAMP_TO_EDGE
#define GL_CLAMP_TO_EDGE 0x812F
#endif

namespace {

using gltest::Context;

#define EXPECT_GL_ERROR(e) EXPECT_EQ(glGetError(), GLenum(e)) << "after line " << __LINE__

GLint levelParam(GLenum target, int level, GLenum pname) {
  GLint v = -7;
  glGetTexLevelParameteriv(target, level, pname, &v);
  return v;
}

class TextureImage : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(ctx.ok());
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  }
  void TearDown() override { glDeleteTextures(1, &tex); }
  // A defined 4x4 RGBA8 level 0 with bytes 0..63.
  void define4x4() {
    std::vector<uint8_t> px(64);
    for (int i = 0; i < 64; ++i) px[size_t(i)] = uint8_t(i);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
    ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  }
  std::vector<uint8_t> readRGBA(int level, size_t n) {
    std::vector<uint8_t> out(n, 0xEE);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTexImage(GL_TEXTURE_2D, level, GL_RGBA, GL_UNSIGNED_BYTE, out.data());
    return out;
  }
  Context ctx{32, 32};
  GLuint tex = 0;
};

// ---- glTexImage errors -------------------------------------------------------------------

TEST_F(TextureImage, TexImageErrorsLeaveTheLevelUnchanged) {
  define4x4();
  const std::vector<uint8_t> before = readRGBA(0, 64);
  uint8_t px[256] = {};
  struct Bad {
    const char* what;
    GLenum err;
    void (*call)(const uint8_t*);
  };
  const Bad bad[] = {
      {"bad target", GL_INVALID_ENUM, [](const uint8_t* p) { glTexImage2D(GL_TEXTURE_1D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, p); }},
      {"negative level", GL_INVALID_VALUE, [](const uint8_t* p) { glTexImage2D(GL_TEXTURE_2D, -1, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, p); }},
      {"level beyond the chain", GL_INVALID_VALUE, [](const uint8_t* p) { glTexImage2D(GL_TEXTURE_2D, 15, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, p); }},
      {"negative width", GL_INVALID_VALUE, [](const uint8_t* p) { glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, -2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, p); }},
      {"border 2", GL_INVALID_VALUE, [](const uint8_t* p) { glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, p); }},
      {"width beyond max", GL_INVALID_VALUE, [](const uint8_t* p) { glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 32768, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, p); }},
      {"bad internal format", GL_INVALID_VALUE, [](const uint8_t* p) { glTexImage2D(GL_TEXTURE_2D, 0, 5, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, p); }},
      {"bad format", GL_INVALID_ENUM, [](const uint8_t* p) { glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA8, GL_UNSIGNED_BYTE, p); }},
      {"bad type", GL_INVALID_ENUM, [](const uint8_t* p) { glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_RGBA, p); }},
      {"packed type, wrong format", GL_INVALID_OPERATION, [](const uint8_t* p) { glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, p); }},
      {"4444 with RGB", GL_INVALID_OPERATION, [](const uint8_t* p) { glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4, p); }},
      {"depth data into colour", GL_INVALID_OPERATION, [](const uint8_t* p) { glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_DEPTH_COMPONENT, GL_FLOAT, p); }},
      {"colour data into depth", GL_INVALID_OPERATION, [](const uint8_t* p) { glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, p); }},
  };
  for (const Bad& b : bad) {
    b.call(px);
    EXPECT_EQ(glGetError(), b.err) << b.what;
    EXPECT_EQ(levelParam(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH), 4) << b.what;
    EXPECT_EQ(readRGBA(0, 64), before) << b.what;
  }
}

TEST_F(TextureImage, InsideBeginEndIsInvalidOperation) {
  define4x4();
  uint8_t px[64] = {};
  glBegin(GL_TRIANGLES);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  glEnd();
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
  EXPECT_EQ(levelParam(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH), 4);
}

TEST_F(TextureImage, HugeSizesAreOutOfMemoryWithoutAllocating) {
  define4x4();
  // 2048^3 RGBA8 (32 GiB) is over the reference's 2 GiB limit: GL_OUT_OF_MEMORY (probed), and
  // nothing is allocated (the test would not finish otherwise).
  GLuint t3 = 0;
  glGenTextures(1, &t3);
  glBindTexture(GL_TEXTURE_3D, t3);
  glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA8, 2048, 2048, 2048, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_GL_ERROR(GL_OUT_OF_MEMORY);
  EXPECT_EQ(levelParam(GL_TEXTURE_3D, 0, GL_TEXTURE_WIDTH), 0);
  glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA8, 65536, 65536, 65536, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);  // beyond MAX_3D_TEXTURE_SIZE
  glDeleteTextures(1, &t3);
  EXPECT_EQ(levelParam(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH), 4);
}

TEST_F(TextureImage, NullPixelsDefineTheImage) {
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, 8, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_GL_ERROR(GL_NO_ERROR);
  EXPECT_EQ(levelParam(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH), 8);
  EXPECT_EQ(levelParam(GL_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT), 2);
  // A zero-sized image is accepted and reads back as no image.
  glTexImage2D(GL_TEXTURE_2D, 1, GL_RGBA, 0, 0, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_GL_ERROR(GL_NO_ERROR);
  EXPECT_EQ(levelParam(GL_TEXTURE_2D, 1, GL_TEXTURE_WIDTH), 0);
}

// ---- sub-images ---------------------------------------------------------------------------

TEST_F(TextureImage, SubImageRules) {
  define4x4();
  const std::vector<uint8_t> before = readRGBA(0, 64);
  uint8_t px[64] = {};
  glTexSubImage2D(GL_TEXTURE_2D, 0, 3, 0, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);  // out of range
  glTexSubImage2D(GL_TEXTURE_2D, 0, -1, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  glTexSubImage2D(GL_TEXTURE_2D, 3, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);  // no image at level 3
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4, px);
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
  glTexSubImage2D(GL_PROXY_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  EXPECT_EQ(readRGBA(0, 64), before);
  // A legal one changes exactly its texels.
  const uint8_t red[8] = {255, 0, 0, 255, 255, 0, 0, 255};
  glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 2, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE, red);
  EXPECT_GL_ERROR(GL_NO_ERROR);
  std::vector<uint8_t> want = before;
  std::memcpy(&want[(2 * 4 + 1) * 4], red, 8);
  EXPECT_EQ(readRGBA(0, 64), want);
}

TEST_F(TextureImage, CopyTexImageFromTheFramebuffer) {
  glClearColor(0.2f, 0.4f, 0.6f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 8, 8, 0);
  EXPECT_GL_ERROR(GL_NO_ERROR);
  EXPECT_EQ(levelParam(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH), 8);
  const std::vector<uint8_t> got = readRGBA(0, 8 * 8 * 4);
  EXPECT_EQ(got[0], 51);
  EXPECT_EQ(got[1], 102);
  EXPECT_EQ(got[2], 153);
  EXPECT_EQ(got[3], 255);
  glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 6, 6, 0, 0, 4, 4);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);  // 6 + 4 > 8
  glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 0, 0, 4, 4, 3);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  glCopyTexImage2D(GL_TEXTURE_2D, 0, 7, 0, 0, 4, 4, 0);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);  // probed: a bad internal format is INVALID_ENUM here
  glCopyTexImage2D(GL_TEXTURE_2D, 0, 4, 0, 0, 4, 4, 0);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);  // probed: 1..4 are not copy formats
  EXPECT_EQ(levelParam(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH), 8);
}

// ---- glGetTexImage ------------------------------------------------------------------------

TEST_F(TextureImage, GetTexImageErrors) {
  define4x4();
  uint8_t out[256];
  glGetTexImage(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glGetTexImage(GL_TEXTURE_2D, -1, GL_RGBA, GL_UNSIGNED_BYTE, out);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, out);
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, out);
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
}

// Round trips: every plain and packed type through unpack and pack.
TEST_F(TextureImage, RoundTripsThroughEveryType) {
  const uint8_t rgba[16] = {0, 51, 102, 255, 17, 34, 68, 136, 255, 0, 128, 64, 1, 2, 254, 253};
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
  EXPECT_EQ(readRGBA(0, 16), std::vector<uint8_t>(rgba, rgba + 16));
  // Through 16-bit, 32-bit and float client types and back to ubyte: exact.
  for (GLenum t : {GL_UNSIGNED_SHORT, GL_UNSIGNED_INT, GL_FLOAT}) {
    std::vector<uint8_t> wide(16 * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, t, wide.data());
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 2, 2, 0, GL_RGBA, t, wide.data());
    EXPECT_GL_ERROR(GL_NO_ERROR);
    EXPECT_EQ(readRGBA(0, 16), std::vector<uint8_t>(rgba, rgba + 16)) << "type 0x" << std::hex << t;
  }
  // BGRA and 8888_REV are the same bytes on little-endian.
  uint8_t bgra[16];
  glGetTexImage(GL_TEXTURE_2D, 0, GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV, bgra);
  EXPECT_EQ(bgra[0], 102);
  EXPECT_EQ(bgra[2], 0);
  EXPECT_EQ(bgra[3], 255);
  // ushort values: 0x3333 for 51 (bit replication).
  uint16_t us[16];
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_SHORT, us);
  EXPECT_EQ(us[1], 0x3333);
}

TEST_F(TextureImage, UnpackSettings) {
  // 3x2 RGB with ROW_LENGTH 5, SKIP_PIXELS 1, SKIP_ROWS 1, ALIGNMENT 8.
  std::vector<uint8_t> src(8 * 16 * 4, 0);
  const int row = 16;  // 5 * 3 = 15 -> 16 with alignment 8
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 5; ++x)
      for (int c = 0; c < 3; ++c) src[size_t(y * row + x * 3 + c)] = uint8_t(10 * y + x + 100 * c);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 5);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 1);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, 3, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, src.data());
  EXPECT_GL_ERROR(GL_NO_ERROR);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  const std::vector<uint8_t> got = readRGBA(0, 3 * 2 * 4);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 3; ++x) {
      EXPECT_EQ(got[size_t((y * 3 + x) * 4 + 0)], 10 * (y + 1) + x + 1);
      EXPECT_EQ(got[size_t((y * 3 + x) * 4 + 2)], 10 * (y + 1) + x + 1 + 200);
      EXPECT_EQ(got[size_t((y * 3 + x) * 4 + 3)], 255);
    }
  // SWAP_BYTES on 16-bit data: 0x00FF swapped is 0xFF00 -> 254 (0xFF00 * 255 / 65535 rounded).
  const uint16_t lum[2] = {0x00FF, 0xFF00};
  glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_TRUE);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE8, 2, 1, 0, GL_LUMINANCE, GL_UNSIGNED_SHORT, lum);
  glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
  uint8_t l[2];
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, l);
  EXPECT_EQ(l[0], 254);
  EXPECT_EQ(l[1], 1);
}

// SPEC_NOTES 4.3: the reduced-precision formats really quantise.
TEST_F(TextureImage, ReducedPrecisionQuantises) {
  const uint8_t px[4] = {100, 150, 200, 77};
  struct F { GLenum fmt; uint8_t want[4]; };
  // unorm8 -> b bits: (x * max + 127) / 255, widened back by bit replication.
  const F cases[] = {
      {GL_RGBA4, {102, 153, 204, 85}},
      {GL_RGB5_A1, {99, 148, 198, 0}},
      {GL_R3_G3_B2, {109, 146, 170, 255}},
      {GL_RGBA8, {100, 150, 200, 77}},
  };
  for (const F& c : cases) {
    glTexImage2D(GL_TEXTURE_2D, 0, GLint(c.fmt), 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    EXPECT_GL_ERROR(GL_NO_ERROR);
    const std::vector<uint8_t> got = readRGBA(0, 4);
    for (int k = 0; k < 4; ++k) EXPECT_EQ(got[size_t(k)], c.want[k]) << "format 0x" << std::hex << c.fmt << " c" << k;
  }
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA4, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
  EXPECT_EQ(levelParam(GL_TEXTURE_2D, 0, GL_TEXTURE_RED_SIZE), 4);
  EXPECT_EQ(levelParam(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT), GL_RGBA4);
}

TEST_F(TextureImage, PixelTransferScaleAndBias) {
  const uint8_t px[4] = {100, 100, 100, 100};
  glPixelTransferf(GL_RED_SCALE, 2.0f);
  glPixelTransferf(GL_GREEN_BIAS, 0.5f);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
  glPixelTransferf(GL_RED_SCALE, 1.0f);
  glPixelTransferf(GL_GREEN_BIAS, 0.0f);
  const std::vector<uint8_t> got = readRGBA(0, 4);
  EXPECT_EQ(got[0], 200);
  EXPECT_EQ(got[1], 228);  // 100/255 + 0.5 = 0.8922 -> 227.5 -> 228
  EXPECT_EQ(got[2], 100);
  glPixelTransferf(GL_RED_SCALE + 0x1000, 1.0f);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
}

// ---- proxies and level parameters ---------------------------------------------------------

TEST_F(TextureImage, ProxiesReportAnHonestMaximum) {
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
  EXPECT_EQ(maxSize, 16384);
  glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA8, 1024, 1024, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_EQ(levelParam(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH), 1024);
  EXPECT_EQ(levelParam(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT), GL_RGBA8);
  glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA8, maxSize * 2, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_GL_ERROR(GL_NO_ERROR);  // a proxy that doesn't fit is no error
  EXPECT_EQ(levelParam(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH), 0);
  // Probed: 16384^2 RGBA8 fits (1.33 GiB with mipmaps); RGBA16 (8 bytes a texel there) doesn't.
  glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA8, 16384, 16384, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_EQ(levelParam(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH), 16384);
  glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA16, 16384, 16384, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_EQ(levelParam(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH), 0);
  glTexImage3D(GL_PROXY_TEXTURE_3D, 0, GL_RGBA8, 256, 256, 256, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_EQ(levelParam(GL_PROXY_TEXTURE_3D, 0, GL_TEXTURE_DEPTH), 256);
}

TEST_F(TextureImage, LevelParameters) {
  glTexImage2D(GL_TEXTURE_2D, 2, GL_LUMINANCE8_ALPHA8, 6, 3, 0, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_EQ(levelParam(GL_TEXTURE_2D, 2, GL_TEXTURE_WIDTH), 6);
  EXPECT_EQ(levelParam(GL_TEXTURE_2D, 2, GL_TEXTURE_HEIGHT), 3);
  EXPECT_EQ(levelParam(GL_TEXTURE_2D, 2, GL_TEXTURE_DEPTH), 1);
  EXPECT_EQ(levelParam(GL_TEXTURE_2D, 2, GL_TEXTURE_LUMINANCE_SIZE), 8);
  EXPECT_EQ(levelParam(GL_TEXTURE_2D, 2, GL_TEXTURE_ALPHA_SIZE), 8);
  EXPECT_EQ(levelParam(GL_TEXTURE_2D, 2, GL_TEXTURE_RED_SIZE), 0);
  EXPECT_EQ(levelParam(GL_TEXTURE_2D, 2, GL_TEXTURE_BORDER), 0);
  EXPECT_EQ(levelParam(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH), 0);
  // Borders are stripped (SPEC_NOTES 0): 10x10 with border 1 reads back 8x8, border 0.
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 10, 10, 1, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_EQ(levelParam(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH), 8);
  EXPECT_EQ(levelParam(GL_TEXTURE_2D, 0, GL_TEXTURE_BORDER), 0);
  GLint v = -7;
  glGetTexLevelParameteriv(GL_TEXTURE_2D, -1, GL_TEXTURE_WIDTH, &v);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_MIN_FILTER, &v);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glGetTexLevelParameteriv(GL_TEXTURE_CUBE_MAP + 0x100, 0, GL_TEXTURE_WIDTH, &v);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  EXPECT_EQ(v, -7);
}

// ---- parameters ---------------------------------------------------------------------------

TEST_F(TextureImage, TexParameterRules) {
  GLint v = 0;
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_CLAMP);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_NEAREST);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, -1);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  glTexParameteri(GL_PROXY_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &v);
  EXPECT_EQ(v, GL_NEAREST_MIPMAP_LINEAR);  // unchanged default
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, &v);
  EXPECT_EQ(v, GL_CLAMP_TO_EDGE);
  const GLfloat border[4] = {0.25f, 2.0f, -1.0f, 0.5f};
  glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
  GLfloat got[4];
  glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, got);
  EXPECT_FLOAT_EQ(got[0], 0.25f);
  EXPECT_FLOAT_EQ(got[1], 1.0f);  // clamped when specified
  EXPECT_FLOAT_EQ(got[2], 0.0f);
  glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, 0.5f);
  GLfloat pr = 0;
  glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, &pr);
  EXPECT_FLOAT_EQ(pr, 0.5f);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// ---- texture objects ----------------------------------------------------------------------

TEST_F(TextureImage, DeleteUnbindsFromEveryUnit) {
  GLuint t = 0;
  glGenTextures(1, &t);
  EXPECT_EQ(glIsTexture(t), GL_FALSE);  // a name, not yet an object
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, t);
  EXPECT_EQ(glIsTexture(t), GL_TRUE);
  glActiveTexture(GL_TEXTURE2);
  glBindTexture(GL_TEXTURE_2D, t);
  glDeleteTextures(1, &t);
  GLint bound = -1;
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
  EXPECT_EQ(bound, 0);
  glActiveTexture(GL_TEXTURE1);
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
  EXPECT_EQ(bound, 0);
  glActiveTexture(GL_TEXTURE0);
  EXPECT_EQ(glIsTexture(t), GL_FALSE);
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
  EXPECT_EQ(GLuint(bound), tex);  // unit 0 untouched
  // Binding a name as another target is an error.
  glBindTexture(GL_TEXTURE_1D, tex);
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
  glGenTextures(-1, &t);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  EXPECT_EQ(glIsTexture(0), GL_FALSE);
}

TEST_F(TextureImage, PrioritiesAndResidency) {
  const GLclampf p[1] = {2.0f};
  glPrioritizeTextures(1, &tex, p);
  GLfloat pr = 0;
  glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, &pr);
  EXPECT_FLOAT_EQ(pr, 1.0f);  // clamped
  GLboolean res[1] = {GL_FALSE};
  EXPECT_EQ(glAreTexturesResident(1, &tex, res), GL_TRUE);
  GLint r = 0;
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_RESIDENT, &r);
  EXPECT_EQ(r, GL_TRUE);
  const GLuint zero = 0;
  EXPECT_EQ(glAreTexturesResident(1, &zero, res), GL_FALSE);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
}

// ---- GLU ----------------------------------------------------------------------------------

TEST_F(TextureImage, GluBuild2DMipmapsSizesAndRestoresUnpack) {
  std::vector<uint8_t> img(640 * 480 * 3, 90);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  EXPECT_EQ(gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB8, 640, 480, GL_RGB, GL_UNSIGNED_BYTE, img.data()), 0);
  EXPECT_EQ(levelParam(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH), 512);
  EXPECT_EQ(levelParam(GL_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT), 512);
  EXPECT_EQ(levelParam(GL_TEXTURE_2D, 9, GL_TEXTURE_WIDTH), 1);
  EXPECT_EQ(levelParam(GL_TEXTURE_2D, 10, GL_TEXTURE_WIDTH), 0);
  GLint a = 0;
  glGetIntegerv(GL_UNPACK_ALIGNMENT, &a);
  EXPECT_EQ(a, 1);
  // 2x2 halving rounds: (0 + 0 + 255 + 254 + 2) / 4 = 127.
  const uint8_t l[4] = {0, 0, 255, 254};
  EXPECT_EQ(gluBuild2DMipmaps(GL_TEXTURE_2D, GL_LUMINANCE8, 2, 2, GL_LUMINANCE, GL_UNSIGNED_BYTE, l), 0);
  uint8_t out = 0;
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetTexImage(GL_TEXTURE_2D, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, &out);
  EXPECT_EQ(out, 127);
  EXPECT_EQ(gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, -1, 2, GL_RGBA, GL_UNSIGNED_BYTE, l), GLU_INVALID_VALUE);
  EXPECT_EQ(gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 2, 2, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, l), GLU_INVALID_OPERATION);
  EXPECT_EQ(gluCheckExtension(reinterpret_cast<const GLubyte*>("GL_b"), reinterpret_cast<const GLubyte*>("GL_a GL_b")),
            GL_TRUE);
}

// MAP_COLOR applies to uploads (§3.8.1 with §3.6.5), after scale and bias: each component picks
// entry round(c · (size − 1)) of its map, ties to even (probed on the reference). Turning
// MAP_COLOR off afterwards leaves the stored texels mapped.
TEST_F(TextureImage, MapColorAppliesOnUpload) {
  const GLfloat r[4] = {0.9f, 0.1f, 0.6f, 0.3f}, g[2] = {0.25f, 0.75f}, b[3] = {1.0f, 0.5f, 0.0f},
                a[5] = {0.2f, 0.4f, 0.6f, 0.8f, 1.0f};
  glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 4, r);
  glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 2, g);
  glPixelMapfv(GL_PIXEL_MAP_B_TO_B, 3, b);
  glPixelMapfv(GL_PIXEL_MAP_A_TO_A, 5, a);
  const GLubyte src[8] = {144, 75, 160, 10, 85, 200, 0, 255};
  glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, src);
  glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
  GLubyte out[4] = {};
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
  EXPECT_GL_ERROR(GL_NO_ERROR);
  EXPECT_EQ(out[0], 153);  // 144/255 · 3 = 1.69 -> entry 2, 0.6
  EXPECT_EQ(out[1], 64);   // 75/255 -> entry 0, 0.25
  EXPECT_EQ(out[2], 128);  // 160/255 · 2 = 1.25 -> entry 1, 0.5
  EXPECT_EQ(out[3], 51);   // 10/255 · 4 = 0.16 -> entry 0, 0.2
  glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
  glPixelTransferf(GL_RED_SCALE, 0.5f);  // 85/255 · 0.5 · 3 = 0.5: the tie goes to entry 0
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, src + 4);
  glPixelTransferf(GL_RED_SCALE, 1.0f);
  glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
  EXPECT_EQ(out[0], 230);
  EXPECT_EQ(out[1], 191);
  EXPECT_EQ(out[2], 255);
  EXPECT_EQ(out[3], 255);
}

}  // namespace

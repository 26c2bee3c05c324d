// tests/unit/OSMesaTest.cpp — the OSMesa context API with Mesa's semantics: buffer formats
// and orientation, row length, the depth and colour buffer accessors, GetIntegerv, bad
// arguments, several contexts, and GetProcAddress (NULL for what is not implemented).
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <vector>

namespace {

// Clears to a colour whose channels are all different, then fills the bottom-left pixel red.
void drawMarker(int w, int h) {
  glClearColor(0.2f, 0.4f, 0.6f, 0.8f);  // bytes 51, 102, 153, 204
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 0, 1, 1);
  glClearColor(1, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  glFinish();
  (void)w;
  (void)h;
}

TEST(OSMesa, FormatsLayOutBytesAsNamed) {
  struct Case {
    GLenum format;
    GLenum type;
    int bpp;
    std::vector<uint8_t> clear;  // the clear colour in the buffer's byte order
  };
  const Case cases[] = {
      {OSMESA_RGBA, GL_UNSIGNED_BYTE, 4, {51, 102, 153, 204}},
      {OSMESA_BGRA, GL_UNSIGNED_BYTE, 4, {153, 102, 51, 204}},
      {OSMESA_ARGB, GL_UNSIGNED_BYTE, 4, {204, 51, 102, 153}},
      {OSMESA_RGB, GL_UNSIGNED_BYTE, 3, {51, 102, 153}},
      {OSMESA_BGR, GL_UNSIGNED_BYTE, 3, {153, 102, 51}},
  };
  for (const Case& c : cases) {
    OSMesaContext ctx = OSMesaCreateContextExt(c.format, 16, 0, 0, nullptr);
    ASSERT_NE(ctx, nullptr);
    std::vector<uint8_t> buf(size_t(8) * 4 * size_t(c.bpp), 0);
    ASSERT_TRUE(OSMesaMakeCurrent(ctx, buf.data(), c.type, 8, 4));
    drawMarker(8, 4);
    // Y_UP (the default): row 0 of memory is the bottom row, so pixel 0 is the red marker.
    // Its first byte: R (RGBA, RGB) = 255, B (BGRA, BGR) = 0, A (ARGB) = 255.
    const bool blueFirst = c.format == OSMESA_BGRA || c.format == OSMESA_BGR;
    EXPECT_EQ(buf[0], blueFirst ? 0 : 255) << "format " << c.format;
    for (int k = 0; k < c.bpp; ++k) EXPECT_EQ(buf[size_t(c.bpp) + k], c.clear[k]) << "format " << c.format;
    OSMesaDestroyContext(ctx);
  }
}

TEST(OSMesa, Rgb565PacksFiveSixFive) {
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGB_565, 0, 0, 0, nullptr);
  ASSERT_NE(ctx, nullptr);
  std::vector<uint16_t> buf(16, 0);
  EXPECT_FALSE(OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, 4, 4));  // wrong type
  ASSERT_TRUE(OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_SHORT_5_6_5, 4, 4));
  glClearColor(1, 0, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glFinish();
  EXPECT_EQ(buf[5], 0xF81F);
  GLint bits[3];
  glGetIntegerv(GL_RED_BITS, &bits[0]);
  glGetIntegerv(GL_GREEN_BITS, &bits[1]);
  glGetIntegerv(GL_ALPHA_BITS, &bits[2]);
  EXPECT_EQ(bits[0], 5);
  EXPECT_EQ(bits[1], 6);
  EXPECT_EQ(bits[2], 0);
  OSMesaDestroyContext(ctx);
}

TEST(OSMesa, YDownAndRowLength) {
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
  ASSERT_NE(ctx, nullptr);
  const int w = 4, h = 3, rowLength = 6;
  std::vector<uint32_t> buf(size_t(rowLength) * h, 0xdeadbeefu);
  ASSERT_TRUE(OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, w, h));
  OSMesaPixelStore(OSMESA_Y_UP, 0);
  OSMesaPixelStore(OSMESA_ROW_LENGTH, rowLength);
  GLint v = -1;
  OSMesaGetIntegerv(OSMESA_Y_UP, &v);
  EXPECT_EQ(v, 0);
  OSMesaGetIntegerv(OSMESA_ROW_LENGTH, &v);
  EXPECT_EQ(v, rowLength);
  drawMarker(w, h);
  uint8_t first[4];
  // Y down: the bottom-left marker is in the last row of memory, at rowLength stride.
  std::memcpy(first, &buf[size_t(h - 1) * rowLength], 4);
  EXPECT_EQ(first[0], 255);
  EXPECT_EQ(first[1], 0);
  EXPECT_EQ(buf[size_t(w)], 0xdeadbeefu);  // padding past the row is untouched
  OSMesaDestroyContext(ctx);
}

TEST(OSMesa, GetIntegervAndBuffers) {
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 32, 8, 0, nullptr);
  ASSERT_NE(ctx, nullptr);
  std::vector<uint8_t> buf(size_t(5) * 7 * 4);
  ASSERT_TRUE(OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, 5, 7));
  GLint v;
  OSMesaGetIntegerv(OSMESA_WIDTH, &v);
  EXPECT_EQ(v, 5);
  OSMesaGetIntegerv(OSMESA_HEIGHT, &v);
  EXPECT_EQ(v, 7);
  OSMesaGetIntegerv(OSMESA_FORMAT, &v);
  EXPECT_EQ(v, OSMESA_RGBA);
  OSMesaGetIntegerv(OSMESA_TYPE, &v);
  EXPECT_EQ(v, GL_UNSIGNED_BYTE);
  glGetIntegerv(GL_DEPTH_BITS, &v);
  EXPECT_EQ(v, 24);  // a request for 32 gives 24, as on Mesa
  glGetIntegerv(GL_DOUBLEBUFFER, &v);
  EXPECT_EQ(v, 0);
  GLint vp[4];  // the first make-current sets the viewport to the buffer
  glGetIntegerv(GL_VIEWPORT, vp);
  EXPECT_EQ(vp[2], 5);
  EXPECT_EQ(vp[3], 7);

  glClearDepth(0.5);
  glClear(GL_DEPTH_BUFFER_BIT);
  GLint w = 0, h = 0, bpv = 0;
  void* depth = nullptr;
  ASSERT_TRUE(OSMesaGetDepthBuffer(ctx, &w, &h, &bpv, &depth));
  EXPECT_EQ(w, 5);
  EXPECT_EQ(h, 7);
  EXPECT_EQ(bpv, 4);
  EXPECT_NEAR(double(static_cast<uint32_t*>(depth)[0]), 0.5 * 16777215.0, 1.0);

  GLint fmt = 0;
  void* color = nullptr;
  ASSERT_TRUE(OSMesaGetColorBuffer(ctx, &w, &h, &fmt, &color));
  EXPECT_EQ(color, buf.data());
  EXPECT_EQ(fmt, OSMESA_RGBA);
  EXPECT_EQ(OSMesaGetCurrentContext(), ctx);
  OSMesaDestroyContext(ctx);
  EXPECT_EQ(OSMesaGetCurrentContext(), nullptr);
}

TEST(OSMesa, BadArgumentsFail) {
  EXPECT_EQ(OSMesaCreateContextExt(OSMESA_COLOR_INDEX, 16, 0, 0, nullptr), nullptr);
  EXPECT_EQ(OSMesaCreateContextExt(0x1234, 16, 0, 0, nullptr), nullptr);
  OSMesaContext ctx = OSMesaCreateContext(OSMESA_RGBA, nullptr);
  ASSERT_NE(ctx, nullptr);
  std::vector<uint8_t> buf(64);
  EXPECT_FALSE(OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_SHORT_5_6_5, 4, 4));
  EXPECT_FALSE(OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, 0, 4));
  EXPECT_FALSE(OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, 4, -1));
  EXPECT_FALSE(OSMesaMakeCurrent(ctx, nullptr, GL_UNSIGNED_BYTE, 4, 4));
  EXPECT_FALSE(OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, 100000, 4));
  EXPECT_EQ(OSMesaGetCurrentContext(), nullptr);
  const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_PROFILE, OSMESA_CORE_PROFILE, 0};
  EXPECT_EQ(OSMesaCreateContextAttribs(attribs, nullptr), nullptr);  // no core profile
  const int compat[] = {OSMESA_FORMAT, OSMESA_BGRA, OSMESA_DEPTH_BITS, 16, 0};
  OSMesaContext c2 = OSMesaCreateContextAttribs(compat, nullptr);
  EXPECT_NE(c2, nullptr);
  OSMesaDestroyContext(c2);
  OSMesaDestroyContext(ctx);
}

TEST(OSMesa, RebindingResizesAndContextsAreSeparate) {
  OSMesaContext a = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, nullptr);
  OSMesaContext b = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, nullptr);
  std::vector<uint32_t> bufA(16), bufB(64), bufA2(64);
  ASSERT_TRUE(OSMesaMakeCurrent(a, bufA.data(), GL_UNSIGNED_BYTE, 4, 4));
  glClearColor(1, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  ASSERT_TRUE(OSMesaMakeCurrent(b, bufB.data(), GL_UNSIGNED_BYTE, 8, 8));
  glClearColor(0, 1, 0, 1);  // context b's state only
  glClear(GL_COLOR_BUFFER_BIT);
  glFinish();
  ASSERT_TRUE(OSMesaMakeCurrent(a, bufA2.data(), GL_UNSIGNED_BYTE, 8, 8));  // a, new size
  GLfloat cc[4];
  glGetFloatv(GL_COLOR_CLEAR_VALUE, cc);
  EXPECT_EQ(cc[0], 1.0f);
  EXPECT_EQ(cc[1], 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glFinish();
  EXPECT_EQ(bufA[0], 0xff0000ffu);   // a's first buffer got red when a was switched away
  EXPECT_EQ(bufB[63], 0xff00ff00u);
  EXPECT_EQ(bufA2[63], 0xff0000ffu);
  OSMesaDestroyContext(a);
  OSMesaDestroyContext(b);
}

TEST(OSMesa, ProcAddressOnlyForImplementedNames) {
  EXPECT_NE(OSMesaGetProcAddress("glClear"), nullptr);
  EXPECT_NE(OSMesaGetProcAddress("OSMesaGetDepthBuffer"), nullptr);
  EXPECT_EQ(OSMesaGetProcAddress("glNotAFunction"), nullptr);
  EXPECT_EQ(OSMesaGetProcAddress(nullptr), nullptr);
  using ClearFn = void (*)(GLbitfield);
  EXPECT_EQ(reinterpret_cast<ClearFn>(OSMesaGetProcAddress("glClear")), &glClear);
}

}  // namespace

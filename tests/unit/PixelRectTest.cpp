// tests/unit/PixelRectTest.cpp — glDrawPixels, glCopyPixels, glPixelZoom, glPixelMap and the
// pixel-mode state (src/state/api_draw_pixels.cpp, PixelDraw.cpp, api_copy_pixels.cpp,
// api_pixel_map.cpp, src/raster/PixelRect.cpp): errors, placement and zoom, depth and stencil
// images, overlapping copies, MAP_COLOR, queries, PIXEL_MODE_BIT, display lists, bad input.
#define GL_GLEXT_PROTOTYPES 1  // glWindowPos2f (GL 1.4) is declared in glext.h
#include <GL/glext.h>

#include <cmath>
#include <vector>

#include "GLTestUtil.h"

namespace {

constexpr int W = 16, H = 16;

class PixelRect : public ::testing::Test {
 protected:
  gltest::Context ctx{W, H};
  void SetUp() override {
    ASSERT_TRUE(ctx.ok());
    gltest::windowOrtho(W, H);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  }
  uint32_t at(const std::vector<uint32_t>& px, int x, int y) { return px[size_t(y) * W + size_t(x)]; }
};

// A w x h RGBA image whose pixel (i, j) is (10 i, 10 j, 7, 255).
std::vector<uint8_t> ramp(int w, int h) {
  std::vector<uint8_t> v(size_t(w) * size_t(h) * 4);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      uint8_t* p = &v[(size_t(j) * size_t(w) + size_t(i)) * 4];
      p[0] = uint8_t(10 * i), p[1] = uint8_t(10 * j), p[2] = 7, p[3] = 255;
    }
  return v;
}

TEST_F(PixelRect, DrawPixelsErrors) {
  const uint8_t img[64] = {};
  glDrawPixels(-1, 1, GL_RGBA, GL_UNSIGNED_BYTE, img);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  glDrawPixels(1, 1, GL_INTENSITY, GL_UNSIGNED_BYTE, img);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glDrawPixels(1, 1, GL_RGBA, GL_DOUBLE, img);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glDrawPixels(1, 1, GL_RGBA, GL_BITMAP, img);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, img);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  glDrawPixels(1, 1, GL_BGR, GL_UNSIGNED_BYTE_3_3_2, img);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  glDrawPixels(1, 1, GL_STENCIL_INDEX, GL_BITMAP, img);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glCopyPixels(0, 0, 1, 1, GL_RGBA);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glCopyPixels(0, 0, -1, 1, GL_COLOR);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  glBegin(GL_TRIANGLES);
  glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, img);
  glEnd();
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
}

TEST(PixelRectBuffers, DepthAndStencilNeedTheirBuffers) {
  gltest::Context c(8, 8, 0, 0);
  ASSERT_TRUE(c.ok());
  const float z[4] = {0.5f, 0.5f, 0.5f, 0.5f};
  glDrawPixels(2, 2, GL_DEPTH_COMPONENT, GL_FLOAT, z);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  glDrawPixels(2, 2, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, z);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  glCopyPixels(0, 0, 2, 2, GL_DEPTH);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  glCopyPixels(0, 0, 2, 2, GL_STENCIL);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  glCopyPixels(0, 0, 2, 2, GL_COLOR);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(PixelRect, PlacementRoundsHalfAwayAndInvalidPositionDrawsNothing) {
  const auto img = ramp(3, 2);
  glRasterPos2f(2.5f, 4.49f);  // lroundf: (3, 4)
  glDrawPixels(3, 2, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  auto px = ctx.read();
  EXPECT_EQ(at(px, 3, 4), gltest::rgba(0, 0, 7));
  EXPECT_EQ(at(px, 5, 5), gltest::rgba(20, 10, 7));
  EXPECT_EQ(at(px, 2, 4), 0u);
  EXPECT_EQ(at(px, 6, 4), 0u);
  glClear(GL_COLOR_BUFFER_BIT);
  glRasterPos2f(-3, 4);  // invalid
  GLboolean valid = GL_TRUE;
  glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
  EXPECT_FALSE(valid);
  glDrawPixels(3, 2, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  glCopyPixels(0, 0, 4, 4, GL_COLOR);
  for (uint32_t p : ctx.read()) ASSERT_EQ(p, 0u);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(PixelRect, ZoomReplicatesAndMirrors) {
  const auto img = ramp(3, 2);
  glPixelZoom(2, 3);
  glRasterPos2i(1, 1);
  glDrawPixels(3, 2, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  auto px = ctx.read();
  EXPECT_EQ(at(px, 1, 1), gltest::rgba(0, 0, 7));
  EXPECT_EQ(at(px, 2, 3), gltest::rgba(0, 0, 7));
  EXPECT_EQ(at(px, 3, 4), gltest::rgba(10, 10, 7));
  EXPECT_EQ(at(px, 6, 6), gltest::rgba(20, 10, 7));
  EXPECT_EQ(at(px, 7, 1), 0u);
  EXPECT_EQ(at(px, 1, 7), 0u);
  glClear(GL_COLOR_BUFFER_BIT);
  glPixelZoom(-1, 1);  // column 0 at x = 10 .. column 2 at x = 8
  glRasterPos2i(11, 1);
  glDrawPixels(3, 2, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  px = ctx.read();
  EXPECT_EQ(at(px, 10, 1), gltest::rgba(0, 0, 7));
  EXPECT_EQ(at(px, 8, 1), gltest::rgba(20, 0, 7));
  EXPECT_EQ(at(px, 11, 1), 0u);
  EXPECT_EQ(at(px, 7, 1), 0u);
  glPixelZoom(1, 1);
}

TEST_F(PixelRect, FormatsExpandToRgba) {
  const uint8_t v[2] = {100, 200};
  glRasterPos2i(0, 0);
  glDrawPixels(1, 1, GL_ALPHA, GL_UNSIGNED_BYTE, v);
  glRasterPos2i(1, 0);
  glDrawPixels(1, 1, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, v);
  glRasterPos2i(2, 0);
  glDrawPixels(1, 1, GL_GREEN, GL_UNSIGNED_BYTE, v);
  const float f[3] = {-0.5f, 0.5f, 2.0f};
  glRasterPos2i(3, 0);
  glDrawPixels(1, 1, GL_BGR, GL_FLOAT, f);
  const auto px = ctx.read();
  EXPECT_EQ(at(px, 0, 0), gltest::rgba(0, 0, 0, 100));
  EXPECT_EQ(at(px, 1, 0), gltest::rgba(100, 100, 100, 200));
  EXPECT_EQ(at(px, 2, 0), gltest::rgba(0, 100, 0, 255));
  EXPECT_EQ(at(px, 3, 0), gltest::rgba(255, 128, 0, 255));
}

TEST_F(PixelRect, DepthImageWritesThroughTheDepthTestOnly) {
  const float z[2] = {0.25f, 0.75f};
  glRasterPos2i(0, 0);
  glDrawPixels(2, 1, GL_DEPTH_COMPONENT, GL_FLOAT, z);  // depth test off: nothing written
  GLuint d[2];
  glReadPixels(0, 0, 2, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, d);
  EXPECT_EQ(d[0] >> 8, 0xffffffu);
  glEnable(GL_DEPTH_TEST);
  glClearDepth(0.5);
  glClear(GL_DEPTH_BUFFER_BIT | GL_COLOR_BUFFER_BIT);
  glColor3f(0.2f, 0.4f, 0.6f);
  glRasterPos2i(0, 0);
  glDrawPixels(2, 1, GL_DEPTH_COMPONENT, GL_FLOAT, z);  // LESS: only 0.25 passes
  glReadPixels(0, 0, 2, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, d);
  EXPECT_EQ(d[0] >> 8, uint32_t(std::nearbyint(0.25f * 16777215.0f)));
  EXPECT_EQ(d[1] >> 8, uint32_t(std::nearbyint(0.5f * 16777215.0f)));
  const auto px = ctx.read();
  EXPECT_EQ(at(px, 0, 0), gltest::rgba(51, 102, 153));  // the raster colour
  EXPECT_EQ(at(px, 1, 0), 0u);
}

TEST_F(PixelRect, StencilImageHonoursWriteMaskNotTest) {
  const uint8_t s[4] = {1, 2, 3, 200};
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_NEVER, 0, 0xff);
  glClearStencil(0xff);
  glClear(GL_STENCIL_BUFFER_BIT);
  glStencilMask(0x0f);
  glRasterPos2i(0, 0);
  glDrawPixels(4, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s);
  GLubyte out[4];
  glReadPixels(0, 0, 4, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, out);
  EXPECT_EQ(out[0], 0xf1);
  EXPECT_EQ(out[1], 0xf2);
  EXPECT_EQ(out[3], 0xf8);
  for (uint32_t p : ctx.read()) ASSERT_EQ(p, 0u);  // colour untouched
}

TEST_F(PixelRect, CopyPixelsOverlapReadsTheSourceFirst) {
  const auto img = ramp(8, 1);
  glRasterPos2i(0, 0);
  glDrawPixels(8, 1, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  glRasterPos2i(2, 0);
  glCopyPixels(0, 0, 8, 1, GL_COLOR);
  auto px = ctx.read();
  for (int x = 2; x < 10; ++x) EXPECT_EQ(at(px, x, 0), gltest::rgba(uint8_t(10 * (x - 2)), 0, 7)) << x;
  glRasterPos2i(0, 0);
  glCopyPixels(3, 0, 8, 1, GL_COLOR);
  px = ctx.read();
  for (int x = 0; x < 7; ++x) EXPECT_EQ(at(px, x, 0), gltest::rgba(uint8_t(10 * (x + 1)), 0, 7)) << x;
}

TEST_F(PixelRect, MapColorLooksUpRedAndGreen) {
  const float rmap[2] = {0.2f, 0.8f};
  glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 2, rmap);
  glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
  const uint8_t img[8] = {10, 0, 0, 255, 250, 0, 0, 255};
  glRasterPos2i(0, 0);
  glDrawPixels(2, 1, GL_RGBA, GL_UNSIGNED_BYTE, img);
  glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
  const auto px = ctx.read();
  EXPECT_EQ(gltest::channel(at(px, 0, 0), 0), 51);   // map[0] = 0.2
  EXPECT_EQ(gltest::channel(at(px, 1, 0), 0), 204);  // map[1] = 0.8
  EXPECT_EQ(gltest::channel(at(px, 0, 0), 1), 0);    // G_TO_G default: one entry, 0
}

// Colour indices (§3.6.5): INDEX_SHIFT/OFFSET, then I_TO_R/G/B/A with the index masked to the
// map size (not probed on the reference; the spec's rule).
TEST_F(PixelRect, ColorIndexImagesGoThroughTheIndexMaps) {
  const float r[2] = {0.2f, 1}, g[2] = {0, 0.6f}, a[1] = {1};
  glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 2, r);
  glPixelMapfv(GL_PIXEL_MAP_I_TO_G, 2, g);
  glPixelMapfv(GL_PIXEL_MAP_I_TO_A, 1, a);
  const uint8_t idx[3] = {0, 1, 2};
  glPixelTransferi(GL_INDEX_OFFSET, 1);
  glRasterPos2i(0, 0);
  glDrawPixels(3, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, idx);
  glPixelTransferi(GL_INDEX_OFFSET, 0);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  const auto px = ctx.read();
  EXPECT_EQ(at(px, 0, 0), gltest::rgba(255, 153, 0, 255));  // index 1
  EXPECT_EQ(at(px, 1, 0), gltest::rgba(51, 0, 0, 255));     // index 2 & 1 = 0
  EXPECT_EQ(at(px, 2, 0), gltest::rgba(255, 153, 0, 255));  // index 3 & 1 = 1
}

TEST_F(PixelRect, PixelMapLimitsAndConversions) {
  GLint v = 0;
  glGetIntegerv(GL_MAX_PIXEL_MAP_TABLE, &v);
  EXPECT_EQ(v, 256);
  glGetIntegerv(GL_PIXEL_MAP_S_TO_S_SIZE, &v);
  EXPECT_EQ(v, 1);
  const float vals[4] = {-0.5f, 0.25f, 1.5f, 0.7f};
  glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 0, vals);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 257, vals);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  glPixelMapfv(GL_PIXEL_MAP_I_TO_G, 3, vals);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  glPixelMapfv(GL_ZOOM_X, 2, vals);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 3, vals);  // not a power of two: fine for R_TO_R
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 4, vals);
  float f[4];
  glGetPixelMapfv(GL_PIXEL_MAP_R_TO_R, f);
  EXPECT_EQ(f[0], 0.0f);
  EXPECT_EQ(f[1], 0.25f);
  EXPECT_EQ(f[2], 1.0f);
  GLuint ui[4];
  glGetPixelMapuiv(GL_PIXEL_MAP_R_TO_R, ui);
  EXPECT_EQ(ui[1], 1073741823u);
  GLushort us[4];
  glGetPixelMapusv(GL_PIXEL_MAP_R_TO_R, us);
  EXPECT_EQ(us[1], 16384);
  EXPECT_EQ(us[3], 45874);
  const GLuint half = 2147483648u;
  glPixelMapuiv(GL_PIXEL_MAP_G_TO_G, 1, &half);
  glGetPixelMapfv(GL_PIXEL_MAP_G_TO_G, f);
  EXPECT_EQ(f[0], 0.5f);
  const float idx[2] = {7, 300};
  glPixelMapfv(GL_PIXEL_MAP_I_TO_I, 2, idx);
  glGetPixelMapfv(GL_PIXEL_MAP_I_TO_I, f);
  EXPECT_EQ(f[1], 300.0f);  // index maps are not clamped
}

TEST_F(PixelRect, QueriesAndPixelModeBit) {
  glPixelZoom(2.5f, -1);
  glPixelTransferi(GL_MAP_COLOR, 1);
  glPixelTransferi(GL_INDEX_SHIFT, -3);
  const float m[2] = {0.5f, 1};
  glPixelMapfv(GL_PIXEL_MAP_B_TO_B, 2, m);
  glPushAttrib(GL_PIXEL_MODE_BIT);
  glPixelZoom(1, 1);
  glPixelTransferi(GL_MAP_COLOR, 0);
  glPixelTransferi(GL_INDEX_SHIFT, 0);
  glPixelMapfv(GL_PIXEL_MAP_B_TO_B, 1, m);
  GLfloat z = 0;
  glGetFloatv(GL_ZOOM_X, &z);
  EXPECT_EQ(z, 1.0f);
  glPopAttrib();
  glGetFloatv(GL_ZOOM_X, &z);
  EXPECT_EQ(z, 2.5f);
  glGetFloatv(GL_ZOOM_Y, &z);
  EXPECT_EQ(z, -1.0f);
  GLboolean b = GL_FALSE;
  glGetBooleanv(GL_MAP_COLOR, &b);
  EXPECT_TRUE(b);
  GLint v = 0;
  glGetIntegerv(GL_INDEX_SHIFT, &v);
  EXPECT_EQ(v, -3);
  glGetIntegerv(GL_PIXEL_MAP_B_TO_B_SIZE, &v);
  EXPECT_EQ(v, 1);  // the maps are not PIXEL_MODE_BIT state on the reference: the pop keeps them
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(PixelRect, DisplayListKeepsTheCompiledImage) {
  auto img = ramp(2, 2);
  const GLuint list = glGenLists(1);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 1);  // compile-time unpack: rows of one pixel
  glNewList(list, GL_COMPILE);
  glDrawPixels(1, 2, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  glEndList();
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  for (auto& b : img) b = 0;  // the list holds its own copy
  glRasterPos2i(4, 4);
  glCallList(list);
  const auto px = ctx.read();
  EXPECT_EQ(at(px, 4, 4), gltest::rgba(0, 0, 7));   // pixel 0 of ramp(2, 2)
  EXPECT_EQ(at(px, 4, 5), gltest::rgba(10, 0, 7));  // pixel 1: the second "row" of one pixel
  glDeleteLists(list, 1);
}

TEST_F(PixelRect, HugeImagesAndZoomsStayInside) {
  std::vector<uint8_t> wide(size_t(100000) * 4, 200);
  glRasterPos2i(0, 0);
  glPixelZoom(1e30f, 1e-30f);
  glDrawPixels(100000, 1, GL_RGBA, GL_UNSIGNED_BYTE, wide.data());
  glPixelZoom(-1e30f, 1e30f);
  glRasterPos2i(8, 8);
  glDrawPixels(100000, 1, GL_RGBA, GL_UNSIGNED_BYTE, wide.data());
  glPixelZoom(1, 1);
  glWindowPos2f(-50000, 3);
  glDrawPixels(100000, 1, GL_RGBA, GL_UNSIGNED_BYTE, wide.data());
  glCopyPixels(-100, -100, 1000, 1000, GL_COLOR);
  const auto px = ctx.read();
  EXPECT_EQ(at(px, 0, 3), gltest::rgba(200, 200, 200, 200));
  EXPECT_TRUE(ctx.guardsIntact());
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

}  // namespace

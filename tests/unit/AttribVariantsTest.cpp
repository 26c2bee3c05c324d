// tests/unit/AttribVariantsTest.cpp — every per-type variant of glColor, glTexCoord, glNormal,
// glVertex and glRect reaches the same state: current values read back through glGet, vertices
// and rectangles counted through the rasterizer's statistics. Integer colours and normals map by
// GL 1.5 table 2.9 (the largest positive value of each type is 1.0). Written out call by call
// so that each entry point is exercised by name.
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <gl_compat.h>
#include <gtest/gtest.h>

#include <vector>

namespace {

class AttribVariants : public ::testing::Test {
 protected:
  void SetUp() override {
    ctx_ = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, nullptr);
    ASSERT_NE(ctx_, nullptr);
    buf_.resize(32 * 32 * 4);
    ASSERT_TRUE(OSMesaMakeCurrent(ctx_, buf_.data(), GL_UNSIGNED_BYTE, 32, 32));
  }
  void TearDown() override { OSMesaDestroyContext(ctx_); }
  static void expectColor(float r, float g, float b, float a, const char* what) {
    GLfloat c[4];
    glGetFloatv(GL_CURRENT_COLOR, c);
    EXPECT_NEAR(c[0], r, 1e-6) << what;
    EXPECT_NEAR(c[1], g, 1e-6) << what;
    EXPECT_NEAR(c[2], b, 1e-6) << what;
    EXPECT_NEAR(c[3], a, 1e-6) << what;
    glColor4f(0, 0, 0, 0);  // reset, so the next variant must set every channel itself
  }
  static void expectTexCoord(float s, float t, float r, float q, const char* what) {
    GLfloat c[4];
    glGetFloatv(GL_CURRENT_TEXTURE_COORDS, c);
    EXPECT_EQ(c[0], s) << what;
    EXPECT_EQ(c[1], t) << what;
    EXPECT_EQ(c[2], r) << what;
    EXPECT_EQ(c[3], q) << what;
    glTexCoord4f(9, 9, 9, 9);
  }
  static void expectNormal(float x, float y, float z, const char* what) {
    GLfloat n[3];
    glGetFloatv(GL_CURRENT_NORMAL, n);
    EXPECT_NEAR(n[0], x, 1e-6) << what;
    EXPECT_NEAR(n[1], y, 1e-6) << what;
    EXPECT_NEAR(n[2], z, 1e-6) << what;
    glNormal3f(0, 0, 0);
  }
  OSMesaContext ctx_ = nullptr;
  std::vector<unsigned char> buf_;
};

TEST_F(AttribVariants, ColorVariantsSetTheCurrentColour) {
  glColor3b(127, 0, 127);
  expectColor(1.0f, 1.0f / 255.0f, 1.0f, 1.0f, "glColor3b");
  { const GLbyte v[3] = {127, 0, 127}; glColor3bv(v); }
  expectColor(1.0f, 1.0f / 255.0f, 1.0f, 1.0f, "glColor3bv");
  glColor3ub(255, 0, 255);
  expectColor(1.0f, 0.0f, 1.0f, 1.0f, "glColor3ub");
  { const GLubyte v[3] = {255, 0, 255}; glColor3ubv(v); }
  expectColor(1.0f, 0.0f, 1.0f, 1.0f, "glColor3ubv");
  glColor3s(32767, 0, 32767);
  expectColor(1.0f, 1.0f / 65535.0f, 1.0f, 1.0f, "glColor3s");
  { const GLshort v[3] = {32767, 0, 32767}; glColor3sv(v); }
  expectColor(1.0f, 1.0f / 65535.0f, 1.0f, 1.0f, "glColor3sv");
  glColor3us(65535, 0, 65535);
  expectColor(1.0f, 0.0f, 1.0f, 1.0f, "glColor3us");
  { const GLushort v[3] = {65535, 0, 65535}; glColor3usv(v); }
  expectColor(1.0f, 0.0f, 1.0f, 1.0f, "glColor3usv");
  glColor3i(2147483647, 0, 2147483647);
  expectColor(1.0f, float(1.0 / 4294967295.0), 1.0f, 1.0f, "glColor3i");
  { const GLint v[3] = {2147483647, 0, 2147483647}; glColor3iv(v); }
  expectColor(1.0f, float(1.0 / 4294967295.0), 1.0f, 1.0f, "glColor3iv");
  glColor3ui(4294967295u, 0, 4294967295u);
  expectColor(1.0f, 0.0f, 1.0f, 1.0f, "glColor3ui");
  { const GLuint v[3] = {4294967295u, 0, 4294967295u}; glColor3uiv(v); }
  expectColor(1.0f, 0.0f, 1.0f, 1.0f, "glColor3uiv");
  glColor3f(1.0f, 0, 1.0f);
  expectColor(1.0f, 0.0f, 1.0f, 1.0f, "glColor3f");
  { const GLfloat v[3] = {1.0f, 0, 1.0f}; glColor3fv(v); }
  expectColor(1.0f, 0.0f, 1.0f, 1.0f, "glColor3fv");
  glColor3d(1.0, 0, 1.0);
  expectColor(1.0f, 0.0f, 1.0f, 1.0f, "glColor3d");
  { const GLdouble v[3] = {1.0, 0, 1.0}; glColor3dv(v); }
  expectColor(1.0f, 0.0f, 1.0f, 1.0f, "glColor3dv");
  glColor4b(127, 0, 127, 127);
  expectColor(1.0f, 1.0f / 255.0f, 1.0f, 1.0f, "glColor4b");
  { const GLbyte v[4] = {127, 0, 127, 127}; glColor4bv(v); }
  expectColor(1.0f, 1.0f / 255.0f, 1.0f, 1.0f, "glColor4bv");
  glColor4ub(255, 0, 255, 255);
  expectColor(1.0f, 0.0f, 1.0f, 1.0f, "glColor4ub");
  { const GLubyte v[4] = {255, 0, 255, 255}; glColor4ubv(v); }
  expectColor(1.0f, 0.0f, 1.0f, 1.0f, "glColor4ubv");
  glColor4s(32767, 0, 32767, 32767);
  expectColor(1.0f, 1.0f / 65535.0f, 1.0f, 1.0f, "glColor4s");
  { const GLshort v[4] = {32767, 0, 32767, 32767}; glColor4sv(v); }
  expectColor(1.0f, 1.0f / 65535.0f, 1.0f, 1.0f, "glColor4sv");
  glColor4us(65535, 0, 65535, 65535);
  expectColor(1.0f, 0.0f, 1.0f, 1.0f, "glColor4us");
  { const GLushort v[4] = {65535, 0, 65535, 65535}; glColor4usv(v); }
  expectColor(1.0f, 0.0f, 1.0f, 1.0f, "glColor4usv");
  glColor4i(2147483647, 0, 2147483647, 2147483647);
  expectColor(1.0f, float(1.0 / 4294967295.0), 1.0f, 1.0f, "glColor4i");
  { const GLint v[4] = {2147483647, 0, 2147483647, 2147483647}; glColor4iv(v); }
  expectColor(1.0f, float(1.0 / 4294967295.0), 1.0f, 1.0f, "glColor4iv");
  glColor4ui(4294967295u, 0, 4294967295u, 4294967295u);
  expectColor(1.0f, 0.0f, 1.0f, 1.0f, "glColor4ui");
  { const GLuint v[4] = {4294967295u, 0, 4294967295u, 4294967295u}; glColor4uiv(v); }
  expectColor(1.0f, 0.0f, 1.0f, 1.0f, "glColor4uiv");
  glColor4f(1.0f, 0, 1.0f, 1.0f);
  expectColor(1.0f, 0.0f, 1.0f, 1.0f, "glColor4f");
  { const GLfloat v[4] = {1.0f, 0, 1.0f, 1.0f}; glColor4fv(v); }
  expectColor(1.0f, 0.0f, 1.0f, 1.0f, "glColor4fv");
  glColor4d(1.0, 0, 1.0, 1.0);
  expectColor(1.0f, 0.0f, 1.0f, 1.0f, "glColor4d");
  { const GLdouble v[4] = {1.0, 0, 1.0, 1.0}; glColor4dv(v); }
  expectColor(1.0f, 0.0f, 1.0f, 1.0f, "glColor4dv");
}

TEST_F(AttribVariants, TexCoordVariantsFillMissingComponents) {
  glTexCoord1s(1);
  expectTexCoord(1.0f, 0.0f, 0.0f, 1.0f, "glTexCoord1s");
  { const GLshort v[1] = {1}; glTexCoord1sv(v); }
  expectTexCoord(1.0f, 0.0f, 0.0f, 1.0f, "glTexCoord1sv");
  glTexCoord1i(1);
  expectTexCoord(1.0f, 0.0f, 0.0f, 1.0f, "glTexCoord1i");
  { const GLint v[1] = {1}; glTexCoord1iv(v); }
  expectTexCoord(1.0f, 0.0f, 0.0f, 1.0f, "glTexCoord1iv");
  glTexCoord1f(1);
  expectTexCoord(1.0f, 0.0f, 0.0f, 1.0f, "glTexCoord1f");
  { const GLfloat v[1] = {1}; glTexCoord1fv(v); }
  expectTexCoord(1.0f, 0.0f, 0.0f, 1.0f, "glTexCoord1fv");
  glTexCoord1d(1);
  expectTexCoord(1.0f, 0.0f, 0.0f, 1.0f, "glTexCoord1d");
  { const GLdouble v[1] = {1}; glTexCoord1dv(v); }
  expectTexCoord(1.0f, 0.0f, 0.0f, 1.0f, "glTexCoord1dv");
  glTexCoord2s(1, 2);
  expectTexCoord(1.0f, 2.0f, 0.0f, 1.0f, "glTexCoord2s");
  { const GLshort v[2] = {1, 2}; glTexCoord2sv(v); }
  expectTexCoord(1.0f, 2.0f, 0.0f, 1.0f, "glTexCoord2sv");
  glTexCoord2i(1, 2);
  expectTexCoord(1.0f, 2.0f, 0.0f, 1.0f, "glTexCoord2i");
  { const GLint v[2] = {1, 2}; glTexCoord2iv(v); }
  expectTexCoord(1.0f, 2.0f, 0.0f, 1.0f, "glTexCoord2iv");
  glTexCoord2f(1, 2);
  expectTexCoord(1.0f, 2.0f, 0.0f, 1.0f, "glTexCoord2f");
  { const GLfloat v[2] = {1, 2}; glTexCoord2fv(v); }
  expectTexCoord(1.0f, 2.0f, 0.0f, 1.0f, "glTexCoord2fv");
  glTexCoord2d(1, 2);
  expectTexCoord(1.0f, 2.0f, 0.0f, 1.0f, "glTexCoord2d");
  { const GLdouble v[2] = {1, 2}; glTexCoord2dv(v); }
  expectTexCoord(1.0f, 2.0f, 0.0f, 1.0f, "glTexCoord2dv");
  glTexCoord3s(1, 2, 3);
  expectTexCoord(1.0f, 2.0f, 3.0f, 1.0f, "glTexCoord3s");
  { const GLshort v[3] = {1, 2, 3}; glTexCoord3sv(v); }
  expectTexCoord(1.0f, 2.0f, 3.0f, 1.0f, "glTexCoord3sv");
  glTexCoord3i(1, 2, 3);
  expectTexCoord(1.0f, 2.0f, 3.0f, 1.0f, "glTexCoord3i");
  { const GLint v[3] = {1, 2, 3}; glTexCoord3iv(v); }
  expectTexCoord(1.0f, 2.0f, 3.0f, 1.0f, "glTexCoord3iv");
  glTexCoord3f(1, 2, 3);
  expectTexCoord(1.0f, 2.0f, 3.0f, 1.0f, "glTexCoord3f");
  { const GLfloat v[3] = {1, 2, 3}; glTexCoord3fv(v); }
  expectTexCoord(1.0f, 2.0f, 3.0f, 1.0f, "glTexCoord3fv");
  glTexCoord3d(1, 2, 3);
  expectTexCoord(1.0f, 2.0f, 3.0f, 1.0f, "glTexCoord3d");
  { const GLdouble v[3] = {1, 2, 3}; glTexCoord3dv(v); }
  expectTexCoord(1.0f, 2.0f, 3.0f, 1.0f, "glTexCoord3dv");
  glTexCoord4s(1, 2, 3, 4);
  expectTexCoord(1.0f, 2.0f, 3.0f, 4.0f, "glTexCoord4s");
  { const GLshort v[4] = {1, 2, 3, 4}; glTexCoord4sv(v); }
  expectTexCoord(1.0f, 2.0f, 3.0f, 4.0f, "glTexCoord4sv");
  glTexCoord4i(1, 2, 3, 4);
  expectTexCoord(1.0f, 2.0f, 3.0f, 4.0f, "glTexCoord4i");
  { const GLint v[4] = {1, 2, 3, 4}; glTexCoord4iv(v); }
  expectTexCoord(1.0f, 2.0f, 3.0f, 4.0f, "glTexCoord4iv");
  glTexCoord4f(1, 2, 3, 4);
  expectTexCoord(1.0f, 2.0f, 3.0f, 4.0f, "glTexCoord4f");
  { const GLfloat v[4] = {1, 2, 3, 4}; glTexCoord4fv(v); }
  expectTexCoord(1.0f, 2.0f, 3.0f, 4.0f, "glTexCoord4fv");
  glTexCoord4d(1, 2, 3, 4);
  expectTexCoord(1.0f, 2.0f, 3.0f, 4.0f, "glTexCoord4d");
  { const GLdouble v[4] = {1, 2, 3, 4}; glTexCoord4dv(v); }
  expectTexCoord(1.0f, 2.0f, 3.0f, 4.0f, "glTexCoord4dv");
}

TEST_F(AttribVariants, NormalVariantsConvertByTable29) {
  glNormal3b(127, -128, 127);
  expectNormal(1.0f, -1.0f, 1.0f, "glNormal3b");
  { const GLbyte v[3] = {127, -128, 127}; glNormal3bv(v); }
  expectNormal(1.0f, -1.0f, 1.0f, "glNormal3bv");
  glNormal3s(32767, -32768, 32767);
  expectNormal(1.0f, -1.0f, 1.0f, "glNormal3s");
  { const GLshort v[3] = {32767, -32768, 32767}; glNormal3sv(v); }
  expectNormal(1.0f, -1.0f, 1.0f, "glNormal3sv");
  glNormal3i(2147483647, (-2147483647 - 1), 2147483647);
  expectNormal(1.0f, -1.0f, 1.0f, "glNormal3i");
  { const GLint v[3] = {2147483647, (-2147483647 - 1), 2147483647}; glNormal3iv(v); }
  expectNormal(1.0f, -1.0f, 1.0f, "glNormal3iv");
  glNormal3f(1.0f, -1.0f, 1.0f);
  expectNormal(1.0f, -1.0f, 1.0f, "glNormal3f");
  { const GLfloat v[3] = {1.0f, -1.0f, 1.0f}; glNormal3fv(v); }
  expectNormal(1.0f, -1.0f, 1.0f, "glNormal3fv");
  glNormal3d(1.0, -1.0, 1.0);
  expectNormal(1.0f, -1.0f, 1.0f, "glNormal3d");
  { const GLdouble v[3] = {1.0, -1.0, 1.0}; glNormal3dv(v); }
  expectNormal(1.0f, -1.0f, 1.0f, "glNormal3dv");
}

TEST_F(AttribVariants, VertexVariantsEmitVertices) {
  glMatrixMode(GL_PROJECTION);
  glOrtho(0, 32, 0, 32, -1, 1);
  gl_compatResetStats();
  glBegin(GL_TRIANGLES);
  glVertex2s(2, 2);
  { const GLshort v[2] = {30, 2}; glVertex2sv(v); }
  glVertex2s(2, 30);
  glVertex2i(2, 2);
  { const GLint v[2] = {30, 2}; glVertex2iv(v); }
  glVertex2i(2, 30);
  glVertex2f(2, 2);
  { const GLfloat v[2] = {30, 2}; glVertex2fv(v); }
  glVertex2f(2, 30);
  glVertex2d(2, 2);
  { const GLdouble v[2] = {30, 2}; glVertex2dv(v); }
  glVertex2d(2, 30);
  glVertex3s(2, 2, 0);
  { const GLshort v[3] = {30, 2, 0}; glVertex3sv(v); }
  glVertex3s(2, 30, 0);
  glVertex3i(2, 2, 0);
  { const GLint v[3] = {30, 2, 0}; glVertex3iv(v); }
  glVertex3i(2, 30, 0);
  glVertex3f(2, 2, 0);
  { const GLfloat v[3] = {30, 2, 0}; glVertex3fv(v); }
  glVertex3f(2, 30, 0);
  glVertex3d(2, 2, 0);
  { const GLdouble v[3] = {30, 2, 0}; glVertex3dv(v); }
  glVertex3d(2, 30, 0);
  glVertex4s(2, 2, 0, 1);
  { const GLshort v[4] = {30, 2, 0, 1}; glVertex4sv(v); }
  glVertex4s(2, 30, 0, 1);
  glVertex4i(2, 2, 0, 1);
  { const GLint v[4] = {30, 2, 0, 1}; glVertex4iv(v); }
  glVertex4i(2, 30, 0, 1);
  glVertex4f(2, 2, 0, 1);
  { const GLfloat v[4] = {30, 2, 0, 1}; glVertex4fv(v); }
  glVertex4f(2, 30, 0, 1);
  glVertex4d(2, 2, 0, 1);
  { const GLdouble v[4] = {30, 2, 0, 1}; glVertex4dv(v); }
  glVertex4d(2, 30, 0, 1);
  glEnd();
  GLCompatStats s;
  gl_compatGetStats(&s);
  EXPECT_EQ(s.trianglesIn, 12u);
  EXPECT_EQ(s.trianglesRasterized, 12u);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(AttribVariants, RectVariantsFillTheirRectangle) {
  glMatrixMode(GL_PROJECTION);
  glOrtho(0, 32, 0, 32, -1, 1);
  gl_compatResetStats();
  glRects(4, 4, 12, 10);
  { const GLshort a[2] = {20, 20}, b[2] = {24, 30}; glRectsv(a, b); }
  {
    GLCompatStats s;
    gl_compatGetStats(&s);
    EXPECT_EQ(s.fragmentsWritten, 8u * 6u + 4u * 10u) << "glRects";
  }
  gl_compatResetStats();
  glRecti(4, 4, 12, 10);
  { const GLint a[2] = {20, 20}, b[2] = {24, 30}; glRectiv(a, b); }
  {
    GLCompatStats s;
    gl_compatGetStats(&s);
    EXPECT_EQ(s.fragmentsWritten, 8u * 6u + 4u * 10u) << "glRecti";
  }
  gl_compatResetStats();
  glRectf(4, 4, 12, 10);
  { const GLfloat a[2] = {20, 20}, b[2] = {24, 30}; glRectfv(a, b); }
  {
    GLCompatStats s;
    gl_compatGetStats(&s);
    EXPECT_EQ(s.fragmentsWritten, 8u * 6u + 4u * 10u) << "glRectf";
  }
  gl_compatResetStats();
  glRectd(4, 4, 12, 10);
  { const GLdouble a[2] = {20, 20}, b[2] = {24, 30}; glRectdv(a, b); }
  {
    GLCompatStats s;
    gl_compatGetStats(&s);
    EXPECT_EQ(s.fragmentsWritten, 8u * 6u + 4u * 10u) << "glRectd";
  }
}

TEST_F(AttribVariants, EdgeFlagVariants) {
  GLboolean f = GL_TRUE;
  glEdgeFlag(GL_FALSE);
  glGetBooleanv(GL_EDGE_FLAG, &f);
  EXPECT_EQ(f, GL_FALSE);
  const GLboolean on = GL_TRUE;
  glEdgeFlagv(&on);
  glGetBooleanv(GL_EDGE_FLAG, &f);
  EXPECT_EQ(f, GL_TRUE);
}

}  // namespace

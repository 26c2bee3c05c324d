// tests/unit/QuadricTest.cpp — GLU quadric objects (GLU 1.3 §6) through our library: settings
// and the GLU_ERROR callback, a null quadric ignored, and filled shapes covering what they
// should. The emitted call streams are compared with SGI's GLU byte for byte in tests/glu
// (glu_quadrics_trace); this checks the same code drawing through our GL.
#include <GL/gl.h>
#include <GL/glu.h>
#include <gtest/gtest.h>

#include "GLTestUtil.h"

namespace {

using gltest::Context;

GLenum lastError = 0;
int errorCount = 0;
void GLAPIENTRY onError(GLenum e) {
  lastError = e;
  ++errorCount;
}

class Quadric : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(ctx.ok());
    q = gluNewQuadric();
    ASSERT_NE(q, nullptr);
    lastError = 0;
    errorCount = 0;
    gluQuadricCallback(q, GLU_ERROR, reinterpret_cast<_GLUfuncptr>(&onError));
  }
  void TearDown() override { gluDeleteQuadric(q); }
  int litPixels() {
    int n = 0;
    for (uint32_t px : ctx.read()) n += gltest::channel(px, 0) == 255;
    return n;
  }
  Context ctx{32, 32};
  GLUquadric* q = nullptr;
};

TEST_F(Quadric, BadArgumentsReportInvalidValue) {
  gluSphere(q, -1.0, 8, 8);
  EXPECT_EQ(lastError, GLenum(GLU_INVALID_VALUE));
  lastError = 0;
  gluCylinder(q, 1.0, 1.0, 1.0, 1, 1);
  EXPECT_EQ(lastError, GLenum(GLU_INVALID_VALUE));
  lastError = 0;
  gluCylinder(q, 0.0, 0.0, 0.0, 8, 1);  // zero length: no normal direction
  EXPECT_EQ(lastError, GLenum(GLU_INVALID_VALUE));
  lastError = 0;
  gluPartialDisk(q, 1.5, 1.0, 8, 1, 0, 90);
  EXPECT_EQ(lastError, GLenum(GLU_INVALID_VALUE));
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));  // GLU errors are not GL errors
}

TEST_F(Quadric, BadEnumsReportInvalidEnumAndKeepSettings) {
  gluQuadricDrawStyle(q, GL_TRIANGLES);
  EXPECT_EQ(lastError, GLenum(GLU_INVALID_ENUM));
  lastError = 0;
  gluQuadricNormals(q, GL_TRIANGLES);
  EXPECT_EQ(lastError, GLenum(GLU_INVALID_ENUM));
  lastError = 0;
  gluQuadricOrientation(q, GL_TRIANGLES);
  EXPECT_EQ(lastError, GLenum(GLU_INVALID_ENUM));
  // The draw style is still GLU_FILL: a sphere fills the middle.
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT);
  glColor3f(1, 1, 1);
  gluSphere(q, 0.8, 16, 8);
  glFinish();
  EXPECT_GT(litPixels(), 300);
}

TEST_F(Quadric, NullQuadricIsIgnored) {
  gluQuadricDrawStyle(nullptr, GLU_LINE);
  gluQuadricNormals(nullptr, GLU_FLAT);
  gluQuadricTexture(nullptr, GL_TRUE);
  gluQuadricOrientation(nullptr, GLU_INSIDE);
  gluQuadricCallback(nullptr, GLU_ERROR, nullptr);
  gluSphere(nullptr, 1, 8, 8);
  gluCylinder(nullptr, 1, 1, 1, 8, 1);
  gluDisk(nullptr, 0, 1, 8, 1);
  gluPartialDisk(nullptr, 0, 1, 8, 1, 0, 90);
  gluDeleteQuadric(nullptr);
  EXPECT_EQ(errorCount, 0);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

// A unit disk in an orthographic [-1, 1] view covers about π/4 of the pixels; a half disk half.
TEST_F(Quadric, DiskAndPartialDiskCoverTheirArea) {
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT);
  glColor3f(1, 1, 1);
  gluDisk(q, 0.0, 1.0, 64, 2);
  glFinish();
  const int full = litPixels();
  EXPECT_NEAR(full, 32 * 32 * 3.14159 / 4, 20);
  glClear(GL_COLOR_BUFFER_BIT);
  gluPartialDisk(q, 0.0, 1.0, 64, 2, 0.0, 180.0);
  glFinish();
  EXPECT_NEAR(litPixels(), full / 2, 20);
  // Inside orientation winds the other way: culled with back faces culled.
  glEnable(GL_CULL_FACE);
  gluQuadricOrientation(q, GLU_INSIDE);
  glClear(GL_COLOR_BUFFER_BIT);
  gluDisk(q, 0.0, 1.0, 64, 2);
  glFinish();
  EXPECT_EQ(litPixels(), 0);
  EXPECT_EQ(errorCount, 0);
}

// Huge slice and stack counts are clamped (239), never written past the tables.
TEST_F(Quadric, LargeCountsAreClamped) {
  gluQuadricTexture(q, GL_TRUE);
  gluSphere(q, 0.5, 100000, 100000);
  gluCylinder(q, 0.5, 0.2, 0.5, 1 << 20, 3);
  gluPartialDisk(q, 0.1, 0.5, 1 << 20, 2, 10, 200);
  EXPECT_EQ(errorCount, 0);
  EXPECT_TRUE(ctx.guardsIntact());
}

}  // namespace

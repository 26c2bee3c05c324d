// tests/unit/MatrixTest.cpp — proves the matrix commands build the matrices of GL 1.5 §2.11.2
// (glTranslate/Rotate/Scale/Frustum/Ortho, Load/Mult[Transpose]Matrix, Push/Pop) and the GLU
// helpers build GLU 1.3's (gluPerspective, gluLookAt, gluOrtho2D), by reading them back with
// glGetFloatv/glGetDoublev (GL_*_MATRIX and GL_TRANSPOSE_*_MATRIX) and comparing with GLM,
// within a few float ULPs; and that gluProject/gluUnProject agree with GLM and invert each
// other.
#include <gtest/gtest.h>

#include <array>
#include <cfloat>
#include <cmath>
#include <ostream>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "GLTestUtil.h"

namespace glm {
// Readable failure messages for EXPECT_EQ on matrices (column-major, one column a line).
inline void PrintTo(const dmat4& m, std::ostream* os) {
  for (int c = 0; c < 4; ++c)
    *os << "\n  col" << c << " [" << m[c][0] << ", " << m[c][1] << ", " << m[c][2] << ", " << m[c][3] << "]";
}
}  // namespace glm

namespace {

using gltest::Context;

glm::dmat4 getMatrix(GLenum pname) {
  GLdouble m[16];
  for (double& v : m) v = -12345.0;
  glGetDoublev(pname, m);
  return glm::make_mat4(m);
}

std::array<float, 16> getFloats(GLenum pname) {
  std::array<float, 16> m;
  m.fill(-12345.0f);
  glGetFloatv(pname, m.data());
  return m;
}

// One float ULP at |v| (the spacing of floats around v).
double ulpAt(double v) {
  const float f = float(std::fabs(v));
  return double(std::nextafter(f, FLT_MAX)) - double(f);
}

// Element-wise: |got - want| <= ulps ULPs of max(|want|, floorScale * largest |want|). With
// floorScale 0 this is a pure ULP test (for matrices built in double and rounded once); with
// floorScale 1 it is the bound of float products of O(largest) terms (for products).
void expectMatrixNear(const glm::dmat4& got, const glm::dmat4& want, double ulps, double floorScale,
                      const char* what) {
  double largest = 0;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) largest = std::max(largest, std::fabs(want[c][r]));
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) {
      const double ref = std::max(std::fabs(want[c][r]), floorScale * largest);
      const double tol = ref == 0.0 ? 1e-30 : ulps * ulpAt(ref) + 1e-30;
      EXPECT_NEAR(got[c][r], want[c][r], tol) << what << ": column " << c << " row " << r;
    }
}

class Matrix : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(ctx.ok()); }
  Context ctx{32, 32};
};

TEST_F(Matrix, AllStacksStartAsIdentity) {
  for (GLenum q : {GL_MODELVIEW_MATRIX, GL_PROJECTION_MATRIX, GL_TEXTURE_MATRIX, GL_TRANSPOSE_MODELVIEW_MATRIX,
                   GL_TRANSPOSE_PROJECTION_MATRIX, GL_TRANSPOSE_TEXTURE_MATRIX})
    EXPECT_EQ(getMatrix(q), glm::dmat4(1.0)) << std::hex << q;
  GLint depth = 0;
  glGetIntegerv(GL_MODELVIEW_STACK_DEPTH, &depth);
  EXPECT_EQ(depth, 1);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(Matrix, TranslateMatchesGlm) {
  glTranslatef(1.5f, -2.25f, 3.125f);
  EXPECT_EQ(getMatrix(GL_MODELVIEW_MATRIX), glm::translate(glm::dmat4(1.0), glm::dvec3(1.5, -2.25, 3.125)));
  glLoadIdentity();
  glTranslated(0.1, 1e7, -3.3);
  expectMatrixNear(getMatrix(GL_MODELVIEW_MATRIX), glm::translate(glm::dmat4(1.0), glm::dvec3(0.1, 1e7, -3.3)),
                   0.5, 0, "glTranslated");
}

TEST_F(Matrix, ScaleMatchesGlm) {
  glScalef(2.0f, -0.5f, 7.0f);
  EXPECT_EQ(getMatrix(GL_MODELVIEW_MATRIX), glm::scale(glm::dmat4(1.0), glm::dvec3(2.0, -0.5, 7.0)));
  glLoadIdentity();
  glScaled(0.1, 3.3, 1e-3);
  expectMatrixNear(getMatrix(GL_MODELVIEW_MATRIX), glm::scale(glm::dmat4(1.0), glm::dvec3(0.1, 3.3, 1e-3)), 0.5,
                   0, "glScaled");
}

TEST_F(Matrix, RotateMatchesGlmForManyAnglesAndAxes) {
  struct R {
    double angle, x, y, z;
  } cases[] = {{90, 0, 0, 1},  {30, 1, 0, 0},    {-45, 0, 1, 0},   {123.4, 1, 2, 3},
               {-200, -3, 0.5, 7}, {360, 0, 1, 1}, {0.001, 5, -5, 1}, {45, 0, 0, 10}};
  for (const R& r : cases) {
    // glRotated rounds its arguments to float, as the reference does; both forms then compute
    // in the reference's float arithmetic (sinf/cosf of the float angle in radians, float
    // products), within a few ulps of the exact rotation. The exact bits are compared with the
    // reference by the conformance case transform_rotate_matrix_bits.
    const glm::dmat4 want = glm::rotate(glm::dmat4(1.0), glm::radians(double(float(r.angle))),
                                        glm::dvec3(float(r.x), float(r.y), float(r.z)));
    // Every entry is at most 1 in magnitude: a few float ulps of 1 (cos 90° is −4.4e-8 in float).
    const double tol = 4 * double(FLT_EPSILON);
    glLoadIdentity();
    glRotated(r.angle, r.x, r.y, r.z);
    const glm::dmat4 gotD = getMatrix(GL_MODELVIEW_MATRIX);
    glLoadIdentity();
    glRotatef(float(r.angle), float(r.x), float(r.y), float(r.z));
    const glm::dmat4 gotF = getMatrix(GL_MODELVIEW_MATRIX);
    for (int c = 0; c < 4; ++c)
      for (int k = 0; k < 4; ++k) {
        EXPECT_NEAR(gotD[c][k], want[c][k], tol) << "glRotated " << r.angle << ": column " << c << " row " << k;
        EXPECT_EQ(gotF[c][k], gotD[c][k]) << "glRotatef and glRotated agree";
      }
  }
  // A rotation is orthonormal with determinant 1.
  glLoadIdentity();
  glRotatef(77.0f, 0.3f, -0.4f, 0.5f);
  const glm::dmat4 m = getMatrix(GL_MODELVIEW_MATRIX);
  EXPECT_NEAR(glm::determinant(m), 1.0, 1e-6);
  const glm::dmat4 mmt = m * glm::transpose(m);
  expectMatrixNear(mmt, glm::dmat4(1.0), 8, 1, "R * R^T");
}

TEST_F(Matrix, RotateAboutZeroAxisLeavesMatrixUnchanged) {
  glTranslatef(1, 2, 3);
  const glm::dmat4 before = getMatrix(GL_MODELVIEW_MATRIX);
  glRotatef(30.0f, 0, 0, 0);  // Mesa: no rotation, no error
  EXPECT_EQ(getMatrix(GL_MODELVIEW_MATRIX), before);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(Matrix, FrustumMatchesGlm) {
  glMatrixMode(GL_PROJECTION);
  struct F {
    double l, r, b, t, n, f;
  } cases[] = {{-1, 1, -1, 1, 1, 10}, {-0.3, 0.7, -0.2, 0.4, 0.5, 100}, {2, 3, -5, -4, 0.01, 1e4}, {1, -1, 1, -1, 3, 2}};
  for (const F& c : cases) {
    glLoadIdentity();
    glFrustum(c.l, c.r, c.b, c.t, c.n, c.f);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    expectMatrixNear(getMatrix(GL_PROJECTION_MATRIX), glm::frustum(c.l, c.r, c.b, c.t, c.n, c.f), 1, 0, "glFrustum");
  }
  // The modelview is untouched by projection commands.
  EXPECT_EQ(getMatrix(GL_MODELVIEW_MATRIX), glm::dmat4(1.0));
}

TEST_F(Matrix, OrthoMatchesGlm) {
  glMatrixMode(GL_PROJECTION);
  struct O {
    double l, r, b, t, n, f;
  } cases[] = {{0, 640, 0, 480, -1, 1}, {-3.5, 2.25, 7, -1, 0.1, 50}, {1e-3, 2e-3, -1e5, 1e5, -10, -20}};
  for (const O& c : cases) {
    glLoadIdentity();
    glOrtho(c.l, c.r, c.b, c.t, c.n, c.f);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    expectMatrixNear(getMatrix(GL_PROJECTION_MATRIX), glm::ortho(c.l, c.r, c.b, c.t, c.n, c.f), 1, 0, "glOrtho");
  }
}

TEST_F(Matrix, LoadMatrixRoundTripsExactly) {
  const GLfloat mf[16] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16.5f};
  glLoadMatrixf(mf);
  EXPECT_EQ(getFloats(GL_MODELVIEW_MATRIX), (std::array<float, 16>{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14,
                                                                    15, 16.5f}));
  // Doubles are stored as floats: read back the nearest float.
  GLdouble md[16];
  for (int i = 0; i < 16; ++i) md[i] = 0.1 * (i + 1);
  glMatrixMode(GL_TEXTURE);
  glLoadMatrixd(md);
  const std::array<float, 16> got = getFloats(GL_TEXTURE_MATRIX);
  for (int i = 0; i < 16; ++i) EXPECT_EQ(got[i], float(md[i])) << i;
  // The other stacks did not move.
  EXPECT_EQ(getMatrix(GL_PROJECTION_MATRIX), glm::dmat4(1.0));
}

TEST_F(Matrix, MultMatrixPostMultiplies) {
  const glm::dmat4 a = glm::translate(glm::dmat4(1.0), glm::dvec3(1, 2, 3)) *
                       glm::rotate(glm::dmat4(1.0), glm::radians(40.0), glm::dvec3(0, 1, 0));
  glm::dmat4 b(0.0);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) b[c][r] = 0.25 * (c * 4 + r) - 1.5;
  const glm::mat4 af(a), bf(b);
  glLoadMatrixf(glm::value_ptr(af));
  glMultMatrixf(glm::value_ptr(bf));
  // C = A * B (§2.11.2), each product in float.
  expectMatrixNear(getMatrix(GL_MODELVIEW_MATRIX), glm::dmat4(af) * glm::dmat4(bf), 4, 1, "glMultMatrixf");

  glLoadMatrixd(glm::value_ptr(a));
  glMultMatrixd(glm::value_ptr(b));
  expectMatrixNear(getMatrix(GL_MODELVIEW_MATRIX), a * b, 4, 1, "glMultMatrixd");
}

TEST_F(Matrix, TransposeLoadMultAndQueries) {
  // Row-major input to LoadTransposeMatrix: the stored (column-major) matrix is its transpose.
  const GLfloat rowMajor[16] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16};
  glLoadTransposeMatrixf(rowMajor);
  const glm::dmat4 m = getMatrix(GL_MODELVIEW_MATRIX);
  EXPECT_EQ(m, glm::transpose(glm::dmat4(glm::make_mat4(rowMajor))));
  EXPECT_EQ(m[0][1], 5.0);  // column 0 row 1 is row-major element (1,0)
  // GL_TRANSPOSE_MODELVIEW_MATRIX gives back the row-major input.
  const std::array<float, 16> t = getFloats(GL_TRANSPOSE_MODELVIEW_MATRIX);
  for (int i = 0; i < 16; ++i) EXPECT_EQ(t[i], rowMajor[i]) << i;

  // MultTransposeMatrix(M) == MultMatrix(transpose(M)).
  const GLdouble rot[16] = {0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};  // row-major
  glMatrixMode(GL_PROJECTION);
  glTranslated(3, 4, 5);
  glMultTransposeMatrixd(rot);
  const glm::dmat4 want = glm::translate(glm::dmat4(1.0), glm::dvec3(3, 4, 5)) * glm::transpose(glm::make_mat4(rot));
  EXPECT_EQ(getMatrix(GL_PROJECTION_MATRIX), want);
  EXPECT_EQ(getMatrix(GL_TRANSPOSE_PROJECTION_MATRIX), glm::transpose(want));

  glMatrixMode(GL_TEXTURE);
  glLoadTransposeMatrixd(rot);
  glMultTransposeMatrixf(rowMajor);
  const glm::dmat4 wantT = glm::transpose(glm::make_mat4(rot)) * glm::transpose(glm::dmat4(glm::make_mat4(rowMajor)));
  EXPECT_EQ(getMatrix(GL_TEXTURE_MATRIX), wantT);
  EXPECT_EQ(getMatrix(GL_TRANSPOSE_TEXTURE_MATRIX), glm::transpose(wantT));
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(Matrix, ComposedTransformMatchesGlmChain) {
  glTranslatef(10, -4, 2);
  glRotatef(33, 1, 1, 0);
  glScalef(2, 3, 0.5f);
  glTranslatef(-1, 0.5f, 8);
  glm::dmat4 want = glm::translate(glm::dmat4(1.0), glm::dvec3(10, -4, 2));
  want = glm::rotate(want, glm::radians(33.0), glm::dvec3(1, 1, 0));
  want = glm::scale(want, glm::dvec3(2, 3, 0.5));
  want = glm::translate(want, glm::dvec3(-1, 0.5, 8));
  expectMatrixNear(getMatrix(GL_MODELVIEW_MATRIX), want, 8, 1, "T*R*S*T");
}

TEST_F(Matrix, PushPopRestoresExactlyAndTracksDepth) {
  glTranslatef(1, 2, 3);
  const glm::dmat4 base = getMatrix(GL_MODELVIEW_MATRIX);
  glPushMatrix();
  GLint depth = 0;
  glGetIntegerv(GL_MODELVIEW_STACK_DEPTH, &depth);
  EXPECT_EQ(depth, 2);
  // The pushed copy starts equal to the one below.
  EXPECT_EQ(getMatrix(GL_MODELVIEW_MATRIX), base);
  glRotatef(50, 0, 0, 1);
  glScalef(3, 3, 3);
  EXPECT_NE(getMatrix(GL_MODELVIEW_MATRIX), base);
  glPushMatrix();
  glLoadIdentity();
  glPopMatrix();
  glPopMatrix();
  EXPECT_EQ(getMatrix(GL_MODELVIEW_MATRIX), base);
  glGetIntegerv(GL_MODELVIEW_STACK_DEPTH, &depth);
  EXPECT_EQ(depth, 1);

  // Each mode has its own stack.
  glMatrixMode(GL_PROJECTION);
  glPushMatrix();
  glOrtho(0, 1, 0, 1, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  EXPECT_EQ(getMatrix(GL_MODELVIEW_MATRIX), base);
  glGetIntegerv(GL_PROJECTION_STACK_DEPTH, &depth);
  EXPECT_EQ(depth, 2);
  glMatrixMode(GL_PROJECTION);
  glPopMatrix();
  EXPECT_EQ(getMatrix(GL_PROJECTION_MATRIX), glm::dmat4(1.0));
  glMatrixMode(GL_TEXTURE);
  glPushMatrix();
  glGetIntegerv(GL_TEXTURE_STACK_DEPTH, &depth);
  EXPECT_EQ(depth, 2);
  glPopMatrix();
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(Matrix, GluPerspectiveMatchesGlm) {
  struct P {
    double fovy, aspect, n, f;
  } cases[] = {{60, 4.0 / 3.0, 0.1, 100}, {90, 1, 1, 10}, {15, 2.5, 0.01, 1e5}, {120, 0.5, 3, 4}};
  glMatrixMode(GL_PROJECTION);
  for (const P& p : cases) {
    glLoadIdentity();
    gluPerspective(p.fovy, p.aspect, p.n, p.f);
    expectMatrixNear(getMatrix(GL_PROJECTION_MATRIX), glm::perspective(glm::radians(p.fovy), p.aspect, p.n, p.f), 2,
                     0, "gluPerspective");
  }
}

TEST_F(Matrix, GluLookAtMatchesGlm) {
  struct L {
    glm::dvec3 eye, centre, up;
  } cases[] = {{{0, 0, 5}, {0, 0, 0}, {0, 1, 0}},
               {{3, 4, 5}, {-1, 0.5, 2}, {0, 1, 0}},
               {{10, -2, 0.5}, {0, 0, 0}, {0, 0, 1}},
               {{-7, 3, 9}, {1, 1, 1}, {0.3, 1, -0.2}}};
  for (const L& l : cases) {
    glLoadIdentity();
    gluLookAt(l.eye.x, l.eye.y, l.eye.z, l.centre.x, l.centre.y, l.centre.z, l.up.x, l.up.y, l.up.z);
    // GLU computes in float (SGI's code); the translation column is a float product of O(|eye|).
    expectMatrixNear(getMatrix(GL_MODELVIEW_MATRIX), glm::lookAt(l.eye, l.centre, l.up), 16, 1, "gluLookAt");
  }
  // gluLookAt post-multiplies like every matrix command.
  glLoadIdentity();
  glScaled(2, 2, 2);
  gluLookAt(0, 0, 5, 0, 0, 0, 0, 1, 0);
  expectMatrixNear(getMatrix(GL_MODELVIEW_MATRIX),
                   glm::scale(glm::dmat4(1.0), glm::dvec3(2.0)) * glm::lookAt(glm::dvec3(0, 0, 5), glm::dvec3(0),
                                                                               glm::dvec3(0, 1, 0)),
                   4, 1, "scale * lookAt");
}

TEST_F(Matrix, GluOrtho2DMatchesGlm) {
  glMatrixMode(GL_PROJECTION);
  gluOrtho2D(-2, 6, 1, 9);
  expectMatrixNear(getMatrix(GL_PROJECTION_MATRIX), glm::ortho(-2.0, 6.0, 1.0, 9.0), 1, 0, "gluOrtho2D");
}

TEST_F(Matrix, GluProjectMatchesGlmAndUnProjectInvertsIt) {
  glMatrixMode(GL_PROJECTION);
  gluPerspective(50, 1.25, 0.5, 200);
  glMatrixMode(GL_MODELVIEW);
  gluLookAt(4, 3, 10, 0, 0, 0, 0, 1, 0);
  glRotatef(20, 0, 1, 0);
  GLdouble model[16], proj[16];
  GLint vp[4];
  glViewport(10, 20, 300, 200);
  glGetDoublev(GL_MODELVIEW_MATRIX, model);
  glGetDoublev(GL_PROJECTION_MATRIX, proj);
  glGetIntegerv(GL_VIEWPORT, vp);
  EXPECT_EQ(vp[0], 10);
  EXPECT_EQ(vp[3], 200);
  const glm::dmat4 M = glm::make_mat4(model), P = glm::make_mat4(proj);
  const glm::dvec4 V(vp[0], vp[1], vp[2], vp[3]);

  gltest::Rng rng(7);
  for (int i = 0; i < 200; ++i) {
    const glm::dvec3 obj(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-5, 5));
    GLdouble wx, wy, wz;
    ASSERT_EQ(gluProject(obj.x, obj.y, obj.z, model, proj, vp, &wx, &wy, &wz), GL_TRUE);
    const glm::dvec3 want = glm::project(obj, M, P, V);
    EXPECT_NEAR(wx, want.x, 1e-9 * std::max(1.0, std::fabs(want.x)));
    EXPECT_NEAR(wy, want.y, 1e-9 * std::max(1.0, std::fabs(want.y)));
    EXPECT_NEAR(wz, want.z, 1e-9);
    GLdouble ox, oy, oz;
    ASSERT_EQ(gluUnProject(wx, wy, wz, model, proj, vp, &ox, &oy, &oz), GL_TRUE);
    EXPECT_NEAR(ox, obj.x, 1e-7) << i;
    EXPECT_NEAR(oy, obj.y, 1e-7) << i;
    EXPECT_NEAR(oz, obj.z, 1e-7) << i;
    const glm::dvec3 un = glm::unProject(glm::dvec3(wx, wy, wz), M, P, V);
    EXPECT_NEAR(ox, un.x, 1e-7);
    EXPECT_NEAR(oy, un.y, 1e-7);
    EXPECT_NEAR(oz, un.z, 1e-7);
  }
  // The centre of the viewport at depth 0 unprojects onto the near plane, on the view axis.
  GLdouble ox, oy, oz;
  ASSERT_EQ(gluUnProject(10 + 150, 20 + 100, 0.0, model, proj, vp, &ox, &oy, &oz), GL_TRUE);
  const glm::dvec4 eye = M * glm::dvec4(ox, oy, oz, 1.0);
  EXPECT_NEAR(eye.x, 0.0, 1e-9);
  EXPECT_NEAR(eye.y, 0.0, 1e-9);
  EXPECT_NEAR(eye.z, -0.5, 1e-9);
  // A singular matrix cannot be unprojected.
  const GLdouble zero[16] = {};
  EXPECT_EQ(gluUnProject(1, 1, 0.5, zero, proj, vp, &ox, &oy, &oz), GL_FALSE);
}

}  // namespace

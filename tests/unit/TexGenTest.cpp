// tests/unit/TexGenTest.cpp — texture coordinate generation (issue 4 without cube maps):
// each formula of SPEC_NOTES 1 against hand-computed values through the internal API
// (texgen/TexGen.h), then through GL: glTexGen errors and queries (the eye plane is read back
// transformed by the inverse modelview of its specification time, integer queries truncate,
// as the reference does: probed), enables per unit, generated coordinates on screen (a
// 256×256 texture whose texel (x, y) has colour (x, y, 77), so a pixel reads back
// floor(256·s), floor(256·t)), the NaN cases (zero normal under NORMALIZE, a vertex at the eye)
// and the counters that prove nothing is computed for coordinates that are not generated.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "GLTestUtil.h"
#include "state/Context.h"
#include "texgen/TexGen.h"

namespace {

using gl_compat::Vec3f;
using gl_compat::Vec4;
using gltest::channel;

// ---- formulas (no context) ----

TEST(TexGenFormula, ObjectAndEyeLinearAreDotProductsWithThePlane) {
  gl_compat::TexGenUnitState st;
  st.enabled = 0xF;
  st.coord[0] = {GL_OBJECT_LINEAR, {1, 2, 3, 4}, {0, 0, 0, 0}};
  st.coord[1] = {GL_EYE_LINEAR, {0, 0, 0, 0}, {0.5f, -1, 0, 2}};
  st.coord[2] = {GL_OBJECT_LINEAR, {0, 0, 1, 0}, {9, 9, 9, 9}};
  st.coord[3] = {GL_EYE_LINEAR, {9, 9, 9, 9}, {0, 0, 0, 1}};
  const gl_compat::TexGenUnit g = gl_compat::buildTexGenUnit(st);
  const Vec4 obj(1, -1, 2, 1), eye(4, 2, -3, 1);
  const Vec4 r = gl_compat::generateTexCoords(g, Vec4(7, 7, 7, 7), obj, eye, Vec3f{0, 0, 1});
  EXPECT_FLOAT_EQ(r.x, 1 - 2 + 6 + 4);   // p_obj · x_o
  EXPECT_FLOAT_EQ(r.y, 2 - 2 + 0 + 2);   // p_eye · x_e
  EXPECT_FLOAT_EQ(r.z, 2);
  EXPECT_FLOAT_EQ(r.w, 1);
  EXPECT_FALSE(g.needsNormal());
  EXPECT_TRUE(g.needsEye());
}

TEST(TexGenFormula, DisabledCoordinatesKeepTheCurrentValue) {
  gl_compat::TexGenUnitState st;
  st.enabled = 0x2;  // T only
  st.coord[1] = {GL_OBJECT_LINEAR, {0, 1, 0, 0}, {}};
  const gl_compat::TexGenUnit g = gl_compat::buildTexGenUnit(st);
  const Vec4 r = gl_compat::generateTexCoords(g, Vec4(0.25f, 0.5f, 0.75f, 2), Vec4(3, 5, 0, 1), Vec4(0), Vec3f{0, 0, 1});
  EXPECT_EQ(r, Vec4(0.25f, 5, 0.75f, 2));
  EXPECT_FALSE(g.needsEye());
}

TEST(TexGenFormula, ReflectionIsUMinusTwoNNDotU) {
  // u = (3, 0, -4)/5, n = (0, 0, 1): n·u = -0.8, r = u - 2n(n·u) = (0.6, 0, 0.8).
  const Vec3f r = gl_compat::reflectionVector(Vec4(3, 0, -4, 1), Vec3f{0, 0, 1});
  EXPECT_NEAR(r.x, 0.6f, 1e-6f);
  EXPECT_NEAR(r.y, 0.0f, 1e-6f);
  EXPECT_NEAR(r.z, 0.8f, 1e-6f);
  // w is ignored: the same vertex with w = 7.
  const Vec3f r7 = gl_compat::reflectionVector(Vec4(3, 0, -4, 7), Vec3f{0, 0, 1});
  EXPECT_EQ(r7.x, r.x);
  // Oblique: u = (0, 0, -1), n = (0, 0.6, 0.8): n·u = -0.8, r = (0, 0.96, -1 + 1.28).
  const Vec3f o = gl_compat::reflectionVector(Vec4(0, 0, -2, 1), Vec3f{0, 0.6f, 0.8f});
  EXPECT_NEAR(o.y, 0.96f, 1e-6f);
  EXPECT_NEAR(o.z, 0.28f, 1e-6f);
}

TEST(TexGenFormula, SphereMapDividesByM) {
  // r = (0.6, 0, 0.8): m = 2·sqrt(0.36 + 0 + 1.8²) = 2·sqrt(3.6), s = 0.6/m + 0.5, t = 0.5.
  float s = 0, t = 0;
  gl_compat::sphereMapST(Vec3f{0.6f, 0, 0.8f}, &s, &t);
  EXPECT_NEAR(s, 0.6 / (2 * std::sqrt(3.6)) + 0.5, 1e-6);
  EXPECT_FLOAT_EQ(t, 0.5f);
  // r = (0, 0.96, 0.28): m = 2·sqrt(0.9216 + 1.6384) = 3.2, t = 0.96/3.2 + 0.5 = 0.8.
  gl_compat::sphereMapST(Vec3f{0, 0.96f, 0.28f}, &s, &t);
  EXPECT_FLOAT_EQ(s, 0.5f);
  EXPECT_NEAR(t, 0.8f, 1e-6f);
  // Through generateTexCoords on S and T (R keeps its current value).
  gl_compat::TexGenUnitState st;
  st.enabled = 0x7;
  st.coord[0].mode = st.coord[1].mode = GL_SPHERE_MAP;
  st.coord[2].mode = GL_NORMAL_MAP;
  const Vec4 g = gl_compat::generateTexCoords(gl_compat::buildTexGenUnit(st), Vec4(0, 0, 0, 1), Vec4(0),
                                              Vec4(0, 0, -2, 1), Vec3f{0, 0.6f, 0.8f});
  EXPECT_FLOAT_EQ(g.x, 0.5f);
  EXPECT_NEAR(g.y, 0.8f, 1e-6f);
  EXPECT_FLOAT_EQ(g.z, 0.8f);  // normal map: n_z
  EXPECT_FLOAT_EQ(g.w, 1.0f);
}

TEST(TexGenFormula, NormalMatrixIsTheInverseTransposeAndRescaleUndoesUniformScale) {
  // Modelview = scale (2, 2, 2) then rotate 90° about z: (M⁻¹)ᵀ maps n = (1, 0, 0) to
  // (0, 0.5, 0); RESCALE multiplies by 1/|third row of M⁻¹| = 2; NORMALIZE gives (0, 1, 0).
  gl_compat::Mat4 m(0.0f);
  m[0][1] = 2;   // x -> 2y
  m[1][0] = -2;  // y -> -2x
  m[2][2] = 2;
  m[3][3] = 1;
  const Vec3f n{1, 0, 0};
  const Vec3f plain = gl_compat::eyeNormal(gl_compat::buildNormalTransform(m, false, false), n);
  EXPECT_NEAR(plain.x, 0.0f, 1e-7f);
  EXPECT_FLOAT_EQ(plain.y, 0.5f);
  const Vec3f resc = gl_compat::eyeNormal(gl_compat::buildNormalTransform(m, false, true), n);
  EXPECT_FLOAT_EQ(resc.y, 1.0f);
  const Vec3f norm = gl_compat::eyeNormal(gl_compat::buildNormalTransform(m, true, true), Vec3f{3, 0, 0});
  EXPECT_FLOAT_EQ(norm.y, 1.0f);
  // Non-uniform scale (1, 1, 4): the normal matrix scales z by 1/4, RESCALE's factor is 4.
  gl_compat::Mat4 s(1.0f);
  s[2][2] = 4;
  const Vec3f sn = gl_compat::eyeNormal(gl_compat::buildNormalTransform(s, false, true), Vec3f{0, 0, 1});
  EXPECT_FLOAT_EQ(sn.z, 1.0f);
  const Vec3f sx = gl_compat::eyeNormal(gl_compat::buildNormalTransform(s, false, true), Vec3f{1, 0, 0});
  EXPECT_FLOAT_EQ(sx.x, 4.0f);
}

TEST(TexGenFormula, DegenerateInputsGiveNaNAsTheReferenceAndNeverCrash) {
  // Zero normal under NORMALIZE: 0 · rsq(0) = NaN (the reference samples texel 0: probed).
  const Vec3f z = gl_compat::eyeNormal(gl_compat::buildNormalTransform(gl_compat::Mat4(1.0f), true, false), Vec3f{0, 0, 0});
  EXPECT_TRUE(std::isnan(z.x));
  // Zero normal without NORMALIZE is just zero: r = u.
  const Vec3f r = gl_compat::reflectionVector(Vec4(0, 0, -1, 1), Vec3f{0, 0, 0});
  EXPECT_EQ(r.z, -1.0f);
  // A vertex at the eye: u = 0 · Inf = NaN.
  const Vec3f e = gl_compat::reflectionVector(Vec4(0, 0, 0, 1), Vec3f{0, 0, 1});
  EXPECT_TRUE(std::isnan(e.x));
  // A singular modelview gives a finite (zero) normal matrix.
  const gl_compat::NormalTransform t = gl_compat::buildNormalTransform(gl_compat::Mat4(0.0f), false, true);
  for (const auto& row : t.m)
    for (float v : row) EXPECT_TRUE(std::isfinite(v));
}

// ---- through GL ----

constexpr int W = 64, H = 64;

class TexGenGL : public ::testing::TestWithParam<GLCompatProfile> {
 protected:
  void SetUp() override {
    ASSERT_TRUE(ctx.ok());
    gl_compatSetProfile(GetParam());
    glViewport(0, 0, W, H);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    gl_compatResetStats();
  }
  // Texel (x, y) = (x, y, 77): a pixel reads back floor(256 s) mod 256, floor(256 t) mod 256.
  static void coordTexture() {
    static std::vector<uint8_t> img(256 * 256 * 4);
    for (int y = 0; y < 256; ++y)
      for (int x = 0; x < 256; ++x) {
        uint8_t* p = &img[size_t(y * 256 + x) * 4];
        p[0] = uint8_t(x), p[1] = uint8_t(y), p[2] = 77, p[3] = 255;
      }
    GLuint t = 0;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 256, 256, 0, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
  }
  static void genST(GLenum mode) {
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GLint(mode));
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GLint(mode));
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
  }
  static void quad(float z) {
    glBegin(GL_QUADS);
    glVertex3f(-1, -1, z);
    glVertex3f(1, -1, z);
    glVertex3f(1, 1, z);
    glVertex3f(-1, 1, z);
    glEnd();
  }
  uint32_t pixel(int x, int y) { return ctx.read()[size_t(y) * W + size_t(x)]; }
  gltest::Context ctx{W, H};
};

TEST_P(TexGenGL, DefaultsAndQueries) {
  GLint m = 0;
  for (GLenum c = GL_S; c <= GL_Q; ++c) {
    glGetTexGeniv(c, GL_TEXTURE_GEN_MODE, &m);
    EXPECT_EQ(m, GL_EYE_LINEAR);
  }
  GLfloat p[4];
  glGetTexGenfv(GL_S, GL_OBJECT_PLANE, p);
  EXPECT_EQ(p[0], 1.0f);
  EXPECT_EQ(p[1], 0.0f);
  glGetTexGenfv(GL_T, GL_EYE_PLANE, p);
  EXPECT_EQ(p[1], 1.0f);
  glGetTexGenfv(GL_Q, GL_EYE_PLANE, p);
  EXPECT_EQ(p[3], 0.0f);
  GLfloat mf = 0;
  glGetTexGenfv(GL_R, GL_TEXTURE_GEN_MODE, &mf);
  EXPECT_EQ(mf, float(GL_EYE_LINEAR));
  EXPECT_EQ(glIsEnabled(GL_TEXTURE_GEN_S), GL_FALSE);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_P(TexGenGL, EyePlaneIsTransformedByTheInverseModelviewWhenSpecified) {
  // M = translate(1,2,3)·scale(2): p·M⁻¹ = (0.5, 0.5, 0, −1) for p = (1, 1, 0, 0.5) (the
  // reference reads back the same).
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(1, 2, 3);
  glScalef(2, 2, 2);
  const GLfloat pl[4] = {1, 1, 0, 0.5f};
  glTexGenfv(GL_S, GL_EYE_PLANE, pl);
  glLoadIdentity();  // a later modelview change does not touch the stored plane
  GLfloat q[4];
  glGetTexGenfv(GL_S, GL_EYE_PLANE, q);
  EXPECT_FLOAT_EQ(q[0], 0.5f);
  EXPECT_FLOAT_EQ(q[1], 0.5f);
  EXPECT_FLOAT_EQ(q[2], 0.0f);
  EXPECT_FLOAT_EQ(q[3], -1.0f);
  GLdouble qd[4];
  glGetTexGendv(GL_S, GL_EYE_PLANE, qd);
  EXPECT_EQ(qd[3], -1.0);
  GLint qi[4];
  glGetTexGeniv(GL_S, GL_EYE_PLANE, qi);  // truncated: 0.5 reads 0 (probed)
  EXPECT_EQ(qi[0], 0);
  EXPECT_EQ(qi[3], -1);
  // The object plane is stored as given.
  const GLfloat op[4] = {1.5f, 2.7f, -3.2f, 0.4f};
  glTranslatef(5, 5, 5);
  glTexGenfv(GL_T, GL_OBJECT_PLANE, op);
  glGetTexGeniv(GL_T, GL_OBJECT_PLANE, qi);
  EXPECT_EQ(qi[0], 1);
  EXPECT_EQ(qi[1], 2);
  EXPECT_EQ(qi[2], -3);
  EXPECT_EQ(qi[3], 0);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_P(TexGenGL, ErrorsChangeNothing) {
  glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_REPLACE);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glTexGeni(GL_Q + 1, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE + 7, GL_EYE_LINEAR);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  GLint m = 0;
  glGetTexGeniv(GL_R, GL_TEXTURE_GEN_MODE, &m);
  EXPECT_EQ(m, GL_EYE_LINEAR);
  glGetTexGeniv(GL_Q, GL_TEXTURE_GEN_MODE, &m);
  EXPECT_EQ(m, GL_EYE_LINEAR);
  glGetTexGeniv(GL_S, GL_OBJECT_PLANE + 5, &m);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  // Allowed: REFLECTION_MAP and NORMAL_MAP on R, sphere on S and T.
  glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP);
  glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glGetTexGeniv(GL_R, GL_TEXTURE_GEN_MODE, &m);
  EXPECT_EQ(m, GL_NORMAL_MAP);
  // A float mode is truncated (9216.7 is EYE_LINEAR); a scalar plane form sets (v, 0, 0, 0).
  glTexGenf(GL_T, GL_TEXTURE_GEN_MODE, 9216.7f);
  glTexGeni(GL_S, GL_EYE_PLANE, 3);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glGetTexGeniv(GL_T, GL_TEXTURE_GEN_MODE, &m);
  EXPECT_EQ(m, GL_EYE_LINEAR);
  GLfloat p[4];
  glGetTexGenfv(GL_S, GL_EYE_PLANE, p);
  EXPECT_EQ(p[0], 3.0f);
  EXPECT_EQ(p[1], 0.0f);
  // Inside glBegin/glEnd.
  glBegin(GL_TRIANGLES);
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  glEnd();
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  glGetTexGeniv(GL_S, GL_TEXTURE_GEN_MODE, &m);
  EXPECT_EQ(m, GL_EYE_LINEAR);
  // Null pointers do nothing.
  glTexGenfv(GL_S, GL_EYE_PLANE, nullptr);
  glGetTexGenfv(GL_S, GL_EYE_PLANE, nullptr);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_P(TexGenGL, EnablesArePerUnit) {
  glEnable(GL_TEXTURE_GEN_S);
  glEnable(GL_TEXTURE_GEN_Q);
  GLboolean b = GL_FALSE;
  glGetBooleanv(GL_TEXTURE_GEN_Q, &b);
  EXPECT_EQ(b, GL_TRUE);
  EXPECT_EQ(glIsEnabled(GL_TEXTURE_GEN_S), GL_TRUE);
  EXPECT_EQ(glIsEnabled(GL_TEXTURE_GEN_T), GL_FALSE);
  glActiveTexture(GL_TEXTURE1);
  EXPECT_EQ(glIsEnabled(GL_TEXTURE_GEN_S), GL_FALSE);
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  glActiveTexture(GL_TEXTURE0);
  GLint m = 0;
  glGetTexGeniv(GL_S, GL_TEXTURE_GEN_MODE, &m);
  EXPECT_EQ(m, GL_EYE_LINEAR);
  glDisable(GL_TEXTURE_GEN_S);
  EXPECT_EQ(glIsEnabled(GL_TEXTURE_GEN_S), GL_FALSE);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_P(TexGenGL, ObjectLinearOnSAndCurrentTOnScreen) {
  // s = x (default plane), t = the current 0.75 (T not generated): pixel 8 has x = −0.734375,
  // s mod 1 = 0.265625 → texel 68; t → 192 (the reference draws the same).
  coordTexture();
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  glEnable(GL_TEXTURE_GEN_S);
  glTexCoord2f(0.25f, 0.75f);
  quad(0);
  const uint32_t p = pixel(8, 8);
  EXPECT_EQ(channel(p, 0), 68);
  EXPECT_EQ(channel(p, 1), 192);
  EXPECT_EQ(channel(pixel(24, 8), 0), 196);
}

TEST_P(TexGenGL, UnitWithoutTexCoordCallsStillGetsCoordinates) {
  // Unit 1 textured, texgen on S and T there, never a glMultiTexCoord: object planes s = 0.25,
  // t = x/4 + 0.5.
  glActiveTexture(GL_TEXTURE1);
  coordTexture();
  const GLfloat ps[4] = {0, 0, 0, 0.25f}, pt[4] = {0.25f, 0, 0, 0.5f};
  glTexGenfv(GL_S, GL_OBJECT_PLANE, ps);
  glTexGenfv(GL_T, GL_OBJECT_PLANE, pt);
  genST(GL_OBJECT_LINEAR);
  glActiveTexture(GL_TEXTURE0);
  quad(0);
  const uint32_t p = pixel(32, 32);  // x = 1/64: t = 0.50390625 → 129
  EXPECT_EQ(channel(p, 0), 64);
  EXPECT_EQ(channel(p, 1), 129);
  EXPECT_EQ(channel(p, 2), 77);
  const GLCompatStats s = gltest::stats();
  EXPECT_EQ(s.texGenVertices, 4u);
  EXPECT_EQ(s.eyePositionVertices, 0u);
  EXPECT_EQ(s.eyeNormalVertices, 0u);
}

TEST_P(TexGenGL, EyeLinearUsesThePlaneOfSpecificationTime) {
  // Plane s = x_o given under translate(0.5): stored as x_e − 0.5; drawn under identity, the
  // quad at x_e = x gets s = x − 0.5. Pixel 48: x = 0.515625 → s = 0.015625 → texel 4.
  coordTexture();
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.5f, 0, 0);
  const GLfloat ps[4] = {1, 0, 0, 0};
  glTexGenfv(GL_S, GL_EYE_PLANE, ps);
  glLoadIdentity();
  genST(GL_EYE_LINEAR);
  quad(0);
  EXPECT_EQ(channel(pixel(48, 40), 0), 4);
  const GLCompatStats s = gltest::stats();
  EXPECT_EQ(s.eyePositionVertices, 4u);
  EXPECT_EQ(s.eyeNormalVertices, 0u);
}

TEST_P(TexGenGL, NormalMapWithRescaleAndNormalize) {
  // n = (0.3, 0.2, 0.9) under scale 2: (M⁻¹)ᵀ n = n/2 → s = 0.15 → texel 38, t = 0.1 → 25;
  // RESCALE: 76, 51; NORMALIZE: s = 0.3/|n| → 79, 52 (the reference's texels, probed).
  coordTexture();
  genST(GL_NORMAL_MAP);
  glScalef(2, 2, 2);
  glNormal3f(0.3f, 0.2f, 0.9f);
  const int expect[3][2] = {{38, 25}, {76, 51}, {79, 52}};
  for (int k = 0; k < 3; ++k) {
    if (k == 1) glEnable(GL_RESCALE_NORMAL);
    if (k == 2) glEnable(GL_NORMALIZE);
    glClear(GL_COLOR_BUFFER_BIT);
    quad(-0.05f);
    const uint32_t p = pixel(32, 32);
    EXPECT_EQ(channel(p, 0), expect[k][0]) << k;
    EXPECT_EQ(channel(p, 1), expect[k][1]) << k;
  }
  const GLCompatStats s = gltest::stats();
  EXPECT_EQ(s.eyeNormalVertices, 12u);
  EXPECT_EQ(s.eyePositionVertices, 0u);  // the normal map needs no eye position
}

TEST_P(TexGenGL, DegenerateNormalsAndVerticesAtTheEyeSampleTexelZero) {
  // With NEAREST the reference samples texel (0, 0) over the whole triangle in both cases
  // (probed): the NaN of one vertex spreads over the triangle and the sampler reads NaN as 0.
  coordTexture();
  genST(GL_SPHERE_MAP);
  glNormal3f(0, 0, 1);
  glBegin(GL_TRIANGLES);
  glVertex3f(0, 0, 0);  // at the eye
  glVertex3f(1, 0, 0);
  glVertex3f(0, 1, 0);
  glEnd();
  EXPECT_EQ(pixel(40, 40), gltest::rgba(0, 0, 77));
  EXPECT_EQ(pixel(34, 60), gltest::rgba(0, 0, 77));
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_NORMALIZE);
  glNormal3f(0, 0, 0);
  quad(0.5f);
  EXPECT_EQ(pixel(32, 32), gltest::rgba(0, 0, 77));
  EXPECT_EQ(pixel(3, 60), gltest::rgba(0, 0, 77));
  // LINEAR_MIPMAP_LINEAR (a NaN level of detail, then a bilinear footprint of NaN): the
  // reference gives (128, 128) everywhere (probed), as the llvmpipe profile does.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
  glClear(GL_COLOR_BUFFER_BIT);
  quad(0.5f);
  const uint32_t lin = pixel(32, 32);
  EXPECT_EQ(lin, pixel(3, 60));  // one colour over the quad, whatever the profile
  if (GetParam() == GL_COMPAT_PROFILE_LLVMPIPE) {
    EXPECT_EQ(lin, gltest::rgba(128, 128, 77));
  }
  EXPECT_TRUE(ctx.guardsIntact());
}

TEST_P(TexGenGL, NothingIsComputedWhenNoCoordinateIsGenerated) {
  coordTexture();
  // Texgen state set but not enabled, NORMALIZE on: no texgen, no eye position, no normal.
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
  glEnable(GL_NORMALIZE);
  glTexCoord2f(0.5f, 0.5f);
  quad(0);
  // Texgen enabled on a unit whose texture is off: not in use, nothing computed either.
  glDisable(GL_TEXTURE_2D);
  glEnable(GL_TEXTURE_GEN_S);
  quad(0);
  GLCompatStats s = gltest::stats();
  EXPECT_EQ(s.draws, 2u);
  EXPECT_EQ(s.texGenVertices, 0u);
  EXPECT_EQ(s.eyePositionVertices, 0u);
  EXPECT_EQ(s.eyeNormalVertices, 0u);
  // Sphere map on: both, per vertex.
  glEnable(GL_TEXTURE_2D);
  gl_compatResetStats();
  quad(0);
  s = gltest::stats();
  EXPECT_EQ(s.texGenVertices, 4u);
  EXPECT_EQ(s.eyePositionVertices, 4u);
  EXPECT_EQ(s.eyeNormalVertices, 4u);
}

TEST_P(TexGenGL, GeneratedCoordinatesGoThroughTheTextureMatrix) {
  // s = x (object plane), then the texture matrix s' = s/2 + 0.25 + ... : pixel 48 has
  // x = 0.515625 → s' = 0.5078125 → texel 130.
  coordTexture();
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  glEnable(GL_TEXTURE_GEN_S);
  glMatrixMode(GL_TEXTURE);
  glTranslatef(0.25f, 0, 0);
  glScalef(0.5f, 1, 1);
  glMatrixMode(GL_MODELVIEW);
  quad(0);
  EXPECT_EQ(channel(pixel(48, 8), 0), 130);
}

TEST_P(TexGenGL, NormalsAreRecordedPerVertexOnlyWhenTexgenNeedsThem) {
  coordTexture();
  auto recorded = [] { return gl_compat::Context::current()->batch.normal.size(); };
  // Object-linear texgen: no normal per vertex.
  genST(GL_OBJECT_LINEAR);
  glBegin(GL_TRIANGLES);
  glNormal3f(1, 0, 0);
  glVertex2f(0, 0);
  glVertex2f(1, 0);
  EXPECT_EQ(recorded(), 0u);
  glEnd();
  // A normal map on a unit whose texture is off: not in use, no normals either.
  glActiveTexture(GL_TEXTURE2);
  genST(GL_NORMAL_MAP);
  glActiveTexture(GL_TEXTURE0);
  glBegin(GL_TRIANGLES);
  glVertex2f(0, 0);
  EXPECT_EQ(recorded(), 0u);
  glEnd();
  // A normal map on unit 0: one normal per vertex.
  genST(GL_NORMAL_MAP);
  glBegin(GL_TRIANGLES);
  glVertex2f(0, 0);
  glNormal3f(0, 1, 0);
  glVertex2f(1, 0);
  ASSERT_EQ(recorded(), 2u);
  EXPECT_EQ(gl_compat::Context::current()->batch.normal[1].y, 1.0f);
  glEnd();
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_P(TexGenGL, MergedQuadBatchesKeepEachVertexsNormal) {
  // Two glBegin(GL_QUADS) pairs are merged into one draw (Context::flushBatch): each quad
  // keeps its own normal. n = (0.25, 0.5, 1) → texel (64, 128); n = (0.75, 0.125, 1) → (192, 32).
  coordTexture();
  genST(GL_NORMAL_MAP);
  const float n[2][2] = {{0.25f, 0.5f}, {0.75f, 0.125f}};
  for (int k = 0; k < 2; ++k) {
    const float x0 = k ? 0.0f : -1.0f, x1 = k ? 1.0f : 0.0f;
    glNormal3f(n[k][0] + 1.0f / 512, n[k][1] + 1.0f / 512, 1);
    glBegin(GL_QUADS);
    glVertex2f(x0, -1);
    glVertex2f(x1, -1);
    glVertex2f(x1, 1);
    glVertex2f(x0, 1);
    glEnd();
  }
  EXPECT_EQ(pixel(16, 32), gltest::rgba(64, 128, 77));
  EXPECT_EQ(pixel(48, 32), gltest::rgba(192, 32, 77));
  EXPECT_EQ(gltest::stats().draws, 1u);
}

INSTANTIATE_TEST_SUITE_P(Profiles, TexGenGL, gltest::kProfiles, gltest::profileName);

}  // namespace

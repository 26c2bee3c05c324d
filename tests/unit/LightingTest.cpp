// tests/unit/LightingTest.cpp — fixed-function lighting (issue 6, GL 1.5 §2.14): each term of
// the lighting equation against hand-computed values through the internal API
// (lighting/Lighting.h) in both profiles; then through GL: errors change nothing, queries read
// back what the reference reads back (positions and spot directions in eye space, the integer
// conversions: probed on Debian 12's OSMesa), colour material tracking, enables, lit pixels,
// the two-sided colour choice, and the counters proving lighting off costs nothing and one
// directional light without specular takes the cheap path.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <vector>

#include "GLTestUtil.h"
#include "lighting/Lighting.h"

namespace {

using gl_compat::LightingState;
using gl_compat::Vec3f;
using gl_compat::Vec4;
using gltest::channel;

constexpr float kTol = 2e-6f;

// A state with lighting on, no light enabled, zero model ambient and a black material.
LightingState blackState() {
  LightingState s;
  s.lighting = GL_TRUE;
  s.modelAmbient = Vec4(0, 0, 0, 1);
  for (auto& m : s.material) m.ambient = m.diffuse = m.specular = m.emission = Vec4(0, 0, 0, 1);
  return s;
}

struct Lit {
  float front[4], back[4];
};
Lit light(const LightingState& s, bool llvmpipe, const Vec4& eye, const Vec3f& n, const Vec4& color = Vec4(1)) {
  const gl_compat::LightingSetup setup = gl_compat::buildLighting(s, llvmpipe);
  Lit r{};
  unsigned long long terms = 0;
  gl_compat::lightVertex(setup, eye, n, color, r.front, r.back, &terms);
  return r;
}

class LightingFormula : public ::testing::TestWithParam<GLCompatProfile> {
 protected:
  bool lp() const { return GetParam() == GL_COMPAT_PROFILE_LLVMPIPE; }
};

TEST_P(LightingFormula, SceneColourAloneIsEmissionPlusModelAmbientTimesAmbient) {
  LightingState s = blackState();
  s.modelAmbient = Vec4(0.5f, 0.25f, 1, 1);
  s.material[0].ambient = Vec4(0.4f, 0.8f, 0.2f, 1);
  s.material[0].emission = Vec4(0.1f, 0.1f, 0.3f, 1);
  s.material[0].diffuse = Vec4(0, 0, 0, 0.375f);
  const Lit r = light(s, lp(), Vec4(0, 0, -1, 1), Vec3f{0, 0, 1});
  EXPECT_NEAR(r.front[0], 0.1f + 0.5f * 0.4f, kTol);
  EXPECT_NEAR(r.front[1], 0.1f + 0.25f * 0.8f, kTol);
  EXPECT_NEAR(r.front[2], 0.3f + 1.0f * 0.2f, kTol);
  EXPECT_FLOAT_EQ(r.front[3], 0.375f);  // alpha: the diffuse material's
}

TEST_P(LightingFormula, AmbientAndDiffuseOfADirectionalLight) {
  LightingState s = blackState();
  s.lightEnabled[1] = GL_TRUE;
  s.light[1].ambient = Vec4(0.2f, 0.1f, 0, 1);
  s.light[1].diffuse = Vec4(1, 0.5f, 0.25f, 1);
  s.light[1].position = Vec4(0, 3, 4, 0);  // direction (0, 0.6, 0.8) after normalising
  s.material[0].ambient = Vec4(0.5f, 0.5f, 0.5f, 1);
  s.material[0].diffuse = Vec4(0.8f, 0.8f, 0.8f, 1);
  const Lit r = light(s, lp(), Vec4(0, 0, -1, 1), Vec3f{0, 0, 1});
  // a_cli·a_cm + (n·VP)·d_cli·d_cm with n·VP = 0.8
  EXPECT_NEAR(r.front[0], 0.2f * 0.5f + 0.8f * 1.0f * 0.8f, kTol);
  EXPECT_NEAR(r.front[1], 0.1f * 0.5f + 0.8f * 0.5f * 0.8f, kTol);
  EXPECT_NEAR(r.front[2], 0.0f + 0.8f * 0.25f * 0.8f, kTol);
  // Facing away: the diffuse term is 0, the ambient stays.
  const Lit away = light(s, lp(), Vec4(0, 0, -1, 1), Vec3f{0, 0, -1});
  EXPECT_NEAR(away.front[0], 0.1f, kTol);
  EXPECT_NEAR(away.front[2], 0.0f, kTol);
}

TEST_P(LightingFormula, SpecularUsesTheHalfVectorAndShininess) {
  LightingState s = blackState();
  s.lightEnabled[0] = GL_TRUE;
  s.light[0].diffuse = Vec4(0, 0, 0, 1);
  s.light[0].specular = Vec4(1, 1, 1, 1);
  s.light[0].position = Vec4(1, 0, 1, 0);  // 45° from the eye direction
  s.material[0].specular = Vec4(1, 0.5f, 0.25f, 1);
  s.material[0].shininess = 10;
  const Vec3f n{0, 0, 1};
  // Infinite viewer: h = normalize(VP + (0,0,1)), n·ĥ = cos(22.5°).
  const float nh = std::cos(3.14159265f / 8);
  const Lit r = light(s, lp(), Vec4(0, 0, -1, 1), n);
  EXPECT_NEAR(r.front[0], std::pow(nh, 10.0f), 1e-5f);
  EXPECT_NEAR(r.front[1], 0.5f * std::pow(nh, 10.0f), 1e-5f);
  EXPECT_NEAR(r.front[2], 0.25f * std::pow(nh, 10.0f), 1e-5f);
  // Local viewer, vertex straight below the eye: VP_e = (0,0,1) again, then off-axis it changes.
  s.localViewer = GL_TRUE;
  const Lit same = light(s, lp(), Vec4(0, 0, -5, 1), n);
  EXPECT_NEAR(same.front[0], r.front[0], 1e-5f);
  const Lit off = light(s, lp(), Vec4(-5, 0, -5, 1), n);  // eye direction tilted towards the light
  const float hx = 1.0f / std::sqrt(2.0f) + 1.0f / std::sqrt(2.0f), hz = 2.0f / std::sqrt(2.0f);
  EXPECT_NEAR(off.front[0], std::pow(hz / std::sqrt(hx * hx + hz * hz), 10.0f), 1e-5f);
}

TEST_P(LightingFormula, ShininessZeroGivesTheFullSpecularWhereTheLightCounts) {
  LightingState s = blackState();
  s.lightEnabled[0] = GL_TRUE;
  s.light[0].diffuse = Vec4(0, 0, 0, 1);
  s.light[0].specular = Vec4(0.5f, 0.5f, 0.5f, 1);
  s.light[0].position = Vec4(0, 1, 1, 0);
  s.material[0].specular = Vec4(1, 1, 1, 1);
  const Lit r = light(s, lp(), Vec4(0, 0, -1, 1), Vec3f{0, 0, 1});
  EXPECT_NEAR(r.front[0], 0.5f, kTol);  // (n·ĥ)^0 = 1
  const Lit away = light(s, lp(), Vec4(0, 0, -1, 1), Vec3f{0, -1, -0.01f});
  EXPECT_NEAR(away.front[0], lp() ? 0.0f : 0.5f, kTol);  // spec: f = 1 when n·VP != 0; LIT: n·VP > 0
}

TEST_P(LightingFormula, DistanceAttenuation) {
  LightingState s = blackState();
  s.lightEnabled[2] = GL_TRUE;
  s.light[2].ambient = Vec4(1, 1, 1, 1);
  s.light[2].diffuse = Vec4(1, 1, 1, 1);
  s.light[2].position = Vec4(0, 0, 4, 2);  // homogeneous: the point (0, 0, 2)
  s.light[2].attenuation[0] = 1;
  s.light[2].attenuation[1] = 1;
  s.light[2].attenuation[2] = 1;
  s.material[0].ambient = Vec4(0.25f, 0.25f, 0.25f, 1);
  s.material[0].diffuse = Vec4(0.5f, 0.5f, 0.5f, 1);
  // The vertex at the origin, d = 2: att = 1 / (1 + 2 + 4), on ambient and diffuse alike.
  const Lit r = light(s, lp(), Vec4(0, 0, 0, 1), Vec3f{0, 0, 1});
  EXPECT_NEAR(r.front[0], (0.25f + 0.5f) / 7.0f, 1e-6f);
  // Default attenuation (1, 0, 0): none.
  s.light[2].attenuation[1] = s.light[2].attenuation[2] = 0;
  EXPECT_NEAR(light(s, lp(), Vec4(0, 0, 0, 1), Vec3f{0, 0, 1}).front[0], 0.75f, 1e-6f);
}

TEST_P(LightingFormula, SpotCutoffAndExponent) {
  LightingState s = blackState();
  s.lightEnabled[0] = GL_TRUE;
  s.light[0].diffuse = Vec4(1, 1, 1, 1);
  s.light[0].position = Vec4(0, 0, 1, 1);
  s.light[0].spotDirection = Vec4(0, 0, -1, 0);
  s.light[0].spotCutoff = 30;
  s.light[0].spotExponent = 2;
  s.material[0].diffuse = Vec4(1, 1, 1, 1);
  const Vec3f n{0, 0, 1};
  // Straight below: spot = 1, n·VP = 1.
  EXPECT_NEAR(light(s, lp(), Vec4(0, 0, 0, 1), n).front[0], 1.0f, 1e-6f);
  // 20° off the axis (inside): spot = cos²(20°), n·VP = cos(20°).
  const float a = 20 * 3.14159265f / 180;
  const float c = std::cos(a);
  EXPECT_NEAR(light(s, lp(), Vec4(std::tan(a), 0, 0, 1), n).front[0], c * c * c, 1e-5f);
  // 40° off (outside the 30° cone): 0.
  const float b = 40 * 3.14159265f / 180;
  EXPECT_FLOAT_EQ(light(s, lp(), Vec4(std::tan(b), 0, 0, 1), n).front[0], 0.0f);
  // Cutoff 180: no cone at all.
  s.light[0].spotCutoff = 180;
  EXPECT_NEAR(light(s, lp(), Vec4(std::tan(b), 0, 0, 1), n).front[0], std::cos(b), 1e-5f);
}

TEST_P(LightingFormula, TwoSideLightsTheNegatedNormalWithTheBackMaterial) {
  LightingState s = blackState();
  s.twoSide = GL_TRUE;
  s.lightEnabled[0] = GL_TRUE;
  s.light[0].diffuse = Vec4(1, 1, 1, 1);
  s.light[0].position = Vec4(0, 0, 1, 0);
  s.material[0].diffuse = Vec4(1, 0, 0, 1);
  s.material[1].diffuse = Vec4(0, 0.5f, 1, 0.25f);
  const Lit r = light(s, lp(), Vec4(0, 0, -1, 1), Vec3f{0, 0, -0.6f});
  EXPECT_FLOAT_EQ(r.front[0], 0.0f);  // the front faces away
  EXPECT_NEAR(r.back[1], 0.5f * 0.6f, kTol);
  EXPECT_NEAR(r.back[2], 0.6f, kTol);
  EXPECT_FLOAT_EQ(r.back[3], 0.25f);
}

TEST_P(LightingFormula, ColourMaterialTakesTheVertexColour) {
  LightingState s = blackState();
  s.colorMaterial = GL_TRUE;  // AMBIENT_AND_DIFFUSE, FRONT_AND_BACK
  s.modelAmbient = Vec4(0.5f, 0.5f, 0.5f, 1);
  s.lightEnabled[0] = GL_TRUE;
  s.light[0].diffuse = Vec4(1, 1, 1, 1);
  s.light[0].position = Vec4(0, 0, 1, 0);
  const Lit r = light(s, lp(), Vec4(0, 0, -1, 1), Vec3f{0, 0, 1}, Vec4(0.2f, 0.4f, 0.6f, 0.7f));
  EXPECT_NEAR(r.front[0], 0.2f * 0.5f + 0.2f, kTol);
  EXPECT_NEAR(r.front[2], 0.6f * 0.5f + 0.6f, kTol);
  EXPECT_FLOAT_EQ(r.front[3], 0.7f);
  s.colorMaterialMode = GL_EMISSION;
  const Lit e = light(s, lp(), Vec4(0, 0, -1, 1), Vec3f{0, 0, -1}, Vec4(0.2f, 0.4f, 0.6f, 0.7f));
  EXPECT_NEAR(e.front[1], 0.4f, kTol);
  EXPECT_FLOAT_EQ(e.front[3], 1.0f);  // the diffuse (alpha 1) is not tracked in this mode
}

TEST_P(LightingFormula, ResultsAreClampedAndNaNReadsZero) {
  LightingState s = blackState();
  s.material[0].emission = Vec4(2, -1, std::numeric_limits<float>::quiet_NaN(), 1);
  const Lit r = light(s, lp(), Vec4(0, 0, -1, 1), Vec3f{0, 0, 1});
  EXPECT_EQ(r.front[0], 1.0f);
  EXPECT_EQ(r.front[1], 0.0f);
  EXPECT_EQ(r.front[2], 0.0f);
}

TEST_P(LightingFormula, CheapPathOnlyForDirectionalLightsWithoutSpecular) {
  LightingState s = blackState();
  s.lightEnabled[0] = GL_TRUE;
  EXPECT_TRUE(gl_compat::buildLighting(s, lp()).fast);
  EXPECT_FALSE(gl_compat::buildLighting(s, lp()).needEye);
  s.material[0].shininess = 5;
  EXPECT_FALSE(gl_compat::buildLighting(s, lp()).fast);
  s.material[0].shininess = 0;
  s.light[0].spotCutoff = 45;
  EXPECT_FALSE(gl_compat::buildLighting(s, lp()).fast);
  s.light[0].spotCutoff = 180;
  s.light[0].position = Vec4(1, 2, 3, 1);
  EXPECT_FALSE(gl_compat::buildLighting(s, lp()).fast);
  EXPECT_TRUE(gl_compat::buildLighting(s, lp()).needEye);
}

INSTANTIATE_TEST_SUITE_P(Profiles, LightingFormula, gltest::kProfiles, gltest::profileName);

// The llvmpipe profile's pow (gallivm's polynomial exp2/log2) stays within 2e-6 relative of
// libm's over the range lighting uses, and is 0 for a base of 0 (lp_build_pow's select).
TEST(LightingFormula, LlvmpipePowIsCloseToPow) {
  for (float x = 0.001f; x <= 1.0f; x *= 1.07f)
    for (float y : {0.5f, 1.0f, 2.0f, 7.5f, 20.0f, 128.0f}) {
      const float want = std::pow(x, y);
      if (want < 1e-30f) continue;
      EXPECT_NEAR(gl_compat::llvmpipePow(x, y) / want, 1.0f, 2e-6f * std::max(1.0f, y)) << x << "^" << y;
    }
  EXPECT_EQ(gl_compat::llvmpipePow(0.0f, 3.0f), 0.0f);
  EXPECT_EQ(gl_compat::llvmpipePow(0.0f, 0.0f), 0.0f);
  EXPECT_NEAR(gl_compat::llvmpipePow(0.3f, 0.0f), 1.0f, 1e-7f);
}

// The two formulations agree to float precision where every light is in front of the
// surface (n·VP > 0: there the spec's f_i and LIT's condition coincide).
TEST(LightingFormula, ProfilesAgreeOnRandomScenes) {
  gltest::Rng rng(6);
  for (int iter = 0; iter < 300; ++iter) {
    LightingState s;
    s.lighting = GL_TRUE;
    s.localViewer = rng.below(2) ? GL_TRUE : GL_FALSE;
    for (int i = 0; i < 3; ++i) {
      const int l = rng.below(8);
      s.lightEnabled[l] = GL_TRUE;
      auto& L = s.light[l];
      L.diffuse = Vec4(float(rng.uniform()), float(rng.uniform()), float(rng.uniform()), 1);
      L.specular = Vec4(float(rng.uniform()), float(rng.uniform()), float(rng.uniform()), 1);
      L.position = Vec4(float(rng.uniform(-1, 1)), float(rng.uniform(-1, 1)), float(rng.uniform(1, 3)), float(rng.below(2)));
      L.attenuation[1] = float(rng.uniform(0, 0.5));
      if (rng.below(2)) {
        L.spotDirection = Vec4(0, 0, -1, 0);
        L.spotCutoff = 89;
        L.spotExponent = float(rng.uniform(0, 20));
      }
    }
    s.material[0].specular = Vec4(0.5f, 0.5f, 0.5f, 1);
    s.material[0].shininess = float(rng.uniform(1, 60));
    const float th = float(rng.uniform(0, 0.5)), ph = float(rng.uniform(0, 6.28));
    const Vec3f n{std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)};
    const Vec4 eye(float(rng.uniform(-1, 1)), float(rng.uniform(-1, 1)), float(rng.uniform(-4, -2)), 1);
    const Lit a = light(s, false, eye, n), b = light(s, true, eye, n);
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(a.front[c], b.front[c], 2e-5f) << iter;
  }
}

// ---- through GL ----

class LightingGL : public ::testing::Test {
 protected:
  gltest::Context ctx{16, 16};
  void SetUp() override { ASSERT_TRUE(ctx.ok()); }
};

void expect4(const float* v, float a, float b, float c, float d) {
  EXPECT_FLOAT_EQ(v[0], a);
  EXPECT_FLOAT_EQ(v[1], b);
  EXPECT_FLOAT_EQ(v[2], c);
  EXPECT_FLOAT_EQ(v[3], d);
}

TEST_F(LightingGL, DefaultsAreTheSpecTables) {
  float f[4];
  glGetLightfv(GL_LIGHT0, GL_DIFFUSE, f);
  expect4(f, 1, 1, 1, 1);
  glGetLightfv(GL_LIGHT0, GL_SPECULAR, f);
  expect4(f, 1, 1, 1, 1);
  glGetLightfv(GL_LIGHT3, GL_DIFFUSE, f);
  expect4(f, 0, 0, 0, 1);
  glGetLightfv(GL_LIGHT5, GL_POSITION, f);
  expect4(f, 0, 0, 1, 0);
  glGetLightfv(GL_LIGHT5, GL_SPOT_DIRECTION, f);
  EXPECT_FLOAT_EQ(f[2], -1);
  glGetLightfv(GL_LIGHT5, GL_SPOT_CUTOFF, f);
  EXPECT_FLOAT_EQ(f[0], 180);
  glGetLightfv(GL_LIGHT5, GL_CONSTANT_ATTENUATION, f);
  EXPECT_FLOAT_EQ(f[0], 1);
  glGetMaterialfv(GL_BACK, GL_AMBIENT, f);
  expect4(f, 0.2f, 0.2f, 0.2f, 1);
  glGetMaterialfv(GL_FRONT, GL_DIFFUSE, f);
  expect4(f, 0.8f, 0.8f, 0.8f, 1);
  glGetMaterialfv(GL_FRONT, GL_COLOR_INDEXES, f);
  EXPECT_FLOAT_EQ(f[1], 1);
  glGetFloatv(GL_LIGHT_MODEL_AMBIENT, f);
  expect4(f, 0.2f, 0.2f, 0.2f, 1);
  GLint i = 0;
  glGetIntegerv(GL_COLOR_MATERIAL_FACE, &i);
  EXPECT_EQ(i, GL_FRONT_AND_BACK);
  glGetIntegerv(GL_COLOR_MATERIAL_PARAMETER, &i);
  EXPECT_EQ(i, GL_AMBIENT_AND_DIFFUSE);
  glGetIntegerv(GL_LIGHT_MODEL_COLOR_CONTROL, &i);
  EXPECT_EQ(i, GL_SINGLE_COLOR);
  glGetIntegerv(GL_MAX_LIGHTS, &i);
  EXPECT_EQ(i, 8);
  EXPECT_FALSE(glIsEnabled(GL_LIGHTING));
  EXPECT_FALSE(glIsEnabled(GL_LIGHT0));
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(LightingGL, BadValuesAreErrorsAndChangeNothing) {
  float f[4];
  const struct {
    GLenum pname;
    float v;
  } bad[] = {{GL_SPOT_CUTOFF, 91}, {GL_SPOT_CUTOFF, -1}, {GL_SPOT_CUTOFF, 179.9f}, {GL_SPOT_EXPONENT, 128.5f},
             {GL_SPOT_EXPONENT, -0.5f}, {GL_CONSTANT_ATTENUATION, -1}, {GL_LINEAR_ATTENUATION, -0.1f},
             {GL_QUADRATIC_ATTENUATION, -2}, {GL_SPOT_CUTOFF, std::numeric_limits<float>::quiet_NaN()}};
  for (const auto& b : bad) {
    glLightf(GL_LIGHT2, b.pname, b.v);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE)) << b.pname << " " << b.v;
  }
  glGetLightfv(GL_LIGHT2, GL_SPOT_CUTOFF, f);
  EXPECT_FLOAT_EQ(f[0], 180);
  glGetLightfv(GL_LIGHT2, GL_LINEAR_ATTENUATION, f);
  EXPECT_FLOAT_EQ(f[0], 0);
  glLightf(GL_LIGHT2, GL_SPOT_CUTOFF, 180);  // the one value above 90 allowed
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glLightf(GL_LIGHT0 + 8, GL_SPOT_CUTOFF, 10);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glLightf(GL_LIGHT0, GL_SHININESS, 10);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glMaterialf(GL_FRONT, GL_SHININESS, 129);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  glMaterialf(GL_FRONT, GL_SHININESS, -1);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  glGetMaterialfv(GL_FRONT, GL_SHININESS, f);
  EXPECT_FLOAT_EQ(f[0], 0);
  glMaterialf(GL_FRONT, GL_SPOT_CUTOFF, 1);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glMaterialf(GL_LEFT, GL_SHININESS, 1);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glLightModelf(GL_LIGHT_MODEL_COLOR_CONTROL, 5);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glLightModelf(GL_SPOT_CUTOFF, 5);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glColorMaterial(GL_FRONT, GL_SHININESS);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glColorMaterial(GL_LEFT, GL_AMBIENT);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  GLint i = 0;
  glGetIntegerv(GL_COLOR_MATERIAL_PARAMETER, &i);
  EXPECT_EQ(i, GL_AMBIENT_AND_DIFFUSE);
  glGetMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, f);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glGetMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, f);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glGetLightfv(GL_LIGHT0 + 8, GL_AMBIENT, f);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glEnable(GL_LIGHT0 + 8);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  // Between glBegin and glEnd: glLight and glColorMaterial are errors, glMaterial is not.
  glBegin(GL_TRIANGLES);
  glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 10);
  glMaterialf(GL_FRONT, GL_SHININESS, 10);
  glEnd();
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  glGetLightfv(GL_LIGHT0, GL_SPOT_CUTOFF, f);
  EXPECT_FLOAT_EQ(f[0], 180);
  glGetMaterialfv(GL_FRONT, GL_SHININESS, f);
  EXPECT_FLOAT_EQ(f[0], 10);
  // Null pointers are ignored.
  glLightfv(GL_LIGHT0, GL_AMBIENT, nullptr);
  glMaterialiv(GL_FRONT, GL_AMBIENT, nullptr);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, nullptr);
  glGetLightfv(GL_LIGHT0, GL_AMBIENT, nullptr);
  glGetMaterialiv(GL_FRONT, GL_AMBIENT, nullptr);
}

TEST_F(LightingGL, PositionsAndDirectionsAreStoredInEyeSpace) {
  glMatrixMode(GL_MODELVIEW);
  glTranslatef(1, 2, 3);
  glRotatef(90, 0, 0, 1);
  const float pos[4] = {1, 0.5f, 0, 1};
  glLightfv(GL_LIGHT2, GL_POSITION, pos);
  glLoadIdentity();
  float f[4];
  glGetLightfv(GL_LIGHT2, GL_POSITION, f);
  EXPECT_NEAR(f[0], 0.5f, 1e-6f);  // probed on the reference: 0.49999994 3 3 1
  EXPECT_NEAR(f[1], 3, 1e-6f);
  EXPECT_NEAR(f[2], 3, 1e-6f);
  EXPECT_FLOAT_EQ(f[3], 1);
  // The spot direction by the upper 3x3 (translation ignored): rotate 90° about z, scale x by 2.
  glTranslatef(5, 5, 5);
  glRotatef(90, 0, 0, 1);
  glScalef(2, 1, 1);
  const float dir[3] = {1, 0.5f, 0};
  glLightfv(GL_LIGHT2, GL_SPOT_DIRECTION, dir);
  glGetLightfv(GL_LIGHT2, GL_SPOT_DIRECTION, f);
  EXPECT_NEAR(f[0], -0.5f, 1e-6f);  // reference: -0.50000006 2 0
  EXPECT_NEAR(f[1], 2, 1e-6f);
  EXPECT_NEAR(f[2], 0, 1e-6f);
}

TEST_F(LightingGL, IntegerFormsConvertAsTheReference) {
  const GLint big[4] = {1 << 30, -(1 << 30), 0, 2147483647};
  float f[4];
  glLightiv(GL_LIGHT1, GL_AMBIENT, big);
  glGetLightfv(GL_LIGHT1, GL_AMBIENT, f);
  EXPECT_FLOAT_EQ(f[0], 0.5f);
  EXPECT_FLOAT_EQ(f[1], -0.5f);
  EXPECT_FLOAT_EQ(f[2], 2.32830644e-10f);
  EXPECT_FLOAT_EQ(f[3], 1);
  glMaterialiv(GL_FRONT, GL_EMISSION, big);
  glGetMaterialfv(GL_FRONT, GL_EMISSION, f);
  EXPECT_FLOAT_EQ(f[0], 0.5f);
  const float col[4] = {0.5f, 2.0f, -0.25f, 1.0f};
  GLint iv[4];
  glLightfv(GL_LIGHT1, GL_DIFFUSE, col);
  glGetLightiv(GL_LIGHT1, GL_DIFFUSE, iv);
  EXPECT_EQ(iv[0], 1073741823);
  EXPECT_EQ(iv[1], -2147483647 - 1);  // the reference's overflow
  EXPECT_EQ(iv[2], -536870911);
  EXPECT_EQ(iv[3], 2147483647);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, col);
  glGetIntegerv(GL_LIGHT_MODEL_AMBIENT, iv);
  EXPECT_EQ(iv[0], 1073741823);
  EXPECT_EQ(iv[1], -2147483647 - 1);
  glMaterialf(GL_FRONT, GL_SHININESS, 10.6f);
  glGetMaterialiv(GL_FRONT, GL_SHININESS, iv);
  EXPECT_EQ(iv[0], 11);  // rounded
  const float ci[3] = {1.5f, 2.5f, 3.7f};
  glMaterialfv(GL_FRONT_AND_BACK, GL_COLOR_INDEXES, ci);
  glGetMaterialiv(GL_BACK, GL_COLOR_INDEXES, iv);
  EXPECT_EQ(iv[0], 2);
  EXPECT_EQ(iv[1], 3);
  EXPECT_EQ(iv[2], 4);
  const float p[4] = {2.7f, -3.2f, 0.5f, 0};
  glLightfv(GL_LIGHT2, GL_POSITION, p);
  glGetLightiv(GL_LIGHT2, GL_POSITION, iv);
  EXPECT_EQ(iv[0], 2);  // truncated
  EXPECT_EQ(iv[1], -3);
  glLightf(GL_LIGHT2, GL_SPOT_CUTOFF, 45.7f);
  glGetLightiv(GL_LIGHT2, GL_SPOT_CUTOFF, iv);
  EXPECT_EQ(iv[0], 45);
  // A scalar form of a vector pname sets (v, 0, 0, 0), as the reference does.
  glLightf(GL_LIGHT3, GL_AMBIENT, 0.75f);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glGetLightfv(GL_LIGHT3, GL_AMBIENT, f);
  expect4(f, 0.75f, 0, 0, 0);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 5);
  glGetIntegerv(GL_LIGHT_MODEL_TWO_SIDE, iv);
  EXPECT_EQ(iv[0], 1);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
  glGetIntegerv(GL_LIGHT_MODEL_COLOR_CONTROL, iv);
  EXPECT_EQ(iv[0], GL_SEPARATE_SPECULAR_COLOR);
}

TEST_F(LightingGL, ColourMaterialTracksTheCurrentColour) {
  float f[4];
  glColor4f(0.1f, 0.2f, 0.3f, 0.4f);
  glColorMaterial(GL_FRONT, GL_EMISSION);
  glGetMaterialfv(GL_FRONT, GL_EMISSION, f);
  expect4(f, 0, 0, 0, 1);  // not yet enabled
  glEnable(GL_COLOR_MATERIAL);
  glGetMaterialfv(GL_FRONT, GL_EMISSION, f);
  expect4(f, 0.1f, 0.2f, 0.3f, 0.4f);
  glColor4f(0.6f, 0.7f, 0.8f, 0.9f);
  glGetMaterialfv(GL_FRONT, GL_EMISSION, f);
  expect4(f, 0.6f, 0.7f, 0.8f, 0.9f);
  glGetMaterialfv(GL_BACK, GL_EMISSION, f);
  expect4(f, 0, 0, 0, 1);  // the back is not tracked
  const float em[4] = {0, 0, 1, 1};
  glMaterialfv(GL_FRONT, GL_EMISSION, em);  // ignored while tracked
  glGetMaterialfv(GL_FRONT, GL_EMISSION, f);
  expect4(f, 0.6f, 0.7f, 0.8f, 0.9f);
  glColorMaterial(GL_FRONT, GL_SPECULAR);  // the new term takes the colour at once
  glGetMaterialfv(GL_FRONT, GL_SPECULAR, f);
  expect4(f, 0.6f, 0.7f, 0.8f, 0.9f);
  glDisable(GL_COLOR_MATERIAL);
  glColor4f(0, 1, 0, 1);
  glGetMaterialfv(GL_FRONT, GL_SPECULAR, f);
  expect4(f, 0.6f, 0.7f, 0.8f, 0.9f);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(LightingGL, EnablesAreQueries) {
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT7);
  glEnable(GL_COLOR_MATERIAL);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  EXPECT_TRUE(glIsEnabled(GL_LIGHTING));
  EXPECT_TRUE(glIsEnabled(GL_LIGHT7));
  EXPECT_FALSE(glIsEnabled(GL_LIGHT6));
  EXPECT_TRUE(glIsEnabled(GL_COLOR_MATERIAL));
  GLboolean b = GL_FALSE;
  glGetBooleanv(GL_LIGHT7, &b);
  EXPECT_TRUE(b);
  glDisable(GL_LIGHT7);
  EXPECT_FALSE(glIsEnabled(GL_LIGHT7));
}

// A lit quad facing the default LIGHT0 reads d_cm + a_cs·a_cm (rounded to 8 bits); the same
// quad wound clockwise shows its back colour with two-sided lighting, its front colour without.
class LightingDraw : public ::testing::TestWithParam<GLCompatProfile> {
 protected:
  gltest::Context ctx{16, 16};
  void SetUp() override {
    ASSERT_TRUE(ctx.ok());
    gl_compatSetProfile(GetParam());
    gltest::windowOrtho(16, 16);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
  }
  void quad(bool cw, float nz = 1) {
    glNormal3f(0, 0, nz);
    glBegin(GL_QUADS);
    if (cw) {
      glVertex2f(0, 0); glVertex2f(0, 16); glVertex2f(16, 16); glVertex2f(16, 0);
    } else {
      glVertex2f(0, 0); glVertex2f(16, 0); glVertex2f(16, 16); glVertex2f(0, 16);
    }
    glEnd();
  }
};

TEST_P(LightingDraw, LitQuadHasTheHandComputedColour) {
  const float d[4] = {0.5f, 0.25f, 1, 0.6f};
  glMaterialfv(GL_FRONT, GL_DIFFUSE, d);
  quad(false);
  const uint32_t px = ctx.read()[8 * 16 + 8];
  EXPECT_EQ(channel(px, 0), 138);  // 0.5 + 0.04 -> 137.7
  EXPECT_EQ(channel(px, 1), 74);   // 0.25 + 0.04 -> 73.95
  EXPECT_EQ(channel(px, 2), 255);  // 1.04 clamped
  EXPECT_EQ(channel(px, 3), 153);  // diffuse alpha 0.6
}

TEST_P(LightingDraw, TwoSidedLightingPicksTheColourOfTheFaceShown) {
  const float front[4] = {1, 0, 0, 1}, back[4] = {0, 0, 1, 1}, none[4] = {0, 0, 0, 1};
  glMaterialfv(GL_FRONT, GL_DIFFUSE, front);
  glMaterialfv(GL_BACK, GL_DIFFUSE, back);
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, none);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
  quad(true, -1);  // the back face's normal (negated) faces the light
  uint32_t px = ctx.read()[8 * 16 + 8];
  EXPECT_EQ(channel(px, 0), 0);
  EXPECT_EQ(channel(px, 2), 255);
  glFrontFace(GL_CW);  // now the same quad shows its front, lit from n = (0,0,-1): dark
  quad(true, -1);
  px = ctx.read()[8 * 16 + 8];
  EXPECT_EQ(channel(px, 0), 0);
  EXPECT_EQ(channel(px, 2), 0);
  glFrontFace(GL_CCW);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 0);  // one-sided: the front colour on the back too
  quad(true, 1);
  px = ctx.read()[8 * 16 + 8];
  EXPECT_EQ(channel(px, 0), 255);
  EXPECT_EQ(channel(px, 2), 0);
  EXPECT_TRUE(ctx.guardsIntact());
}

TEST_P(LightingDraw, ColourMaterialColoursEachVertex) {
  glEnable(GL_COLOR_MATERIAL);
  glNormal3f(0, 0, 1);
  glBegin(GL_TRIANGLES);
  glColor3f(0.5f, 0, 0);
  glVertex2f(0, 0);
  glVertex2f(32, 0);
  glVertex2f(0, 32);
  glEnd();
  const uint32_t px = ctx.read()[2 * 16 + 2];
  EXPECT_EQ(channel(px, 0), 153);  // 0.5·0.2 + 0.5 = 0.6
  EXPECT_EQ(channel(px, 1), 0);
}

// glMaterial between glBegin and glEnd applies from the next vertex on (the reference, probed).
TEST_P(LightingDraw, MaterialInsideBeginEndAppliesFromTheNextVertex) {
  const float red[4] = {1, 0, 0, 1}, blue[4] = {0, 0, 1, 0.5f};
  glNormal3f(0, 0, 1);
  glBegin(GL_TRIANGLES);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, red);
  glVertex2f(0, 0); glVertex2f(8, 0); glVertex2f(0, 16);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, blue);
  glMaterialf(GL_FRONT, GL_SHININESS, 5);  // a second call before any vertex: one snapshot
  glVertex2f(8, 0); glVertex2f(16, 0); glVertex2f(16, 16);
  glEnd();
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  const std::vector<uint32_t> px = ctx.read();
  EXPECT_EQ(channel(px[1 * 16 + 1], 0), 255);  // red + ambient 0.04
  EXPECT_EQ(channel(px[1 * 16 + 1], 2), 10);
  EXPECT_EQ(channel(px[1 * 16 + 14], 0), 10);
  EXPECT_EQ(channel(px[1 * 16 + 14], 2), 255);
  EXPECT_EQ(channel(px[1 * 16 + 14], 3), 128);  // the blue material's alpha 0.5
  float f[4];
  glGetMaterialfv(GL_FRONT, GL_DIFFUSE, f);  // the state keeps the last one
  expect4(f, 0, 0, 1, 0.5f);
}

TEST_P(LightingDraw, NonFiniteLightValuesDoNotCrash) {
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  const float v[4] = {nan, inf, -inf, nan};
  glLightfv(GL_LIGHT0, GL_POSITION, v);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, v);
  glMaterialfv(GL_FRONT, GL_SPECULAR, v);
  glEnable(GL_LIGHT1);
  const float p[4] = {0, 0, 0, 1};
  glLightfv(GL_LIGHT1, GL_POSITION, p);  // at the vertex: zero distance
  glLightf(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, 1);
  glLightf(GL_LIGHT1, GL_CONSTANT_ATTENUATION, 0);
  quad(false);
  EXPECT_TRUE(ctx.guardsIntact());
}

TEST_P(LightingDraw, CountersProveWhatRan) {
  glDisable(GL_LIGHTING);
  gl_compatResetStats();
  quad(false);
  GLCompatStats s = gltest::stats();
  EXPECT_EQ(s.litVertices, 0u);  // lighting off costs nothing
  EXPECT_EQ(s.lightTerms, 0u);
  EXPECT_EQ(s.eyeNormalVertices, 0u);
  EXPECT_EQ(s.eyePositionVertices, 0u);

  glEnable(GL_LIGHTING);  // one directional light, no specular exponent: the cheap path
  gl_compatResetStats();
  quad(false);
  s = gltest::stats();
  EXPECT_EQ(s.litVertices, 4u);
  EXPECT_EQ(s.litFastVertices, 4u);
  EXPECT_EQ(s.lightTerms, 4u);
  EXPECT_EQ(s.eyePositionVertices, 0u);

  for (int i = 0; i < 8; ++i) {  // eight spot lights, two-sided: the general path
    glEnable(GL_LIGHT0 + i);
    const float p[4] = {float(i), 1, 5, 1};
    glLightfv(GL_LIGHT0 + i, GL_POSITION, p);
    glLightf(GL_LIGHT0 + i, GL_SPOT_CUTOFF, 60);
  }
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
  gl_compatResetStats();
  quad(false);
  s = gltest::stats();
  EXPECT_EQ(s.litVertices, 4u);
  EXPECT_EQ(s.litFastVertices, 0u);
  EXPECT_EQ(s.lightTerms, 4u * 8u * 2u);
  EXPECT_EQ(s.eyePositionVertices, 4u);
}

INSTANTIATE_TEST_SUITE_P(Profiles, LightingDraw, gltest::kProfiles, gltest::profileName);

}  // namespace

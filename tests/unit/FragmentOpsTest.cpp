// tests/unit/FragmentOpsTest.cpp — the per-fragment stages after texturing (GL 1.5 §3.9–4.1.10):
// colour sum, fog, alpha test, stencil, blending, logic op. Errors and queries of their setters,
// pixel values of each stage on tiny framebuffers in both profiles (the llvmpipe profile's blend
// is the reference's unorm8 arithmetic, SPEC_NOTES 0), the spec's order (alpha-killed fragments
// write no depth or stencil; stencil without a stencil buffer passes and writes nothing), the
// attribute groups, and counters proving a disabled stage costs nothing (no key bit, the
// specialised and fused cores still chosen).
#define GL_GLEXT_PROTOTYPES 1  // GL 1.4 entry points (glext.h)
#include <gtest/gtest.h>

#include <cmath>

#include "GLTestUtil.h"
#include "state/Context.h"

namespace {

using gltest::Context;
using gltest::rgba;

#define EXPECT_GL_ERROR(e) EXPECT_EQ(glGetError(), GLenum(e)) << "after line " << __LINE__

constexpr int W = 8, H = 8;

GLint geti(GLenum pname) {
  GLint v = -7;
  glGetIntegerv(pname, &v);
  return v;
}
float getf(GLenum pname) {
  GLfloat v[4] = {-7, -7, -7, -7};
  glGetFloatv(pname, v);
  return v[0];
}

void fullQuad(float z = 0) {
  glBegin(GL_QUADS);
  glVertex3f(0, 0, z);
  glVertex3f(float(W), 0, z);
  glVertex3f(float(W), float(H), z);
  glVertex3f(0, float(H), z);
  glEnd();
}

const gl_compat::RasterKey& key() { return gl_compat::Context::current()->rasterState.key; }
const gl_compat::LocalStats& totals() { return gl_compat::Context::current()->rasterState.totals; }

// Every test context rasterizes on one thread (RasterState::totals counts only then).
struct OneThread : gltest::ScopedEnv {
  OneThread() : ScopedEnv("GL_COMPAT_THREADS", "1") {}
};

class FragmentOps : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(ctx.ok());
    gltest::windowOrtho(W, H);
  }
  OneThread one;
  Context ctx{W, H};
};

class FragmentOpsLlvmpipe : public FragmentOps {
 protected:
  gltest::ScopedEnv prof{"GL_COMPAT_PROFILE", "llvmpipe"};
  Context lp{W, H};
  void SetUp() override {
    ASSERT_TRUE(lp.ok());
    lp.makeCurrent();
    gltest::windowOrtho(W, H);
  }
};

uint32_t centre(const Context& c) { return c.read()[size_t(H / 2) * W + W / 2]; }

// --- errors and state ---

TEST_F(FragmentOps, BadEnumsChangeNothing) {
  glAlphaFunc(GL_LESS, 0.25f);
  glAlphaFunc(GL_ONE, 0.5f);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  EXPECT_EQ(geti(GL_ALPHA_TEST_FUNC), GL_LESS);
  EXPECT_FLOAT_EQ(getf(GL_ALPHA_TEST_REF), 0.25f);
  glStencilFunc(GL_KEEP, 1, 1);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glStencilOp(GL_KEEP, GL_KEEP, GL_LESS);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  EXPECT_EQ(geti(GL_STENCIL_PASS_DEPTH_PASS), GL_KEEP);
  glBlendFunc(GL_ONE, GL_LESS);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glBlendFunc(GL_ONE, GL_SRC_ALPHA_SATURATE);  // accepted as a destination, as the reference does
  EXPECT_GL_ERROR(GL_NO_ERROR);
  glBlendFunc(GL_ONE, GL_ZERO);
  glBlendFuncSeparate(GL_ONE, GL_ONE, GL_ONE, GL_NEVER);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  EXPECT_EQ(geti(GL_BLEND_DST_RGB), GL_ZERO);
  glBlendEquation(GL_ONE);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  EXPECT_EQ(geti(GL_BLEND_EQUATION), GL_FUNC_ADD);
  glLogicOp(GL_SET + 1);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  EXPECT_EQ(geti(GL_LOGIC_OP_MODE), GL_COPY);
  glFogi(GL_FOG_MODE, GL_NEAREST);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glFogf(GL_FOG_DENSITY, -0.5f);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  glFogi(GL_FOG_COLOR, 1);  // a vector parameter through the scalar form
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glFogi(GL_FOG_COORD_SRC, GL_FOG);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  EXPECT_EQ(geti(GL_FOG_MODE), GL_EXP);
  EXPECT_FLOAT_EQ(getf(GL_FOG_DENSITY), 1.0f);
  EXPECT_EQ(geti(GL_FOG_COORD_SRC), GL_FRAGMENT_DEPTH);
}

TEST_F(FragmentOps, SettersInsideBeginEndAreInvalidOperation) {
  glBegin(GL_TRIANGLES);
  glAlphaFunc(GL_LESS, 0.5f);
  glEnd();
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
  glBegin(GL_TRIANGLES);
  glBlendFunc(GL_ONE, GL_ONE);
  glEnd();
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
  glBegin(GL_TRIANGLES);
  glFogf(GL_FOG_START, 3);
  glEnd();
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
  glBegin(GL_TRIANGLES);
  glStencilOp(GL_ZERO, GL_ZERO, GL_ZERO);
  glSecondaryColor3f(0.5f, 0.25f, 1);  // current values are allowed
  glFogCoordf(2);
  glEnd();
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
  EXPECT_EQ(geti(GL_ALPHA_TEST_FUNC), GL_ALWAYS);
  EXPECT_EQ(geti(GL_BLEND_SRC), GL_ONE);
  EXPECT_FLOAT_EQ(getf(GL_FOG_START), 0.0f);
  EXPECT_EQ(geti(GL_STENCIL_FAIL), GL_KEEP);
  GLfloat sc[4];
  glGetFloatv(GL_CURRENT_SECONDARY_COLOR, sc);
  EXPECT_FLOAT_EQ(sc[1], 0.25f);
  EXPECT_FLOAT_EQ(sc[3], 1.0f);
  EXPECT_FLOAT_EQ(getf(GL_CURRENT_FOG_COORD), 2.0f);
}

TEST_F(FragmentOps, QueriesAndEnables) {
  const GLenum caps[] = {GL_FOG, GL_ALPHA_TEST, GL_STENCIL_TEST, GL_BLEND, GL_COLOR_LOGIC_OP, GL_COLOR_SUM};
  for (GLenum c : caps) {
    EXPECT_FALSE(glIsEnabled(c)) << c;
    glEnable(c);
    EXPECT_TRUE(glIsEnabled(c)) << c;
    GLboolean b = GL_FALSE;
    glGetBooleanv(c, &b);
    EXPECT_TRUE(b) << c;
  }
  EXPECT_GL_ERROR(GL_NO_ERROR);
  glBlendFuncSeparate(GL_SRC_COLOR, GL_DST_COLOR, GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_COLOR);
  EXPECT_EQ(geti(GL_BLEND_SRC), GL_SRC_COLOR);
  EXPECT_EQ(geti(GL_BLEND_SRC_RGB), GL_SRC_COLOR);
  EXPECT_EQ(geti(GL_BLEND_DST), GL_DST_COLOR);
  EXPECT_EQ(geti(GL_BLEND_SRC_ALPHA), GL_CONSTANT_ALPHA);
  EXPECT_EQ(geti(GL_BLEND_DST_ALPHA), GL_ONE_MINUS_CONSTANT_COLOR);
  glBlendColor(2, 0.5f, -1, 0.25f);
  GLfloat bc[4];
  glGetFloatv(GL_BLEND_COLOR, bc);
  EXPECT_FLOAT_EQ(bc[0], 1.0f);
  EXPECT_FLOAT_EQ(bc[2], 0.0f);
  glStencilFunc(GL_GEQUAL, 300, 0x3F);
  EXPECT_EQ(geti(GL_STENCIL_REF), 255);  // clamped to 2^8 - 1 in the query
  EXPECT_EQ(geti(GL_STENCIL_VALUE_MASK), 0x3F);
  EXPECT_EQ(geti(GL_STENCIL_WRITEMASK), 255);  // the reference's initial 0xff
  glStencilOp(GL_INCR_WRAP, GL_DECR_WRAP, GL_INVERT);
  EXPECT_EQ(geti(GL_STENCIL_FAIL), GL_INCR_WRAP);
  EXPECT_EQ(geti(GL_STENCIL_PASS_DEPTH_FAIL), GL_DECR_WRAP);
  const GLfloat fc[4] = {0.25f, 2.0f, -1.0f, 0.5f};
  glFogfv(GL_FOG_COLOR, fc);
  GLfloat got[4];
  glGetFloatv(GL_FOG_COLOR, got);
  EXPECT_FLOAT_EQ(got[0], 0.25f);
  EXPECT_FLOAT_EQ(got[1], 1.0f);
  EXPECT_FLOAT_EQ(got[2], 0.0f);
  glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD);
  EXPECT_EQ(geti(GL_FOG_COORD_SRC), GL_FOG_COORD);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// --- disabled stages cost nothing ---

TEST_F(FragmentOps, IdentityOrDisabledStagesSetNoKeyBit) {
  glEnable(GL_BLEND);  // ONE, ZERO, FUNC_ADD: the identity
  glEnable(GL_COLOR_LOGIC_OP);  // COPY
  glEnable(GL_ALPHA_TEST);  // ALWAYS
  glEnable(GL_COLOR_SUM);
  glDisable(GL_COLOR_SUM);
  glColor3f(0.5f, 0.5f, 0.5f);
  gl_compatResetStats();
  fullQuad();
  const GLCompatStats s = gltest::stats();
  EXPECT_EQ(key().fragOps, 0);
  EXPECT_EQ(s.genericPathDraws, 0u);
  EXPECT_EQ(totals().blendedFragments, 0u);
  EXPECT_EQ(totals().alphaTestedQuads, 0u);
  glDisable(GL_COLOR_LOGIC_OP);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  gl_compatResetStats();
  fullQuad();
  EXPECT_EQ(gltest::stats().genericPathDraws, 1u);  // draws the held-back quad first
  EXPECT_EQ(key().fragOps, gl_compat::FragOp::kBlend);
  EXPECT_EQ(totals().blendedFragments, uint64_t(W * H));
}

// A textured quad with every new stage off still takes the specialised core.
TEST_F(FragmentOps, TexturedDrawKeepsSpecialisedCore) {
  const uint8_t tex[4 * 4 * 4] = {255, 0, 0, 255};
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glEnable(GL_TEXTURE_2D);
  glEnable(GL_STENCIL_TEST);
  glDisable(GL_STENCIL_TEST);
  glFogf(GL_FOG_START, 2);  // fog state without GL_FOG
  gl_compatResetStats();
  glBegin(GL_QUADS);
  glTexCoord2f(0, 0); glVertex2f(0, 0);
  glTexCoord2f(1, 0); glVertex2f(W, 0);
  glTexCoord2f(1, 1); glVertex2f(W, H);
  glTexCoord2f(0, 1); glVertex2f(0, H);
  glEnd();
  EXPECT_EQ(gltest::stats().genericPathDraws, 0u);
  EXPECT_EQ(key().fragOps, 0);
  EXPECT_EQ(totals().foggedQuads, 0u);
}

// --- pixels ---

TEST_F(FragmentOps, BlendExactProfileIsFloatRoundedHalfEven) {
  glClearColor(0.2f, 0.4f, 0.6f, 1.0f);  // 51, 102, 153, 255
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glColor4f(1.0f, 0.0f, 0.5f, 0.3f);
  fullQuad();
  const uint32_t px = centre(ctx);
  auto expect = [](float s, float a, uint8_t d) {
    return uint8_t(std::nearbyint((s * a + (d / 255.0f) * (1.0f - a)) * 255.0f));
  };
  EXPECT_EQ(gltest::channel(px, 0), expect(1.0f, 0.3f, 51));
  EXPECT_EQ(gltest::channel(px, 1), expect(0.0f, 0.3f, 102));
  EXPECT_EQ(gltest::channel(px, 2), expect(0.5f, 0.3f, 153));
}

TEST_F(FragmentOpsLlvmpipe, BlendIsTheReferenceUnorm8Arithmetic) {
  auto mn = [](unsigned a, unsigned b) { const unsigned ab = a * b; return (ab + (ab >> 8) + 128) >> 8; };
  glClearColor(0.2f, 0.4f, 0.6f, 1.0f);  // 51, 102, 153, 255
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glColor4f(1.0f, 0.0f, 0.5f, 0.3f);  // unorm8 255, 0, 128, 76 (round half even of v*255)
  fullQuad();
  const uint32_t px = centre(lp);
  EXPECT_EQ(gltest::channel(px, 0), mn(255, 76) + mn(51, 179));
  EXPECT_EQ(gltest::channel(px, 1), mn(0, 76) + mn(102, 179));
  EXPECT_EQ(gltest::channel(px, 2), mn(128, 76) + mn(153, 179));
  // Equations: REVERSE_SUBTRACT saturates at 0, MAX ignores the factors.
  glClear(GL_COLOR_BUFFER_BIT);
  glBlendFunc(GL_ONE, GL_ONE);
  glBlendEquation(GL_FUNC_REVERSE_SUBTRACT);
  fullQuad();
  EXPECT_EQ(centre(lp), rgba(0, 102, 25, 179));
  glClear(GL_COLOR_BUFFER_BIT);
  glBlendEquation(GL_MAX);
  glBlendFunc(GL_ZERO, GL_ZERO);
  fullQuad();
  EXPECT_EQ(centre(lp), rgba(255, 102, 153, 255));
}

TEST_F(FragmentOps, AlphaTestEachFunction) {
  const GLenum funcs[8] = {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
  // alpha 0.5 against references 0.25, 0.5, 0.75: expected passes per function.
  const bool expected[8][3] = {{0, 0, 0}, {0, 0, 1}, {0, 1, 0}, {0, 1, 1}, {1, 0, 0}, {1, 0, 1}, {1, 1, 0}, {1, 1, 1}};
  const float refs[3] = {0.25f, 0.5f, 0.75f};
  glEnable(GL_ALPHA_TEST);
  for (int f = 0; f < 8; ++f)
    for (int r = 0; r < 3; ++r) {
      glClearColor(0, 0, 0, 0);
      glClear(GL_COLOR_BUFFER_BIT);
      glAlphaFunc(funcs[f], refs[r]);
      glColor4f(1, 1, 1, 0.5f);
      fullQuad();
      EXPECT_EQ(centre(ctx) != 0u, expected[f][r]) << "func " << f << " ref " << refs[r];
    }
}

// The alpha test runs before the depth and stencil tests: a killed fragment writes neither.
TEST_F(FragmentOps, AlphaKilledFragmentsWriteNoDepthOrStencil) {
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_ALWAYS, 5, 0xff);
  glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE);
  glEnable(GL_ALPHA_TEST);
  glAlphaFunc(GL_GREATER, 0.5f);
  glColor4f(1, 0, 0, 0.25f);
  fullQuad(0.5f);  // killed
  GLuint depth = 0;
  GLubyte stencil = 9;
  glReadPixels(W / 2, H / 2, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &depth);
  glReadPixels(W / 2, H / 2, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &stencil);
  EXPECT_EQ(depth, 0xffffffffu);
  EXPECT_EQ(stencil, 0);
  glColor4f(0, 1, 0, 1);
  fullQuad(0.5f);  // passes: depth and stencil written
  glReadPixels(W / 2, H / 2, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &depth);
  glReadPixels(W / 2, H / 2, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &stencil);
  EXPECT_LT(depth, 0xffffffffu);
  EXPECT_EQ(stencil, 5);
}

TEST_F(FragmentOps, StencilWrapOpsAndWriteMask) {
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_ALWAYS, 0, 0xff);
  glStencilOp(GL_KEEP, GL_KEEP, GL_DECR_WRAP);
  fullQuad();  // 0 -> 255
  GLubyte s = 0;
  glReadPixels(1, 1, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &s);
  EXPECT_EQ(s, 255);
  glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
  fullQuad();  // saturates
  glReadPixels(1, 1, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &s);
  EXPECT_EQ(s, 255);
  glStencilOp(GL_KEEP, GL_KEEP, GL_INCR_WRAP);
  fullQuad();  // 255 -> 0
  glReadPixels(1, 1, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &s);
  EXPECT_EQ(s, 0);
  glStencilMask(0x0F);
  glStencilFunc(GL_ALWAYS, 0xAB, 0xff);
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  fullQuad();
  glReadPixels(1, 1, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &s);
  EXPECT_EQ(s, 0x0B);
  // The test: EQUAL 0x0B passes, the colour is written only there.
  glStencilMask(0xff);
  glStencilFunc(GL_EQUAL, 0x0B, 0xff);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  glColor3f(0, 1, 0);
  fullQuad();
  EXPECT_EQ(centre(ctx), rgba(0, 255, 0));
  glStencilFunc(GL_NOTEQUAL, 0x0B, 0xff);
  glColor3f(1, 0, 0);
  fullQuad();
  EXPECT_EQ(centre(ctx), rgba(0, 255, 0));
}

// No stencil buffer: the test always passes and nothing is written (§4.1.5).
TEST(FragmentOpsNoStencil, TestPassesNothingWritten) {
  OneThread one;
  Context c(W, H, 24, 0);
  ASSERT_TRUE(c.ok());
  gltest::windowOrtho(W, H);
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_NEVER, 1, 0xff);
  glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE);
  glColor3f(0, 0, 1);
  fullQuad();
  EXPECT_EQ(centre(c), rgba(0, 0, 255));
  EXPECT_EQ(key().fragOps & gl_compat::FragOp::kStencil, 0);
  EXPECT_EQ(geti(GL_STENCIL_REF), 0);
  EXPECT_TRUE(c.guardsIntact());
}

TEST_F(FragmentOps, LinearFogFromFogCoordinate) {
  glEnable(GL_FOG);
  glFogi(GL_FOG_MODE, GL_LINEAR);
  glFogf(GL_FOG_START, 0);
  glFogf(GL_FOG_END, 4);
  glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD);
  const float fc[4] = {0, 0, 1, 1};
  glFogfv(GL_FOG_COLOR, fc);
  glFogCoordf(1);  // f = 0.75
  glColor4f(1, 0, 0, 0.5f);
  gl_compatResetStats();
  fullQuad();
  EXPECT_EQ(centre(ctx), rgba(uint8_t(std::nearbyint(0.75f * 255.0f)), 0, uint8_t(std::nearbyint(0.25f * 255.0f)), 128));
  EXPECT_GT(totals().foggedQuads, 0u);
  // EXP from |z_eye|: z = 0 in eye space under the ortho projection gives f = 1.
  glFogi(GL_FOG_COORD_SRC, GL_FRAGMENT_DEPTH);
  glFogi(GL_FOG_MODE, GL_EXP);
  fullQuad();
  EXPECT_EQ(centre(ctx), rgba(255, 0, 0, 128));
}

TEST_F(FragmentOps, ColorSumAddsSecondaryRgbOnly) {
  glEnable(GL_COLOR_SUM);
  glColor4f(0.25f, 0.5f, 0.0f, 0.5f);
  glSecondaryColor3f(0.5f, 0.75f, 0.25f);
  fullQuad();
  EXPECT_EQ(centre(ctx), rgba(191, 255, 64, 128));
  glDisable(GL_COLOR_SUM);
  fullQuad();
  EXPECT_EQ(centre(ctx), rgba(64, 128, 0, 128));
}

TEST_F(FragmentOps, LogicOpReplacesBlending) {
  glClearColor(0.2f, 0.4f, 0.6f, 1.0f);  // 51, 102, 153, 255
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE);
  glEnable(GL_COLOR_LOGIC_OP);
  glLogicOp(GL_XOR);
  glColor4f(1, 1, 0, 0);
  fullQuad();
  EXPECT_EQ(centre(ctx), rgba(51 ^ 255, 102 ^ 255, 153, 255));
  EXPECT_EQ(key().fragOps & gl_compat::FragOp::kBlend, 0);
}

TEST_F(FragmentOps, AttribGroupsRestoreTheNewState) {
  glPushAttrib(GL_FOG_BIT | GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glEnable(GL_FOG);
  glFogi(GL_FOG_MODE, GL_LINEAR);
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE);
  glBlendEquation(GL_MIN);
  glEnable(GL_ALPHA_TEST);
  glAlphaFunc(GL_LESS, 0.5f);
  glLogicOp(GL_XOR);
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_EQUAL, 3, 7);
  glStencilOp(GL_ZERO, GL_INVERT, GL_INCR);
  glStencilMask(5);
  glPopAttrib();
  EXPECT_FALSE(glIsEnabled(GL_FOG));
  EXPECT_EQ(geti(GL_FOG_MODE), GL_EXP);
  EXPECT_FALSE(glIsEnabled(GL_BLEND));
  EXPECT_EQ(geti(GL_BLEND_DST), GL_ZERO);
  EXPECT_EQ(geti(GL_BLEND_EQUATION), GL_FUNC_ADD);
  EXPECT_FALSE(glIsEnabled(GL_ALPHA_TEST));
  EXPECT_EQ(geti(GL_ALPHA_TEST_FUNC), GL_ALWAYS);
  EXPECT_EQ(geti(GL_LOGIC_OP_MODE), GL_COPY);
  EXPECT_FALSE(glIsEnabled(GL_STENCIL_TEST));
  EXPECT_EQ(geti(GL_STENCIL_FUNC), GL_ALWAYS);
  EXPECT_EQ(geti(GL_STENCIL_PASS_DEPTH_PASS), GL_KEEP);
  EXPECT_EQ(geti(GL_STENCIL_WRITEMASK), 255);
  // CURRENT_BIT: the secondary colour and fog coordinate; ENABLE_BIT: COLOR_SUM.
  glPushAttrib(GL_CURRENT_BIT | GL_ENABLE_BIT);
  glSecondaryColor3f(1, 1, 1);
  glFogCoordf(9);
  glEnable(GL_COLOR_SUM);
  glPopAttrib();
  GLfloat sc[4];
  glGetFloatv(GL_CURRENT_SECONDARY_COLOR, sc);
  EXPECT_FLOAT_EQ(sc[0], 0.0f);
  EXPECT_FLOAT_EQ(getf(GL_CURRENT_FOG_COORD), 0.0f);
  EXPECT_FALSE(glIsEnabled(GL_COLOR_SUM));
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

}  // namespace

// --- polygon stipple (§3.5.2) ---

// One set bit per 32x32 tile at column 3, row 5 (bottom first): a filled quad over a 8x8 window
// keeps only window pixel (3, 5); fragments it removes are never counted or depth-tested; a
// line over the same pixels is not stippled; with the stipple off the key has no bit.
void stippleOnePixel(const Context& c) {
  GLubyte pat[128] = {};
  pat[5 * 4] = 0x10;  // row 5, byte 0, bit 0x10 = column 3 (MSB first)
  glPolygonStipple(pat);
  glEnable(GL_POLYGON_STIPPLE);
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT);
  glColor3f(1, 1, 1);
  gl_compatResetStats();
  fullQuad();
  glFinish();
  const std::vector<uint32_t> px = c.read();
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x)
      EXPECT_EQ(px[size_t(y) * W + x], x == 3 && y == 5 ? rgba(255, 255, 255) : 0u) << x << "," << y;
  EXPECT_EQ(totals().fragments, 1u);
  EXPECT_EQ(gltest::stats().genericPathDraws, 1u);
  glClear(GL_COLOR_BUFFER_BIT);
  glBegin(GL_LINES);  // not a polygon: drawn whole
  glVertex2f(0, 2.5f);
  glVertex2f(float(W), 2.5f);
  glEnd();
  glFinish();
  int lit = 0;
  for (uint32_t p : c.read()) lit += p != 0;
  EXPECT_EQ(lit, W);
  glDisable(GL_POLYGON_STIPPLE);
  fullQuad();
  glFinish();
  EXPECT_FALSE(gl_compat::Context::current()->rasterState.polygonStipple);
}
TEST_F(FragmentOps, PolygonStippleKeepsOnlySetBitsOfFilledPolygons) { stippleOnePixel(ctx); }
TEST_F(FragmentOpsLlvmpipe, PolygonStippleKeepsOnlySetBitsOfFilledPolygons) { stippleOnePixel(lp); }

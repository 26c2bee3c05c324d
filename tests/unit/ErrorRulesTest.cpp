// tests/unit/ErrorRulesTest.cpp — proves the error rules of GL 1.5 §2.5 for every implemented
// entry point: the spec's error for invalid enums, invalid values and commands issued between
// glBegin and glEnd; stack overflow/underflow at Mesa's depths (modelview 32, projection 32,
// texture 10); the first error sticks until glGetError; a failing call changes nothing (state
// read back with glGet before and after); calls without a current context do nothing and
// don't crash. Also the OSMesa and stub rules: OSMesaMakeCurrent with a bad type or size
// fails, a not-yet-implemented GL function records GL_INVALID_OPERATION, colour-index calls
// record nothing (Debian's OSMesa, SPEC_NOTES 0). The GL expectations were also run against
// Debian's OSMesa (Mesa 22.3.6): they hold there, except where a 4.5 context legitimately
// differs (GL_LINES_ADJACENCY is a mode there) and for gl_compat's own stats and proc lookup.
#include <gtest/gtest.h>

#include <array>
#include <climits>
#include <functional>
#include <string>

#include "GLTestUtil.h"

namespace {

using gltest::Context;

#define EXPECT_GL_ERROR(e) EXPECT_EQ(glGetError(), GLenum(e)) << "after line " << __LINE__
#define EXPECT_NO_GL_ERROR() EXPECT_GL_ERROR(GL_NO_ERROR)

std::array<GLint, 4> geti(GLenum pname) {
  std::array<GLint, 4> v{-7, -7, -7, -7};
  glGetIntegerv(pname, v.data());
  return v;
}
std::array<GLfloat, 16> getf(GLenum pname) {
  std::array<GLfloat, 16> v;
  v.fill(-7.0f);
  glGetFloatv(pname, v.data());
  return v;
}

class ErrorRules : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(ctx.ok());
    ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  }
  // Runs `call`, expects `error`, and expects the state read by `probe` not to have changed.
  template <class Probe>
  void expectRejected(const char* what, GLenum error, const std::function<void()>& call, Probe probe) {
    const auto before = probe();
    call();
    EXPECT_EQ(glGetError(), error) << what;
    EXPECT_EQ(probe(), before) << what << " changed state";
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR)) << what << ": the error flag was not reset";
  }
  Context ctx{32, 32};
};

TEST_F(ErrorRules, NoErrorAtStart) {
  EXPECT_NO_GL_ERROR();
  Context other(8, 8);
  ASSERT_TRUE(other.ok());
  EXPECT_NO_GL_ERROR();
}

// --- GL_INVALID_ENUM -----------------------------------------------------------------------

TEST_F(ErrorRules, InvalidEnumsOfStateSetters) {
  glMatrixMode(GL_PROJECTION);
  expectRejected("glMatrixMode(bogus)", GL_INVALID_ENUM, [] { glMatrixMode(0x1234); },
                 [] { return geti(GL_MATRIX_MODE); });
  expectRejected("glMatrixMode(GL_COLOR)", GL_INVALID_ENUM, [] { glMatrixMode(GL_COLOR); },
                 [] { return geti(GL_MATRIX_MODE); });
  EXPECT_EQ(geti(GL_MATRIX_MODE)[0], GL_PROJECTION);

  glDepthFunc(GL_LEQUAL);
  expectRejected("glDepthFunc(NEVER-1)", GL_INVALID_ENUM, [] { glDepthFunc(GL_NEVER - 1); },
                 [] { return geti(GL_DEPTH_FUNC); });
  expectRejected("glDepthFunc(ALWAYS+1)", GL_INVALID_ENUM, [] { glDepthFunc(GL_ALWAYS + 1); },
                 [] { return geti(GL_DEPTH_FUNC); });
  EXPECT_EQ(geti(GL_DEPTH_FUNC)[0], GL_LEQUAL);

  glCullFace(GL_FRONT);
  expectRejected("glCullFace(GL_LEFT)", GL_INVALID_ENUM, [] { glCullFace(GL_LEFT); },
                 [] { return geti(GL_CULL_FACE_MODE); });
  expectRejected("glCullFace(GL_CCW)", GL_INVALID_ENUM, [] { glCullFace(GL_CCW); },
                 [] { return geti(GL_CULL_FACE_MODE); });
  EXPECT_EQ(geti(GL_CULL_FACE_MODE)[0], GL_FRONT);

  glFrontFace(GL_CW);
  expectRejected("glFrontFace(GL_FRONT)", GL_INVALID_ENUM, [] { glFrontFace(GL_FRONT); },
                 [] { return geti(GL_FRONT_FACE); });
  EXPECT_EQ(geti(GL_FRONT_FACE)[0], GL_CW);

  glPolygonMode(GL_FRONT, GL_LINE);
  expectRejected("glPolygonMode(bad face)", GL_INVALID_ENUM, [] { glPolygonMode(GL_LEFT, GL_POINT); },
                 [] { return geti(GL_POLYGON_MODE); });
  expectRejected("glPolygonMode(bad mode)", GL_INVALID_ENUM, [] { glPolygonMode(GL_FRONT_AND_BACK, GL_FRONT); },
                 [] { return geti(GL_POLYGON_MODE); });
  EXPECT_EQ(geti(GL_POLYGON_MODE)[0], GL_LINE);
  EXPECT_EQ(geti(GL_POLYGON_MODE)[1], GL_FILL);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);

  glShadeModel(GL_FLAT);
  expectRejected("glShadeModel(GL_LINE)", GL_INVALID_ENUM, [] { glShadeModel(GL_LINE); },
                 [] { return geti(GL_SHADE_MODEL); });
  EXPECT_EQ(geti(GL_SHADE_MODEL)[0], GL_FLAT);

  glHint(GL_FOG_HINT, GL_NICEST);
  expectRejected("glHint(bad target)", GL_INVALID_ENUM, [] { glHint(0x1234, GL_FASTEST); },
                 [] { return std::array<GLint, 2>{geti(GL_FOG_HINT)[0], geti(GL_PERSPECTIVE_CORRECTION_HINT)[0]}; });
  expectRejected("glHint(bad mode)", GL_INVALID_ENUM, [] { glHint(GL_FOG_HINT, 0x1234); },
                 [] { return geti(GL_FOG_HINT); });
  EXPECT_EQ(geti(GL_FOG_HINT)[0], GL_NICEST);
}

TEST_F(ErrorRules, InvalidEnumsOfEnableAndQueries) {
  expectRejected("glEnable(bogus)", GL_INVALID_ENUM, [] { glEnable(0x1234); },
                 [] { return std::array<GLint, 3>{geti(GL_DEPTH_TEST)[0], geti(GL_CULL_FACE)[0], geti(GL_SCISSOR_TEST)[0]}; });
  expectRejected("glDisable(bogus)", GL_INVALID_ENUM, [] { glDisable(0x1234); }, [] { return geti(GL_DITHER); });
  EXPECT_EQ(glIsEnabled(0x1234), GL_FALSE);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);

  // A failing query writes nothing.
  GLint iv[4] = {11, 12, 13, 14};
  glGetIntegerv(0x1234, iv);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  EXPECT_EQ(iv[0], 11);
  GLfloat fv[2] = {3.5f, 4.5f};
  glGetFloatv(0x1234, fv);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  EXPECT_EQ(fv[0], 3.5f);
  GLdouble dv[1] = {9.25};
  glGetDoublev(0x1234, dv);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  EXPECT_EQ(dv[0], 9.25);
  GLboolean bv[1] = {7};
  glGetBooleanv(0x1234, bv);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  EXPECT_EQ(bv[0], 7);

  EXPECT_EQ(glGetString(0x1234), nullptr);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  EXPECT_NE(glGetString(GL_VERSION), nullptr);
  EXPECT_NO_GL_ERROR();
}

TEST_F(ErrorRules, InvalidEnumsOfClipPlanesAndBuffers) {
  const GLint maxPlanes = geti(GL_MAX_CLIP_PLANES)[0];
  EXPECT_GE(maxPlanes, 6);
  const GLdouble eq[4] = {1, 2, 3, 4};
  const GLenum past = GLenum(GL_CLIP_PLANE0 + maxPlanes);
  glClipPlane(GLenum(GL_CLIP_PLANE0 + maxPlanes - 1), eq);  // the last one exists
  EXPECT_NO_GL_ERROR();
  glClipPlane(past, eq);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glEnable(past);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  EXPECT_EQ(glIsEnabled(past), GL_FALSE);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  GLdouble back[4] = {7, 7, 7, 7};
  glGetClipPlane(past, back);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  EXPECT_EQ(back[0], 7.0);
  glGetClipPlane(GLenum(GL_CLIP_PLANE0 + maxPlanes - 1), back);
  EXPECT_EQ(back[3], 4.0);  // identity modelview: stored as given

  // An existing buffer name that this single-buffered, aux-less context lacks is an
  // operation error; a name that is no buffer at all is an enum error (§4.2.1).
  expectRejected("glDrawBuffer(GL_AUX0)", GL_INVALID_OPERATION, [] { glDrawBuffer(GL_AUX0); },
                 [] { return geti(GL_DRAW_BUFFER); });
  expectRejected("glDrawBuffer(bogus)", GL_INVALID_ENUM, [] { glDrawBuffer(0x1234); },
                 [] { return geti(GL_DRAW_BUFFER); });
  expectRejected("glReadBuffer(bogus)", GL_INVALID_ENUM, [] { glReadBuffer(0x1234); },
                 [] { return geti(GL_READ_BUFFER); });
}

TEST_F(ErrorRules, SingleBufferedDefaultsToTheFrontBuffer) {
  // GL 1.5 §4.2.1 / §4.3.3: DRAW_BUFFER and READ_BUFFER start as BACK only if there is a back
  // buffer. OSMesa contexts are single-buffered (GL_DOUBLEBUFFER false), and Mesa reports FRONT.
  GLboolean db = GL_TRUE;
  glGetBooleanv(GL_DOUBLEBUFFER, &db);
  EXPECT_EQ(db, GL_FALSE);
  EXPECT_EQ(geti(GL_DRAW_BUFFER)[0], GL_FRONT);
  EXPECT_EQ(geti(GL_READ_BUFFER)[0], GL_FRONT);
  // BACK is accepted anyway and reads back as set, as on Mesa (SPEC_NOTES 0).
  glDrawBuffer(GL_BACK);
  glReadBuffer(GL_BACK);
  EXPECT_NO_GL_ERROR();
  EXPECT_EQ(geti(GL_DRAW_BUFFER)[0], GL_BACK);
  EXPECT_EQ(geti(GL_READ_BUFFER)[0], GL_BACK);
}

TEST_F(ErrorRules, InvalidEnumsOfReadPixels) {
  std::vector<uint8_t> out(32 * 32 * 4, 0x5A);
  glReadPixels(0, 0, 4, 4, 0x1234, GL_UNSIGNED_BYTE, out.data());
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glReadPixels(0, 0, 4, 4, GL_RGBA, GL_RGBA, out.data());  // a format is not a type
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glReadPixels(0, 0, 4, 4, GL_RGBA, 0x1234, out.data());
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  for (uint8_t b : out) ASSERT_EQ(b, 0x5A) << "a failing glReadPixels wrote";
}

TEST_F(ErrorRules, InvalidBeginModeIsAnEnumErrorAndDoesNotBegin) {
  // GL 1.x modes end at GL_POLYGON. (GL_POLYGON + 1 is GL_LINES_ADJACENCY, which the
  // reference's 4.5 context accepts; a 1.x context must not.)
  for (GLenum mode : {GLenum(0x1234), GLenum(GL_POLYGON + 1)}) {
    gltest::windowOrtho(32, 32);
    glBegin(mode);
    EXPECT_GL_ERROR(GL_INVALID_ENUM);
    // Not inside glBegin/glEnd: a state query works, and glEnd is unmatched.
    EXPECT_EQ(geti(GL_MATRIX_MODE)[0], GL_MODELVIEW);
    EXPECT_NO_GL_ERROR();
    glVertex2f(0, 0);
    glVertex2f(32, 0);
    glVertex2f(0, 32);
    glEnd();
    EXPECT_GL_ERROR(GL_INVALID_OPERATION);
  }
  for (uint32_t p : ctx.read()) ASSERT_EQ(p, 0u) << "vertices of a rejected glBegin were drawn";
}

// --- GL_INVALID_VALUE ----------------------------------------------------------------------

TEST_F(ErrorRules, NegativeViewportAndScissorSizes) {
  glViewport(1, 2, 20, 10);
  expectRejected("glViewport(w<0)", GL_INVALID_VALUE, [] { glViewport(0, 0, -1, 10); }, [] { return geti(GL_VIEWPORT); });
  expectRejected("glViewport(h<0)", GL_INVALID_VALUE, [] { glViewport(0, 0, 10, -5); }, [] { return geti(GL_VIEWPORT); });
  EXPECT_EQ(geti(GL_VIEWPORT), (std::array<GLint, 4>{1, 2, 20, 10}));
  glScissor(3, 4, 5, 6);
  expectRejected("glScissor(w<0)", GL_INVALID_VALUE, [] { glScissor(0, 0, -1, 1); }, [] { return geti(GL_SCISSOR_BOX); });
  expectRejected("glScissor(h<0)", GL_INVALID_VALUE, [] { glScissor(0, 0, 1, INT_MIN); },
                 [] { return geti(GL_SCISSOR_BOX); });
  EXPECT_EQ(geti(GL_SCISSOR_BOX), (std::array<GLint, 4>{3, 4, 5, 6}));
  // Zero sizes are legal.
  glViewport(0, 0, 0, 0);
  glScissor(0, 0, 0, 0);
  EXPECT_NO_GL_ERROR();
}

TEST_F(ErrorRules, FrustumAndOrthoDegenerateVolumes) {
  glMatrixMode(GL_PROJECTION);
  glTranslatef(1, 2, 3);  // a non-identity matrix, so "unchanged" means something
  const auto probe = [] { return getf(GL_PROJECTION_MATRIX); };
  expectRejected("glFrustum(n=0)", GL_INVALID_VALUE, [] { glFrustum(-1, 1, -1, 1, 0, 10); }, probe);
  expectRejected("glFrustum(n<0)", GL_INVALID_VALUE, [] { glFrustum(-1, 1, -1, 1, -1, 10); }, probe);
  expectRejected("glFrustum(f<0)", GL_INVALID_VALUE, [] { glFrustum(-1, 1, -1, 1, 1, -10); }, probe);
  expectRejected("glFrustum(f=0)", GL_INVALID_VALUE, [] { glFrustum(-1, 1, -1, 1, 1, 0); }, probe);
  expectRejected("glFrustum(l=r)", GL_INVALID_VALUE, [] { glFrustum(1, 1, -1, 1, 1, 10); }, probe);
  expectRejected("glFrustum(b=t)", GL_INVALID_VALUE, [] { glFrustum(-1, 1, 2, 2, 1, 10); }, probe);
  expectRejected("glFrustum(n=f)", GL_INVALID_VALUE, [] { glFrustum(-1, 1, -1, 1, 2, 2); }, probe);
  expectRejected("glOrtho(l=r)", GL_INVALID_VALUE, [] { glOrtho(1, 1, 0, 1, 0, 1); }, probe);
  expectRejected("glOrtho(b=t)", GL_INVALID_VALUE, [] { glOrtho(0, 1, -3, -3, 0, 1); }, probe);
  expectRejected("glOrtho(n=f)", GL_INVALID_VALUE, [] { glOrtho(0, 1, 0, 1, 5, 5); }, probe);
  // glOrtho allows a negative near plane and reversed ranges.
  glOrtho(1, 0, 1, 0, -1, -2);
  EXPECT_NO_GL_ERROR();
}

TEST_F(ErrorRules, ClearWithUnknownBitsDoesNothing) {
  glClearColor(1, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glClearColor(0, 1, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT | 0x00000001);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  glClear(GL_COLOR_BUFFER_BIT | 0x80000000u);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  for (uint32_t p : ctx.read()) ASSERT_EQ(p, gltest::rgba(255, 0, 0)) << "a rejected glClear cleared";
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT);
  EXPECT_NO_GL_ERROR();
  EXPECT_EQ(ctx.read()[0], gltest::rgba(0, 255, 0));
}

TEST_F(ErrorRules, PixelStoreValues) {
  for (GLenum pname : {GL_PACK_ALIGNMENT, GL_UNPACK_ALIGNMENT}) {
    glPixelStorei(pname, 2);
    for (GLint bad : {3, 0, -4, 16, 5})
      expectRejected("glPixelStorei(alignment)", GL_INVALID_VALUE, [&] { glPixelStorei(pname, bad); },
                     [&] { return geti(pname)[0]; });
    expectRejected("glPixelStoref(alignment 3)", GL_INVALID_VALUE, [&] { glPixelStoref(pname, 3.0f); },
                   [&] { return geti(pname)[0]; });
    EXPECT_EQ(geti(pname)[0], 2);
    for (GLint good : {1, 2, 4, 8}) {
      glPixelStorei(pname, good);
      EXPECT_EQ(geti(pname)[0], good);
    }
  }
  for (GLenum pname : {GL_PACK_ROW_LENGTH, GL_UNPACK_SKIP_ROWS, GL_PACK_SKIP_PIXELS})
    expectRejected("glPixelStorei(negative)", GL_INVALID_VALUE, [&] { glPixelStorei(pname, -1); },
                   [&] { return geti(pname)[0]; });
  expectRejected("glPixelStorei(bogus)", GL_INVALID_ENUM, [] { glPixelStorei(0x1234, 1); },
                 [] { return geti(GL_PACK_ALIGNMENT)[0]; });
}

TEST_F(ErrorRules, ReadPixelsNegativeSize) {
  std::vector<uint8_t> out(16, 0x5A);
  glReadPixels(0, 0, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, out.data());
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  glReadPixels(0, 0, 1, -1, GL_RGBA, GL_UNSIGNED_BYTE, out.data());
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  for (uint8_t b : out) EXPECT_EQ(b, 0x5A);
}

// --- GL_INVALID_OPERATION ------------------------------------------------------------------

TEST_F(ErrorRules, CommandsBetweenBeginAndEnd) {
  gltest::windowOrtho(32, 32);
  glClearColor(0, 0, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glClearColor(1, 1, 0, 1);
  struct Case {
    const char* name;
    std::function<void()> call;
  };
  GLint iv[4] = {-3, -3, -3, -3};
  std::vector<uint8_t> rp(16, 0x5A);
  const GLint drawBuffer = geti(GL_DRAW_BUFFER)[0], readBuffer = geti(GL_READ_BUFFER)[0];
  const Case cases[] = {
      {"glClear", [] { glClear(GL_COLOR_BUFFER_BIT); }},
      {"glMatrixMode", [] { glMatrixMode(GL_PROJECTION); }},
      {"glLoadIdentity", [] { glLoadIdentity(); }},
      {"glTranslatef", [] { glTranslatef(5, 5, 5); }},
      {"glPushMatrix", [] { glPushMatrix(); }},
      {"glPopMatrix", [] { glPopMatrix(); }},
      {"glOrtho", [] { glOrtho(0, 1, 0, 1, -1, 1); }},
      {"glViewport", [] { glViewport(0, 0, 1, 1); }},
      {"glEnable", [] { glEnable(GL_DEPTH_TEST); }},
      {"glDepthFunc", [] { glDepthFunc(GL_ALWAYS); }},
      {"glShadeModel", [] { glShadeModel(GL_FLAT); }},
      {"glPixelStorei", [] { glPixelStorei(GL_PACK_ALIGNMENT, 1); }},
      {"glGetIntegerv", [&] { glGetIntegerv(GL_VIEWPORT, iv); }},
      {"glIsEnabled", [] { glIsEnabled(GL_DEPTH_TEST); }},
      {"glReadPixels", [&] { glReadPixels(0, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, rp.data()); }},
      {"glFinish", [] { glFinish(); }},
      {"glBegin", [] { glBegin(GL_TRIANGLES); }},
      {"glRectf", [] { glRectf(0, 0, 32, 32); }},
      {"glColorMask", [] { glColorMask(0, 0, 0, 0); }},
      {"glDepthMask", [] { glDepthMask(GL_FALSE); }},
      {"glDepthRange", [] { glDepthRange(0.25, 0.5); }},
      {"glClipPlane", [] {
         const GLdouble eq[4] = {1, 0, 0, 0};
         glClipPlane(GL_CLIP_PLANE0, eq);
       }},
      {"glGetClipPlane", [] {
         GLdouble eq[4];
         glGetClipPlane(GL_CLIP_PLANE0, eq);
       }},
      {"glHint", [] { glHint(GL_FOG_HINT, GL_NICEST); }},
      {"glScissor", [] { glScissor(1, 1, 2, 2); }},
      {"glClearColor", [] { glClearColor(1, 0, 1, 1); }},
      {"glClearDepth", [] { glClearDepth(0.5); }},
      {"glCullFace", [] { glCullFace(GL_FRONT); }},
      {"glFrontFace", [] { glFrontFace(GL_CW); }},
      {"glPolygonMode", [] { glPolygonMode(GL_FRONT_AND_BACK, GL_LINE); }},
      {"glDisable", [] { glDisable(GL_DITHER); }},
      {"glLoadMatrixf", [] {
         const GLfloat m[16] = {2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1};
         glLoadMatrixf(m);
       }},
      {"glMultTransposeMatrixd", [] {
         const GLdouble m[16] = {2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1};
         glMultTransposeMatrixd(m);
       }},
      {"glRotatef", [] { glRotatef(90, 0, 0, 1); }},
      {"glFrustum", [] { glFrustum(-1, 1, -1, 1, 1, 2); }},
      {"glGetFloatv", [] {
         GLfloat f[16] = {};
         glGetFloatv(GL_MODELVIEW_MATRIX, f);
       }},
      {"glGetString", [] { EXPECT_EQ(glGetString(GL_VENDOR), nullptr); }},
      {"glFlush", [] { glFlush(); }},
      {"glDrawBuffer", [] { glDrawBuffer(GL_FRONT_AND_BACK); }},
      {"glReadBuffer", [] { glReadBuffer(GL_LEFT); }},
  };
  for (const Case& c : cases) {
    glBegin(GL_TRIANGLES);
    c.call();
    glEnd();
    EXPECT_GL_ERROR(GL_INVALID_OPERATION) << " for " << c.name;
    EXPECT_NO_GL_ERROR() << " after " << c.name;
  }
  // None of them took effect.
  EXPECT_EQ(iv[0], -3);
  for (uint8_t b : rp) EXPECT_EQ(b, 0x5A);
  EXPECT_EQ(geti(GL_MATRIX_MODE)[0], GL_MODELVIEW);
  EXPECT_EQ(geti(GL_MODELVIEW_STACK_DEPTH)[0], 1);
  EXPECT_EQ(geti(GL_VIEWPORT), (std::array<GLint, 4>{0, 0, 32, 32}));
  EXPECT_EQ(geti(GL_DEPTH_FUNC)[0], GL_LESS);
  EXPECT_EQ(geti(GL_SHADE_MODEL)[0], GL_SMOOTH);
  EXPECT_EQ(geti(GL_PACK_ALIGNMENT)[0], 4);
  EXPECT_FALSE(glIsEnabled(GL_DEPTH_TEST));
  EXPECT_TRUE(glIsEnabled(GL_DITHER));
  EXPECT_EQ(getf(GL_MODELVIEW_MATRIX), (std::array<GLfloat, 16>{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}));
  EXPECT_EQ(geti(GL_COLOR_WRITEMASK), (std::array<GLint, 4>{1, 1, 1, 1}));
  EXPECT_EQ(geti(GL_DEPTH_WRITEMASK)[0], 1);
  EXPECT_EQ(getf(GL_DEPTH_RANGE)[1], 1.0f);
  EXPECT_EQ(geti(GL_FOG_HINT)[0], GL_DONT_CARE);
  EXPECT_EQ(geti(GL_SCISSOR_BOX), (std::array<GLint, 4>{0, 0, 32, 32}));
  EXPECT_EQ(getf(GL_COLOR_CLEAR_VALUE)[1], 1.0f);  // still the yellow set before
  EXPECT_EQ(getf(GL_DEPTH_CLEAR_VALUE)[0], 1.0f);
  EXPECT_EQ(geti(GL_CULL_FACE_MODE)[0], GL_BACK);
  EXPECT_EQ(geti(GL_FRONT_FACE)[0], GL_CCW);
  EXPECT_EQ(geti(GL_POLYGON_MODE)[0], GL_FILL);
  EXPECT_EQ(geti(GL_DRAW_BUFFER)[0], drawBuffer);
  EXPECT_EQ(geti(GL_READ_BUFFER)[0], readBuffer);
  GLdouble eq[4] = {9, 9, 9, 9};
  glGetClipPlane(GL_CLIP_PLANE0, eq);
  EXPECT_EQ(eq[0], 0.0);
  for (uint32_t p : ctx.read()) ASSERT_EQ(p, gltest::rgba(0, 0, 255)) << "a command inside glBegin/glEnd drew or cleared";
  // Per-vertex commands are allowed (§2.6.3) and record nothing.
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0, 0);
  glTexCoord2f(0, 0);
  glNormal3f(0, 0, 1);
  glEdgeFlag(GL_TRUE);
  glEnd();
  EXPECT_NO_GL_ERROR();
}

TEST_F(ErrorRules, GetErrorInsideBeginEndReturnsZeroAndRecordsAnError) {
  glBegin(GL_TRIANGLES);
  EXPECT_EQ(glGetError(), GLenum(0));
  glEnd();
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
  EXPECT_NO_GL_ERROR();
  // An error already recorded before glBegin is not handed out inside it either.
  glEnable(0x1234);
  glBegin(GL_TRIANGLES);
  EXPECT_EQ(glGetError(), GLenum(0));
  glEnd();
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
}

TEST_F(ErrorRules, PrimitiveStillDrawsAfterAnErrorInsideIt) {
  // As on Mesa: the failing command is ignored, the vertices around it still make the triangle.
  gltest::windowOrtho(32, 32);
  glBegin(GL_TRIANGLES);
  glVertex2f(0, 0);
  glVertex2f(32, 0);
  glClear(GL_COLOR_BUFFER_BIT);
  glVertex2f(0, 32);
  glEnd();
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
  int drawn = 0;
  for (uint32_t p : ctx.read()) drawn += p != 0;
  EXPECT_EQ(drawn, 31 * 32 / 2);  // 496: x + y <= 30; centres on the hypotenuse (x + y = 31) are out
}

TEST_F(ErrorRules, EndWithoutBegin) {
  glEnd();
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
  glBegin(GL_TRIANGLES);
  glEnd();
  glEnd();
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
}

TEST_F(ErrorRules, ReadPixelsOfMissingBuffers) {
  Context noDepth(16, 16, 0, 0);
  ASSERT_TRUE(noDepth.ok());
  EXPECT_EQ(geti(GL_DEPTH_BITS)[0], 0);
  float z[4] = {-1, -1, -1, -1};
  glReadPixels(0, 0, 2, 2, GL_DEPTH_COMPONENT, GL_FLOAT, z);
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
  EXPECT_EQ(z[0], -1.0f);
  uint8_t s[4] = {9, 9, 9, 9};
  glReadPixels(0, 0, 2, 2, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s);
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
  EXPECT_EQ(s[0], 9);
}

TEST_F(ErrorRules, ReadPixelsColorIndexInRgbaIsInvalidOperation) {
  // GL 1.5 §4.3.2 (and Mesa): COLOR_INDEX from an RGBA buffer is INVALID_OPERATION, not an
  // invalid enum: COLOR_INDEX is a legal format.
  uint8_t out[16];
  std::fill(out, out + 16, 0x5A);
  glReadPixels(0, 0, 2, 2, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, out);
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
  EXPECT_EQ(out[0], 0x5A);
}

// --- stacks ---------------------------------------------------------------------------------

struct StackCase {
  GLenum mode, depthQuery, maxQuery, matrixQuery;
  int max;
};

TEST_F(ErrorRules, MatrixStackOverflowAndUnderflowAtMesaDepths) {
  const StackCase cases[] = {
      {GL_MODELVIEW, GL_MODELVIEW_STACK_DEPTH, GL_MAX_MODELVIEW_STACK_DEPTH, GL_MODELVIEW_MATRIX, 32},
      {GL_PROJECTION, GL_PROJECTION_STACK_DEPTH, GL_MAX_PROJECTION_STACK_DEPTH, GL_PROJECTION_MATRIX, 32},
      {GL_TEXTURE, GL_TEXTURE_STACK_DEPTH, GL_MAX_TEXTURE_STACK_DEPTH, GL_TEXTURE_MATRIX, 10},
  };
  for (const StackCase& c : cases) {
    SCOPED_TRACE(c.max);
    glMatrixMode(c.mode);
    EXPECT_EQ(geti(c.maxQuery)[0], c.max);
    // Underflow at depth 1: nothing popped, the matrix unchanged.
    glTranslatef(1, 0, 0);
    const auto probe = [&] { return std::make_pair(geti(c.depthQuery)[0], getf(c.matrixQuery)); };
    expectRejected("glPopMatrix at depth 1", GL_STACK_UNDERFLOW, [] { glPopMatrix(); }, probe);
    for (int d = 2; d <= c.max; ++d) {
      glPushMatrix();
      glTranslatef(1, 0, 0);
      ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR)) << "push to depth " << d;
    }
    EXPECT_EQ(geti(c.depthQuery)[0], c.max);
    EXPECT_EQ(getf(c.matrixQuery)[12], float(c.max));
    expectRejected("glPushMatrix at the maximum depth", GL_STACK_OVERFLOW, [] { glPushMatrix(); }, probe);
    for (int d = c.max; d > 1; --d) {
      glPopMatrix();
      ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR)) << "pop from depth " << d;
    }
    EXPECT_EQ(geti(c.depthQuery)[0], 1);
    EXPECT_EQ(getf(c.matrixQuery)[12], 1.0f);
    expectRejected("glPopMatrix at depth 1 again", GL_STACK_UNDERFLOW, [] { glPopMatrix(); }, probe);
  }
}

// --- the error flag -------------------------------------------------------------------------

TEST_F(ErrorRules, FirstErrorSticksUntilGetError) {
  glEnable(0x1234);                  // INVALID_ENUM
  glViewport(0, 0, -1, -1);          // INVALID_VALUE: dropped, but still without effect
  glEnd();                           // INVALID_OPERATION: dropped
  glDepthFunc(GL_GREATER);           // a good call neither clears nor replaces the flag
  glPushMatrix();
  glPopMatrix();
  glPopMatrix();                     // STACK_UNDERFLOW: dropped
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  EXPECT_NO_GL_ERROR();
  EXPECT_NO_GL_ERROR();
  EXPECT_EQ(geti(GL_VIEWPORT), (std::array<GLint, 4>{0, 0, 32, 32}));
  EXPECT_EQ(geti(GL_DEPTH_FUNC)[0], GL_GREATER);
  glPopMatrix();
  glEnable(0x1234);
  EXPECT_GL_ERROR(GL_STACK_UNDERFLOW);
}

TEST_F(ErrorRules, ErrorFlagBelongsToItsContext) {
  glEnable(0x1234);
  Context other(8, 8);  // now current
  ASSERT_TRUE(other.ok());
  EXPECT_NO_GL_ERROR();
  glViewport(0, 0, -1, 0);
  ctx.makeCurrent();
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  other.makeCurrent();
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  ctx.makeCurrent();
}

// --- no current context ---------------------------------------------------------------------

TEST_F(ErrorRules, NoCurrentContextCallsDoNothing) {
  glClearColor(0, 0, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glFinish();
  ASSERT_EQ(OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0), GL_TRUE);
  EXPECT_EQ(OSMesaGetCurrentContext(), nullptr);

  glEnable(GL_DEPTH_TEST);
  glEnable(0x1234);
  glViewport(0, 0, -1, -1);
  glMatrixMode(GL_PROJECTION);
  glTranslatef(1, 2, 3);
  glPushMatrix();
  glPopMatrix();
  glPopMatrix();
  glClearColor(1, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0, 0);
  glVertex2f(-1, -1);
  glVertex2f(1, -1);
  glVertex2f(0, 1);
  glEnd();
  glEnd();
  glRectf(-1, -1, 1, 1);
  glFlush();
  glFinish();
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(glIsEnabled(GL_DEPTH_TEST), GL_FALSE);
  EXPECT_EQ(glGetString(GL_VERSION), nullptr);
  GLint iv[4] = {-9, -9, -9, -9};
  glGetIntegerv(GL_VIEWPORT, iv);
  EXPECT_EQ(iv[0], -9);
  std::vector<uint8_t> rp(16, 0x5A);
  glReadPixels(0, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, rp.data());
  EXPECT_EQ(rp[0], 0x5A);
  GLCompatStats st;
  st.draws = 12345;
  gl_compatGetStats(&st);
  EXPECT_EQ(st.draws, 12345u);
  gl_compatResetStats();

  ctx.makeCurrent();
  ASSERT_TRUE(ctx.ok());
  EXPECT_NO_GL_ERROR();
  EXPECT_FALSE(glIsEnabled(GL_DEPTH_TEST));
  EXPECT_EQ(geti(GL_MATRIX_MODE)[0], GL_MODELVIEW);
  EXPECT_EQ(getf(GL_PROJECTION_MATRIX)[12], 0.0f);
  for (uint32_t p : ctx.read()) ASSERT_EQ(p, gltest::rgba(0, 0, 255));
  EXPECT_TRUE(ctx.guardsIntact());
}

// --- OSMesa, stubs, colour index -----------------------------------------------------------

TEST_F(ErrorRules, MakeCurrentRejectsBadTypeAndSize) {
  OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  ASSERT_NE(c, nullptr);
  std::vector<uint8_t> buf(16 * 16 * 4);
  EXPECT_EQ(OSMesaMakeCurrent(c, buf.data(), GL_BYTE, 16, 16), GL_FALSE);
  EXPECT_EQ(OSMesaMakeCurrent(c, buf.data(), GL_INT, 16, 16), GL_FALSE);
  EXPECT_EQ(OSMesaMakeCurrent(c, buf.data(), GL_UNSIGNED_SHORT_5_6_5, 16, 16), GL_FALSE);
  EXPECT_EQ(OSMesaMakeCurrent(c, buf.data(), GL_UNSIGNED_BYTE, 0, 16), GL_FALSE);
  EXPECT_EQ(OSMesaMakeCurrent(c, buf.data(), GL_UNSIGNED_BYTE, 16, 0), GL_FALSE);
  EXPECT_EQ(OSMesaMakeCurrent(c, buf.data(), GL_UNSIGNED_BYTE, -16, 16), GL_FALSE);
  EXPECT_EQ(OSMesaMakeCurrent(c, buf.data(), GL_UNSIGNED_BYTE, 16, -1), GL_FALSE);
  EXPECT_EQ(OSMesaMakeCurrent(c, nullptr, GL_UNSIGNED_BYTE, 16, 16), GL_FALSE);
  // A failed call leaves the previous context current.
  EXPECT_EQ(OSMesaGetCurrentContext(), ctx.handle());
  EXPECT_EQ(geti(GL_VIEWPORT), (std::array<GLint, 4>{0, 0, 32, 32}));

  OSMesaContext c565 = OSMesaCreateContextExt(OSMESA_RGB_565, 16, 0, 0, nullptr);
  ASSERT_NE(c565, nullptr);
  EXPECT_EQ(OSMesaMakeCurrent(c565, buf.data(), GL_UNSIGNED_BYTE, 16, 16), GL_FALSE);
  EXPECT_EQ(OSMesaMakeCurrent(c565, buf.data(), GL_UNSIGNED_SHORT_5_6_5, 16, 16), GL_TRUE);
  // And a good call on the first context after its failures works.
  EXPECT_EQ(OSMesaMakeCurrent(c, buf.data(), GL_UNSIGNED_BYTE, 16, 16), GL_TRUE);
  EXPECT_EQ(geti(GL_VIEWPORT), (std::array<GLint, 4>{0, 0, 16, 16}));
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(c);
  OSMesaDestroyContext(c565);
  ctx.makeCurrent();
}

TEST_F(ErrorRules, NotYetImplementedFunctionsRecordInvalidOperation) {
  // Only functions still stubbed are tried: a stub has no proc address (OSMesa.cpp), so a
  // function implemented later drops out of this test instead of breaking it.
  const GLubyte texel[4] = {1, 2, 3, 4};
  const GLfloat light[4] = {1, 1, 1, 1};
  struct Stub {
    const char* name;
    std::function<void()> call;
  } stubs[] = {
      {"glTexImage2D", [&] { glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel); }},
      {"glLightfv", [&] { glLightfv(GL_LIGHT0, GL_DIFFUSE, light); }},
      {"glFogf", [] { glFogf(GL_FOG_DENSITY, 0.5f); }},
      {"glAccum", [] { glAccum(GL_LOAD, 1.0f); }},
      {"glNewList", [] { glNewList(1, GL_COMPILE); }},
      {"glBitmap", [] { glBitmap(0, 0, 0, 0, 1, 1, nullptr); }},
      {"glPolygonStipple", [] { const GLubyte m[128] = {}; glPolygonStipple(m); }},
      {"glSelectBuffer", [] { GLuint b[4]; glSelectBuffer(4, b); }},
      // ARB_imaging (not in GL 1.5 core): still stubs.
      {"glConvolutionParameteri", [] { glConvolutionParameteri(GL_CONVOLUTION_1D, GL_CONVOLUTION_BORDER_MODE, GL_REDUCE); }},
      {"glResetHistogram", [] { glResetHistogram(GL_HISTOGRAM); }},
  };
  int tried = 0;
  for (const Stub& s : stubs) {
    if (OSMesaGetProcAddress(s.name) != nullptr) continue;  // implemented by now
    ++tried;
    s.call();
    EXPECT_GL_ERROR(GL_INVALID_OPERATION) << " for " << s.name;
  }
  EXPECT_GT(tried, 0) << "every candidate stub is implemented: pick new ones";
  EXPECT_NE(OSMesaGetProcAddress("glEnable"), nullptr);
  EXPECT_EQ(OSMesaGetProcAddress("glNoSuchFunction"), nullptr);
}

TEST_F(ErrorRules, ColourIndexCallsRecordNothing) {
  glIndexi(3);
  glIndexf(2.0f);
  glIndexub(1);
  glIndexMask(0xff);
  glClearIndex(1.0f);
  EXPECT_NO_GL_ERROR();
  glBegin(GL_TRIANGLES);
  glIndexi(4);  // a per-vertex command: allowed inside glBegin/glEnd
  glEnd();
  EXPECT_NO_GL_ERROR();
  EXPECT_NE(OSMesaGetProcAddress("glIndexi"), nullptr);
}

// --- integer queries of normalised state -----------------------------------------------------

TEST_F(ErrorRules, IntegerQueriesOfNormalisedZeroAreZero) {
  // §6.1.2 maps [0,1] state onto the integers; 1.0 is INT_MAX and 0.0 is 0 on Mesa (the spec's
  // ((2^32-1)f - 1)/2 is -0.5 there: a tie, which must not round away from zero to -1).
  EXPECT_EQ(geti(GL_DEPTH_RANGE)[0], 0);
  EXPECT_EQ(geti(GL_DEPTH_RANGE)[1], INT_MAX);
  EXPECT_EQ(geti(GL_COLOR_CLEAR_VALUE), (std::array<GLint, 4>{0, 0, 0, 0}));
  glClearColor(0.5f, 1.0f, 0.25f, 0.0f);
  EXPECT_EQ(geti(GL_COLOR_CLEAR_VALUE), (std::array<GLint, 4>{1073741823, INT_MAX, 536870911, 0}));
  EXPECT_EQ(geti(GL_CURRENT_COLOR), (std::array<GLint, 4>{INT_MAX, INT_MAX, INT_MAX, INT_MAX}));
  EXPECT_NO_GL_ERROR();
}

}  // namespace

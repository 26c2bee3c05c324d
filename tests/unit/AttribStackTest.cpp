// tests/unit/AttribStackTest.cpp — glPushAttrib / glPopAttrib (GL 1.5 §6.1.14): each group
// restores its own state and leaves the others' alone, the stack depth and its errors, and the
// texture group's bindings and object parameters (a texture deleted in between is bound again by
// name, as the reference does). The file also builds against Debian's OSMesa (with a shim
// gl_compat.h) and passes there except for one expectation marked "reference bug".
#include <GL/gl.h>
#include <gtest/gtest.h>

#include "GLTestUtil.h"

namespace {

using gltest::Context;

#define EXPECT_GL_ERROR(e) EXPECT_EQ(glGetError(), GLenum(e)) << "after line " << __LINE__

GLint geti(GLenum pname) {
  GLint v = -7;
  glGetIntegerv(pname, &v);
  return v;
}

class AttribStack : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(ctx.ok()); }
  Context ctx{8, 8};
};

TEST_F(AttribStack, DepthAndErrors) {
  EXPECT_EQ(geti(GL_MAX_ATTRIB_STACK_DEPTH), 16);
  EXPECT_EQ(geti(GL_ATTRIB_STACK_DEPTH), 0);
  glPopAttrib();
  EXPECT_GL_ERROR(GL_STACK_UNDERFLOW);
  for (int i = 0; i < 16; ++i) glPushAttrib(GL_ALL_ATTRIB_BITS);
  EXPECT_GL_ERROR(GL_NO_ERROR);
  EXPECT_EQ(geti(GL_ATTRIB_STACK_DEPTH), 16);
  glPushAttrib(GL_CURRENT_BIT);
  EXPECT_GL_ERROR(GL_STACK_OVERFLOW);
  EXPECT_EQ(geti(GL_ATTRIB_STACK_DEPTH), 16);
  for (int i = 0; i < 16; ++i) glPopAttrib();
  EXPECT_GL_ERROR(GL_NO_ERROR);
  EXPECT_EQ(geti(GL_ATTRIB_STACK_DEPTH), 0);
  glBegin(GL_TRIANGLES);
  glPushAttrib(GL_CURRENT_BIT);
  glEnd();
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
  EXPECT_EQ(geti(GL_ATTRIB_STACK_DEPTH), 0);
}

TEST_F(AttribStack, EachGroupRestoresOnlyItself) {
  glPushAttrib(GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_GREATER);
  glDepthMask(GL_FALSE);
  glClearDepth(0.25);
  glEnable(GL_SCISSOR_TEST);  // not in DEPTH_BUFFER_BIT
  glPopAttrib();
  EXPECT_FALSE(glIsEnabled(GL_DEPTH_TEST));
  EXPECT_EQ(geti(GL_DEPTH_FUNC), GL_LESS);
  GLboolean b = GL_FALSE;
  glGetBooleanv(GL_DEPTH_WRITEMASK, &b);
  EXPECT_TRUE(b);
  GLfloat cd = 0;
  glGetFloatv(GL_DEPTH_CLEAR_VALUE, &cd);
  EXPECT_FLOAT_EQ(cd, 1.0f);
  EXPECT_TRUE(glIsEnabled(GL_SCISSOR_TEST));

  glPushAttrib(GL_ENABLE_BIT);
  glDisable(GL_SCISSOR_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT3);
  glEnable(GL_CLIP_PLANE2);
  glEnable(GL_TEXTURE_2D);
  glEnable(GL_TEXTURE_GEN_S);
  glScissor(1, 2, 3, 4);  // SCISSOR_BIT, not ENABLE_BIT
  glPopAttrib();
  EXPECT_TRUE(glIsEnabled(GL_SCISSOR_TEST));
  EXPECT_FALSE(glIsEnabled(GL_LIGHTING));
  // Reference bug: Mesa 22.3.6 leaves GL_LIGHTi as it is when ENABLE_BIT is popped (it restores
  // them with LIGHTING_BIT only); GL 1.5 §6.1.14 lists LIGHTi under both.
  EXPECT_FALSE(glIsEnabled(GL_LIGHT3));
  EXPECT_FALSE(glIsEnabled(GL_CLIP_PLANE2));
  EXPECT_FALSE(glIsEnabled(GL_TEXTURE_2D));
  EXPECT_FALSE(glIsEnabled(GL_TEXTURE_GEN_S));
  GLint sc[4] = {};
  glGetIntegerv(GL_SCISSOR_BOX, sc);
  EXPECT_EQ(sc[2], 3);

  glPushAttrib(GL_CURRENT_BIT | GL_VIEWPORT_BIT | GL_POLYGON_BIT | GL_COLOR_BUFFER_BIT);
  glColor3f(0.5f, 0.25f, 0.125f);
  glViewport(1, 1, 2, 2);
  glCullFace(GL_FRONT);
  glFrontFace(GL_CW);
  glColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_TRUE);
  glClearColor(1, 0, 1, 0);
  glPopAttrib();
  GLfloat col[4] = {};
  glGetFloatv(GL_CURRENT_COLOR, col);
  EXPECT_FLOAT_EQ(col[0], 1.0f);
  EXPECT_FLOAT_EQ(col[1], 1.0f);
  GLint vp[4] = {};
  glGetIntegerv(GL_VIEWPORT, vp);
  EXPECT_EQ(vp[2], 8);
  EXPECT_EQ(geti(GL_CULL_FACE_MODE), GL_BACK);
  EXPECT_EQ(geti(GL_FRONT_FACE), GL_CCW);
  GLboolean cm[4] = {};
  glGetBooleanv(GL_COLOR_WRITEMASK, cm);
  EXPECT_TRUE(cm[0] && cm[2]);
  glGetFloatv(GL_COLOR_CLEAR_VALUE, col);
  EXPECT_FLOAT_EQ(col[0], 0.0f);

  glPushAttrib(GL_TRANSFORM_BIT | GL_LIGHTING_BIT | GL_HINT_BIT);
  glMatrixMode(GL_TEXTURE);
  glEnable(GL_NORMALIZE);
  glShadeModel(GL_FLAT);
  const GLfloat red[4] = {1, 0, 0, 1};
  glLightfv(GL_LIGHT1, GL_DIFFUSE, red);
  glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST);
  glPopAttrib();
  EXPECT_EQ(geti(GL_MATRIX_MODE), GL_MODELVIEW);
  EXPECT_FALSE(glIsEnabled(GL_NORMALIZE));
  EXPECT_EQ(geti(GL_SHADE_MODEL), GL_SMOOTH);
  GLfloat d[4] = {-1, -1, -1, -1};
  glGetLightfv(GL_LIGHT1, GL_DIFFUSE, d);
  EXPECT_FLOAT_EQ(d[0], 0.0f);
  EXPECT_EQ(geti(GL_PERSPECTIVE_CORRECTION_HINT), GL_DONT_CARE);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// TEXTURE_BIT: the active unit, each unit's bindings, environment and texgen, and the bound
// objects' parameters; a texture deleted meanwhile is not revived.
TEST_F(AttribStack, TextureGroup) {
  GLuint t[2] = {};
  glGenTextures(2, t);
  glBindTexture(GL_TEXTURE_2D, t[0]);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
  glPushAttrib(GL_TEXTURE_BIT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
  glBindTexture(GL_TEXTURE_2D, t[1]);
  glActiveTexture(GL_TEXTURE1);
  glPopAttrib();
  EXPECT_EQ(geti(GL_ACTIVE_TEXTURE), GL_TEXTURE0);
  EXPECT_EQ(GLuint(geti(GL_TEXTURE_BINDING_2D)), t[0]);
  GLint v = 0;
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &v);
  EXPECT_EQ(v, GL_LINEAR);
  glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &v);
  EXPECT_EQ(v, GL_DECAL);
  glGetTexGeniv(GL_S, GL_TEXTURE_GEN_MODE, &v);
  EXPECT_EQ(v, GL_EYE_LINEAR);

  glPushAttrib(GL_TEXTURE_BIT);
  glDeleteTextures(1, &t[0]);  // unbinds: binding 0
  EXPECT_EQ(geti(GL_TEXTURE_BINDING_2D), 0);
  glPopAttrib();
  // The pop binds the saved name again: a new object, with the saved parameters (probed).
  EXPECT_TRUE(glIsTexture(t[0]));
  EXPECT_EQ(GLuint(geti(GL_TEXTURE_BINDING_2D)), t[0]);
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &v);
  EXPECT_EQ(v, GL_LINEAR);
  glPushAttrib(GL_LIGHTING_BIT);
  glEnable(GL_LIGHT5);
  glPopAttrib();
  EXPECT_FALSE(glIsEnabled(GL_LIGHT5));
  glDeleteTextures(1, &t[1]);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

}  // namespace

namespace {

// The groups whose state came with the accumulation buffer, display lists, evaluators and the
// raster position (session 4): ACCUM_BUFFER_BIT, LIST_BIT, EVAL_BIT, and the raster position in
// CURRENT_BIT.
TEST_F(AttribStack, AccumListEvalAndRasterPosition) {
  glClearAccum(0.25f, 0.5f, -0.5f, 1);
  glListBase(7);
  glMapGrid1f(5, 0, 1);
  glEnable(GL_MAP1_VERTEX_3);
  glRasterPos3f(-0.25f, 0.5f, 0.5f);  // window (3, 6), z 0.75 in the 8x8 viewport
  glPushAttrib(GL_ACCUM_BUFFER_BIT | GL_LIST_BIT | GL_EVAL_BIT | GL_CURRENT_BIT);
  glClearAccum(0, 0, 0, 0);
  glListBase(99);
  glMapGrid1f(11, 0, 2);
  glDisable(GL_MAP1_VERTEX_3);
  glRasterPos2f(0.75f, -0.75f);
  glPopAttrib();
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  GLfloat accum[4], pos[4];
  glGetFloatv(GL_ACCUM_CLEAR_VALUE, accum);
  EXPECT_EQ(accum[0], 0.25f);
  EXPECT_EQ(accum[2], -0.5f);
  GLint base = 0, grid = 0;
  glGetIntegerv(GL_LIST_BASE, &base);
  EXPECT_EQ(base, 7);
  glGetIntegerv(GL_MAP1_GRID_SEGMENTS, &grid);
  EXPECT_EQ(grid, 5);
  EXPECT_TRUE(glIsEnabled(GL_MAP1_VERTEX_3));
  glGetFloatv(GL_CURRENT_RASTER_POSITION, pos);
  EXPECT_EQ(pos[0], 3.0f);
  EXPECT_EQ(pos[1], 6.0f);
  EXPECT_EQ(pos[2], 0.75f);
}

// ENABLE_BIT holds the evaluator enables too (§6.1.14, table 6.31 "eval/enable"), alone as
// well as together with EVAL_BIT.
TEST_F(AttribStack, EnableBitHoldsTheEvaluatorEnables) {
  glEnable(GL_MAP1_VERTEX_3);
  glEnable(GL_AUTO_NORMAL);
  glPushAttrib(GL_ENABLE_BIT);
  glDisable(GL_MAP1_VERTEX_3);
  glDisable(GL_AUTO_NORMAL);
  glEnable(GL_MAP2_TEXTURE_COORD_2);
  glMapGrid1f(9, 0, 1);  // EVAL_BIT state: not restored by ENABLE_BIT
  glPopAttrib();
  EXPECT_GL_ERROR(GL_NO_ERROR);
  EXPECT_TRUE(glIsEnabled(GL_MAP1_VERTEX_3));
  EXPECT_TRUE(glIsEnabled(GL_AUTO_NORMAL));
  EXPECT_FALSE(glIsEnabled(GL_MAP2_TEXTURE_COORD_2));
  EXPECT_EQ(geti(GL_MAP1_GRID_SEGMENTS), 9);
  glPushAttrib(GL_ENABLE_BIT | GL_EVAL_BIT);
  glDisable(GL_MAP1_VERTEX_3);
  glEnable(GL_MAP2_VERTEX_4);
  glMapGrid1f(3, 0, 1);
  glPopAttrib();
  EXPECT_TRUE(glIsEnabled(GL_MAP1_VERTEX_3));
  EXPECT_FALSE(glIsEnabled(GL_MAP2_VERTEX_4));
  EXPECT_EQ(geti(GL_MAP1_GRID_SEGMENTS), 9);
}

// COLOR_SUM is "fog/enable" state (table 6.15): FOG_BIT restores it as well as ENABLE_BIT. (The
// reference restores it with neither: a bug, AttribStack.h.)
TEST_F(AttribStack, FogBitHoldsColorSum) {
  glEnable(GL_COLOR_SUM);
  glPushAttrib(GL_FOG_BIT);
  glDisable(GL_COLOR_SUM);
  glPopAttrib();
  EXPECT_TRUE(glIsEnabled(GL_COLOR_SUM));
  glPushAttrib(GL_ENABLE_BIT);
  glDisable(GL_COLOR_SUM);
  glPopAttrib();
  EXPECT_TRUE(glIsEnabled(GL_COLOR_SUM));
}

}  // namespace

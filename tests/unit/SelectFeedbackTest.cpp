// tests/unit/SelectFeedbackTest.cpp — selection and feedback (src/state/api_select_feedback.cpp):
// hit records and name-stack rules, feedback tokens, overflow, what the modes leave undrawn,
// the buffers' queries, and the name commands inside display lists. The reference's values
// are compared by conformance/cases/select_feedback.cpp; these pin the library's own rules.
#include <gtest/gtest.h>

#include "GLTestUtil.h"

namespace {

constexpr int W = 16, H = 16;

void triangle(float z) {
  glBegin(GL_TRIANGLES);
  glVertex3f(-0.5f, -0.5f, z);
  glVertex3f(0.5f, -0.5f, z);
  glVertex3f(0.0f, 0.5f, z);
  glEnd();
}

TEST(SelectFeedback, HitRecordsFollowTheNameStack) {
  gltest::Context c(W, H);
  ASSERT_TRUE(c.ok());
  GLuint sel[32] = {};
  glSelectBuffer(32, sel);
  EXPECT_EQ(glRenderMode(GL_SELECT), 0);
  glInitNames();
  glPushName(7);
  triangle(0.0f);   // window z 0.5
  glPushName(8);    // writes {1, z, z, 7}
  triangle(-0.5f);  // 0.25
  triangle(0.5f);   // 0.75
  glPopName();      // writes {2, 0.25, 0.75, 7, 8}
  glLoadName(9);    // no hit since the pop: nothing written
  EXPECT_EQ(glRenderMode(GL_RENDER), 2);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  const GLuint expect[] = {1, 0x80000000u, 0x80000000u, 7, 2, 0x40000000u, 0xC0000000u, 7, 8};
  for (size_t i = 0; i < sizeof expect / sizeof expect[0]; ++i) EXPECT_EQ(sel[i], expect[i]) << i;
  // Nothing was drawn in selection mode.
  for (uint32_t p : c.read()) EXPECT_EQ(p, 0u);
}

TEST(SelectFeedback, NameStackErrorsAndLimits) {
  gltest::Context c(W, H);
  ASSERT_TRUE(c.ok());
  GLuint sel[8];
  glPushName(1);  // GL_RENDER: ignored
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glRenderMode(GL_SELECT);  // no buffer: an error, the mode changes anyway
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  GLint v = 0;
  glGetIntegerv(GL_RENDER_MODE, &v);
  EXPECT_EQ(v, GL_SELECT);
  glRenderMode(GL_RENDER);
  glSelectBuffer(8, sel);
  glRenderMode(GL_SELECT);
  glPopName();
  EXPECT_EQ(glGetError(), GLenum(GL_STACK_UNDERFLOW));
  glLoadName(3);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  for (int i = 0; i < 65; ++i) glPushName(GLuint(i));
  EXPECT_EQ(glGetError(), GLenum(GL_STACK_OVERFLOW));
  glGetIntegerv(GL_NAME_STACK_DEPTH, &v);
  EXPECT_EQ(v, 64);
  glSelectBuffer(8, sel);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  void* p = nullptr;
  glGetPointerv(GL_SELECTION_BUFFER_POINTER, &p);
  EXPECT_EQ(p, static_cast<void*>(sel));
  glRenderMode(GL_RENDER);
  glGetIntegerv(GL_NAME_STACK_DEPTH, &v);
  EXPECT_EQ(v, 0);
  glRenderMode(0x1234);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glSelectBuffer(-1, sel);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
}

TEST(SelectFeedback, SelectOverflowWritesUpToTheEnd) {
  gltest::Context c(W, H);
  ASSERT_TRUE(c.ok());
  GLuint sel[8] = {0, 0, 0, 0, 0, 0, 0xDEAD, 0xBEEF};
  glSelectBuffer(6, sel);
  glRenderMode(GL_SELECT);
  glInitNames();
  for (GLuint k = 0; k < 3; ++k) {
    glPushName(k);
    triangle(0.0f);
    glPopName();
  }
  EXPECT_EQ(glRenderMode(GL_RENDER), -1);
  EXPECT_EQ(sel[3], 0u);
  EXPECT_EQ(sel[4], 1u);
  EXPECT_EQ(sel[6], 0xDEADu);  // past the size: untouched
  EXPECT_EQ(sel[7], 0xBEEFu);
  // A null buffer is accepted and never written.
  glSelectBuffer(4, nullptr);
  glRenderMode(GL_SELECT);
  glInitNames();
  glPushName(1);
  triangle(0.0f);
  EXPECT_EQ(glRenderMode(GL_RENDER), 1);
}

TEST(SelectFeedback, FeedbackTokensAndOverflow) {
  gltest::Context c(W, H);
  ASSERT_TRUE(c.ok());
  GLfloat fb[64];
  glFeedbackBuffer(64, GL_2D, fb);
  glRenderMode(GL_FEEDBACK);
  glClearColor(1, 1, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);  // feedback mode clears nothing
  triangle(0.0f);
  glPassThrough(2.5f);
  EXPECT_EQ(glRenderMode(GL_RENDER), 10);
  EXPECT_EQ(fb[0], float(GL_POLYGON_TOKEN));
  EXPECT_EQ(fb[1], 3.0f);
  EXPECT_EQ(fb[2], 4.0f);  // x of (-0.5, -0.5) in a 16-pixel viewport
  EXPECT_EQ(fb[3], 4.0f);  // y, GL's y up
  EXPECT_EQ(fb[6], 8.0f);
  EXPECT_EQ(fb[7], 12.0f);
  EXPECT_EQ(fb[8], float(GL_PASS_THROUGH_TOKEN));
  EXPECT_EQ(fb[9], 2.5f);
  for (uint32_t p : c.read()) EXPECT_EQ(p, 0u);
  GLfloat small[4] = {0, 0, 0, 0};
  glFeedbackBuffer(3, GL_3D, small);
  glRenderMode(GL_FEEDBACK);
  triangle(0.0f);
  EXPECT_EQ(glRenderMode(GL_RENDER), -1);
  EXPECT_EQ(small[0], float(GL_POLYGON_TOKEN));
  EXPECT_EQ(small[3], 0.0f);  // past the size: untouched
  glFeedbackBuffer(4, GL_3D, nullptr);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
  glFeedbackBuffer(4, 0x1234, fb);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
}

TEST(SelectFeedback, NameCommandsReplayFromDisplayLists) {
  gltest::Context c(W, H);
  ASSERT_TRUE(c.ok());
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glPushName(42);
  triangle(0.0f);
  glPopName();
  glEndList();
  GLuint sel[8] = {};
  glSelectBuffer(8, sel);
  glRenderMode(GL_SELECT);
  glInitNames();
  glCallList(list);
  EXPECT_EQ(glRenderMode(GL_RENDER), 1);
  EXPECT_EQ(sel[0], 1u);
  EXPECT_EQ(sel[3], 42u);
  glDeleteLists(list, 1);
}

}  // namespace

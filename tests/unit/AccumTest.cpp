// tests/unit/AccumTest.cpp — the accumulation buffer (src/state/api_accum.cpp): the reference's
// snorm16 arithmetic on values probed on Mesa 22.3.6 (truncation on LOAD, wrap-around on ADD,
// rounding on RETURN), the scissor box and colour mask, and the errors (bad op, inside
// glBegin/glEnd, no accumulation buffer).
#include <gtest/gtest.h>

#include "GLTestUtil.h"

namespace {

constexpr int W = 8, H = 8;

struct AccumContext : gltest::Context {
  explicit AccumContext(GLint accumBits = 16) : gltest::Context(W, H, 24, 8, OSMESA_RGBA, accumBits) {}
};

void fill(int v) {
  glClearColor(float(v) / 255, float(v) / 255, float(v) / 255, float(v) / 255);
  glClear(GL_COLOR_BUFFER_BIT);
}

int red(const gltest::Context& c, int x = 0, int y = 0) { return int(c.read()[size_t(y) * W + size_t(x)] & 0xff); }

TEST(Accum, LoadTruncatesReturnRounds) {
  AccumContext c;
  ASSERT_TRUE(c.ok());
  // 3/255 · 0.5 · 32767 = 192.75 -> 192 (truncated) -> 192/32767 · 255 = 1.494 -> 1.
  fill(3);
  glAccum(GL_LOAD, 0.5f);
  fill(0);
  glAccum(GL_RETURN, 1.0f);
  EXPECT_EQ(red(c), 1);
  // 255 · 0.5: 16383.5 -> 16383 -> 127.496 -> 127; RETURN 0.5 of a LOAD 1: 127.5 -> 128.
  fill(255);
  glAccum(GL_LOAD, 0.5f);
  glAccum(GL_RETURN, 1.0f);
  EXPECT_EQ(red(c), 127);
  fill(255);
  glAccum(GL_LOAD, 1.0f);
  glAccum(GL_RETURN, 0.5f);
  EXPECT_EQ(red(c), 128);
  // RETURN saturates at 1 and clamps negatives to 0.
  fill(200);
  glAccum(GL_LOAD, 1.0f);
  glAccum(GL_RETURN, 2.0f);
  EXPECT_EQ(red(c), 255);
  glAccum(GL_RETURN, -1.0f);
  EXPECT_EQ(red(c), 0);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST(Accum, AddWrapsAroundAndMultTruncates) {
  AccumContext c;
  ASSERT_TRUE(c.ok());
  // 200/255 -> 25698; + 29490 overflows 16 bits and wraps; - 29490 wraps back: 200 again
  // (saturation would give 26).
  fill(200);
  glAccum(GL_LOAD, 1.0f);
  glAccum(GL_ADD, 0.9f);
  glAccum(GL_ADD, -0.9f);
  glAccum(GL_RETURN, 1.0f);
  EXPECT_EQ(red(c), 200);
  // 100/255 -> 12849; · 0.37 = 4754.13 -> 4754 -> 36.997 -> 37.
  fill(100);
  glAccum(GL_LOAD, 1.0f);
  glAccum(GL_MULT, 0.37f);
  glAccum(GL_RETURN, 1.0f);
  EXPECT_EQ(red(c), 37);
  // Three ACCUMs of a third give the value back exactly over every byte (truncation included).
  for (int v = 0; v < 256; v += 17) {
    glClearAccum(0, 0, 0, 0);
    glClear(GL_ACCUM_BUFFER_BIT);
    fill(v);
    for (int k = 0; k < 3; ++k) glAccum(GL_ACCUM, 1.0f / 3);
    fill(0);
    glAccum(GL_RETURN, 1.0f);
    EXPECT_EQ(red(c), v);
  }
}

TEST(Accum, ScissorAndColourMask) {
  AccumContext c;
  ASSERT_TRUE(c.ok());
  fill(50);
  glAccum(GL_LOAD, 1.0f);
  fill(100);
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 0, 4, 4);
  glAccum(GL_LOAD, 1.0f);  // inside the box only
  glDisable(GL_SCISSOR_TEST);
  fill(0);
  glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
  glAccum(GL_RETURN, 1.0f);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  EXPECT_EQ(red(c, 1, 1), 100);
  EXPECT_EQ(red(c, 6, 6), 50);
  EXPECT_EQ((c.read()[0] >> 8) & 0xff, 0u);  // green masked: still the cleared 0
  // The accumulation clear obeys the scissor box too; the clear value is clamped to [-1, 1].
  glClearAccum(2.0f, 0, 0, 0);
  GLfloat v[4];
  glGetFloatv(GL_ACCUM_CLEAR_VALUE, v);
  EXPECT_EQ(v[0], 1.0f);
  glEnable(GL_SCISSOR_TEST);
  glScissor(4, 4, 4, 4);
  glClear(GL_ACCUM_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  glAccum(GL_RETURN, 1.0f);
  EXPECT_EQ(red(c, 6, 6), 255);
  EXPECT_EQ(red(c, 1, 1), 100);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST(Accum, Errors) {
  {
    AccumContext c;
    ASSERT_TRUE(c.ok());
    fill(80);
    glAccum(GL_LOAD, 1.0f);
    glAccum(0x1234, 1.0f);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
    glBegin(GL_TRIANGLES);
    glAccum(GL_LOAD, 0.0f);
    glEnd();
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
    fill(0);
    glAccum(GL_RETURN, 1.0f);  // nothing above changed the buffer
    EXPECT_EQ(red(c), 80);
  }
  AccumContext none(0);
  ASSERT_TRUE(none.ok());
  glAccum(GL_LOAD, 1.0f);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  glClear(GL_ACCUM_BUFFER_BIT);  // no buffer: nothing to clear, no error (as the reference)
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  EXPECT_TRUE(none.guardsIntact());
}

}  // namespace

// tests/unit/StatsTest.cpp — proves, through the per-draw counters of gl_compat.h, that what a
// draw does not need costs nothing (DESIGN.md "What a key says is off costs nothing"): no
// depth test ran with the depth test off (or without a depth buffer); no 1/w divide for an
// orthographic draw, a perspective triangle parallel to the screen, or flat shading, while a
// really perspective draw divides in every quad; culled triangles, wholly clipped triangles and
// scissored pixels produce no fragments; a colour mask of all false or GL_NEVER writes nothing.
// Also that the counters are exact for hand-counted cases, reset to zero, belong to their
// context, and include everything drawn before they are read.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "GLTestUtil.h"

namespace {

using gltest::Context;

constexpr int W = 67, H = 45;  // odd sizes: quads on the top and right borders are partial

class Stats : public ::testing::TestWithParam<GLCompatProfile> {
 protected:
  void SetUp() override {
    ASSERT_TRUE(ctx.ok());
    gl_compatSetProfile(GetParam());
    gltest::windowOrtho(W, H);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl_compatResetStats();
  }
  static void smoothTriangle(double x0, double y0, double x1, double y1, double x2, double y2, double z = 0) {
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glVertex3d(x0, y0, z);
    glColor3f(0, 1, 0);
    glVertex3d(x1, y1, z);
    glColor3f(0, 0, 1);
    glVertex3d(x2, y2, z);
    glEnd();
  }
  static void fullScreen() {
    smoothTriangle(0, 0, W, 0, W, H);
    smoothTriangle(0, 0, W, H, 0, H);
  }
  int drawn() const {
    int n = 0;
    for (uint32_t p : ctx.read()) n += p != 0;
    return n;
  }
  static void perspective() {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
  }
  Context ctx{W, H};
};

TEST_P(Stats, DepthTestOffRunsNoDepthTest) {
  fullScreen();
  GLCompatStats s = gltest::stats();
  EXPECT_EQ(s.depthTests, 0u);
  EXPECT_EQ(s.fragmentsShaded, unsigned(W * H));
  EXPECT_EQ(s.fragmentsWritten, unsigned(W * H));
  EXPECT_EQ(drawn(), W * H);

  // On, every shaded quad runs it (the counter is alive).
  gl_compatResetStats();
  glEnable(GL_DEPTH_TEST);
  fullScreen();
  s = gltest::stats();
  EXPECT_GT(s.depthTests, 0u);
  EXPECT_EQ(s.depthTests, s.quadsShaded);
  // Enabled, then disabled again: nothing.
  gl_compatResetStats();
  glDisable(GL_DEPTH_TEST);
  fullScreen();
  EXPECT_EQ(gltest::stats().depthTests, 0u);
}

TEST_P(Stats, DepthTestWithoutDepthBufferRunsNoDepthTest) {
  // §4.1.5: with no depth buffer the test always passes: nothing to read or write.
  Context noDepth(W, H, 0, 0);
  ASSERT_TRUE(noDepth.ok());
  gl_compatSetProfile(GetParam());
  gltest::windowOrtho(W, H);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_NEVER);
  gl_compatResetStats();
  fullScreen();
  const GLCompatStats s = gltest::stats();
  EXPECT_EQ(s.depthTests, 0u);
  EXPECT_EQ(s.fragmentsWritten, unsigned(W * H));
  int n = 0;
  for (uint32_t p : noDepth.read()) n += p != 0;
  EXPECT_EQ(n, W * H);
}

TEST_P(Stats, OrthographicDrawHasNoPerspectiveQuads) {
  fullScreen();
  GLCompatStats s = gltest::stats();
  EXPECT_GT(s.quadsShaded, 0u);
  EXPECT_EQ(s.perspectiveQuads, 0u);
  // All w equal but not 1 (glVertex4 with w = 2 under the same ortho): affine in the exact
  // profile. (The llvmpipe profile may divide unless every 1/w is exactly 1: the reference
  // always divides, and x * (1/w) / (1/w) is not always x.)
  if (GetParam() != GL_COMPAT_PROFILE_EXACT) return;
  gl_compatResetStats();
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0, 0);
  glVertex4f(0, 0, 0, 2);
  glColor3f(0, 1, 0);
  glVertex4f(2 * W, 0, 0, 2);
  glColor3f(0, 0, 1);
  glVertex4f(0, 2 * H, 0, 2);
  glEnd();
  s = gltest::stats();
  EXPECT_GT(s.quadsShaded, 0u);
  EXPECT_EQ(s.perspectiveQuads, 0u);
}

TEST_P(Stats, PerspectiveDrawDividesInEveryQuad) {
  perspective();
  glBegin(GL_TRIANGLES);  // receding into the distance: w from 1.5 to 6
  glColor3f(1, 0, 0);
  glVertex3f(-1, -1, -1.5f);
  glColor3f(0, 1, 0);
  glVertex3f(1, -1, -1.5f);
  glColor3f(0, 0, 1);
  glVertex3f(0, 4, -6);
  glEnd();
  const GLCompatStats s = gltest::stats();
  EXPECT_GT(s.perspectiveQuads, 0u);
  EXPECT_EQ(s.perspectiveQuads, s.quadsShaded);
}

TEST_P(Stats, PerspectiveProjectionOfAScreenParallelTriangleIsAffine) {
  // Under glFrustum, but every vertex at the same eye depth: equal w (2), nothing to divide
  // in the exact profile (the llvmpipe profile may divide unless w is 1: see above).
  perspective();
  smoothTriangle(-1, -1, 1, -1, 0, 1, -2);
  GLCompatStats s = gltest::stats();
  EXPECT_GT(s.quadsShaded, 0u);
  if (GetParam() == GL_COMPAT_PROFILE_EXACT) {
    EXPECT_EQ(s.perspectiveQuads, 0u);
  }
  // Flat shading needs no interpolation at all, so not even a receding triangle divides.
  gl_compatResetStats();
  glShadeModel(GL_FLAT);
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0, 0);
  glVertex3f(-1, -1, -1.5f);
  glVertex3f(1, -1, -1.5f);
  glVertex3f(0, 4, -6);
  glEnd();
  s = gltest::stats();
  EXPECT_GT(s.quadsShaded, 0u);
  EXPECT_EQ(s.perspectiveQuads, 0u);
}

TEST_P(Stats, CulledTrianglesCountAndProduceNoFragments) {
  glEnable(GL_CULL_FACE);  // GL_BACK, front = GL_CCW
  smoothTriangle(5, 5, 5, 40, 60, 5);  // clockwise: back-facing
  GLCompatStats s = gltest::stats();
  EXPECT_EQ(s.trianglesIn, 1u);
  EXPECT_EQ(s.trianglesCulled, 1u);
  EXPECT_EQ(s.trianglesRasterized, 0u);
  EXPECT_EQ(s.quadsShaded, 0u);
  EXPECT_EQ(s.fragmentsShaded, 0u);
  EXPECT_EQ(s.fragmentsWritten, 0u);
  EXPECT_EQ(drawn(), 0);

  gl_compatResetStats();
  smoothTriangle(5, 5, 60, 5, 5, 40);  // counter-clockwise: front-facing, drawn
  s = gltest::stats();
  EXPECT_EQ(s.trianglesCulled, 0u);
  EXPECT_EQ(s.trianglesRasterized, 1u);
  EXPECT_GT(s.fragmentsShaded, 0u);

  // GL_CW front faces: the counter-clockwise one is now the back face.
  glClear(GL_COLOR_BUFFER_BIT);
  gl_compatResetStats();
  glFrontFace(GL_CW);
  smoothTriangle(5, 5, 60, 5, 5, 40);
  s = gltest::stats();
  EXPECT_EQ(s.trianglesCulled, 1u);
  EXPECT_EQ(s.fragmentsShaded, 0u);
  glFrontFace(GL_CCW);

  // FRONT_AND_BACK culls everything, including both halves of a quad and clipped pieces.
  gl_compatResetStats();
  glCullFace(GL_FRONT_AND_BACK);
  smoothTriangle(5, 5, 60, 5, 5, 40);
  smoothTriangle(5, 5, 5, 40, 60, 5);
  glRectf(-10, -10, W + 10, H + 10);
  s = gltest::stats();
  EXPECT_EQ(s.trianglesIn, 4u);
  EXPECT_GE(s.trianglesClipped, 1u);
  EXPECT_GE(s.trianglesCulled, 4u);
  EXPECT_EQ(s.trianglesRasterized, 0u);
  EXPECT_EQ(s.fragmentsShaded, 0u);
  EXPECT_EQ(drawn(), 0);
}

TEST_P(Stats, WhollyOutsideTrianglesAreNotRasterized) {
  smoothTriangle(-50, -50, -10, -50, -30, -10);           // left of and below the view
  smoothTriangle(W + 5, 0, W + 50, 0, W + 20, H);         // right of it
  smoothTriangle(0, 0, W, 0, W / 2.0, H / 2.0, 5.0);      // outside the depth range (eye z 5, near -1)
  const GLCompatStats s = gltest::stats();
  EXPECT_EQ(s.trianglesIn, 3u);
  EXPECT_EQ(s.trianglesRasterized, 0u);
  EXPECT_EQ(s.quadsShaded, 0u);
  EXPECT_EQ(drawn(), 0);
  // An inside triangle needs no clipper; one crossing an edge does.
  gl_compatResetStats();
  smoothTriangle(5, 5, 20, 5, 5, 20);
  EXPECT_EQ(gltest::stats().trianglesClipped, 0u);
  gl_compatResetStats();
  smoothTriangle(-5, 5, 20, 5, 5, 20);
  EXPECT_EQ(gltest::stats().trianglesClipped, 1u);
}

TEST_P(Stats, ScissoredPixelsAreNeverShaded) {
  glEnable(GL_SCISSOR_TEST);
  glScissor(10, 7, 5, 3);
  fullScreen();
  const GLCompatStats s = gltest::stats();
  EXPECT_EQ(s.fragmentsShaded, 15u);
  EXPECT_EQ(s.fragmentsWritten, 15u);
  EXPECT_EQ(drawn(), 15);
}

TEST_P(Stats, MaskedOrFailingFragmentsWriteNothing) {
  // All colour channels masked: fragments are shaded (depth is still written), none written.
  glEnable(GL_DEPTH_TEST);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  fullScreen();
  GLCompatStats s = gltest::stats();
  EXPECT_EQ(s.fragmentsShaded, unsigned(W * H));
  EXPECT_EQ(s.fragmentsWritten, 0u);
  EXPECT_EQ(drawn(), 0);
  std::vector<float> z(size_t(W) * H, -1.0f);
  glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_FLOAT, z.data());
  EXPECT_NEAR(z[size_t(H / 2) * W + W / 2], 0.5f, 1e-6f);  // z = 0 -> window depth 0.5

  // GL_NEVER: every fragment tested, none written.
  gl_compatResetStats();
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDepthFunc(GL_NEVER);
  fullScreen();
  s = gltest::stats();
  EXPECT_EQ(s.fragmentsShaded, unsigned(W * H));
  EXPECT_GT(s.depthTests, 0u);
  EXPECT_EQ(s.fragmentsWritten, 0u);
  EXPECT_EQ(drawn(), 0);

  // LESS against the depth just written (0.5): the same depth fails everywhere.
  gl_compatResetStats();
  glDepthFunc(GL_LESS);
  fullScreen();
  EXPECT_EQ(gltest::stats().fragmentsWritten, 0u);
}

TEST_P(Stats, HandCountedTriangleAndRectangle) {
  // Right triangle (10,10) (20,10) (10,20): centres (10.5+i, 10.5+j) with i + j <= 8 (those
  // with i + j = 9 lie on the hypotenuse, a right edge): 45 pixels.
  smoothTriangle(10, 10, 20, 10, 10, 20);
  GLCompatStats s = gltest::stats();
  EXPECT_EQ(s.draws, 1u);
  EXPECT_EQ(s.trianglesIn, 1u);
  EXPECT_EQ(s.trianglesRasterized, 1u);
  EXPECT_EQ(s.trianglesDegenerate, 0u);
  EXPECT_EQ(s.fragmentsShaded, 45u);
  EXPECT_EQ(s.fragmentsWritten, 45u);
  // Quads (2x2, aligned to even pixels) holding at least one: rows 10-11 .. 18-19 hold
  // 5, 4, 3, 2, 1 of them (llvmpipe profile at this odd height, rows 9-10 .. 17-18: the same).
  EXPECT_EQ(s.quadsShaded, 15u);

  // glRect of 10 x 10 at even coordinates: 100 fragments in 25 quads, split over two
  // triangles (quads on the diagonal are shaded by both). In the llvmpipe profile at this odd
  // height quads pair rows from the top (Setup::rowParity: 19/20, 21/22, ..., 29/30): 6 quad
  // rows, 30 quads.
  const unsigned quadRows = GetParam() == GL_COMPAT_PROFILE_LLVMPIPE && H % 2 ? 6u : 5u;
  gl_compatResetStats();
  glRecti(30, 20, 40, 30);
  s = gltest::stats();
  EXPECT_EQ(s.draws, 1u);
  EXPECT_EQ(s.trianglesIn, 2u);
  EXPECT_EQ(s.fragmentsShaded, 100u);
  EXPECT_GE(s.quadsShaded, 5u * quadRows);
  EXPECT_LE(s.quadsShaded, 5u * quadRows + quadRows);
  // A 1-pixel border column and row at the odd right and top edges of the buffer.
  gl_compatResetStats();
  glRecti(W - 1, 0, W, H);
  glRecti(0, H - 1, W - 1, H);
  s = gltest::stats();
  EXPECT_EQ(s.fragmentsShaded, unsigned(H + W - 1));
  EXPECT_TRUE(ctx.guardsIntact());
}

TEST_P(Stats, CountersAccumulateResetAndBelongToTheirContext) {
  fullScreen();
  fullScreen();
  GLCompatStats s = gltest::stats();
  EXPECT_EQ(s.draws, 4u);
  EXPECT_EQ(s.fragmentsShaded, 2u * W * H);
  {
    Context other(16, 16);
    ASSERT_TRUE(other.ok());
    const GLCompatStats o = gltest::stats();
    EXPECT_EQ(o.draws, 0u);
    EXPECT_EQ(o.fragmentsShaded, 0u);
    gl_compatResetStats();
  }
  ctx.makeCurrent();
  s = gltest::stats();
  EXPECT_EQ(s.draws, 4u);  // the other context's reset did not touch these
  gl_compatResetStats();
  s = gltest::stats();
  const GLCompatStats zero{};
  EXPECT_EQ(std::memcmp(&s, &zero, sizeof s), 0);
}

TEST_P(Stats, CountersIncludeEverythingDrawnBeforeTheQuery) {
  // GL_QUADS are held back to be merged with following quads (Context::flushBatch), but a
  // query must see them, and a reset must not move them into the next measurement — as every
  // query and state change flushes them in GL.
  glBegin(GL_QUADS);
  glVertex2f(10, 10);
  glVertex2f(20, 10);
  glVertex2f(20, 20);
  glVertex2f(10, 20);
  glEnd();
  GLCompatStats s{};
  gl_compatGetStats(&s);  // no glFinish in between
  EXPECT_EQ(s.trianglesIn, 2u);
  EXPECT_EQ(s.fragmentsShaded, 100u);

  gl_compatResetStats();
  glBegin(GL_QUADS);
  glVertex2f(30, 10);
  glVertex2f(40, 10);
  glVertex2f(40, 20);
  glVertex2f(30, 20);
  glEnd();
  gl_compatResetStats();  // the quad was drawn before this reset
  s = gltest::stats();
  EXPECT_EQ(s.trianglesIn, 0u);
  EXPECT_EQ(s.fragmentsShaded, 0u);
}

INSTANTIATE_TEST_SUITE_P(Profiles, Stats, gltest::kProfiles, gltest::profileName);

}  // namespace

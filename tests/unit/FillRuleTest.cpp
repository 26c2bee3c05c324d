// tests/unit/FillRuleTest.cpp — proves the coverage rule of SPEC_NOTES 5.1 (llvmpipe's, GL 1.5
// §3.5.1): a pixel is covered when its centre is inside the triangle after the vertices snap to
// 1/256 pixel; a centre exactly on an edge belongs to the triangle whose interior is to its
// right (left edges) or above it (bottom edges), so top and right edges are out and a centre on
// an edge shared by two triangles is drawn exactly once. The cases are computed by hand with
// glOrtho(0,W,0,H,-1,1), where object coordinates are window coordinates (W and H are powers
// of two, so the transform is exact); a last test compares random lattice triangles with an
// exact evaluation of the rule.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "GLTestUtil.h"

namespace {

using gltest::Context;
using gltest::rgba;

constexpr int W = 64, H = 64;
const uint32_t kRed = rgba(255, 0, 0), kGreen = rgba(0, 255, 0), kBlue = rgba(0, 0, 255);

class FillRule : public ::testing::TestWithParam<GLCompatProfile> {
 protected:
  void SetUp() override {
    ASSERT_TRUE(ctx.ok());
    gl_compatSetProfile(GetParam());
    gltest::windowOrtho(W, H);
    glShadeModel(GL_FLAT);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
  }
  static void colour(uint32_t c) { glColor4ub(gltest::channel(c, 0), gltest::channel(c, 1), gltest::channel(c, 2), 255); }
  static void tri(uint32_t c, double x0, double y0, double x1, double y1, double x2, double y2) {
    colour(c);
    glBegin(GL_TRIANGLES);
    glVertex2d(x0, y0);
    glVertex2d(x1, y1);
    glVertex2d(x2, y2);
    glEnd();
  }
  // Pixels (x, y) with x in [x0, x1) and y in [y0, y1) are `inside`, all others `outside`.
  void expectRect(const std::vector<uint32_t>& img, int x0, int y0, int x1, int y1, uint32_t inside,
                  uint32_t outside = 0) {
    int bad = 0;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        const bool in = x >= x0 && x < x1 && y >= y0 && y < y1;
        const uint32_t want = in ? inside : outside;
        if (img[size_t(y) * W + size_t(x)] != want && ++bad <= 10)
          ADD_FAILURE() << "pixel (" << x << "," << y << ") is " << std::hex << img[size_t(y) * W + size_t(x)]
                        << ", want " << want;
      }
    EXPECT_EQ(bad, 0);
  }
  static int count(const std::vector<uint32_t>& img, uint32_t c) {
    int n = 0;
    for (uint32_t p : img) n += p == c;
    return n;
  }
  static uint32_t at(const std::vector<uint32_t>& img, int x, int y) { return img[size_t(y) * W + size_t(x)]; }
  Context ctx{W, H};
};

TEST_P(FillRule, SquareOnPixelCentresTakesLeftAndBottomEdges) {
  // Corners at centres (10.5,10.5)-(20.5,20.5): the centres on the left (x = 10.5) and bottom
  // (y = 10.5) edges are in, those on the right (x = 20.5) and top (y = 20.5) edges are out.
  tri(kRed, 10.5, 10.5, 20.5, 10.5, 20.5, 20.5);
  tri(kRed, 10.5, 10.5, 20.5, 20.5, 10.5, 20.5);
  expectRect(ctx.read(), 10, 10, 20, 20, kRed);
  glClear(GL_COLOR_BUFFER_BIT);
  // The same as one GL_QUADS and as glRect: the rule does not depend on how it is assembled.
  colour(kGreen);
  glBegin(GL_QUADS);
  glVertex2f(10.5f, 10.5f);
  glVertex2f(20.5f, 10.5f);
  glVertex2f(20.5f, 20.5f);
  glVertex2f(10.5f, 20.5f);
  glEnd();
  expectRect(ctx.read(), 10, 10, 20, 20, kGreen);
  glClear(GL_COLOR_BUFFER_BIT);
  colour(kBlue);
  glRectf(10.5f, 10.5f, 20.5f, 20.5f);
  expectRect(ctx.read(), 10, 10, 20, 20, kBlue);
}

TEST_P(FillRule, SquareOnIntegerCornersCoversExactlyItsPixels) {
  tri(kRed, 10, 10, 20, 10, 20, 20);
  tri(kRed, 10, 10, 20, 20, 10, 20);
  const auto img = ctx.read();
  expectRect(img, 10, 10, 20, 20, kRed);
  EXPECT_EQ(count(img, kRed), 100);
}

TEST_P(FillRule, WindingDoesNotChangeCoverage) {
  // Clockwise vertex order (no culling): the same pixels, ties resolved the same way.
  tri(kRed, 10.5, 10.5, 20.5, 20.5, 20.5, 10.5);
  tri(kRed, 10.5, 10.5, 10.5, 20.5, 20.5, 20.5);
  expectRect(ctx.read(), 10, 10, 20, 20, kRed);
}

TEST_P(FillRule, CentreOnSharedDiagonalBelongsToExactlyOneTriangle) {
  // Diagonal of slope +1 through the centres (10.5+i, 10.5+i): it is the left edge of the
  // lower-right triangle (red), which takes them; it is the right edge of the upper-left one.
  tri(kRed, 10.5, 10.5, 20.5, 10.5, 20.5, 20.5);
  tri(kGreen, 10.5, 10.5, 20.5, 20.5, 10.5, 20.5);
  auto img = ctx.read();
  for (int i = 0; i < 10; ++i) EXPECT_EQ(at(img, 10 + i, 10 + i), kRed) << "diagonal centre " << i;
  EXPECT_EQ(count(img, kRed), 55);    // x >= y within the 10x10 block
  EXPECT_EQ(count(img, kGreen), 45);  // x < y
  // Drawn in the other order, each triangle takes the same pixels (nothing drawn twice).
  glClear(GL_COLOR_BUFFER_BIT);
  tri(kGreen, 10.5, 10.5, 20.5, 20.5, 10.5, 20.5);
  tri(kRed, 10.5, 10.5, 20.5, 10.5, 20.5, 20.5);
  const auto img2 = ctx.read();
  EXPECT_EQ(img2, img);

  // Slope -1 through (10.5+i, 19.5-i)... the anti-diagonal from (10.5,20.5) to (20.5,10.5):
  // the bottom-left edge of the upper-right triangle (blue) takes its centres.
  glClear(GL_COLOR_BUFFER_BIT);
  tri(kRed, 10.5, 10.5, 20.5, 10.5, 10.5, 20.5);
  tri(kBlue, 20.5, 10.5, 20.5, 20.5, 10.5, 20.5);
  img = ctx.read();
  for (int i = 1; i < 10; ++i) EXPECT_EQ(at(img, 10 + i, 20 - i), kBlue) << "anti-diagonal centre " << i;
  EXPECT_EQ(count(img, kRed), 55);   // x + y < 30 within the block
  EXPECT_EQ(count(img, kBlue), 45);  // x + y >= 30 (x, y <= 19)
  EXPECT_EQ(count(img, kRed) + count(img, kBlue), 100);
}

TEST_P(FillRule, SharedEdgeOfAnySlopeIsDrawnOnce) {
  // Two triangles sharing the edge (5.5,3.5)-(45.5,23.5), which passes through a pixel centre
  // every 2 pixels: drawn separately, their pixel sets are disjoint; together they cover the
  // union exactly once.
  const double a[2] = {5.5, 3.5}, b[2] = {45.5, 23.5}, below[2] = {50.25, 1.75}, above[2] = {2.5, 40.5};
  tri(kRed, a[0], a[1], below[0], below[1], b[0], b[1]);
  const auto imgRed = ctx.read();
  glClear(GL_COLOR_BUFFER_BIT);
  tri(kGreen, a[0], a[1], b[0], b[1], above[0], above[1]);
  const auto imgGreen = ctx.read();
  int both = 0, onEdge = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const bool r = at(imgRed, x, y) == kRed, g = at(imgGreen, x, y) == kGreen;
      both += r && g;
      // Centres exactly on the shared edge: 2 * (y + 0.5 - 3.5) == x + 0.5 - 5.5.
      if (2 * (2 * y + 1 - 7) == 2 * x + 1 - 11 && x >= 5 && x < 45) {
        ++onEdge;
        EXPECT_NE(r, g) << "edge centre (" << x << "," << y << ")";
        // The edge is the bottom-right boundary of the green (upper-left) triangle, which is
        // its right side: the red triangle, whose interior is to the right, owns it.
        EXPECT_TRUE(r) << "edge centre (" << x << "," << y << ")";
      }
    }
  EXPECT_EQ(both, 0);
  EXPECT_EQ(onEdge, 20);
}

TEST_P(FillRule, SliversThinnerThanASubpixelDrawNothing) {
  gl_compatResetStats();
  // Heights 0.001 and 0.0015 px: every vertex snaps to the row y = 10.5, so the triangle has
  // zero area on the 1/256 lattice and is dropped, although unsnapped it contains the centres
  // (x + 0.5, 10.5) for x in 25..59.
  tri(kRed, 0.5, 10.5 - 0.001, 60.5, 10.5 - 0.001, 60.5, 10.5 + 0.0015);
  // A vertical one, 0.0019 px wide (under half a subpixel: both x snap to 20.5).
  tri(kRed, 20.5, 2.5, 20.5 + 0.0019, 2.5, 20.5, 50.5);
  EXPECT_EQ(count(ctx.read(), kRed), 0);
  const GLCompatStats s = gltest::stats();
  EXPECT_EQ(s.trianglesIn, 2u);
  EXPECT_EQ(s.trianglesDegenerate, 2u);
  EXPECT_EQ(s.fragmentsShaded, 0u);
}

TEST_P(FillRule, OneSubpixelWideSliverCoversItsLeftEdgeCentres) {
  // (10.5,10.5), (10.5+1/256,10.5), (10.5,30.5): the left edge x = 10.5 is in, so column 10
  // rows 10..29 are covered; the apex (10.5,30.5) lies on the right edge and is out.
  tri(kRed, 10.5, 10.5, 10.5 + 1.0 / 256, 10.5, 10.5, 30.5);
  const auto img = ctx.read();
  expectRect(img, 10, 10, 11, 30, kRed);
  EXPECT_EQ(count(img, kRed), 20);
}

TEST_P(FillRule, SnappingRoundsToTheNearestSubpixel) {
  // A left edge 0.0015 px right of the centres x = 10.5 snaps back onto them (in); one
  // 0.0025 px right snaps to 10.5 + 1/256 (out). Bottom edges likewise.
  tri(kRed, 10.5015, 10.5015, 20, 10.5015, 20, 20);
  tri(kRed, 10.5015, 10.5015, 20, 20, 10.5015, 20);
  expectRect(ctx.read(), 10, 10, 20, 20, kRed);
  glClear(GL_COLOR_BUFFER_BIT);
  tri(kRed, 10.5025, 10.5025, 20, 10.5025, 20, 20);
  tri(kRed, 10.5025, 10.5025, 20, 20, 10.5025, 20);
  expectRect(ctx.read(), 11, 11, 20, 20, kRed);
}

TEST_P(FillRule, VertexOnPixelCentre) {
  // Right angle at the centre (10.5,10.5): on the bottom and left edges, so in. The vertices
  // (30.5,10.5) and (10.5,30.5) lie on the hypotenuse, a right edge: out. Row 10 + j covers
  // columns 10 .. 29 - j: 20 + 19 + ... + 1 = 210 pixels.
  tri(kRed, 10.5, 10.5, 30.5, 10.5, 10.5, 30.5);
  auto img = ctx.read();
  EXPECT_EQ(at(img, 10, 10), kRed);
  EXPECT_EQ(at(img, 29, 10), kRed);
  EXPECT_EQ(at(img, 30, 10), 0u);
  EXPECT_EQ(at(img, 10, 29), kRed);
  EXPECT_EQ(at(img, 10, 30), 0u);
  EXPECT_EQ(at(img, 20, 9), 0u);
  EXPECT_EQ(at(img, 9, 20), 0u);
  EXPECT_EQ(count(img, kRed), 210);
  for (int j = 0; j < 20; ++j)
    for (int i = 0; i < 20; ++i) EXPECT_EQ(at(img, 10 + i, 10 + j), i + j < 20 ? kRed : 0u) << i << "," << j;

  // Apex down at the centre (20.5,10.5): it lies on a left edge (in) and a right edge (out),
  // so it is out; the top edge y = 20.5 is out. Row 10 + k (k = 1..9) covers 2k pixels.
  glClear(GL_COLOR_BUFFER_BIT);
  tri(kGreen, 20.5, 10.5, 30.5, 20.5, 10.5, 20.5);
  img = ctx.read();
  EXPECT_EQ(at(img, 20, 10), 0u);
  EXPECT_EQ(count(img, kGreen), 90);
  for (int k = 1; k < 10; ++k) {
    EXPECT_EQ(at(img, 20 - k, 10 + k), kGreen) << k;
    EXPECT_EQ(at(img, 19 + k, 10 + k), kGreen) << k;
    EXPECT_EQ(at(img, 21 - k - 2, 10 + k), 0u) << k;
    EXPECT_EQ(at(img, 20 + k, 10 + k), 0u) << k;
  }

  // Apex up at (20.5,30.5) over the base y = 20.5 (a bottom edge: in): the apex lies on a
  // right edge (out). Row 20 + k (k = 0..9) covers columns 10+k .. 29-k: 20 - 2k pixels.
  glClear(GL_COLOR_BUFFER_BIT);
  tri(kBlue, 10.5, 20.5, 30.5, 20.5, 20.5, 30.5);
  img = ctx.read();
  EXPECT_EQ(at(img, 20, 30), 0u);
  EXPECT_EQ(at(img, 10, 20), kBlue);
  EXPECT_EQ(at(img, 30, 20), 0u);
  EXPECT_EQ(count(img, kBlue), 110);
}

TEST_P(FillRule, TopAndRightEdgesAreExcluded) {
  // A triangle whose top edge (y = 40.5) and right edge (x = 40.5) both pass through centres:
  // (40.5,20.5), (40.5,40.5), (20.5,40.5). Neither edge's centres are drawn; the third edge
  // (from (20.5,40.5) down to (40.5,20.5)) is its bottom-left edge and takes its centres.
  tri(kRed, 40.5, 20.5, 40.5, 40.5, 20.5, 40.5);
  const auto img = ctx.read();
  for (int i = 0; i <= 20; ++i) {
    EXPECT_EQ(at(img, 20 + i, 40), 0u) << "top edge centre " << i;
    EXPECT_EQ(at(img, 40, 20 + i), 0u) << "right edge centre " << i;
  }
  for (int i = 1; i < 20; ++i) EXPECT_EQ(at(img, 20 + i, 40 - i), kRed) << "bottom-left edge centre " << i;
  EXPECT_EQ(at(img, 39, 39), kRed);
  // Rows 21..39: row 20 + k covers columns 40 - k .. 39: k pixels; 1 + ... + 19 = 190.
  EXPECT_EQ(count(img, kRed), 190);
}

TEST_P(FillRule, HorizontalEdgesBottomInTopOut) {
  // Two triangles stacked on a horizontal edge through the centres y = 30.5: the upper one
  // (for which it is the bottom edge) owns the row.
  tri(kRed, 10.5, 20.5, 40.5, 30.5, 10.5, 30.5);    // below: the edge is its top
  tri(kGreen, 10.5, 30.5, 40.5, 30.5, 10.5, 40.5);  // above: the edge is its bottom
  const auto img = ctx.read();
  for (int x = 10; x < 40; ++x) EXPECT_EQ(at(img, x, 30), kGreen) << x;
  EXPECT_EQ(at(img, 40, 30), 0u);  // the shared right end: a right-edge vertex of both
}

// Exact evaluation of the rule on the 1/256 lattice, independent of the rasterizer's code
// structure: a centre is in if it is strictly inside every edge, or on an edge whose interior
// lies to its right (a left edge, going down counter-clockwise) or above it (a bottom edge).
bool oracleCovers(const int64_t X[3], const int64_t Y[3], int px, int py) {
  const int64_t area = (X[1] - X[0]) * (Y[2] - Y[0]) - (X[2] - X[0]) * (Y[1] - Y[0]);
  if (area == 0) return false;
  const int o[3] = {0, area > 0 ? 1 : 2, area > 0 ? 2 : 1};
  const int64_t cx = int64_t(px) * 256, cy = int64_t(py) * 256;  // centre in snapped units
  for (int k = 0; k < 3; ++k) {
    const int a = o[k], b = o[(k + 1) % 3];
    const int64_t dx = X[b] - X[a], dy = Y[b] - Y[a];
    const int64_t e = dx * (cy - Y[a]) - dy * (cx - X[a]);  // > 0: left of a->b, inside
    if (e > 0) continue;
    if (e < 0) return false;
    const bool leftEdge = dy < 0, bottomEdge = dy == 0 && dx > 0;
    if (!leftEdge && !bottomEdge) return false;
  }
  return true;
}

TEST_P(FillRule, RandomLatticeTrianglesMatchTheExactRule) {
  // Vertices on the 1/256 grid (snapping is then exact), half of them on pixel centres or
  // integer corners so ties are frequent; both windings.
  gltest::Rng rng(2024);
  int mismatches = 0, tiesSeen = 0;
  for (int t = 0; t < 400 && mismatches < 10; ++t) {
    double x[3], y[3];
    int64_t X[3], Y[3];
    for (int i = 0; i < 3; ++i) {
      int sx = rng.below(60 * 256) + 2 * 256, sy = rng.below(60 * 256) + 2 * 256;
      if (rng.below(2) == 0) {
        sx &= ~127;
        sy &= ~127;
      }
      x[i] = sx / 256.0;
      y[i] = sy / 256.0;
      X[i] = sx - 128;  // round((x - 0.5) * 256), exact here
      Y[i] = sy - 128;
    }
    glClear(GL_COLOR_BUFFER_BIT);
    tri(kRed, x[0], y[0], x[1], y[1], x[2], y[2]);
    const auto img = ctx.read();
    for (int py = 0; py < H; ++py)
      for (int px = 0; px < W; ++px) {
        const bool want = oracleCovers(X, Y, px, py);
        const bool got = at(img, px, py) == kRed;
        if (want != got && ++mismatches <= 10)
          ADD_FAILURE() << "triangle " << t << " (" << x[0] << "," << y[0] << ") (" << x[1] << "," << y[1] << ") ("
                        << x[2] << "," << y[2] << "): pixel (" << px << "," << py << ") got " << got;
        // Count centres exactly on an edge (within the segment), to know ties were exercised.
        const int64_t cx = int64_t(px) * 256, cy = int64_t(py) * 256;
        for (int k = 0; k < 3; ++k) {
          const int a = k, b = (k + 1) % 3;
          const bool onLine = (X[b] - X[a]) * (cy - Y[a]) - (Y[b] - Y[a]) * (cx - X[a]) == 0;
          const bool inBox = cx >= std::min(X[a], X[b]) && cx <= std::max(X[a], X[b]) &&
                             cy >= std::min(Y[a], Y[b]) && cy <= std::max(Y[a], Y[b]);
          tiesSeen += onLine && inBox;
        }
      }
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(tiesSeen, 100);
}

INSTANTIATE_TEST_SUITE_P(Profiles, FillRule, gltest::kProfiles, gltest::profileName);

}  // namespace

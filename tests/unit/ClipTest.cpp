// tests/unit/ClipTest.cpp — proves clipping (GL 1.5 §2.11, SPEC_NOTES 5.7) keeps the unclipped
// triangle's meaning: at the cut points attributes are lerped in clip space, so the colour of a
// pixel near a near-plane cut equals a double-precision perspective-correct evaluation of the
// whole triangle within 1/255 (and its depth the exact depth); triangles with a vertex behind
// the eye (w < 0) or at ±1e6 draw exactly the analytic coverage without NaNs; NaN/Inf vertices
// discard their primitive (counted in trianglesDegenerate) and nothing is written outside the
// buffer; a user clip plane halves a quad exactly.
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <limits>
#include <vector>

#include "GLTestUtil.h"

namespace {

using gltest::Context;
using gltest::rgba;

// The reference: a triangle given by clip-space vertices V[i] = (x, y, z, w) and colours C[i].
// A point of NDC (X, Y) is the projection of sum mu_i V_i with sum mu_i (x_i, y_i, w_i) =
// (X, Y, 1); it is on the triangle (and in front of the eye) iff every mu_i >= 0, and inside
// the view volume iff also -1 <= sum mu_i z_i <= 1. Its colour is the perspective-correct
// sum mu_i C_i / sum mu_i.
struct Eval {
  bool inside = false;
  double rgb[3] = {0, 0, 0};
  double zNdc = 0;
};

struct HomTriangle {
  double V[3][4];
  double C[3][3];

  Eval at(double X, double Y) const {
    // Solve M mu = (X, Y, 1) by Cramer's rule, M's columns (x_i, y_i, w_i).
    const double m[3][3] = {{V[0][0], V[1][0], V[2][0]}, {V[0][1], V[1][1], V[2][1]}, {V[0][3], V[1][3], V[2][3]}};
    const double r[3] = {X, Y, 1.0};
    auto det3 = [](const double a[3][3]) {
      return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
             a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
    };
    const double d = det3(m);
    Eval e;
    if (d == 0) return e;
    double mu[3];
    for (int k = 0; k < 3; ++k) {
      double a[3][3];
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) a[i][j] = j == k ? r[i] : m[i][j];
      mu[k] = det3(a) / d;
    }
    const double sum = mu[0] + mu[1] + mu[2];
    e.zNdc = mu[0] * V[0][2] + mu[1] * V[1][2] + mu[2] * V[2][2];
    e.inside = mu[0] >= 0 && mu[1] >= 0 && mu[2] >= 0 && sum > 0 && e.zNdc >= -1 && e.zNdc <= 1;
    for (int c = 0; c < 3; ++c) e.rgb[c] = (mu[0] * C[0][c] + mu[1] * C[1][c] + mu[2] * C[2][c]) / sum;
    return e;
  }

  // 1 inside, 0 outside, -1 within `slack` pixels of the boundary (not judged).
  int classify(int px, int py, int w, int h, double slack = 0.02) const {
    const double X = (px + 0.5) * 2.0 / w - 1.0, Y = (py + 0.5) * 2.0 / h - 1.0;
    const double sx = slack * 2.0 / w, sy = slack * 2.0 / h;
    const bool c = at(X, Y).inside;
    const double off[8][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {1, -1}, {-1, 1}, {-1, -1}};
    for (const auto& o : off)
      if (at(X + o[0] * sx, Y + o[1] * sy).inside != c) return -1;
    return c ? 1 : 0;
  }

  void draw() const {
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 3; ++i) {
      glColor3d(C[i][0], C[i][1], C[i][2]);
      glVertex4d(V[i][0], V[i][1], V[i][2], V[i][3]);
    }
    glEnd();
  }
};

struct Comparison {
  int judgedIn = 0, judgedOut = 0, coverageErrors = 0, colourErrors = 0, maxColourDiff = 0;
};

// Compares the buffer (cleared to 0) with the reference: coverage away from the boundary, and
// the colour of every drawn pixel (within `tolerance` of round(255 * reference)).
Comparison compare(const HomTriangle& t, const std::vector<uint32_t>& img, int w, int h, int tolerance = 1) {
  Comparison r;
  for (int py = 0; py < h; ++py)
    for (int px = 0; px < w; ++px) {
      const uint32_t p = img[size_t(py) * size_t(w) + size_t(px)];
      const bool drawn = p != 0;
      const int cls = t.classify(px, py, w, h);
      if (cls == 1) ++r.judgedIn;
      if (cls == 0) ++r.judgedOut;
      if ((cls == 1 && !drawn) || (cls == 0 && drawn)) {
        if (++r.coverageErrors <= 5)
          ADD_FAILURE() << "pixel (" << px << "," << py << ") drawn " << drawn << ", reference inside " << cls;
      }
      if (!drawn) continue;
      const Eval e = t.at((px + 0.5) * 2.0 / w - 1.0, (py + 0.5) * 2.0 / h - 1.0);
      for (int c = 0; c < 3; ++c) {
        const double want = std::nearbyint(std::clamp(e.rgb[c], 0.0, 1.0) * 255.0);
        const int diff = int(std::fabs(double(gltest::channel(p, c)) - want));
        r.maxColourDiff = std::max(r.maxColourDiff, diff);
        if (diff > tolerance && ++r.colourErrors <= 5)
          ADD_FAILURE() << "pixel (" << px << "," << py << ") channel " << c << " is " << int(gltest::channel(p, c))
                        << ", reference " << want;
      }
    }
  return r;
}

class Clip : public ::testing::TestWithParam<GLCompatProfile> {
 protected:
  static constexpr int W = 128, H = 128;
  void SetUp() override {
    ASSERT_TRUE(ctx.ok());
    gl_compatSetProfile(GetParam());
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  }
  int drawnCount() const {
    int n = 0;
    for (uint32_t p : ctx.read()) n += p != 0;
    return n;
  }
  Context ctx{W, H};
};

// Draws the object-space triangle `obj` with colours `col` under the current matrices, and
// compares it with the reference built from the same (float) matrices in double precision:
// coverage, colour (1/255) and depth (1e-5) of every pixel. Returns how many drawn pixels lie
// within `band` in NDC depth of zCut.
int drawAndCompare(const Context& ctx, int w, int h, const double obj[3][3], const double col[3][3], double zCut,
                   double band = 0.1) {
  double mv[16], pr[16];
  glGetDoublev(GL_MODELVIEW_MATRIX, mv);
  glGetDoublev(GL_PROJECTION_MATRIX, pr);
  HomTriangle t{};
  for (int i = 0; i < 3; ++i) {
    double eye[4], v[4] = {obj[i][0], obj[i][1], obj[i][2], 1.0};
    for (int r = 0; r < 4; ++r) eye[r] = mv[r] * v[0] + mv[4 + r] * v[1] + mv[8 + r] * v[2] + mv[12 + r] * v[3];
    for (int r = 0; r < 4; ++r) t.V[i][r] = pr[r] * eye[0] + pr[4 + r] * eye[1] + pr[8 + r] * eye[2] + pr[12 + r] * eye[3];
    for (int c = 0; c < 3; ++c) t.C[i][c] = col[i][c];
  }
  glEnable(GL_DEPTH_TEST);  // so depth is written (LESS against the cleared 1.0 always passes)
  gl_compatResetStats();
  glBegin(GL_TRIANGLES);
  for (int i = 0; i < 3; ++i) {
    glColor3dv(col[i]);
    glVertex3dv(obj[i]);
  }
  glEnd();
  const GLCompatStats s = gltest::stats();
  EXPECT_EQ(s.trianglesClipped, 1u);
  EXPECT_GE(s.trianglesRasterized, 2u);  // a cut triangle is at least a quadrilateral

  const auto img = ctx.read();
  const Comparison r = compare(t, img, w, h);
  EXPECT_EQ(r.coverageErrors, 0);
  EXPECT_EQ(r.colourErrors, 0) << "max difference " << r.maxColourDiff;
  EXPECT_GT(r.judgedIn, 1000);

  std::vector<float> depth(size_t(w) * size_t(h), -1.0f);
  glReadPixels(0, 0, w, h, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
  int nearCut = 0, depthErrors = 0;
  double maxDepthDiff = 0;
  for (int py = 0; py < h; ++py)
    for (int px = 0; px < w; ++px) {
      const size_t i = size_t(py) * size_t(w) + size_t(px);
      if (img[i] == 0) continue;
      const Eval e = t.at((px + 0.5) * 2.0 / w - 1.0, (py + 0.5) * 2.0 / h - 1.0);
      const double diff = std::fabs(depth[i] - (e.zNdc + 1) / 2);
      maxDepthDiff = std::max(maxDepthDiff, diff);
      depthErrors += diff > 1e-5;
      nearCut += std::fabs(e.zNdc - zCut) < band;
    }
  EXPECT_EQ(depthErrors, 0) << "max depth difference " << maxDepthDiff;
  return nearCut;
}

TEST_P(Clip, NearPlaneCutMatchesPerspectiveCorrectEvaluation) {
  // glFrustum(-1,1,-1,1,1,10); eye-space vertices A, B beyond the near plane and C between the
  // eye and the near plane (z = -0.5): the near plane cuts the triangle.
  glMatrixMode(GL_PROJECTION);
  glFrustum(-1, 1, -1, 1, 1, 10);
  glMatrixMode(GL_MODELVIEW);
  const double eye[3][3] = {{-1.5, -1.5, -2.0}, {2.4, -1.8, -3.0}, {0.1, 0.3, -0.5}};
  const double col[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  EXPECT_GT(drawAndCompare(ctx, W, H, eye, col, -1.0), 50);  // pixels next to the cut were judged
}

TEST_P(Clip, FarPlaneCutMatchesPerspectiveCorrectEvaluation) {
  glMatrixMode(GL_PROJECTION);
  glFrustum(-1, 1, -1, 1, 1, 10);
  glMatrixMode(GL_MODELVIEW);
  const double eye[3][3] = {{-1, -1, -3}, {1.5, -1, -4}, {0.5, 8, -16}};  // C beyond the far plane
  const double col[3][3] = {{1, 1, 0}, {0, 1, 1}, {1, 0, 1}};
  EXPECT_GT(drawAndCompare(ctx, W, H, eye, col, 1.0), 50);
}

TEST_P(Clip, SideAndNearPlaneCutsUnderARotatedView) {
  // One vertex far off to the left, one in front of the near plane; the view is turned, so
  // the cut points are at arbitrary clip coordinates.
  glMatrixMode(GL_PROJECTION);
  gluPerspective(70, 1, 0.5, 30);
  glMatrixMode(GL_MODELVIEW);
  glRotated(25, 0, 1, 0);
  glRotated(-10, 1, 0, 0);
  const double obj[3][3] = {{-9, -1, -3}, {1.5, -1.2, -2.5}, {0.3, 0.8, -0.2}};
  const double col[3][3] = {{0.9, 0.1, 0.2}, {0.1, 0.8, 0.3}, {0.2, 0.3, 1.0}};
  // (Near 0.5, far 30: NDC depth rises from -1 to -0.5 within 0.17 of the near plane.)
  EXPECT_GT(drawAndCompare(ctx, W, H, obj, col, -1.0, 0.5), 50);
}

TEST_P(Clip, HugeCoordinatesMatchAnalyticCoverage) {
  // Identity matrices: vertices are clip coordinates. Base corners at x = ±1e6, apex (0, 0.5):
  // inside the viewport the edges to the apex are 1e-6 from horizontal, so rows whose centre
  // lies in y_ndc (-0.5, 0.5) are drawn, full width: rows 32..95.
  const HomTriangle t{{{-1e6, -0.5, 0, 1}, {1e6, -0.5, 0, 1}, {0, 0.5, 0, 1}}, {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  t.draw();
  const auto img = ctx.read();
  int n = 0, wrong = 0;
  for (int py = 0; py < H; ++py)
    for (int px = 0; px < W; ++px) {
      const bool drawn = img[size_t(py) * W + size_t(px)] != 0;
      n += drawn;
      wrong += drawn != (py >= 32 && py < 96);
    }
  EXPECT_EQ(wrong, 0);
  EXPECT_EQ(n, W * 64);
  const Comparison r = compare(t, img, W, H);
  EXPECT_EQ(r.coverageErrors, 0);
  EXPECT_EQ(r.colourErrors, 0) << "max difference " << r.maxColourDiff;
}

TEST_P(Clip, VertexBehindTheEyeMatchesAnalyticCoverage) {
  // V2 has w = -1. The visible part of the homogeneous triangle projects to the region above
  // y = -0.5 and above the rays y = -x - 1 and y = x - 1 (in NDC): an unbounded region, which
  // the clipper must cut to the viewport without wrapping through infinity.
  const HomTriangle t{{{-0.5, -0.5, 0, 1}, {0.5, -0.5, 0, 1}, {0, 1, 0, -1}}, {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  gl_compatResetStats();
  t.draw();
  const auto img = ctx.read();
  const Comparison r = compare(t, img, W, H);
  EXPECT_EQ(r.coverageErrors, 0);
  EXPECT_EQ(r.colourErrors, 0) << "max difference " << r.maxColourDiff;
  EXPECT_GT(r.judgedIn, 9000);
  EXPECT_GT(r.judgedOut, 2000);
  // Hand check of the shape: the top row is full, the bottom-left corner is empty, the middle
  // of row 40 (y_ndc = -0.367) is drawn while its ends (below y = -x - 1 there) are not.
  EXPECT_NE(img[size_t(H - 1) * W + 0], 0u);
  EXPECT_NE(img[size_t(H - 1) * W + W - 1], 0u);
  EXPECT_EQ(img[0], 0u);
  EXPECT_NE(img[size_t(40) * W + 64], 0u);
  EXPECT_EQ(img[size_t(40) * W + 2], 0u);
  EXPECT_EQ(img[size_t(40) * W + W - 3], 0u);
  EXPECT_EQ(gltest::stats().trianglesDegenerate, 0u);
}

TEST_P(Clip, VertexBehindTheEyeWithHugeBase) {
  // w < 0 at the apex and base corners at ±1e6: everything above y_ndc = -0.5 (rows 32..127).
  const HomTriangle t{{{-1e6, -0.5, 0, 1}, {1e6, -0.5, 0, 1}, {0, 1, 0, -1}}, {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  t.draw();
  const auto img = ctx.read();
  int n = 0, wrong = 0;
  for (int py = 0; py < H; ++py)
    for (int px = 0; px < W; ++px) {
      const bool drawn = img[size_t(py) * W + size_t(px)] != 0;
      n += drawn;
      wrong += drawn != (py >= 32);
    }
  EXPECT_EQ(wrong, 0);
  EXPECT_EQ(n, W * 96);
  const Comparison r = compare(t, img, W, H);
  EXPECT_EQ(r.coverageErrors, 0);
  EXPECT_EQ(r.colourErrors, 0) << "max difference " << r.maxColourDiff;
}

TEST_P(Clip, ExtremeFiniteCoordinatesDoNotCrashOrStray) {
  // ±FLT_MAX: the clipper's differences overflow to infinity. Whatever it then decides, it must
  // not crash, write outside the buffer, or draw outside the triangle's analytic coverage.
  const float big = FLT_MAX;
  const HomTriangle t{{{-big, -0.5, 0, 1}, {big, -0.5, 0, 1}, {0, 0.5, 0, 1}}, {{1, 1, 1}, {1, 1, 1}, {1, 1, 1}}};
  t.draw();
  // And one with a huge w beside ordinary vertices: apex (0, FLT_MAX, 0, FLT_MAX) is NDC (0, 1).
  const HomTriangle t2{{{-0.5, -0.5, 0, 1}, {0.5, -0.5, 0, 1}, {0, big, 0, big}}, {{1, 1, 1}, {1, 1, 1}, {1, 1, 1}}};
  t2.draw();
  glFinish();
  EXPECT_TRUE(ctx.guardsIntact());
  const auto img = ctx.read();
  int stray = 0;
  for (int py = 0; py < H; ++py)
    for (int px = 0; px < W; ++px)
      if (img[size_t(py) * W + size_t(px)] != 0) stray += t.classify(px, py, W, H) == 0 && t2.classify(px, py, W, H) == 0;
  EXPECT_EQ(stray, 0);
}

TEST_P(Clip, NanAndInfVerticesDiscardThePrimitive) {
  gltest::windowOrtho(W, H);
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  const float bad[][4] = {{nan, 10, 0, 1}, {10, inf, 0, 1}, {10, 10, -inf, 1}, {10, 10, 0, nan},
                          {-inf, 10, 0, 1}, {10, 10, 0, inf}, {nan, nan, nan, nan}};
  gl_compatResetStats();
  glColor3f(1, 1, 1);
  for (const auto& v : bad) {
    glBegin(GL_TRIANGLES);
    glVertex2f(5, 5);
    glVertex4fv(v);
    glVertex2f(100, 60);
    glEnd();
  }
  // The bad vertex first and last too, under a non-trivial transform.
  glPushMatrix();
  glRotatef(30, 0, 0, 1);
  glBegin(GL_TRIANGLES);
  glVertex2f(nan, 0);
  glVertex2f(100, 5);
  glVertex2f(50, 80);
  glVertex2f(5, 5);
  glVertex2f(100, 5);
  glVertex3f(50, 80, inf);
  glEnd();
  glPopMatrix();
  GLCompatStats s = gltest::stats();
  const unsigned long long nBad = std::size(bad) + 2;
  EXPECT_EQ(s.trianglesIn, nBad);
  EXPECT_EQ(s.trianglesDegenerate, nBad);
  EXPECT_EQ(s.trianglesRasterized, 0u);
  EXPECT_EQ(s.fragmentsShaded, 0u);
  EXPECT_EQ(drawnCount(), 0);
  EXPECT_TRUE(ctx.guardsIntact());
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));

  // In a strip only the triangles that use the bad vertex v3 go: (v0,v1,v2) and (v4,v5,v6)
  // draw; (v2,v1,v3), (v2,v3,v4) and (v4,v3,v5) are discarded.
  gl_compatResetStats();
  glBegin(GL_TRIANGLE_STRIP);
  glVertex2f(10, 10);
  glVertex2f(10, 30);
  glVertex2f(30, 10);
  glVertex2f(nan, 30);
  glVertex2f(50, 10);
  glVertex2f(50, 30);
  glVertex2f(70, 10);
  glEnd();
  s = gltest::stats();
  EXPECT_EQ(s.trianglesIn, 5u);
  EXPECT_EQ(s.trianglesDegenerate, 3u);
  EXPECT_EQ(s.trianglesRasterized, 2u);
  const auto img = ctx.read();
  EXPECT_NE(img[size_t(12) * W + 12], 0u);  // inside (v0,v1,v2)
  EXPECT_NE(img[size_t(12) * W + 64], 0u);  // inside (v4,v5,v6)
  EXPECT_EQ(img[size_t(20) * W + 40], 0u);  // only covered by discarded triangles
  EXPECT_TRUE(ctx.guardsIntact());
}

TEST_P(Clip, NanColourDoesNotAffectCoverage) {
  gltest::windowOrtho(W, H);
  glBegin(GL_TRIANGLES);
  glColor4f(std::numeric_limits<float>::quiet_NaN(), 1, 0, 1);
  glVertex2f(10, 10);
  glVertex2f(20, 10);
  glVertex2f(20, 20);
  glVertex2f(10, 10);
  glVertex2f(20, 20);
  glVertex2f(10, 20);
  glEnd();
  EXPECT_EQ(drawnCount(), 100);
  EXPECT_TRUE(ctx.guardsIntact());
}

class UserClip : public ::testing::TestWithParam<GLCompatProfile> {
 protected:
  static constexpr int W = 64, H = 64;
  void SetUp() override {
    ASSERT_TRUE(ctx.ok());
    gl_compatSetProfile(GetParam());
    gltest::windowOrtho(W, H);
    glClear(GL_COLOR_BUFFER_BIT);
  }
  void quad(uint32_t c) {
    glColor4ub(gltest::channel(c, 0), gltest::channel(c, 1), gltest::channel(c, 2), 255);
    glBegin(GL_QUADS);
    glVertex2f(8, 8);
    glVertex2f(56, 8);
    glVertex2f(56, 56);
    glVertex2f(8, 56);
    glEnd();
  }
  // Pixels in [x0,x1) x [y0,y1) are c, the rest 0.
  void expectRect(int x0, int y0, int x1, int y1, uint32_t c) {
    const auto img = ctx.read();
    int bad = 0;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        const uint32_t want = x >= x0 && x < x1 && y >= y0 && y < y1 ? c : 0u;
        if (img[size_t(y) * W + size_t(x)] != want && ++bad <= 5) ADD_FAILURE() << "pixel " << x << "," << y;
      }
    EXPECT_EQ(bad, 0);
  }
  Context ctx{W, H};
};

TEST_P(UserClip, PlaneHalvesAQuadExactly) {
  const GLdouble right[4] = {1, 0, 0, -32};  // keep x >= 32
  glClipPlane(GL_CLIP_PLANE0, right);
  glEnable(GL_CLIP_PLANE0);
  quad(rgba(255, 0, 0));
  expectRect(32, 8, 56, 56, rgba(255, 0, 0));
  // The other half with the opposite plane: together exactly the quad, nothing twice.
  glClear(GL_COLOR_BUFFER_BIT);
  const GLdouble left[4] = {-1, 0, 0, 32};
  glClipPlane(GL_CLIP_PLANE0, left);
  quad(rgba(0, 255, 0));
  expectRect(8, 8, 32, 56, rgba(0, 255, 0));
  // Disabled, the plane does nothing.
  glDisable(GL_CLIP_PLANE0);
  glClear(GL_COLOR_BUFFER_BIT);
  quad(rgba(0, 0, 255));
  expectRect(8, 8, 56, 56, rgba(0, 0, 255));
}

TEST_P(UserClip, DiagonalPlaneAndItsOppositeShareTheCutOnce) {
  // x + y >= 64 and x + y <= 64: the cut runs through pixel centres (x + y + 1 = 64); each is
  // drawn by exactly one half, and the halves tile the quad.
  const GLdouble a[4] = {1, 1, 0, -64}, b[4] = {-1, -1, 0, 64};
  glEnable(GL_CLIP_PLANE3);
  glClipPlane(GL_CLIP_PLANE3, a);
  quad(rgba(255, 0, 0));
  const auto imgA = ctx.read();
  glClear(GL_COLOR_BUFFER_BIT);
  glClipPlane(GL_CLIP_PLANE3, b);
  quad(rgba(0, 255, 0));
  const auto imgB = ctx.read();
  int both = 0, either = 0, outside = 0, wrongSide = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const bool ia = imgA[size_t(y) * W + size_t(x)] != 0, ib = imgB[size_t(y) * W + size_t(x)] != 0;
      both += ia && ib;
      either += ia || ib;
      outside += (ia || ib) && !(x >= 8 && x < 56 && y >= 8 && y < 56);
      const int s = 2 * (x + y + 1) - 128;  // twice the signed distance along (1,1) of the centre
      wrongSide += (ia && s < 0) || (ib && s > 0);
    }
  EXPECT_EQ(both, 0);
  EXPECT_EQ(either, 48 * 48);
  EXPECT_EQ(outside, 0);
  EXPECT_EQ(wrongSide, 0);
}

TEST_P(UserClip, PlaneIsFixedInEyeSpaceWhenSpecified) {
  // Specified under a translation by 10: x_obj >= 22 there is x_eye >= 32; drawing later under
  // the identity keeps x >= 32.
  glPushMatrix();
  glTranslatef(10, 0, 0);
  const GLdouble p[4] = {1, 0, 0, -22};
  glClipPlane(GL_CLIP_PLANE1, p);
  glPopMatrix();
  GLdouble back[4];
  glGetClipPlane(GL_CLIP_PLANE1, back);
  EXPECT_DOUBLE_EQ(back[0], 1.0);
  EXPECT_DOUBLE_EQ(back[3], -32.0);
  glEnable(GL_CLIP_PLANE1);
  quad(rgba(255, 255, 0));
  expectRect(32, 8, 56, 56, rgba(255, 255, 0));
}

TEST_P(UserClip, TwoPlanesAndFractionalCuts) {
  const GLdouble px[4] = {1, 0, 0, -32.75}, py[4] = {0, 1, 0, -40.25};
  glClipPlane(GL_CLIP_PLANE0, px);
  glClipPlane(GL_CLIP_PLANE5, py);
  glEnable(GL_CLIP_PLANE0);
  glEnable(GL_CLIP_PLANE5);
  quad(rgba(255, 0, 255));
  // x >= 32.75: the first centre in is 33.5; y >= 40.25: the first centre in is 40.5.
  expectRect(33, 40, 56, 56, rgba(255, 0, 255));
  // A plane that removes everything.
  glClear(GL_COLOR_BUFFER_BIT);
  const GLdouble none[4] = {0, 0, 0, -1};
  glClipPlane(GL_CLIP_PLANE0, none);
  quad(rgba(255, 0, 255));
  expectRect(0, 0, 0, 0, 0);
}

INSTANTIATE_TEST_SUITE_P(Profiles, Clip, gltest::kProfiles, gltest::profileName);

INSTANTIATE_TEST_SUITE_P(Profiles, UserClip, gltest::kProfiles, gltest::profileName);

}  // namespace

// tests/stress/ExtremeCoordStressTest.cpp — vertices at ±10^6 and ±10^9 pixels and near w = 0
// (issue 5): clipping (GL 1.5 §2.12) must leave no crack and no wild pixel. Expectation: the
// exact coverage of each triangle in double by 2D homogeneous rasterization (StressUtil.h
// `covers`, which needs no clipping), pixels whose centre lies within 1/64 px of an edge
// excepted; colours against the double-precision perspective-correct interpolation.
#include <gtest/gtest.h>

#include <cmath>

#include "StressUtil.h"

namespace {

using gltest::Rng;

class ExtremeCoords : public ::testing::TestWithParam<GLCompatProfile> {
 protected:
  static constexpr int kSize = 64;
  void SetUp() override {
    ctx = stress::begin(kSize, kSize, GetParam());
    ASSERT_TRUE(ctx->ok());
  }
  std::unique_ptr<gltest::Context> ctx;
};

// A quad with corners near (±L, ±L) window pixels around the 64² viewport, split through it:
// every pixel exactly once.
void hugeQuad(double L) {
  glShadeModel(GL_SMOOTH);
  const double px[4][2] = {{-L + 0.37, -L + 0.11}, {L, -L}, {L + 0.2, L}, {-L, L + 0.4}};
  const float col[4][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
  glBegin(GL_QUADS);
  for (int k = 0; k < 4; ++k) {
    glColor3fv(col[k]);
    glVertex2d(px[k][0], px[k][1]);
  }
  glEnd();
  const GLCompatStats s = gltest::stats();
  EXPECT_EQ(s.fragmentsShaded, 64u * 64u) << "L = " << L << ": pixels hit more than once";
}

TEST_P(ExtremeCoords, QuadAtTenToTheSixPixelsCoversTheViewportOnce) {
  hugeQuad(1e6);
  EXPECT_EQ(stress::countNonZero(ctx->read()), kSize * kSize);
  EXPECT_TRUE(ctx->guardsIntact());
}
TEST_P(ExtremeCoords, QuadAtTenToTheEightPixelsCoversTheViewportOnce) {
  hugeQuad(1e8);
  EXPECT_EQ(stress::countNonZero(ctx->read()), kSize * kSize);
  EXPECT_TRUE(ctx->guardsIntact());
}
// Beyond the reference's bar: llvmpipe 22.3.6 draws 2,048 of the 4,096 pixels (one of the two
// triangles: its float clipper cancels where both ends of an edge lie ~3·10^7 w out on either
// side of a plane). We drew 0 before the clipper's double shadow (VertexStage.cpp clipPolygon);
// the float path alone now gives the reference's 2,048, the shadow all 4,096 in both profiles.
TEST_P(ExtremeCoords, QuadAtTenToTheNinePixelsCoversTheViewportOnce) {
  hugeQuad(1e9);
  EXPECT_EQ(stress::countNonZero(ctx->read()), kSize * kSize);
  EXPECT_TRUE(ctx->guardsIntact());
}

// Smooth colour across a triangle reaching ±10^6 and ±10^9 px: at every pixel within one unit
// of the double-precision barycentric interpolation at its centre (the attribute gradient is
// far below a unit per pixel, so snapping cannot move it).
void hugeTriangleColour(gltest::Context& ctx, std::initializer_list<double> scales) {
  constexpr int kSize = 64;
  glShadeModel(GL_SMOOTH);
  for (double L : scales) {
    glClear(GL_COLOR_BUFFER_BIT);
    const double v[3][2] = {{-L, -L * 0.5}, {L * 0.75, -L}, {0.3 * L, L}};
    const double c[3][3] = {{1, 0, 0.2}, {0, 1, 0.4}, {0, 0, 0.9}};
    glBegin(GL_TRIANGLES);
    for (int k = 0; k < 3; ++k) {
      glColor3d(c[k][0], c[k][1], c[k][2]);
      glVertex2d(v[k][0], v[k][1]);
    }
    glEnd();
    const auto img = ctx.read();
    // The float vertices the library receives (glVertex2d stores floats, GL 1.5 §2.7).
    double f[3][2];
    for (int k = 0; k < 3; ++k) f[k][0] = float(v[k][0]), f[k][1] = float(v[k][1]);
    const double area = (f[1][0] - f[0][0]) * (f[2][1] - f[0][1]) - (f[2][0] - f[0][0]) * (f[1][1] - f[0][1]);
    int worst = 0;
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        const double px = x + 0.5, py = y + 0.5;
        double b[3];
        for (int k = 0; k < 3; ++k) {
          const auto& p = f[(k + 1) % 3];
          const auto& q = f[(k + 2) % 3];
          b[k] = ((q[0] - p[0]) * (py - p[1]) - (px - p[0]) * (q[1] - p[1])) / area;
        }
        const uint32_t got = img[size_t(y) * kSize + size_t(x)];
        for (int ch = 0; ch < 3; ++ch) {
          const double want = 255.0 * (b[0] * c[0][ch] + b[1] * c[1][ch] + b[2] * c[2][ch]);
          worst = std::max(worst, int(std::ceil(std::fabs(gltest::channel(got, ch) - want) - 1e-9)));
        }
      }
    EXPECT_LE(worst, 1) << "L = " << L << ": colour off by " << worst << "/255 from the plane equation";
  }
  EXPECT_TRUE(ctx.guardsIntact());
}

TEST_P(ExtremeCoords, ColourOfAHugeTriangleMatchesItsPlaneEquation) { hugeTriangleColour(*ctx, {1e6, 1e7, 1e8}); }

// Beyond the reference's bar: at 10^9 llvmpipe 22.3.6 covers only part of the viewport (it
// draws corner (0,0) only; missing pixels show as "colour off by 140/255"). So did we (corner
// (0,63) only) before the clipper's double shadow (VertexStage.cpp clipPolygon).
TEST_P(ExtremeCoords, ColourOfATenToTheNineTriangleMatchesItsPlaneEquation) { hugeTriangleColour(*ctx, {1e9}); }

// Random triangles in perspective (glFrustum(-1,1,-1,1,1,100)) with vertices near w = 0 (eye z
// within 10^-7 of the eye plane), behind the eye, in front, and `far` eye units sideways, each
// drawn alone: coverage equals the exact clipped coverage except at edge-ambiguous pixels.
void nearEyeTriangles(gltest::Context& ctx, double far, uint64_t seed) {
  constexpr int kSize = 64;
  double P[16];
  stress::frustum(-1, 1, -1, 1, 1, 100, P);
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixd(P);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glColor3f(1, 1, 1);
  Rng rng(seed);
  long long cracks = 0, wild = 0, checked = 0;
  for (int t = 0; t < 150; ++t) {
    double obj[3][3];
    for (int k = 0; k < 3; ++k) {
      const int kind = rng.below(4);
      const double ez = kind == 0 ? -rng.uniform(-1e-7, 1e-7)  // w within 1e-7 of 0
                        : kind == 1 ? rng.uniform(0.1, 5.0)    // behind the eye
                                    : -rng.uniform(0.5, 50.0); // in front
      const double spread = kind == 2 ? far : 3.0;
      obj[k][0] = rng.uniform(-spread, spread);
      obj[k][1] = rng.uniform(-spread, spread);
      obj[k][2] = ez;
      for (double& o : obj[k]) o = double(float(o));  // what the library receives: floats
    }
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    for (auto& o : obj) glVertex3d(o[0], o[1], o[2]);
    glEnd();
    const auto img = ctx.read();
    stress::Clip c[3];
    for (int k = 0; k < 3; ++k) c[k] = stress::apply(P, obj[k][0], obj[k][1], obj[k][2]);
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        if (stress::ambiguous(c, kSize, kSize, x, y)) continue;
        ++checked;
        const bool want = stress::covers(c, kSize, kSize, x + 0.5, y + 0.5);
        const bool got = img[size_t(y) * kSize + size_t(x)] != 0;
        if (want != got && (want ? ++cracks : ++wild) <= 3)
          ADD_FAILURE() << "far " << far << ", triangle " << t << ": " << (want ? "missing" : "wild") << " pixel ("
                        << x << "," << y << "), eye-space vertices (" << obj[0][0] << "," << obj[0][1] << ","
                        << obj[0][2] << ") (" << obj[1][0] << "," << obj[1][1] << "," << obj[1][2] << ") ("
                        << obj[2][0] << "," << obj[2][1] << "," << obj[2][2] << ")";
      }
  }
  EXPECT_EQ(cracks, 0) << "far " << far;
  EXPECT_EQ(wild, 0) << "far " << far;
  EXPECT_GT(checked, 150LL * kSize * kSize * 9 / 10);
  EXPECT_TRUE(ctx.guardsIntact());
}

TEST_P(ExtremeCoords, TrianglesNearAndBehindTheEyeClipWithoutCracksOrWildPixels) {
  nearEyeTriangles(*ctx, 3.0, 11);
  nearEyeTriangles(*ctx, 1e3, 12);
}

// The reference (llvmpipe 22.3.6: this file built against Debian's OSMesa with a stub
// gl_compat.h) passes it: its clipper lerps from the end nearer the plane. Before we did so
// (VertexStage.cpp clipPolygon), measured over 150 triangles each: far 10^6 (seed 13): 12
// missing and 20 wild pixels, e.g. eye-space vertices (-796885,429729,-9.73) (2.66,2.67,+4.64 —
// behind the eye) (-1.05,-1.25,-5.49): wild (9,33); far 10^9 (seed 11): 17,668 missing and
// 1,074 wild, e.g. (2.71,-1.53,-48.6) (4.37e8,5.76e8,-45.6) (1.56,-0.27,-6.3e-8 — at w = 0):
// (63,28..30) missing, (34,32) wild.
TEST_P(ExtremeCoords, TrianglesNearTheEyeReachingTenToTheNineSidewaysClipExactly) {
  nearEyeTriangles(*ctx, 1e6, 13);
  nearEyeTriangles(*ctx, 1e9, 11);
}

// A ground quad that passes under and behind the eye (two triangles sharing an edge that crosses
// w = 0): every pixel at most once, and its coverage the exact union.
TEST_P(ExtremeCoords, SharedEdgeCrossingTheEyePlaneStaysWatertight) {
  double P[16];
  stress::frustum(-1, 1, -1, 1, 1, 100, P);
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixd(P);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glColor3f(1, 1, 1);
  const double q[4][3] = {{-1e6, -1, 1e3}, {1e6, -1, 1e3}, {3e2, -1, -90}, {-2e2, -1, -90}};
  glBegin(GL_TRIANGLES);
  for (int k : {0, 1, 2, 0, 2, 3}) glVertex3d(q[k][0], q[k][1], q[k][2]);
  glEnd();
  const GLCompatStats s = gltest::stats();
  const auto img = ctx->read();
  const long long drawn = stress::countNonZero(img);
  EXPECT_EQ(s.fragmentsShaded, static_cast<unsigned long long>(drawn)) << "pixels hit more than once";
  stress::Clip a[3], b[3];
  for (int k = 0; k < 3; ++k) {
    const int ia[3] = {0, 1, 2}, ib[3] = {0, 2, 3};
    a[k] = stress::apply(P, float(q[ia[k]][0]), float(q[ia[k]][1]), float(q[ia[k]][2]));
    b[k] = stress::apply(P, float(q[ib[k]][0]), float(q[ib[k]][1]), float(q[ib[k]][2]));
  }
  EXPECT_EQ(stress::unionMismatches(a, b, kSize, kSize, img), 0);
  EXPECT_GT(drawn, kSize * kSize / 4);  // the plane fills the lower half
  EXPECT_TRUE(ctx->guardsIntact());
}

// An edge 10^9 px long through the viewport, shared by a triangle whose third corner is as far
// out (its clipped vertices need the clipper's double shadow: both ends of its edges lie far out
// on either side of a plane) and one whose third corner is inside the viewport. The shadow is
// chosen per crossing from the edge's two ends only (VertexStage.cpp clipPolygon), so both
// triangles cut the shared edge at the same points: every pixel at most once, the coverage the
// exact union.
TEST_P(ExtremeCoords, FarSharedEdgeStaysWatertightWhenOneNeighbourIsNear) {
  const float v[4][2] = {{-1e9f, -1e9f + 30}, {1e9f, 1e9f + 34}, {1e9f, -1e9f}, {10, 60}};
  glColor3f(1, 1, 1);
  glBegin(GL_TRIANGLES);
  for (int k : {0, 1, 2, 1, 0, 3}) glVertex2f(v[k][0], v[k][1]);
  glEnd();
  const GLCompatStats s = gltest::stats();
  const auto img = ctx->read();
  const long long drawn = stress::countNonZero(img);
  EXPECT_EQ(s.fragmentsShaded, static_cast<unsigned long long>(drawn)) << "pixels hit more than once";
  // Window ortho: clip = (2x/64 - 1, 2y/64 - 1, 0, 1).
  auto clip = [](const float* p) { return stress::Clip{2.0 * p[0] / kSize - 1, 2.0 * p[1] / kSize - 1, 0, 1}; };
  const stress::Clip a[3] = {clip(v[0]), clip(v[1]), clip(v[2])}, b[3] = {clip(v[1]), clip(v[0]), clip(v[3])};
  EXPECT_EQ(stress::unionMismatches(a, b, kSize, kSize, img), 0);
  EXPECT_GT(drawn, kSize * kSize / 2);  // the far triangle alone covers about half
  EXPECT_TRUE(ctx->guardsIntact());
}

INSTANTIATE_TEST_SUITE_P(Profiles, ExtremeCoords, gltest::kProfiles, gltest::profileName);

}  // namespace

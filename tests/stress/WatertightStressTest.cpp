// tests/stress/WatertightStressTest.cpp — watertightness at 10^6 triangles (issue 5), extending
// tests/unit/WatertightTest.cpp (10^5 random triangles at pixel scale, thin fans, strips,
// clipped perspective) to the extremes of count and scale: a jittered grid of 10^6 triangles,
// a fan of 10^6 slivers, a closed sphere of 10^6 triangles with back faces culled, the whole
// 10^6-triangle grid inside 4 x 4 pixels, and a grid and a fan reaching 10^5 pixels beyond the
// viewport. Method as there (GL 1.5 §3.5.1, SPEC_NOTES 5.1): with no depth test every covered
// sample is shaded and written, so fragmentsShaded == pixels drawn proves no pixel was hit twice,
// and the drawn count against the exact area proves no crack.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "StressUtil.h"

namespace {

using gltest::Rng;

class WatertightStress : public ::testing::TestWithParam<GLCompatProfile> {
 protected:
  void SetUp() override {
    ctx = stress::begin(kSize, kSize, GetParam());
    ASSERT_TRUE(ctx->ok());
    glColor3f(1, 1, 1);
  }
  // Every drawn pixel drawn once; returns the drawn count.
  long long checkOnce(unsigned long long trianglesIn) {
    const GLCompatStats s = gltest::stats();
    const long long drawn = stress::countNonZero(ctx->read());
    EXPECT_EQ(s.trianglesIn, trianglesIn);
    EXPECT_EQ(s.fragmentsShaded, static_cast<unsigned long long>(drawn)) << "pixels hit more than once";
    EXPECT_EQ(s.fragmentsWritten, static_cast<unsigned long long>(drawn));
    EXPECT_TRUE(ctx->guardsIntact());
    return drawn;
  }
  // An nx x ny grid over [x0,x1] x [y0,y1] (window units), interior vertices jittered by up to
  // ±jitter of a cell, each cell split along a random diagonal; drawn as GL_TRIANGLES.
  unsigned long long drawGrid(int nx, int ny, double x0, double y0, double x1, double y1, double jitter, Rng& rng) {
    const double cw = (x1 - x0) / nx, ch = (y1 - y0) / ny;
    std::vector<double> vx(size_t(nx + 1) * size_t(ny + 1)), vy(vx.size());
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) {
        const size_t k = size_t(j) * size_t(nx + 1) + size_t(i);
        vx[k] = i == nx ? x1 : x0 + i * cw;
        vy[k] = j == ny ? y1 : y0 + j * ch;
        if (i > 0 && i < nx) vx[k] += rng.uniform(-jitter, jitter) * cw;
        if (j > 0 && j < ny) vy[k] += rng.uniform(-jitter, jitter) * ch;
      }
    unsigned long long n = 0;
    glBegin(GL_TRIANGLES);
    auto v = [&](int i, int j) {
      const size_t k = size_t(j) * size_t(nx + 1) + size_t(i);
      glVertex2d(vx[k], vy[k]);
    };
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        if (rng.below(2)) {
          v(i, j), v(i + 1, j), v(i + 1, j + 1);
          v(i, j), v(i + 1, j + 1), v(i, j + 1);
        } else {
          v(i, j), v(i + 1, j), v(i, j + 1);
          v(i + 1, j), v(i + 1, j + 1), v(i, j + 1);
        }
        n += 2;
      }
    glEnd();
    return n;
  }
  static constexpr int kSize = 256;
  std::unique_ptr<gltest::Context> ctx;
};

// 708 x 707 cells of 0.35 px, jittered by ±0.3 cell: 1,001,112 triangles, most of them covering
// no pixel centre, tiling the pixel-aligned rectangle [3,253) x [5,251) exactly.
TEST_P(WatertightStress, MillionTriangleGridTilesItsRectangleOnce) {
  Rng rng(5);
  const unsigned long long n = drawGrid(708, 707, 3, 5, 253, 251, 0.3, rng);
  ASSERT_GE(n, 1000000u);
  EXPECT_EQ(checkOnce(n), 250LL * 246) << "cracks";
}

// A GL_TRIANGLE_FAN of 10^6 slivers (rim edges of 7.5e-4 px) around an interior
// point off the pixel grid: the disc of radius 120 exactly once.
TEST_P(WatertightStress, MillionSliverFanCoversItsDiscOnce) {
  const double cx = 128.3, cy = 127.7, r = 120;
  constexpr int kTris = 1000000;
  glBegin(GL_TRIANGLE_FAN);
  glVertex2d(cx, cy);
  for (int k = 0; k <= kTris; ++k) {
    const double a = 2 * std::numbers::pi * (k % kTris) / kTris;
    glVertex2d(cx + r * std::cos(a), cy + r * std::sin(a));
  }
  glEnd();
  checkOnce(kTris);
  const auto img = ctx->read();
  long long cracks = 0, outside = 0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const double d = std::hypot(x + 0.5 - cx, y + 0.5 - cy);
      const bool drawn = img[size_t(y) * kSize + size_t(x)] != 0;
      cracks += d < r - 0.01 && !drawn;
      outside += d > r + 0.01 && drawn;
    }
  EXPECT_EQ(cracks, 0);
  EXPECT_EQ(outside, 0);
}

// A closed sphere of radius 100 px (500 stacks x 1000 slices, 998,000 triangles plus the pole
// caps' degenerate ones), back faces culled: its silhouette disc exactly once.
TEST_P(WatertightStress, ClosedMillionTriangleSphereWithCullingCoversItsDiscOnce) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, kSize, 0, kSize, -200, 200);
  glMatrixMode(GL_MODELVIEW);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  const double cx = 128.25, cy = 127.6, r = 100;
  constexpr int kStacks = 500, kSlices = 1000;
  auto v = [&](int i, int j) {
    const double th = std::numbers::pi * i / kStacks, ph = 2 * std::numbers::pi * (j % kSlices) / kSlices;
    // y up, z towards the viewer: counter-clockwise seen from outside.
    glVertex3d(cx + r * std::sin(th) * std::cos(ph), cy + r * std::cos(th), -r * std::sin(th) * std::sin(ph));
  };
  glBegin(GL_TRIANGLES);
  for (int i = 0; i < kStacks; ++i)
    for (int j = 0; j < kSlices; ++j) {
      v(i, j), v(i + 1, j), v(i + 1, j + 1);
      v(i, j), v(i + 1, j + 1), v(i, j + 1);
    }
  glEnd();
  checkOnce(2ull * kStacks * kSlices);
  const auto img = ctx->read();
  long long cracks = 0, outside = 0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const double d = std::hypot(x + 0.5 - cx, y + 0.5 - cy);
      const bool drawn = img[size_t(y) * kSize + size_t(x)] != 0;
      cracks += d < r - 0.05 && !drawn;  // the 1000-gon lies within 5e-4 px of the circle
      outside += d > r + 0.01 && drawn;
    }
  EXPECT_EQ(cracks, 0);
  EXPECT_EQ(outside, 0);
}

// Tiny scale: the 10^6-triangle grid (no jitter: the cells are about one subpixel, so snapping
// merges vertices but, rounding x and y independently, never flips a triangle) inside the
// 4 x 4 pixels [100,104) x [60,64): those 16 pixels, once each.
TEST_P(WatertightStress, MillionTrianglesInsideSixteenPixels) {
  Rng rng(6);
  const unsigned long long n = drawGrid(708, 707, 100, 60, 104, 64, 0.0, rng);
  EXPECT_EQ(checkOnce(n), 16);
}

// Huge scale: a 10^6-triangle grid over [-10^5, 10^5]² around the viewport (cells of 283 px,
// jittered) and a fan of 10^6 slivers 10^5 px long around the viewport centre: the viewport
// exactly once, every pixel.
// Clipping differs between the profiles (llvmpipe: the whole view volume, as Mesa's draw module;
// exact: a guard band, DESIGN.md), so the huge-scale meshes run in both; coverage of triangles
// inside the viewport is profile-independent, so the others run once, in the default profile.
class WatertightStressClipped : public WatertightStress {};

TEST_P(WatertightStressClipped, MillionTriangleGridFarBeyondTheViewportCoversItOnce) {
  Rng rng(7);
  const unsigned long long n = drawGrid(708, 707, -1e5, -1e5, 1e5 + 0.3, 1e5 + 0.7, 0.3, rng);
  EXPECT_EQ(checkOnce(n), kSize * kSize);
}

TEST_P(WatertightStressClipped, MillionSliverFanReachingFarBeyondTheViewportCoversItOnce) {
  constexpr int kTris = 1000000;
  glBegin(GL_TRIANGLE_FAN);
  glVertex2d(128.3, 127.7);
  for (int k = 0; k <= kTris; ++k) {
    const double a = 2 * std::numbers::pi * (k % kTris) / kTris;
    glVertex2d(128.3 + 1e5 * std::cos(a), 127.7 + 1e5 * std::sin(a));
  }
  glEnd();
  EXPECT_EQ(checkOnce(kTris), kSize * kSize);
}

INSTANTIATE_TEST_SUITE_P(Default, WatertightStress, ::testing::Values(GL_COMPAT_PROFILE_EXACT), gltest::profileName);
INSTANTIATE_TEST_SUITE_P(Profiles, WatertightStressClipped, gltest::kProfiles, gltest::profileName);

}  // namespace

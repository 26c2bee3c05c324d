// tests/unit/CubeFaceTest.cpp — the cube map lookup of texture/SampleCube.h against hand-computed
// values: the face table of GL 1.5 §3.8.6 (Table 3.19) for each axis sign, the tie rules and the
// sign of zero the reference uses, the face coordinates, and the per-pixel derivative (quotient
// rule) that λ is made of.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "texture/SampleCube.h"

namespace {

using namespace gl_compat::sample;

struct FaceCase {
  float x, y, z;
  int face;
  float s, t;  // expected face coordinates
};

// Table 3.19: +X (sc, tc, ma) = (−rz, −ry, rx); −X (+rz, −ry, rx); +Y (+rx, +rz, ry);
// −Y (+rx, −rz, ry); +Z (+rx, −ry, rz); −Z (−rx, −ry, rz); s = (sc/|ma| + 1)/2.
TEST(CubeFace, TableForEachAxisSign) {
  const FaceCase cases[] = {
      {2.0f, 0.5f, -1.0f, 0, 0.75f, 0.375f},   // +X: sc = 1, tc = −0.5, |ma| = 2
      {-2.0f, 0.5f, -1.0f, 1, 0.25f, 0.375f},  // −X: sc = −1
      {0.5f, 2.0f, -1.0f, 2, 0.625f, 0.25f},   // +Y: sc = 0.5, tc = −1
      {0.5f, -2.0f, -1.0f, 3, 0.625f, 0.75f},  // −Y: sc = 0.5, tc = 1
      {0.5f, -1.0f, 2.0f, 4, 0.625f, 0.75f},   // +Z: sc = 0.5, tc = 1
      {0.5f, -1.0f, -2.0f, 5, 0.375f, 0.75f},  // −Z: sc = −0.5, tc = 1
  };
  for (const FaceCase& c : cases) {
    const CubeFace f = selectCubeFace(c.x, c.y, c.z);
    float s, t;
    cubeFaceCoords(f, true, &s, &t);
    EXPECT_EQ(f.face, c.face) << c.x << "," << c.y << "," << c.z;
    EXPECT_FLOAT_EQ(s, c.s) << "face " << c.face;
    EXPECT_FLOAT_EQ(t, c.t) << "face " << c.face;
  }
}

// Ties: z > y > x, as the reference (probed; softpipe goes the other way).
TEST(CubeFace, TiesAsTheReference) {
  EXPECT_EQ(selectCubeFace(1, 1, 0).face, 2);     // +Y
  EXPECT_EQ(selectCubeFace(1, -1, 0).face, 3);    // −Y
  EXPECT_EQ(selectCubeFace(1, 0, 1).face, 4);     // +Z
  EXPECT_EQ(selectCubeFace(1, 0, -1).face, 5);    // −Z
  EXPECT_EQ(selectCubeFace(0, 1, 1).face, 4);     // +Z
  EXPECT_EQ(selectCubeFace(1, 1, 1).face, 4);     // +Z
  EXPECT_EQ(selectCubeFace(-1, -1, -1).face, 5);  // −Z
}

// The sign bit decides: −0 as the major axis selects the negative face; (0, 0, 0) is +Z at the
// face centre with the zero guard.
TEST(CubeFace, SignedZeroAndOrigin) {
  EXPECT_EQ(selectCubeFace(0, 0, 0).face, 4);
  EXPECT_EQ(selectCubeFace(-0.0f, -0.0f, -0.0f).face, 5);
  float s = -1, t = -1;
  cubeFaceCoords(selectCubeFace(0, 0, 0), true, &s, &t);
  EXPECT_EQ(s, 0.5f);
  EXPECT_EQ(t, 0.5f);
}

// Non-finite directions give some face in range and never trap.
TEST(CubeFace, NonFiniteInputStaysInRange) {
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  const float v[] = {nan, inf, -inf, 0.0f, 1.0f};
  for (float x : v)
    for (float y : v)
      for (float z : v) {
        const CubeFace f = selectCubeFace(x, y, z);
        EXPECT_GE(f.face, 0);
        EXPECT_LE(f.face, 5);
      }
  EXPECT_EQ(selectCubeFace(nan, 0, 0).face, 4);  // probed: +Z
  EXPECT_EQ(selectCubeFace(nan, 1, 0.5f).face, 0);  // probed: +X
}

// k = ½/|ma| then sc·k + ½: the order the reference computes in (the spec's (sc/|ma| + 1)/2 is
// a different float for some inputs).
TEST(CubeFace, FaceCoordinateArithmetic) {
  const float x = 0.3f, y = 0.7f, z = 1.9f;
  const CubeFace f = selectCubeFace(x, y, z);
  float s, t;
  cubeFaceCoords(f, true, &s, &t);
  const float k = 0.5f / 1.9f;
  EXPECT_EQ(s, x * k + 0.5f);
  EXPECT_EQ(t, -y * k + 0.5f);
}

// The quotient rule: along a direction change d, s = sc/(2|ma|) + ½ changes by
// (dsc − sc·dma/ma) / (2 ma) up to the sign of ma. Checked against a finite difference.
TEST(CubeFace, DerivativeMatchesFiniteDifference) {
  const float p[3] = {0.4f, -0.3f, 1.5f};  // +Z
  const float d[3] = {1e-3f, 2e-3f, -1.5e-3f};
  const CubeFace f = selectCubeFace(p[0], p[1], p[2]);
  const FaceDeriv fd = faceDerivative(f, d);
  float s0, t0, s1, t1;
  cubeFaceCoords(f, true, &s0, &t0);
  cubeFaceCoords(selectCubeFace(p[0] + d[0], p[1] + d[1], p[2] + d[2]), true, &s1, &t1);
  EXPECT_NEAR(fd.ds, s1 - s0, 2e-6);
  EXPECT_NEAR(fd.dt, t1 - t0, 2e-6);
  // On −X the sign of ma flips both; ρ² is unchanged.
  const CubeFace fn = selectCubeFace(-1.5f, -0.3f, 0.4f);
  const float dn[3] = {-1.5e-3f, 2e-3f, 1e-3f};
  const FaceDeriv fdn = faceDerivative(fn, dn);
  float sa, ta, sb, tb;
  cubeFaceCoords(fn, true, &sa, &ta);
  cubeFaceCoords(selectCubeFace(-1.5f - 1.5e-3f, -0.3f + 2e-3f, 0.4f + 1e-3f), true, &sb, &tb);
  EXPECT_NEAR(std::fabs(fdn.ds), std::fabs(sb - sa), 2e-6);
  EXPECT_NEAR(std::fabs(fdn.dt), std::fabs(tb - ta), 2e-6);
}

// λ: a pixel step of one texel on a face of n texels is ρ = 1, λ = 0 in both profiles; two texels
// per pixel give λ = 1.
TEST(CubeFace, LambdaOfKnownFootprints) {
  const float n = 64.0f;
  const FaceDeriv one{1.0f / n, 0.0f}, two{2.0f / n, 0.0f}, none{0.0f, 0.0f};
  EXPECT_FLOAT_EQ(cubeLambdaBase<true>(one, none, n), 0.0f);
  EXPECT_FLOAT_EQ(cubeLambdaBase<false>(one, none, n), 0.0f);
  EXPECT_FLOAT_EQ(cubeLambdaBase<true>(two, one, n), 1.0f);
  EXPECT_FLOAT_EQ(cubeLambdaBase<false>(none, two, n), 1.0f);
}

}  // namespace

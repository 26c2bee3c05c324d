// tests/stress/GrazingPlaneStressTest.cpp — perspective at grazing angles (issue 5): a ground
// plane over depth ranges of 4,000:1 and 10^7:1, its colour and texture coordinate
// compared at every pixel with the exact projective value in double precision (GL 1.5 §3.5.1
// eq. 3.9: perspective-correct interpolation), not with another implementation. The attribute
// is affine in z over the plane (near edge 0, far edge 1), so the exact value at a pixel centre
// is that of the point where the centre's eye ray meets the plane. The slack is one unit of
// rounding plus what a vertex snapping of 1/256 px and the pixel-centre position can move the
// value by (the value's change over ±1/128 px, computed exactly).
#include <gtest/gtest.h>

#include <cmath>

#include "StressUtil.h"

namespace {

constexpr int kSize = 128;

// glFrustum(-n, n, -n, n, n, far) (90° field of view) over the plane y = -h from z0 to z1,
// |x| <= halfWidth.
struct Config {
  float n, far, z0, z1, halfWidth, h;
};
constexpr Config kConfigs[] = {
    {0.5f, 5000, -0.5f, -2000, 3000, 1},      // 4,000:1 depth range
    {0.01f, 2e5f, -0.01f, -1e5f, 1e5f, 0.01f}, // 10^7:1, rays meeting the plane at 0.006°
};

// The attribute at window point (x, y), or NaN where the plane is not there.
double exact(const Config& c, double x, double y) {
  const double xn = 2 * x / kSize - 1, yn = 2 * y / kSize - 1;
  if (yn >= 0) return NAN;
  // x_e / -z_e = xn and y_e / -z_e = yn (the frustum's sides are at 45°); y_e = -h.
  const double z = double(c.h) / yn;
  const double xe = xn * -z;
  if (z > double(c.z0) || z < double(c.z1) || std::fabs(xe) > double(c.halfWidth)) return NAN;
  return (z - double(c.z0)) / (double(c.z1) - double(c.z0));
}

class GrazingPlane : public ::testing::TestWithParam<GLCompatProfile> {};

void grazing(GLCompatProfile profile, const Config& cfg);

TEST_P(GrazingPlane, ColourAndTexCoordMatchTheExactProjectiveValue) { grazing(GetParam(), kConfigs[0]); }

// Beyond the reference's bar: on the 10^7:1 plane, whose near corners lie on the near plane at
// x = ±10^7 in NDC, llvmpipe 22.3.6 (this file built against Debian's OSMesa) misses the right
// wedge at the end of the near edge, 448 pixels per pass (its float clipper cancels at the
// near edge's crossing of x = w). We missed both wedges (896: 14 pixels of the bottom row on
// each side, shrinking to 1 by row 61) until the clipper lerped from the nearer end with
// distances from the position (the float path alone now misses the reference's right wedge)
// and gained its double shadow (VertexStage.cpp clipPolygon): none missing. Drawn pixels were
// right throughout (worst 0.003/255 beyond the slack).
TEST_P(GrazingPlane, TenToTheSevenDepthRangeColourAndTexCoordMatchTheExactProjectiveValue) {
  grazing(GetParam(), kConfigs[1]);
}

void grazing(GLCompatProfile profile, const Config& cfg) {
  auto ctx = stress::begin(kSize, kSize, profile);
  ASSERT_TRUE(ctx->ok());
  glShadeModel(GL_SMOOTH);
  // 4096 x 1 texels, texel i = (i & 255, i >> 8, 255): the fetched texel gives s to 1/4096.
  std::vector<uint32_t> texels(4096);
  for (int i = 0; i < 4096; ++i) texels[size_t(i)] = gltest::rgba(uint8_t(i & 255), uint8_t(i >> 8), 255);
  GLuint tex = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4096, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);

  {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-cfg.n, cfg.n, -cfg.n, cfg.n, cfg.n, cfg.far);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    const float h = cfg.h, kHalfWidth = cfg.halfWidth, kZ0 = cfg.z0, kZ1 = cfg.z1;
    for (const bool textured : {false, true}) {
      textured ? glEnable(GL_TEXTURE_2D) : glDisable(GL_TEXTURE_2D);
      glClear(GL_COLOR_BUFFER_BIT);
      glBegin(GL_QUADS);
      glColor3f(0, 0, 0), glTexCoord2f(0, 0.5f), glVertex3f(-kHalfWidth, -h, kZ0);
      glColor3f(0, 0, 0), glTexCoord2f(0, 0.5f), glVertex3f(kHalfWidth, -h, kZ0);
      glColor3f(1, 1, 1), glTexCoord2f(1, 0.5f), glVertex3f(kHalfWidth, -h, kZ1);
      glColor3f(1, 1, 1), glTexCoord2f(1, 0.5f), glVertex3f(-kHalfWidth, -h, kZ1);
      glEnd();
      const auto img = ctx->read();
      const double scale = textured ? 4096.0 : 255.0;
      long long checked = 0, bad = 0, missing = 0;
      double worst = 0;
      for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
          const double cx = x + 0.5, cy = y + 0.5;
          const double v = exact(cfg, cx, cy);
          double lo = v, hi = v;
          bool edge = std::isnan(v);
          for (const double d : {-1.0 / 128, 1.0 / 128}) {
            for (const double e : {exact(cfg, cx + d, cy), exact(cfg, cx, cy + d)}) {
              if (std::isnan(e)) edge = true;
              else lo = std::min(lo, e), hi = std::max(hi, e);
            }
          }
          if (edge) continue;  // outside the plane or at its border: coverage, not interpolation
          ++checked;
          const uint32_t p = img[size_t(y) * kSize + size_t(x)];
          if (gltest::channel(p, 3) != 255) {  // cleared to alpha 0; the plane writes 255
            if (++missing <= 3) ADD_FAILURE() << "pixel (" << x << "," << y << ") not drawn, h = " << h;
            continue;
          }
          const double got = textured ? gltest::channel(p, 0) + 256.0 * gltest::channel(p, 1) : gltest::channel(p, 0);
          // NEAREST takes floor(s·4096); a colour rounds v·255 to nearest.
          const double wantLo = textured ? std::floor(lo * scale) : lo * scale, wantHi = textured ? std::floor(hi * scale) : hi * scale;
          const double err = got < wantLo ? wantLo - got : got > wantHi ? got - wantHi : 0.0;
          worst = std::max(worst, err);
          if (err > 1.0 && ++bad <= 3)
            ADD_FAILURE() << (textured ? "texel " : "colour ") << got << " at (" << x << "," << y << "), h = " << h
                          << ": exact " << v * scale << " (range " << wantLo << ".." << wantHi << ")";
        }
      std::printf("[ grazing  ] h=%g %s: %lld pixels checked, worst error beyond the slack %.3f %s\n", double(h),
                  textured ? "texcoord" : "colour", checked, worst, textured ? "texels of 4096" : "/255");
      EXPECT_EQ(bad, 0);
      EXPECT_EQ(missing, 0);
      EXPECT_GT(checked, kSize * kSize / 4);
    }
  }
  EXPECT_TRUE(ctx->guardsIntact());
}

INSTANTIATE_TEST_SUITE_P(Profiles, GrazingPlane, gltest::kProfiles, gltest::profileName);

}  // namespace

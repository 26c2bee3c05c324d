// tests/unit/TextureStatsTest.cpp — issue 3 "skip what a scene doesn't need", proved through the
// per-draw counters (gl_compat.h): no texture coordinate is interpolated for a disabled or
// incomplete unit; no level of detail is computed when the filters don't need one (a single
// level with equal min and mag filters); a single-level or magnified texture never reads a level
// other than its base; a mipmapped minified texture does. Also that a texture enabled on a unit
// whose texture is incomplete leaves the colour untouched (the unit passes PREVIOUS on).
#include <gtest/gtest.h>

#include <vector>

#include "GLTestUtil.h"

namespace {

using gltest::Context;

constexpr int W = 64, H = 64;

class TextureStats : public ::testing::TestWithParam<GLCompatProfile> {
 protected:
  void SetUp() override {
    ASSERT_TRUE(ctx.ok());
    gl_compatSetProfile(GetParam());
    gltest::windowOrtho(W, H);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    gl_compatResetStats();
  }
  // An RGBA texture of `size` x `size` with a full mip chain when `levels`, bound to 2D on the
  // active unit.
  static GLuint texture(int size, bool levels, GLenum minFilter, GLenum magFilter) {
    GLuint t = 0;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    for (int l = 0, s = size; s >= 1; ++l, s /= 2) {
      std::vector<uint8_t> img(size_t(s) * size_t(s) * 4, uint8_t(40 * l + 60));
      glTexImage2D(GL_TEXTURE_2D, l, GL_RGBA, s, s, 0, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
      if (!levels) break;
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GLint(minFilter));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GLint(magFilter));
    return t;
  }
  // A full-screen quad with coordinates 0..repeat on unit 0 (and unit 1 when asked).
  static void quad(float repeat, bool unit1 = false) {
    glBegin(GL_QUADS);
    const float c[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (const auto& p : c) {
      glTexCoord2f(p[0] * repeat, p[1] * repeat);
      if (unit1) glMultiTexCoord2f(GL_TEXTURE1, p[0], p[1]);
      glVertex2f(p[0] * W, p[1] * H);
    }
    glEnd();
  }
  Context ctx{W, H};
};

TEST_P(TextureStats, UntexturedDrawInterpolatesNoTextureCoordinate) {
  texture(16, false, GL_LINEAR, GL_LINEAR);  // bound but not enabled
  quad(1);
  const GLCompatStats s = gltest::stats();
  EXPECT_GT(s.quadsShaded, 0u);
  EXPECT_EQ(s.texCoordQuads, 0u);
  EXPECT_EQ(s.lodQuads, 0u);
  EXPECT_EQ(s.mipQuads, 0u);
}

TEST_P(TextureStats, DrawsReportTheirProfile) {
  quad(1);
  quad(1);
  glFinish();
  const GLCompatStats s = gltest::stats();
  EXPECT_EQ(s.llvmpipeDraws, GetParam() == GL_COMPAT_PROFILE_LLVMPIPE ? s.draws : 0u);
}

TEST_P(TextureStats, OneUnitInterpolatesOncePerQuad) {
  texture(16, false, GL_NEAREST, GL_NEAREST);
  glEnable(GL_TEXTURE_2D);
  quad(1);
  const GLCompatStats s = gltest::stats();
  EXPECT_EQ(s.texCoordQuads, s.quadsShaded);
}

TEST_P(TextureStats, IncompleteUnitCostsNothingAndPassesColourOn) {
  // The default min filter needs mipmaps; one level only makes the texture incomplete (§3.8.10).
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  std::vector<uint8_t> img(16 * 16 * 4, 0);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  glEnable(GL_TEXTURE_2D);
  glColor3f(1, 0.5f, 0.25f);
  quad(1);
  const GLCompatStats s = gltest::stats();
  EXPECT_GT(s.quadsShaded, 0u);
  EXPECT_EQ(s.texCoordQuads, 0u);
  const std::vector<uint32_t> px = ctx.read();
  EXPECT_EQ(px[size_t(H / 2) * W + W / 2], gltest::rgba(255, 128, 64));
}

TEST_P(TextureStats, EqualFiltersOnOneLevelComputeNoLod) {
  for (GLenum f : {GL_NEAREST, GL_LINEAR}) {
    gl_compatResetStats();
    texture(16, false, f, f);
    glEnable(GL_TEXTURE_2D);
    quad(3);  // 48 texels over 64 pixels: magnified
    quad(8);  // 128 texels over 64 pixels: minified, yet no λ is needed
    const GLCompatStats s = gltest::stats();
    EXPECT_GT(s.texCoordQuads, 0u);
    EXPECT_EQ(s.lodQuads, 0u) << f;
    EXPECT_EQ(s.mipQuads, 0u) << f;
  }
}

TEST_P(TextureStats, DifferentMinAndMagFiltersComputeLod) {
  texture(16, false, GL_NEAREST, GL_LINEAR);
  glEnable(GL_TEXTURE_2D);
  quad(8);
  const GLCompatStats s = gltest::stats();
  EXPECT_EQ(s.lodQuads, s.texCoordQuads);
  EXPECT_EQ(s.mipQuads, 0u);  // one level: nothing but the base is ever read
}

TEST_P(TextureStats, MagnifiedMipmappedTextureReadsOnlyTheBase) {
  texture(16, true, GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
  glEnable(GL_TEXTURE_2D);
  quad(1);  // 16 texels over 64 pixels: λ = -2, magnification
  const GLCompatStats s = gltest::stats();
  EXPECT_EQ(s.lodQuads, s.texCoordQuads);
  EXPECT_EQ(s.mipQuads, 0u);
}

TEST_P(TextureStats, MinifiedMipmappedTextureReadsOtherLevels) {
  texture(64, true, GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
  glEnable(GL_TEXTURE_2D);
  quad(4);  // 256 texels over 64 pixels: λ = 2
  const GLCompatStats s = gltest::stats();
  EXPECT_EQ(s.lodQuads, s.texCoordQuads);
  EXPECT_EQ(s.mipQuads, s.texCoordQuads);
}

TEST_P(TextureStats, TwoUnitsInterpolateTwicePerQuad) {
  glActiveTexture(GL_TEXTURE0);
  texture(16, false, GL_NEAREST, GL_NEAREST);
  glEnable(GL_TEXTURE_2D);
  glActiveTexture(GL_TEXTURE1);
  texture(16, false, GL_NEAREST, GL_NEAREST);
  glEnable(GL_TEXTURE_2D);
  quad(1, true);
  const GLCompatStats s = gltest::stats();
  EXPECT_EQ(s.texCoordQuads, 2 * s.quadsShaded);
  glDisable(GL_TEXTURE_2D);  // unit 1 off again: one per quad
  glActiveTexture(GL_TEXTURE0);
  gl_compatResetStats();
  quad(1, true);
  const GLCompatStats t = gltest::stats();
  EXPECT_EQ(t.texCoordQuads, t.quadsShaded);
}

INSTANTIATE_TEST_SUITE_P(Profiles, TextureStats, gltest::kProfiles, gltest::profileName);

}  // namespace

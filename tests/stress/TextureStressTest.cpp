// tests/stress/TextureStressTest.cpp — texturing at the extremes (issue 5): texture coordinates
// far from the origin (|s| up to 10^6, GL_REPEAT and GL_MIRRORED_REPEAT, GL 1.5 §3.8.7) against a
// double-precision expectation, with the error growth printed; LOD extremes (zero derivatives,
// 10^6 texels per pixel, negative, huge and NaN bias, §3.8.8): never NaN, the right level; 1x1
// and 4096x4096 textures.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "StressUtil.h"

namespace {

class TextureStress : public ::testing::TestWithParam<GLCompatProfile> {
 public:  // the helpers below drive the fixture's context
  void begin(int w, int h) {
    ctx = stress::begin(w, h, GetParam());
    ASSERT_TRUE(ctx->ok());
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
  }
  void filters(GLenum minF, GLenum magF, GLenum wrap = GL_REPEAT) {
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GLint(minF));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GLint(magF));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GLint(wrap));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GLint(wrap));
  }
  // A quad over the whole w x h window with texcoords (s0,t0)..(s1,t1).
  void quad(int w, int h, float s0, float t0, float s1, float t1) {
    glBegin(GL_QUADS);
    glTexCoord2f(s0, t0), glVertex2i(0, 0);
    glTexCoord2f(s1, t0), glVertex2i(w, 0);
    glTexCoord2f(s1, t1), glVertex2i(w, h);
    glTexCoord2f(s0, t1), glVertex2i(0, h);
    glEnd();
  }
  std::unique_ptr<gltest::Context> ctx;
  GLuint tex = 0;
};

// --- Far texture coordinates ------------------------------------------------------------------

// 256 x 1 texels, texel i = (i, 255 - i, 77): R names the texel, R + G = 255 proves it is one.
// One texel per pixel across a 256-pixel row, s from s0 to s0 + 1, NEAREST: the texel fetched
// against floor(wrap(s)·256) with s interpolated in double from the float end points. The error
// (circular texel distance) must stay within what float coordinates can carry: 2 ulp(|s0|)
// of s, in texels, plus one.
struct Growth {
  double s0;
  int maxErr;
  double wrongFraction;
};

std::vector<Growth> farCoordinates(TextureStress& t, GLenum wrap, std::vector<uint32_t> (*read)(gltest::Context&)) {
  std::vector<uint8_t> texels(256 * 4);
  for (int i = 0; i < 256; ++i) {
    texels[size_t(i) * 4 + 0] = uint8_t(i);
    texels[size_t(i) * 4 + 1] = uint8_t(255 - i);
    texels[size_t(i) * 4 + 2] = 77;
    texels[size_t(i) * 4 + 3] = 255;
  }
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 256, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
  std::vector<Growth> out;
  for (double s0 : {0.0, 1.0, 10.0, 100.0, 1e3, 1e4, 1e5, 1e6, -1e2, -1e4, -1e6}) {
    glClear(GL_COLOR_BUFFER_BIT);
    const float f0 = float(s0 + 0.001), f1 = float(s0 + 1.001);  // off the texel grid
    glBegin(GL_QUADS);
    glTexCoord2f(f0, 0.5f), glVertex2i(0, 0);
    glTexCoord2f(f1, 0.5f), glVertex2i(256, 0);
    glTexCoord2f(f1, 0.5f), glVertex2i(256, 4);
    glTexCoord2f(f0, 0.5f), glVertex2i(0, 4);
    glEnd();
    const auto img = read(*t.ctx);
    int maxErr = 0, wrong = 0, notTexel = 0;
    for (int x = 0; x < 256; ++x) {
      const double s = double(f0) + (double(f1) - double(f0)) * (x + 0.5) / 256.0;
      double u;
      if (wrap == GL_REPEAT) {
        u = s - std::floor(s);
      } else {  // MIRRORED_REPEAT: mirror on odd integer parts (§3.8.7)
        const double fl = std::floor(s), fr = s - fl;
        u = std::fmod(std::fabs(fl), 2.0) == 1.0 ? 1.0 - fr : fr;
      }
      const int want = std::min(255, int(std::floor(u * 256.0)));
      for (int y = 0; y < 4; ++y) {
        const uint32_t p = img[size_t(y) * 256 + size_t(x)];
        const int r = gltest::channel(p, 0), g = gltest::channel(p, 1);
        if (r + g != 255 || gltest::channel(p, 2) != 77) ++notTexel;
        int d = std::abs(r - want);
        d = std::min(d, 256 - d);  // circular: texel 255 and texel 0 are neighbours under wrap
        maxErr = std::max(maxErr, d);
        wrong += d != 0;
      }
    }
    EXPECT_EQ(notTexel, 0) << "s0 = " << s0 << ": pixels that are no texel of the texture";
    const double ulp = std::nextafter(float(std::fabs(s0) + 1), 1e30f) - float(std::fabs(s0) + 1);
    const int bound = int(std::ceil(2 * ulp * 256)) + 1;
    EXPECT_LE(maxErr, bound) << "s0 = " << s0 << (wrap == GL_REPEAT ? " REPEAT" : " MIRRORED_REPEAT");
    out.push_back({s0, maxErr, wrong / 1024.0});
  }
  return out;
}

std::vector<uint32_t> readAll(gltest::Context& c) { return c.read(); }

void report(const char* what, const std::vector<Growth>& g) {
  std::string line;
  for (const Growth& e : g) {
    char b[96];
    std::snprintf(b, sizeof b, " s0=%g: max %d texels, %.1f%% off;", e.s0, e.maxErr, 100 * e.wrongFraction);
    line += b;
  }
  std::printf("[ growth   ] %s:%s\n", what, line.c_str());
  ::testing::Test::RecordProperty(what, line);
}

TEST_P(TextureStress, RepeatFarFromTheOriginStaysWithinFloatPrecision) {
  begin(256, 4);
  filters(GL_NEAREST, GL_NEAREST, GL_REPEAT);
  report("repeat_error_growth", farCoordinates(*this, GL_REPEAT, &readAll));
  EXPECT_TRUE(ctx->guardsIntact());
}

TEST_P(TextureStress, MirroredRepeatFarFromTheOriginStaysWithinFloatPrecision) {
  begin(256, 4);
  filters(GL_NEAREST, GL_NEAREST, GL_MIRRORED_REPEAT);
  report("mirrored_repeat_error_growth", farCoordinates(*this, GL_MIRRORED_REPEAT, &readAll));
  EXPECT_TRUE(ctx->guardsIntact());
}

// --- LOD extremes -----------------------------------------------------------------------------

// 64² with 7 levels, level l solid in its own colour; NEAREST_MIPMAP_NEAREST on a 64² window.
constexpr int kLevels = 7;
uint32_t levelColour(int l) { return gltest::rgba(uint8_t(10 + 35 * l), uint8_t(250 - 30 * l), uint8_t(17 * l + 3)); }

void uploadLevels() {
  for (int l = 0, n = 64; l < kLevels; ++l, n /= 2) {
    std::vector<uint32_t> px(size_t(n) * size_t(n), levelColour(l));
    glTexImage2D(GL_TEXTURE_2D, l, GL_RGBA, n, n, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  }
}

// Every pixel the colour of `level`; or, with level < 0, of one and the same level (any).
void expectLevel(gltest::Context& c, int level, const char* what) {
  const auto img = c.read();
  int counts[kLevels] = {}, other = 0;
  for (uint32_t p : img) {
    int l = 0;
    while (l < kLevels && p != levelColour(l)) ++l;
    l < kLevels ? ++counts[l] : ++other;
  }
  EXPECT_EQ(other, 0) << what << ": pixels of no level (NaN or garbage)";
  if (level >= 0) {
    EXPECT_EQ(counts[level], int(img.size())) << what << ": expected level " << level;
  } else {
    int used = 0;
    for (int n : counts) used += n > 0;
    EXPECT_EQ(used, 1) << what << ": several levels in a uniformly mapped quad";
  }
}

TEST_P(TextureStress, LodExtremesPickTheRightLevelAndNeverNaN) {
  begin(64, 64);
  uploadLevels();
  filters(GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST);
  // Zero derivatives: λ = -∞, magnification, the base level (§3.8.8: λ <= c).
  quad(64, 64, 0.3f, 0.3f, 0.3f, 0.3f);
  expectLevel(*ctx, 0, "zero derivatives");
  // 10^6 texels per pixel: λ ≈ 19.9, beyond the last level: the 1x1 level.
  quad(64, 64, 0, 0, 1e6f, 1e6f);
  expectLevel(*ctx, kLevels - 1, "10^6 texels per pixel");
  quad(64, 64, -3e5f, 0, 7e5f, 1e6f);
  expectLevel(*ctx, kLevels - 1, "10^6 texels per pixel, negative origin");
  // One texel per pixel (λ = 0) with a unit bias (glTexEnv, GL 1.4): λ = 2.2 → level 2.
  glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 2.2f);
  quad(64, 64, 0, 0, 1, 1);
  expectLevel(*ctx, 2, "bias 2.2");
  // Huge biases are clamped to ±MAX_TEXTURE_LOD_BIAS: the last level, the base level.
  glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 1e30f);
  quad(64, 64, 0, 0, 1, 1);
  expectLevel(*ctx, kLevels - 1, "bias 1e30");
  // At 10^6 texels per pixel a bias of -1e30 clamps to -MAX_TEXTURE_LOD_BIAS: λ = log2(10^6) -
  // max, and NEAREST_MIPMAP_NEAREST takes level ceil(λ + 1/2) - 1 (§3.8.8).
  GLfloat maxBias = 0;
  glGetFloatv(GL_MAX_TEXTURE_LOD_BIAS, &maxBias);
  ASSERT_GE(maxBias, 4.0f);
  const double lambda = std::log2(1e6) - maxBias;
  const int clampedLevel = lambda <= 0.5 ? 0 : std::min(kLevels - 1, int(std::ceil(lambda + 0.5)) - 1);
  glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, -1e30f);
  quad(64, 64, 0, 0, 1e6f, 1e6f);
  expectLevel(*ctx, clampedLevel, "bias -1e30 at 10^6 texels per pixel");
  quad(64, 64, 0, 0, 1, 1);
  expectLevel(*ctx, 0, "bias -1e30 at one texel per pixel");
  glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, std::numeric_limits<float>::infinity());
  quad(64, 64, 0, 0, 1, 1);
  expectLevel(*ctx, kLevels - 1, "bias +Inf");
  // NaN bias: no rule picks the level, but it must be a level, the same everywhere.
  glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, std::numeric_limits<float>::quiet_NaN());
  quad(64, 64, 0, 0, 1, 1);
  expectLevel(*ctx, -1, "bias NaN");
  glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 0.0f);
  // The object's own bias and λ clamps (GL 1.4 TEXTURE_LOD_BIAS, 1.2 MIN_LOD/MAX_LOD).
  glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, -1e30f);
  quad(64, 64, 0, 0, 1e6f, 1e6f);
  expectLevel(*ctx, clampedLevel, "object bias -1e30");
  glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, 0.0f);
  // (MIN_LOD above MAX_LOD leaves the clamp undefined: 1e30 with the default MAX_LOD 1000 gives
  // another level on the reference. 999 is a legal huge minimum.)
  glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, 999.0f);
  quad(64, 64, 0, 0, 1, 1);
  expectLevel(*ctx, kLevels - 1, "MIN_LOD 999");
  glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, -1000.0f);
  glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, -1e30f);
  quad(64, 64, 0, 0, 1e6f, 1e6f);
  expectLevel(*ctx, 0, "MAX_LOD -1e30");
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  EXPECT_TRUE(ctx->guardsIntact());
}

// --- Texture sizes ----------------------------------------------------------------------------

TEST_P(TextureStress, OneByOneTextureIsItsTexelEverywhere) {
  begin(32, 32);
  const uint32_t texel = gltest::rgba(200, 100, 50);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, &texel);
  for (GLenum minF : {GL_NEAREST, GL_LINEAR, GL_LINEAR_MIPMAP_LINEAR, GL_NEAREST_MIPMAP_LINEAR})
    // Not GL_CLAMP: its LINEAR samples blend in the border colour (§3.8.7), rightly.
    for (GLenum wrap : {GLenum(GL_REPEAT), GLenum(GL_CLAMP_TO_EDGE), GLenum(GL_MIRRORED_REPEAT)})
      for (float s0 : {0.0f, -7.25f, 1e6f}) {
        filters(minF, GL_LINEAR, wrap);
        glClear(GL_COLOR_BUFFER_BIT);
        quad(32, 32, s0, -s0, s0 + 3.5f, 0.5f - s0);
        const auto img = ctx->read();
        int bad = 0;
        for (uint32_t p : img) bad += p != texel;
        EXPECT_EQ(bad, 0) << "min filter 0x" << std::hex << minF << " wrap 0x" << wrap << std::dec << " s0 " << s0;
      }
  EXPECT_TRUE(ctx->guardsIntact());
}

// 4096² (64 MiB), texel (x, y) = (x & 255, y & 255, x >> 8 | (y >> 8) << 4): two 128² corners
// mapped one texel per pixel, NEAREST, must be the texels exactly.
TEST_P(TextureStress, FourKTextureCornersAreExact) {
  begin(128, 128);
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
  if (maxSize < 4096) GTEST_SKIP() << "MAX_TEXTURE_SIZE " << maxSize;
  constexpr int kN = 4096;
  std::vector<uint32_t> texels(size_t(kN) * kN);
  for (int y = 0; y < kN; ++y)
    for (int x = 0; x < kN; ++x)
      texels[size_t(y) * kN + size_t(x)] = gltest::rgba(uint8_t(x & 255), uint8_t(y & 255), uint8_t((x >> 8) | ((y >> 8) << 4)));
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, kN, kN, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
  ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  filters(GL_NEAREST, GL_NEAREST);
  for (const int ox : {0, kN - 128})
    for (const int oy : {kN - 128, 0}) {
      glClear(GL_COLOR_BUFFER_BIT);
      quad(128, 128, float(ox) / kN, float(oy) / kN, float(ox + 128) / kN, float(oy + 128) / kN);
      const auto img = ctx->read();
      int bad = 0;
      for (int y = 0; y < 128; ++y)
        for (int x = 0; x < 128; ++x) bad += img[size_t(y) * 128 + size_t(x)] != texels[size_t(oy + y) * kN + size_t(ox + x)];
      EXPECT_EQ(bad, 0) << "corner (" << ox << "," << oy << ")";
    }
  EXPECT_TRUE(ctx->guardsIntact());
}

INSTANTIATE_TEST_SUITE_P(Profiles, TextureStress, gltest::kProfiles, gltest::profileName);

}  // namespace

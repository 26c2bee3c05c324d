// tests/unit/SamplerTest.cpp — the texture samplers on hand-computed values, through the
// internal API (texture/SamplerView.h), no GL context: λ in both profiles (SPEC_NOTES 3.1, 7.3,
// 7.4), level choice at ties (exact 0/1/2, llvmpipe 0/2/2 at λ = 0.5/1.5/2.5, SPEC_NOTES 0), the
// min/mag switch, bilinear and trilinear weights (float and the reference's rounding 8-bit
// lerps), every wrap mode at its edges, GL_CLAMP's 50 % border blend, NPOT repeat,
// completeness (SPEC_NOTES 3.5), the LOD parameters each profile folds, the counters, depth
// comparison, and NaN / Inf / huge coordinates.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <vector>

#include "texture/SampleLod.h"
#include "texture/SampleWrap.h"
#include "texture/SamplerView.h"

namespace {

using namespace gl_compat;

// A texture of `target` whose level i is max(1, w >> i) x max(1, h >> i) x max(1, d >> i),
// levels 0..levels-1, texel (x, y, z) of level i = texel(i, x, y, z) as RGBA8.
using TexelFn = std::function<uint32_t(int level, int x, int y, int z)>;

TextureObject makeTex(TexTarget target, int w, int h, int d, int levels, const TexelFn& texel,
                      GLenum base = GL_RGBA) {
  TextureObject t;
  t.target = target;
  for (int i = 0; i < levels; ++i) {
    TexImage& img = t.levels[size_t(i)];
    img.width = std::max(1, w >> i);
    img.height = target == kTex1D ? 1 : std::max(1, h >> i);
    img.depth = target == kTex3D ? std::max(1, d >> i) : 1;
    img.internalFormat = GLint(base);
    img.fmt.base = base;
    img.texels.resize(size_t(img.width) * img.height * img.depth * 4);
    for (int z = 0; z < img.depth; ++z)
      for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
          const uint32_t v = texel(i, x, y, z);
          uint8_t* p = &img.texels[((size_t(z) * img.height + y) * img.width + x) * 4];
          p[0] = uint8_t(v >> 24), p[1] = uint8_t(v >> 16), p[2] = uint8_t(v >> 8), p[3] = uint8_t(v);
        }
  }
  return t;
}

// Grey g in R, G, B and 255 alpha.
uint32_t grey(int g) { return (uint32_t(g) << 24) | (uint32_t(g) << 16) | (uint32_t(g) << 8) | 255u; }

void setFilters(TextureObject& t, GLenum minF, GLenum magF) {
  t.sampler.minFilter = minF;
  t.sampler.magFilter = magF;
}

struct Quad {
  float c[3][4] = {};
  float out[4][4] = {};
};

// A quad whose lanes are at s0 + (i & 1)·dsdx + (i >> 1)·dsdy (same for t), r = r0.
Quad quadAt(float s0, float t0, float dsdx = 0, float dtdy = 0, float r0 = 0) {
  Quad q;
  for (int i = 0; i < 4; ++i) {
    q.c[0][i] = s0 + float(i & 1) * dsdx;
    q.c[1][i] = t0 + float(i >> 1) * dtdy;
    q.c[2][i] = r0;
  }
  return q;
}

Quad sampleAt(const SamplerView& v, Quad q, SampleCounters* k = nullptr) {
  SampleCounters local;
  v.sample(v, q.c, q.out, k ? *k : local);
  return q;
}

SamplerView build(const TextureObject& t, bool llvm, float unitBias = 0.0f) {
  SamplerView v;
  EXPECT_TRUE(buildSamplerView(t, unitBias, llvm, false, &v));
  EXPECT_NE(v.sample, nullptr);
  return v;
}

int to8(float f) { return int(std::nearbyint(f * 255.0f)); }

// ------------------------------------------------------------------------------------------
// λ

TEST(SamplerLod, FastLog2IsPiecewiseLinear) {
  EXPECT_EQ(sample::fastLog2(1.0f), 0.0f);
  EXPECT_EQ(sample::fastLog2(2.0f), 1.0f);
  EXPECT_EQ(sample::fastLog2(3.0f), 1.5f);    // e = 1, m = 1.5
  EXPECT_EQ(sample::fastLog2(0.75f), -0.5f);  // e = −1, m = 1.5
  EXPECT_EQ(sample::fastLog2(25.0f), 4.5625f);
  EXPECT_TRUE(std::isfinite(sample::fastLog2(0.0f)));
  EXPECT_TRUE(std::isfinite(sample::fastLog2(std::numeric_limits<float>::infinity())));
  EXPECT_TRUE(std::isfinite(sample::fastLog2(std::nanf(""))));
}

// SampleLod.h halfLog2ToFloat is float(½·log2(m)) with libm's log2, bit for bit: over random
// magnitudes of 2^±80 (ρ² of float derivatives), values near powers of two and near 1, and the
// special cases (0, subnormal, negative, ±Inf, NaN).
TEST(SamplerHalfLog2, BitIdenticalToLibm) {
  auto same = [](double m) {
    const float a = sample::halfLog2ToFloat(m), b = float(0.5 * std::log2(m));
    uint32_t ab, bb;
    std::memcpy(&ab, &a, 4);
    std::memcpy(&bb, &b, 4);
    return ab == bb || (a != a && b != b);
  };
  uint64_t s = 12345;
  auto next = [&] {
    s += 0x9E3779B97F4A7C15ull;
    uint64_t z = (s ^ (s >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  };
  int bad = 0;
  for (int i = 0; i < 2000000; ++i) {
    const double u = double(next() >> 11) * 0x1p-53;
    const double m = std::exp2(u * 160.0 - 80.0);
    if (!same(m) && ++bad <= 5) ADD_FAILURE() << "m = " << m;
    const double f = double(float(m));  // a float's square, as the derivatives give
    if (!same(f * f) && ++bad <= 5) ADD_FAILURE() << "m = " << f * f;
  }
  for (int e = -1074; e <= 1023; ++e)
    for (double k : {1.0, 1.0 + 0x1p-52, 1.0 - 0x1p-53, 1.5, 1.9999999})
      if (!same(std::ldexp(k, e)) && ++bad <= 5) ADD_FAILURE() << "m = 2^" << e << " * " << k;
  for (double m : {0.0, -0.0, -1.0, 0x1p-1074, 0x1p-1022, std::numeric_limits<double>::infinity(),
                   -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN(), 1.0,
                   1.0 + 1e-9, 1.0 - 1e-9, 2.0, 4.0, 8.0000001})
    if (!same(m) && ++bad <= 5) ADD_FAILURE() << "m = " << m;
  EXPECT_EQ(bad, 0);
}

class SamplerLambda : public ::testing::Test {
 protected:
  TextureObject t = makeTex(kTex2D, 64, 64, 1, 7, [](int, int, int, int) { return grey(0); });
};

TEST_F(SamplerLambda, ExactRhoIsTheLongerDerivativeVector) {
  SamplerView v = build(t, false);
  // ddx = (3, 4) texels → |ddx| = 5; ddy = (1, 0): λ = log2 5.
  Quad q;
  const float dx[2] = {3.0f / 64, 4.0f / 64}, dy[2] = {1.0f / 64, 0};
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k < 2; ++k) q.c[k][i] = 0.25f + float(i & 1) * dx[k] + float(i >> 1) * dy[k];
  EXPECT_NEAR((sample::quadLambda<2, false>(v, q.c)), std::log2(5.0), 1e-6);
  // 2 texels per pixel along x only: λ = 1 exactly.
  Quad q2 = quadAt(0.25f, 0.25f, 2.0f / 64, 1.0f / 64);
  EXPECT_FLOAT_EQ((sample::quadLambda<2, false>(v, q2.c)), 1.0f);
}

TEST_F(SamplerLambda, LlvmpipeUsesHalfFastLog2OfRhoSquared) {
  SamplerView v = build(t, true);
  Quad q;
  const float dx[2] = {3.0f / 64, 4.0f / 64}, dy[2] = {1.0f / 64, 0};
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k < 2; ++k) q.c[k][i] = 0.25f + float(i & 1) * dx[k] + float(i >> 1) * dy[k];
  // ρ² = 25 = 2^4 · 1.5625 → fast_log2 = 4.5625 → λ = 2.28125 (exact: 2.3219).
  EXPECT_NEAR((sample::quadLambda<2, true>(v, q.c)), 2.28125f, 1e-5);
  Quad q2 = quadAt(0.25f, 0.25f, 2.0f / 64, 1.0f / 64);
  EXPECT_FLOAT_EQ((sample::quadLambda<2, true>(v, q2.c)), 1.0f);  // exact at powers of two
}

TEST_F(SamplerLambda, YDownTakesTheTopRowDerivatives) {
  SamplerView v;
  ASSERT_TRUE(buildSamplerView(t, 0, true, true, &v));
  // Lanes 2,3 are the displayed top row: ddx = lane3 − lane2, ddy = lane0 − lane2. Make the top
  // row 4 texels apart and the bottom row 1: only yDown sees 4.
  Quad q;
  const float s[4] = {0.0f, 1.0f / 64, 0.0f, 4.0f / 64};
  for (int i = 0; i < 4; ++i) q.c[0][i] = s[i], q.c[1][i] = 0.0f;
  EXPECT_FLOAT_EQ((sample::quadLambda<2, true>(v, q.c)), 2.0f);
  v.yDown = false;
  EXPECT_FLOAT_EQ((sample::quadLambda<2, true>(v, q.c)), 0.0f);
}

TEST_F(SamplerLambda, ThreeDimensionalRhoIncludesW) {
  TextureObject t3 = makeTex(kTex3D, 16, 16, 16, 5, [](int, int, int, int) { return grey(0); });
  SamplerView v = build(t3, false);
  Quad q;  // ddx = (2, 0, 2) texels: ρ = 2√2, λ = 1.5
  for (int i = 0; i < 4; ++i) {
    q.c[0][i] = 0.3f + float(i & 1) * 2.0f / 16;
    q.c[1][i] = 0.3f + float(i >> 1) * 1.0f / 16;
    q.c[2][i] = 0.3f + float(i & 1) * 2.0f / 16;
  }
  EXPECT_NEAR((sample::quadLambda<3, false>(v, q.c)), 1.5f, 1e-6);
  EXPECT_NEAR((sample::quadLambda<3, true>(v, q.c)), 1.5f, 1e-6);  // ρ² = 8 is a power of two
}

TEST(SamplerLod, BiasAndClampsPerProfile) {
  TextureObject t = makeTex(kTex2D, 8, 8, 1, 4, [](int, int, int, int) { return grey(0); });
  t.sampler.lodBias = 0.3f;
  t.sampler.minLod = -5.0f;
  t.sampler.maxLod = 2.5f;
  SamplerView e = build(t, false, 0.1f), l = build(t, true, 0.1f);
  EXPECT_FLOAT_EQ(e.bias, 0.4f);
  EXPECT_FLOAT_EQ(l.bias, 102.0f / 256.0f);  // round(0.4 · 256) / 256
  EXPECT_FLOAT_EQ(e.minLod, -5.0f);
  EXPECT_FLOAT_EQ(l.minLod, 0.0f);           // st/mesa raises MIN_LOD to 0
  EXPECT_FLOAT_EQ(l.maxLod, 2.5f);
  t.sampler.lodBias = 40.0f;
  EXPECT_FLOAT_EQ(build(t, false).bias, 16.0f);
  EXPECT_FLOAT_EQ(build(t, true, -100.0f).bias, -16.0f);
  // λ itself is clamped to [MIN_LOD, MAX_LOD].
  SamplerView v = build(t, false);
  EXPECT_FLOAT_EQ(sample::lambdaFinal(v, 0.0f), 2.5f);
  t.sampler.lodBias = 0;
  t.sampler.minLod = 1.25f;
  v = build(t, false);
  EXPECT_FLOAT_EQ(sample::lambdaFinal(v, -3.0f), 1.25f);
  EXPECT_FLOAT_EQ(sample::lambdaFinal(v, std::nanf("")), 1.25f);  // NaN never escapes
}

// ------------------------------------------------------------------------------------------
// Level choice, min/mag switch

// 8x8 with levels 0..3 coloured 10, 20, 30, 40 (grey): the sample tells the level read.
TextureObject levelTex() {
  return makeTex(kTex2D, 8, 8, 1, 4, [](int lv, int, int, int) { return grey(10 * (lv + 1)); });
}

int levelReadAt(GLenum minF, GLenum magF, bool llvm, float bias, SampleCounters* k = nullptr) {
  TextureObject t = levelTex();
  setFilters(t, minF, magF);
  t.sampler.lodBias = bias;
  SamplerView v = build(t, llvm);
  Quad q = sampleAt(v, quadAt(0.25f, 0.25f, 1.0f / 8, 1.0f / 8), k);  // ρ = 1 exactly: λ = bias
  return to8(q.out[0][0]) / 10 - 1;
}

TEST(SamplerLevels, NearestMipTiesExactVsLlvmpipe) {
  const float lambdas[3] = {0.5f, 1.5f, 2.5f};
  const int exact[3] = {0, 1, 2}, llvm[3] = {0, 2, 2};
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(levelReadAt(GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST, false, lambdas[i]), exact[i]) << lambdas[i];
    EXPECT_EQ(levelReadAt(GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST, true, lambdas[i]), llvm[i]) << lambdas[i];
  }
  // Off the ties both agree: λ = 1.5 + 1/64 → level 2, 1.4 → level 1.
  EXPECT_EQ(levelReadAt(GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST, false, 1.5f + 1.0f / 64), 2);
  EXPECT_EQ(levelReadAt(GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST, true, 1.4f), 1);
  EXPECT_EQ(levelReadAt(GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST, false, 1.4f), 1);
  // Past the last level: the last level.
  EXPECT_EQ(levelReadAt(GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST, false, 9.0f), 3);
  EXPECT_EQ(levelReadAt(GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST, true, 9.0f), 3);
}

// Ties from geometry (ρ² = 2, 8, 32: λ = 0.5, 1.5, 2.5 exactly) with default parameters: the
// reference's integer-log2 shortcut rounds up (levels 1, 2, 3); with MIN_LOD 0.25 it rounds to
// even (0, 2, 2) (probed). The exact profile: the spec's 0, 1, 2 either way.
TEST(SamplerLevels, NearestMipGeometryTies) {
  const int f[3] = {1, 2, 4};  // ddx = (f, f) texels, ddy = (0, ½): ρ² = 2f²
  const int up[3] = {1, 2, 3}, even[3] = {0, 2, 2}, exact[3] = {0, 1, 2};
  for (int minLodSet = 0; minLodSet < 2; ++minLodSet)
    for (int i = 0; i < 3; ++i)
      for (bool llvm : {false, true}) {
        TextureObject t = makeTex(kTex2D, 64, 64, 1, 7, [](int lv, int, int, int) { return grey(10 * (lv + 1)); });
        setFilters(t, GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST);
        if (minLodSet) t.sampler.minLod = 0.25f;
        SamplerView v = build(t, llvm);
        Quad q;
        for (int l = 0; l < 4; ++l) {
          q.c[0][l] = 0.25f + float(l & 1) * float(f[i]) / 64;
          q.c[1][l] = 0.25f + float(l & 1) * float(f[i]) / 64 + float(l >> 1) * 0.5f / 64;
        }
        q = sampleAt(v, q);
        const int want = !llvm ? exact[i] : (minLodSet ? even[i] : up[i]);
        EXPECT_EQ(to8(q.out[0][0]) / 10 - 1, want) << "f " << f[i] << " llvm " << llvm << " minLod " << minLodSet;
      }
}

TEST(SamplerLevels, MinMagSwitchPoint) {
  // exact: c = 0.5 for MAG = LINEAR with MIN = NEAREST_MIPMAP_*: λ = 0.4 magnifies (LINEAR on the
  // base level); llvmpipe: c = 0, λ = 0.4 minifies with NEAREST on level 0.
  TextureObject t = makeTex(kTex2D, 8, 8, 1, 4, [](int lv, int x, int, int) { return grey(lv == 0 ? x * 20 : 255); });
  setFilters(t, GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR);
  t.sampler.lodBias = 0.4f;
  // s at texel 2's left quarter: u = 2.25 → LINEAR blends texels 1 and 2 (0.25·20 + 0.75·40 =
  // 35), NEAREST reads texel 2 (40).
  const float s0 = 2.25f / 8;
  SamplerView e = build(t, false), l = build(t, true);
  Quad qe = sampleAt(e, quadAt(s0, 0.5f, 1.0f / 8, 1.0f / 8));
  Quad ql = sampleAt(l, quadAt(s0, 0.5f, 1.0f / 8, 1.0f / 8));
  EXPECT_NEAR(qe.out[0][0] * 255.0f, 35.0f, 1e-3);
  EXPECT_EQ(to8(ql.out[0][0]), 40);
  // λ = 0 exactly magnifies in both; λ slightly above 0.5 minifies (exact: NEAREST on level 1).
  t.sampler.lodBias = 0.0f;
  EXPECT_NEAR(sampleAt(build(t, true), quadAt(s0, 0.5f, 1.0f / 8, 1.0f / 8)).out[0][0] * 255.0f, 35.0f, 0.6f);
  t.sampler.lodBias = 0.51f;
  EXPECT_EQ(to8(sampleAt(build(t, false), quadAt(s0, 0.5f, 1.0f / 8, 1.0f / 8)).out[0][0]), 255);
  // MIN = NEAREST without mipmaps: c = 0 in both profiles.
  setFilters(t, GL_NEAREST, GL_LINEAR);
  t.sampler.lodBias = 0.25f;
  EXPECT_EQ(to8(sampleAt(build(t, false), quadAt(s0, 0.5f, 1.0f / 8, 1.0f / 8)).out[0][0]), 40);
}

TEST(SamplerLevels, LinearMipWeights) {
  // Levels 0 = black and 1 = white; λ from the geometry: 16x16 base, ρ = 2^1.25.
  TextureObject t = makeTex(kTex2D, 16, 16, 1, 5, [](int lv, int, int, int) { return grey(lv == 0 ? 0 : 255); });
  setFilters(t, GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
  const float d = std::pow(2.0f, 0.25f) / 16;
  // exact: λ = 0.25 → 25 % of level 1 = 63.75/255.
  Quad qe = sampleAt(build(t, false), quadAt(0.3f, 0.3f, d, 1.0f / 16));
  EXPECT_NEAR(qe.out[0][0], 0.25f, 1e-5);
  // llvmpipe: ρ² = 2^0.5 = 1.41421 → fast_log2 = 0.41421 → λ = 0.20711 → w8 = trunc(53.02) = 53
  // → lerp8(0, 255, 53) = 53 (SPEC_NOTES 0 measured λ = 1.25 → 53/255; same fraction).
  Quad ql = sampleAt(build(t, true), quadAt(0.3f, 0.3f, d, 1.0f / 16));
  EXPECT_EQ(to8(ql.out[0][0]), 53);
  // λ = 0.75 (ρ² = 2^1.5): exact 191.25, llvmpipe fast_log2(2.8284) = 1.41421 → λ = 0.70711 →
  // w8 = 181 → 180.
  const float d2 = std::pow(2.0f, 0.75f) / 16;
  EXPECT_NEAR(sampleAt(build(t, false), quadAt(0.3f, 0.3f, d2, 1.0f / 16)).out[0][0], 0.75f, 1e-5);
  EXPECT_EQ(to8(sampleAt(build(t, true), quadAt(0.3f, 0.3f, d2, 1.0f / 16)).out[0][0]), 180);
}

// ------------------------------------------------------------------------------------------
// Filter weights, wrap modes

// 4x1 (2D) texture with texels 0, 80, 160, 240 in red, green = 100 throughout.
TextureObject rampTex(GLenum wrap, GLenum filter, int n = 4) {
  TextureObject t = makeTex(kTex2D, n, 1, 1, 1, [](int, int x, int, int) {
    return (uint32_t(x * 80) << 24) | (100u << 16) | 255u;
  });
  setFilters(t, filter, filter);
  t.sampler.wrapS = wrap;
  t.sampler.wrapT = GL_REPEAT;
  t.sampler.borderColor[0] = 1.0f;  // border red 255, green 0, alpha 1
  t.sampler.borderColor[3] = 1.0f;
  return t;
}

// Red at s (×255, unrounded) for one lane.
float redAt(const TextureObject& t, bool llvm, float s) {
  Quad q = sampleAt(build(t, llvm), quadAt(s, 0.5f));
  return q.out[0][0] * 255.0f;
}

TEST(SamplerFilter, BilinearWeightsFloatAndEightBit) {
  TextureObject t = rampTex(GL_REPEAT, GL_LINEAR);
  // u = 1.25·... s = 1.3/4 → u − ½ = 0.8: 0.2·0 + 0.8·80 = 64 (float, both arithmetics of the
  // exact profile); llvmpipe 8-bit: U = roundeven(1.3·256) − 128 = 333 − 128 = 205 → lerp8(0, 80,
  // 205) = (80·205 + 128) >> 8 = 64.56 → 64.
  EXPECT_NEAR(redAt(t, false, 1.3f / 4), 64.0f, 1e-3);
  EXPECT_EQ(int(redAt(t, true, 1.3f / 4) + 0.5f), 64);
  // A value where the rounding lerp differs from the float one: s = 1.1/4 → u − ½ = 0.6 →
  // float 48; U = roundeven(281.6) − 128 = 154 → (80·154 + 128) >> 8 = 48.6 → 48.
  EXPECT_NEAR(redAt(t, false, 1.1f / 4), 48.0f, 1e-3);
  // Where the 1/256 snap shows: u − ½ = 0.0021 (s·4·256 = 128.54) → U = 1 → (80 + 128) >> 8 = 0,
  // float 0.17.
  const float s = 128.54f / 1024.0f;
  EXPECT_NEAR(redAt(t, false, s), 80.0f * (s * 4 - 0.5f), 1e-3);
  EXPECT_EQ(int(redAt(t, true, s) + 0.5f), 0);
  // lerp8 rounds, and is exact at the end points.
  EXPECT_EQ(sample::lerp8(0, 255, 128), 128);
  EXPECT_EQ(sample::lerp8(255, 0, 255), 1);
  EXPECT_EQ(sample::lerp8(10, 200, 0), 10);
  EXPECT_EQ(sample::lerp8(0, 3, 64), 1);  // 0.75 rounds to 1 (a floor lerp gives 0)
}

TEST(SamplerFilter, Bilinear2DIsSeparable) {
  // 2x2: 0, 100 / 200, 40 (bottom row first); at the centre of the four, each weight ¼.
  TextureObject t = makeTex(kTex2D, 2, 2, 1, 1, [](int, int x, int y, int) {
    const int v[2][2] = {{0, 100}, {200, 40}};
    return grey(v[y][x]);
  });
  setFilters(t, GL_LINEAR, GL_LINEAR);
  t.sampler.wrapS = t.sampler.wrapT = GL_CLAMP_TO_EDGE;
  for (bool llvm : {false, true}) {
    Quad q = sampleAt(build(t, llvm), quadAt(0.5f, 0.5f));
    EXPECT_NEAR(q.out[1][0] * 255.0f, 85.0f, llvm ? 0.51f : 1e-3) << llvm;
    // (0.75, 0.25) of the square: u − ½ = 0.75·... s = 0.625 → α = 0.75, t = 0.375 → β = 0.25.
    q = sampleAt(build(t, llvm), quadAt(0.625f, 0.375f));
    const float want = 0.75f * (0.25f * 0 + 0.75f * 100) + 0.25f * (0.25f * 200 + 0.75f * 40);
    EXPECT_NEAR(q.out[1][0] * 255.0f, want, llvm ? 1.0f : 1e-3) << llvm;
  }
}

TEST(SamplerWrap, RepeatEdges) {
  for (bool llvm : {false, true}) {
    TextureObject t = rampTex(GL_REPEAT, GL_LINEAR);
    EXPECT_NEAR(redAt(t, llvm, 0.0f), 120.0f, 0.6f);    // (240 + 0) / 2
    EXPECT_NEAR(redAt(t, llvm, 1.0f), 120.0f, 0.6f);
    EXPECT_NEAR(redAt(t, llvm, -0.75f), 80.0f * 0.5f + 0.0f, 0.6f);  // frac = 0.25: texel 0.5 → 0/80
    TextureObject n = rampTex(GL_REPEAT, GL_NEAREST);
    EXPECT_EQ(redAt(n, llvm, 1.1f), 0.0f);
    EXPECT_EQ(redAt(n, llvm, -0.1f), 240.0f);
    EXPECT_EQ(redAt(n, llvm, -1e-9f), 240.0f);  // s − floor(s) rounds to 1.0: still texel N − 1
  }
}

TEST(SamplerWrap, ClampToEdge) {
  for (bool llvm : {false, true}) {
    TextureObject t = rampTex(GL_CLAMP_TO_EDGE, GL_LINEAR);
    EXPECT_EQ(redAt(t, llvm, 0.0f), 0.0f);
    EXPECT_EQ(redAt(t, llvm, -3.0f), 0.0f);
    EXPECT_NEAR(redAt(t, llvm, 1.0f), 240.0f, 1e-3);
    EXPECT_NEAR(redAt(t, llvm, 7.0f), 240.0f, 1e-3);
    TextureObject n = rampTex(GL_CLAMP_TO_EDGE, GL_NEAREST);
    EXPECT_EQ(redAt(n, llvm, 1.0f), 240.0f);
    EXPECT_EQ(redAt(n, llvm, -0.5f), 0.0f);
  }
}

TEST(SamplerWrap, GLClampBlendsHalfWithTheBorder) {
  for (bool llvm : {false, true}) {
    TextureObject t = rampTex(GL_CLAMP, GL_LINEAR);
    // s ≤ 0: texels −1 (border red 255) and 0 (red 0) half each; s ≥ 1: 240 and 255.
    EXPECT_NEAR(redAt(t, llvm, 0.0f), 127.5f, 1e-3);
    EXPECT_NEAR(redAt(t, llvm, -2.0f), 127.5f, 1e-3);
    EXPECT_NEAR(redAt(t, llvm, 1.0f), 247.5f, 1e-3);
    Quad q = sampleAt(build(t, llvm), quadAt(1.5f, 0.5f));
    EXPECT_NEAR(q.out[1][0] * 255.0f, 50.0f, 1e-3);  // green: 100 and the border's 0
    // NEAREST with CLAMP never reaches the border.
    TextureObject n = rampTex(GL_CLAMP, GL_NEAREST);
    EXPECT_EQ(redAt(n, llvm, -1.0f), 0.0f);
    EXPECT_EQ(redAt(n, llvm, 1.0f), 240.0f);
  }
}

TEST(SamplerWrap, ClampToBorder) {
  for (bool llvm : {false, true}) {
    TextureObject t = rampTex(GL_CLAMP_TO_BORDER, GL_LINEAR);
    EXPECT_NEAR(redAt(t, llvm, 0.0f), 127.5f, 1e-3);   // half border
    EXPECT_NEAR(redAt(t, llvm, -0.5f), 255.0f, 1e-3);  // all border
    EXPECT_NEAR(redAt(t, llvm, 1.5f), 255.0f, 1e-3);
    Quad q = sampleAt(build(t, llvm), quadAt(-0.5f, 0.5f));
    EXPECT_EQ(q.out[1][0], 0.0f);
    TextureObject n = rampTex(GL_CLAMP_TO_BORDER, GL_NEAREST);
    EXPECT_EQ(redAt(n, llvm, -0.01f), 255.0f);
    EXPECT_EQ(redAt(n, llvm, 0.01f), 0.0f);
    EXPECT_EQ(redAt(n, llvm, 1.0f), 255.0f);
  }
}

TEST(SamplerWrap, MirroredRepeat) {
  for (bool llvm : {false, true}) {
    TextureObject t = rampTex(GL_MIRRORED_REPEAT, GL_LINEAR);
    EXPECT_NEAR(redAt(t, llvm, -0.125f), 0.0f, 1e-3);    // mirrors to 0.125: texel 0's centre
    EXPECT_NEAR(redAt(t, llvm, 1.125f), 240.0f, 1e-3);   // floor 1 is odd: 0.875 → texel 3
    EXPECT_NEAR(redAt(t, llvm, 1.375f), 160.0f, 1e-3);   // 0.625 → texel 2
    EXPECT_NEAR(redAt(t, llvm, 2.375f), 80.0f, 1e-3);    // even again: 0.375 → texel 1
    TextureObject n = rampTex(GL_MIRRORED_REPEAT, GL_NEAREST);
    EXPECT_EQ(redAt(n, llvm, 1.1f), 240.0f);
    EXPECT_EQ(redAt(n, llvm, -0.1f), 0.0f);
    EXPECT_EQ(redAt(n, llvm, 2.1f), 0.0f);
  }
}

TEST(SamplerWrap, NpotRepeat) {
  for (bool llvm : {false, true}) {
    TextureObject n = rampTex(GL_REPEAT, GL_NEAREST, 3);  // texels 0, 80, 160
    EXPECT_EQ(redAt(n, llvm, 1.5f), 80.0f);               // floor(1.5) mod 3 = 1
    EXPECT_EQ(redAt(n, llvm, -0.1f), 160.0f);             // 0.9·3 = 2.7 → 2
    EXPECT_EQ(redAt(n, llvm, 5.0f + 0.34f), 80.0f);       // 1.02 → 1
    TextureObject t = rampTex(GL_REPEAT, GL_LINEAR, 3);
    EXPECT_NEAR(redAt(t, llvm, 0.0f), 80.0f, 0.6f);   // (160 + 0) / 2
    EXPECT_NEAR(redAt(t, llvm, 1.0f), 80.0f, 0.6f);
    EXPECT_NEAR(redAt(t, llvm, 0.5f), 80.0f, 0.6f);   // u − ½ = 1: texel 1's centre
  }
}

TEST(SamplerWrap, ThreeDAndOneD) {
  // 3D: 2x2x2 with value 100·z + 50·y + 25·x (grey): the centre averages all eight.
  TextureObject t3 = makeTex(kTex3D, 2, 2, 2, 1, [](int, int x, int y, int z) { return grey(100 * z + 50 * y + 25 * x); });
  setFilters(t3, GL_LINEAR, GL_LINEAR);
  t3.sampler.wrapS = t3.sampler.wrapT = t3.sampler.wrapR = GL_CLAMP_TO_EDGE;
  for (bool llvm : {false, true}) {
    Quad q = sampleAt(build(t3, llvm), quadAt(0.5f, 0.5f, 0, 0, 0.5f));
    EXPECT_NEAR(q.out[0][0] * 255.0f, 87.5f, llvm ? 1.0f : 1e-3);
    q = sampleAt(build(t3, llvm), quadAt(0.25f, 0.75f, 0, 0, 0.75f));  // texel (0, 1, 1) centre
    EXPECT_NEAR(q.out[0][0] * 255.0f, 150.0f, 1e-3);
  }
  TextureObject t1 = makeTex(kTex1D, 4, 1, 1, 1, [](int, int x, int, int) { return grey(x * 80); });
  setFilters(t1, GL_LINEAR, GL_LINEAR);
  t1.sampler.wrapS = GL_MIRRORED_REPEAT;
  EXPECT_NEAR(sampleAt(build(t1, false), quadAt(1.375f, 123.0f)).out[0][0] * 255.0f, 160.0f, 1e-3);
}

// ------------------------------------------------------------------------------------------
// Completeness

TEST(SamplerCompleteness, Rules) {
  SamplerView v;
  TextureObject t = levelTex();  // 8x8, levels 0..3: complete
  EXPECT_TRUE(buildSamplerView(t, 0, false, false, &v));
  EXPECT_EQ(v.maxLevel, 3);
  EXPECT_TRUE(v.mipmapped);
  // A missing level is incomplete for a mipmap filter, fine for LINEAR.
  TextureObject m = t;
  m.levels[2] = TexImage{};
  EXPECT_FALSE(buildSamplerView(m, 0, false, false, &v));
  setFilters(m, GL_LINEAR, GL_LINEAR);
  EXPECT_TRUE(buildSamplerView(m, 0, false, false, &v));
  EXPECT_EQ(v.maxLevel, v.baseLevel);
  EXPECT_FALSE(v.needsLod);
  // MAX_LEVEL = 1 ends the chain at level 1: complete without levels 2, 3.
  m.sampler.minFilter = GL_LINEAR_MIPMAP_LINEAR;
  m.sampler.maxLevel = 1;
  EXPECT_TRUE(buildSamplerView(m, 0, false, false, &v));
  EXPECT_EQ(v.maxLevel, 1);
  // A wrongly sized level.
  TextureObject w = t;
  w.levels[1].width = 3;
  EXPECT_FALSE(buildSamplerView(w, 0, false, false, &v));
  // A level of another internal format.
  TextureObject f = t;
  f.levels[3].internalFormat = GL_RGB;
  EXPECT_FALSE(buildSamplerView(f, 0, false, false, &v));
  // BASE_LEVEL 1: the chain 1..3 sized from level 1; level 0 may be anything.
  TextureObject b = t;
  b.levels[0] = TexImage{};
  b.sampler.baseLevel = 1;
  EXPECT_TRUE(buildSamplerView(b, 0, false, false, &v));
  EXPECT_EQ(v.baseLevel, 1);
  EXPECT_EQ(v.maxLevel, 3);
  // MAX_LEVEL < BASE_LEVEL: mipmap-incomplete; the base alone serves LINEAR.
  b.sampler.maxLevel = 0;
  EXPECT_FALSE(buildSamplerView(b, 0, false, false, &v));
  setFilters(b, GL_LINEAR, GL_NEAREST);
  EXPECT_TRUE(buildSamplerView(b, 0, false, false, &v));
  Quad z = sampleAt(v, quadAt(0.5f, 0.5f));
  EXPECT_EQ(to8(z.out[0][0]), 10 * 2);  // exact: the base level (level 1 is grey 20)
  // llvmpipe profile: the reference samples (0, 0, 0, 0) there (probed on Mesa 22.3.6).
  EXPECT_TRUE(buildSamplerView(b, 0, true, false, &v));
  z = sampleAt(v, quadAt(0.5f, 0.5f));
  for (int c = 0; c < 4; ++c) EXPECT_EQ(z.out[c][0], 0.0f);
  // No base image, a base level beyond the array, a cube map: incomplete.
  TextureObject e;
  EXPECT_FALSE(buildSamplerView(e, 0, false, false, &v));
  TextureObject big = t;
  big.sampler.baseLevel = 99;
  EXPECT_FALSE(buildSamplerView(big, 0, false, false, &v));
  TextureObject cube = t;
  cube.target = kTexCube;
  EXPECT_FALSE(buildSamplerView(cube, 0, false, false, &v));
  // Non-square: 8x2 needs levels 0..3 (8x2, 4x1, 2x1, 1x1).
  TextureObject r = makeTex(kTex2D, 8, 2, 1, 4, [](int, int, int, int) { return grey(1); });
  EXPECT_TRUE(buildSamplerView(r, 0, false, false, &v));
  r.levels[3] = TexImage{};
  EXPECT_FALSE(buildSamplerView(r, 0, false, false, &v));
}

// ------------------------------------------------------------------------------------------
// Counters

TEST(SamplerCounters, LodAndMipQuads) {
  for (bool llvm : {false, true}) {
    SampleCounters k;
    TextureObject t = levelTex();
    setFilters(t, GL_LINEAR, GL_LINEAR);  // min = mag, no mipmaps: no λ
    sampleAt(build(t, llvm), quadAt(0.3f, 0.3f, 0.5f, 0.5f), &k);
    EXPECT_EQ(k.lodQuads, 0u);
    EXPECT_EQ(k.mipQuads, 0u);
    setFilters(t, GL_NEAREST, GL_LINEAR);  // min ≠ mag: λ decides
    sampleAt(build(t, llvm), quadAt(0.3f, 0.3f, 0.5f, 0.5f), &k);
    EXPECT_EQ(k.lodQuads, 1u);
    EXPECT_EQ(k.mipQuads, 0u);
    k = {};
    levelReadAt(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, llvm, -1.0f, &k);  // magnified
    EXPECT_EQ(k.lodQuads, 1u);
    EXPECT_EQ(k.mipQuads, 0u);
    levelReadAt(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, llvm, 0.25f, &k);  // blends levels 0, 1
    EXPECT_EQ(k.mipQuads, 1u);
    levelReadAt(GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR, llvm, 0.25f, &k);  // level 0 only (if minified)
    EXPECT_EQ(k.mipQuads, 1u);
    levelReadAt(GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR, llvm, 2.0f, &k);
    EXPECT_EQ(k.mipQuads, 2u);
    EXPECT_EQ(k.lodQuads, 4u);
  }
}

// ------------------------------------------------------------------------------------------
// Depth textures

TextureObject depthTex(float left, float right) {
  TextureObject t;
  t.target = kTex2D;
  TexImage& img = t.levels[0];
  img.width = 2;
  img.height = 1;
  img.depth = 1;
  img.internalFormat = GL_DEPTH_COMPONENT;
  img.fmt.base = GL_DEPTH_COMPONENT;
  img.fmt.depthBits = 24;
  img.depthTexels = {left, right};
  t.sampler.minFilter = t.sampler.magFilter = GL_LINEAR;
  t.sampler.wrapS = t.sampler.wrapT = GL_CLAMP_TO_EDGE;
  return t;
}

TEST(SamplerDepth, CompareThenFilter) {
  for (bool llvm : {false, true}) {
    TextureObject t = depthTex(0.25f, 0.75f);
    t.sampler.compareMode = GL_COMPARE_R_TO_TEXTURE;
    t.sampler.compareFunc = GL_LEQUAL;
    // Midway between the texels with r = 0.5: texel 0 fails (0.5 > 0.25), texel 1 passes: 0.5.
    Quad q = sampleAt(build(t, llvm), quadAt(0.5f, 0.5f, 0, 0, 0.5f));
    EXPECT_FLOAT_EQ(q.out[0][0], 0.5f);
    EXPECT_FLOAT_EQ(q.out[3][0], 1.0f);  // LUMINANCE: (D, D, D, 1)
    // At texel 1's centre: 1; with GEQUAL: 0.
    q = sampleAt(build(t, llvm), quadAt(0.75f, 0.5f, 0, 0, 0.5f));
    EXPECT_FLOAT_EQ(q.out[0][0], 1.0f);
    t.sampler.compareFunc = GL_GEQUAL;
    q = sampleAt(build(t, llvm), quadAt(0.75f, 0.5f, 0, 0, 0.5f));
    EXPECT_FLOAT_EQ(q.out[0][0], 0.0f);
    // INTENSITY and ALPHA expansion.
    t.sampler.depthTextureMode = GL_ALPHA;
    q = sampleAt(build(t, llvm), quadAt(0.25f, 0.5f, 0, 0, 0.5f));
    EXPECT_FLOAT_EQ(q.out[0][0], 0.0f);
    EXPECT_FLOAT_EQ(q.out[3][0], 1.0f);
    t.sampler.depthTextureMode = GL_INTENSITY;
    q = sampleAt(build(t, llvm), quadAt(0.25f, 0.5f, 0, 0, 0.5f));
    EXPECT_FLOAT_EQ(q.out[2][0], 1.0f);
    EXPECT_FLOAT_EQ(q.out[3][0], 1.0f);
    // No compare: the depth value itself, filtered.
    TextureObject p = depthTex(0.25f, 0.75f);
    q = sampleAt(build(p, llvm), quadAt(0.5f, 0.5f, 0, 0, 0.9f));
    EXPECT_FLOAT_EQ(q.out[0][0], 0.5f);
  }
}

// ------------------------------------------------------------------------------------------
// Non-finite and huge coordinates

TEST(SamplerRobustness, NonFiniteAndHugeCoordinatesGiveFiniteColours) {
  const float inf = std::numeric_limits<float>::infinity();
  const float bad[] = {std::nanf(""), inf, -inf, 1e30f, -1e30f, 1e7f, -1e7f, 3.4e38f};
  const GLenum wraps[] = {GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER, GL_MIRRORED_REPEAT};
  const GLenum filters[] = {GL_NEAREST, GL_LINEAR, GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST,
                            GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_LINEAR};
  for (TexTarget target : {kTex1D, kTex2D, kTex3D})
    for (int npot = 0; npot < 2; ++npot) {
      const int n = npot ? 5 : 8;
      TextureObject t = makeTex(target, n, n, n, 4, [](int lv, int x, int y, int z) { return grey((lv * 50 + x + y + z) & 255); });
      for (GLenum w : wraps)
        for (GLenum f : filters)
          for (GLenum mag : {GL_NEAREST, GL_LINEAR})
            for (bool llvm : {false, true}) {
              t.sampler.wrapS = t.sampler.wrapT = t.sampler.wrapR = w;
              setFilters(t, f, mag);
              SamplerView v;
              if (!buildSamplerView(t, 0, llvm, false, &v)) continue;  // NPOT chains stop early: fine
              for (float b : bad) {
                Quad q;
                for (int i = 0; i < 4; ++i)
                  for (int k = 0; k < 3; ++k) q.c[k][i] = (i == 1 || k == 1) ? b : 0.3f;
                q = sampleAt(v, q);
                for (int c = 0; c < 4; ++c)
                  for (int i = 0; i < 4; ++i) {
                    ASSERT_TRUE(q.out[c][i] >= 0.0f && q.out[c][i] <= 1.0f)
                        << "target " << int(target) << " wrap " << w << " filter " << f << " coord " << b;
                  }
              }
            }
    }
}

TEST(SamplerRobustness, HugeRepeatStillAddressesTexels) {
  for (bool llvm : {false, true}) {
    TextureObject n = rampTex(GL_REPEAT, GL_NEAREST);
    EXPECT_EQ(redAt(n, llvm, 1e7f), 0.0f);                // an integer: texel 0
    EXPECT_EQ(redAt(n, llvm, 1e6f + 0.25f), 80.0f);      // fraction 0.25: texel 1
    EXPECT_EQ(redAt(n, llvm, -1e6f + 0.75f), 240.0f);    // fraction 0.75: texel 3
    TextureObject l = rampTex(GL_REPEAT, GL_LINEAR);
    EXPECT_NEAR(redAt(l, llvm, 1e6f + 0.375f), 80.0f, 1e-3);  // texel 1's centre
  }
}

}  // namespace

// ------------------------------------------------------------------------------------------
// The SIMD instances (2D, REPEAT / CLAMP_TO_EDGE) against the scalar per-axis instance: the same
// bits for every filter pair, both arithmetics of each profile, on random and edge coordinates.
#include "texture/SampleTable.h"

namespace {

TEST(SamplerSimd, BitIdenticalToScalar) {
  using namespace gl_compat::sample;
  uint32_t rng = 12345;
  auto next = [&] { rng = rng * 1664525u + 1013904223u; return rng; };
  for (int npot = 0; npot < 2; ++npot) {
    const int n = npot ? 13 : 16;
    TextureObject t = makeTex(kTex2D, n, npot ? 7 : 16, 1, 5, [&](int, int, int, int) { return next(); });
    for (GLenum wrap : {GL_REPEAT, GL_CLAMP_TO_EDGE})
      for (int fi = 0; fi < 12; ++fi)
        for (int prof = 0; prof < 2; ++prof) {
          const GLenum mins[6] = {GL_NEAREST, GL_LINEAR, GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST,
                                  GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_LINEAR};
          setFilters(t, mins[fi / 2], (fi & 1) ? GL_LINEAR : GL_NEAREST);
          t.sampler.wrapS = t.sampler.wrapT = wrap;
          SamplerView v;
          if (!buildSamplerView(t, 0, prof == 1, false, &v)) continue;  // NPOT chain ends early
          const Arith a = prof ? Arith::LlvmAos : Arith::Exact;
          const SampleQuadFn generic = sampleFn2D(v.minFilter, v.magFilter, WrapClass::Generic, a);
          const SampleQuadFn sse4 =
              sampleFn2D(v.minFilter, v.magFilter, wrap == GL_REPEAT ? WrapClass::Repeat : WrapClass::Edge, a);
          ASSERT_NE(generic, v.sample);
          if (cpuHasAvx2()) {
            EXPECT_EQ(v.sample, sampleFn2DAvx2(v.minFilter, v.magFilter,
                                               wrap == GL_REPEAT ? WrapClass::Repeat : WrapClass::Edge, a));
          }
          for (int k = 0; k < 400; ++k) {
            Quad q;
            const float scale = float(next() % 1000) / 100.0f - 2.0f;
            const float s0 = float(int(next() % 20000) - 10000) / 1000.0f, t0 = float(int(next() % 20000) - 10000) / 1000.0f;
            for (int i = 0; i < 4; ++i) {
              q.c[0][i] = s0 + float(i & 1) * scale / float(n);
              q.c[1][i] = t0 + float(i >> 1) * scale * 0.7f / float(n);
            }
            if (k % 50 == 0) q.c[0][1] = std::nanf("");
            if (k % 50 == 1) q.c[1][2] = 1e30f;
            Quad a1 = q, a2 = q, a3 = q;
            SampleCounters c1, c2, c3;
            v.sample(v, a1.c, a1.out, c1);
            generic(v, a2.c, a2.out, c2);
            sse4(v, a3.c, a3.out, c3);  // the SSE4 build of the SIMD instance (v.sample may be AVX2's)
            for (int c = 0; c < 4; ++c)
              for (int i = 0; i < 4; ++i) {
                ASSERT_EQ(a1.out[c][i], a2.out[c][i]) << "wrap " << wrap << " filters " << fi << " profile " << prof
                                                      << " s " << q.c[0][i] << " t " << q.c[1][i];
                ASSERT_EQ(a3.out[c][i], a2.out[c][i]) << "SSE4, wrap " << wrap << " filters " << fi;
              }
            EXPECT_EQ(c1.lodQuads, c2.lodQuads);
            EXPECT_EQ(c1.mipQuads, c2.mipQuads);
          }
        }
  }
}

}  // namespace

// ------------------------------------------------------------------------------------------
// The shortcuts the SIMD code takes must give the scalar code's bits exactly.
#include "texture/SampleFilter.h"

namespace {

TEST(SamplerSimd, ByteOver255WithoutDivideIsTheQuotient) {
  for (int x = 0; x < 256; ++x) {
    volatile float f = float(x);  // keep the compiler from folding either side
    ASSERT_EQ(sample::unorm8ByMul(f), f / 255.0f) << x;
  }
}

// Coordinates at the places the SIMD shortcuts reason about: ±0, denormals, tiny negatives (frac
// rounds to 1), the last float below 1, texel edges and centres and the 8-bit path's rounding
// ties (k/N, k/N ± 1/(512N)), huge and non-finite values; sizes up to 16384 (the magic-constant
// conversions' range), NPOT and 1-texel levels.
TEST(SamplerSimd, EdgeCoordinatesBitIdenticalToScalar) {
  using namespace gl_compat::sample;
  const float inf = std::numeric_limits<float>::infinity();
  std::vector<float> sp = {0.0f, -0.0f, 1.0f, -1.0f, 2.0f, -2.0f, 0.5f, 1e-10f, -1e-10f, -1e-30f, 1e-40f, -1e-40f,
                           1e30f, -1e30f, 3.4e38f, -3.4e38f, inf, -inf, std::nanf(""), 1e6f + 0.25f, -1e6f + 0.75f,
                           8388608.5f, 0x1.fffffep-1f, -0x1p-24f, -0x1p-25f, 2.5f, 1.00001f, 0.99999f, -0.99999f};
  for (int n : {13, 16, 16384})
    for (int k = 1; k < 40; ++k) {
      const float b = float(k) / float(n);
      for (float d : {0.0f, 0.5f / float(n), 0.5f / float(256 * n), -0.5f / float(256 * n)}) sp.push_back(b + d);
      sp.push_back(-b);
      sp.push_back(std::nextafter(b, 10.0f));
      sp.push_back(std::nextafter(b, -10.0f));
    }
  uint32_t rng = 777;
  auto next = [&] { rng = rng * 1664525u + 1013904223u; return rng; };
  const int sizes[][2] = {{16, 16}, {13, 7}, {1, 1}, {16384, 2}, {2, 16384}};
  const GLenum mins[6] = {GL_NEAREST, GL_LINEAR, GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST,
                          GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_LINEAR};
  int compared = 0;
  for (const auto& sz : sizes) {
    TextureObject t = makeTex(kTex2D, sz[0], sz[1], 1, 15, [&](int, int, int, int) { return next(); });
    for (GLenum wrap : {GL_REPEAT, GL_CLAMP_TO_EDGE})
      for (int fi = 0; fi < 12; ++fi)
        for (int prof = 0; prof < 2; ++prof) {
          setFilters(t, mins[fi / 2], (fi & 1) ? GL_LINEAR : GL_NEAREST);
          t.sampler.wrapS = t.sampler.wrapT = wrap;
          SamplerView v;
          if (!buildSamplerView(t, 0, prof == 1, false, &v)) continue;
          const Arith ar = prof ? Arith::LlvmAos : Arith::Exact;
          const WrapClass wc = wrap == GL_REPEAT ? WrapClass::Repeat : WrapClass::Edge;
          const SampleQuadFn generic = sampleFn2D(v.minFilter, v.magFilter, WrapClass::Generic, ar);
          // v.sample (AVX2's build where the CPU has it) and the SSE4 build against the scalar code.
          const SampleQuadFn simd[2] = {v.sample, sampleFn2D(v.minFilter, v.magFilter, wc, ar)};
          ASSERT_NE(generic, v.sample);
          for (size_t a = 0; a < sp.size(); ++a)
            for (int rep = 0; rep < 2; ++rep) {
              Quad q;
              for (int i = 0; i < 4; ++i) {
                q.c[0][i] = rep ? sp[(a + size_t(i) * 7) % sp.size()] : sp[a] + float(i & 1) / float(sz[0]);
                q.c[1][i] = rep ? sp[(a * 3 + size_t(i)) % sp.size()] : sp[a] + float(i >> 1) / float(sz[1]);
              }
              Quad a2 = q;
              SampleCounters c2;
              generic(v, a2.c, a2.out, c2);
              for (SampleQuadFn fn : simd) {
                Quad a1 = q;
                SampleCounters c1;
                fn(v, a1.c, a1.out, c1);
                ++compared;
                for (int c = 0; c < 4; ++c)
                  for (int i = 0; i < 4; ++i)
                    ASSERT_EQ(std::memcmp(&a1.out[c][i], &a2.out[c][i], 4), 0)
                        << "size " << sz[0] << "x" << sz[1] << " wrap " << wrap << " filters " << fi << " profile "
                        << prof << " s " << q.c[0][i] << " t " << q.c[1][i] << (fn == v.sample ? "" : " (SSE4)");
              }
            }
        }
  }
  EXPECT_GT(compared, 10000);
}

}  // namespace

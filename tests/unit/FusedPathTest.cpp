// tests/unit/FusedPathTest.cpp — the fused textured cores (src/raster/FusedBlock.h) give the
// 4-lane pipeline's pixels, depths and counters: scenes over every fused class (LINEAR and
// LINEAR_MIPMAP_LINEAR, REPEAT and CLAMP_TO_EDGE, power-of-two and not, every base format,
// MODULATE and REPLACE, white and coloured, smooth and flat, affine, perspective and
// projective, depth off/LESS/LEQUAL, partial blocks at an odd-sized border) are drawn in a
// context forced onto the generic path (GL_COMPAT_GENERIC=1, which never takes a fused core)
// and in a default one, and compared byte for byte. Also: the byte shortcut (an 8-bit texel
// under MODULATE by white is its own bytes) proved for every byte value, both arithmetically and
// end to end, and the fused core chosen exactly for the classes it reproduces.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "GLTestUtil.h"
#include "raster/FusedCores.h"
#include "raster/Lanes8.h"
#include "texture/SampleFilter.h"
#include "texture/SampleTable.h"

namespace {

using gltest::Rng;

constexpr int W = 101, H = 67;  // odd: partial quads and blocks on the right and top borders

// GL_COMPAT_GENERIC for the contexts created in the object's lifetime.
struct GenericEnv : gltest::ScopedEnv {
  explicit GenericEnv(const char* value) : ScopedEnv("GL_COMPAT_GENERIC", value) {}
};

void ortho() { gltest::windowOrtho(W, H); }
void perspective() {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1, 1, -0.8, 0.8, 1, 10);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

// A texture of w x h (and its mip chain when mipmapped) in `format`, random bytes.
void texture(Rng& rng, int w, int h, GLenum format, bool mipmapped, GLenum minFilter, GLenum wrap) {
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  for (int l = 0;; ++l) {
    std::vector<uint8_t> img(size_t(w) * size_t(h) * 4);
    for (uint8_t& b : img) b = uint8_t(rng.below(256));
    glTexImage2D(GL_TEXTURE_2D, l, GLint(format), w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
    if (!mipmapped || (w == 1 && h == 1)) break;
    w = w > 1 ? w / 2 : 1;
    h = h > 1 ? h / 2 : 1;
  }
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GLint(minFilter));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GLint(wrap));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GLint(wrap));
}

// Large triangles (most blocks whole) and small ones (most blocks partial or single quads).
void triangles(Rng& rng, int n, bool persp, bool white, bool projective, double texScale) {
  glBegin(GL_TRIANGLES);
  for (int i = 0; i < 3 * n; ++i) {
    if (white) glColor4f(1, 1, 1, 1);
    else glColor4d(rng.uniform(), rng.uniform(), rng.uniform(), rng.uniform());
    const double q = projective ? rng.uniform(0.5, 2.0) : 1.0;
    glTexCoord4d(rng.uniform(-1, 2) * texScale * q, rng.uniform(-1, 2) * texScale * q, 0, q);
    if (persp) glVertex3d(rng.uniform(-4, 4), rng.uniform(-4, 4), rng.uniform(-9, -1.2));
    else glVertex3d(rng.uniform(-20, W + 20), rng.uniform(-20, H + 20), rng.uniform(-0.9, 0.9));
  }
  glEnd();
}

// A full-screen quad (the bench's texquad / plane shapes): whole blocks everywhere.
void screenQuad(bool persp, double repeat) {
  glBegin(GL_QUADS);
  glColor3f(1, 1, 1);
  if (persp) {
    glTexCoord2d(0, 0), glVertex3f(-10, -1, -1.1f);
    glTexCoord2d(repeat, 0), glVertex3f(10, -1, -1.1f);
    glTexCoord2d(repeat, repeat), glVertex3f(10, -1, -9.5f);
    glTexCoord2d(0, repeat), glVertex3f(-10, -1, -9.5f);
  } else {
    glTexCoord2d(0, 0), glVertex3f(0, 0, 0.5f);
    glTexCoord2d(repeat, 0), glVertex3f(W, 0, 0.0f);
    glTexCoord2d(repeat, repeat), glVertex3f(W, H, -0.5f);
    glTexCoord2d(0, repeat), glVertex3f(0, H, 0.0f);
  }
  glEnd();
}

void scene() {
  Rng rng(2024);
  glClearColor(0.2f, 0.1f, 0.3f, 0.6f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_TEXTURE_2D);
  const GLenum formats[] = {GL_RGBA, GL_RGB, GL_LUMINANCE, GL_ALPHA, GL_INTENSITY, GL_LUMINANCE_ALPHA};
  const GLenum depthFuncs[] = {GL_LESS, GL_LEQUAL, GL_LESS};
  int i = 0;
  for (GLenum minFilter : {GL_LINEAR, GL_LINEAR_MIPMAP_LINEAR}) {
    for (GLenum wrap : {GL_REPEAT, GL_CLAMP_TO_EDGE}) {
      for (int size = 0; size < 2; ++size) {
        const bool mip = minFilter != GL_LINEAR;
        const int w = size == 0 ? 32 : 37, h = size == 0 ? 16 : 23;
        texture(rng, w, h, formats[i % 6], mip, minFilter, wrap);
        for (int v = 0; v < 6; ++v, ++i) {
          glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, v % 3 == 2 ? GL_REPLACE : GL_MODULATE);
          glShadeModel(v % 4 == 3 ? GL_FLAT : GL_SMOOTH);
          if (v % 4 == 1) glDisable(GL_DEPTH_TEST);
          else glEnable(GL_DEPTH_TEST), glDepthFunc(depthFuncs[i % 3]);
          const bool persp = v % 2 == 1;
          persp ? perspective() : ortho();
          const double scale = mip ? (v % 3 == 0 ? 6.0 : 1.5) : 1.0;
          triangles(rng, 3, persp, v < 3, v == 4, scale);
          triangles(rng, 2, persp, v >= 3, false, scale);
          screenQuad(persp, mip ? 1.0 + v : 1.3);
        }
      }
    }
  }
  glDisable(GL_TEXTURE_2D);
}

struct Frame {
  std::vector<uint32_t> colour, depth;
  GLCompatStats stats{};
};

Frame render(const char* generic, GLCompatProfile profile) {
  std::unique_ptr<gltest::Context> ctx;
  {
    GenericEnv env(generic);
    ctx = std::make_unique<gltest::Context>(W, H);
  }
  EXPECT_TRUE(ctx->ok());
  Frame f;
  if (!ctx->ok()) return f;
  gl_compatSetProfile(profile);
  gl_compatResetStats();
  scene();
  f.stats = gltest::stats();
  f.colour = ctx->read();
  GLint w = 0, h = 0, bpv = 0;
  void* buf = nullptr;
  EXPECT_EQ(OSMesaGetDepthBuffer(ctx->handle(), &w, &h, &bpv, &buf), GL_TRUE);
  if (buf && bpv == 4) f.depth.assign(static_cast<uint32_t*>(buf), static_cast<uint32_t*>(buf) + size_t(w) * size_t(h));
  EXPECT_TRUE(ctx->guardsIntact());
  return f;
}

class FusedPath : public ::testing::TestWithParam<GLCompatProfile> {};

TEST_P(FusedPath, BitIdenticalToTheQuadPipeline) {
  const Frame fused = render(nullptr, GetParam());
  const Frame generic = render("1", GetParam());
  ASSERT_EQ(fused.colour.size(), size_t(W) * H);
  ASSERT_EQ(generic.colour.size(), size_t(W) * H);
  ASSERT_EQ(fused.depth.size(), generic.depth.size());
  int colourDiffs = 0, depthDiffs = 0;
  for (size_t i = 0; i < fused.colour.size(); ++i) {
    if (fused.colour[i] != generic.colour[i] && ++colourDiffs <= 5)
      ADD_FAILURE() << "colour differs at (" << i % W << "," << i / W << "): " << std::hex << fused.colour[i]
                    << " vs " << generic.colour[i];
    if (fused.depth[i] != generic.depth[i] && ++depthDiffs <= 5)
      ADD_FAILURE() << "depth differs at (" << i % W << "," << i / W << ")";
  }
  EXPECT_EQ(colourDiffs, 0);
  EXPECT_EQ(depthDiffs, 0);
  EXPECT_GT(fused.stats.fragmentsWritten, 50000u);
  EXPECT_GT(fused.stats.mipQuads, 1000u);
  EXPECT_EQ(fused.stats.quadsShaded, generic.stats.quadsShaded);
  EXPECT_EQ(fused.stats.fragmentsShaded, generic.stats.fragmentsShaded);
  EXPECT_EQ(fused.stats.fragmentsWritten, generic.stats.fragmentsWritten);
  EXPECT_EQ(fused.stats.depthTests, generic.stats.depthTests);
  EXPECT_EQ(fused.stats.perspectiveQuads, generic.stats.perspectiveQuads);
  EXPECT_EQ(fused.stats.texCoordQuads, generic.stats.texCoordQuads);
  EXPECT_EQ(fused.stats.lodQuads, generic.stats.lodQuads);
  EXPECT_EQ(fused.stats.mipQuads, generic.stats.mipQuads);
}

// The byte shortcut's premise, for every byte: the unorm8 unpack (SampleFilter.h unorm8ByMul)
// times a colour of exactly 1, clamped and packed as Lanes.h packUnorm8 does (round half to even
// of min(255, v·255)), is the byte again.
TEST(FusedPathBytes, ModulateByWhiteKeepsEveryByte) {
  for (int b = 0; b < 256; ++b) {
    const float t = gl_compat::sample::unorm8ByMul(float(b));
    volatile float one = 1.0f;
    float v = t * one;
    v = v > 0.0f ? v : 0.0f;
    v = v < 1.0f ? v : 1.0f;
    const float scaled = std::fmin(255.0f, v * 255.0f);
    EXPECT_EQ(std::nearbyint(scaled), float(b)) << "byte " << b;
    EXPECT_EQ(t, float(b) / 255.0f) << "byte " << b;  // and the unpack is the correctly rounded quotient
  }
}

// The AoS shortcut under a perspective colour that is oow·(1/oow) (Lanes8.h allNearOne): every
// float v in [kNearOneLo, kNearOneHi] times every unpacked byte, clamped and packed, is the byte,
// and v alone packs to 255. The range must stay narrow: 0.998 would move byte 255 to 254.
TEST(FusedPathBytes, ModulateByNearOneKeepsEveryByte) {
  using gl_compat::lanes8::kNearOneHi;
  using gl_compat::lanes8::kNearOneLo;
  auto pack = [](float v) {
    v = v > 0.0f ? v : 0.0f;
    v = v < 1.0f ? v : 1.0f;
    return std::nearbyint(std::fmin(255.0f, v * 255.0f));
  };
  int values = 0;
  for (float v = kNearOneLo; v <= kNearOneHi; v = std::nextafter(v, 2.0f), ++values) {
    EXPECT_EQ(pack(v), 255.0f) << v;
    for (int b = 0; b < 256; ++b) {
      volatile float colour = v;
      EXPECT_EQ(pack(gl_compat::sample::unorm8ByMul(float(b)) * colour), float(b)) << "byte " << b << " v " << v;
    }
  }
  EXPECT_EQ(values, 7);  // 1 − 4 ulp .. 1 + 2 ulp
  EXPECT_NE(pack(gl_compat::sample::unorm8ByMul(255.0f) * 0.998f), 255.0f);
}

// lanes8::div255 (the exact profile's / 255 without a divide) against the IEEE quotient for every
// float from +0 to 255 (all 1.1·10⁹ bit patterns; about half a second). Returns the mismatches.
__attribute__((target("avx2,fma"))) uint64_t div255Mismatches() {
  using namespace gl_compat::lanes8;
  uint64_t bad = 0;
  constexpr uint32_t kLast = 0x437F0000u;  // 255.0f
  for (uint32_t u = 0; u <= kLast; u += 8) {
    const __m256i bits = _mm256_add_epi32(_mm256_set1_epi32(int(u)), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7));
    const F8 x{_mm256_castsi256_ps(bits)};
    const __m256i ne = _mm256_xor_si256(_mm256_castps_si256(_mm256_div_ps(x.v, _mm256_set1_ps(255.0f))),
                                        bitsOf(div255(x)).v);
    if (!_mm256_testz_si256(ne, ne)) {
      alignas(32) uint32_t o[8];
      _mm256_store_si256(reinterpret_cast<__m256i*>(o), ne);
      for (uint32_t k = 0; k < 8; ++k) bad += o[k] != 0 && u + k <= kLast;
    }
  }
  return bad;
}
TEST(FusedPathDivide, Div255IsTheQuotientOnTheWholeFilterRange) {
  if (!__builtin_cpu_supports("avx2") || !__builtin_cpu_supports("fma")) GTEST_SKIP() << "no AVX2/FMA";
  EXPECT_EQ(div255Mismatches(), 0u);
}

// The exact profile's byte shortcut (FusedBlock.h ByteEnv): for every float x from +0 to 255 (the
// filtered values before the divide), the byte packUnorm8 makes of div255(x) — clamped, times
// 255, rounded half to even — is x rounded half to even (packRounded). Returns the mismatches.
__attribute__((target("avx2,fma"))) uint64_t roundedQuotientMismatches() {
  using namespace gl_compat::lanes8;
  uint64_t bad = 0;
  constexpr uint32_t kLast = 0x437F0000u;  // 255.0f
  for (uint32_t u = 0; u <= kLast; u += 8) {
    const __m256i bits = _mm256_add_epi32(_mm256_set1_epi32(int(u)), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7));
    const F8 x{_mm256_castsi256_ps(bits)};
    const F8 q = clamp01(div255(x));
    const unsigned same = maskBits(eq(packUnorm8(q, q, q, q), packRounded(x, x, x, x)));
    for (uint32_t k = 0; k < 8; ++k) bad += !(same >> k & 1u) && u + k <= kLast;
  }
  return bad;
}
TEST(FusedPathDivide, RoundedQuotientIsTheRoundedValue) {
  if (!__builtin_cpu_supports("avx2") || !__builtin_cpu_supports("fma")) GTEST_SKIP() << "no AVX2/FMA";
  EXPECT_EQ(roundedQuotientMismatches(), 0u);
}

// End to end: a 256 x 1 texture holding every byte value in every channel, read at its texel
// centres (bilinear weight 0 in both arithmetics), MODULATE by white and REPLACE: every pixel is
// its texel, on the fused path and the quad pipeline alike.
class FusedPathEveryByte : public ::testing::TestWithParam<GLCompatProfile> {};
TEST_P(FusedPathEveryByte, TexelCentresGiveTheTexelBytes) {
  constexpr int TW = 256, TH = 4;
  std::vector<uint8_t> img(TW * 4);
  for (int x = 0; x < TW; ++x) {
    img[size_t(x) * 4 + 0] = uint8_t(x);
    img[size_t(x) * 4 + 1] = uint8_t(255 - x);
    img[size_t(x) * 4 + 2] = uint8_t(x * 7);
    img[size_t(x) * 4 + 3] = uint8_t(x * 13 + 5);
  }
  for (const char* generic : {static_cast<const char*>(nullptr), "1"}) {
    for (GLenum mode : {GL_MODULATE, GL_REPLACE}) {
      SCOPED_TRACE(std::string(generic ? "generic " : "default ") + (mode == GL_MODULATE ? "MODULATE" : "REPLACE"));
      std::unique_ptr<gltest::Context> ctx;
      {
        GenericEnv env(generic);
        ctx = std::make_unique<gltest::Context>(TW, TH);
      }
      ASSERT_TRUE(ctx->ok());
      gl_compatSetProfile(GetParam());
      gltest::windowOrtho(TW, TH);
      GLuint t = 0;
      glGenTextures(1, &t);
      glBindTexture(GL_TEXTURE_2D, t);
      glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, TW, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
      glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GLint(mode));
      glEnable(GL_TEXTURE_2D);
      glBegin(GL_QUADS);
      glColor3f(1, 1, 1);
      glTexCoord2f(0, 0), glVertex2f(0, 0);
      glTexCoord2f(1, 0), glVertex2f(TW, 0);
      glTexCoord2f(1, 1), glVertex2f(TW, TH);
      glTexCoord2f(0, 1), glVertex2f(0, TH);
      glEnd();
      const std::vector<uint32_t> px = ctx->read();
      int bad = 0;
      for (int y = 0; y < TH; ++y)
        for (int x = 0; x < TW; ++x) {
          const uint32_t want = gltest::rgba(img[size_t(x) * 4], img[size_t(x) * 4 + 1], img[size_t(x) * 4 + 2],
                                             img[size_t(x) * 4 + 3]);
          if (px[size_t(y) * TW + x] != want && ++bad <= 5)
            ADD_FAILURE() << "(" << x << "," << y << "): " << std::hex << px[size_t(y) * TW + x] << " want " << want;
        }
      EXPECT_EQ(bad, 0);
    }
  }
}

// The fused core is chosen for the classes it reproduces and for nothing else.
TEST(FusedPathSelection, OnlyTheReproducedClasses) {
  using namespace gl_compat;
  if (!__builtin_cpu_supports("avx2") || !__builtin_cpu_supports("fma")) GTEST_SKIP() << "no AVX2/FMA";
  for (bool llvm : {false, true}) {
    const sample::Arith a = llvm ? sample::Arith::LlvmAos : sample::Arith::Exact;
    auto uniforms = [&](Filter minF, Wrap wrap) {
      auto tu = std::make_unique<TextureUniforms>();
      SamplerView& v = tu->view[0];
      v.dims = 2;
      v.llvmpipe = llvm;
      v.minFilter = minF;
      v.magFilter = Filter::Linear;
      v.wrap[0] = v.wrap[1] = wrap;
      const sample::WrapClass wc = wrap == Wrap::Repeat ? sample::WrapClass::Repeat
                                   : wrap == Wrap::ClampToEdge ? sample::WrapClass::Edge
                                                               : sample::WrapClass::Generic;
      v.sample = sample::sampleFn2D(minF, Filter::Linear, wc, a);
      tu->env[0].fast.on = true;
      return tu;
    };
    const RasterKey key = fused::fusedKey(llvm, 5);  // LESS, smooth, perspective
    EXPECT_NE(fused::selectFusedCore(key, *uniforms(Filter::Linear, Wrap::Repeat)), nullptr);
    EXPECT_NE(fused::selectFusedCore(key, *uniforms(Filter::LinearMipmapLinear, Wrap::ClampToEdge)), nullptr);
    EXPECT_EQ(fused::selectFusedCore(key, *uniforms(Filter::Nearest, Wrap::Repeat)), nullptr);
    EXPECT_EQ(fused::selectFusedCore(key, *uniforms(Filter::Linear, Wrap::MirroredRepeat)), nullptr);
    auto zero = uniforms(Filter::Linear, Wrap::Repeat);
    zero->view[0].sample = &sample::sampleQuadZero;
    EXPECT_EQ(fused::selectFusedCore(key, *zero), nullptr);
    auto general = uniforms(Filter::Linear, Wrap::Repeat);
    general->env[0].fast.on = false;
    EXPECT_EQ(fused::selectFusedCore(key, *general), nullptr);
    RasterKey masked = key;
    masked.colorWrite = 0x7;
    EXPECT_EQ(fused::selectFusedCore(masked, *uniforms(Filter::Linear, Wrap::Repeat)), nullptr);
    RasterKey greater = key;
    greater.depthFunc = DepthFunc::Greater;
    EXPECT_EQ(fused::selectFusedCore(greater, *uniforms(Filter::Linear, Wrap::Repeat)), nullptr);
    RasterKey twoUnits = key;
    twoUnits.texUnits = 3;
    EXPECT_EQ(fused::selectFusedCore(twoUnits, *uniforms(Filter::Linear, Wrap::Repeat)), nullptr);
  }
}

INSTANTIATE_TEST_SUITE_P(Profiles, FusedPath, gltest::kProfiles, gltest::profileName);
INSTANTIATE_TEST_SUITE_P(Profiles, FusedPathEveryByte, gltest::kProfiles, gltest::profileName);

}  // namespace

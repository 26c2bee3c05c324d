// src/texture/SampleQuad.h — the sampler template every SampleQuadFn instance is made from:
// magnify or minify by λ, pick the mip level(s), filter each, blend, expand (SPEC_NOTES 3; the
// llvmpipe deviations of SPEC_NOTES 0/7). Everything that can be decided when the view is built
// is a template parameter (dims, both filters, wrap class, profile/arithmetic), so the per-quad
// code is straight-line apart from the λ comparisons. Instances live in SampleTable*.cpp.
#pragma once
#include <type_traits>

#include "texture/SampleFilter.h"
#include "texture/SampleLod.h"
#include "texture/SampleSimd.h"
#include "texture/SampleSimd8.h"
#include "texture/SamplerView.h"

namespace gl_compat::sample {


constexpr bool isMipmap(Filter f) { return f >= Filter::NearestMipmapNearest; }
constexpr bool innerLinear(Filter f) {
  return f == Filter::Linear || f == Filter::LinearMipmapNearest || f == Filter::LinearMipmapLinear;
}
constexpr bool mipLinear(Filter f) { return f == Filter::NearestMipmapLinear || f == Filter::LinearMipmapLinear; }

template <Arith A>
using Acc = std::conditional_t<A == Arith::LlvmAos, int, float>;

// One level at the quad's lanes, in the 0..255 domain: the SIMD code for 2D REPEAT /
// CLAMP_TO_EDGE (SampleSimd.h), the scalar code otherwise; both compute the same bits. (The
// 8-bit arithmetic's SIMD code works on packed texels, in runPlan.)
template <int D, bool Linear, WrapClass WC, Arith A>
inline void sampleLevel(const SamplerView& v, int level, const float (&c)[3][4], Acc<A> (&o)[4][4]) {
  constexpr bool kSimd = D == 2 && WC != WrapClass::Generic;
  if constexpr (A == Arith::LlvmAos) {
    level8<D, Linear, WC>(v, v.level[level], c, o);
  } else {
    if constexpr (kSimd) simd::levelFloat2D<Linear, WC>(v.level[level], c, o);
    else levelFloat<D, Linear, WC>(v, v.level[level], c, o);
  }
}

// The 0..255 results as colours: x / 255 (exactly the unorm8 value for a byte).
template <Arith A>
inline void finish(const Acc<A> (&acc)[4][4], float (&out)[4][4]) {
  for (int ch = 0; ch < 4; ++ch)
    for (int l = 0; l < 4; ++l) out[ch][l] = float(acc[ch][l]) / 255.0f;
}

// What one quad reads, decided once per quad from λ: the filter inside the level(s), level d1,
// and when d2 != d1 the weight of d2.
struct QuadPlan {
  bool linear;
  int d1, d2;
  float frac;
};

// The plan of a quad whose λ is known (planQuad after its λ; counts mipQuads).
template <Filter MinF, Filter MagF, Arith A>
inline QuadPlan planForLambda(const SamplerView& v, float lambda, SampleCounters& k) {
  constexpr bool kLlvm = A != Arith::Exact;
  constexpr bool kMip = isMipmap(MinF);
  constexpr bool kMinLinear = innerLinear(MinF);
  constexpr bool kMagLinear = MagF == Filter::Linear;
  if (lambda <= switchPoint(kLlvm, MinF, MagF)) return QuadPlan{kMagLinear, v.baseLevel, v.baseLevel, 0.0f};
  if constexpr (!kMip) {
    return QuadPlan{kMinLinear, v.baseLevel, v.baseLevel, 0.0f};
  } else if constexpr (!mipLinear(MinF)) {
    const int d = nearestMipLevel(kLlvm, lambda, v.baseLevel, v.maxLevel, v.nearestTiesUp);
    if (d != v.baseLevel) ++k.mipQuads;
    return QuadPlan{kMinLinear, d, d, 0.0f};
  } else {
    const MipPair p = linearMipLevels(lambda, v.baseLevel, v.maxLevel);
    if (p.d2 != v.baseLevel) ++k.mipQuads;  // d2 > d1 ≥ base, or d1 = d2 = q
    return QuadPlan{kMinLinear, p.d1, p.d2, p.frac};
  }
}

template <int D, Filter MinF, Filter MagF, Arith A>
inline QuadPlan planQuad(const SamplerView& v, const float (&c)[3][4], SampleCounters& k) {
  constexpr bool kMinLinear = innerLinear(MinF);
  constexpr bool kMagLinear = MagF == Filter::Linear;
  // A non-mipmapped texture whose filters agree needs no λ (issue 3 "skip what a scene doesn't
  // need"): one filter on the base level.
  if constexpr (!isMipmap(MinF) && kMinLinear == kMagLinear) {
    return QuadPlan{kMagLinear, v.baseLevel, v.baseLevel, 0.0f};
  } else {
    ++k.lodQuads;
    return planForLambda<MinF, MagF, A>(v, quadLambda<D, A != Arith::Exact>(v, c), k);
  }
}

template <int D, bool Linear, WrapClass WC, Arith A>
inline void runPlan(const SamplerView& v, const QuadPlan& p, const float (&c)[3][4], float (&out)[4][4]) {
  if constexpr (A == Arith::LlvmAos && D == 2 && WC != WrapClass::Generic) {
    // llvmpipe's 8-bit path on packed texels, both levels and their blend in 16-bit lanes.
    simd::I4 r = simd::packed8x2D<Linear, WC>(v.level[p.d1], c);
    if (p.d2 != p.d1) r = simd::lerpPacked(r, simd::packed8x2D<Linear, WC>(v.level[p.d2], c), aosMipWeight(p.frac));
    simd::unpackToFloat(r, out);
  } else {
    Acc<A> acc[4][4];
    sampleLevel<D, Linear, WC, A>(v, p.d1, c, acc);
    if (p.d2 != p.d1) {
      Acc<A> b[4][4];
      sampleLevel<D, Linear, WC, A>(v, p.d2, c, b);
      if constexpr (A == Arith::LlvmAos) {
        const int w = aosMipWeight(p.frac);
        for (int ch = 0; ch < 4; ++ch)
          for (int l = 0; l < 4; ++l) acc[ch][l] = lerp8(acc[ch][l], b[ch][l], w);
      } else {
        for (int ch = 0; ch < 4; ++ch)
          for (int l = 0; l < 4; ++l) acc[ch][l] = lerpF(acc[ch][l], b[ch][l], p.frac);
      }
    }
    finish<A>(acc, out);
  }
}

template <int D, Filter MinF, Filter MagF, WrapClass WC, Arith A>
void sampleQuad(const SamplerView& v, const float (&c)[3][4], float (&out)[4][4], SampleCounters& k) {
  const QuadPlan p = planQuad<D, MinF, MagF, A>(v, c, k);
  constexpr bool kMinLinear = innerLinear(MinF), kMagLinear = MagF == Filter::Linear;
  if constexpr (kMinLinear == kMagLinear) {
    runPlan<D, kMagLinear, WC, A>(v, p, c, out);
  } else {
    if (p.linear) runPlan<D, true, WC, A>(v, p, c, out);
    else runPlan<D, false, WC, A>(v, p, c, out);
  }
}

// Depth textures: one generic instance per dims and profile; the filters and wraps are read from
// the view (depth sampling is rare and never on the reference's 8-bit path). The result is
// expanded by DEPTH_TEXTURE_MODE: LUMINANCE (D,D,D,1), INTENSITY (D,D,D,D), ALPHA (0,0,0,D).
template <int D, bool Llvm>
void sampleQuadDepth(const SamplerView& v, const float (&c)[3][4], float (&out)[4][4], SampleCounters& k) {
  const bool magLinear = v.magFilter == Filter::Linear;
  const bool minLinear = innerLinear(v.minFilter);
  const bool mip = isMipmap(v.minFilter);
  float val[4];
  int level = v.baseLevel;
  bool linear = magLinear;
  float frac = 0.0f;
  int level2 = -1;
  if (v.needsLod) {
    ++k.lodQuads;
    const float lambda = quadLambda<D, Llvm>(v, c);
    if (lambda > switchPoint(Llvm, v.minFilter, v.magFilter)) {
      linear = minLinear;
      if (mip) {
        if (!mipLinear(v.minFilter)) {
          level = nearestMipLevel(Llvm, lambda, v.baseLevel, v.maxLevel, v.nearestTiesUp);
        } else {
          const MipPair p = linearMipLevels(lambda, v.baseLevel, v.maxLevel);
          level = p.d1;
          if (p.d2 != p.d1) level2 = p.d2, frac = p.frac;
        }
      }
    }
  }
  if (level != v.baseLevel || level2 >= 0) ++k.mipQuads;
  levelDepth<D>(v, v.level[level], linear, c, val);
  if (level2 >= 0) {
    float b[4];
    levelDepth<D>(v, v.level[level2], linear, c, b);
    for (int l = 0; l < 4; ++l) val[l] = lerpF(val[l], b[l], frac);
  }
  for (int l = 0; l < 4; ++l) {
    const float d = val[l];
    switch (v.depthMode) {
      case GL_INTENSITY: out[0][l] = out[1][l] = out[2][l] = out[3][l] = d; break;
      case GL_ALPHA: out[0][l] = out[1][l] = out[2][l] = 0.0f, out[3][l] = d; break;
      default: out[0][l] = out[1][l] = out[2][l] = d, out[3][l] = 1.0f; break;  // LUMINANCE
    }
  }
}

}  // namespace gl_compat::sample

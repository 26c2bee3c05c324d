// src/raster/FusedSample.h — the 2D samplers the fused textured cores inline (FusedBlock.h):
// LINEAR and LINEAR_MIPMAP_LINEAR minification with LINEAR magnification, REPEAT or
// CLAMP_TO_EDGE on both axes, on the eight lanes of a 4x2 block (raster/Lanes8.h), in the two
// arithmetics of the sampler instances they replace (texture/SampleQuad.h):
// - AoS (llvmpipe profile): SampleSimd8.h's 8-bit filter, packed RGBA8 results;
// - Exact: SampleSimd.h's float filter on 0..255 values, then / 255.
// Each lane runs the 4-lane code's operations in the same order (the wrap, the texel indices,
// the 16-bit lerps, the float lerps), so the results are the instances' bits; λ, the levels
// and the counters come from the very same planQuad, once per 2x2 quad of the block (quad A =
// lanes 0, 1, 4, 5; quad B = lanes 2, 3, 6, 7). FusedPathTest and GenericPathTest compare.
#pragma once
#include "raster/Lanes8.h"
#include "texture/SampleQuad.h"

namespace gl_compat::fused {

using namespace lanes8;
using sample::Arith;
using sample::WrapClass;

typedef uint8_t VU8x16 __attribute__((vector_size(16)));
typedef uint16_t VU16x16 __attribute__((vector_size(32)));

// SampleSimd.h maxNaNLow (x86: MAXPS returns its second operand for NaN).
GL_COMPAT_AVX2_INLINE F8 maxNaNLow(F8 v, F8 lo) { return max(v, lo); }
// SampleSimd.h rintSmall: |f| < 2^22 to int32 by the 1.5·2^23 magic.
GL_COMPAT_AVX2_INLINE I8 rintSmall(F8 f) {
  return sub(bitsOf(add(f, splat(sample::simd::kMagic))), isplat(sample::simd::kMagicBits));
}
// SampleSimd.h fracRepeat4.
GL_COMPAT_AVX2_INLINE F8 fracRepeat(F8 s) {
  const F8 f = sub(s, floor(s));
  return min(maxNaNLow(f, splat(0.0f)), splat(0x1.fffffep-1f));
}
// SampleSimd.h repeatPair4.
template <bool Pot>
GL_COMPAT_AVX2_INLINE void repeatPair(I8 i, int n, I8& i0, I8& i1) {
  if constexpr (Pot) {
    i0 = band(i, isplat(n - 1));
    i1 = band(add(i, isplat(1)), isplat(n - 1));
  } else {
    i0 = add(i, band(shiftRightArith<31>(i), isplat(n)));
    const I8 j = add(i0, isplat(1));
    i1 = andNot(eq(j, isplat(n)), j);
  }
}

struct Taps {
  I8 i0, i1;
  I8 w;  // AoS: weight of i1 in 1/256 steps
  F8 a;  // float: weight of i1
};

// SampleSimd8.h linear8x4 (see there for why each step gives wrapLinear8's values).
template <WrapClass WC, bool Pot>
GL_COMPAT_AVX2_INLINE Taps linearAos(F8 s, int n) {
  const float n256 = float(n) * 256.0f;
  I8 u;
  if constexpr (WC == WrapClass::Repeat) {
    const F8 x = mul(fracRepeat(s), splat(n256));
    u = sub(bitsOf(add(x, splat(8388608.0f))), isplat(0x4B000000 + 128));
  } else {
    const F8 x = min(maxNaNLow(mul(s, splat(n256)), splat(-256.0f)), splat(n256 - 1.0f));
    u = sub(rintSmall(x), isplat(128));
  }
  const I8 i = shiftRightArith<8>(u);
  Taps t;
  t.w = band(u, isplat(255));
  if constexpr (WC == WrapClass::Repeat) {
    repeatPair<Pot>(i, n, t.i0, t.i1);
  } else {
    t.i0 = max(i, isplat(0));
    t.i1 = min(max(add(i, isplat(1)), isplat(0)), isplat(n - 1));
  }
  return t;
}

// SampleSimd.h linear4 (the float path's taps).
template <WrapClass WC, bool Pot>
GL_COMPAT_AVX2_INLINE Taps linearFloat(F8 s, int n) {
  const F8 fn = splat(float(n));
  Taps t;
  if constexpr (WC == WrapClass::Repeat) {
    const F8 u = sub(mul(fracRepeat(s), fn), splat(0.5f));
    const F8 f = floor(u);
    t.a = sub(u, f);
    repeatPair<Pot>(rintSmall(f), n, t.i0, t.i1);
  } else {
    F8 u = sub(mul(s, fn), splat(0.5f));
    u = min(maxNaNLow(u, splat(0.0f)), splat(float(n) - 1.0f));
    const F8 f = floor(u);
    t.a = sub(u, f);
    t.i0 = rintSmall(f);
    t.i1 = min(add(t.i0, isplat(1)), isplat(n - 1));
  }
  return t;
}

struct Footprint {
  I8 t00, t10, t01, t11;
};
GL_COMPAT_AVX2_INLINE Footprint footprint(const LevelView& L, const Taps& x, const Taps& y) {
  const I8 r0 = mulLo(y.i0, isplat(L.w)), r1 = mulLo(y.i1, isplat(L.w));
  Footprint f;
  // By pairs when no lane's x pair wraps or is clamped (SampleSimd.h footprint4), else by texel.
  if (maskBits(eq(x.i1, add(x.i0, isplat(1)))) == 0xFFu) {
    gatherPairs(L.texels, add(r0, x.i0), f.t00, f.t10);
    gatherPairs(L.texels, add(r1, x.i0), f.t01, f.t11);
  } else {
    f = Footprint{gather(L.texels, add(r0, x.i0)), gather(L.texels, add(r0, x.i1)), gather(L.texels, add(r1, x.i0)),
                  gather(L.texels, add(r1, x.i1))};
  }
  return f;
}

GL_COMPAT_AVX2_INLINE VU8x16 bytes(__m128i v) { return reinterpret_cast<VU8x16>(v); }
GL_COMPAT_AVX2_INLINE __m128i raw(VU8x16 v) { return reinterpret_cast<__m128i>(v); }
// Each of four pixels' weights (byte 4k) on its four channels' 16-bit lanes.
GL_COMPAT_AVX2_INLINE VU16x16 spreadWeights(__m128i w) {
  const VU8x16 b = bytes(w);
  return __builtin_convertvector(__builtin_shufflevector(b, b, 0, 0, 0, 0, 4, 4, 4, 4, 8, 8, 8, 8, 12, 12, 12, 12),
                                 VU16x16);
}
// SampleSimd8.h packedLinear2D's lerps on the four pixels of one half.
GL_COMPAT_AVX2_INLINE __m128i bilerp8(__m128i t00, __m128i t10, __m128i t01, __m128i t11, __m128i wxv,
                                      __m128i wyv) {
  const VU16x16 a = __builtin_convertvector(bytes(t00), VU16x16);
  const VU16x16 b = __builtin_convertvector(bytes(t10), VU16x16);
  const VU16x16 c = __builtin_convertvector(bytes(t01), VU16x16);
  const VU16x16 d = __builtin_convertvector(bytes(t11), VU16x16);
  const VU16x16 wx = spreadWeights(wxv), wy = spreadWeights(wyv);
  const VU16x16 h = (a + (((b - a) * wx + 128) >> 8)) & 255;
  const VU16x16 v = (c + (((d - c) * wx + 128) >> 8)) & 255;
  return raw(__builtin_convertvector(h + (((v - h) * wy + 128) >> 8), VU8x16));
}

// One level, bilinear, AoS: packed RGBA8 per lane (SampleSimd8.h packed8x2D's values).
template <WrapClass WC, bool Pot>
GL_COMPAT_AVX2_INLINE I8 levelAosImpl(const LevelView& L, F8 s, F8 t) {
  const Taps x = linearAos<WC, Pot>(s, L.w), y = linearAos<WC, Pot>(t, L.h);
  const Footprint f = footprint(L, x, y);
  return combine(bilerp8(half0(f.t00), half0(f.t10), half0(f.t01), half0(f.t11), half0(x.w), half0(y.w)),
                 bilerp8(half1(f.t00), half1(f.t10), half1(f.t01), half1(f.t11), half1(x.w), half1(y.w)));
}
template <WrapClass WC>
GL_COMPAT_AVX2_INLINE I8 levelAos(const LevelView& L, F8 s, F8 t) {
  if (WC == WrapClass::Repeat && sample::simd::isPot(L.w) && sample::simd::isPot(L.h))
    return levelAosImpl<WC, true>(L, s, t);
  return levelAosImpl<WC, false>(L, s, t);
}

// SampleSimd8.h lerpPacked with the weight of quad A on lanes 0, 1, 4, 5 and quad B's on the
// others: in each half, 16-bit lanes 0..7 are quad A's two pixels, 8..15 quad B's.
GL_COMPAT_AVX2_INLINE __m128i lerpHalf(__m128i p, __m128i q, const VU16x16& w) {
  const VU16x16 a = __builtin_convertvector(bytes(p), VU16x16);
  const VU16x16 b = __builtin_convertvector(bytes(q), VU16x16);
  return raw(__builtin_convertvector(a + (((b - a) * w + 128) >> 8), VU8x16));
}
GL_COMPAT_AVX2_INLINE I8 lerpPacked(I8 p, I8 q, int wA, int wB) {
  const uint16_t a = uint16_t(wA), b = uint16_t(wB);
  const VU16x16 w = {a, a, a, a, a, a, a, a, b, b, b, b, b, b, b, b};
  return combine(lerpHalf(half0(p), half0(q), w), lerpHalf(half1(p), half1(q), w));
}

GL_COMPAT_AVX2_INLINE F8 lerp(F8 a, F8 b, F8 w) { return add(a, mul(w, sub(b, a))); }
// Channel C of each lane's packed RGBA8 texel as a float 0..255: a mask, a shift or (the middle
// channels) one byte shuffle to the low byte, zeros elsewhere — the same integer either way.
template <int C>
GL_COMPAT_AVX2_INLINE F8 channelF(I8 t) {
  if constexpr (C == 0) return toFloat(band(t, isplat(255)));
  else if constexpr (C == 3) return toFloat(shiftRightLogical<24>(t));
  else return toFloat(byteToLane<C>(t));
}

// One level, bilinear, float path on 0..255 values (SampleSimd.h levelFloat2DImpl's lerps: x on
// both rows, then y).
template <WrapClass WC, bool Pot>
GL_COMPAT_AVX2_INLINE void levelFloatImpl(const LevelView& L, F8 s, F8 t, F8 (&o)[4]) {
  const Taps x = linearFloat<WC, Pot>(s, L.w), y = linearFloat<WC, Pot>(t, L.h);
  const Footprint f = footprint(L, x, y);
  auto ch = [&](auto cTag) GL_COMPAT_AVX2_LAMBDA {
    constexpr int C = decltype(cTag)::value;
    const F8 a = lerp(channelF<C>(f.t00), channelF<C>(f.t10), x.a);
    const F8 b = lerp(channelF<C>(f.t01), channelF<C>(f.t11), x.a);
    o[C] = lerp(a, b, y.a);
  };
  ch(std::integral_constant<int, 0>());
  ch(std::integral_constant<int, 1>());
  ch(std::integral_constant<int, 2>());
  ch(std::integral_constant<int, 3>());
}
template <WrapClass WC>
GL_COMPAT_AVX2_INLINE void levelFloat(const LevelView& L, F8 s, F8 t, F8 (&o)[4]) {
  if (WC == WrapClass::Repeat && sample::simd::isPot(L.w) && sample::simd::isPot(L.h))
    levelFloatImpl<WC, true>(L, s, t, o);
  else
    levelFloatImpl<WC, false>(L, s, t, o);
}

// The two quads' plans (SampleQuad.h planQuad, on each quad's lanes in its lane order 0..3); a
// quad with no live lane counts into a scratch counter, as the 4-lane pipeline never samples it.
// The last λ computed in a core call and the coordinate differences it came from (see planBlock).
struct LodCache {
  float d[4] = {0, 0, 0, 0};
  float lambda = 0;
  bool valid = false;
};

template <Filter MinF, Arith A>
GL_COMPAT_AVX2_INLINE void planBlock(const SamplerView& v, F8 s, F8 t, bool liveA, bool liveB, SampleCounters& k,
                                     LodCache& cache, sample::QuadPlan& pA, sample::QuadPlan& pB) {
  alignas(32) float sv[8], tv[8];
  _mm256_store_ps(sv, s.v);
  _mm256_store_ps(tv, t.v);
  const float cA[3][4] = {{sv[0], sv[1], sv[4], sv[5]}, {tv[0], tv[1], tv[4], tv[5]}, {0, 0, 0, 0}};
  const float cB[3][4] = {{sv[2], sv[3], sv[6], sv[7]}, {tv[2], tv[3], tv[6], tv[7]}, {0, 0, 0, 0}};
  static_assert(sample::isMipmap(MinF), "a λ per quad (SampleQuad.h planQuad's mipmapped branch)");
  constexpr bool kLlvm = A != Arith::Exact;
  SampleCounters scratch;
  SampleCounters& kA = liveA ? k : scratch;
  SampleCounters& kB = liveB ? k : scratch;
  // λ depends on the quad's coordinate differences alone (SampleLod.h quadDerivatives: (c[ox] −
  // c[o])·size, squared, so ±0 alike): a quad whose differences equal those of the last λ
  // computed — everywhere in an affine mapping, nearly everywhere along a perspective row — has
  // that λ, without another log2.
  const int o = v.yDown ? 2 : 0, ox = v.yDown ? 3 : 1, oy = v.yDown ? 0 : 2;
  auto lambdaOf = [&](const float (&c)[3][4]) GL_COMPAT_AVX2_LAMBDA {
    const float d[4] = {c[0][ox] - c[0][o], c[0][oy] - c[0][o], c[1][ox] - c[1][o], c[1][oy] - c[1][o]};
    if (cache.valid && d[0] == cache.d[0] && d[1] == cache.d[1] && d[2] == cache.d[2] && d[3] == cache.d[3])
      return cache.lambda;
    cache.lambda = sample::quadLambda<2, kLlvm>(v, c);
    for (int i = 0; i < 4; ++i) cache.d[i] = d[i];
    cache.valid = true;
    return cache.lambda;
  };
  ++kA.lodQuads;
  pA = sample::planForLambda<MinF, Filter::Linear, A>(v, lambdaOf(cA), kA);
  ++kB.lodQuads;
  pB = sample::planForLambda<MinF, Filter::Linear, A>(v, lambdaOf(cB), kB);
}

constexpr unsigned kQuadALanes = 0x33, kQuadBLanes = 0xCC;

// The AoS sampler of a block: packed RGBA8 per lane.
template <Filter MinF, WrapClass WC>
struct AosSampler {
  static constexpr Arith kArith = Arith::LlvmAos;
  template <class Counters>
  GL_COMPAT_AVX2_INLINE static I8 sample(const SamplerView& v, F8 s, F8 t, bool liveA, bool liveB, Counters& k,
                                          LodCache& cache) {
    if constexpr (MinF == Filter::Linear) {
      return levelAos<WC>(v.level[v.baseLevel], s, t);
    } else {
      sample::QuadPlan pA, pB;
      planBlock<MinF, kArith>(v, s, t, liveA, liveB, k, cache, pA, pB);
      auto run = [&](const sample::QuadPlan& p, int wA, int wB) GL_COMPAT_AVX2_LAMBDA {
        I8 r = levelAos<WC>(v.level[p.d1], s, t);
        if (p.d2 != p.d1) r = lerpPacked(r, levelAos<WC>(v.level[p.d2], s, t), wA, wB);
        return r;
      };
      const int wA = sample::aosMipWeight(pA.frac), wB = sample::aosMipWeight(pB.frac);
      if (pA.d1 == pB.d1 && pA.d2 == pB.d2) return run(pA, wA, wB);
      return select(laneMask(kQuadALanes), run(pA, wA, wA), run(pB, wB, wB));
    }
  }
};

// The exact profile's sampler of a block: colours in [0, 1] per channel (SampleQuad.h finish:
// the 0..255 result divided by 255).
template <Filter MinF, WrapClass WC>
struct ExactSampler {
  static constexpr Arith kArith = Arith::Exact;
  template <class Counters>
  GL_COMPAT_AVX2_INLINE static void sample(const SamplerView& v, F8 s, F8 t, bool liveA, bool liveB, Counters& k,
                                           LodCache& cache, F8 (&out)[4]) {
    F8 acc[4];
    if constexpr (MinF == Filter::Linear) {
      levelFloat<WC>(v.level[v.baseLevel], s, t, acc);
    } else {
      sample::QuadPlan pA, pB;
      planBlock<MinF, kArith>(v, s, t, liveA, liveB, k, cache, pA, pB);
      auto run = [&](const sample::QuadPlan& p, F8 frac, F8 (&o)[4]) GL_COMPAT_AVX2_LAMBDA {
        levelFloat<WC>(v.level[p.d1], s, t, o);
        if (p.d2 != p.d1) {
          F8 b[4];
          levelFloat<WC>(v.level[p.d2], s, t, b);
          for (int c = 0; c < 4; ++c) o[c] = lerp(o[c], b[c], frac);  // SampleFilter.h lerpF
        }
      };
      const I8 quadA = laneMask(kQuadALanes);
      if (pA.d1 == pB.d1 && pA.d2 == pB.d2) {
        run(pA, select(quadA, splat(pA.frac), splat(pB.frac)), acc);
      } else {
        F8 b[4];
        run(pA, splat(pA.frac), acc);
        run(pB, splat(pB.frac), b);
        for (int c = 0; c < 4; ++c) acc[c] = select(quadA, acc[c], b[c]);
      }
    }
    // acc is in [0, 255]: bilinear and mip lerps a + w·(b − a), w in [0, 1], stay between their
    // ends in float (w·(b − a) rounds to at most |b − a|), so div255 is the quotient's bits.
    for (int c = 0; c < 4; ++c) out[c] = div255(acc[c]);
  }
};

}  // namespace gl_compat::fused

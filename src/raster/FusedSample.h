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
// Sixteen bytes zero-extended to sixteen 16-bit lanes in one VPMOVZXBW (GCC lowers the generic
// __builtin_convertvector to two 128-bit extensions, a byte shift and an insert).
GL_COMPAT_AVX2_INLINE VU16x16 widen(__m128i v) { return reinterpret_cast<VU16x16>(_mm256_cvtepu8_epi16(v)); }
// Each of four pixels' weights (byte 4k) on its four channels' 16-bit lanes.
GL_COMPAT_AVX2_INLINE VU16x16 spreadWeights(__m128i w) {
  return widen(_mm_shuffle_epi8(w, _mm_setr_epi8(0, 0, 0, 0, 4, 4, 4, 4, 8, 8, 8, 8, 12, 12, 12, 12)));
}
// SampleSimd8.h packedLinear2D's lerps on the four pixels of one half.
GL_COMPAT_AVX2_INLINE __m128i bilerp8(__m128i t00, __m128i t10, __m128i t01, __m128i t11, __m128i wxv,
                                      __m128i wyv) {
  const VU16x16 a = widen(t00);
  const VU16x16 b = widen(t10);
  const VU16x16 c = widen(t01);
  const VU16x16 d = widen(t11);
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
  const VU16x16 a = widen(p);
  const VU16x16 b = widen(q);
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

// The last λ pair computed in a core call and the coordinate differences it came from (see
// planBlock).
struct LodCache {
  alignas(32) float d[8] = {};  // blockDifferences' layout
  float lambda[2] = {0, 0};
  bool valid = false;
  // λ of a quad whose ρ² ≤ 1 when that λ is sure to magnify (see blockLambdaBase): the view's
  // lambdaFinal(0) if it is ≤ 0, else NaN (the shortcut is off). Set by the core (FusedBlock.h).
  float lambdaUpTo1 = __builtin_nanf("");
};

// Both quads' coordinate differences at once, as SampleLod.h quadDerivatives takes them (before
// the size): with yDown the quad's origin row is the block's second row. Lanes: [dsxA, dsxB,
// dsyA, dsyB | dtxA, dtxB, dtyA, dtyB], dx = c[ox] − c[o], dy = c[oy] − c[o] (quad A = block
// lanes 0, 1, 4, 5, quad B = 2, 3, 6, 7; o, ox, oy = 0, 1, 2, or 2, 3, 0 with yDown).
GL_COMPAT_AVX2_INLINE __m256 blockDifferences(bool yDown, F8 s, F8 t) {
  // R: the origin row of s and of t, Q: the other row (one 128-bit half each).
  const __m256 r = yDown ? _mm256_permute2f128_ps(s.v, t.v, 0x31) : _mm256_permute2f128_ps(s.v, t.v, 0x20);
  const __m256 q = yDown ? _mm256_permute2f128_ps(s.v, t.v, 0x20) : _mm256_permute2f128_ps(s.v, t.v, 0x31);
  const __m256 hi = _mm256_shuffle_ps(r, q, _MM_SHUFFLE(2, 0, 3, 1));  // R1 R3 Q0 Q2
  const __m256 lo = _mm256_shuffle_ps(r, r, _MM_SHUFFLE(2, 0, 2, 0));  // R0 R2 R0 R2
  return _mm256_sub_ps(hi, lo);
}

// SampleLod.h halfLog2ToFloat on two doubles: the same operations lane by lane (the bucket
// table, the series, the midpoint test); a lane whose m is not a positive normal number, whose
// |½·L| < 2^−8 or whose result lies near a rounding boundary takes the scalar function, which
// then asks libm — so each lane is halfLog2ToFloat's float.
GL_COMPAT_AVX2_INLINE void halfLog2ToFloat2(__m128d m, float (&out)[2]) {
  const __m128i b = _mm_castpd_si128(m);
  const __m128i biased = _mm_srli_epi64(b, 52);  // sign bit included, as the scalar code
  const __m128i rangeOk = _mm_and_si128(_mm_cmpgt_epi64(biased, _mm_setzero_si128()),
                                        _mm_cmpgt_epi64(_mm_set1_epi64x(2047), biased));
  const __m128i idx = _mm_and_si128(_mm_srli_epi64(b, 44), _mm_set1_epi64x(0xFF));
  const __m128d invC = _mm_i64gather_pd(sample::kHalfLog2Table.invC, idx, 8);
  const __m128d log2C = _mm_i64gather_pd(sample::kHalfLog2Table.log2C, idx, 8);
  // e = biased − 1023 as a double (the low 32 bits of each 64-bit lane, exact in int32).
  const __m128d e = _mm_cvtepi32_pd(_mm_sub_epi32(_mm_shuffle_epi32(biased, _MM_SHUFFLE(3, 1, 2, 0)),
                                                  _mm_set1_epi32(1023)));
  const __m128d x = _mm_castsi128_pd(_mm_or_si128(_mm_and_si128(b, _mm_set1_epi64x(0x000FFFFFFFFFFFFFll)),
                                                  _mm_set1_epi64x(0x3FF0000000000000ll)));
  const __m128d r = _mm_sub_pd(_mm_mul_pd(x, invC), _mm_set1_pd(1.0));
  const __m128d r2 = _mm_mul_pd(r, r);
  const __m128d ln1p = _mm_add_pd(_mm_add_pd(r, _mm_mul_pd(r2, _mm_set1_pd(-0.5))),
                                  _mm_mul_pd(_mm_mul_pd(r2, r), _mm_set1_pd(1.0 / 3.0)));
  const __m128d L = _mm_add_pd(e, _mm_add_pd(log2C, _mm_mul_pd(ln1p, _mm_set1_pd(1.4426950408889634))));
  const __m128d y = _mm_mul_pd(_mm_set1_pd(0.5), L);
  const __m128 f = _mm_cvtpd_ps(y);  // lanes 0, 1
  const __m128d absMask = _mm_castsi128_pd(_mm_set1_epi64x(0x7FFFFFFFFFFFFFFFll));
  const __m128d ay = _mm_and_pd(y, absMask);
  const __m128d eps = _mm_add_pd(_mm_set1_pd(1e-11), _mm_mul_pd(ay, _mm_set1_pd(1e-14)));
  const __m128i fb = _mm_castps_si128(f);
  const __m128d fd0 = _mm_cvtps_pd(f);
  const __m128d fu = _mm_cvtps_pd(_mm_castsi128_ps(_mm_add_epi32(fb, _mm_set1_epi32(1))));
  const __m128d fdn = _mm_cvtps_pd(_mm_castsi128_ps(_mm_sub_epi32(fb, _mm_set1_epi32(1))));
  const __m128d m1 = _mm_mul_pd(_mm_add_pd(fd0, fu), _mm_set1_pd(0.5));
  const __m128d m2 = _mm_mul_pd(_mm_add_pd(fd0, fdn), _mm_set1_pd(0.5));
  // |y − m| is the scalar code's (y > m ? y − m : m − y): m − y is −(y − m) exactly.
  const __m128d d1 = _mm_and_pd(_mm_sub_pd(y, m1), absMask), d2 = _mm_and_pd(_mm_sub_pd(y, m2), absMask);
  const __m128d slow = _mm_or_pd(_mm_or_pd(_mm_cmp_pd(ay, _mm_set1_pd(0x1p-8), _CMP_LT_OQ),
                                           _mm_cmp_pd(d1, eps, _CMP_LE_OQ)),
                                 _mm_or_pd(_mm_cmp_pd(d2, eps, _CMP_LE_OQ),
                                           _mm_castsi128_pd(_mm_xor_si128(rangeOk, _mm_set1_epi64x(-1)))));
  const int slowBits = _mm_movemask_pd(slow);
  _mm_storel_pi(reinterpret_cast<__m64*>(out), f);
  if (slowBits) {
    alignas(16) double mv[2];
    _mm_store_pd(mv, m);
    if (slowBits & 1) out[0] = sample::halfLog2ToFloat(mv[0]);
    if (slowBits & 2) out[1] = sample::halfLog2ToFloat(mv[1]);
  }
}

// λ before bias and clamps of both quads (SampleLod.h lambdaBaseExact / lambdaBaseLlvmpipe) from
// blockDifferences' d, in one pass: the differences times the base level's size, then ρ² in
// double (exact: dx·dx + dy·dy of the float products, the larger of the two axes) or in float
// (llvmpipe: u² + v², then ½·fast_log2). Every lane runs the scalar code's operations in its
// order (additions of two terms commute exactly; MAXPD/MAXPS(sx, sy) is sx > sy ? sx : sy,
// NaN included), so each λ is the scalar function's bits.
// Returns false, computing nothing more, when both quads' ρ² ≤ 1 and `upTo1` is set: then both
// base λ are ≤ 0 — exact: halfLog2ToFloat is libm's float(½·log2 ρ²) (or that very float), ≤ 0
// for ρ² in [0, 1]; llvmpipe: fast_log2(x) = (e − 1) + mantissa < 0 for x < 1 (e ≤ −1, mantissa
// < 2) and 0 at 1 — and lambdaFinal, non-decreasing, takes them to at most lambdaFinal(0) ≤ 0:
// the quads magnify (planForLambda's λ ≤ 0 branch) whatever their exact λ.
template <bool Llvm>
GL_COMPAT_AVX2_INLINE bool blockLambdaBase(const SamplerView& v, __m256 d, bool upTo1, float (&out)[2]) {
  const LevelView& b = v.level[v.baseLevel];
  const __m256 size = _mm256_setr_m128(_mm_set1_ps(float(b.w)), _mm_set1_ps(float(b.h)));
  const __m256 ds = _mm256_mul_ps(d, size);  // [uxA uxB uyA uyB | vxA vxB vyA vyB]
  if constexpr (Llvm) {
    const __m256 sq = _mm256_mul_ps(ds, ds);
    const __m128 sum = _mm_add_ps(_mm256_castps256_ps128(sq), _mm256_extractf128_ps(sq, 1));  // sxA sxB syA syB
    const __m128 m = _mm_max_ps(sum, _mm_movehl_ps(sum, sum));                                // lanes 0, 1
    if (upTo1 && (_mm_movemask_ps(_mm_cmp_ps(m, _mm_set1_ps(1.0f), _CMP_LE_OQ)) & 3) == 3) return false;
    // SampleLod.h fastLog2: (exponent − 1) + mantissa in [1, 2), then · ½.
    const __m128i mb = _mm_castps_si128(m);
    const __m128i e = _mm_sub_epi32(_mm_and_si128(_mm_srli_epi32(mb, 23), _mm_set1_epi32(0xFF)), _mm_set1_epi32(128));
    const __m128 mant = _mm_castsi128_ps(_mm_or_si128(_mm_and_si128(mb, _mm_set1_epi32(0x7FFFFF)),
                                                      _mm_set1_epi32(0x3F800000)));
    const __m128 l = _mm_mul_ps(_mm_add_ps(_mm_cvtepi32_ps(e), mant), _mm_set1_ps(0.5f));
    _mm_storel_pi(reinterpret_cast<__m64*>(out), l);
  } else {
    const __m256d us = _mm256_cvtps_pd(_mm256_castps256_ps128(ds)), vs = _mm256_cvtps_pd(_mm256_extractf128_ps(ds, 1));
    const __m256d sum = _mm256_add_pd(_mm256_mul_pd(us, us), _mm256_mul_pd(vs, vs));  // sxA sxB syA syB
    const __m128d m = _mm_max_pd(_mm256_castpd256_pd128(sum), _mm256_extractf128_pd(sum, 1));
    if (upTo1 && _mm_movemask_pd(_mm_cmp_pd(m, _mm_set1_pd(1.0), _CMP_LE_OQ)) == 3) return false;
    halfLog2ToFloat2(m, out);
  }
  return true;
}

// The two quads' plans (SampleQuad.h planQuad, on each quad's lanes in its lane order 0..3); a
// quad with no live lane counts into a scratch counter, as the 4-lane pipeline never samples it.
template <Filter MinF, Arith A>
GL_COMPAT_AVX2_INLINE void planBlock(const SamplerView& v, F8 s, F8 t, bool liveA, bool liveB, SampleCounters& k,
                                     LodCache& cache, sample::QuadPlan& pA, sample::QuadPlan& pB) {
  static_assert(sample::isMipmap(MinF), "a λ per quad (SampleQuad.h planQuad's mipmapped branch)");
  constexpr bool kLlvm = A != Arith::Exact;
  SampleCounters scratch;
  SampleCounters& kA = liveA ? k : scratch;
  SampleCounters& kB = liveB ? k : scratch;
  // λ depends on the quad's coordinate differences alone (SampleLod.h quadDerivatives: (c[ox] −
  // c[o])·size, squared, so ±0 alike): a block whose differences equal those of the last pair
  // computed — everywhere in an affine mapping — has that pair, without another log2.
  const __m256 d = blockDifferences(v.yDown, s, t);
  if (!cache.valid || _mm256_movemask_ps(_mm256_cmp_ps(d, _mm256_load_ps(cache.d), _CMP_EQ_OQ)) != 0xFF) {
    float base[2];
    const bool upTo1 = cache.lambdaUpTo1 <= 0.0f;
    if (blockLambdaBase<kLlvm>(v, d, upTo1, base)) {
      cache.lambda[0] = sample::lambdaFinal(v, base[0]);
      cache.lambda[1] = sample::lambdaFinal(v, base[1]);
    } else {
      cache.lambda[0] = cache.lambda[1] = cache.lambdaUpTo1;
    }
    _mm256_store_ps(cache.d, d);
    cache.valid = true;
  }
  ++kA.lodQuads;
  pA = sample::planForLambda<MinF, Filter::Linear, A>(v, cache.lambda[0], kA);
  ++kB.lodQuads;
  pB = sample::planForLambda<MinF, Filter::Linear, A>(v, cache.lambda[1], kB);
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

// The exact profile's sampler of a block: the filtered 0..255 values per channel, before
// SampleQuad.h finish divides them by 255 (the core does, FusedBlock.h, or rounds them straight
// to bytes when the environment passes the texel on).
template <Filter MinF, WrapClass WC>
struct ExactSampler {
  static constexpr Arith kArith = Arith::Exact;
  template <class Counters>
  GL_COMPAT_AVX2_INLINE static void sample(const SamplerView& v, F8 s, F8 t, bool liveA, bool liveB, Counters& k,
                                           LodCache& cache, F8 (&acc)[4]) {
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
    // acc is in [+0, 255]: bilinear and mip lerps a + w·(b − a), w in [0, 1] (never NaN: the
    // wraps' maxNaNLow take NaN coordinates to 0), stay between their ends in float (w·(b − a)
    // rounds to at most |b − a|), so the core's div255 is the quotient's bits.
  }
};

}  // namespace gl_compat::fused

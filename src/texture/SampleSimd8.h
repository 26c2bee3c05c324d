// src/texture/SampleSimd8.h — llvmpipe's 8-bit ("AoS") filter for 2D REPEAT / CLAMP_TO_EDGE on
// four SIMD lanes, on packed texels: the four pixels' RGBA8 in one register, the lerps on all 16
// channels at once in 16-bit lanes (SampleSimd.h's vector-extension types). Each step computes
// what the scalar level8 (SampleFilter.h, SampleWrap.h wrapLinear8 / lerp8) computes, bit for
// bit; SamplerTest checks they agree.
#pragma once
#include "texture/SampleSimd.h"

namespace gl_compat::sample::simd {

struct Taps8 {
  I4 i0, i1, w;
};

// wrapLinear8 on four lanes: U = roundeven(s'·N·256) − 128, index U >> 8, weight U & 255.
// s'·N·256 is computed as s'·(256N): scaling by a power of two commutes with rounding, so the
// product is the scalar code's (s'·N)·256 (tiny products round to the integer 0 either way).
// REPEAT: s' = frac(s) in [0, 1), so s'·256N is in [0, 2^22] and 2^23 + s'·256N rounds it to an
// integer exactly as cvtps2dq does (the ulp there is 1); U is in [−128, 256N − 128], the index
// in [−1, N−1]. CLAMP_TO_EDGE: the scalar code clamps s to [−1, 2] (NaN → 0) and clamps both
// indices to [0, N−1]. Clamping s·256N to [−256, 256N − 1] (NaN → −256) instead changes an
// index only where both indices end up on the same edge texel (U < 0: both 0; U ≥ 256N − 256:
// both N−1), where the weight multiplies a zero difference; it keeps |s·256N| < 2^22 for
// rintSmall.
template <WrapClass WC, bool Pot>
HWY_INLINE Taps8 linear8x4(F4 s, int n) {
  const float n256 = float(n) * 256.0f;
  I4 u;
  if constexpr (WC == WrapClass::Repeat) {
    const F4 x = hn::Mul(fracRepeat4(s), fsplat(n256));
    u = hn::Sub(hn::BitCast(DI(), hn::Add(x, fsplat(8388608.0f))), isplat(0x4B000000 + 128));
  } else {
    const F4 x = hn::Min(maxNaNLow(hn::Mul(s, fsplat(n256)), fsplat(-256.0f)), fsplat(n256 - 1.0f));
    u = hn::Sub(rintSmall(x), isplat(128));
  }
  const I4 i = hn::ShiftRight<8>(u);
  Taps8 t;
  t.w = hn::And(u, isplat(255));
  if constexpr (WC == WrapClass::Repeat) {
    repeatPair4<Pot>(i, n, t.i0, t.i1);
  } else {
    t.i0 = hn::Max(i, isplat(0));  // i ≥ −2
    t.i1 = clampI4(hn::Add(i, isplat(1)), 0, n - 1);
  }
  return t;
}

template <WrapClass WC, bool Pot>
HWY_INLINE I4 packedLinear2D(const LevelView& L, const float (&crd)[3][4]) {
  const F4 s = hn::LoadU(DF(), crd[0]), t = hn::LoadU(DF(), crd[1]);
  const Taps8 x = linear8x4<WC, Pot>(s, L.w), y = linear8x4<WC, Pot>(t, L.h);
  const Footprint fp = footprint4(L, x.i0, x.i1, y.i0, y.i1);
  // All four pixels' channels in 16 16-bit lanes; lerp8 with wrap-around arithmetic (lerp16's).
  const VU16x16 a = __builtin_convertvector(bytesOf(fp.t00), VU16x16);
  const VU16x16 b = __builtin_convertvector(bytesOf(fp.t10), VU16x16);
  const VU16x16 c = __builtin_convertvector(bytesOf(fp.t01), VU16x16);
  const VU16x16 d = __builtin_convertvector(bytesOf(fp.t11), VU16x16);
  const VU8x16 xb = bytesOf(x.w), yb = bytesOf(y.w);  // weight k in byte 4k
  const VU16x16 wx = __builtin_convertvector(
      __builtin_shufflevector(xb, xb, 0, 0, 0, 0, 4, 4, 4, 4, 8, 8, 8, 8, 12, 12, 12, 12), VU16x16);
  const VU16x16 wy = __builtin_convertvector(
      __builtin_shufflevector(yb, yb, 0, 0, 0, 0, 4, 4, 4, 4, 8, 8, 8, 8, 12, 12, 12, 12), VU16x16);
  const VU16x16 h = (a + (((b - a) * wx + 128) >> 8)) & 255;
  const VU16x16 v = (c + (((d - c) * wx + 128) >> 8)) & 255;
  // The last lerp's low byte is the result; the narrowing conversion takes it (no mask needed).
  const VU8x16 r = __builtin_convertvector(h + (((v - h) * wy + 128) >> 8), VU8x16);
  return I4{reinterpret_cast<decltype(I4().raw)>(r)};
}

// One level, NEAREST or LINEAR, as packed RGBA8 per lane (level8's values).
template <bool Linear, WrapClass WC>
HWY_INLINE I4 packed8x2D(const LevelView& L, const float (&crd)[3][4]) {
  if constexpr (!Linear) {
    const F4 s = hn::LoadU(DF(), crd[0]), t = hn::LoadU(DF(), crd[1]);
    return gather4(L.texels, hn::Add(hn::Mul(nearest4<WC>(t, L.h), isplat(L.w)), nearest4<WC>(s, L.w)));
  } else {
    if (WC == WrapClass::Repeat && isPot(L.w) && isPot(L.h)) return packedLinear2D<WC, true>(L, crd);
    return packedLinear2D<WC, false>(L, crd);
  }
}

// The mip blend of two packed levels with one weight for the quad (lerp8 on each channel, in
// 16 16-bit lanes as packedLinear2D's).
HWY_INLINE I4 lerpPacked(I4 p, I4 q, int w) {
  const VU16x16 a = __builtin_convertvector(bytesOf(p), VU16x16);
  const VU16x16 b = __builtin_convertvector(bytesOf(q), VU16x16);
  const VU8x16 r = __builtin_convertvector(a + (((b - a) * uint16_t(w) + 128) >> 8), VU8x16);
  return I4{reinterpret_cast<decltype(I4().raw)>(r)};
}

// x/255 for an integer x in 0..255, the quotient's bits without a divide (SampleFilter.h
// unorm8ByMul, in the same order).
HWY_INLINE F4 unorm8ToFloat(I4 x) {
  const F4 f = hn::ConvertTo(DF(), x);
  return hn::Add(hn::Mul(f, fsplat(kInv255Hi)), hn::Mul(f, fsplat(kInv255Lo)));
}

// Packed RGBA8 → out[c][lane] = byte / 255.
HWY_INLINE void unpackToFloat(I4 p, float (&out)[4][4]) {
  hn::StoreU(unorm8ToFloat(channel<0>(p)), DF(), out[0]);
  hn::StoreU(unorm8ToFloat(channel<1>(p)), DF(), out[1]);
  hn::StoreU(unorm8ToFloat(channel<2>(p)), DF(), out[2]);
  hn::StoreU(unorm8ToFloat(channel<3>(p)), DF(), out[3]);
}

}  // namespace gl_compat::sample::simd

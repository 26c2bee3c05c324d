// src/texture/SampleSimd.h — the common 2D cases of SampleFilter.h on four SIMD lanes (the
// quad's pixels; raster/Lanes.h): REPEAT or CLAMP_TO_EDGE on both axes, NEAREST or LINEAR, in
// the float and the 8-bit (llvmpipe AoS) arithmetic. Each operation is the one the scalar code in
// SampleWrap.h / SampleFilter.h performs, in the same order and rounding, so both give the same
// bits (the scalar code serves every other wrap and dims; SamplerTest checks they agree).
// Multiplies and adds stay separate (no FMA), as the build requires.
#pragma once
#include <cstring>

#include "raster/Lanes.h"
#include "texture/SampleFilter.h"

namespace gl_compat::sample::simd {

namespace hn = hwy::HWY_NAMESPACE;
using lanes::DF;
using lanes::DI;
using lanes::F4;
using lanes::I4;

inline F4 fsplat(float v) { return hn::Set(DF(), v); }
inline I4 isplat(int v) { return hn::Set(DI(), v); }

// fracRepeat on four lanes: s − floor(s), 1 → the float below 1, anything outside [0, 1) (NaN,
// ±Inf) → 0.
inline F4 fracRepeat4(F4 s) {
  F4 f = hn::Sub(s, hn::Floor(s));
  f = hn::IfThenElse(hn::Eq(f, fsplat(1.0f)), fsplat(0x1.fffffep-1f), f);
  return hn::IfThenElseZero(hn::And(hn::Ge(f, fsplat(0.0f)), hn::Lt(f, fsplat(1.0f))), f);
}

// NaN → 0, then clamp to [−1, 2] (the clamping modes' first step).
inline F4 clampCoord4(F4 s) {
  const F4 x = hn::IfThenElseZero(hn::Eq(s, s), s);
  return hn::Min(hn::Max(x, fsplat(-1.0f)), fsplat(2.0f));
}

inline I4 clampI4(I4 v, int lo, int hi) { return hn::Min(hn::Max(v, isplat(lo)), isplat(hi)); }

// i in [−N, 2N) → i mod N.
inline I4 wrapIndex4(I4 i, int n) {
  i = hn::Add(i, hn::IfThenElseZero(hn::Lt(i, isplat(0)), isplat(n)));
  return hn::Sub(i, hn::IfThenZeroElse(hn::Lt(i, isplat(n)), isplat(n)));
}

template <WrapClass WC>
inline I4 nearest4(F4 s, int n) {
  const F4 fn = fsplat(float(n));
  if constexpr (WC == WrapClass::Repeat) {
    const I4 i = hn::ConvertTo(DI(), hn::Floor(hn::Mul(fracRepeat4(s), fn)));
    return hn::Sub(i, hn::IfThenZeroElse(hn::Lt(i, isplat(n)), isplat(n)));
  } else {
    return clampI4(hn::ConvertTo(DI(), hn::Floor(hn::Mul(clampCoord4(s), fn))), 0, n - 1);
  }
}

struct Taps4 {
  I4 i0, i1;
  F4 a;
};

template <WrapClass WC>
inline Taps4 linear4(F4 s, int n) {
  const F4 fn = fsplat(float(n));
  Taps4 t;
  if constexpr (WC == WrapClass::Repeat) {
    const F4 u = hn::Sub(hn::Mul(fracRepeat4(s), fn), fsplat(0.5f));
    const F4 f = hn::Floor(u);
    t.a = hn::Sub(u, f);
    t.i0 = wrapIndex4(hn::ConvertTo(DI(), f), n);
    const I4 i1 = hn::Add(t.i0, isplat(1));
    t.i1 = hn::IfThenElseZero(hn::Lt(i1, isplat(n)), i1);
  } else {
    F4 u = hn::Sub(hn::Mul(clampCoord4(s), fn), fsplat(0.5f));
    u = hn::Min(hn::Max(u, fsplat(0.0f)), fsplat(float(n) - 1.0f));
    const F4 f = hn::Floor(u);
    t.a = hn::Sub(u, f);
    t.i0 = hn::ConvertTo(DI(), f);
    t.i1 = hn::Min(hn::Add(t.i0, isplat(1)), isplat(n - 1));
  }
  return t;
}

struct Taps8 {
  I4 i0, i1, w;
};

template <WrapClass WC>
inline Taps8 linear8x4(F4 s, int n) {
  const F4 x = WC == WrapClass::Repeat ? fracRepeat4(s) : clampCoord4(s);
  const I4 u = hn::Sub(hn::NearestInt(hn::Mul(hn::Mul(x, fsplat(float(n))), fsplat(256.0f))), isplat(128));
  const I4 i = hn::ShiftRight<8>(u);
  Taps8 t;
  t.w = hn::And(u, isplat(255));
  if constexpr (WC == WrapClass::Repeat) {
    t.i0 = wrapIndex4(i, n);
    const I4 i1 = hn::Add(t.i0, isplat(1));
    t.i1 = hn::IfThenElseZero(hn::Lt(i1, isplat(n)), i1);
  } else {
    t.i0 = clampI4(i, 0, n - 1);
    t.i1 = clampI4(hn::Add(i, isplat(1)), 0, n - 1);
  }
  return t;
}

// The four RGBA8 texels at texel indices idx (lane by lane), as packed 32-bit values.
inline I4 gather4(const uint8_t* base, I4 idx) {
  alignas(16) int32_t ix[4], v[4];
  hn::Store(idx, DI(), ix);
  for (int k = 0; k < 4; ++k) std::memcpy(&v[k], base + size_t(uint32_t(ix[k])) * 4, 4);
  return hn::Load(DI(), v);
}

template <int C>
inline I4 channel(I4 t) {
  return hn::And(hn::ShiftRight<8 * C>(t), isplat(255));
}

inline F4 lerp4(F4 a, F4 b, F4 w) { return hn::Add(a, hn::Mul(w, hn::Sub(b, a))); }
inline I4 lerp8x4(I4 a, I4 b, I4 w) {
  return hn::Add(a, hn::ShiftRight<8>(hn::Add(hn::Mul(hn::Sub(b, a), w), isplat(128))));
}

inline I4 rowIndex(I4 y, int w) { return hn::Mul(y, isplat(w)); }

// Float path, 2D, raw 0..255 texel values (SampleFilter.h levelFloat's arithmetic).
template <bool Linear, WrapClass WC>
inline void levelFloat2D(const LevelView& L, const float (&crd)[3][4], float (&out)[4][4]) {
  const F4 s = hn::LoadU(DF(), crd[0]), t = hn::LoadU(DF(), crd[1]);
  if constexpr (!Linear) {
    const I4 idx = hn::Add(rowIndex(nearest4<WC>(t, L.h), L.w), nearest4<WC>(s, L.w));
    const I4 tx = gather4(L.texels, idx);
    hn::StoreU(hn::ConvertTo(DF(), channel<0>(tx)), DF(), out[0]);
    hn::StoreU(hn::ConvertTo(DF(), channel<1>(tx)), DF(), out[1]);
    hn::StoreU(hn::ConvertTo(DF(), channel<2>(tx)), DF(), out[2]);
    hn::StoreU(hn::ConvertTo(DF(), channel<3>(tx)), DF(), out[3]);
  } else {
    const Taps4 x = linear4<WC>(s, L.w), y = linear4<WC>(t, L.h);
    const I4 r0 = rowIndex(y.i0, L.w), r1 = rowIndex(y.i1, L.w);
    const I4 t00 = gather4(L.texels, hn::Add(r0, x.i0)), t10 = gather4(L.texels, hn::Add(r0, x.i1));
    const I4 t01 = gather4(L.texels, hn::Add(r1, x.i0)), t11 = gather4(L.texels, hn::Add(r1, x.i1));
    auto ch = [&](auto cTag) {
      constexpr int C = decltype(cTag)::value;
      const F4 a = lerp4(hn::ConvertTo(DF(), channel<C>(t00)), hn::ConvertTo(DF(), channel<C>(t10)), x.a);
      const F4 b = lerp4(hn::ConvertTo(DF(), channel<C>(t01)), hn::ConvertTo(DF(), channel<C>(t11)), x.a);
      hn::StoreU(lerp4(a, b, y.a), DF(), out[C]);
    };
    ch(std::integral_constant<int, 0>());
    ch(std::integral_constant<int, 1>());
    ch(std::integral_constant<int, 2>());
    ch(std::integral_constant<int, 3>());
  }
}

// 8-bit path, 2D (SampleFilter.h level8's arithmetic).
template <bool Linear, WrapClass WC>
inline void level8x2D(const LevelView& L, const float (&crd)[3][4], int (&out)[4][4]) {
  const F4 s = hn::LoadU(DF(), crd[0]), t = hn::LoadU(DF(), crd[1]);
  if constexpr (!Linear) {
    const I4 idx = hn::Add(rowIndex(nearest4<WC>(t, L.h), L.w), nearest4<WC>(s, L.w));
    const I4 tx = gather4(L.texels, idx);
    hn::StoreU(channel<0>(tx), DI(), out[0]);
    hn::StoreU(channel<1>(tx), DI(), out[1]);
    hn::StoreU(channel<2>(tx), DI(), out[2]);
    hn::StoreU(channel<3>(tx), DI(), out[3]);
  } else {
    const Taps8 x = linear8x4<WC>(s, L.w), y = linear8x4<WC>(t, L.h);
    const I4 r0 = rowIndex(y.i0, L.w), r1 = rowIndex(y.i1, L.w);
    const I4 t00 = gather4(L.texels, hn::Add(r0, x.i0)), t10 = gather4(L.texels, hn::Add(r0, x.i1));
    const I4 t01 = gather4(L.texels, hn::Add(r1, x.i0)), t11 = gather4(L.texels, hn::Add(r1, x.i1));
    auto ch = [&](auto cTag) {
      constexpr int C = decltype(cTag)::value;
      const I4 a = lerp8x4(channel<C>(t00), channel<C>(t10), x.w);
      const I4 b = lerp8x4(channel<C>(t01), channel<C>(t11), x.w);
      hn::StoreU(lerp8x4(a, b, y.w), DI(), out[C]);
    };
    ch(std::integral_constant<int, 0>());
    ch(std::integral_constant<int, 1>());
    ch(std::integral_constant<int, 2>());
    ch(std::integral_constant<int, 3>());
  }
}

}  // namespace gl_compat::sample::simd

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

// The four RGBA8 texels at texel indices idx (lane by lane), as packed 32-bit values. Built in
// registers (four 32-bit loads, two interleaves): assembling them in memory and reloading as a
// vector would stall on store forwarding, which cost more than the filter itself.
inline I4 gather4(const uint8_t* base, I4 idx) {
  using DI1 = hn::FixedTag<int32_t, 1>;
  using DI64 = hn::FixedTag<int64_t, 2>;
  alignas(16) int32_t ix[4];
  hn::Store(idx, DI(), ix);
  auto load = [&](int k) {
    return I4{hn::LoadU(DI1(), reinterpret_cast<const int32_t*>(base + size_t(uint32_t(ix[k])) * 4)).raw};
  };
  const I4 lo = hn::InterleaveLower(load(0), load(1)), hi = hn::InterleaveLower(load(2), load(3));
  return hn::BitCast(DI(), hn::InterleaveLower(hn::BitCast(DI64(), lo), hn::BitCast(DI64(), hi)));
}

template <int C>
inline I4 channel(I4 t) {
  return hn::And(hn::ShiftRight<8 * C>(t), isplat(255));
}

inline F4 lerp4(F4 a, F4 b, F4 w) { return hn::Add(a, hn::Mul(w, hn::Sub(b, a))); }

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

// ---- 8-bit path on packed texels: the four pixels' RGBA8 in one register, lerps in 16-bit lanes
// (two pixels per register) with wrap-around arithmetic, which equals lerp8 exactly (SampleWrap.h:
// the low byte of a + (((b − a)·w + 128) >> 8) computed mod 2^16 is the true result).
using DU8 = hn::FixedTag<uint8_t, 16>;
using DU8H = hn::FixedTag<uint8_t, 8>;
using DU16 = hn::FixedTag<uint16_t, 8>;
using DI16 = hn::FixedTag<int16_t, 8>;
using DU32 = hn::FixedTag<uint32_t, 4>;
using V16 = hn::Vec<DU16>;

struct Pair16 {
  V16 lo, hi;  // pixels 0, 1 and 2, 3; four channels each
};

inline Pair16 widen(I4 packed) {
  const auto b = hn::BitCast(DU8(), packed);
  return Pair16{hn::ZipLower(DU16(), b, hn::Zero(DU8())), hn::ZipUpper(DU16(), b, hn::Zero(DU8()))};
}

// Per-pixel weights 0..255 broadcast to the pixel's four channels.
inline Pair16 weights16(I4 w) {
  const auto w2 = hn::BitCast(DU32(), hn::Or(w, hn::ShiftLeft<16>(w)));
  return Pair16{hn::BitCast(DU16(), hn::InterleaveLower(w2, w2)), hn::BitCast(DU16(), hn::InterleaveUpper(DU32(), w2, w2))};
}

inline V16 lerp16(V16 a, V16 b, V16 w) {
  const V16 m = hn::ShiftRight<8>(hn::Add(hn::Mul(hn::Sub(b, a), w), hn::Set(DU16(), uint16_t(128))));
  return hn::And(hn::Add(a, m), hn::Set(DU16(), uint16_t(255)));
}

inline Pair16 lerpPair(const Pair16& a, const Pair16& b, const Pair16& w) {
  return Pair16{lerp16(a.lo, b.lo, w.lo), lerp16(a.hi, b.hi, w.hi)};
}

inline I4 narrow(const Pair16& p) {
  const auto l = hn::DemoteTo(DU8H(), hn::BitCast(DI16(), p.lo));
  const auto h = hn::DemoteTo(DU8H(), hn::BitCast(DI16(), p.hi));
  return hn::BitCast(DI(), hn::Combine(DU8(), h, l));
}

// One level, NEAREST or LINEAR, as packed RGBA8 per lane (level8x2D's values).
template <bool Linear, WrapClass WC>
inline I4 packed8x2D(const LevelView& L, const float (&crd)[3][4]) {
  const F4 s = hn::LoadU(DF(), crd[0]), t = hn::LoadU(DF(), crd[1]);
  if constexpr (!Linear) {
    return gather4(L.texels, hn::Add(rowIndex(nearest4<WC>(t, L.h), L.w), nearest4<WC>(s, L.w)));
  } else {
    const Taps8 x = linear8x4<WC>(s, L.w), y = linear8x4<WC>(t, L.h);
    const I4 r0 = rowIndex(y.i0, L.w), r1 = rowIndex(y.i1, L.w);
    const Pair16 t00 = widen(gather4(L.texels, hn::Add(r0, x.i0))), t10 = widen(gather4(L.texels, hn::Add(r0, x.i1)));
    const Pair16 t01 = widen(gather4(L.texels, hn::Add(r1, x.i0))), t11 = widen(gather4(L.texels, hn::Add(r1, x.i1)));
    const Pair16 wx = weights16(x.w), wy = weights16(y.w);
    return narrow(lerpPair(lerpPair(t00, t10, wx), lerpPair(t01, t11, wx), wy));
  }
}

// The mip blend of two packed levels with one weight for the quad (lerp8 on each channel).
inline I4 lerpPacked(I4 a, I4 b, int w) {
  const V16 ws = hn::Set(DU16(), uint16_t(w));
  return narrow(lerpPair(widen(a), widen(b), Pair16{ws, ws}));
}

// Packed RGBA8 → out[c][lane] = byte / 255.
inline void unpackToFloat(I4 p, float (&out)[4][4]) {
  const F4 k = fsplat(255.0f);
  hn::StoreU(hn::Div(hn::ConvertTo(DF(), channel<0>(p)), k), DF(), out[0]);
  hn::StoreU(hn::Div(hn::ConvertTo(DF(), channel<1>(p)), k), DF(), out[1]);
  hn::StoreU(hn::Div(hn::ConvertTo(DF(), channel<2>(p)), k), DF(), out[2]);
  hn::StoreU(hn::Div(hn::ConvertTo(DF(), channel<3>(p)), k), DF(), out[3]);
}

}  // namespace gl_compat::sample::simd

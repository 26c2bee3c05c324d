// src/texture/SampleSimd.h — the common 2D cases of SampleFilter.h on four SIMD lanes (the
// quad's pixels; raster/Lanes.h): REPEAT or CLAMP_TO_EDGE on both axes, NEAREST or LINEAR, the
// float arithmetic, and the wrap / gather helpers the 8-bit path (SampleSimd8.h) shares. Each
// operation gives the bits the scalar code in SampleWrap.h / SampleFilter.h gives (same
// products and sums in the same order; where an instruction sequence is shortened, e.g. a clamp
// that makes another one redundant, the comment says why the result cannot differ), so the
// scalar code serves every other wrap and dims and SamplerTest checks both agree.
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

// GCC/Clang vector extensions for the stages that work on all four pixels' channels at once (16
// bytes widened to 16-bit lanes): one 256-bit operation in the AVX2 build of an instance
// (SampleTable2DAvx2.cpp), two 128-bit ones in the SSE4 build; element-wise IEEE / modular
// integer arithmetic either way. They are only ever locals or passed by reference (passing a
// 32-byte vector by value would differ in ABI between the two builds).
typedef uint8_t VU8x16 __attribute__((vector_size(16)));
typedef uint16_t VU16x16 __attribute__((vector_size(32)));

HWY_INLINE VU8x16 bytesOf(I4 v) { return reinterpret_cast<VU8x16>(v.raw); }

HWY_INLINE F4 fsplat(float v) { return hn::Set(DF(), v); }
HWY_INLINE I4 isplat(int v) { return hn::Set(DI(), v); }

// max(v, lo) with NaN → lo. On x86 MAXPS returns its second operand when either is NaN, so
// one instruction does both; elsewhere the NaN test is explicit.
HWY_INLINE F4 maxNaNLow(F4 v, F4 lo) {
#if HWY_ARCH_X86
  return hn::Max(v, lo);
#else
  return hn::IfThenElse(hn::Eq(v, v), hn::Max(v, lo), lo);
#endif
}

// An integral float f with |f| < 2^22 as int32, exactly: f + 1.5·2^23 lies in [2^23, 2^24),
// where the ulp is 1, so the sum is exact and its low mantissa bits are f. Two instructions
// instead of ConvertTo's truncation plus its four-instruction overflow fix-up (never needed
// here: every caller's value is bounded by a texture size ≤ 16384). For a non-integral x the
// add rounds to nearest even, i.e. this is lrint(x).
constexpr float kMagic = 12582912.0f;  // 1.5·2^23
constexpr int kMagicBits = 0x4B400000;
HWY_INLINE I4 rintSmall(F4 f) { return hn::Sub(hn::BitCast(DI(), hn::Add(f, fsplat(kMagic))), isplat(kMagicBits)); }

// fracRepeat on four lanes: s − floor(s), 1 → the float below 1, anything outside [0, 1) (NaN,
// ±Inf) → 0. For finite s, s − floor(s) is in [0, 1] (never −0: x − x is +0), so the scalar
// code's range test only ever rejects NaN (Inf − Inf included): max(·, 0) maps NaN to 0 and
// min(·, 1⁻) maps 1 to the float below 1 (SampleWrap.h fracRepeat, same bits).
HWY_INLINE F4 fracRepeat4(F4 s) {
  const F4 f = hn::Sub(s, hn::Floor(s));
  return hn::Min(maxNaNLow(f, fsplat(0.0f)), fsplat(0x1.fffffep-1f));
}

HWY_INLINE I4 clampI4(I4 v, int lo, int hi) { return hn::Min(hn::Max(v, isplat(lo)), isplat(hi)); }

// i in [−1, N) → i mod N, and (i mod N) + 1 mod N: an AND for power-of-two N, otherwise
// + N where negative (the sign mask selects it) and 0 where the successor reaches N.
template <bool Pot>
HWY_INLINE void repeatPair4(I4 i, int n, I4& i0, I4& i1) {
  if constexpr (Pot) {
    i0 = hn::And(i, isplat(n - 1));
    i1 = hn::And(hn::Add(i, isplat(1)), isplat(n - 1));
  } else {
    i0 = hn::Add(i, hn::And(hn::ShiftRight<31>(i), isplat(n)));
    const I4 j = hn::Add(i0, isplat(1));
    i1 = hn::IfThenZeroElse(hn::Eq(j, isplat(n)), j);
  }
}

HWY_INLINE bool isPot(int n) { return (n & (n - 1)) == 0; }

// NEAREST: i = floor(N·s') (SampleWrap.h wrapNearest). REPEAT: s' = frac(s) < 1, so N·s' ≤ N
// and only N itself wraps. CLAMP_TO_EDGE: the scalar code clamps s to [−1, 2] (NaN → 0), floors
// and clamps the index to [0, N−1]; clamping N·s to [0, N − ½] first gives the same index for
// every input (NaN → 0 included), with no integer clamp.
template <WrapClass WC>
HWY_INLINE I4 nearest4(F4 s, int n) {
  const F4 fn = fsplat(float(n));
  if constexpr (WC == WrapClass::Repeat) {
    const I4 i = rintSmall(hn::Floor(hn::Mul(fracRepeat4(s), fn)));
    return hn::Sub(i, hn::IfThenZeroElse(hn::Lt(i, isplat(n)), isplat(n)));
  } else {
    const F4 u = hn::Min(maxNaNLow(hn::Mul(s, fn), fsplat(0.0f)), fsplat(float(n) - 0.5f));
    return rintSmall(hn::Floor(u));
  }
}

struct Taps4 {
  I4 i0, i1;
  F4 a;
};

// LINEAR, float path (SampleWrap.h wrapLinear). REPEAT: u = N·frac(s) − ½ is in [−½, N − ½]
// (N·frac(s) may round up to N), so floor(u) is in [−1, N−1]. CLAMP_TO_EDGE: the scalar code
// clamps s to [−1, 2] (NaN → 0) and then u to [0, N−1]; clamping u alone gives the same u for
// every s (the first clamp only ever moves u further outside [0, N−1]; NaN → 0 directly).
template <WrapClass WC, bool Pot>
HWY_INLINE Taps4 linear4(F4 s, int n) {
  const F4 fn = fsplat(float(n));
  Taps4 t;
  if constexpr (WC == WrapClass::Repeat) {
    const F4 u = hn::Sub(hn::Mul(fracRepeat4(s), fn), fsplat(0.5f));
    const F4 f = hn::Floor(u);
    t.a = hn::Sub(u, f);
    repeatPair4<Pot>(rintSmall(f), n, t.i0, t.i1);
  } else {
    F4 u = hn::Sub(hn::Mul(s, fn), fsplat(0.5f));
    u = hn::Min(maxNaNLow(u, fsplat(0.0f)), fsplat(float(n) - 1.0f));
    const F4 f = hn::Floor(u);
    t.a = hn::Sub(u, f);
    t.i0 = rintSmall(f);
    t.i1 = hn::Min(hn::Add(t.i0, isplat(1)), isplat(n - 1));
  }
  return t;
}

// The four RGBA8 texels at texel indices idx (lane by lane), as packed 32-bit values. Built in
// registers (four 32-bit loads, two interleaves): assembling them in memory and reloading as a
// vector would stall on store forwarding, which cost more than the filter itself.
HWY_INLINE I4 gather4(const uint8_t* base, I4 idx) {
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

// The texels at idx and idx + 1 of each lane (the horizontal pair of a bilinear footprint when
// i1 = i0 + 1 on every lane): one 64-bit load per lane, split into the left and right texels.
// The caller guarantees idx + 1 is inside the image.
HWY_INLINE void gatherPairs4(const uint8_t* base, I4 idx, I4& left, I4& right) {
  using DI64H = hn::FixedTag<int64_t, 1>;
  using DI64 = hn::FixedTag<int64_t, 2>;
  alignas(16) int32_t ix[4];
  hn::Store(idx, DI(), ix);
  auto load = [&](int k) {
    return hn::LoadU(DI64H(), reinterpret_cast<const int64_t*>(base + size_t(uint32_t(ix[k])) * 4));
  };
  const I4 p01 = hn::BitCast(DI(), hn::Combine(DI64(), load(1), load(0)));  // l0 r0 l1 r1
  const I4 p23 = hn::BitCast(DI(), hn::Combine(DI64(), load(3), load(2)));
  left = hn::ConcatEven(DI(), p23, p01);
  right = hn::ConcatOdd(DI(), p23, p01);
}

// The bilinear footprint's four texel vectors (t00 t10 t01 t11: x0/x1 on rows y0/y1), by pairs
// when no lane's x pair wraps or is clamped (the common case), else texel by texel.
struct Footprint {
  I4 t00, t10, t01, t11;
};
HWY_INLINE Footprint footprint4(const LevelView& L, I4 x0, I4 x1, I4 y0, I4 y1) {
  const I4 r0 = hn::Mul(y0, isplat(L.w)), r1 = hn::Mul(y1, isplat(L.w));
  Footprint f;
  if (hn::AllTrue(DI(), hn::Eq(x1, hn::Add(x0, isplat(1))))) {
    gatherPairs4(L.texels, hn::Add(r0, x0), f.t00, f.t10);
    gatherPairs4(L.texels, hn::Add(r1, x0), f.t01, f.t11);
  } else {
    f.t00 = gather4(L.texels, hn::Add(r0, x0));
    f.t10 = gather4(L.texels, hn::Add(r0, x1));
    f.t01 = gather4(L.texels, hn::Add(r1, x0));
    f.t11 = gather4(L.texels, hn::Add(r1, x1));
  }
  return f;
}

// Channel C of each lane's packed RGBA8 texel, zero-extended, by shift and mask (ALU ports).
template <int C>
HWY_INLINE I4 channel(I4 t) {
  if constexpr (C == 3) return hn::BitCast(DI(), hn::ShiftRight<24>(hn::BitCast(lanes::DU(), t)));
  else if constexpr (C == 0) return hn::And(t, isplat(255));
  else return hn::And(hn::ShiftRight<8 * C>(t), isplat(255));
}

// The same by one byte shuffle (bytes C, 4 + C, 8 + C, 12 + C to the lanes' low bytes, zeros
// elsewhere). Measured: faster in the float filter (16 extractions per level), slower in the
// shuffle-heavy 8-bit path's unpack, which keeps channel().
template <int C>
HWY_INLINE I4 channelByShuffle(I4 t) {
  using DU8 = hn::FixedTag<uint8_t, 16>;
  constexpr uint8_t Z = 0x80;  // PSHUFB: an index with the top bit set gives 0
  alignas(16) static constexpr uint8_t kSel[16] = {C, Z, Z, Z, 4 + C, Z, Z, Z, 8 + C, Z, Z, Z, 12 + C, Z, Z, Z};
  return hn::BitCast(DI(), hn::TableLookupBytesOr0(hn::BitCast(DU8(), t), hn::Load(DU8(), kSel)));
}

HWY_INLINE F4 lerp4(F4 a, F4 b, F4 w) { return hn::Add(a, hn::Mul(w, hn::Sub(b, a))); }

// Float path, 2D, raw 0..255 texel values (SampleFilter.h levelFloat's arithmetic).
template <bool Linear, WrapClass WC, bool Pot>
HWY_INLINE void levelFloat2DImpl(const LevelView& L, const float (&crd)[3][4], float (&out)[4][4]) {
  const F4 s = hn::LoadU(DF(), crd[0]), t = hn::LoadU(DF(), crd[1]);
  if constexpr (!Linear) {
    const I4 idx = hn::Add(hn::Mul(nearest4<WC>(t, L.h), isplat(L.w)), nearest4<WC>(s, L.w));
    const I4 tx = gather4(L.texels, idx);
    hn::StoreU(hn::ConvertTo(DF(), channelByShuffle<0>(tx)), DF(), out[0]);
    hn::StoreU(hn::ConvertTo(DF(), channelByShuffle<1>(tx)), DF(), out[1]);
    hn::StoreU(hn::ConvertTo(DF(), channelByShuffle<2>(tx)), DF(), out[2]);
    hn::StoreU(hn::ConvertTo(DF(), channelByShuffle<3>(tx)), DF(), out[3]);
  } else {
    const Taps4 x = linear4<WC, Pot>(s, L.w), y = linear4<WC, Pot>(t, L.h);
    const Footprint fp = footprint4(L, x.i0, x.i1, y.i0, y.i1);
    auto ch = [&](auto cTag) {
      constexpr int C = decltype(cTag)::value;
      const F4 a = lerp4(hn::ConvertTo(DF(), channelByShuffle<C>(fp.t00)), hn::ConvertTo(DF(), channelByShuffle<C>(fp.t10)), x.a);
      const F4 b = lerp4(hn::ConvertTo(DF(), channelByShuffle<C>(fp.t01)), hn::ConvertTo(DF(), channelByShuffle<C>(fp.t11)), x.a);
      hn::StoreU(lerp4(a, b, y.a), DF(), out[C]);
    };
    ch(std::integral_constant<int, 0>());
    ch(std::integral_constant<int, 1>());
    ch(std::integral_constant<int, 2>());
    ch(std::integral_constant<int, 3>());
  }
}

// REPEAT on a power-of-two level wraps by an AND (decided per call: one predictable branch).
template <bool Linear, WrapClass WC>
HWY_INLINE void levelFloat2D(const LevelView& L, const float (&crd)[3][4], float (&out)[4][4]) {
  if (WC == WrapClass::Repeat && Linear && isPot(L.w) && isPot(L.h))
    levelFloat2DImpl<Linear, WC, true>(L, crd, out);
  else
    levelFloat2DImpl<Linear, WC, false>(L, crd, out);
}

}  // namespace gl_compat::sample::simd
